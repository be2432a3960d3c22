// The playground: the editor, the render beside it (recompiled as you type, the last good image
// kept while there are errors), controls for the program's uniforms, orbit and zoom, frame time,
// the examples, drag and drop of light fields, and share links.
import type { EditorView } from '@codemirror/view';
import { Compiler, type CompileResult, type Diagnostic, type DisplayCalibration, type LightFieldKinds, type ProgramInterface, type Scene, type SceneCamera, type UniformInfo } from './compiler';

// A 3-vector from its components (the scene's camera vectors are tuples).
type Vec3 = [number, number, number];
const vec3 = (component: (k: 0 | 1 | 2) => number): Vec3 => [component(0), component(1), component(2)];
import { createEditor, showDiagnostics } from './editor';
import { LightFieldError, loadFolder, loadQuilt, parseLsf, quiltLayout, type ImageDecoder, type LightFieldData } from './lightfield';
import { depthAt, depthProblem, kDepthHelp, type DepthSource } from './depth';
import { encodeStraightSrgb8, invert, kIdentity, Renderer } from './renderer';

interface Example { id: string; title: string; program: string; scene: string; size?: [number, number] }

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

class Page {
  compiler!: Compiler;
  renderer!: Renderer;
  editor!: EditorView;
  examples: Example[] = [];
  example: Example | null = null;
  sceneToml = '';
  scene: Scene | null = null;
  sceneBase = '';
  kinds: LightFieldKinds = {};
  width = 384;
  height = 384;
  lastResult: CompileResult | null = null;
  lastDiagnostics: Diagnostic[] = [];
  lastFrameMs = 0;
  framesDrawn = 0;
  firstImageMs = 0; // from navigation start to the first image on the canvas
  compileMs = 0;
  generation = 0; // bumped on every edit; a render that finishes late for an older text is dropped
  animating = false;
  // When set, LiTime() is this many seconds instead of the time since the page opened.
  fixedTime: number | null = null;
  startTime = performance.now();
  orbit = { yaw: 0, pitch: 0, zoom: 1 };
  // The focal distance of camera 0 a Shift+click set (docs/web.md, "Click to focus"), and the
  // last click's focus: the pixel (from the lower left), the depth along its ray, the distance.
  focalDistance: number | null = null;
  focus: { pixel: [number, number]; depth: number; distance: number } | null = null;
  errors: string[] = [];
  // The panel render (docs/web.md, "Panel render"): the calibration loaded last, whether the
  // canvas shows the panel (at the calibration's screenW × screenH), and the size to go back to.
  calibration: DisplayCalibration | null = null;
  panel = false;
  private ordinarySize: [number, number] = [384, 384];
  // The time the scene's tracks were evaluated at for the frame being drawn (docs/web.md,
  // "Tracks"); null when the scene has none.
  trackTime: number | null = null;
  ready!: Promise<void>;
  // For tests and embedding experiments from the console.
  modules = { encodeStraightSrgb8 };
  private compilePending = false;

  async start() {
    this.renderer = new Renderer(this.glContext());
    this.compiler = await Compiler.load(new URL('lightshop.mjs', document.baseURI).href);
    $('version').textContent = `LightShop ${this.compiler.version()}`;
    this.examples = await (await fetch('examples/index.json')).json();
    const select = $<HTMLSelectElement>('examples');
    for (const e of this.examples) select.add(new Option(e.title, e.id));
    select.onchange = () => this.loadExample(select.value).catch((e) => this.showError(e));
    const shared = this.readShareLink();
    const id = shared?.example ?? this.examples[0].id;
    select.value = id;
    this.editor = createEditor($('editor'), '', {
      compiler: this.compiler,
      scene: () => this.sceneToml,
      kinds: () => this.kinds,
      onChange: () => this.scheduleCompile(),
    });
    this.setupCanvas();
    this.setupDrop();
    $('share').onclick = () => this.share();
    $('record').onclick = () => (this.recording ? this.stopRecording() : this.startRecording());
    $<HTMLInputElement>('open-calibration').onchange = (ev) => {
      const input = ev.target as HTMLInputElement;
      const file = input.files?.[0];
      if (file) file.text().then((text) => this.loadCalibration(text, file.name)).catch((e) => this.showError(e));
      input.value = '';
    };
    $<HTMLInputElement>('panel').onchange = (ev) => this.setPanel((ev.target as HTMLInputElement).checked);
    this.setupTimeline();
    $<HTMLInputElement>('open-lsf').onchange = (ev) => {
      const files = (ev.target as HTMLInputElement).files;
      if (files && files.length) this.dropFiles([...files].map((f) => ({ path: f.name, file: f }))).catch((e) => this.showError(e));
    };
    await this.loadExample(id, shared?.program);
  }

  glContext(): WebGL2RenderingContext {
    const canvas = $<HTMLCanvasElement>('view');
    const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true, premultipliedAlpha: true });
    if (!gl) throw new Error('this browser has no WebGL2');
    return gl;
  }

  showError(e: unknown) {
    const message = e instanceof Error ? e.message : String(e);
    this.errors.push(message);
    const box = $('error');
    box.textContent = message;
    box.hidden = false;
  }
  clearError() { $('error').hidden = true; }

  async loadExample(id: string, program?: string) {
    const example = this.examples.find((e) => e.id === id);
    if (!example) throw new Error(`no example \`${id}\``);
    this.example = example;
    this.clearError();
    this.sceneBase = new URL(`examples/${example.id}/`, document.baseURI).href;
    const [source, toml] = await Promise.all([
      fetch(new URL(example.program, this.sceneBase)).then((r) => r.text()),
      fetch(new URL(example.scene, this.sceneBase)).then((r) => r.text()),
    ]);
    this.ordinarySize = example.size ?? [384, 384];
    [this.width, this.height] = this.panel && this.calibration ? [this.calibration.screenW, this.calibration.screenH] : this.ordinarySize;
    this.sceneToml = toml;
    this.orbit = { yaw: 0, pitch: 0, zoom: 1 };
    this.focalDistance = null;
    this.focus = null;
    this.renderer.clearLightFields();
    this.renderer.clearUniforms();
    this.kinds = {};
    this.updateScene();
    // The light fields the scene names, fetched beside it.
    await Promise.all((this.scene?.lightfields ?? []).map(async (lf) => {
      const url = new URL(lf.path, this.sceneBase);
      const response = await fetch(url);
      if (!response.ok) throw new LightFieldError(`${lf.path}: cannot fetch (${response.status})`);
      const data = parseLsf(this.compiler, lf.path, await response.arrayBuffer());
      this.renderer.setLightField(lf.id, data);
      this.kinds[lf.name] = data.content;
    }));
    this.fillDropTargets();
    const text = program ?? source;
    this.editor.dispatch({ changes: { from: 0, to: this.editor.state.doc.length, insert: text } });
    this.compileNow();
  }

  // The scene at the current time: its tracks evaluated in WebAssembly by the scene library's
  // evaluator (scene::animate, lsrender's). False when it is refused (shown as an error).
  updateScene(): boolean {
    const time = this.currentTime();
    const r = this.compiler.scene(this.sceneToml, this.width / this.height, time);
    if (!r.ok || !r.scene) {
      this.showError(`scene.toml: ${r.diagnostics.map((d) => `${d.from.line + 1}:${d.from.character + 1}: error[${d.code}]: ${d.message}`).join('; ')}`);
      return false;
    }
    this.scene = r.scene;
    this.trackTime = r.scene.tracks > 0 ? time : null;
    this.renderer.setScene(r.scene);
    this.applyOrbit();
    this.showTimeline();
    return true;
  }

  // LiTime() and the tracks' time: fixed (paused, scrubbed, or set from the console), else the
  // seconds since play started; a scene with tracks plays them over and over, from 0 to the end of
  // the last.
  currentTime(): number {
    if (this.fixedTime !== null) return this.fixedTime;
    const t = (performance.now() - this.startTime) / 1000;
    const end = this.scene && this.scene.tracks > 0 ? this.scene.animationEnd : 0;
    return end > 0 ? t % end : t;
  }

  // ---- tracks: play/pause and a scrubber over the scene's animation (docs/web.md, "Tracks")
  setupTimeline() {
    $('play').onclick = () => (this.fixedTime === null ? this.pause() : this.play());
    $<HTMLInputElement>('scrub').oninput = (ev) => this.seek(Number((ev.target as HTMLInputElement).value));
  }
  showTimeline() {
    const tracks = this.scene?.tracks ?? 0;
    const box = $('timeline');
    box.hidden = tracks === 0;
    if (!tracks || !this.scene) return;
    const scrub = $<HTMLInputElement>('scrub');
    scrub.max = String(this.scene.animationEnd);
    scrub.step = String(1 / 24);
    const t = this.currentTime();
    if (document.activeElement !== scrub) scrub.value = String(t);
    $('play').textContent = this.fixedTime === null ? 'Pause' : 'Play';
    $('time').textContent = `${t.toFixed(2)} s of ${this.scene.animationEnd.toFixed(2)} s`;
  }
  // Stops the clock where it is, and shows that time.
  pause() {
    this.fixedTime = this.currentTime();
    this.animating = false;
    this.showTimeline();
    this.render();
  }
  // Runs the clock on from where it stands.
  play() {
    const from = this.fixedTime ?? 0;
    this.fixedTime = null;
    this.startTime = performance.now() - from * 1000;
    this.render();
  }
  // Shows time `t` (seconds), paused there: LiTime() is `t` and the tracks are evaluated at `t`,
  // as lsrender --time t renders it.
  seek(t: number) {
    this.fixedTime = Number.isFinite(t) ? Math.max(0, t) : 0;
    this.render();
  }

  // ---- the panel render: a lenticular display's calibration (docs/web.md, "Panel render")
  // Parses and checks `text` (a visual.json called `name`) with the runtime's parser; a refused
  // one is shown with lsrender's words and leaves the page as it was. True when loaded; the
  // canvas then shows the panel.
  loadCalibration(text: string, name: string): boolean {
    const r = this.compiler.displayCalibration(text, name);
    const calibration = r.ok ? r.calibration : undefined;
    if (!calibration) {
      this.showError(r.error ?? `${name}: not loaded`);
      return false;
    }
    this.clearError();
    this.calibration = calibration;
    const toggle = $<HTMLInputElement>('panel');
    toggle.disabled = false;
    $('panel-name').textContent = `${calibration.serial || name} (${calibration.screenW}×${calibration.screenH})`;
    this.setPanel(true);
    return true;
  }
  // The canvas shows the panel (the program compiled with display rays, drawn at the panel's size
  // in three subpixel passes) or the ordinary view.
  setPanel(on: boolean) {
    const panel = on && this.calibration !== null;
    $<HTMLInputElement>('panel').checked = panel;
    if (panel && !this.panel) this.ordinarySize = [this.width, this.height];
    this.panel = panel;
    [this.width, this.height] = panel ? [this.calibration!.screenW, this.calibration!.screenH] : this.ordinarySize;
    this.renderer.display = panel ? { calibration: this.calibration!, viewCone: this.calibration!.viewCone } : null;
    this.updateScene();
    this.compileNow();
  }

  scheduleCompile() {
    ++this.generation;
    // At the end of the current task: edits dispatched together compile once, and a diagnostic
    // shows with the keystroke that caused it (a compile takes a few milliseconds).
    if (this.compilePending) return;
    this.compilePending = true;
    queueMicrotask(() => {
      this.compilePending = false;
      this.compileNow();
    });
  }

  compileNow() {
    const source = this.editor.state.doc.toString();
    const t0 = performance.now();
    const result = this.compiler.compile(source, this.sceneToml, this.kinds, this.renderer.layouts(), this.renderer.display !== null);
    this.compileMs = performance.now() - t0;
    let diagnostics = result.diagnostics;
    if (result.ok && result.interface) {
      try {
        const linked = this.renderer.setProgram(result.glsl, result.interface);
        if (!linked.ok) {
          // The browser's WebGL compiler is the validator of this build: its log, mapped back to
          // the program's lines by the compiler's driver-log mapping.
          diagnostics = diagnostics.concat(linked.error ? [] : this.compiler.mapDriverLog(source, linked.log));
          if (linked.error) this.showError(linked.error);
        } else {
          this.clearError();
          this.lastResult = result;
          this.buildControls(result.interface);
          this.animating = (result.interface.uses_time || (this.scene?.tracks ?? 0) > 0) && this.fixedTime === null;
          this.render();
        }
      } catch (e) {
        this.showError(e);
      }
    }
    this.lastDiagnostics = diagnostics;
    showDiagnostics(this.editor, diagnostics);
    const errors = diagnostics.filter((d) => d.severity === 'error').length;
    $('status').textContent = errors ? `${errors} error${errors > 1 ? 's' : ''} — showing the last good image` : `compiled in ${this.compileMs.toFixed(1)} ms`;
    $('status').className = errors ? 'bad' : 'good';
  }

  // Progressive refinement (docs/language.md): a program that reads LiFrameIndex() is drawn this
  // many times, one frame per animation frame, and the mean shown as it grows; any new render()
  // starts it over. As runtime::kDefaultFrameCount (runtime/include/lightshop/runtime/accumulate.h).
  refineCount = 256;
  refined = 0;
  private refinement = 0; // counts the pictures asked for: a frame or refinement of an older one stops

  render() {
    if (!this.renderer.hasProgram()) return;
    if (this.scene && this.scene.tracks > 0) {
      // The scene at this frame's time. A light-field transform that becomes or stops being the
      // identity changes the program's layouts: it is compiled again (which renders).
      const before = JSON.stringify(this.renderer.layouts());
      if (!this.updateScene()) return;
      if (JSON.stringify(this.renderer.layouts()) !== before) {
        this.compileNow();
        return;
      }
      this.animating = this.fixedTime === null;
    }
    const run = ++this.refinement;  // a newer picture abandons the one in progress
    this.drawing = false;
    if (this.lastResult?.interface?.uses_frame) {
      this.refined = 0;
      this.drawing = true;
      const step = (k: number) => {
        if (run !== this.refinement || !this.renderer.hasProgram()) return;
        this.drawFrame(k, this.refineCount);
        const more = run === this.refinement && this.refined < this.refineCount && k + 1 < this.refineCount;
        if (run === this.refinement) this.drawing = more;
        if (more) requestAnimationFrame(() => step(k + 1));
      };
      step(0);
      return;
    }
    this.drawBanded(run);
  }

  // A frame of the program in bands of about kBandMs, one band an animation frame, from the top
  // down; a newer render() abandons it. A frame that took less than kBandMs last time is one band,
  // drawn at once. The canvas shows the bands drawn so far over the frame before.
  private static readonly kBandMs = 25;
  drawing = false; // bands of a frame, or frames of a refinement, are left to draw
  drawnGeneration = -1; // the edit (generation) the last finished frame shows

  // Resolves once the picture asked for last is finished: its bands drawn, its refinement done.
  settled(): Promise<void> {
    return new Promise((resolve) => {
      const look = () => (this.drawing ? requestAnimationFrame(look) : resolve());
      look();
    });
  }

  private drawBanded(run: number) {
    const width = this.width, height = this.height, generation = this.generation;
    this.beginFrame(0, 1);
    const last = this.lastFrameMs;
    let rows = last > Page.kBandMs ? Math.max(1, Math.floor((height * Page.kBandMs) / last)) : height;
    let top = height, total = 0;
    const band = () => {
      if (run !== this.refinement || !this.renderer.hasProgram()) return;
      try {
        const n = Math.min(rows, top);
        const ms = this.renderer.drawBand(width, height, top - n, n);
        top -= n;
        total += ms;
        rows = Math.max(1, Math.floor((n * Page.kBandMs) / Math.max(ms, 0.01)));
        this.renderer.presentToCanvas();
      } catch (e) {
        this.drawing = false;
        this.refinement++;
        this.showError(e);
        return;
      }
      this.drawing = top > 0;  // (a newer render() returned above: this run is the newest)
      if (top > 0) {
        $('frame').textContent = `${width}×${height}, drawing ${Math.round((100 * (height - top)) / height)}%`;
        requestAnimationFrame(band);
        return;
      }
      this.lastFrameMs = total;
      this.drawnGeneration = generation;
      if (++this.framesDrawn === 1) this.firstImageMs = performance.now();
      $('frame').textContent = `${width}×${height}, frame ${total.toFixed(1)} ms`;
      if (this.animating) requestAnimationFrame(() => { if (this.animating) this.render(); });
    };
    band();
  }

  // The canvas at the output's size and the frame state of frame `index` of `count`.
  private beginFrame(index: number, count: number) {
    const canvas = $<HTMLCanvasElement>('view');
    if (canvas.width !== this.width || canvas.height !== this.height) {
      canvas.width = this.width;
      canvas.height = this.height;
    }
    // The tracks' time when the scene has tracks (the scene was evaluated there), else the clock.
    this.renderer.time = this.trackTime ?? this.currentTime();
    this.renderer.frameIndex = index;
    this.renderer.frameCount = count;
  }

  private drawFrame(index: number, count: number) {
    this.beginFrame(index, count);
    try {
      this.lastFrameMs = this.renderer.draw(this.width, this.height);
      if (count > 1) this.refined = this.renderer.accumulate(index === 0);
      this.renderer.presentToCanvas();
      if (++this.framesDrawn === 1) this.firstImageMs = performance.now();
      const refining = count > 1 ? (this.refined < count ? `, refining ${this.refined}/${count} frames` : `, refined: ${count} frames averaged`) : '';
      $('frame').textContent = `${this.width}×${this.height}, frame ${this.lastFrameMs.toFixed(1)} ms${refining}`;
    } catch (e) {
      this.refinement++;  // a failed frame ends the refinement
      this.drawing = false;
      this.showError(e);
    }
  }

  // ---- uniform controls, from the program's interface (with its metadata when present)
  buildControls(iface: ProgramInterface) {
    const box = $('controls');
    const key = JSON.stringify(iface.uniforms);
    if (box.dataset.key === key) return;
    box.dataset.key = key;
    box.replaceChildren();
    for (const u of iface.uniforms) box.appendChild(this.control(u));
  }

  // The control a uniform gets, from the same metadata as the desktop window (docs/language.md,
  // "Design metadata"): `widget` when given; otherwise a colour picker for a colour (LtColor),
  // a checkbox for LtBool, a slider when both `min` and `max` are given, else number fields.
  control(u: UniformInfo): HTMLElement {
    const m = u.metadata ?? {};
    const row = document.createElement('label');
    row.className = 'control';
    const name = document.createElement('span');
    name.textContent = m.label || u.name;
    name.title = `${u.type} ${u.name}${m.help ? ` — ${m.help}` : ''}`;
    row.appendChild(name);
    if (m.help) row.title = m.help;
    const value = this.renderer.uniformValue(u.name) ?? [];
    const set = (values: number[]) => { this.renderer.setUniform(u.name, values); this.render(); };
    if (u.color && (u.components === 3 || u.components === 4)) {
      // An LtVec4 colour is premultiplied (as LtColor): the picker edits the straight colour and
      // keeps the alpha the value has.
      const input = document.createElement('input');
      input.type = 'color';
      input.dataset.uniform = u.name;
      const alpha = u.components === 4 ? value[3] ?? 1 : 1;
      const straight = [0, 1, 2].map((k) => (alpha > 0 ? (value[k] ?? 0) / alpha : 0));
      const hex = (x: number) => Math.round(Math.min(1, Math.max(0, x)) * 255).toString(16).padStart(2, '0');
      input.value = `#${straight.map(hex).join('')}`;
      input.oninput = () => {
        const v = [1, 3, 5].map((i) => parseInt(input.value.slice(i, i + 2), 16) / 255);
        if (u.components === 3) return set(v);
        const a = this.renderer.uniformValue(u.name)?.[3] ?? 1;
        set([...v.map((x) => x * a), a]);
      };
      row.appendChild(input);
      return row;
    }
    if (u.type === 'LtBool') {
      const input = document.createElement('input');
      input.type = 'checkbox';
      input.dataset.uniform = u.name;
      input.checked = value[0] !== 0;
      input.onchange = () => set([input.checked ? 1 : 0]);
      row.appendChild(input);
      return row;
    }
    const integer = /^Lt(Int|IVec|BVec)/.test(u.type);
    const bounded = typeof m.min === 'number' && typeof m.max === 'number';
    const slider = m.widget === 'slider' || (m.widget === undefined && bounded);
    const inputs: HTMLInputElement[] = [];
    for (let k = 0; k < u.components; ++k) {
      const input = document.createElement('input');
      input.type = slider && bounded ? 'range' : 'number';
      if (typeof m.min === 'number') input.min = String(m.min);
      if (typeof m.max === 'number') input.max = String(m.max);
      input.step = typeof m.step === 'number' ? String(m.step) : integer ? '1' : input.type === 'range' ? String((m.max! - m.min!) / 200) : 'any';
      input.value = String(value[k] ?? 0);
      input.dataset.uniform = u.name;
      input.oninput = () => {
        const v = inputs.map((i) => Number(i.value));
        if (v.every(Number.isFinite)) set(v);
      };
      inputs.push(input);
      row.appendChild(input);
    }
    return row;
  }

  // ---- camera: orbit (drag) and zoom (wheel) of camera 0 around the point it looks at
  setupCanvas() {
    const canvas = $<HTMLCanvasElement>('view');
    let dragging: { x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (e) => {
      // Shift+click (the left button, Shift and no other modifier) focuses there, each click at
      // its own event's place as it comes, so a burst faster than the frames loses none.
      if (e.button === 0 && e.shiftKey && !e.ctrlKey && !e.altKey && !e.metaKey) {
        const rect = canvas.getBoundingClientRect();
        const x = Math.floor(((e.clientX - rect.left) / rect.width) * this.width);
        const y = this.height - 1 - Math.floor(((e.clientY - rect.top) / rect.height) * this.height);
        if (x >= 0 && x < this.width && y >= 0 && y < this.height) this.focusAt(x, y);
        return;
      }
      dragging = { x: e.clientX, y: e.clientY };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener('pointerup', () => { dragging = null; });
    canvas.addEventListener('pointermove', (e) => {
      const rect = canvas.getBoundingClientRect();
      const px = ((e.clientX - rect.left) / rect.width) * this.width;
      const py = (1 - (e.clientY - rect.top) / rect.height) * this.height;
      this.renderer.mouse.set([px, py, e.buttons & 1 ? 1 : 0, e.buttons & 2 ? 1 : 0]);
      if (!dragging) { if (this.lastResult?.interface?.uses_mouse) this.render(); return; }
      this.orbit.yaw += (e.clientX - dragging.x) * 0.005;
      this.orbit.pitch = Math.max(-1.2, Math.min(1.2, this.orbit.pitch + (e.clientY - dragging.y) * 0.005));
      dragging = { x: e.clientX, y: e.clientY };
      this.applyOrbit();
      this.render();
    });
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      this.orbit.zoom = Math.max(0.2, Math.min(5, this.orbit.zoom * Math.exp(e.deltaY * 0.001)));
      this.applyOrbit();
      this.render();
    }, { passive: false });
    canvas.addEventListener('dblclick', (e) => {
      if (e.shiftKey) return; // two Shift+clicks in a row focus twice; they do not reset
      this.orbit = { yaw: 0, pitch: 0, zoom: 1 };
      this.focalDistance = null;
      this.applyOrbit();
      this.render();
    });
  }

  // Focus camera 0, as shown, at output pixel (x, y) from the lower left: its focal distance set
  // to the depth its centre ray meets there in the light fields the program samples that have
  // depth (depthAt, the runtime's CameraDepth::at), by the runtime's CameraDepth::focal_distance.
  focusAt(x: number, y: number) {
    if (this.panel) {
      // A panel pixel's three subpixels look along three different views: no one ray to focus on.
      $('status').textContent = 'click to focus works in the ordinary view (untick Panel)';
      return;
    }
    const camera = this.renderer.viewCamera ?? this.scene?.cameras[0];
    const iface = this.renderer.programInterface();
    if (!camera || !iface || !this.scene) return;
    const sources: DepthSource[] = [];
    for (const id of iface.lightfields_used) {
      const data = this.renderer.lightField(id);
      const ref = this.scene.lightfields[id];
      if (!data || depthProblem(data)) continue;
      sources.push({ data, toLocal: (ref && invert(ref.transform)) || kIdentity, sampling: ref ? ref.sampling : 1, wrap: ref ? ref.wrap : 0 });
    }
    const status = $('status');
    if (!sources.length) {
      this.showError(`error[R0008]: no light field the program samples has depth, so there is no depth to focus at\n  note: ${kDepthHelp}`);
      return;
    }
    const depth = depthAt(camera, this.width, this.height, x, y, sources);
    if (!Number.isFinite(depth)) {
      status.textContent = `nothing with depth at pixel (${x}, ${y}): the focus stays`;
      return;
    }
    const distance = this.compiler.focalDistance(camera, this.width, this.height, x, y, depth);
    this.focus = { pixel: [x, y], depth, distance };
    this.focalDistance = distance;
    this.applyOrbit();
    status.textContent = `focused at pixel (${x}, ${y}): depth ${depth.toPrecision(6)}, focal distance ${distance.toPrecision(6)}`;
    status.className = 'good';
    this.render();
  }

  applyOrbit() {
    const base = this.scene?.cameras[0];
    if (!base || (this.orbit.yaw === 0 && this.orbit.pitch === 0 && this.orbit.zoom === 1)) {
      this.renderer.viewCamera = base && this.focalDistance !== null ? { ...base, focalDistance: this.focalDistance } : null;
      return;
    }
    // The pivot: the centre of the image plane carried out to the focal distance.
    const centre = [0, 1, 2].map((k) => base.lowerLeft[k] + 0.5 * base.right[k] + 0.5 * base.up[k]);
    const toCentre = [0, 1, 2].map((k) => centre[k] - base.position[k]);
    const len = Math.hypot(...toCentre);
    const forward = toCentre.map((x) => x / len);
    const n = [base.right[1] * base.up[2] - base.right[2] * base.up[1], base.right[2] * base.up[0] - base.right[0] * base.up[2], base.right[0] * base.up[1] - base.right[1] * base.up[0]];
    const nl = Math.hypot(...n);
    const imageDistance = Math.abs(toCentre[0] * n[0] + toCentre[1] * n[1] + toCentre[2] * n[2]) / nl;
    const reach = (base.focalDistance / imageDistance) * len;
    const pivot = vec3((k) => base.position[k] + forward[k] * reach);
    const upAxis = vec3((k) => base.up[k] / Math.hypot(...base.up));
    const rightAxis = vec3((k) => base.right[k] / Math.hypot(...base.right));
    const rotate = (v: Vec3, axis: Vec3, angle: number): Vec3 => {
      const c = Math.cos(angle), s = Math.sin(angle);
      const d = v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2];
      const cross: Vec3 = [axis[1] * v[2] - axis[2] * v[1], axis[2] * v[0] - axis[0] * v[2], axis[0] * v[1] - axis[1] * v[0]];
      return vec3((k) => v[k] * c + cross[k] * s + axis[k] * d * (1 - c));
    };
    const turn = (v: Vec3): Vec3 => rotate(rotate(v, upAxis, -this.orbit.yaw), rotate(rightAxis, upAxis, -this.orbit.yaw), -this.orbit.pitch);
    const point = (p: Vec3): Vec3 => {
      const rel = turn(vec3((k) => p[k] - pivot[k]));
      return vec3((k) => pivot[k] + rel[k]);
    };
    // Zoom moves the camera toward the pivot; the image plane keeps its place relative to the eye.
    const position = point(base.position);
    const lowerLeft = point(base.lowerLeft);
    const moved = vec3((k) => (pivot[k] - position[k]) * (1 - this.orbit.zoom));
    const camera: SceneCamera = {
      ...base,
      position: vec3((k) => position[k] + moved[k]),
      lowerLeft: vec3((k) => lowerLeft[k] + moved[k]),
      right: turn(base.right),
      up: turn(base.up),
      focalDistance: this.focalDistance ?? base.focalDistance * this.orbit.zoom,
    };
    this.renderer.viewCamera = camera;
  }

  // ---- light fields dropped on the page: an .lsf, a folder of views with lightfield.toml, or a quilt
  fillDropTargets() {
    const select = $<HTMLSelectElement>('drop-target');
    select.replaceChildren();
    for (const lf of this.scene?.lightfields ?? []) select.add(new Option(lf.name, String(lf.id)));
  }

  setupDrop() {
    const zone = document.body;
    zone.addEventListener('dragover', (e) => { e.preventDefault(); zone.classList.add('dragging'); });
    zone.addEventListener('dragleave', () => zone.classList.remove('dragging'));
    zone.addEventListener('drop', (e) => {
      e.preventDefault();
      zone.classList.remove('dragging');
      this.collectDropped(e.dataTransfer!).then((files) => this.dropFiles(files)).catch((err) => this.showError(err));
    });
  }

  async collectDropped(transfer: DataTransfer): Promise<{ path: string; file: File }[]> {
    const out: { path: string; file: File }[] = [];
    const entries = [...transfer.items].map((i) => i.webkitGetAsEntry?.()).filter((x): x is FileSystemEntry => !!x);
    const walk = async (entry: FileSystemEntry, prefix: string): Promise<void> => {
      if (entry.isFile) {
        out.push({ path: prefix + entry.name, file: await new Promise<File>((res, rej) => (entry as FileSystemFileEntry).file(res, rej)) });
      } else if (entry.isDirectory) {
        const reader = (entry as FileSystemDirectoryEntry).createReader();
        for (;;) {
          const batch = await new Promise<FileSystemEntry[]>((res, rej) => reader.readEntries(res, rej));
          if (!batch.length) break;
          for (const child of batch) await walk(child, `${prefix}${entry.name}/`);
        }
      }
    };
    if (entries.length) for (const e of entries) await walk(e, '');
    else for (const f of [...transfer.files]) out.push({ path: f.name, file: f });
    return out;
  }

  decodeImage: ImageDecoder = async (blob, name) => {
    let bitmap: ImageBitmap;
    try {
      bitmap = await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
    } catch {
      throw new LightFieldError(`${name}: not an image this browser can decode`);
    }
    // Read back through WebGL, which keeps straight alpha exactly (a 2D canvas premultiplies).
    const gl = this.renderer.gl;
    const texture = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, bitmap);
    const fbo = gl.createFramebuffer()!;
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
    const rgba = new Uint8Array(bitmap.width * bitmap.height * 4);
    gl.readPixels(0, 0, bitmap.width, bitmap.height, gl.RGBA, gl.UNSIGNED_BYTE, rgba);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.deleteFramebuffer(fbo);
    gl.deleteTexture(texture);
    const result = { width: bitmap.width, height: bitmap.height, rgba };
    bitmap.close();
    return result;
  };

  async dropFiles(files: { path: string; file: File }[]) {
    this.clearError();
    const target = Number($<HTMLSelectElement>('drop-target').value || 0);
    const ref = this.scene?.lightfields[target];
    if (!ref) throw new LightFieldError('the scene has no light field to replace');
    let data: LightFieldData;
    const manifest = files.find((f) => f.path.endsWith('lightfield.toml'));
    if (manifest) {
      const folder = manifest.path.slice(0, -'lightfield.toml'.length);
      const inFolder = new Map(files.filter((f) => f.path.startsWith(folder)).map((f) => [f.path.slice(folder.length), f.file as Blob]));
      data = await loadFolder(this.compiler, inFolder, this.decodeImage, folder.replace(/\/$/, '') || 'folder');
    } else if (files.length === 1 && files[0].path.toLowerCase().endsWith('.lsf')) {
      data = parseLsf(this.compiler, files[0].path, await files[0].file.arrayBuffer());
    } else if (files.length === 1 && quiltLayout(files[0].path)) {
      data = await loadQuilt(files[0].file, files[0].path, this.decodeImage);
    } else {
      throw new LightFieldError(`${files.map((f) => f.path).join(', ')}: drop an .lsf file, a folder holding lightfield.toml, or a quilt image named *_qs{cols}x{rows}a{aspect}.png`);
    }
    this.renderer.setLightField(ref.id, data);
    this.kinds[ref.name] = data.content;
    $('dropped').textContent = `${ref.name} ← ${data.name} (${data.geometry.cols}×${data.geometry.rows} views of ${data.width}×${data.height}, ${data.encoding})`;
    this.compileNow();
  }

  // ---- recording: the canvas as WebM (MediaRecorder on canvas.captureStream), saved as a download
  recording: { recorder: MediaRecorder; chunks: Blob[]; frame: number; stopped: Promise<Blob> } | null = null;
  lastRecording: Blob | null = null; // the last recording, for tests and the console

  startRecording() {
    if (this.recording) return;
    if (typeof MediaRecorder === 'undefined') {
      this.showError('this browser cannot record video (no MediaRecorder)');
      return;
    }
    const canvas = $<HTMLCanvasElement>('view');
    // A frame per display refresh, requested by hand: the canvas is only drawn when its picture
    // changes, and a stream fed by draws alone would hold a still view as one frame.
    const stream = canvas.captureStream(0);
    const track = stream.getVideoTracks()[0] as CanvasCaptureMediaStreamTrack;
    const type = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'].find((t) => MediaRecorder.isTypeSupported(t));
    if (!type) {
      this.showError('this browser cannot record WebM');
      return;
    }
    const recorder = new MediaRecorder(stream, { mimeType: type, videoBitsPerSecond: 8_000_000 });
    const chunks: Blob[] = [];
    recorder.ondataavailable = (e) => { if (e.data.size > 0) chunks.push(e.data); };
    const stopped = new Promise<Blob>((resolve) => {
      recorder.onstop = () => resolve(new Blob(chunks, { type: 'video/webm' }));
    });
    const tick = () => {
      if (!this.recording) return;
      track.requestFrame();
      this.recording.frame = requestAnimationFrame(tick);
    };
    this.recording = { recorder, chunks, frame: 0, stopped };
    recorder.start(250);
    tick();
    $('record').textContent = 'Stop recording';
  }

  async stopRecording(): Promise<Blob | null> {
    const r = this.recording;
    if (!r) return null;
    cancelAnimationFrame(r.frame);
    this.recording = null;
    r.recorder.stop();
    r.recorder.stream.getTracks().forEach((t) => t.stop());
    const blob = await r.stopped;
    this.lastRecording = blob;
    $('record').textContent = 'Record WebM';
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `lightshop-${this.example?.id ?? 'view'}.webm`;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
    return blob;
  }

  // ---- share links: the program (and the example it runs on) in the URL's fragment
  async share() {
    const bytes = new TextEncoder().encode(this.editor.state.doc.toString());
    let binary = '';
    bytes.forEach((b) => { binary += String.fromCharCode(b); });
    const encoded = btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
    const url = new URL(location.href);
    url.hash = `example=${encodeURIComponent(this.example?.id ?? '')}&program=${encoded}`;
    history.replaceState(null, '', url.href);
    $<HTMLInputElement>('share-url').value = url.href;
    try { await navigator.clipboard.writeText(url.href); } catch { /* the field shows it */ }
  }

  readShareLink(): { example?: string; program?: string } | null {
    const params = new URLSearchParams(location.hash.slice(1));
    const program = params.get('program');
    const example = params.get('example') ?? undefined;
    if (!program && !example) return null;
    let text: string | undefined;
    if (program) {
      try {
        const binary = atob(program.replace(/-/g, '+').replace(/_/g, '/'));
        text = new TextDecoder().decode(Uint8Array.from(binary, (c) => c.charCodeAt(0)));
      } catch {
        this.showError('the share link does not hold a program (it is not base64)');
      }
    }
    return { example: this.examples.some((e) => e.id === example) ? example : undefined, program: text };
  }
}

const page = new Page();
// For the tests and for people poking at the page from the console.
(window as Window & { lightshop?: Page }).lightshop = page;
page.ready = page.start().catch((e) => {
  page.showError(e);
  throw e;
});
