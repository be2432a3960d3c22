// Depth in the page (docs/web.md, "Click to focus"): the depth the view camera sees at a pixel,
// as the native runtime's CameraDepth::at finds it (runtime/camera_depth.h): the camera's centre
// ray through the pixel's centre (lens sample (0, 0)), taken into each light field's local frame,
// and the nearest positive depth that the light fields the program samples put on it, each read
// as lightfield::sample_depth reads it (lightfield/src/sampler.cpp) with the scene's sampling and
// wrap. The focal distance that puts that point in focus is the runtime's own function, called in
// the WebAssembly module (Compiler.focalDistance).
import type { SceneCamera } from './compiler';
import type { LightFieldData } from './lightfield';
import { Sampling, Wrap } from './modes';

// Why a program cannot read `lf`'s depth, or '' when it can (runtime bindings::depth_problem, R0008).
export function depthProblem(lf: LightFieldData): string {
  if (lf.content !== 'color') return 'is a ray table: it has no depth';
  if (!lf.depth) return 'has no depth, but the program reads its depth';
  if (lf.geometry.parameterization !== 'two-plane') return 'is sphere-plane: depth is read from two-plane light fields only';
  return '';
}
// The note R0008 carries (runtime bindings::kDepthHelp).
export const kDepthHelp = 'depth comes from `lsfield synth` (exact), `lsfield depth SRC -o OUT.lsf` (estimated), a manifest\'s ' +
  '`depth` pattern or `lsfield import hci` (docs/depth.md)';

export interface DepthSource {
  data: LightFieldData;
  toLocal: number[]; // row-major world-to-local (the inverse of the scene's transform)
  sampling: Sampling;
  wrap: Wrap;
}

// An index under the wrap mode, or -1 outside (border).
function wrapIndex(i: number, n: number, wrap: Wrap): number {
  if (i >= 0 && i < n) return i;
  if (wrap === Wrap.clamp) return i < 0 ? 0 : n - 1;
  if (wrap === Wrap.repeat) return ((i % n) + n) % n;
  return -1;
}

// The 1 (nearest) or up to 4 (bilinear) points of a W × H grid around (xf, yf), as f(x, y, weight).
function visitGrid(xf: number, yf: number, W: number, H: number, sampling: Sampling, wrap: Wrap,
                   f: (x: number, y: number, w: number) => void) {
  if (!Number.isFinite(xf) || !Number.isFinite(yf)) return;
  xf = Math.min(1e12, Math.max(-1e12, xf));
  yf = Math.min(1e12, Math.max(-1e12, yf));
  if (sampling === Sampling.nearest) {
    const x = wrapIndex(Math.floor(xf + 0.5), W, wrap), y = wrapIndex(Math.floor(yf + 0.5), H, wrap);
    if (x >= 0 && y >= 0) f(x, y, 1);
    return;
  }
  const x0 = Math.floor(xf), y0 = Math.floor(yf), fx = xf - x0, fy = yf - y0;
  for (let j = 0; j < 2; ++j) {
    const wy = j ? fy : 1 - fy;
    const y = wrapIndex(y0 + j, H, wrap);
    if (wy === 0 || y < 0) continue;
    for (let i = 0; i < 2; ++i) {
      const wx = i ? fx : 1 - fx;
      const x = wrapIndex(x0 + i, W, wrap);
      if (wx === 0 || x < 0) continue;
      f(x, y, wx * wy);
    }
  }
}

// The ray parameter of the point at the light field's depth along local ray (o, d), or +Infinity.
export function sampleDepth(s: DepthSource, o: number[], d: number[]): number {
  const lf = s.data, g = lf.geometry, depth = lf.depth;
  if (!depth || g.parameterization !== 'two-plane' || d[2] === 0) return Infinity;
  const tuv = (g.uvZ - o[2]) / d[2], tst = (g.stZ - o[2]) / d[2];
  const u = o[0] + tuv * d[0], v = o[1] + tuv * d[1];
  const st = o[0] + tst * d[0], tt = o[1] + tst * d[1];
  const C = g.cols, R = g.rows;
  const cf = C > 1 && g.uvMax[0] > g.uvMin[0] ? ((u - g.uvMin[0]) / (g.uvMax[0] - g.uvMin[0])) * (C - 1) : 0;
  const rf = R > 1 && g.uvMax[1] > g.uvMin[1] ? ((g.uvMax[1] - v) / (g.uvMax[1] - g.uvMin[1])) * (R - 1) : 0;
  const xf = ((st - g.stMin[0]) / (g.stMax[0] - g.stMin[0])) * lf.width - 0.5;
  const yf = ((g.stMax[1] - tt) / (g.stMax[1] - g.stMin[1])) * lf.height - 0.5;
  let sum = 0, weight = 0;
  const texels = lf.width * lf.height;
  visitGrid(cf, rf, C, R, s.sampling, s.wrap, (c, r, w) => {
    const base = (r * C + c) * texels;
    visitGrid(xf, yf, lf.width, lf.height, s.sampling, s.wrap, (x, y, wxy) => {
      const z = depth[base + y * lf.width + x];
      if (!Number.isFinite(z)) return;
      sum += w * wxy * z;
      weight += w * wxy;
    });
  });
  if (!(weight >= 0.5)) return Infinity;
  const sign = g.stZ > g.uvZ ? 1 : g.stZ < g.uvZ ? -1 : 0;
  return (g.uvZ + sign * (sum / weight) - o[2]) / d[2];
}

const apply = (m: number[], v: number[], w: number) =>
  [0, 1, 2].map((r) => m[r * 4] * v[0] + m[r * 4 + 1] * v[1] + m[r * 4 + 2] * v[2] + m[r * 4 + 3] * w);

// The depth along the unit centre ray of `camera` (a frame for this output's aspect) through
// pixel (x, y), from the lower left, of a width × height output: the nearest positive depth of the
// sources, +Infinity where it meets none.
export function depthAt(camera: SceneCamera, width: number, height: number, x: number, y: number, sources: DepthSource[]): number {
  const px = (x + 0.5) / width, py = (y + 0.5) / height;
  const dir = [0, 1, 2].map((k) => camera.lowerLeft[k] + px * camera.right[k] + py * camera.up[k] - camera.position[k]);
  const len = Math.hypot(dir[0], dir[1], dir[2]);
  const unit = dir.map((c) => (len > 0 ? c / len : 0));
  let nearest = Infinity;
  for (const s of sources) {
    const t = sampleDepth(s, apply(s.toLocal, camera.position, 1), apply(s.toLocal, unit, 0));
    if (t > 0 && t < nearest) nearest = t;
  }
  return nearest;
}
