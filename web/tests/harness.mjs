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
