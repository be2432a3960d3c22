// What the browser tests and the benchmarks share: a static server for build/web on a free port
// and Debian's Chromium (headless, software WebGL through SwiftShader) driven by playwright-core.
// Both are always ended, also when a test fails (end() in a finally, and on signals), and so
// are the programs a test runs through spawnChecked.
import { spawn } from 'node:child_process';
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { chromium } from 'playwright-core';

export const kChromium = process.env.LIGHTSHOP_CHROMIUM || '/usr/bin/chromium';

const kTypes = {
  '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.wasm': 'application/wasm', '.json': 'application/json', '.png': 'image/png', '.map': 'application/json',
};

// A static server over `root` on 127.0.0.1, port 0 (the system picks a free one).
export async function serve(site) {
  const root = path.resolve(site);
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://localhost');
    let file = path.normalize(path.join(root, decodeURIComponent(url.pathname)));
    if (!file.startsWith(root)) { res.writeHead(403).end(); return; }
    if (file.endsWith(path.sep)) file = path.join(file, 'index.html');
    fs.readFile(file, (err, data) => {
      if (err) { res.writeHead(404).end('not found'); return; }
      res.writeHead(200, { 'content-type': kTypes[path.extname(file)] || 'application/octet-stream' }).end(data);
    });
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  return { url: `http://127.0.0.1:${server.address().port}/`, close: () => new Promise((r) => server.close(r)) };
}

// Chromium with a fresh profile; nothing is downloaded (playwright-core brings no browser).
export async function launch() {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'lightshop-chromium-'));
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath: kChromium,
    headless: true,
    viewport: { width: 1200, height: 700 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           // WebGL2 on the CPU (SwiftShader): there is no GPU here.
           '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  return {
    context: browser,
    async close() {
      await browser.close().catch(() => {});
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

// Runs `body(env)` with a server and a browser, ending both whatever happens. Exit code 77 (a
// skip for ctest) when Chromium is missing or cannot start.
export async function withBrowser(site, body) {
  if (!fs.existsSync(path.join(site, 'index.html'))) {
    console.error(`no site at ${site}: run scripts/web.sh`);
    process.exit(1);
  }
  if (!fs.existsSync(kChromium)) {
    console.log(`SKIP: ${kChromium} is not installed (scripts/install-deps.sh installs chromium)`);
    process.exit(77);
  }
  const server = await serve(site);
  let browser;
  const end = async () => { endRunning(); await browser?.close(); await server.close(); };
  const onSignal = () => { end().finally(() => process.exit(1)); };
  process.once('SIGINT', onSignal);
  process.once('SIGTERM', onSignal);
  try {
    try {
      browser = await launch();
    } catch (e) {
      console.log(`SKIP: Chromium does not start here: ${e.message.split('\n')[0]}`);
      await server.close();
      process.exit(77);
    }
    return await body({ url: server.url, context: browser.context });
  } finally {
    await end();
  }
}

// Opens the page; collects console errors and uncaught exceptions.
export async function openPage(context, url) {
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`uncaught exception: ${e.message}`));
  await page.goto(url);
  await page.evaluate(() => window.lightshop.ready);
  return { page, problems };
}

// The programs spawnChecked is running, ended with the browser and the server (on signals too).
const running = new Set();
function endRunning() {
  for (const child of running) child.kill('SIGKILL');
}

export function spawnChecked(command, args) {
  return new Promise((resolve, reject) => {
    const child = spawn(command, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    running.add(child);
    child.on('exit', () => running.delete(child));
    let output = '';
    child.stdout.on('data', (d) => { output += d; });
    child.stderr.on('data', (d) => { output += d; });
    child.on('error', reject);
    child.on('close', (code) => (code === 0 ? resolve(output) : reject(new Error(`${command} ${args.join(' ')}: exit ${code}\n${output}`))));
  });
}

// Runs a program to its end, whatever its exit status: {code, stdout, stderr}. Ended with the
// browser as spawnChecked's are.
export function spawnOutput(command, args) {
  return new Promise((resolve, reject) => {
    const child = spawn(command, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    running.add(child);
    child.on('exit', () => running.delete(child));
    let stdout = '', stderr = '';
    child.stdout.on('data', (d) => { stdout += d; });
    child.stderr.on('data', (d) => { stderr += d; });
    child.on('error', reject);
    child.on('close', (code) => resolve({ code, stdout, stderr }));
  });
}

// PSNR (dB) of two straight-alpha sRGB8 images, each first composited over black so that the
// colour of nearly transparent pixels (which un-premultiplication amplifies) weighs as it shows.
export const psnrInPage = `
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
    // The largest difference of one channel, in 8-bit steps, and how many pixels differ by more than 2.
    maxDifference(a, b) {
      const x = this.overBlack(a), y = this.overBlack(b);
      let max = 0, over2 = 0;
      for (let i = 0; i < x.length; i += 4) {
        let m = 0;
        for (let k = 0; k < 4; ++k) m = Math.max(m, Math.abs(x[i + k] - y[i + k]));
        max = Math.max(max, m);
        if (m > 2.5) ++over2;
      }
      return { max: Math.round(max), over2 };
    },
    async compareWith(pngBase64) {
      const page = window.lightshop;
      const bytes = Uint8Array.from(atob(pngBase64), (c) => c.charCodeAt(0));
      const ref = await page.decodeImage(new Blob([bytes], { type: 'image/png' }), 'reference.png');
      const frame = page.renderer.readBack();
      if (ref.width !== frame.width || ref.height !== frame.height) return { psnr: -1, size: [ref.width, ref.height, frame.width, frame.height] };
      const { encodeStraightSrgb8 } = page.modules;
      const mine = encodeStraightSrgb8(frame.rgba);
      return { psnr: this.psnr(mine, ref.rgba), difference: this.maxDifference(mine, ref.rgba) };
    },
    // The float frame kept, and the largest difference of a later frame from it.
    keepFrame() { this.kept = window.lightshop.renderer.readBack().rgba.slice(); },
    maxDifferenceFromKept() {
      const frame = window.lightshop.renderer.readBack().rgba;
      let m = 0;
      for (let i = 0; i < frame.length; ++i) m = Math.max(m, Math.abs(frame[i] - this.kept[i]));
      return m;
    },
    canvasDigest() {
      const frame = window.lightshop.renderer.readBack().rgba;
      let h = 0;
      for (let i = 0; i < frame.length; i += 7) h = (h * 31 + Math.round(frame[i] * 4096)) | 0;
      return h;
    },
  };`;
