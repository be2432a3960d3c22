// The playground in a real browser (headless Chromium, WebGL2 in SwiftShader), against lsrender
// (EGL on Mesa's llvmpipe) as the independent implementation.
// usage: node browser.test.mjs SITE LSRENDER OUT   (SITE: build/web from scripts/web.sh)
import fs from 'node:fs';
import path from 'node:path';
import { openPage, spawnChecked, withBrowser } from './harness.mjs';

const [site, lsrender, out] = process.argv.slice(2);
if (!site || !lsrender || !out) {
  console.error('usage: node browser.test.mjs SITE LSRENDER OUT');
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

// PSNR (dB) of two straight-alpha sRGB8 images, each first composited over black so that the
// colour of nearly transparent pixels (which un-premultiplication amplifies) weighs as it shows.
const psnrInPage = `
  window.lightshopTest = {
    overBlack(rgba) {
      const out = new Float64Array(rgba.length);
      const lin = (c) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
      const enc = (l) => (l <= 0.0031308 ? l * 12.92 : 1.055 * Math.pow(l, 1 / 2.4) - 0.055) * 255;
      for (let i = 0; i < rgba.length; i += 4) {
        const a = rgba[i + 3] / 255;
        for (let k = 0; k < 3; ++k) out[i + k] = enc(lin(rgba[i + k] / 255) * a);
        out[i + 3] = rgba[i + 3];
      }
      return out;
    },
    psnr(a, b) {
      const x = this.overBlack(a), y = this.overBlack(b);
      let se = 0;
      for (let i = 0; i < x.length; ++i) se += (x[i] - y[i]) ** 2;
      const mse = se / x.length;
      return mse === 0 ? Infinity : 10 * Math.log10((255 * 255) / mse);
    },
    async compareWith(pngBase64) {
      const page = window.lightshop;
      const bytes = Uint8Array.from(atob(pngBase64), (c) => c.charCodeAt(0));
      const ref = await page.decodeImage(new Blob([bytes], { type: 'image/png' }), 'reference.png');
      const frame = page.renderer.readBack();
      if (ref.width !== frame.width || ref.height !== frame.height) return { psnr: -1, size: [ref.width, ref.height, frame.width, frame.height] };
      const { encodeStraightSrgb8 } = page.modules;
      return { psnr: this.psnr(encodeStraightSrgb8(frame.rgba), ref.rgba) };
    },
    canvasDigest() {
      const frame = window.lightshop.renderer.readBack().rgba;
      let h = 0;
      for (let i = 0; i < frame.length; i += 7) h = (h * 31 + Math.round(frame[i] * 4096)) | 0;
      return h;
    },
  };`;

await withBrowser(site, async ({ url, context }) => {
  const { page, problems } = await openPage(context, url);
  await page.evaluate(psnrInPage);

  // ---- every example renders and matches lsrender's image of the same scene
  // lsrender renders LiTime() = 0 unless told otherwise.
  await page.evaluate(() => { window.lightshop.fixedTime = 0; });
  const examples = await page.evaluate(() => window.lightshop.examples);
  for (const e of examples) {
    await page.evaluate((id) => window.lightshop.loadExample(id), e.id);
    const state = await page.evaluate(() => ({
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
    check(`example ${e.id} matches lsrender (PSNR ≥ ${kMinPsnr} dB)`, result.psnr >= kMinPsnr, `PSNR ${result.psnr.toFixed ? result.psnr.toFixed(1) : result.psnr} dB`);
  }

  // ---- the page as a person sees it, for the README
  await page.evaluate(() => window.lightshop.loadExample('toy'));
  await page.screenshot({ path: path.join(out, 'playground.png') });

  // ---- typing an error shows a diagnostic at its line, soon, and keeps the last image
  await page.evaluate(() => window.lightshop.loadExample('refocus'));
  const before = await page.evaluate(() => ({ frames: window.lightshop.framesDrawn, digest: window.lightshopTest.canvasDigest() }));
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
  const fixed = await page.evaluate(() => ({ frames: window.lightshop.framesDrawn, diagnostics: window.lightshop.lastDiagnostics.length, digest: window.lightshopTest.canvasDigest() }));
  check('fixing it renders', fixed.frames > framesBeforeTyping && fixed.diagnostics === 0 && fixed.digest === before.digest, JSON.stringify(fixed));

  // ---- a control changes the image
  const control = page.locator('input[data-uniform="stepSizeX"]');
  await control.fill('0.5');
  await control.dispatchEvent('input');
  const controlled = await page.evaluate(() => window.lightshopTest.canvasDigest());
  check('a uniform control changes the image', controlled !== fixed.digest);

  // ---- drag and drop: an .lsf loads; a corrupt .lsf and a bad manifest give a readable error
  const drop = (files) => page.evaluate(async (list) => {
    const transfer = new DataTransfer();
    for (const f of list) transfer.items.add(new File([Uint8Array.from(atob(f.data), (c) => c.charCodeAt(0))], f.name));
    window.lightshop.errors.length = 0;
    document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    for (let i = 0; i < 200; ++i) {
      await new Promise((r) => setTimeout(r, 20));
      if (window.lightshop.errors.length || document.getElementById('dropped').textContent.includes(list[0].name)) break;
    }
    const box = document.getElementById('error');
    return { error: box.hidden ? '' : box.textContent, dropped: document.getElementById('dropped').textContent, digest: window.lightshopTest.canvasDigest() };
  }, files);
  const statue = fs.readFileSync(path.join(site, 'examples/toy/data/statue.lsf'));
  const dropped = await drop([{ name: 'statue.lsf', data: statue.toString('base64') }]);
  check('a dropped .lsf loads and renders', dropped.error === '' && dropped.dropped.includes('statue.lsf') && dropped.digest !== controlled,
        JSON.stringify(dropped));
  const truncated = await drop([{ name: 'broken.lsf', data: statue.subarray(0, 5000).toString('base64') }]);
  check('a truncated .lsf gives a readable error', /broken\.lsf: .*truncated/.test(truncated.error), truncated.error);
  const garbage = await drop([{ name: 'noise.lsf', data: Buffer.from('this is not a light field at all, but it is long enough'.repeat(4)).toString('base64') }]);
  check('a file that is no .lsf gives a readable error', /noise\.lsf: not a packed light field/.test(garbage.error), garbage.error);
  const manifest = await drop([{ name: 'lightfield.toml', data: Buffer.from('views = [4, "x"]\nimages = "v{index}.png"\n').toString('base64') }]);
  check('a bad manifest gives a readable error naming the file', /lightfield\.toml/.test(manifest.error) && manifest.error.length > 20, manifest.error);
  check('the page is still there after the bad files', (await page.evaluate(() => window.lightshopTest.canvasDigest())) === dropped.digest);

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
