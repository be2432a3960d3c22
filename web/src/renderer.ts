// A WebGL2 renderer for compiled LightShop programs: docs/glsl-interface.md, implemented as the
// desktop runtime implements it (runtime/src/renderer.cpp): the same uniforms and derived
// fields, both texture layouts (2D array and volume), sRGB premultiplied texels, ray tables
// multiplied by their existence flag, programs written for the light fields as stored (layouts(),
// the compile options' lightfield_layouts), a linear premultiplied float frame. Where WebGL2 lacks a desktop feature the difference is made up here, not in the shader:
// - no GL_CLAMP_TO_BORDER: under `wrap = "border"` each view gets a transparent-black margin (one
//   texel, or one 4×4 block for S3TC) and stToTex maps the data inside it, which filters exactly
//   as a transparent border colour does;
// - S3TC in sRGB needs WEBGL_compressed_texture_s3tc_srgb; without it BC1/BC3 are decoded on the
//   CPU into SRGB8_ALPHA8;
// - RGBA32F filtering needs OES_texture_float_linear; without it float data is uploaded as RGBA16F.
import type { DisplayCalibration, LightFieldLayout, LightFieldLayouts, ProgramInterface, Scene, SceneCamera } from './compiler';
import { depthProblem, kDepthHelp } from './depth';
import { decodeBc, layerBytes, type LightFieldData } from './lightfield';
import { Content, ContentTexts, Decode, Kind, Sampling, Wrap, defaultSampling, defaultWrap } from './modes';

export type TextureLayout = 'auto' | 'array' | 'volume';

export interface ProgramResult {
  ok: boolean;
  // The WebGL compiler's info log of the fragment shader (map it with Compiler.mapDriverLog).
  log: string;
  // A failure that is not the program's (the vertex stage or linking).
  error?: string;
}

interface Texture {
  texture: WebGLTexture;
  target: number;
  kind: Kind;
  data: LightFieldData;
  pad: number; // the transparent margin of the border wrap, in texels
  width: number; // padded
  height: number;
  sampling: Sampling;
  wrap: Wrap;
  unit: number;
  // The depth (docs/glsl-interface.md, "Depth"), made only for programs that read it.
  depth: WebGLTexture | null;
  depthUnit: number;
}

// A full-screen triangle; `ls_depth` places it in depth for embedding (0 otherwise).
const kVertexBody = `uniform float ls_depth;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, ls_depth, 1.0);
}
`;
// The frame (linear, premultiplied) shown over black, sRGB-encoded, as the desktop window shows it.
const kPresentFragment = `#version 300 es
precision highp float;
uniform highp sampler2D ls_frame;
out vec4 color;
vec3 encode(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
  color = vec4(encode(texelFetch(ls_frame, ivec2(gl_FragCoord.xy), 0).rgb), 1.0);
}
`;

function unit3(v: number[]): number[] {
  const l = Math.hypot(v[0], v[1], v[2]);
  return l > 0 ? [v[0] / l, v[1] / l, v[2] / l] : v;
}

// Column-major copy of a row-major scene matrix, as uniformMatrix4fv wants it.
function columnMajor(m: number[]): Float32Array {
  const r = new Float32Array(16);
  for (let row = 0; row < 4; ++row) for (let col = 0; col < 4; ++col) r[col * 4 + row] = m[row * 4 + col];
  return r;
}

export function invert(m: number[]): number[] | null {
  // General 4×4 inverse (row-major), by cofactors.
  const a = m, inv = new Array(16);
  inv[0] = a[5] * a[10] * a[15] - a[5] * a[11] * a[14] - a[9] * a[6] * a[15] + a[9] * a[7] * a[14] + a[13] * a[6] * a[11] - a[13] * a[7] * a[10];
  inv[4] = -a[4] * a[10] * a[15] + a[4] * a[11] * a[14] + a[8] * a[6] * a[15] - a[8] * a[7] * a[14] - a[12] * a[6] * a[11] + a[12] * a[7] * a[10];
  inv[8] = a[4] * a[9] * a[15] - a[4] * a[11] * a[13] - a[8] * a[5] * a[15] + a[8] * a[7] * a[13] + a[12] * a[5] * a[11] - a[12] * a[7] * a[9];
  inv[12] = -a[4] * a[9] * a[14] + a[4] * a[10] * a[13] + a[8] * a[5] * a[14] - a[8] * a[6] * a[13] - a[12] * a[5] * a[10] + a[12] * a[6] * a[9];
  inv[1] = -a[1] * a[10] * a[15] + a[1] * a[11] * a[14] + a[9] * a[2] * a[15] - a[9] * a[3] * a[14] - a[13] * a[2] * a[11] + a[13] * a[3] * a[10];
  inv[5] = a[0] * a[10] * a[15] - a[0] * a[11] * a[14] - a[8] * a[2] * a[15] + a[8] * a[3] * a[14] + a[12] * a[2] * a[11] - a[12] * a[3] * a[10];
  inv[9] = -a[0] * a[9] * a[15] + a[0] * a[11] * a[13] + a[8] * a[1] * a[15] - a[8] * a[3] * a[13] - a[12] * a[1] * a[11] + a[12] * a[3] * a[9];
  inv[13] = a[0] * a[9] * a[14] - a[0] * a[10] * a[13] - a[8] * a[1] * a[14] + a[8] * a[2] * a[13] + a[12] * a[1] * a[10] - a[12] * a[2] * a[9];
  inv[2] = a[1] * a[6] * a[15] - a[1] * a[7] * a[14] - a[5] * a[2] * a[15] + a[5] * a[3] * a[14] + a[13] * a[2] * a[7] - a[13] * a[3] * a[6];
  inv[6] = -a[0] * a[6] * a[15] + a[0] * a[7] * a[14] + a[4] * a[2] * a[15] - a[4] * a[3] * a[14] - a[12] * a[2] * a[7] + a[12] * a[3] * a[6];
  inv[10] = a[0] * a[5] * a[15] - a[0] * a[7] * a[13] - a[4] * a[1] * a[15] + a[4] * a[3] * a[13] + a[12] * a[1] * a[7] - a[12] * a[3] * a[5];
  inv[14] = -a[0] * a[5] * a[14] + a[0] * a[6] * a[13] + a[4] * a[1] * a[14] - a[4] * a[2] * a[13] - a[12] * a[1] * a[6] + a[12] * a[2] * a[5];
  inv[3] = -a[1] * a[6] * a[11] + a[1] * a[7] * a[10] + a[5] * a[2] * a[11] - a[5] * a[3] * a[10] - a[9] * a[2] * a[7] + a[9] * a[3] * a[6];
  inv[7] = a[0] * a[6] * a[11] - a[0] * a[7] * a[10] - a[4] * a[2] * a[11] + a[4] * a[3] * a[10] + a[8] * a[2] * a[7] - a[8] * a[3] * a[6];
  inv[11] = -a[0] * a[5] * a[11] + a[0] * a[7] * a[9] + a[4] * a[1] * a[11] - a[4] * a[3] * a[9] - a[8] * a[1] * a[7] + a[8] * a[3] * a[5];
  inv[15] = a[0] * a[5] * a[10] - a[0] * a[6] * a[9] - a[4] * a[1] * a[10] + a[4] * a[2] * a[9] + a[8] * a[1] * a[6] - a[8] * a[2] * a[5];
  const det = a[0] * inv[0] + a[1] * inv[4] + a[2] * inv[8] + a[3] * inv[12];
  if (det === 0) return null;
  return inv.map((x: number) => x / det);
}

export const kIdentity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

// IEEE half from float (round to nearest even), for float data without float filtering.
// The texel arrays a layer is uploaded from, and an empty one of the same kind.
type TexelArray = Uint8Array | Uint16Array | Float32Array;
function sameKind(like: TexelArray, length: number): TexelArray {
  if (like instanceof Float32Array) return new Float32Array(length);
  if (like instanceof Uint16Array) return new Uint16Array(length);
  return new Uint8Array(length);
}

const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);
function toHalf(value: number): number {
  f32[0] = value;
  const x = u32[0];
  const sign = (x >>> 16) & 0x8000;
  const exp = (x >>> 23) & 0xff;
  let mant = x & 0x7fffff;
  if (exp === 0xff) return sign | 0x7c00 | (mant ? 0x200 : 0);
  let e = exp - 127 + 15;
  if (e >= 31) return sign | 0x7c00;
  if (e <= 0) {
    if (e < -10) return sign;
    mant |= 0x800000;
    const shift = 14 - e;
    let h = mant >>> shift;
    if ((mant >>> (shift - 1)) & 1 && ((mant & ((1 << (shift - 1)) - 1)) || h & 1)) h++;
    return sign | h;
  }
  let h = (e << 10) | (mant >>> 13);
  if (mant & 0x1000 && (mant & 0xfff || h & 1)) h++;
  return sign | h;
}

function fromHalf(h: number): number {
  const sign = h & 0x8000 ? -1 : 1, exp = (h >> 10) & 31, mant = h & 1023;
  if (exp === 0) return sign * mant * 2 ** -24;
  if (exp === 31) return mant ? NaN : sign * Infinity;
  return sign * (1 + mant / 1024) * 2 ** (exp - 15);
}

export class Renderer {
  readonly gl: WebGL2RenderingContext;
  private vao: WebGLVertexArrayObject;
  private program: WebGLProgram | null = null;
  private iface: ProgramInterface | null = null;
  private locations = new Map<string, WebGLUniformLocation | null>();
  private textures = new Map<number, Texture>();
  private supplied = new Map<number, LightFieldData>();
  private scene: Scene = { cameras: [], lightfields: [], uniforms: {}, tracks: 0, animationEnd: 0 };
  private overrides = new Map<string, number[]>();
  private fbo: WebGLFramebuffer | null = null;
  private frame: WebGLTexture | null = null;
  private frameWidth = 0;
  private frameHeight = 0;
  private present: WebGLProgram;
  private readonly frameFormat: number;
  private readonly s3tcSrgb: WEBGL_compressed_texture_s3tc_srgb | null;
  private readonly floatLinear: boolean;
  layout: TextureLayout = 'auto';
  // Frame state (docs/glsl-interface.md, "Frame state").
  time = 0;
  mouse = new Float32Array(4);
  keys = new Uint32Array(8);
  // LiFrameIndex() and LiFrameCount(): the frame being averaged, and how many are.
  frameIndex = 0;
  frameCount = 1;
  // The running sum of a refinement's frames, bottom row first as GL reads them.
  private sum: Float64Array | null = null;
  private summed = 0;
  // Camera 0's frame, replaced (orbit, zoom) by the page; null: the scene's.
  viewCamera: SceneCamera | null = null;
  // The panel render (docs/web.md, "Panel render"): a lenticular display's calibration and view
  // cone (degrees), for a program compiled with display rays; every frame is then its three
  // subpixel passes (runtime::render_panel's). null: ordinary frames.
  display: { calibration: DisplayCalibration; viewCone: number } | null = null;
  private displaySubpixel = 0;

  constructor(gl: WebGL2RenderingContext) {
    this.gl = gl;
    const colorFloat = gl.getExtension('EXT_color_buffer_float');
    this.frameFormat = colorFloat ? gl.RGBA32F : gl.RGBA8;
    this.floatLinear = !!gl.getExtension('OES_texture_float_linear');
    gl.getExtension('WEBGL_compressed_texture_s3tc');
    this.s3tcSrgb = gl.getExtension('WEBGL_compressed_texture_s3tc_srgb');
    this.vao = gl.createVertexArray()!;
    const present = this.link(`#version 300 es\n${kVertexBody}`, kPresentFragment);
    if (!present.program) throw new Error(`the present shader did not compile: ${present.log}`);
    this.present = present.program;
  }

  capabilities() {
    return {
      floatFrame: this.frameFormat === this.gl.RGBA32F,
      floatLinear: this.floatLinear,
      s3tcSrgb: !!this.s3tcSrgb,
      renderer: String(this.gl.getParameter(this.gl.RENDERER)),
    };
  }

  setScene(scene: Scene) {
    // Textures survive when their light field's sampling and wrap are unchanged.
    for (const [id, t] of this.textures) {
      const lf = scene.lightfields[id];
      if (!lf || lf.sampling !== t.sampling || lf.wrap !== t.wrap) this.dropTexture(id);
    }
    this.scene = scene;
  }

  // The data of light field `id` of the scene (fetched or dropped by the page).
  setLightField(id: number, data: LightFieldData) {
    this.supplied.set(id, data);
    this.dropTexture(id);
  }
  lightField(id: number): LightFieldData | undefined { return this.supplied.get(id); }
  clearLightFields() {
    for (const id of [...this.textures.keys()]) this.dropTexture(id);
    this.supplied.clear();
  }

  setUniform(name: string, values: number[]) { this.overrides.set(name, values); }
  clearUniforms() { this.overrides.clear(); }
  // What a uniform is set to: an override, else the scene's value, else the program's default.
  uniformValue(name: string): number[] | undefined {
    const u = this.iface?.uniforms.find((x) => x.name === name);
    if (!u) return undefined;
    for (const v of [this.overrides.get(name), this.scene.uniforms[name], u.default ?? undefined])
      if (v && v.length === u.components) return v;
    return new Array(u.components).fill(0);
  }

  private dropTexture(id: number) {
    const t = this.textures.get(id);
    if (t) this.gl.deleteTexture(t.texture);
    if (t?.depth) this.gl.deleteTexture(t.depth);
    this.textures.delete(id);
  }

  private link(vertex: string, fragment: string): { program: WebGLProgram | null; log: string; stage?: string } {
    const gl = this.gl;
    const compile = (type: number, text: string) => {
      const s = gl.createShader(type)!;
      gl.shaderSource(s, text);
      gl.compileShader(s);
      return s;
    };
    const vs = compile(gl.VERTEX_SHADER, vertex);
    const fs = compile(gl.FRAGMENT_SHADER, fragment);
    const program = gl.createProgram()!;
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.linkProgram(program);
    // Status is asked only after linking, so that a browser that compiles in parallel can.
    let result: { program: WebGLProgram | null; log: string; stage?: string } = { program, log: '' };
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      if (!gl.getShaderParameter(fs, gl.COMPILE_STATUS)) result = { program: null, log: gl.getShaderInfoLog(fs) ?? '', stage: 'fragment' };
      else if (!gl.getShaderParameter(vs, gl.COMPILE_STATUS)) result = { program: null, log: gl.getShaderInfoLog(vs) ?? '', stage: 'vertex' };
      else result = { program: null, log: gl.getProgramInfoLog(program) ?? '', stage: 'link' };
      gl.deleteProgram(program);
    }
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    return result;
  }

  // How each light field of the scene is (or, once uploaded, will be) stored and sampled, by id:
  // what the compiler writes the program for (Compiler.compile's `layouts`, the compile options'
  // lightfield_layouts), as the desktop runtime's Renderer::layouts_for says it.
  layouts(): LightFieldLayouts {
    const layouts: LightFieldLayouts = {};
    this.scene.lightfields.forEach((ref, id) => {
      const t = this.textures.get(id);
      const data = t ? t.data : this.supplied.get(id);
      const colour = !!data && data.content === ContentTexts[Content.color];
      layouts[id] = {
        sampling: ref.sampling,
        wrap: ref.wrap,
        identity: ref.identity,
        volume: t ? t.target === this.gl.TEXTURE_3D : colour && this.useVolume(data!),
        sphere: t ? t.kind === Kind.sphere_plane : colour && data!.geometry.parameterization === 'sphere-plane',
        decode: Decode.none, // WebGL decodes sRGB in the texture unit (SRGB8_ALPHA8)
      };
    });
    return layouts;
  }

  // Takes the compiler's `#version 300 es` text and interface, written for the light fields as
  // layouts() says they are stored; the text is linked as it is, with nothing added. Light fields
  // the program samples must have been supplied; each is uploaded on first use. The previous
  // program stays in use when this one fails.
  setProgram(glsl: string, iface: ProgramInterface): ProgramResult {
    // Light fields whose depth the program reads must have it (R0008, as the runtime binds).
    const depthIds = iface.lightfields_depth ?? [];
    for (const id of depthIds) {
      const data = this.supplied.get(id);
      const problem = data ? depthProblem(data) : '';
      if (problem) {
        const ref = this.scene.lightfields[id];
        const name = ref?.name ? `\`${ref.name}\`` : `#${id}`;
        return { ok: false, log: '', error: `error[R0008]: light field ${name} ${problem}\n  note: ${kDepthHelp}` };
      }
    }
    for (const id of iface.lightfields_used) this.ensureTexture(id, depthIds.includes(id));
    const stored = this.layouts();
    for (const id of iface.lightfields_used) {
      const written = iface.lightfield_layouts?.[id];
      const layout = stored[id];
      if (!layout) continue;
      const fits = written
        ? (Object.keys(layout) as (keyof LightFieldLayout)[]).every((k) => written[k] === layout[k])
        : !layout.volume && layout.decode === Decode.none;
      if (!fits)
        throw new Error(`the GLSL was not written for light field ${id} as it is stored (its layout or modes differ); ` +
                        'compile it with Renderer.layouts()');
    }
    const version = glsl.startsWith('#version') ? glsl.slice(0, glsl.indexOf('\n') + 1) : '#version 300 es\n';
    const fragment = glsl.startsWith('#version') ? glsl : version + glsl;
    const vertex = `${version}precision highp float;\nprecision highp int;\n${kVertexBody}`;
    const linked = this.link(vertex, fragment);
    if (!linked.program) {
      if (linked.stage === 'fragment') return { ok: false, log: linked.log };
      return { ok: false, log: linked.log, error: `the WebGL ${linked.stage} stage failed: ${linked.log}` };
    }
    if (this.program) this.gl.deleteProgram(this.program);
    this.program = linked.program;
    this.iface = iface;
    this.locations.clear();
    return { ok: true, log: '' };
  }

  hasProgram() { return this.program !== null; }
  programInterface() { return this.iface; }

  private ensureTexture(id: number, withDepth: boolean) {
    const existing = this.textures.get(id);
    if (existing && (!withDepth || existing.depth)) return;
    // A texture made before the program read the light field's depth is made again with it.
    if (existing) this.dropTexture(id);
    const data = this.supplied.get(id);
    if (!data) throw new Error(`light field #${id}${this.scene.lightfields[id] ? ` \`${this.scene.lightfields[id].name}\`` : ''} has no data`);
    this.upload(id, data, withDepth);
  }

  private useVolume(lf: LightFieldData): boolean {
    if (this.layout === 'array') return false;
    if (lf.content !== 'color' || lf.geometry.parameterization !== 'two-plane') return false;
    // S3TC has no 3D form: compressed light fields stay 2D arrays.
    if (lf.encoding === 'bc1' || lf.encoding === 'bc3') return false;
    const max3d = this.gl.getParameter(this.gl.MAX_3D_TEXTURE_SIZE) as number;
    const depth = lf.geometry.rows * (lf.geometry.cols + 2);
    return this.layout === 'volume' || (lf.width <= max3d && lf.height <= max3d && depth <= max3d);
  }

  private upload(id: number, lf: LightFieldData, withDepth: boolean) {
    const gl = this.gl;
    const maxSize = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
    const maxLayers = gl.getParameter(gl.MAX_ARRAY_TEXTURE_LAYERS) as number;
    const name = lf.name;
    if (lf.width > maxSize || lf.height > maxSize)
      throw new Error(`${name}: its views are ${lf.width}x${lf.height}; this WebGL allows ${maxSize} (MAX_TEXTURE_SIZE)`);
    if (lf.layers > maxLayers)
      throw new Error(`${name}: it has ${lf.layers} layers; this WebGL allows ${maxLayers} (MAX_ARRAY_TEXTURE_LAYERS)`);
    const ref = this.scene.lightfields[id];
    const sampling = ref ? ref.sampling : defaultSampling;
    const wrap = ref ? ref.wrap : defaultWrap;
    const rayTable = lf.content === ContentTexts[Content.ray_table];
    const kind = rayTable ? Kind.ray_table : lf.geometry.parameterization === 'sphere-plane' ? Kind.sphere_plane : Kind.two_plane;
    const volume = !rayTable && this.useVolume(lf);
    let encoding = lf.encoding;
    let payload = lf.payload;
    const compressed = encoding === 'bc1' || encoding === 'bc3';
    if (compressed && !this.s3tcSrgb) {
      payload = decodeBc(encoding as 'bc1' | 'bc3', payload, lf.width, lf.height, lf.layers);
      encoding = 'rgba8';
    }
    const stillCompressed = encoding === 'bc1' || encoding === 'bc3';
    // The border margin (sphere-plane light fields sample [0, 1] directly: clamp to edge there).
    const pad = wrap === Wrap.border && kind !== Kind.sphere_plane ? (stillCompressed ? 4 : 1) : 0;
    const w = lf.width, h = lf.height, W = w + 2 * pad, H = h + 2 * pad;

    // Texel data of one layer in the upload's format, with the margin.
    let internal: number, format = gl.RGBA, type: number;
    let bytesPerTexel = 4;
    // Float texels where the upload is half floats.
    let toHalves = false;
    if (rayTable) {
      internal = this.floatLinear ? gl.RGBA32F : gl.RGBA16F;
      type = this.floatLinear ? gl.FLOAT : gl.HALF_FLOAT;
      bytesPerTexel = 16;
    } else if (encoding === 'rgba8') {
      internal = gl.SRGB8_ALPHA8; type = gl.UNSIGNED_BYTE; bytesPerTexel = 4;
    } else if (encoding === 'rgba16f') {
      internal = gl.RGBA16F; type = gl.HALF_FLOAT; bytesPerTexel = 8;
    } else if (encoding === 'rgba32f') {
      internal = this.floatLinear ? gl.RGBA32F : gl.RGBA16F;
      type = this.floatLinear ? gl.FLOAT : gl.HALF_FLOAT;
      bytesPerTexel = 16;
    } else {
      internal = encoding === 'bc1' ? this.s3tcSrgb!.COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT : this.s3tcSrgb!.COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT;
      type = 0;
    }
    const srcLayer = layerBytes(encoding, w, h);
    const layerData = (index: number): Uint8Array => payload.subarray(index * srcLayer, (index + 1) * srcLayer);

    // Ray tables: position and direction multiplied by the existence flag, so that filtering
    // averages only the rays that exist (warp_lookup.glsl divides by the filtered flag).
    let rayData: Float32Array | null = null;
    if (rayTable) {
      const src = encoding === 'rgba16f'
        ? Float32Array.from(new Uint16Array(payload.buffer.slice(payload.byteOffset, payload.byteOffset + payload.byteLength)), fromHalf)
        : new Float32Array(payload.buffer.slice(payload.byteOffset, payload.byteOffset + payload.byteLength));
      const texels = w * h;
      for (let view = 0; view < lf.layers / 2; ++view) {
        const pos = view * 2 * texels * 4, dir = (view * 2 + 1) * texels * 4;
        for (let t = 0; t < texels; ++t) {
          const e = src[dir + t * 4 + 3] > 0.5 ? 1 : 0;
          for (let k = 0; k < 3; ++k) {
            src[pos + t * 4 + k] *= e;
            src[dir + t * 4 + k] *= e;
          }
          src[pos + t * 4 + 3] = e;
          src[dir + t * 4 + 3] = e;
        }
      }
      rayData = src;
    }
    const floatLayer = (index: number): Float32Array => {
      if (rayData) return rayData.subarray(index * w * h * 4, (index + 1) * w * h * 4);
      const l = layerData(index);
      return new Float32Array(l.buffer.slice(l.byteOffset, l.byteOffset + l.byteLength));
    };
    if (type === gl.HALF_FLOAT && (rayTable || encoding === 'rgba32f')) toHalves = true;

    // One layer as the upload's typed array, with the transparent margin.
    const uploadLayer = (index: number): TexelArray => {
      if (stillCompressed) {
        const src = layerData(index);
        if (!pad) return src;
        const block = encoding === 'bc1' ? 8 : 16;
        const bw = Math.ceil(w / 4), bh = Math.ceil(h / 4), BW = bw + 2, BH = bh + 2;
        const out = new Uint8Array(BW * BH * block);
        if (encoding === 'bc1') for (let b = 0; b < BW * BH; ++b) out.fill(0xff, b * 8 + 4, b * 8 + 8); // transparent black
        for (let by = 0; by < bh; ++by) out.set(src.subarray(by * bw * block, (by + 1) * bw * block), ((by + 1) * BW + 1) * block);
        return out;
      }
      let texels: TexelArray;
      if (rayTable || encoding === 'rgba32f') {
        const floats = floatLayer(index);
        texels = toHalves ? Uint16Array.from(floats, toHalf) : floats;
      } else if (encoding === 'rgba16f') { const l = layerData(index); texels = new Uint16Array(l.buffer.slice(l.byteOffset, l.byteOffset + l.byteLength)); }
      else texels = layerData(index);
      if (!pad) return texels;
      const perTexel = texels.length / (w * h);
      const out = sameKind(texels, W * H * perTexel);
      for (let y = 0; y < h; ++y)
        out.set(texels.subarray(y * w * perTexel, (y + 1) * w * perTexel), ((y + pad) * W + pad) * perTexel);
      return out;
    };
    void bytesPerTexel;

    const texture = gl.createTexture()!;
    const target = volume ? gl.TEXTURE_3D : gl.TEXTURE_2D_ARRAY;
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(target, texture);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    if (volume) {
      // Each row of views: [pad, column 0 … column Nu-1, pad]; the pads hold what a column index
      // just outside the row must see: transparent black (border), the edge view (clamp) or the
      // view at the row's other end (repeat).
      const cols = lf.geometry.cols, rows = lf.geometry.rows;
      gl.texStorage3D(gl.TEXTURE_3D, 1, internal, W, H, rows * (cols + 2));
      const zeros = (() => { const s = uploadLayer(0); return sameKind(s, s.length); })();
      const slice = (z: number, data: ArrayBufferView) => gl.texSubImage3D(gl.TEXTURE_3D, 0, 0, 0, z, W, H, 1, format, type, data);
      for (let r = 0; r < rows; ++r) {
        const base = r * (cols + 2);
        for (let c = 0; c < cols; ++c) slice(base + 1 + c, uploadLayer(r * cols + c));
        let left: ArrayBufferView = zeros, right: ArrayBufferView = zeros;
        if (wrap === Wrap.clamp) { left = uploadLayer(r * cols); right = uploadLayer(r * cols + cols - 1); }
        if (wrap === Wrap.repeat) { left = uploadLayer(r * cols + cols - 1); right = uploadLayer(r * cols); }
        slice(base, left);
        slice(base + cols + 1, right);
      }
    } else {
      gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, internal, W, H, lf.layers);
      for (let layer = 0; layer < lf.layers; ++layer) {
        const data = uploadLayer(layer);
        if (stillCompressed) gl.compressedTexSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, layer, W, H, 1, internal, data);
        else gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, layer, W, H, 1, format, type, data);
      }
    }
    const filter = sampling === Sampling.nearest ? gl.NEAREST : gl.LINEAR;
    const mode = wrap === Wrap.repeat ? gl.REPEAT : gl.CLAMP_TO_EDGE;
    gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, filter);
    gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(target, gl.TEXTURE_WRAP_S, mode);
    gl.texParameteri(target, gl.TEXTURE_WRAP_T, mode);
    // The volume's depth never leaves its slices; the pads do the views' wrap.
    if (volume) gl.texParameteri(target, gl.TEXTURE_WRAP_R, gl.CLAMP_TO_EDGE);
    const depth = withDepth ? this.uploadDepth(lf, pad, filter, mode) : null;
    const error = gl.getError();
    if (error !== gl.NO_ERROR) {
      gl.deleteTexture(texture);
      if (depth) gl.deleteTexture(depth);
      throw new Error(`${name}: uploading the light field failed (WebGL error 0x${error.toString(16)})`);
    }
    this.textures.set(id, { texture, target, kind, data: lf, pad, width: W, height: H, sampling, wrap, unit: 0, depth, depthUnit: 0 });
  }

  // The depth texture (runtime Renderer::upload_depth): a 2D array of one layer per view, each
  // texel (depth · e, e) with e = 1 where the depth is finite, (0, 0) where unknown or nothing;
  // the colour's filter and wrap, and its transparent margin for the border wrap (zero texels: no
  // depth, as the runtime's border colour 0), so that the colour's stToTex addresses both. RG32F
  // where float filtering exists, else RG16F (as the colour's float data).
  private uploadDepth(lf: LightFieldData, pad: number, filter: number, mode: number): WebGLTexture {
    const gl = this.gl, w = lf.width, h = lf.height, W = w + 2 * pad, H = h + 2 * pad;
    const views = lf.geometry.cols * lf.geometry.rows;
    const map = lf.depth!;
    const texture = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, texture);
    gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, this.floatLinear ? gl.RG32F : gl.RG16F, W, H, views);
    const view = new Float32Array(W * H * 2);
    for (let v = 0; v < views; ++v) {
      for (let y = 0; y < h; ++y) {
        for (let x = 0; x < w; ++x) {
          const z = map[(v * h + y) * w + x];
          const known = Number.isFinite(z);
          const o = ((y + pad) * W + x + pad) * 2;
          view[o] = known ? z : 0;
          view[o + 1] = known ? 1 : 0;
        }
      }
      if (this.floatLinear) gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, v, W, H, 1, gl.RG, gl.FLOAT, view);
      else gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, v, W, H, 1, gl.RG, gl.HALF_FLOAT, Uint16Array.from(view, toHalf));
    }
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_S, mode);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_T, mode);
    return texture;
  }

  textureLayout(id: number): 'array' | 'volume' | undefined {
    const t = this.textures.get(id);
    return t ? (t.target === this.gl.TEXTURE_3D ? 'volume' : 'array') : undefined;
  }

  private location(name: string): WebGLUniformLocation | null {
    let loc = this.locations.get(name);
    if (loc === undefined) {
      loc = this.gl.getUniformLocation(this.program!, name);
      this.locations.set(name, loc);
    }
    return loc;
  }

  private bindUniforms(width: number, height: number) {
    const gl = this.gl, iface = this.iface!;
    const L = (n: string) => this.location(n);
    let loc: WebGLUniformLocation | null;
    if ((loc = L('ls_resolution'))) gl.uniform2f(loc, width, height);
    if ((loc = L('ls_time'))) gl.uniform1f(loc, this.time);
    if ((loc = L('ls_mouse'))) gl.uniform4fv(loc, this.mouse);
    if ((loc = L('ls_keys'))) gl.uniform1uiv(loc, this.keys);
    if ((loc = L('ls_frame_index'))) gl.uniform1i(loc, this.frameIndex);
    if ((loc = L('ls_frame_count'))) gl.uniform1i(loc, this.frameCount);

    // Cameras: every slot the shader declares, in the canonical frame for this aspect (the page
    // passes frames computed by the scene library for the output's aspect).
    for (let i = 0; i < Math.max(1, iface.num_cameras); ++i) {
      const prefix = `ls_cameras[${i}].`;
      const f: SceneCamera = (i === 0 && this.viewCamera) || this.scene.cameras[i] || {
        name: '', id: i, position: [0, 0, 0], lowerLeft: [-1, -1, -1], right: [2, 0, 0], up: [0, 2, 0], lensSize: [0, 0], focalDistance: 1,
      };
      const set3 = (field: string, v: number[]) => { const l = L(prefix + field); if (l) gl.uniform3f(l, v[0], v[1], v[2]); };
      set3('position', f.position);
      set3('lowerLeft', f.lowerLeft);
      set3('right', f.right);
      set3('up', f.up);
      const r = unit3(f.right), u = unit3(f.up);
      set3('lensRight', r.map((x) => (x * f.lensSize[0]) / 2));
      set3('lensUp', u.map((x) => (x * f.lensSize[1]) / 2));
      if ((loc = L(prefix + 'lensSize'))) gl.uniform2f(loc, f.lensSize[0], f.lensSize[1]);
      if ((loc = L(prefix + 'focalDistance'))) gl.uniform1f(loc, f.focalDistance);
      if ((loc = L(prefix + 'focalScale'))) {
        const n = unit3([f.right[1] * f.up[2] - f.right[2] * f.up[1], f.right[2] * f.up[0] - f.right[0] * f.up[2], f.right[0] * f.up[1] - f.right[1] * f.up[0]]);
        const d = [0, 1, 2].map((k) => f.lowerLeft[k] - f.position[k]);
        const imageDistance = Math.abs(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]);
        gl.uniform1f(loc, f.focalDistance / imageDistance);
      }
    }

    if (this.display) this.bindDisplay();

    // Light fields: geometry, derived coefficients and the texture unit.
    let unit = 0;
    for (const id of iface.lightfields_used) {
      const t = this.textures.get(id);
      if (!t) continue;
      t.unit = unit++;
      const g = t.data.geometry;
      const ref = this.scene.lightfields[id];
      const toWorld = ref ? ref.transform : kIdentity;
      const toLocal = invert(toWorld) ?? kIdentity;
      const du = g.uvMax[0] - g.uvMin[0], dv = g.uvMax[1] - g.uvMin[1];
      const ds = g.stMax[0] - g.stMin[0], dt = g.stMax[1] - g.stMin[1];
      // A single row or column of views (or a degenerate rectangle) maps every ray to index 0.
      const ku = g.cols > 1 && du !== 0 ? (g.cols - 1) / du : 0;
      const kv = g.rows > 1 && dv !== 0 ? (g.rows - 1) / dv : 0;
      // stToTex maps onto the data inside the border margin: s'' = (s'·w + pad) / W.
      const sx = t.data.width / t.width, sy = t.data.height / t.height;
      const ox = t.pad / t.width, oy = t.pad / t.height;
      const stToTex = [
        (ds !== 0 ? 1 / ds : 0) * sx, (dt !== 0 ? -1 / dt : 0) * sy,
        (ds !== 0 ? -g.stMin[0] / ds : 0) * sx + ox, (dt !== 0 ? g.stMax[1] / dt : 0) * sy + oy,
      ];
      const w2l = columnMajor(toLocal), l2w = columnMajor(toWorld);
      for (const base of ['ls_lightfield_', 'ls_raytable_']) {
        const p = `${base}${id}.`;
        if ((loc = L(p + 'worldToLocal'))) gl.uniformMatrix4fv(loc, false, w2l);
        if ((loc = L(p + 'localToWorld'))) gl.uniformMatrix4fv(loc, false, l2w);
        if ((loc = L(p + 'uvRect'))) gl.uniform4f(loc, g.uvMin[0], g.uvMin[1], g.uvMax[0], g.uvMax[1]);
        if ((loc = L(p + 'stRect'))) gl.uniform4f(loc, g.stMin[0], g.stMin[1], g.stMax[0], g.stMax[1]);
        if ((loc = L(p + 'planeZ'))) gl.uniform2f(loc, g.uvZ, g.stZ);
        if ((loc = L(p + 'views'))) gl.uniform2i(loc, g.cols, g.rows);
        if ((loc = L(p + 'sampling'))) gl.uniform1i(loc, t.sampling);
        if ((loc = L(p + 'wrap'))) gl.uniform1i(loc, t.wrap);
        if ((loc = L(p + 'kind'))) gl.uniform1i(loc, t.kind);
        if ((loc = L(p + 'uvToView'))) gl.uniform4f(loc, ku, -kv, -g.uvMin[0] * ku, g.uvMax[1] * kv);
        if ((loc = L(p + 'stToTex'))) gl.uniform4fv(loc, stToTex);
        if ((loc = L(p + 'viewsF'))) gl.uniform2f(loc, g.cols, g.rows);
        if (t.kind === Kind.sphere_plane) {
          // docs/lightfield-format.md, "Sphere-plane geometry", in radians.
          const sp = g.sphere, deg = Math.PI / 180;
          const circle = Math.abs(sp.longitude[1] - sp.longitude[0] - 360) < 1e-9;
          const lonStep = circle ? (sp.longitude[1] - sp.longitude[0]) / g.cols : g.cols > 1 ? (sp.longitude[1] - sp.longitude[0]) / (g.cols - 1) : 0;
          const latStep = g.rows > 1 ? (sp.latitude[1] - sp.latitude[0]) / (g.rows - 1) : 0;
          const lat0 = g.rows > 1 ? sp.latitude[1] : 0.5 * (sp.latitude[0] + sp.latitude[1]);
          if ((loc = L(p + 'sphere'))) gl.uniform4f(loc, sp.center[0], sp.center[1], sp.center[2], sp.radius);
          if ((loc = L(p + 'angles'))) gl.uniform4f(loc, sp.longitude[0] * deg, lonStep * deg, lat0 * deg, latStep * deg);
          if ((loc = L(p + 'extent'))) gl.uniform2f(loc, sp.imageExtent[0], sp.imageExtent[1]);
          if ((loc = L(p + 'wrapsLongitude'))) gl.uniform1i(loc, circle ? 1 : 0);
        }
      }
      for (const sampler of ['ls_lf_tex_', 'ls_rt_tex_', 'ls_lf_vol_']) if ((loc = L(sampler + id))) gl.uniform1i(loc, t.unit);
      gl.activeTexture(gl.TEXTURE0 + t.unit);
      gl.bindTexture(t.target, t.texture);
      // The depth's unit after the colour's.
      if (t.depth && iface.lightfields_depth?.includes(id)) {
        t.depthUnit = unit++;
        if ((loc = L('ls_lf_depth_' + id))) gl.uniform1i(loc, t.depthUnit);
        gl.activeTexture(gl.TEXTURE0 + t.depthUnit);
        gl.bindTexture(gl.TEXTURE_2D_ARRAY, t.depth);
      }
    }

    // User uniforms: the program's default, then the scene's value, then the page's.
    for (const u of iface.uniforms) {
      const l = L(u.glsl_name);
      if (!l) continue;
      const values = this.uniformValue(u.name)!;
      const boolean = /^Lt(Bool|BVec)/.test(u.type);
      if (boolean || /^Lt(Int|IVec)/.test(u.type)) {
        const iv = Int32Array.from(values, (d) => (boolean ? (d !== 0 ? 1 : 0) : Math.round(d)));
        [gl.uniform1iv, gl.uniform2iv, gl.uniform3iv, gl.uniform4iv][u.components - 1]?.call(gl, l, iv);
      } else {
        const fv = Float32Array.from(values);
        if (u.components <= 4) [gl.uniform1fv, gl.uniform2fv, gl.uniform3fv, gl.uniform4fv][u.components - 1].call(gl, l, fv);
        else if (u.components === 9) gl.uniformMatrix3fv(l, false, fv);
        else if (u.components === 16) gl.uniformMatrix4fv(l, false, fv);
      }
    }
  }

  // The display rays' uniforms (stdlib/glsl/display_rays.part), as the runtime's
  // Renderer::bind_display sets them: the calibration's (derived by the runtime's
  // display_uniforms, in WebAssembly), the subpixel drawn, and the axis the lens of the camera the
  // program uses moves along, D · normalize(right) of that camera as drawn.
  private bindDisplay() {
    const gl = this.gl, iface = this.iface!, d = this.display!, c = d.calibration;
    const L = (n: string) => this.location(n);
    let loc: WebGLUniformLocation | null;
    const slot = iface.cameras_used.length === 1 ? (iface.cameras_used[0] ?? 0) : 0;
    const f: SceneCamera | undefined = (slot === 0 && this.viewCamera) || this.scene.cameras[slot];
    const axis = new Float32Array(3);
    if (f) axis.set(unit3(f.right).map((x) => x * f.focalDistance));
    if ((loc = L('ls_display_slot'))) gl.uniform1i(loc, slot);
    if ((loc = L('ls_display_axis'))) gl.uniform3fv(loc, axis);
    if ((loc = L('ls_display_lens'))) gl.uniform4f(loc, c.lens[0], c.lens[1], c.lens[2], c.lens[3]);
    if ((loc = L('ls_display_screen'))) gl.uniform2f(loc, c.screenW, c.screenH);
    if ((loc = L('ls_display_mode'))) gl.uniform4i(loc, this.displaySubpixel, c.invView ? 1 : 0, c.cellPattern, c.cellCount);
    if ((loc = L('ls_display_cells[0]'))) gl.uniform1fv(loc, Float32Array.from(c.cells));
    if ((loc = L('ls_display_cone'))) gl.uniform1f(loc, (d.viewCone * Math.PI) / 180);
  }

  // Draws one frame into the float frame buffer; returns the milliseconds until the GPU finished.
  draw(width: number, height: number): number {
    return this.drawBand(width, height, 0, height);
  }

  // Draws rows y … y + rows − 1 (from the bottom) of a width × height frame into the frame buffer,
  // which keeps the other rows: a heavy frame drawn band by band over several animation frames
  // leaves the page answering. Returns the milliseconds until the GPU finished.
  drawBand(width: number, height: number, y: number, rows: number): number {
    const gl = this.gl;
    if (!this.program) throw new Error('no program to draw');
    if (!this.fbo || width !== this.frameWidth || height !== this.frameHeight) {
      if (this.frame) gl.deleteTexture(this.frame);
      if (this.fbo) gl.deleteFramebuffer(this.fbo);
      this.frame = gl.createTexture()!;
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, this.frame);
      gl.texStorage2D(gl.TEXTURE_2D, 1, this.frameFormat, width, height);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      this.fbo = gl.createFramebuffer()!;
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.frame, 0);
      if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('the frame buffer is incomplete');
      this.frameWidth = width;
      this.frameHeight = height;
    }
    const start = performance.now();
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.viewport(0, 0, width, height);
    gl.disable(gl.BLEND);
    gl.disable(gl.DEPTH_TEST);
    gl.useProgram(this.program);
    this.bindUniforms(width, height);
    gl.bindVertexArray(this.vao);
    const whole = y <= 0 && rows >= height;
    if (!whole) {
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(0, y, width, rows);
    }
    if (this.display) {
      // The panel: the three subpixel passes through colour masks, as the runtime's show_panel
      // draws them (the first writes everything, the second green alone, the third blue alone),
      // then alpha 1 over it, as render_panel composes the panel image.
      for (let sub = 0; sub < 3; ++sub) {
        this.displaySubpixel = sub;
        const loc = this.location('ls_display_mode');
        if (loc) gl.uniform4i(loc, sub, this.display.calibration.invView ? 1 : 0, this.display.calibration.cellPattern,
                              this.display.calibration.cellCount);
        const all = sub === 0;
        gl.colorMask(all, all || sub === 1, all || sub === 2, all);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
      }
      this.displaySubpixel = 0;
      gl.colorMask(false, false, false, true);
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.colorMask(true, true, true, true);
    } else {
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    }
    if (!whole) gl.disable(gl.SCISSOR_TEST);
    // A one-pixel read inside the band waits for it (finish() need not block in a browser).
    const probe = this.frameFormat === gl.RGBA32F ? new Float32Array(4) : new Uint8Array(4);
    gl.readPixels(0, Math.max(0, y), 1, 1, gl.RGBA, this.frameFormat === gl.RGBA32F ? gl.FLOAT : gl.UNSIGNED_BYTE, probe);
    return performance.now() - start;
  }

  // Adds the frame just drawn to the running mean of a refinement (the first frame starts it) and
  // puts the mean into the frame, so that presentToCanvas() and readBack() show the mean.
  // Returns how many frames the mean holds.
  accumulate(first: boolean): number {
    const gl = this.gl, w = this.frameWidth, h = this.frameHeight, n = w * h * 4;
    const float = this.frameFormat === gl.RGBA32F;
    const pixels = float ? new Float32Array(n) : new Uint8Array(n);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.readPixels(0, 0, w, h, gl.RGBA, float ? gl.FLOAT : gl.UNSIGNED_BYTE, pixels);
    if (first || !this.sum || this.sum.length !== n) {
      this.sum = new Float64Array(n);
      this.summed = 0;
    }
    const scale = float ? 1 : 1 / 255;
    for (let i = 0; i < n; ++i) this.sum[i] += pixels[i] * scale;
    ++this.summed;
    const mean = float ? new Float32Array(n) : new Uint8Array(n);
    for (let i = 0; i < n; ++i) mean[i] = float ? this.sum[i] / this.summed : Math.round((this.sum[i] / this.summed) * 255);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.frame);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, w, h, gl.RGBA, float ? gl.FLOAT : gl.UNSIGNED_BYTE, mean);
    return this.summed;
  }

  // The last frame onto the canvas (the default framebuffer), sRGB-encoded over black.
  presentToCanvas() {
    const gl = this.gl;
    if (!this.frame) return;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, this.frameWidth, this.frameHeight);
    gl.useProgram(this.present);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.frame);
    gl.uniform1i(gl.getUniformLocation(this.present, 'ls_frame'), 0);
    gl.bindVertexArray(this.vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  // The last frame: linear premultiplied RGBA floats, row 0 the top row (as lsrender's images).
  readBack(): { width: number; height: number; rgba: Float32Array } {
    const gl = this.gl, w = this.frameWidth, h = this.frameHeight;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    const rgba = new Float32Array(w * h * 4);
    if (this.frameFormat === gl.RGBA32F) {
      const bottomUp = new Float32Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, bottomUp);
      for (let y = 0; y < h; ++y) rgba.set(bottomUp.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
    } else {
      const bottomUp = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
      for (let y = 0; y < h; ++y) for (let i = 0; i < w * 4; ++i) rgba[y * w * 4 + i] = bottomUp[(h - 1 - y) * w * 4 + i] / 255;
    }
    return { width: w, height: h, rgba };
  }
}

// Straight-alpha sRGB8 from the frame (lsrender's 8-bit PNG encoding, runtime/src/image.cpp).
export function encodeStraightSrgb8(rgba: Float32Array): Uint8ClampedArray {
  const out = new Uint8ClampedArray(rgba.length);
  const enc = (linear: number) => {
    if (!(linear > 0)) return 0;
    if (linear >= 1) return 255;
    const c = linear <= 0.0031308 ? linear * 12.92 : 1.055 * Math.pow(linear, 1 / 2.4) - 0.055;
    return Math.floor(c * 255 + 0.5);
  };
  for (let i = 0; i < rgba.length; i += 4) {
    const a = Math.min(1, Math.max(0, rgba[i + 3]));
    if (a <= 0) continue;
    out[i] = enc(rgba[i] / a);
    out[i + 1] = enc(rgba[i + 1] / a);
    out[i + 2] = enc(rgba[i + 2] / a);
    out[i + 3] = Math.floor(a * 255 + 0.5);
  }
  return out;
}
