// The panel render (docs/quilts.md, "The panel render") against the vendor's own interleaving:
// the lenticular shader of the npm package @lookingglass/webxr 0.6.0, taken from the package as
// it ships, runs in headless Chromium (WebGL2) on LightShop's 8x6 quilt of a scene, and its panel
// is compared with `lsrender --display` of the same scene on the same calibration.
//
//   node web/tests/display.test.mjs LSRENDER CALIBRATION.json SCENE SHADER WORKDIR
//
// The two differ where the quilt resamples: the vendor's shader blends the two tiles nearest each
// subpixel's view (the next camera is up to a view away) and reads each tile bilinearly, where the
// direct render shades every subpixel along its own ray. PSNR over the RGB of every pixel must
// reach kMinPsnr.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { withBrowser, spawnChecked } from './harness.mjs';

const kMinPsnr = 30;  // dB, docs/quilts.md "Against the vendor's quilt shader"
const kCols = 8, kRows = 6;

const [lsrender, calibrationFile, scene, shader, work] = process.argv.slice(2);
if (!work) {
  console.error('usage: display.test.mjs LSRENDER CALIBRATION SCENE SHADER WORKDIR');
  process.exit(2);
}
const here = path.dirname(fileURLToPath(import.meta.url));
const bundle = path.join(here, '..', 'node_modules', '@lookingglass', 'webxr', 'dist', 'bundle', 'webxr.js');
if (!fs.existsSync(bundle)) {
  // scripts/web.sh installs the page's npm packages (npm ci), this one among them.
  console.error(`${bundle} is missing: run scripts/web.sh (npm ci in web/)`);
  process.exit(1);
}

// The vendor's shader generator, cut from the package's bundle as it is: glslifyNumbers and
// Shader(cfg), up to the next declaration.
const source = fs.readFileSync(bundle, 'utf8');
const begin = source.indexOf('function glslifyNumbers(');
const end = source.indexOf('const DefaultEyeHeight', begin);
if (begin < 0 || end < 0 || !source.slice(begin, end).includes('function Shader(cfg)')) {
  console.error(`${bundle}: no lenticular shader where 0.6.0 has it (another version?)`);
  process.exit(1);
}
const shaderSource = source.slice(begin, end);

const calibration = JSON.parse(fs.readFileSync(calibrationFile, 'utf8'));
const W = calibration.screenW.value, H = calibration.screenH.value, cone = calibration.viewCone.value;

fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const site = fs.mkdtempSync(path.join(os.tmpdir(), 'lightshop-display-'));
try {
  // LightShop's quilt (tiles the panel's size, the calibration's view cone) and its direct panel.
  await spawnChecked(lsrender, [scene, shader, '--quilt', `${kCols}x${kRows}`, '--size', `${W}x${H}`,
                                '--viewcone', String(cone), '-q', '-o', path.join(site, 'quilt.png')]);
  const quiltName = fs.readdirSync(site).find((f) => f.startsWith('quilt_qs'));
  await spawnChecked(lsrender, [scene, shader, '--display', calibrationFile, '-q', '-o', path.join(site, 'panel.png')]);
  // A control: the centre camera's plain image, no views at all, must match the vendor's panel far
  // worse (the comparison sees the interleaving, not only the scene).
  await spawnChecked(lsrender, [scene, shader, '--size', `${W}x${H}`, '-q', '-o', path.join(site, 'center.png')]);
  fs.copyFileSync(bundle, path.join(site, 'webxr.js'));
  fs.writeFileSync(path.join(site, 'index.html'), '<!doctype html><html><body></body></html>');

  const result = await withBrowser(site, async ({ url, context }) => {
    const page = await context.newPage();
    await page.goto(url);
    return await page.evaluate(async ({ shaderSource, calibration, W, H, cols, rows, quiltName }) => {
      const { LookingGlassConfig: cfg } = await import('./webxr.js');
      const load = (src) => new Promise((resolve, reject) => {
        const img = new Image();
        img.onload = () => resolve(img);
        img.onerror = reject;
        img.src = src;
      });
      const quilt = await load(quiltName), panel = await load('panel.png'), center = await load('center.png');
      // The package's own config derives pitch, tilt and subp from the calibration.
      cfg.calibration = { ...calibration, subpixelCells: calibration.subpixelCells || [] };
      cfg.updateViewControls({ columns: cols, rows, quiltResolution: { width: quilt.width, height: quilt.height } });
      const fragment = new Function('cfg', `${shaderSource}\nreturn Shader(cfg);`)(cfg);

      const canvas = document.createElement('canvas');
      canvas.width = W;
      canvas.height = H;
      const gl = canvas.getContext('webgl2', { antialias: false, premultipliedAlpha: false, preserveDrawingBuffer: true });
      const compile = (type, text) => {
        const s = gl.createShader(type);
        gl.shaderSource(s, text);
        gl.compileShader(s);
        if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
        return s;
      };
      // The package's vertex shader, as its XRWebGLLayer draws the panel.
      const vertex = `#version 300 es
        in vec2 a_position;
        out vec2 v_texcoord;
        void main() { gl_Position = vec4(a_position * 2.0 - 1.0, 0.0, 1.0); v_texcoord = a_position; }`;
      const program = gl.createProgram();
      gl.attachShader(program, compile(gl.VERTEX_SHADER, vertex));
      gl.attachShader(program, compile(gl.FRAGMENT_SHADER, fragment));
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
      gl.useProgram(program);
      const buffer = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([0, 0, 1, 0, 0, 1, 0, 1, 1, 0, 1, 1]), gl.STATIC_DRAW);
      const at = gl.getAttribLocation(program, 'a_position');
      gl.enableVertexAttribArray(at);
      gl.vertexAttribPointer(at, 2, gl.FLOAT, false, 0, 0);
      // The quilt as the package renders it into its framebuffer: view 0's row at the bottom.
      const texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true);
      gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, quilt);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      gl.uniform1i(gl.getUniformLocation(program, 'u_texture'), 0);
      gl.uniform1i(gl.getUniformLocation(program, 'u_viewType'), 0);
      gl.viewport(0, 0, W, H);
      gl.drawArrays(gl.TRIANGLES, 0, 6);
      const vendor = new Uint8Array(W * H * 4);
      gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, vendor);  // bottom row first

      const pixels = (img) => {
        const c2 = document.createElement('canvas');
        c2.width = W;
        c2.height = H;
        const ctx = c2.getContext('2d', { colorSpace: 'srgb' });
        ctx.drawImage(img, 0, 0);
        return ctx.getImageData(0, 0, W, H).data;  // top row first
      };
      const compare = (image) => {
        let se = 0, n = 0, differs = 0;
        for (let y = 0; y < H; ++y)
          for (let x = 0; x < W; ++x)
            for (let c = 0; c < 3; ++c) {
              const d = image[((H - 1 - y) * W + x) * 4 + c] - vendor[(y * W + x) * 4 + c];
              se += d * d;
              ++n;
              if (Math.abs(d) > 2) ++differs;
            }
        const mse = se / n;
        return { psnr: mse === 0 ? Infinity : 10 * Math.log10(255 * 255 / mse), differs, n };
      };
      return { ...compare(pixels(panel)), centerPsnr: compare(pixels(center)).psnr,
               vendorMean: vendor.reduce((a, b) => a + b, 0) / vendor.length };
    }, { shaderSource, calibration, W, H, cols: kCols, rows: kRows, quiltName });
  });
  fs.writeFileSync(path.join(work, 'result.json'), JSON.stringify(result, null, 2));
  const ok = result.psnr >= kMinPsnr && result.centerPsnr < result.psnr - 5 && result.vendorMean > 1;
  console.log(`vendor interleaving of an ${kCols}x${kRows} quilt vs the direct panel: PSNR ${result.psnr.toFixed(2)} dB ` +
              `(at least ${kMinPsnr}), ${result.differs} of ${result.n} subpixels differ by more than 2/255; ` +
              `the centre view alone: ${result.centerPsnr.toFixed(2)} dB (at least 5 dB less)`);
  console.log(ok ? '1 passed, 0 failed' : '0 passed, 1 failed');
  process.exitCode = ok ? 0 : 1;
} finally {
  fs.rmSync(site, { recursive: true, force: true });
}
