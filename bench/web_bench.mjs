// The playground's figures (docs/performance.md, "In the browser"), in headless Chromium with
// WebGL2 on SwiftShader: compiling Figure 2 in the page against the same function native, the
// WebAssembly module's size, page open to the toy example's first image, and the frame time of
// every example beside `lsrender --bench` on desktop llvmpipe (the same program, scene, light fields
// and size). Prints figures; asserts nothing.
// usage: node bench/web_bench.mjs [SITE] [NATIVE_BENCH] [LSRENDER]
//        (defaults: build/web, build/bench/web_compile_bench, build/lsrender-cli/lsrender)
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const { openPage, withBrowser } = await import(path.join(here, '../web/tests/harness.mjs'));
const site = process.argv[2] || 'build/web';
const nativeBench = process.argv[3] || 'build/bench/web_compile_bench';
const lsrender = process.argv[4] || 'build/lsrender-cli/lsrender';
const runs = 200;

const wasm = fs.readFileSync(path.join(site, 'lightshop.wasm'));
const glue = fs.readFileSync(path.join(site, 'lightshop.mjs'));
const page = fs.readFileSync(path.join(site, 'page.js'));
const gz = (b) => zlib.gzipSync(b, { level: 9 }).length;
console.log(`load_average ${fs.readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ')} (1, 5, 15 min)`);
console.log(`wasm_bytes=${wasm.length} wasm_gzip_bytes=${gz(wasm)} glue_gzip_bytes=${gz(glue)} page_js_gzip_bytes=${gz(page)}`);

const toy = path.join(site, 'examples/toy');
const kinds = JSON.stringify({ buddha: 'color', flower: 'color', glassBall: 'ray-table', highlight: 'color' });
let native = null;
if (fs.existsSync(nativeBench)) {
  const out = execFileSync(nativeBench, [path.join(toy, 'toy.lsl'), path.join(toy, 'scene.toml'), kinds, String(runs)]).toString();
  native = { median: Number(/median=([0-9.]+)/.exec(out)[1]), min: Number(/min=([0-9.]+)/.exec(out)[1]) };
  console.log(out.trim());
} else {
  console.log(`(no ${nativeBench}: build it with scripts/build.sh for the native figure)`);
}

const examples = JSON.parse(fs.readFileSync(path.join(site, 'examples/index.json'), 'utf8'));
if (!fs.existsSync(lsrender)) console.log(`(no ${lsrender}: the desktop llvmpipe frame times are left out)`);

await withBrowser(site, async ({ url, context }) => {
  // Page open to first image: a fresh page each time, the median of three.
  const opens = [];
  for (let i = 0; i < 3; ++i) {
    const { page: p } = await openPage(context, url);
    for (let k = 0; k < 500 && !(await p.evaluate(() => window.lightshop.firstImageMs)); ++k) await new Promise((r) => setTimeout(r, 10));
    opens.push(await p.evaluate(() => window.lightshop.firstImageMs));
    await p.close();
  }
  opens.sort((a, b) => a - b);
  console.log(`page_open_to_first_image_ms median=${opens[1].toFixed(0)} all=${opens.map((x) => x.toFixed(0)).join(',')}`);

  const { page: p } = await openPage(context, url);
  const compile = await p.evaluate(async ({ runs, kinds }) => {
    const page = window.lightshop;
    const base = new URL('examples/toy/', document.baseURI);
    const [source, scene] = await Promise.all([fetch(new URL('toy.lsl', base)).then((r) => r.text()), fetch(new URL('scene.toml', base)).then((r) => r.text())]);
    const k = JSON.parse(kinds);
    for (let i = 0; i < 20; ++i) page.compiler.compile(source, scene, k); // warm up the JIT tiers
    const ms = [];
    for (let i = 0; i < runs; ++i) {
      const t0 = performance.now();
      const r = page.compiler.compile(source, scene, k);
      ms.push(performance.now() - t0);
      if (!r.ok) throw new Error('Figure 2 does not compile');
    }
    ms.sort((a, b) => a - b);
    return { median: ms[ms.length >> 1], min: ms[0] };
  }, { runs, kinds });
  console.log(`page_compile_ms median=${compile.median.toFixed(3)} min=${compile.min.toFixed(3)} runs=${runs}` +
              (native ? ` wasm/native median=${(compile.median / native.median).toFixed(2)} min=${(compile.min / native.min).toFixed(2)}` : ''));

  await p.evaluate(() => { window.lightshop.fixedTime = 0; });
  for (const id of await p.evaluate(() => window.lightshop.examples.map((e) => e.id))) {
    const frame = await p.evaluate(async (id) => {
      const page = window.lightshop;
      await page.loadExample(id);
      const ms = [];
      for (let i = 0; i < 7; ++i) ms.push(page.renderer.draw(page.width, page.height));
      ms.sort((a, b) => a - b);
      return { median: ms[3], size: `${page.width}x${page.height}` };
    }, id);
    // The same example on desktop llvmpipe: lsrender's own frame timing (one warm-up, 7 frames),
    // in the example's folder of the site, so that program, scene and light fields are the page's.
    let desktop = '';
    const example = examples.find((e) => e.id === id);
    if (example && fs.existsSync(lsrender)) {
      const dir = path.join(site, 'examples', id);
      const out = execFileSync(path.resolve(lsrender), [example.scene, example.program, '--size', frame.size, '--bench', '7'],
                               { cwd: dir }).toString();
      const median = Number(/frame_ms median=([0-9.]+)/.exec(out)[1]);
      desktop = ` llvmpipe_median=${median.toFixed(1)} page/llvmpipe=${(frame.median / median).toFixed(2)}`;
    }
    console.log(`frame_ms example=${id} size=${frame.size} median=${frame.median.toFixed(1)}${desktop}`);
  }
  console.log(`load_average ${fs.readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ')} (1, 5, 15 min)`);
  const caps = await p.evaluate(() => window.lightshop.renderer.capabilities());
  console.log(`webgl ${JSON.stringify(caps)}`);
});
