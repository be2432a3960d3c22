// The compiler in WebAssembly (web/wasm/api.cpp): the same C++ as lsc and the language server,
// behind a small typed API. Positions are LSP's: 0-based lines, UTF-16 columns.

// The types of what the module returns are generated from the C++ (web/wasm/types.cpp writes
// build/wasm/lightshop.d.ts from exports.def, api_shape.def and the compiler's interface.def).
import type {
  CompileResult, Completion, CompletionItem, Diagnostic, DisplayCalibration, DisplayCalibrationResult, Edit, Geometry, Hover, LightFieldLayout, LightShopCalls,
  LightShopModule, Manifest, Note, Position, ProgramInterface, QuickFix, Range, Scene, SceneCamera, SceneLightField,
  SceneResult, SignatureHelp, UniformInfo, UniformMetadata, Vocabulary,
} from 'lightshop-wasm';

export type {
  CompileResult, Completion, CompletionItem, Diagnostic, DisplayCalibration, DisplayCalibrationResult, Edit, Geometry, Hover, LightFieldLayout, Manifest, Note,
  Position, ProgramInterface, QuickFix, Range, Scene, SceneCamera, SceneLightField, SceneResult, SignatureHelp,
  UniformInfo, UniformMetadata, Vocabulary,
};

// How the page stores each light field, by id (Renderer.layouts()): the compile options carry
// one per light field (CompileOptions::lightfield_layouts), and the text is written for them.
export type LightFieldLayouts = Record<string, LightFieldLayout>;
// What each light field of the scene holds, by name, once the page knows ("color" | "ray-table").
export type LightFieldKinds = Record<string, string>;

// The exported functions that return JSON text, and the call of one with the page's arguments.
type JsonCall = { [K in keyof LightShopCalls]: LightShopCalls[K]['json'] extends true ? K : never }[keyof LightShopCalls];
type Args<K extends keyof LightShopCalls> = LightShopCalls[K]['args'];
type Result<K extends keyof LightShopCalls> = LightShopCalls[K]['result'];

export class Compiler {
  private constructor(private readonly m: LightShopModule) {}

  // `moduleUrl`: where lightshop.mjs (and lightshop.wasm beside it) are served.
  static async load(moduleUrl: string): Promise<Compiler> {
    const module = (await import(/* @vite-ignore */ moduleUrl)) as typeof import('lightshop-wasm');
    return new Compiler(await module.default());
  }

  private call<K extends JsonCall>(name: K, ...args: Args<K>): Result<K> {
    const allocated: number[] = [];
    const converted = (args as readonly (string | number)[]).map((a) => {
      if (typeof a !== 'string') return a;
      const n = this.m.lengthBytesUTF8(a) + 1;
      const p = this.m._malloc(n);
      this.m.stringToUTF8(a, p, n);
      allocated.push(p);
      return p;
    });
    try {
      const entry = this.m[`_${name}`] as (...pointers: number[]) => number;
      return JSON.parse(this.m.UTF8ToString(entry(...converted))) as Result<K>;
    } finally {
      allocated.forEach((p) => this.m._free(p));
    }
  }

  version(): string { return this.m.UTF8ToString(this.m._ls_version()); }
  // The language's words as the compiler's lexer knows them (vocabulary.def), for highlighting.
  vocabulary(): Vocabulary { return this.call('ls_vocabulary'); }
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
