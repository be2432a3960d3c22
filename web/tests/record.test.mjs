// The page's WebM recording (docs/web.md, "Recording"): the Record button in headless Chromium,
// the download read back and parsed here as EBML: a WebM document of the canvas's size whose
// frames' timestamps advance and stay within the time the recording ran.
// usage: node record.test.mjs SITE OUT   (SITE: build/web from scripts/web.sh)
import fs from 'node:fs';
import path from 'node:path';
import { openPage, withBrowser } from './harness.mjs';

const [site, out] = process.argv.slice(2);
if (!site || !out) {
  console.error('usage: node record.test.mjs SITE OUT');
  process.exit(2);
}
fs.mkdirSync(out, { recursive: true });
let passed = 0, failed = 0;
const check = (name, ok, detail = '') => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` — ${detail}` : ''}`);
  ok ? ++passed : ++failed;
};

// EBML, walked linearly: master elements (whose size may be "unknown", as a live recorder writes
// the Segment and its Clusters) are entered, every other element skipped.
const kMasters = new Set([0x18538067, 0x1549a966, 0x1654ae6b, 0xae, 0xe0, 0x1f43b675, 0xa0]);
function vint(buf, at, keepMarker) {
  const first = buf[at];
  let length = 1;
  while (length <= 8 && !(first & (0x80 >> (length - 1)))) ++length;
  if (length > 8) throw new Error(`bad EBML number at ${at}`);
  let value = keepMarker ? first : first & (0xff >> length);
  let allOnes = value === (0xff >> length);
  for (let i = 1; i < length; ++i) {
    value = value * 256 + buf[at + i];
    if (buf[at + i] !== 0xff) allOnes = false;
  }
  return { value, length, unknown: !keepMarker && allOnes };
}
function readUint(buf, at, size) {
  let v = 0;
  for (let i = 0; i < size; ++i) v = v * 256 + buf[at + i];
  return v;
}
function parseWebm(buf) {
  const info = { docType: '', width: 0, height: 0, timecodeScale: 1e6, blocks: [], ebmlHeader: false };
  let at = 0, clusterTime = 0;
  while (at < buf.length) {
    const id = vint(buf, at, true);
    const size = vint(buf, at + id.length, false);
    const data = at + id.length + size.length;
    if (id.value === 0x1a45dfa3) info.ebmlHeader = at === 0;
    if (id.value === 0x1a45dfa3 || kMasters.has(id.value)) {  // enter
      at = data;
      continue;
    }
    if (size.unknown || data + size.value > buf.length) break;
    if (id.value === 0x4282) info.docType = buf.subarray(data, data + size.value).toString('latin1');
    else if (id.value === 0xb0) info.width = readUint(buf, data, size.value);
    else if (id.value === 0xba) info.height = readUint(buf, data, size.value);
    else if (id.value === 0x2ad7b1) info.timecodeScale = readUint(buf, data, size.value);
    else if (id.value === 0xe7) clusterTime = readUint(buf, data, size.value);
    else if (id.value === 0xa3 || id.value === 0xa1) {  // SimpleBlock, Block: track, int16 time
      const track = vint(buf, data, false);
      const relative = buf.readInt16BE(data + track.length);
      info.blocks.push(clusterTime + relative);
    }
    at = data + size.value;
  }
  return info;
}

await withBrowser(site, async ({ url, context }) => {
  const { page, problems } = await openPage(context, url);
  await page.waitForFunction(() => window.lightshop.framesDrawn > 0, null, { timeout: 120000 });
  const size = await page.evaluate(() => {
    const c = document.getElementById('view');
    return { width: c.width, height: c.height };
  });
  const started = Date.now();
  await page.click('#record');
  check('the button says it records', (await page.textContent('#record')) === 'Stop recording');
  // Something moves while it records: an orbit drag across the canvas, then a second at rest.
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 10; ++i) {
    await page.mouse.move(box.x + box.width / 2 + i * 8, box.y + box.height / 2);
    await page.waitForTimeout(50);
  }
  await page.mouse.up();
  await page.waitForTimeout(1000);
  const download = page.waitForEvent('download', { timeout: 60000 });
  await page.click('#record');
  const file = await download;
  const elapsedMs = Date.now() - started;
  const target = path.join(out, file.suggestedFilename());
  await file.saveAs(target);
  check('the download is named for the example', /^lightshop-[a-z0-9-]+\.webm$/.test(file.suggestedFilename()),
        file.suggestedFilename());
  const bytes = fs.readFileSync(target);
  check('the recording is not empty', bytes.length > 1000, `${bytes.length} bytes`);
  const webm = parseWebm(bytes);
  check('it starts with an EBML header', webm.ebmlHeader && bytes.subarray(0, 4).equals(Buffer.from([0x1a, 0x45, 0xdf, 0xa3])));
  check('its document type is webm', webm.docType === 'webm', webm.docType);
  check('its frames are the canvas\'s size', webm.width === size.width && webm.height === size.height,
        `${webm.width}x${webm.height}, canvas ${size.width}x${size.height}`);
  const ms = webm.blocks.map((t) => (t * webm.timecodeScale) / 1e6);
  const last = Math.max(...ms);
  check('it holds several frames', webm.blocks.length >= 3, `${webm.blocks.length} blocks`);
  // Plausible: the frames span some of the recording, and never more than the time it ran.
  check('its frames\' times advance and stay within the recording', last > 0 && last <= elapsedMs + 100,
        `last frame at ${last.toFixed(0)} ms, recorded for ${elapsedMs} ms`);
  check('the button is back', (await page.textContent('#record')) === 'Record WebM');
  check('no errors on the page', problems.length === 0, problems.join('; '));
});
console.log(`${passed} passed, ${failed} failed`);
process.exitCode = failed ? 1 : 0;
