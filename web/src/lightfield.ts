// Light fields in the browser: packed .lsf files (docs/lightfield-format.md), a folder of views
// with its lightfield.toml, and Looking Glass quilts. The manifests are parsed and checked by the
// light-field library's own parser (in the WebAssembly module); images are decoded by the browser.
// Every failure is a LightFieldError whose message names the file and what is wrong.
import type { Compiler, Geometry } from './compiler';
import { Content, ContentTexts, type ContentText } from './modes';

export type Encoding = 'rgba8' | 'bc1' | 'bc3' | 'rgba16f' | 'rgba32f';
const kEncodings: Encoding[] = ['rgba8', 'bc1', 'bc3', 'rgba16f', 'rgba32f'];

export interface LightFieldData {
  name: string;
  content: ContentText;
  geometry: Geometry;
  encoding: Encoding;
  width: number;
  height: number;
  layers: number; // views × (2 for ray tables)
  // Layers tightly packed in layer order (docs/glsl-interface.md): rgba8 holds sRGB-encoded
  // premultiplied colour, bc1/bc3 the same compressed, rgba16f/rgba32f linear premultiplied.
  payload: Uint8Array;
  // The depth per view (docs/lightfield-format.md, "Depth"), when the light field has it: one
  // width × height map per view in view order, rows top first; NaN unknown, +Infinity nothing.
  depth?: Float32Array;
}

export class LightFieldError extends Error {}

// The limits of lightfield.h, checked before memory is spent.
const kMaxViewsPerSide = 1024;
const kMaxViews = 65536;
const kMaxImageSide = 16384;
const kHeaderSize = 128;
const kVersionWithoutDepth = 1;
const kVersion = 2;
const kPayloadAlignment = 4096;
const kMaxMetadata = 1 << 20;
const kFlagDepth = 1;
const kDepthFieldsEnd = 104; // version 2: the depth offset and size at 88 and 96
const kReservedOffset = 88; // version 1: bytes 88..127 reserved, zero
const kMagic = [0x89, 0x4c, 0x53, 0x46, 0x0d, 0x0a, 0x1a, 0x0a];

export function layerBytes(encoding: Encoding, w: number, h: number): number {
  const bw = Math.ceil(w / 4), bh = Math.ceil(h / 4);
  switch (encoding) {
    case 'rgba8': return w * h * 4;
    case 'bc1': return bw * bh * 8;
    case 'bc3': return bw * bh * 16;
    case 'rgba16f': return w * h * 8;
    case 'rgba32f': return w * h * 16;
  }
}

// A packed light field: the header checked against the file as lsf.cpp checks it, the metadata
// block parsed by the light-field library.
export function parseLsf(compiler: Compiler, name: string, buffer: ArrayBuffer): LightFieldData {
  const bad = (message: string) => new LightFieldError(`${name}: ${message}`);
  const bytes = new Uint8Array(buffer);
  const actual = bytes.length;
  const magicOk = actual >= 8 && kMagic.every((b, i) => bytes[i] === b);
  if (actual < kHeaderSize) {
    if (magicOk) throw bad(`truncated: ${actual} bytes, shorter than the header`);
    throw bad('not a packed light field (.lsf): too short');
  }
  if (!magicOk) throw bad('not a packed light field (.lsf): bad magic');
  const v = new DataView(buffer);
  const u32 = (o: number) => v.getUint32(o, true);
  const u64 = (o: number) => Number(v.getBigUint64(o, true));
  const version = u32(8), headerSize = u32(12), fileSize = u64(16);
  const metaOffset = u64(24), metaSize = u64(32), payloadOffset = u64(40), payloadSize = u64(48);
  const layerStride = u64(56), encodingIndex = u32(64), width = u32(68), height = u32(72);
  const layers = u32(76), content = u32(80), flags = u32(84);
  const depthOffset = u64(88), depthSize = u64(96);
  // Version 2 adds an optional depth plane after the payload (docs/lightfield-format.md, "Depth").
  if (version !== kVersionWithoutDepth && version !== kVersion)
    throw bad(`version ${version} is not supported (this build reads ${kVersionWithoutDepth} and ${kVersion})`);
  if (headerSize !== kHeaderSize) throw bad(`bad header size ${headerSize}`);
  if (fileSize !== actual)
    throw bad(`the header records ${fileSize} bytes but the file has ${actual}${actual < fileSize ? ' (truncated)' : ''}`);
  const fits = (off: number, size: number) => off <= actual && size <= actual - off;
  if (metaOffset < kHeaderSize || metaSize > kMaxMetadata || !fits(metaOffset, metaSize))
    throw bad('metadata block outside the file');
  if (payloadOffset % kPayloadAlignment !== 0 || !fits(payloadOffset, payloadSize) || payloadOffset < metaOffset + metaSize)
    throw bad('payload outside the file or misaligned');
  if (encodingIndex >= kEncodings.length) throw bad(`unknown encoding ${encodingIndex}`);
  if (!(content in ContentTexts)) throw bad(`unknown content ${content}`);
  const v2 = version === kVersion;
  if (flags & ~(v2 ? kFlagDepth : 0))
    throw bad(`unknown flags ${flags} (version ${version} ${v2 ? 'defines only 1, depth' : 'defines none'})`);
  const hasDepth = (flags & kFlagDepth) !== 0;
  if (v2 && !hasDepth && (depthOffset !== 0 || depthSize !== 0)) throw bad('depth fields set without the depth flag');
  for (let i = v2 ? kDepthFieldsEnd : kReservedOffset; i < kHeaderSize; ++i)
    if (bytes[i] !== 0) throw bad(`reserved header byte ${i} is ${bytes[i]}, must be zero`);
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw bad(`image size ${width}x${height} outside 1..${kMaxImageSide}`);
  if (layers < 1 || layers > kMaxViews) throw bad(`layer count ${layers} outside 1..${kMaxViews}`);
  const encoding = kEncodings[encodingIndex];
  const lb = layerBytes(encoding, width, height);
  if (layerStride !== lb) throw bad(`layer stride ${layerStride}, expected ${lb}`);
  if (payloadSize !== lb * layers) throw bad(`payload is ${payloadSize} bytes, expected ${lb * layers}`);
  let depth: Float32Array | undefined;
  if (hasDepth) {
    const expected = width * height * layers * 4;
    if (content !== Content.color) throw bad('a ray table cannot carry a depth plane');
    if (depthOffset % kPayloadAlignment !== 0 || !fits(depthOffset, depthSize) || depthOffset < payloadOffset + payloadSize)
      throw bad('depth plane outside the file, misaligned or over the payload');
    if (depthSize !== expected)
      throw bad(`depth plane is ${depthSize} bytes, expected ${expected} (one float per pixel of every view)`);
    // Little-endian float32 (every browser is little-endian), aligned by the 4096-byte offset.
    depth = new Float32Array(buffer, depthOffset, depthSize / 4);
    checkDepthValues(`${name}[depth]`, depth, 0); // as LightField::set_depth: the value's index in the plane
  }
  const meta = new TextDecoder().decode(bytes.subarray(metaOffset, metaOffset + metaSize));
  const m = compiler.parseManifest(meta, `${name}[metadata]`, false);
  if (!m.ok) throw new LightFieldError(m.error);
  const perView = m.content === ContentTexts[Content.ray_table] ? 2 : 1;
  if (ContentTexts[content as Content] !== m.content) throw bad('header and metadata disagree on the content');
  if (m.geometry.cols * m.geometry.rows * perView !== layers)
    throw bad(`metadata says ${m.geometry.cols}x${m.geometry.rows} views, the header ${layers} layers`);
  return {
    name, content: m.content, geometry: m.geometry, encoding, width, height, layers,
    payload: bytes.subarray(payloadOffset, payloadOffset + payloadSize), depth,
  };
}

// lightfield::check_depth_values (LF603): a negative depth or -infinity is refused, naming the
// first one's pixel; NaN (unknown) and +infinity (nothing there) pass.
export function checkDepthValues(source: string, values: Float32Array, width: number) {
  for (let i = 0; i < values.length; ++i) {
    const v = values[i];
    if (!(v < 0)) continue;
    const where = width > 0 ? `pixel (${i % width}, ${Math.floor(i / width)})` : `value ${i}`;
    throw new LightFieldError(`${source}: depth at ${where} is ${v === -Infinity ? '-inf' : v.toFixed(6)}: ` +
      'a depth is a distance along the camera\'s axis (>= 0; NaN unknown, inf nothing there)');
  }
}

// ---- colour (lightfield/src/color.cpp)
const srgbToLinear = (c: number) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
const linearToSrgb = (c: number) => (c <= 0.0031308 ? c * 12.92 : 1.055 * Math.pow(c, 1 / 2.4) - 0.055);
const kDecode = Float32Array.from({ length: 256 }, (_, i) => srgbToLinear(i / 255));
function srgb8FromLinear(linear: number): number {
  if (!(linear > 0)) return 0;
  if (linear >= 1) return 255;
  return Math.min(255, Math.max(0, Math.floor(linearToSrgb(linear) * 255 + 0.5)));
}
// Straight-alpha sRGB8 (what image files hold) to the premultiplied sRGB8 of the rgba8 payload.
export function premultiplySrgb8(rgba: Uint8Array | Uint8ClampedArray, out: Uint8Array, offset: number) {
  for (let i = 0; i < rgba.length; i += 4) {
    const a = rgba[i + 3] / 255;
    out[offset + i] = srgb8FromLinear(kDecode[rgba[i]] * a);
    out[offset + i + 1] = srgb8FromLinear(kDecode[rgba[i + 1]] * a);
    out[offset + i + 2] = srgb8FromLinear(kDecode[rgba[i + 2]] * a);
    out[offset + i + 3] = Math.floor(a * 255 + 0.5);
  }
}

// ---- images, decoded by the browser without colour management or premultiplication
export type ImageDecoder = (file: Blob, name: string) => Promise<{ width: number; height: number; rgba: Uint8Array }>;

// A folder of views: `lightfield.toml` (checked by the light-field library) and the images it names.
export async function loadFolder(compiler: Compiler, files: Map<string, Blob>, decode: ImageDecoder,
                                 folderName: string): Promise<LightFieldData> {
  const manifestFile = files.get('lightfield.toml');
  if (!manifestFile) throw new LightFieldError(`${folderName}: no lightfield.toml in the folder`);
  const manifestName = `${folderName}/lightfield.toml`;
  const m = compiler.parseManifest(await manifestFile.text(), manifestName, true);
  if (!m.ok) throw new LightFieldError(m.error);
  if (m.content !== 'color') throw new LightFieldError(`${manifestName}: ray tables load from .lsf files only in the page (pack the folder with lsfield pack)`);
  const g = m.geometry;
  if (g.cols > kMaxViewsPerSide || g.rows > kMaxViewsPerSide || g.cols * g.rows > kMaxViews)
    throw new LightFieldError(`${manifestName}: ${g.cols}x${g.rows} views exceed the limit`);
  let width = 0, height = 0;
  let payload: Uint8Array | null = null;
  for (let i = 0; i < m.viewFiles.length; ++i) {
    const fileName = m.viewFiles[i];
    const blob = files.get(fileName);
    if (!blob) throw new LightFieldError(`${folderName}/${fileName}: missing (named by the manifest's images = "${m.images}")`);
    const image = await decode(blob, `${folderName}/${fileName}`);
    if (i === 0) {
      width = image.width; height = image.height;
      payload = new Uint8Array(width * height * 4 * m.viewFiles.length);
    } else if (image.width !== width || image.height !== height) {
      throw new LightFieldError(`${folderName}/${fileName}: ${image.width}x${image.height}, but the first view is ${width}x${height}`);
    }
    if (m.premultiplied) payload!.set(image.rgba, i * width * height * 4);
    else premultiplySrgb8(image.rgba, payload!, i * width * height * 4);
  }
  return { name: folderName, content: 'color', geometry: g, encoding: 'rgba8', width, height, layers: m.viewFiles.length, payload: payload! };
}

// `_qs{cols}x{rows}a{aspect}` in a file name (lightfield/src/import.cpp).
export function quiltLayout(name: string): { cols: number; rows: number; aspect: number } | null {
  const match = /_qs(\d+)x(\d+)a([0-9.]+)/.exec(name);
  if (!match) return null;
  return { cols: Number(match[1]), rows: Number(match[2]), aspect: Number(match[3]) };
}

// The text of a PNG's `tEXt`, `zTXt` or `iTXt` chunk named `keyword`, or '' (image attributes
// such as LightShop:QuiltGeometry; reads chunk headers only, bounded by the file's size).
export async function pngText(bytes: Uint8Array, keyword: string): Promise<string> {
  const signature = [137, 80, 78, 71, 13, 10, 26, 10];
  if (bytes.length < 8 || signature.some((b, i) => bytes[i] !== b)) return '';
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const latin1 = (a: Uint8Array) => String.fromCharCode(...a);
  const inflate = async (data: Uint8Array) => {
    const stream = new Blob([data.slice()]).stream().pipeThrough(new DecompressionStream('deflate'));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  };
  for (let at = 8; at + 12 <= bytes.length;) {
    const length = view.getUint32(at);
    const type = latin1(bytes.subarray(at + 4, at + 8));
    if (length > bytes.length - at - 12 || type === 'IEND') break;
    const data = bytes.subarray(at + 8, at + 8 + length);
    at += 12 + length;
    if (type !== 'tEXt' && type !== 'zTXt' && type !== 'iTXt') continue;
    const end = data.indexOf(0);
    if (end < 0 || latin1(data.subarray(0, end)) !== keyword) continue;
    try {
      if (type === 'tEXt') return latin1(data.subarray(end + 1));
      if (type === 'zTXt') return latin1(await inflate(data.subarray(end + 2)));
      // iTXt: compression flag, method, language tag\0, translated keyword\0, UTF-8 text
      const compressed = data[end + 1] === 1;
      let p = data.indexOf(0, end + 3);
      p = p < 0 ? -1 : data.indexOf(0, p + 1);
      if (p < 0) return '';
      const text = data.subarray(p + 1);
      return new TextDecoder().decode(compressed ? await inflate(text) : text);
    } catch {
      return '';
    }
  }
  return '';
}

// The geometry LightShop records in the quilts it writes (lightfield::format_quilt_geometry:
// `uv_min=U,V uv_max=U,V uv_z=Z st_min=S,T st_max=S,T st_z=Z`), or null when the text is not
// exactly that (then the convention applies, as in lightfield::parse_quilt_geometry).
export function parseQuiltGeometry(text: string): Pick<Geometry, 'uvMin' | 'uvMax' | 'uvZ' | 'stMin' | 'stMax' | 'stZ'> | null {
  if (!text || text.length > 1024) return null;
  const number = '[-+]?(?:[0-9]+\\.?[0-9]*|\\.[0-9]+)(?:[eE][-+]?[0-9]+)?';
  const pair = `(${number}),(${number})`;
  const match = new RegExp(`^uv_min=${pair} uv_max=${pair} uv_z=(${number}) st_min=${pair} st_max=${pair} st_z=(${number})$`).exec(text);
  if (!match) return null;
  const v = match.slice(1).map(Number);
  if (!v.every(Number.isFinite)) return null;
  return { uvMin: [v[0], v[1]], uvMax: [v[2], v[3]], uvZ: v[4], stMin: [v[5], v[6]], stMax: [v[7], v[8]], stZ: v[9] };
}

// A Looking Glass quilt, as `lsfield import quilt` reads it: view 0 the bottom-left tile, left to
// right, then upward; one row of cameras. Geometry: what a quilt LightShop wrote records in its
// LightShop:QuiltGeometry attribute, else the convention (docs/lightfield-format.md, "quilt"): the
// st plane at z = -1 over [-a, a] x [-1, 1], the cameras over the view cone (35 degrees, the
// importer's default).
export async function loadQuilt(file: Blob, name: string, decode: ImageDecoder, viewconeDegrees = 35): Promise<LightFieldData> {
  const layout = quiltLayout(name);
  if (!layout) throw new LightFieldError(`${name}: the quilt layout is unknown: the name lacks \`_qs{cols}x{rows}a{aspect}\``);
  const { cols: qc, rows: qr } = layout;
  if (qc < 1 || qr < 1 || qc > kMaxViewsPerSide || qr > kMaxViewsPerSide || qc * qr > kMaxViewsPerSide)
    throw new LightFieldError(`${name}: quilt tile count beyond the limit`);
  const image = await decode(file, name);
  const tw = Math.floor(image.width / qc), th = Math.floor(image.height / qr);
  if (tw < 1 || th < 1) throw new LightFieldError(`${name}: ${image.width}x${image.height} is too small for ${qc}x${qr} tiles`);
  const aspect = layout.aspect > 0 ? layout.aspect : tw / th;
  const n = qc * qr;
  const halfU = Math.tan((viewconeDegrees / 2) * Math.PI / 180);
  const recorded = parseQuiltGeometry(await pngText(new Uint8Array(await file.arrayBuffer()), 'LightShop:QuiltGeometry'));
  const geometry: Geometry = {
    parameterization: 'two-plane', cols: n, rows: 1,
    uvMin: [-halfU, 0], uvMax: [halfU, 0], uvZ: 0,
    stMin: [-aspect, -1], stMax: [aspect, 1], stZ: -1,
    sphere: { center: [0, 0, 0], radius: 1, longitude: [-180, 180], latitude: [-60, 60], imageExtent: [1, 1] },
    ...recorded,
  };
  const payload = new Uint8Array(tw * th * 4 * n);
  const tile = new Uint8Array(tw * th * 4);
  for (let i = 0; i < n; ++i) {
    const x0 = (i % qc) * tw, y0 = image.height - (Math.floor(i / qc) + 1) * th;
    for (let y = 0; y < th; ++y)
      tile.set(image.rgba.subarray(((y0 + y) * image.width + x0) * 4, ((y0 + y) * image.width + x0 + tw) * 4), y * tw * 4);
    premultiplySrgb8(tile, payload, i * tw * th * 4);
  }
  return { name, content: 'color', geometry, encoding: 'rgba8', width: tw, height: th, layers: n, payload };
}

// ---- S3TC decoded on the CPU, for browsers without WEBGL_compressed_texture_s3tc_srgb: the
// palette is interpolated on the sRGB-encoded values, as the texture unit does.
function unpack565(c: number, out: number[], o: number) {
  const r = (c >> 11) & 31, g = (c >> 5) & 63, b = c & 31;
  out[o] = (r << 3) | (r >> 2);
  out[o + 1] = (g << 2) | (g >> 4);
  out[o + 2] = (b << 3) | (b >> 2);
}
export function decodeBc(encoding: 'bc1' | 'bc3', payload: Uint8Array, w: number, h: number, layers: number): Uint8Array {
  const out = new Uint8Array(w * h * 4 * layers);
  const bw = Math.ceil(w / 4), bh = Math.ceil(h / 4);
  const blockSize = encoding === 'bc1' ? 8 : 16;
  const palette = new Array<number>(16).fill(0);
  const alpha = new Array<number>(8).fill(255);
  let src = 0;
  for (let layer = 0; layer < layers; ++layer) {
    const base = layer * w * h * 4;
    for (let by = 0; by < bh; ++by) {
      for (let bx = 0; bx < bw; ++bx, src += blockSize) {
        let colorAt = src;
        if (encoding === 'bc3') {
          const a0 = payload[src], a1 = payload[src + 1];
          alpha[0] = a0; alpha[1] = a1;
          if (a0 > a1) for (let k = 1; k < 7; ++k) alpha[k + 1] = Math.floor(((7 - k) * a0 + k * a1) / 7);
          else {
            for (let k = 1; k < 5; ++k) alpha[k + 1] = Math.floor(((5 - k) * a0 + k * a1) / 5);
            alpha[6] = 0; alpha[7] = 255;
          }
          colorAt = src + 8;
        }
        const c0 = payload[colorAt] | (payload[colorAt + 1] << 8);
        const c1 = payload[colorAt + 2] | (payload[colorAt + 3] << 8);
        unpack565(c0, palette, 0);
        unpack565(c1, palette, 4);
        palette[3] = palette[7] = 255;
        const four = encoding === 'bc3' || c0 > c1;
        for (let k = 0; k < 3; ++k) {
          if (four) {
            palette[8 + k] = Math.floor((2 * palette[k] + palette[4 + k]) / 3);
            palette[12 + k] = Math.floor((palette[k] + 2 * palette[4 + k]) / 3);
          } else {
            palette[8 + k] = Math.floor((palette[k] + palette[4 + k]) / 2);
            palette[12 + k] = 0;
          }
        }
        palette[11] = 255;
        palette[15] = four ? 255 : 0;
        const indices = payload[colorAt + 4] | (payload[colorAt + 5] << 8) | (payload[colorAt + 6] << 16) | (payload[colorAt + 7] << 24);
        let alphaBits = 0n;
        if (encoding === 'bc3') for (let k = 0; k < 6; ++k) alphaBits |= BigInt(payload[src + 2 + k]) << BigInt(8 * k);
        for (let py = 0; py < 4; ++py) {
          for (let px = 0; px < 4; ++px) {
            const x = bx * 4 + px, y = by * 4 + py;
            if (x >= w || y >= h) continue;
            const t = py * 4 + px;
            const ci = (indices >>> (2 * t)) & 3;
            const o = base + (y * w + x) * 4;
            out[o] = palette[ci * 4];
            out[o + 1] = palette[ci * 4 + 1];
            out[o + 2] = palette[ci * 4 + 2];
            out[o + 3] = encoding === 'bc3' ? alpha[Number((alphaBits >> BigInt(3 * t)) & 7n)] : palette[ci * 4 + 3];
          }
        }
      }
    }
  }
  return out;
}
