// The page plays a scene's tracks (docs/web.md, "Tracks"), in headless Chromium: the [[track]]s
// evaluated in WebAssembly by the scene library's evaluator, frame t of the page against
// `lsrender --time t` and frame N against `lsrender --frames N-N --fps 24`, on a scene whose
// camera orbits, whose light field moves (its transform leaves the identity: the program is
// written again) and whose uniform eases; Pause, Play and the scrubber.
// usage: node tracks.test.mjs SITE LSFIELD LSRENDER OUT   (SITE: build/web from scripts/web.sh)
import fs from 'node:fs';
import path from 'node:path';
import { openPage, psnrInPage, spawnChecked, withBrowser } from './harness.mjs';

const [site, lsfield, lsrender, out] = process.argv.slice(2);
if (!site || !lsfield || !lsrender || !out) {
  console.error('usage: node tracks.test.mjs SITE LSFIELD LSRENDER OUT');
  process.exit(2);
}
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
let passed = 0, failed = 0;
const check = (name, ok, detail = '') => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` — ${detail}` : ''}`);
  ok ? ++passed : ++failed;
};
// dB, docs/web.md "Tracks": both evaluate the tracks by one function and shade the same rays.
const kMinPsnr = 40;
// Two times of the animation must differ by more than this (the comparison sees the tracks).
const kControlMargin = 8;

const kSize = 96;
const kScene = `[[camera]]
name = "cam"
position = [0.0, 0.0, 2.0]
lower_left = [-0.2, -0.2, 1.0]
right = [0.4, 0.0, 0.0]
up = [0.0, 0.4, 0.0]
focal_distance = 1.0

[[lightfield]]
name = "lf"
path = "cards.lsf"

[uniforms]
gain = 1.0

[[track]]
camera = "cam"
path = "orbit"
turns = 0.05
duration = 2.0

[[track]]
lightfield = "lf"
attribute = "translate"
keys = [{time = 0.0, value = [0.0, 0.0, 0.0]}, {time = 2.0, value = [0.15, 0.1, 0.0]}]

[[track]]
uniform = "gain"
interpolation = "smooth"
keys = [{time = 0.0, value = 1.0}, {time = 2.0, value = 0.5}]
`;
const kProgram = 'uniform LtFloat gain = 1.0;\n' +
  'LtColor main(LtVec2 p) { return gain * LiSampleLF(lf, LiGetRay(0, p, LtVec2(0.0))); }\n';

await spawnChecked(lsfield, ['synth', 'refocus', '--views', '5x5', '--size', '64x64', '-q', '-o', path.join(out, 'cards.lsf')]);
fs.writeFileSync(path.join(out, 'scene.toml'), kScene);
fs.writeFileSync(path.join(out, 's.lsl'), kProgram);
const native = async (name, args) => {
  const file = path.join(out, name);
  await spawnChecked(lsrender, [path.join(out, 'scene.toml'), path.join(out, 's.lsl'), '--size', `${kSize}x${kSize}`, '-q',
                                ...args, '-o', file]);
  return file;
};

await withBrowser(site, async ({ url, context }) => {
  const { page, problems } = await openPage(context, url);
  await page.evaluate(psnrInPage);
  await page.waitForFunction(() => window.lightshop.framesDrawn > 0, null, { timeout: 120000 });
  const cards = fs.readFileSync(path.join(out, 'cards.lsf')).toString('base64');
  await page.evaluate(async ({ scene, program, cards, size }) => {
    const lightshop = window.lightshop;
    lightshop.width = lightshop.height = size;
    lightshop.sceneToml = scene;
    lightshop.orbit = { yaw: 0, pitch: 0, zoom: 1 };
    lightshop.focalDistance = null;
    lightshop.renderer.clearLightFields();
    lightshop.kinds = {};
    lightshop.seek(0);
    lightshop.updateScene();
    lightshop.fillDropTargets();
    const bytes = Uint8Array.from(atob(cards), (c) => c.charCodeAt(0));
    await lightshop.dropFiles([{ path: 'cards.lsf', file: new File([bytes], 'cards.lsf') }]);
    lightshop.editor.dispatch({ changes: { from: 0, to: lightshop.editor.state.doc.length, insert: program } });
    lightshop.compileNow();
    await lightshop.settled();
  }, { scene: kScene, program: kProgram, cards, size: kSize });
  const compare = (file) => page.evaluate((b64) => window.lightshopTest.compareWith(b64), fs.readFileSync(file).toString('base64'));
  const shown = () => page.evaluate(() => ({
    time: window.lightshop.renderer.time, trackTime: window.lightshop.trackTime,
    timeline: !document.getElementById('timeline').hidden, play: document.getElementById('play').textContent,
    label: document.getElementById('time').textContent, errors: window.lightshop.errors.slice(),
    diagnostics: window.lightshop.lastDiagnostics.map((d) => d.message),
  }));
  let s = await shown();
  check('the scene with tracks loads and shows its timeline', s.timeline && s.errors.length === 0 && s.diagnostics.length === 0 &&
        s.label.endsWith('of 2.00 s'), JSON.stringify(s));

  // Frame t of the page against lsrender --time t: at 0 (the light field's transform the
  // identity), then past it (a moved light field: the program is written for it again).
  const results = {};
  for (const t of [0, 0.75, 1.6]) {
    await page.evaluate((t) => { window.lightshop.seek(t); return window.lightshop.settled(); }, t);
    s = await shown();
    const r = await compare(await native(`t${t}.png`, ['--time', String(t)]));
    results[t] = r.psnr;
    check(`the page at ${t} s matches lsrender --time ${t} (PSNR ≥ ${kMinPsnr} dB)`,
          r.psnr >= kMinPsnr && s.time === t && s.trackTime === t && s.play === 'Play' && s.errors.length === 0,
          `PSNR ${r.psnr.toFixed?.(2) ?? r.psnr} dB; ${JSON.stringify(r.difference)}; ${JSON.stringify(s)}`);
  }
  // The tracks change the picture: the page at 1.6 s against lsrender at 0 s is far off.
  const still = await compare(path.join(out, 't0.png'));
  check(`the animation moves (1.6 s against 0 s: ≥ ${kControlMargin} dB less)`, still.psnr <= results[1.6] - kControlMargin,
        `PSNR ${still.psnr.toFixed?.(2) ?? still.psnr} dB`);

  // Frame N of lsrender --frames N-N --fps 24 is time N/24; the scrubber shows it.
  const frame = 30;
  await page.evaluate((t) => {
    const scrub = document.getElementById('scrub');
    scrub.value = String(t);
    scrub.dispatchEvent(new Event('input'));
  }, frame / 24);
  await page.evaluate(() => window.lightshop.settled());
  const sequence = path.join(out, 'seq');
  fs.mkdirSync(sequence);
  await spawnChecked(lsrender, [path.join(out, 'scene.toml'), path.join(out, 's.lsl'), '--size', `${kSize}x${kSize}`, '-q',
                                '--frames', `${frame}-${frame}`, '--fps', '24', '-o', path.join(sequence, 'f_%04d.png')]);
  const written = fs.readdirSync(sequence);
  const r = written.length === 1 ? await compare(path.join(sequence, written[0])) : { psnr: -1 };
  s = await shown();
  check(`the scrubber at frame ${frame} (${(frame / 24).toFixed(3)} s) matches lsrender --frames ${frame}-${frame} --fps 24`,
        r.psnr >= kMinPsnr && Math.abs(s.time - frame / 24) < 1e-9, `PSNR ${r.psnr}; ${written.join()}; ${JSON.stringify(s)}`);

  // Play runs the clock on from where it stood; Pause stops it there.
  await page.click('#play');
  await page.waitForFunction(() => window.lightshop.framesDrawn > 0 && window.lightshop.renderer.time !== 1.25, null, { timeout: 60000 });
  s = await shown();
  check('Play runs the tracks on', s.play === 'Pause' && s.trackTime !== null && s.time !== frame / 24, JSON.stringify(s));
  await page.click('#play');
  await page.evaluate(() => window.lightshop.settled());
  const paused = await shown();
  const drawn = await page.evaluate(() => window.lightshop.framesDrawn);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const later = await page.evaluate(() => ({ time: window.lightshop.renderer.time, frames: window.lightshop.framesDrawn }));
  check('Pause holds the time and draws no more frames', paused.play === 'Play' && later.time === paused.time && later.frames === drawn,
        `${JSON.stringify(paused)} then ${JSON.stringify(later)}`);
  check('no console errors or exceptions', problems.length === 0, problems.join('; '));
});
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
