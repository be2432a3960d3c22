// Click to focus in the page and depth in its programs (docs/web.md, "Click to focus"), in
// headless Chromium, on `lsfield synth refocus`, whose exact depth puts three cards at z = -0.7,
// -1.0 and -1.6: 2.7, 3.0 and 3.6 along the axis of a camera at z = 2 looking down -z (the scene
// of the live window's test, LiveWindow.ClickToFocus). Shift+click sets the focal distance to the
// card seen there; a burst of clicks sent without waiting for frames ends at the last card's; a
// program reading LiSampleDepth draws the depth the click found; lsrender --focus-at agrees.
// usage: node focus.test.mjs SITE LSFIELD LSRENDER OUT   (SITE: build/web from scripts/web.sh)
import fs from 'node:fs';
import path from 'node:path';
import { openPage, spawnChecked, withBrowser } from './harness.mjs';

const [site, lsfield, lsrender, out] = process.argv.slice(2);
if (!site || !lsfield || !lsrender || !out) {
  console.error('usage: node focus.test.mjs SITE LSFIELD LSRENDER OUT');
  process.exit(2);
}
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
let passed = 0, failed = 0;
const check = (name, ok, detail = '') => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` — ${detail}` : ''}`);
  ok ? ++passed : ++failed;
};
const near = (a, b, tolerance) => typeof a === 'number' && Math.abs(a - b) <= tolerance;

const kSize = 96;
const kScene = `[[camera]]
name = "cam"
position = [0.0, 0.0, 2.0]
lower_left = [-0.2, -0.2, 1.0]
right = [0.4, 0.0, 0.0]
up = [0.0, 0.4, 0.0]
lens_width = 0.2
lens_height = 0.2
focal_distance = 1.0

[[lightfield]]
name = "lf"
path = "cards.lsf"
`;
const kProgram = 'LtColor main(LtVec2 p) { return LiSampleLF(lf, LiGetRay(0, p, LtVec2(0.0))); }\n';
// The depth along the centre ray, a tenth of it in every channel.
const kDepthProgram = 'LtColor main(LtVec2 p) {\n  LtFloat d = LiSampleDepth(lf, LiGetRay(0, p, LtVec2(0.0)));\n' +
  '  return LtVec4(d * 0.1, d * 0.1, d * 0.1, 1.0);\n}\n';

await spawnChecked(lsfield, ['synth', 'refocus', '--views', '5x5', '--size', '64x64', '-q', '-o', path.join(out, 'cards.lsf')]);
fs.writeFileSync(path.join(out, 'scene.toml'), kScene);
fs.writeFileSync(path.join(out, 's.lsl'), kProgram);

await withBrowser(site, async ({ url, context }) => {
  const { page, problems } = await openPage(context, url);
  await page.waitForFunction(() => window.lightshop.framesDrawn > 0, null, { timeout: 120000 });
  // The scene, the program and the light field, as a user drops them.
  const cards = fs.readFileSync(path.join(out, 'cards.lsf')).toString('base64');
  await page.evaluate(async ({ scene, program, cards, size }) => {
    const lightshop = window.lightshop;
    lightshop.width = lightshop.height = size;
    lightshop.sceneToml = scene;
    lightshop.orbit = { yaw: 0, pitch: 0, zoom: 1 };
    lightshop.focalDistance = null;
    lightshop.renderer.clearLightFields();
    lightshop.kinds = {};
    lightshop.updateScene();
    lightshop.fillDropTargets();
    const bytes = Uint8Array.from(atob(cards), (c) => c.charCodeAt(0));
    await lightshop.dropFiles([{ path: 'cards.lsf', file: new File([bytes], 'cards.lsf') }]);
    lightshop.editor.dispatch({ changes: { from: 0, to: lightshop.editor.state.doc.length, insert: program } });
    lightshop.compileNow();
    await lightshop.settled();
  }, { scene: kScene, program: kProgram, cards, size: kSize });
  const state = () => page.evaluate(() => ({
    focus: window.lightshop.focus,
    shown: (window.lightshop.renderer.viewCamera ?? window.lightshop.scene.cameras[0]).focalDistance,
    status: document.getElementById('status').textContent,
    errors: window.lightshop.errors.slice(),
  }));
  let s = await state();
  check('the scene and the light field load', near(s.shown, 1, 1e-9) && s.focus === null, JSON.stringify(s));

  // The screen point of the middle of output pixel (x, y), from the lower left.
  const rect = await page.evaluate(() => { const r = document.getElementById('view').getBoundingClientRect(); return { x: r.left, y: r.top, w: r.width, h: r.height }; });
  const at = (x, y) => [rect.x + ((x + 0.5) / kSize) * rect.w, rect.y + ((kSize - 1 - y + 0.5) / kSize) * rect.h];
  const click = async (x, y) => { const [cx, cy] = at(x, y); await page.mouse.click(cx, cy); };

  await page.keyboard.down('Shift');
  await click(48, 48);
  await page.keyboard.up('Shift');
  s = await state();
  check('Shift+click on the middle card focuses at 3', near(s.shown, 3, 1e-3) && s.focus?.pixel?.join() === '48,48', JSON.stringify(s));
  check('the status line says where it focused', s.status.startsWith('focused at pixel (48, 48): depth '), s.status);
  const middleDepth = s.focus?.depth;

  // The depth in a program: LiSampleDepth on the GPU at the clicked pixel is the depth the click
  // found there.
  const drawn = await page.evaluate(async ({ program, size }) => {
    const lightshop = window.lightshop;
    lightshop.editor.dispatch({ changes: { from: 0, to: lightshop.editor.state.doc.length, insert: program } });
    lightshop.compileNow();
    await lightshop.settled();
    const frame = lightshop.renderer.readBack();
    const row = size - 1 - 48;
    return { value: frame.rgba[(row * size + 48) * 4] * 10, errors: lightshop.errors.slice(), diagnostics: lightshop.lastDiagnostics.length };
  }, { program: kDepthProgram, size: kSize });
  check('a program reading LiSampleDepth draws in the page', drawn.diagnostics === 0 && !drawn.errors.some((e) => e.includes('R0008')), JSON.stringify(drawn));
  check('LiSampleDepth at the pixel is the depth the click found', near(drawn.value, middleDepth, 2e-3), `${drawn.value} vs ${middleDepth}`);
  await page.evaluate(async (program) => {
    const lightshop = window.lightshop;
    lightshop.editor.dispatch({ changes: { from: 0, to: lightshop.editor.state.doc.length, insert: program } });
    lightshop.compileNow();
    await lightshop.settled();
  }, kProgram);

  // A burst: the near card, the far card, nothing, then a plain click, no frame waited for.
  await page.keyboard.down('Shift');
  await click(11, 83);
  await click(88, 11);
  await click(95, 95);
  await page.keyboard.up('Shift');
  await click(11, 83);
  s = await state();
  check('a burst ends at the last card\'s depth (3.6)', near(s.shown, 3.6, 1e-3) && s.focus?.pixel?.join() === '88,11', JSON.stringify(s));
  check('a click over nothing leaves the focus', s.status.includes('nothing with depth at pixel (95, 95)'), s.status);
  await page.evaluate(() => window.lightshop.settled());
  s = await state();
  check('the frames after the burst keep it', near(s.shown, 3.6, 1e-3), JSON.stringify(s));

  // The native render focuses there at the same distance (one definition: the runtime's).
  const native = await spawnChecked(lsrender, [path.join(out, 'scene.toml'), path.join(out, 's.lsl'), '--size', `${kSize}x${kSize}`,
                                               '--focus-at', '88,11', '-o', path.join(out, 'f.png')]);
  const f = native.indexOf('focal distance ');
  const nativeDistance = f >= 0 ? Number.parseFloat(native.slice(f + 15)) : NaN;
  check('lsrender --focus-at sets the same distance', near(nativeDistance, s.focus?.distance, 1e-5), `${nativeDistance} vs ${s.focus?.distance}`);

  await page.keyboard.down('Shift');
  await click(11, 83);
  await page.keyboard.up('Shift');
  s = await state();
  check('the near card focuses at 2.7', near(s.shown, 2.7, 1e-3), JSON.stringify(s));
  // Two Shift+clicks in a row at one place are a double-click too: they focus, not reset.
  await page.keyboard.down('Shift');
  { const [cx, cy] = at(48, 48); await page.mouse.dblclick(cx, cy); }
  await page.keyboard.up('Shift');
  s = await state();
  check('a Shift+double-click focuses and does not reset', near(s.shown, 3, 1e-3), JSON.stringify(s));

  // A light field without depth (the same file as version 1, its depth plane cut off) under a
  // program that reads depth is R0008, as lsrender says; a negative depth is refused as the
  // library refuses it (LF603's message).
  const bytes = fs.readFileSync(path.join(out, 'cards.lsf'));
  const payloadEnd = Number(bytes.readBigUInt64LE(40) + bytes.readBigUInt64LE(48));
  const depthOffset = Number(bytes.readBigUInt64LE(88));
  const v1 = Buffer.from(bytes.subarray(0, payloadEnd));
  v1.writeUInt32LE(1, 8);
  v1.writeBigUInt64LE(BigInt(payloadEnd), 16);
  v1.fill(0, 84, 104);
  const negative = Buffer.from(bytes);
  negative.writeFloatLE(-1, depthOffset + 4 * (3 * 64 + 5));
  const drop = (name, b64, program) => page.evaluate(async ({ name, b64, program }) => {
    const lightshop = window.lightshop;
    lightshop.errors = [];
    const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    try {
      await lightshop.dropFiles([{ path: name, file: new File([data], name) }]);
    } catch (e) {
      lightshop.showError(e);
    }
    lightshop.editor.dispatch({ changes: { from: 0, to: lightshop.editor.state.doc.length, insert: program } });
    lightshop.compileNow();
    return lightshop.errors.slice();
  }, { name, b64, program });
  let errors = await drop('flat.lsf', v1.toString('base64'), kDepthProgram);
  check('a program reading depth on a light field without it is R0008',
        errors.some((e) => e.startsWith('error[R0008]: light field `lf` has no depth, but the program reads its depth')), errors.join('; '));
  errors = await drop('negative.lsf', negative.toString('base64'), kProgram);
  check('a negative depth is refused as the library refuses it',
        errors.some((e) => e.startsWith('negative.lsf[depth]: depth at value 197 is -1.000000: a depth is a distance')), errors.join('; '));
  check('no console errors or exceptions', problems.length === 0, problems.join('; '));
});
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
