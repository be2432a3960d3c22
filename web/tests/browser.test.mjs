// The playground in a real browser (headless Chromium, WebGL2 in SwiftShader), against lsrender
// (EGL on Mesa's llvmpipe) as the independent implementation.
// usage: node browser.test.mjs SITE LSRENDER LSFIELD OUT   (SITE: build/web from scripts/web.sh)
import fs from 'node:fs';
import path from 'node:path';
import { openPage, psnrInPage, spawnChecked, withBrowser } from './harness.mjs';

const [site, lsrender, lsfield, out] = process.argv.slice(2);
if (!site || !lsrender || !lsfield || !out) {
  console.error('usage: node browser.test.mjs SITE LSRENDER LSFIELD OUT');
  process.exit(2);
}
fs.mkdirSync(out, { recursive: true });
const kMinPsnr = 35;
let passed = 0, failed = 0;
const check = (name, ok, detail = '') => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` — ${detail}` : ''}`);
  ok ? ++passed : ++failed;
};
const wait = (ms) => new Promise((r) => setTimeout(r, ms));

await withBrowser(site, async ({ url, context }) => {
  const { page, problems } = await openPage(context, url);
  await page.evaluate(psnrInPage);
  // What the page shows once the picture asked for last is finished (frames are drawn in bands
  // over animation frames, and refinements frame by frame).
  const settled = async (fn, arg) => {
    await page.evaluate(() => window.lightshop.settled());
    return page.evaluate(fn, arg);
  };

  // ---- every example renders and matches lsrender's image of the same scene
  // lsrender renders LiTime() = 0 unless told otherwise.
  await page.evaluate(() => { window.lightshop.fixedTime = 0; });
  const examples = await page.evaluate(() => window.lightshop.examples);
  for (const e of examples) {
    await page.evaluate((id) => window.lightshop.loadExample(id), e.id);
    const state = await settled(() => ({
      frames: window.lightshop.framesDrawn, errors: window.lightshop.errors.slice(),
      diagnostics: window.lightshop.lastDiagnostics.length, size: [window.lightshop.width, window.lightshop.height],
    }));
    const exampleDir = path.join(site, 'examples', e.id);
    const reference = path.join(out, `${e.id}.lsrender.png`);
    await spawnChecked(lsrender, [path.join(exampleDir, 'scene.toml'), path.join(exampleDir, e.program), '-o', reference,
                                  '--size', `${state.size[0]}x${state.size[1]}`]);
    const result = await page.evaluate((b64) => window.lightshopTest.compareWith(b64), fs.readFileSync(reference).toString('base64'));
    await page.locator('#view').screenshot({ path: path.join(out, `${e.id}.page.png`) });
    check(`example ${e.id} renders without diagnostics`, state.frames > 0 && state.diagnostics === 0 && state.errors.length === 0,
          JSON.stringify(state));
    check(`example ${e.id} matches lsrender (PSNR ≥ ${kMinPsnr} dB)`, result.psnr >= kMinPsnr, `PSNR ${result.psnr.toFixed ? result.psnr.toFixed(1) : result.psnr} dB; ` +
          `largest difference ${result.difference?.max} of 255, ${result.difference?.over2} pixels differ by more than 2`);
  }

  // ---- progressive refinement: the refocus written one lens sample per frame is drawn 256 times
  // and averaged, as lsrender averages it (docs/language.md, "Progressive refinement")
  {
    await page.evaluate(() => window.lightshop.loadExample('refocus'));
    const program = 'LtColor main(LtVec2 currentPixel)\n{\n' +
      '  return LiSampleLF(cards, LiGetRay(0, currentPixel, LiLensSample(LiFrameIndex(), LiFrameCount())));\n}\n';
    await page.evaluate((text) => {
      const view = window.lightshop.editor;
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
      window.lightshop.compileNow();
    }, program);
    let refined = 0;
    for (let i = 0; i < 1200 && refined < 256; ++i) {
      await wait(100);
      refined = await page.evaluate(() => window.lightshop.refined);
    }
    const label = await page.evaluate(() => document.getElementById('frame').textContent);
    check('a program that reads LiFrameIndex() refines over 256 frames, and says so', refined === 256 && /refined: 256 frames averaged/.test(label),
          `${refined} frames; ${label}`);
    const size = await page.evaluate(() => [window.lightshop.width, window.lightshop.height]);
    const programFile = path.join(out, 'refocus-progressive.lsl');
    fs.writeFileSync(programFile, program);
    const reference = path.join(out, 'refocus-progressive.lsrender.png');
    await spawnChecked(lsrender, [path.join(site, 'examples', 'refocus', 'scene.toml'), programFile, '-o', reference,
                                  '--size', `${size[0]}x${size[1]}`]);
    const result = await page.evaluate((b64) => window.lightshopTest.compareWith(b64), fs.readFileSync(reference).toString('base64'));
    check(`the refined picture matches lsrender --accumulate 256 (PSNR ≥ ${kMinPsnr} dB)`, result.psnr >= kMinPsnr,
          `PSNR ${result.psnr.toFixed ? result.psnr.toFixed(1) : result.psnr} dB`);
  }

  // ---- heavy frames leave the page answering: drawn in bands, one an animation frame; edits in a
  // row are each drawn; a burst typed over the frames arrives whole
  {
    await page.evaluate(() => window.lightshop.loadExample('refocus'));
    const heavy = (k) => 'uniform LtFloat heavyStep = 0.5;\nLtColor main(LtVec2 p)\n{\n  LtColor col = LtVec4(0, 0, 0, 0);\n' +
      '  LtFloat count = 0;\n  for (LtFloat i = -1; i < 1; i += heavyStep)\n    for (LtFloat j = -1; j < 1; j += heavyStep) {\n' +
      '      col += LiSampleLF(cards, LiGetRay(0, p, LtVec2(i + heavyStep / 2, j + heavyStep / 2)));\n      count += 1;\n    }\n' +
      `  return col / count * ${k};\n}\n`;
    const edit = (text) => page.evaluate((t) => {
      const view = window.lightshop.editor;
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: t } });
      window.lightshop.compileNow();
      return window.lightshop.generation;
    }, text);
    const drawnBy = async (generation, seconds) => {
      for (let i = 0; i < seconds * 10; ++i) {
        if (await page.evaluate((g) => window.lightshop.drawnGeneration >= g, generation)) return true;
        await wait(100);
      }
      return false;
    };
    await drawnBy(await edit(heavy('1.0')), 120);
    const frameMs = await page.evaluate(() => window.lightshop.lastFrameMs);
    let drawn = 0;
    for (let i = 0; i < 5; ++i) if (await drawnBy(await edit(heavy(`0.9${i}`)), 120)) ++drawn;
    check('five heavy edits in a row are each drawn', drawn === 5, `${drawn} of 5; a frame takes ${frameMs.toFixed(0)} ms`);
    await edit(heavy('0.8'));
    let midFrame = 0;
    for (let i = 0; i < 10; ++i) {
      if (await page.evaluate(() => window.lightshop.drawing)) ++midFrame;
      await wait(10);
    }
    check('the page answers while a heavy frame draws in bands', frameMs < 100 || midFrame >= 3,
          `${midFrame} of 10 answers came mid-frame; a frame takes ${frameMs.toFixed(0)} ms`);
    await page.locator('.cm-content').click();
    await page.keyboard.press('Control+End');
    const burst = '\n// typed over the frames, 8 ms a key';
    await page.keyboard.type(burst, { delay: 8 });
    const typedText = await page.evaluate(() => window.lightshop.editor.state.doc.toString());
    check('a burst typed over heavy frames arrives whole', typedText === heavy('0.8') + burst.slice(1) || typedText.endsWith(burst),
          JSON.stringify(typedText.slice(-60)));
    const settled = await drawnBy(await page.evaluate(() => window.lightshop.generation), 120);
    check('the last edit of the burst is drawn', settled);
  }

  // ---- highlighting: every word of the compiler's vocabulary (compiler/src/vocabulary.def, read
  // here, not through the page) in its colour, and names with a reserved prefix as library names
  {
    const def = fs.readFileSync(new URL('../../compiler/src/vocabulary.def', import.meta.url), 'utf8');
    const words = (macro) => [...def.matchAll(new RegExp(`^${macro}\\("([^"]+)"\\)`, 'gm'))].map((m) => m[1]);
    const expected = {};
    for (const w of [...words('LIGHTSHOP_KEYWORD'), ...words('LIGHTSHOP_RESERVED_KEYWORD')]) expected[w] = 'keyword';
    for (const w of [...words('LIGHTSHOP_TYPE'), ...words('LIGHTSHOP_GLSL_TYPE'), ...words('LIGHTSHOP_UNSUPPORTED_TYPE')]) expected[w] = 'type';
    for (const w of ['LiSampleLF', 'LiGetRay', 'LI_PI', 'gl_FragCoord']) expected[w] = 'library';
    for (const w of ['focus', 'Lie', 'LiveCount', 'gl']) expected[w] = 'name';
    const colours = await page.evaluate(async (text) => {
      const view = window.lightshop.editor;
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const out = {};
      const walker = document.createTreeWalker(view.contentDOM.querySelector('.cm-line'), NodeFilter.SHOW_TEXT);
      for (let node = walker.nextNode(); node; node = walker.nextNode())
        for (const word of node.textContent.split(' ').filter(Boolean)) out[word] = getComputedStyle(node.parentElement).color;
      return out;
    }, Object.keys(expected).join(' '));
    const kind = { 'rgb(197, 134, 192)': 'keyword', 'rgb(78, 201, 176)': 'type', 'rgb(220, 220, 170)': 'library' };
    const wrong = Object.entries(expected).filter(([w, k]) => (kind[colours[w]] ?? 'name') !== k).map(([w, k]) => `${w}: ${colours[w]} (want ${k})`);
    check(`the editor highlights the compiler's ${Object.keys(expected).length - 8} words and reserved prefixes`, wrong.length === 0, wrong.join('; '));
  }

  // ---- the page as a person sees it, for the README
  await page.evaluate(() => window.lightshop.loadExample('toy'));
  await page.screenshot({ path: path.join(out, 'playground.png') });

  // ---- typing an error shows a diagnostic at its line, soon, and keeps the last image
  await page.evaluate(() => window.lightshop.loadExample('refocus'));
  const before = await settled(() => ({ frames: window.lightshop.framesDrawn, digest: window.lightshopTest.canvasDigest() }));
  const source = await page.evaluate(() => window.lightshop.editor.state.doc.toString());
  const lines = source.split('\n');
  const errorLine = lines.findIndex((l) => l.includes('LiSampleLF'));
  const column = lines[errorLine].indexOf('LiSampleLF');
  // The time from the keystroke to the underline in the editor, measured in the page; the median
  // of five tries (a keystroke, then undo), so that one stall of a loaded machine does not decide.
  const latencies = [];
  let typed;
  let framesBeforeTyping = 0;
  for (let trial = 0; trial < 5; ++trial) {
    framesBeforeTyping = await page.evaluate(() => window.lightshop.framesDrawn);
    await page.evaluate(({ line, character }) => {
      const view = window.lightshop.editor;
      const from = view.state.doc.line(line + 1).from + character;
      window.lightshopTest.typedAt = null;
      window.lightshopTest.underlinedAt = null;
      view.dom.addEventListener('keydown', () => { window.lightshopTest.typedAt ??= performance.now(); }, { capture: true, once: true });
      const observer = new MutationObserver(() => {
        if (view.dom.querySelector('.cm-lintRange-error') && window.lightshopTest.underlinedAt === null) {
          window.lightshopTest.underlinedAt = performance.now();
          observer.disconnect();
        }
      });
      observer.observe(view.dom, { subtree: true, childList: true, attributes: true });
      view.focus();
      view.dispatch({ selection: { anchor: from, head: from + 2 } });
    }, { line: errorLine, character: column });
    await page.keyboard.type('X'); // LiSampleLF → XSampleLF: an unknown function
    for (let i = 0; i < 100 && !(await page.evaluate(() => window.lightshopTest.underlinedAt)); ++i) await wait(20);
    typed = await page.evaluate(() => ({
      latency: window.lightshopTest.underlinedAt - window.lightshopTest.typedAt,
      diagnostics: window.lightshop.lastDiagnostics.map((d) => ({ line: d.from.line, code: d.code, message: d.message, fixes: d.fixes.length })),
      frames: window.lightshop.framesDrawn,
      digest: window.lightshopTest.canvasDigest(),
      status: document.getElementById('status').textContent,
      compileMs: window.lightshop.compileMs,
    }));
    latencies.push(typed.latency);
    if (trial < 4) {
      await page.evaluate(() => {
        const view = window.lightshop.editor;
        const text = view.state.doc.toString().replace('XSampleLF', 'LiSampleLF');
        view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
        window.lightshop.compileNow();
      });
    }
  }
  latencies.sort((a, b) => a - b);
  const median = latencies[2];
  const first = typed.diagnostics[0];
  check('typing an error shows a diagnostic at its line', !!first && first.line === errorLine && first.code === 'E0201',
        JSON.stringify(typed.diagnostics));
  check('the diagnostic shows within 200 ms of the keystroke (median of 5)', median >= 0 && median <= 200,
        `${latencies.map((l) => l.toFixed(1)).join(', ')} ms`);
  check('the diagnostic offers the did-you-mean fix', !!first && first.fixes > 0);
  check('the last good image is kept while there are errors', typed.frames === framesBeforeTyping && typed.digest === before.digest, typed.status);

  // ---- applying the quick fix (as the lint panel's button does) renders again
  await page.evaluate(() => {
    const d = window.lightshop.lastDiagnostics[0];
    const view = window.lightshop.editor;
    const at = (p) => view.state.doc.line(p.line + 1).from + p.character;
    view.dispatch({ changes: d.fixes[0].edits.map((e) => ({ from: at(e.from), to: at(e.to), insert: e.text })) });
  });
  for (let i = 0; i < 100 && (await page.evaluate((f) => window.lightshop.framesDrawn === f, framesBeforeTyping)); ++i) await wait(20);
  const fixed = await settled(() => ({ frames: window.lightshop.framesDrawn, diagnostics: window.lightshop.lastDiagnostics.length, digest: window.lightshopTest.canvasDigest() }));
  check('fixing it renders', fixed.frames > framesBeforeTyping && fixed.diagnostics === 0 && fixed.digest === before.digest, JSON.stringify(fixed));

  // ---- signature help (ide::signature_help): typing `(` after a library function opens it, `,`
  // moves the active parameter, Escape closes it; the text is undone afterwards
  const sig = await page.evaluate(() => {
    const view = window.lightshop.editor;
    const text = view.state.doc.toString();
    const at = text.indexOf('{') + 1;
    view.focus();
    view.dispatch({ selection: { anchor: at } });
    return { at, length: text.length };
  });
  await page.keyboard.type('\nLiOver(');
  await page.waitForSelector('.ls-signature', { timeout: 2000 }).catch(() => {});
  const opened = await page.evaluate(() => {
    const el = document.querySelector('.ls-signature');
    return el ? { label: el.querySelector('pre').textContent, active: el.querySelector('pre b')?.textContent ?? '' } : null;
  });
  await page.keyboard.type('a, ');
  await page.waitForFunction((first) => document.querySelector('.ls-signature pre b')?.textContent !== first, opened?.active, { timeout: 2000 }).catch(() => {});
  const second = await page.evaluate(() => document.querySelector('.ls-signature pre b')?.textContent ?? '');
  // Escape closes the topmost popup first: the completion list that typing `a` opened, if any.
  for (let i = 0; i < 2 && (await page.evaluate(() => !!document.querySelector('.ls-signature'))); ++i) await page.keyboard.press('Escape');
  const closed = await page.evaluate(() => !document.querySelector('.ls-signature'));
  check('typing `(` after a function shows its signature, the first parameter active',
        !!opened && /\bLiOver\(/.test(opened.label) && opened.active.length > 0 && opened.label.includes(opened.active), JSON.stringify(opened));
  check('typing `,` makes the next parameter active', !!opened && second.length > 0 && second !== opened.active, second);
  check('Escape closes the signature', closed);
  await page.evaluate(({ at, length }) => {
    const view = window.lightshop.editor;
    view.dispatch({ changes: { from: at, to: at + view.state.doc.length - length, insert: '' } });
    window.lightshop.compileNow();
  }, sig);
  const restored = await settled(() => ({ diagnostics: window.lightshop.lastDiagnostics.length, digest: window.lightshopTest.canvasDigest() }));
  check('the program renders again once the typing is undone', restored.diagnostics === 0 && restored.digest === before.digest, JSON.stringify(restored));

  // ---- a control changes the image
  const control = page.locator('input[data-uniform="stepSizeX"]');
  await control.fill('0.5');
  await control.dispatchEvent('input');
  const controlled = await settled(() => window.lightshopTest.canvasDigest());
  check('a uniform control changes the image', controlled !== fixed.digest);

  // ---- the controls read the program's design metadata, as lsc --interface reports it
  // (docs/language.md): relight's weights have min/max/step/label, its tints widget = "color";
  // the toy's `tint` is an LtColor; a `widget = "number"` with min and max stays a number field.
  const controlsOf = () => page.evaluate(() => [...document.querySelectorAll('#controls input')].map((i) => ({
    uniform: i.dataset.uniform, type: i.type, min: i.min, max: i.max, step: i.step, value: i.value,
    label: i.closest('label').querySelector('span').textContent,
  })));
  await page.evaluate(() => window.lightshop.loadExample('relight'));
  const relight = Object.fromEntries((await controlsOf()).map((c) => [c.uniform, c]));
  const weight = relight.keyWeight;
  check('a uniform with min, max and step is a slider with them and its label',
        weight?.type === 'range' && weight.min === '0' && weight.max === '2' && weight.step === '0.01' && weight.label === 'Key light', JSON.stringify(weight));
  const keyColor = await page.evaluate(() => [...window.lightshop.renderer.uniformValue('keyColor')]
    .map((x) => Math.round(x * 255).toString(16).padStart(2, '0')).join(''));
  check('widget = "color" on an LtVec3 is a colour picker showing its value', relight.keyColor?.type === 'color' && relight.keyColor.label === 'Key colour' &&
        relight.keyColor.value === `#${keyColor}`, JSON.stringify({ control: relight.keyColor, value: keyColor }));
  const relightDigest = await settled(() => window.lightshopTest.canvasDigest());
  await page.evaluate(() => {
    const slider = document.querySelector('input[data-uniform="keyWeight"]');
    slider.value = '0.3';
    slider.dispatchEvent(new Event('input'));
  });
  const slid = await settled(() => ({ digest: window.lightshopTest.canvasDigest(), value: [...window.lightshop.renderer.uniformValue('keyWeight')] }));
  check('moving the slider sets the uniform and changes the image', slid.digest !== relightDigest && Math.abs(slid.value[0] - 0.3) < 1e-6, JSON.stringify(slid.value));
  await page.evaluate(() => window.lightshop.loadExample('toy'));
  const tint = (await controlsOf()).find((c) => c.uniform === 'tint');
  check('an LtColor uniform is a colour picker (straight colour of its premultiplied value)', tint?.type === 'color' && tint.value === '#ff8080', JSON.stringify(tint));
  await page.evaluate(() => {
    const view = window.lightshop.editor;
    const text = view.state.doc.toString().replace(/uniform LtColor tint = [^;]*;/,
      'uniform LtColor tint = LtVec4(1, 0.5, 0.5, 1);\nuniform LtFloat gain = 1 [[float min = 0, float max = 4, string widget = "number", string help = "Brightness"]];');
    view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
    window.lightshop.compileNow();
  });
  const gain = (await controlsOf()).find((c) => c.uniform === 'gain');
  check('widget = "number" with min and max is a number field bounded by them', gain?.type === 'number' && gain.min === '0' && gain.max === '4', JSON.stringify(gain));
  await page.evaluate(() => window.lightshop.loadExample('refocus'));
  await page.evaluate(() => {
    const input = document.querySelector('input[data-uniform="stepSizeX"]');
    input.value = '0.5';
    input.dispatchEvent(new Event('input'));
  });

  // ---- drag and drop: an .lsf loads; a corrupt .lsf and a bad manifest give a readable error
  const drop = (files) => page.evaluate(async (list) => {
    const transfer = new DataTransfer();
    for (const f of list) transfer.items.add(new File([Uint8Array.from(atob(f.data), (c) => c.charCodeAt(0))], f.name));
    window.lightshop.errors.length = 0;
    const previous = document.getElementById('dropped').textContent;
    document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    for (let i = 0; i < 200; ++i) {
      await new Promise((r) => setTimeout(r, 20));
      if (window.lightshop.errors.length || document.getElementById('dropped').textContent !== previous) break;
    }
    await window.lightshop.settled();
    const box = document.getElementById('error');
    return { error: box.hidden ? '' : box.textContent, dropped: document.getElementById('dropped').textContent, digest: window.lightshopTest.canvasDigest() };
  }, files);
  const statue = fs.readFileSync(path.join(site, 'examples/toy/data/statue.lsf'));
  const dropped = await drop([{ name: 'statue.lsf', data: statue.toString('base64') }]);
  check('a dropped .lsf loads and renders', dropped.error === '' && dropped.dropped.includes('statue.lsf') && dropped.digest !== controlled,
        JSON.stringify(dropped));
  // A folder of views with its lightfield.toml, and a Looking Glass quilt, each made by lsfield;
  // each must render as the same light field packed by lsfield into an .lsf does (the page's
  // folder and quilt readers against the light-field library's importers).
  const made = path.join(out, 'dropped');
  fs.rmSync(made, { recursive: true, force: true });
  fs.mkdirSync(made, { recursive: true });
  await spawnChecked(lsfield, ['synth', 'flower', '--views', '5x5', '--size', '48x48', '--samples', '1', '-o', path.join(made, 'flowers')]);
  await spawnChecked(lsfield, ['pack', path.join(made, 'flowers'), '-o', path.join(made, 'flowers.lsf'), '--encoding', 'rgba8']);
  const folderFiles = fs.readdirSync(path.join(made, 'flowers')).map((f) => ({ name: f, data: fs.readFileSync(path.join(made, 'flowers', f)).toString('base64') }));
  const packed = await drop([{ name: 'flowers.lsf', data: fs.readFileSync(path.join(made, 'flowers.lsf')).toString('base64') }]);
  await settled(() => window.lightshopTest.keepFrame());
  const folder = await drop([folderFiles.find((f) => f.name === 'lightfield.toml'), ...folderFiles.filter((f) => f.name !== 'lightfield.toml')]);
  const folderDifference = await settled(() => window.lightshopTest.maxDifferenceFromKept());
  check('a dropped folder of views with its lightfield.toml loads', folder.error === '' && /5×5 views of 48×48/.test(folder.dropped) && packed.error === '',
        JSON.stringify({ folder, packed: packed.error }));
  check('the dropped folder renders as its packed .lsf does', folderDifference < 1e-6, `max |difference| ${folderDifference}`);
  await spawnChecked(lsfield, ['export', 'quilt', path.join(made, 'flowers'), '-o', path.join(made, 'flowers.png'), '--grid', '5x1']);
  const quiltName = fs.readdirSync(made).find((f) => /_qs\d+x\d+a[0-9.]+\.png$/.test(f));
  await spawnChecked(lsfield, ['import', 'quilt', path.join(made, quiltName), '-o', path.join(made, 'quilt-views')]);
  await spawnChecked(lsfield, ['pack', path.join(made, 'quilt-views'), '-o', path.join(made, 'quilt.lsf'), '--encoding', 'rgba8']);
  const quiltPacked = await drop([{ name: 'quilt.lsf', data: fs.readFileSync(path.join(made, 'quilt.lsf')).toString('base64') }]);
  await settled(() => window.lightshopTest.keepFrame());
  const quilt = await drop([{ name: quiltName, data: fs.readFileSync(path.join(made, quiltName)).toString('base64') }]);
  const quiltDifference = await settled(() => window.lightshopTest.maxDifferenceFromKept());
  check('a dropped Looking Glass quilt loads', quilt.error === '' && /5×1 views of 48×48/.test(quilt.dropped) && quiltPacked.error === '',
        JSON.stringify({ quilt, quiltName, packed: quiltPacked.error }));
  check('the dropped quilt renders as lsfield import quilt reads it (its recorded geometry)', quiltDifference < 1e-6, `max |difference| ${quiltDifference}`);
  // The same quilt without LightShop's geometry attribute: both take the convention (the view cone).
  const png = fs.readFileSync(path.join(made, quiltName));
  const chunks = [png.subarray(0, 8)];
  for (let at = 8; at < png.length;) {
    const length = png.readUInt32BE(at);
    const chunk = png.subarray(at, at + 12 + length);
    if (!(chunk.toString('latin1', 4, 8) === 'tEXt' && chunk.toString('latin1', 8, 8 + 23) === 'LightShop:QuiltGeometry')) chunks.push(chunk);
    at += 12 + length;
  }
  const plainName = quiltName.replace(/^flowers/, 'plain');
  fs.writeFileSync(path.join(made, plainName), Buffer.concat(chunks));
  await spawnChecked(lsfield, ['import', 'quilt', path.join(made, plainName), '-o', path.join(made, 'plain-views')]);
  await spawnChecked(lsfield, ['pack', path.join(made, 'plain-views'), '-o', path.join(made, 'plain.lsf'), '--encoding', 'rgba8']);
  await drop([{ name: 'plain.lsf', data: fs.readFileSync(path.join(made, 'plain.lsf')).toString('base64') }]);
  await settled(() => window.lightshopTest.keepFrame());
  const plain = await drop([{ name: plainName, data: fs.readFileSync(path.join(made, plainName)).toString('base64') }]);
  const plainDifference = await settled(() => window.lightshopTest.maxDifferenceFromKept());
  check('a quilt without recorded geometry renders as lsfield import quilt reads it (the view cone)', plain.error === '' && plainDifference < 1e-6,
        `${plain.error} max |difference| ${plainDifference}`);
  // A folder whose manifest is fine but one view is no image.
  const brokenView = folderFiles.map((f) => (f === folderFiles.find((g) => g.name.endsWith('.png')) ? { name: f.name, data: Buffer.from('not a png').toString('base64') } : f));
  const badFolder = await drop([brokenView.find((f) => f.name === 'lightfield.toml'), ...brokenView.filter((f) => f.name !== 'lightfield.toml')]);
  check('a folder with a view that is no image gives a readable error naming it', /\.png: not an image/.test(badFolder.error), badFolder.error);
  await drop([{ name: 'statue.lsf', data: statue.toString('base64') }]);

  const truncated = await drop([{ name: 'broken.lsf', data: statue.subarray(0, 5000).toString('base64') }]);
  check('a truncated .lsf gives a readable error', /broken\.lsf: .*truncated/.test(truncated.error), truncated.error);
  const garbage = await drop([{ name: 'noise.lsf', data: Buffer.from('this is not a light field at all, but it is long enough'.repeat(4)).toString('base64') }]);
  check('a file that is no .lsf gives a readable error', /noise\.lsf: not a packed light field/.test(garbage.error), garbage.error);
  const manifest = await drop([{ name: 'lightfield.toml', data: Buffer.from('views = [4, "x"]\nimages = "v{index}.png"\n').toString('base64') }]);
  check('a bad manifest gives a readable error naming the file', /lightfield\.toml/.test(manifest.error) && manifest.error.length > 20, manifest.error);
  check('the page is still there after the bad files', (await settled(() => window.lightshopTest.canvasDigest())) === dropped.digest);

  // ---- a share link carries the program
  await page.evaluate(() => window.lightshop.share());
  const link = await page.evaluate(() => document.getElementById('share-url').value);
  const shared = await context.newPage();
  await shared.goto(link);
  await shared.evaluate(() => window.lightshop.ready);
  const sharedText = await shared.evaluate(() => window.lightshop.editor.state.doc.toString());
  const ownText = await page.evaluate(() => window.lightshop.editor.state.doc.toString());
  check('a share link opens the same program', sharedText === ownText && link.includes('program='));
  await shared.close();

  check('no console errors or uncaught exceptions', problems.length === 0, problems.join('; '));
});
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
