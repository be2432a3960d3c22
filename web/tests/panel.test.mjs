// The page's panel render (docs/web.md, "Panel render") in headless Chromium against
// `lsrender --display` of the same scene, program and calibration (EGL on Mesa's llvmpipe, the
// independent implementation): the calibration loaded through the page's file input and parsed by
// the runtime's parser in WebAssembly, the program compiled with display rays, the panel drawn in
// three subpixel passes. A bad calibration is refused with lsrender's own words.
// usage: node panel.test.mjs SITE LSRENDER CALIBRATION SCENE PROGRAM OUT
import fs from 'node:fs';
import path from 'node:path';
import { openPage, psnrInPage, spawnChecked, spawnOutput, withBrowser } from './harness.mjs';

// dB over RGB(A) of every pixel, docs/web.md "Panel render": both renders shade every subpixel
// along its own ray; they differ where a subpixel's view lies within float rounding of a
// lenticule's edge (fract() there picks the first or the last view) and by the two GPUs' rounding.
const kMinPsnr = 40;
// The ordinary render of the same scene is no panel: it must match the panel far worse.
const kControlMargin = 8;

const [site, lsrender, calibrationFile, sceneFile, programFile, out] = process.argv.slice(2);
if (!out) {
  console.error('usage: node panel.test.mjs SITE LSRENDER CALIBRATION SCENE PROGRAM OUT');
  process.exit(2);
}
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
let passed = 0, failed = 0;
const check = (name, ok, detail = '') => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` — ${detail}` : ''}`);
  ok ? ++passed : ++failed;
};

const calibration = JSON.parse(fs.readFileSync(calibrationFile, 'utf8'));
const W = calibration.screenW.value, H = calibration.screenH.value;
const reference = path.join(out, 'panel.lsrender.png');
await spawnChecked(lsrender, [sceneFile, programFile, '--display', calibrationFile, '-q', '-o', reference]);
const ordinary = path.join(out, 'ordinary.lsrender.png');
await spawnChecked(lsrender, [sceneFile, programFile, '--size', `${W}x${H}`, '-q', '-o', ordinary]);

// Calibrations lsrender refuses (R0109), each written to a file of its own.
const bad = {
  'zero-pitch.json': { ...calibration, pitch: { value: 0 } },
  'no-slope.json': Object.fromEntries(Object.entries(calibration).filter(([k]) => k !== 'slope')),
  'half-pixel.json': { ...calibration, screenW: { value: 64.5 } },
};
for (const [name, value] of Object.entries(bad)) fs.writeFileSync(path.join(out, name), JSON.stringify(value, null, 2));
fs.writeFileSync(path.join(out, 'syntax.json'), '{\n  "pitch": {"value": 10.0},\n  "slope" {"value": -5}\n}\n');
bad['syntax.json'] = null;

await withBrowser(site, async ({ url, context }) => {
  const { page, problems } = await openPage(context, url);
  await page.evaluate(psnrInPage);
  await page.waitForFunction(() => window.lightshop.framesDrawn > 0, null, { timeout: 120000 });
  // The scene and the program, as a user types them.
  await page.evaluate(async ({ scene, program }) => {
    const lightshop = window.lightshop;
    lightshop.sceneToml = scene;
    lightshop.orbit = { yaw: 0, pitch: 0, zoom: 1 };
    lightshop.focalDistance = null;
    lightshop.renderer.clearLightFields();
    lightshop.kinds = {};
    lightshop.updateScene();
    lightshop.fillDropTargets();
    lightshop.editor.dispatch({ changes: { from: 0, to: lightshop.editor.state.doc.length, insert: program } });
    lightshop.compileNow();
    await lightshop.settled();
  }, { scene: fs.readFileSync(sceneFile, 'utf8'), program: fs.readFileSync(programFile, 'utf8') });
  const compare = (file) => page.evaluate((b64) => window.lightshopTest.compareWith(b64), fs.readFileSync(file).toString('base64'));

  // The calibration through the page's own file input, as a user picks it.
  const before = await page.evaluate(() => [window.lightshop.width, window.lightshop.height]);
  await page.setInputFiles('#open-calibration', calibrationFile);
  await page.waitForFunction(() => window.lightshop.panel, null, { timeout: 60000 });
  await page.evaluate(() => window.lightshop.settled());
  const state = await page.evaluate(() => ({
    width: window.lightshop.width, height: window.lightshop.height,
    canvas: [document.getElementById('view').width, document.getElementById('view').height],
    checked: document.getElementById('panel').checked, name: document.getElementById('panel-name').textContent,
    errors: window.lightshop.errors.slice(), diagnostics: window.lightshop.lastDiagnostics.length,
  }));
  check('the calibration loads and the canvas takes the panel\'s size',
        state.width === W && state.height === H && state.canvas.join() === `${W},${H}` && state.checked &&
        state.errors.length === 0 && state.diagnostics === 0, JSON.stringify(state));
  check('the page names the display', state.name.includes(calibration.serial), state.name);
  const panel = await compare(reference);
  check(`the page's panel matches lsrender --display (PSNR ≥ ${kMinPsnr} dB)`, panel.psnr >= kMinPsnr,
        `PSNR ${panel.psnr.toFixed?.(2) ?? panel.psnr} dB; ${JSON.stringify(panel.difference ?? panel.size)}`);
  const control = await compare(ordinary);
  check(`the ordinary render matches it far worse (≥ ${kControlMargin} dB less)`, control.psnr <= panel.psnr - kControlMargin,
        `PSNR ${control.psnr.toFixed?.(2) ?? control.psnr} dB`);
  await page.locator('#side').screenshot({ path: path.join(out, 'page-panel.png') });

  // Unticked, the ordinary view at the size it had; ticked again, the panel.
  await page.uncheck('#panel');
  await page.evaluate(() => window.lightshop.settled());
  const back = await page.evaluate(() => ({ size: [window.lightshop.width, window.lightshop.height], panel: window.lightshop.panel,
                                            display: window.lightshop.renderer.display }));
  check('unticking Panel shows the ordinary view at the size before', !back.panel && back.display === null &&
        back.size.join() === before.join(), JSON.stringify(back));
  await page.check('#panel');
  await page.evaluate(() => window.lightshop.settled());
  const again = await compare(reference);
  check('ticking it again shows the same panel', again.psnr >= kMinPsnr, `PSNR ${again.psnr}`);

  // A calibration lsrender refuses, the page refuses with the same line, and keeps the panel it had.
  for (const name of Object.keys(bad)) {
    const file = path.join(out, name);
    const native = await spawnOutput(lsrender, [sceneFile, programFile, '--display', file, '-q', '-o', path.join(out, 'never.png')]);
    const shown = await page.evaluate(({ text, file }) => {
      const lightshop = window.lightshop;
      lightshop.errors = [];
      const loaded = lightshop.loadCalibration(text, file);
      return { loaded, errors: lightshop.errors.slice(), panel: lightshop.panel, width: lightshop.width };
    }, { text: fs.readFileSync(file, 'utf8'), file });
    const line = native.stderr.trim().split('\n')[0];
    check(`${name}: refused as lsrender refuses it (exit ${native.code})`,
          native.code === 1 && line.includes('error[R0109]') && !shown.loaded && shown.errors[0] === line &&
          shown.panel && shown.width === W && !fs.existsSync(path.join(out, 'never.png')),
          `lsrender: ${line} | page: ${shown.errors[0]}`);
  }
  const big = await page.evaluate(() => {
    const lightshop = window.lightshop;
    lightshop.errors = [];
    lightshop.loadCalibration(' '.repeat((1 << 20) + 1), 'big.json');
    return lightshop.errors.slice();
  });
  check('a calibration over 1 MiB is refused (R0202)', big[0]?.startsWith('big.json: error[R0202]: is too large'), big.join('; '));
  check('no console errors or exceptions', problems.length === 0, problems.join('; '));
});
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
