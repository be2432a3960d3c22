// The compiler in WebAssembly (web/wasm/api.cpp): the same C++ as lsc and the language server,
// behind a small typed API. Positions are LSP's: 0-based lines, UTF-16 columns.

export interface Position { line: number; character: number }
export interface Range { file: 'program' | 'scene'; from: Position; to: Position }
export interface Edit extends Range { text: string }
export interface QuickFix { title: string; edits: Edit[] }
export interface Note { message: string; range?: Range }
export interface Diagnostic extends Range {
  severity: 'error' | 'warning' | 'note';
  code: string;
  message: string;
  notes: Note[];
  fixes: QuickFix[];
}
export interface UniformInfo {
  name: string;
  glsl_name: string;
  type: string;
  components: number;
  default: number[] | null;
  // Whether it shows as a colour: declared LtColor, or `string widget = "color"`
  // (compiler::is_color_uniform).
  color: boolean;
  // Design metadata (docs/language.md), only the entries the program declares.
  metadata: UniformMetadata;
}
export interface UniformMetadata {
  min?: number;
  max?: number;
  step?: number;
  label?: string;
  help?: string;
  widget?: 'slider' | 'number' | 'color';
}
// How a light field is stored and sampled (compiler::LightFieldLayout): the compile options carry
// one per light field (CompileOptions::lightfield_layouts), and the text is written for them.
export interface LightFieldLayout {
  sampling: number; // 0 nearest, 1 quadralinear
  wrap: number; // 0 border, 1 clamp, 2 repeat
  identity: boolean; // the scene transform is the identity
  volume: boolean; // a 3D texture, else a 2D array of views
  sphere: boolean; // a sphere-plane light field
  decode: number; // 8-bit texels decoded per fetch: 0 none, 1 sRGB, 2 square root
}
export type LightFieldLayouts = Record<string, LightFieldLayout>;
export interface ProgramInterface {
  uniforms: UniformInfo[];
  cameras_used: number[];
  lightfields_used: number[];
  // Ids whose depth the program reads (LiSampleDepth; docs/glsl-interface.md, "Depth").
  lightfields_depth?: number[];
  // The layouts the text was written for, by light-field id (absent in an interface from an older
  // lsc: then every light field is taken to be a 2D array of texels that need no decoding).
  lightfield_layouts?: LightFieldLayouts;
  num_cameras: number;
  uses_time: boolean;
  uses_resolution: boolean;
  uses_mouse: boolean;
  uses_keys: boolean;
  // LiFrameIndex() or LiFrameCount(): drawn once per frame index and averaged (docs/language.md,
  // "Progressive refinement").
  uses_frame: boolean;
}
export interface CompileResult {
  ok: boolean;
  glsl: string;
  diagnostics: Diagnostic[];
  interface: ProgramInterface | null;
}
export interface Hover extends Range { markdown: string }
export interface CompletionItem { label: string; kind: string; detail: string; documentation: string; sortText: string }
export interface Completion extends Range { items: CompletionItem[] }
export interface SignatureHelp {
  signatures: { label: string; documentation: string; parameters: [number, number][] }[];
  activeSignature: number;
  activeParameter: number;
}
export interface SceneCamera {
  name: string; id: number;
  position: number[]; lowerLeft: number[]; right: number[]; up: number[];
  lensSize: number[]; focalDistance: number;
}
export interface SceneLightField {
  name: string; id: number; path: string; format: string;
  sampling: number; wrap: number; transform: number[]; identity: boolean; pathRange: Range;
}
export interface Scene {
  cameras: SceneCamera[]; lightfields: SceneLightField[]; uniforms: Record<string, number[]>;
  // The scene's [[track]]s, and the end of the last one in seconds (0 without tracks).
  tracks: number; animationEnd: number;
}
export interface SceneResult { ok: boolean; diagnostics: Diagnostic[]; scene?: Scene }
export interface Geometry {
  parameterization: 'two-plane' | 'sphere-plane';
  cols: number; rows: number;
  uvMin: number[]; uvMax: number[]; uvZ: number;
  stMin: number[]; stMax: number[]; stZ: number;
  sphere: { center: number[]; radius: number; longitude: number[]; latitude: number[]; imageExtent: number[] };
}
export interface Manifest {
  ok: boolean; error?: string;
  content: 'color' | 'raytable';
  images: string; premultiplied: boolean | null;
  geometry: Geometry;
  viewFiles: string[];
}
// A lenticular display's calibration (a Looking Glass visual.json) as the runtime parses it, with
// the display rays' uniforms derived from it (runtime::display_uniforms).
export interface DisplayCalibration {
  serial: string;
  screenW: number; screenH: number;
  viewCone: number; // degrees
  lens: [number, number, number, number]; // lenticules across the width, tilt, center, subpixel step
  invView: boolean;
  cellPattern: number;
  cellCount: number;
  cells: number[]; // 60: per cell, the R, G and B offsets over the panel's width and height
}
export type DisplayCalibrationResult =
  | { ok: true; calibration: DisplayCalibration }
  // `error` as lsrender prints it: `LOCATION: error[CODE]: MESSAGE`.
  | { ok: false; code: string; error: string; location: string; message: string };
// What each light field of the scene holds, by name, once the page knows ("color" | "raytable").
export type LightFieldKinds = Record<string, string>;

interface Module {
  _malloc(n: number): number;
  _free(p: number): void;
  lengthBytesUTF8(s: string): number;
  stringToUTF8(s: string, p: number, n: number): void;
  UTF8ToString(p: number): string;
  [name: string]: any;
}

export class Compiler {
  private constructor(private readonly m: Module) {}

  // `moduleUrl`: where lightshop.mjs (and lightshop.wasm beside it) are served.
  static async load(moduleUrl: string): Promise<Compiler> {
    const factory = (await import(/* @vite-ignore */ moduleUrl)).default;
    return new Compiler(await factory());
  }

  private call(name: string, ...args: (string | number)[]): any {
    const allocated: number[] = [];
    const converted = args.map((a) => {
      if (typeof a !== 'string') return a;
      const n = this.m.lengthBytesUTF8(a) + 1;
      const p = this.m._malloc(n);
      this.m.stringToUTF8(a, p, n);
      allocated.push(p);
      return p;
    });
    try {
      return JSON.parse(this.m.UTF8ToString(this.m['_' + name](...converted)));
    } finally {
      allocated.forEach((p) => this.m._free(p));
    }
  }

  version(): string { return this.m.UTF8ToString(this.m._ls_version()); }
  // `layouts`: how the renderer stores each light field (Renderer.layouts()), so that the text is
  // written for them and the renderer links it unchanged.
  // `displayRays`: every pixel's ray a lenticular panel's subpixel's (lsrender --display).
  compile(source: string, sceneToml = '', kinds: LightFieldKinds = {}, layouts: LightFieldLayouts = {},
          displayRays = false): CompileResult {
    return this.call('ls_compile', source, sceneToml, JSON.stringify(kinds), JSON.stringify(layouts), displayRays ? 1 : 0);
  }
  hover(source: string, sceneToml: string, kinds: LightFieldKinds, at: Position): Hover | null {
    return this.call('ls_hover', source, sceneToml, JSON.stringify(kinds), at.line, at.character);
  }
  complete(source: string, sceneToml: string, kinds: LightFieldKinds, at: Position): Completion {
    return this.call('ls_complete', source, sceneToml, JSON.stringify(kinds), at.line, at.character);
  }
  signatureHelp(source: string, sceneToml: string, kinds: LightFieldKinds, at: Position): SignatureHelp | null {
    return this.call('ls_signature_help', source, sceneToml, JSON.stringify(kinds), at.line, at.character);
  }
  // The WebGL compiler's log for the program's shader, as diagnostics at the program's lines.
  mapDriverLog(source: string, log: string): Diagnostic[] { return this.call('ls_map_driver_log', source, log); }
  // The scene at `time` seconds: its tracks evaluated there by the scene library (scene::animate,
  // the evaluator of lsrender --time and --frames).
  scene(sceneToml: string, aspect: number, time = 0): SceneResult { return this.call('ls_scene', sceneToml, aspect, time); }
  // A calibration file's text, parsed and checked by the runtime's parser (R0109 as lsrender).
  displayCalibration(text: string, name: string): DisplayCalibrationResult {
    return this.call('ls_display_calibration', text, name);
  }
  // The focal distance, along `camera`'s axis (a frame as scene() gives it), that puts the point at
  // `depth` along the centre ray through pixel (x, y), from the lower left, of a width × height
  // output on the focal plane: the runtime's CameraDepth::focal_distance, the live window's.
  focalDistance(camera: SceneCamera, width: number, height: number, x: number, y: number, depth: number): number {
    return this.m._ls_focal_distance(...camera.position, ...camera.lowerLeft, ...camera.right, ...camera.up, width, height, x, y, depth);
  }
  parseManifest(text: string, name: string, requireImages: boolean): Manifest {
    return this.call('ls_parse_manifest', text, name, requireImages ? 1 : 0);
  }
}
