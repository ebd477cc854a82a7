// Bootstrap: load the WASM core, build the page, run the clock, handle drags, expose window.dffp.

import './style.css';
import init, * as core from '../pkg/dffp.js';
import { Lab, layout, PROTOCOLS } from './sim';
import { drawPane, ISO_LEVELS, View, type DrawOptions, type FieldShapes } from './render';
import { byId, getPath, scenarioButtons, Sliders, withPath } from './controls';
import { SeparationChart } from './charts';
import type { Params, ProtocolName, RunReport, Scenario, ScenarioInfo, SliderInfo } from './types';

const TITLES: Record<ProtocolName, string> = { none: 'No avoidance', ffp: 'FFP — omnidirectional', dffp: 'D-FFP — directional' };
/** The longest frame step, s: after a hidden tab the clock resumes instead of racing. */
const MAX_FRAME_S = 0.1;
/** Physics steps run between two yields in "to the end", so the page stays responsive. */
const CHUNK_STEPS = 400;

function showError(msg: string | null): void {
  const el = byId('error');
  el.hidden = msg === null;
  el.textContent = msg ?? '';
}

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

class App {
  lab!: Lab;
  params: Params;
  readonly defaults: Params;
  seed = 5;
  running = false;
  speed = 4;
  private acc = 0;
  private last = 0;
  private views = PROTOCOLS.map(() => new View());
  private canvases: HTMLCanvasElement[];
  private field: FieldShapes | null = null;
  private chart: SeparationChart;
  private sliders: Sliders;
  private buttons: Map<string, HTMLButtonElement>;
  private lastMetrics = 0;
  private fastForward: Promise<void> | null = null;
  private dragPointer: number | null = null;
  firstFrameAt: number | null = null;
  frames = 0;
  opt: DrawOptions = { vectors: false, fields: true, trails: true, routes: true };

  constructor() {
    this.defaults = core.defaultParams() as Params;
    this.params = structuredClone(this.defaults);
    this.canvases = PROTOCOLS.map((p) => document.querySelector<HTMLCanvasElement>(`.pane[data-protocol="${p}"] canvas`)!);
    this.chart = new SeparationChart(byId('chart'));
    this.buttons = scenarioButtons(core.scenarios() as ScenarioInfo[], (n) => this.loadNamed(n));
    this.sliders = new Sliders(core.sliders() as SliderInfo[], (path, v) => this.setParam(path, v));
    this.sliders.show(this.params);
    this.wire();
    this.computeField();
  }

  private wire(): void {
    byId('play').addEventListener('click', () => this.setRunning(!this.running));
    byId('step').addEventListener('click', () => this.stepControl());
    byId<HTMLSelectElement>('speed').addEventListener('change', (e) => (this.speed = Number((e.target as HTMLSelectElement).value)));
    byId('reset').addEventListener('click', () => this.load(this.lab.scenario));
    byId('ffwd').addEventListener('click', () => void this.runToEnd());
    byId('defaults').addEventListener('click', () => this.applyParams(structuredClone(this.defaults)));
    byId('random').addEventListener('click', () => this.loadRandom());
    for (const [id, key] of [['show-vectors', 'vectors'], ['show-fields', 'fields'], ['show-trails', 'trails']] as const) {
      const box = byId<HTMLInputElement>(id);
      this.opt[key] = box.checked;
      box.addEventListener('change', () => (this.opt[key] = box.checked));
    }
    byId<HTMLInputElement>('file').addEventListener('change', (e) => void this.openFile((e.target as HTMLInputElement).files?.[0]));
    this.canvases.forEach((c, k) => this.wireDrag(c, k));
    for (const c of this.canvases) new ResizeObserver(() => this.resize()).observe(c);
    document.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
      if (e.key === ' ') { e.preventDefault(); this.setRunning(!this.running); }
    });
  }

  setRunning(on: boolean): void {
    this.running = on;
    byId('play').textContent = on ? '❚❚ Pause' : '▶ Play';
  }

  /** Loads a built-in or random scenario; returns the error shown, if any. */
  loadNamed(name: string, drones?: number, seed?: number): string | null {
    try {
      const s = core.getScenario(name, drones ?? null, seed ?? this.seed) as Scenario;
      if (seed !== undefined) this.seed = seed;
      this.load(s);
      return null;
    } catch (e) {
      showError(errorText(e));
      return errorText(e);
    }
  }

  private loadRandom(): void {
    const n = Number(byId<HTMLInputElement>('random-n').value);
    const seed = Number(byId<HTMLInputElement>('random-seed').value);
    if (!Number.isInteger(n) || n < 2 || n > 200) return void showError(`random N: must be a whole number from 2 to 200 (got ${byId<HTMLInputElement>('random-n').value})`);
    if (!Number.isInteger(seed) || seed < 0) return void showError(`random seed: must be a whole number 0 or more (got ${byId<HTMLInputElement>('random-seed').value})`);
    void this.loadNamed('random', n, seed);
  }

  private async openFile(file: File | undefined): Promise<void> {
    if (!file) return;
    try {
      const text = await file.text();
      const name = file.name.replace(/\.[^.]*$/, '');
      let s: Scenario;
      if (/\.kml$/i.test(file.name)) s = core.importKml(text, name) as Scenario;
      else {
        let obj: unknown;
        try { obj = JSON.parse(text); } catch (e) { throw new Error(`${file.name}: not JSON (${errorText(e)})`); }
        try { s = core.checkScenario(obj) as Scenario; } catch (e) { throw new Error(`${file.name}: ${errorText(e)}`); }
      }
      this.load(s);
    } catch (e) {
      showError(errorText(e));
    }
  }

  /** Starts a scenario in both panes at t = 0, paused only if it was paused. */
  load(s: Scenario): void {
    let lab: Lab;
    try {
      lab = new Lab(s, this.params, this.seed);
    } catch (e) {
      showError(errorText(e));
      return;
    }
    this.lab?.free();
    this.lab = lab;
    showError(null);
    for (const [n, b] of this.buttons) b.setAttribute('aria-pressed', String(n === s.name));
    byId('description').textContent = s.description;
    this.chart.reset(getPath(this.params, 'metrics.collision_distance_m'));
    this.acc = 0;
    this.resize();
    this.updateMetrics(true);
  }

  private setParam(path: string, v: number): void {
    this.applyParams(withPath(this.params, path, v));
  }

  private applyParams(p: Params): void {
    try {
      this.lab.setParams(p);
      this.params = p;
      showError(null);
    } catch (e) {
      showError(errorText(e));
    }
    this.sliders.show(this.params);
    this.computeField();
    this.updateMetrics(true);
  }

  private computeField(): void {
    this.field = { levels: ISO_LEVELS, lines: ISO_LEVELS.map((l) => core.isoLine(l, this.params, 240)) };
  }

  stepControl(): void {
    const period = getPath(this.params, 'control.period_s');
    this.lab.step(Math.max(1, Math.round(period / this.lab.dt)));
    this.updateMetrics(true);
  }

  /** Runs both panes to the end in chunks, drawing as it goes. */
  runToEnd(): Promise<void> {
    this.fastForward ??= new Promise<void>((resolve) => {
      const tick = () => {
        this.lab.step(CHUNK_STEPS);
        this.updateMetrics(true);
        if (this.lab.done) {
          this.fastForward = null;
          resolve();
        } else setTimeout(tick, 0);
      };
      tick();
    });
    return this.fastForward;
  }

  private resize(): void {
    if (!this.lab) return;
    const dpr = window.devicePixelRatio || 1;
    this.canvases.forEach((c, k) => {
      const w = c.clientWidth, h = c.clientHeight;
      c.width = Math.max(1, Math.round(w * dpr));
      c.height = Math.max(1, Math.round(h * dpr));
      const margin = Math.max(40, getPath(this.params, 'ffp.fr_dist') * 0.5);
      this.views[k]!.fit(this.lab.scenario, w, h, margin);
    });
    this.draw();
  }

  private wireDrag(c: HTMLCanvasElement, k: number): void {
    const world = (e: PointerEvent) => {
      const r = c.getBoundingClientRect();
      const v = this.views[k]!;
      return { x: v.wx(e.clientX - r.left), y: v.wy(e.clientY - r.top), px: e.clientX - r.left, py: e.clientY - r.top };
    };
    c.addEventListener('pointerdown', (e) => {
      const p = world(e);
      const i = this.nearestDrone(k, p.px, p.py, e.pointerType === 'touch' ? 32 : 18);
      if (i < 0) return;
      // Capture keeps the drag when the pointer leaves the canvas; the id check below does not rely on it.
      try { c.setPointerCapture(e.pointerId); } catch { /* synthetic pointers may not capture */ }
      this.dragPointer = e.pointerId;
      c.classList.add('dragging');
      this.lab.grab(i, p.x, p.y);
      this.draw();
      e.preventDefault();
    });
    c.addEventListener('pointermove', (e) => {
      if (!this.lab.held || this.dragPointer !== e.pointerId) return;
      const p = world(e);
      this.lab.moveHeld(p.x, p.y);
      this.draw();
    });
    const up = (e: PointerEvent) => {
      if (this.dragPointer !== e.pointerId) return;
      this.dragPointer = null;
      if (c.hasPointerCapture(e.pointerId)) c.releasePointerCapture(e.pointerId);
      c.classList.remove('dragging');
      this.lab.drop();
      this.draw();
    };
    c.addEventListener('pointerup', up);
    c.addEventListener('pointercancel', up);
  }

  /** Index of the live drone nearest to a canvas point within `radius` px, or -1. */
  nearestDrone(pane: number, px: number, py: number, radius: number): number {
    const L = layout();
    const st = this.lab.panes[pane]!.state;
    const v = this.views[pane]!;
    let best = -1, bestD = radius;
    for (let i = 0; i * L.stride < st.length; i++) {
      const o = i * L.stride;
      if (st[o + L.status] === 3) continue;
      const d = Math.hypot(v.sx(st[o + L.x]!) - px, v.sy(st[o + L.x + 1]!) - py);
      if (d <= bestD) { bestD = d; best = i; }
    }
    return best;
  }

  /** A world point (m) in pane k, in client (page viewport) pixels. */
  worldToClient(pane: number, x: number, y: number): { x: number; y: number } {
    const v = this.views[pane]!;
    const r = this.canvases[pane]!.getBoundingClientRect();
    return { x: r.left + v.sx(x), y: r.top + v.sy(y) };
  }

  /** Where drone i is drawn in pane k, in client (page viewport) pixels. */
  screenPosition(pane: number, i: number): { x: number; y: number } {
    const L = layout();
    const st = this.lab.panes[pane]!.state;
    const v = this.views[pane]!;
    const r = this.canvases[pane]!.getBoundingClientRect();
    return { x: r.left + v.sx(st[i * L.stride + L.x]!), y: r.top + v.sy(st[i * L.stride + L.x + 1]!) };
  }

  draw(): void {
    this.lab.panes.forEach((p, k) => {
      const c = this.canvases[k]!;
      const ctx = c.getContext('2d');
      if (!ctx) return;
      const dpr = c.width / Math.max(1, c.clientWidth);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      drawPane(ctx, p, this.lab.scenario, this.views[k]!, this.params, p.protocol === 'dffp' ? this.field : null, this.opt, TITLES[p.protocol]);
    });
    this.frames++;
    if (this.firstFrameAt === null) this.firstFrameAt = performance.now();
  }

  frame = (now: number): void => {
    const dt = Math.min(MAX_FRAME_S, Math.max(0, (now - (this.last || now)) / 1000));
    this.last = now;
    if (this.running && !this.fastForward && (!this.lab.done || this.lab.held)) {
      this.acc += dt * this.speed;
      const n = Math.floor(this.acc / this.lab.dt);
      this.acc -= n * this.lab.dt;
      if (n > 0) this.lab.step(n);
    } else this.acc = 0;
    if (this.running && this.lab.done && !this.lab.held) this.setRunning(false);
    this.updateMetrics(false);
    this.draw();
    requestAnimationFrame(this.frame);
  };

  updateMetrics(force: boolean): void {
    const now = performance.now();
    if (!force && now - this.lastMetrics < 200) return;
    this.lastMetrics = now;
    this.lab.updateReports();
    this.chart.sample(this.lab);
    const fmt = (v: number | null | undefined, d = 2) => (v === null || v === undefined ? '—' : v.toFixed(d));
    const safety = getPath(this.params, 'metrics.collision_distance_m');
    for (const p of this.lab.panes) {
      const r = p.report!;
      const t = p.sim.time();
      const base = this.lab.baseline;
      const finished = r.completed;
      const timedOut = !finished && p.sim.done();
      const elapsed = finished ? r.mission_time_s! : t;
      const overhead = finished ? r.overhead_s : base !== null && t > base ? t - base : null;
      const over = finished ? fmt(overhead) : overhead !== null ? `≥ ${fmt(overhead)}` : '—';
      const min = r.min_separation_m;
      byId(`metrics-${p.protocol}`).innerHTML =
        `<span><b>Time</b><span data-m="time">${fmt(elapsed, 1)}</span> s</span>` +
        `<span><b>Overhead</b><span data-m="overhead">${over}</span> s</span>` +
        `<span><b>Min separation</b><span data-m="minsep" class="${min !== null && min < safety ? 'bad' : ''}">${fmt(min)}</span> m</span>` +
        `<span><b>Possible collisions</b><span data-m="collisions" class="${r.possible_collisions ? 'bad' : ''}">${r.possible_collisions}</span></span>` +
        `<span><b>Status</b><span data-m="status">${finished ? 'finished' : timedOut ? 'time limit — not finished' : 'flying'}</span></span>`;
    }
    const [f, d] = this.lab.panes.map((p) => p.report!) as [RunReport, RunReport];
    let line = this.lab.baseline !== null ? `Baseline with no avoidance: ${fmt(this.lab.baseline)} s.` : '';
    if (f.completed && d.completed) {
      const saved = f.mission_time_s! - d.mission_time_s!;
      const pct = f.overhead_s! > 0 ? (100 * saved) / f.overhead_s! : 0;
      line = saved >= 0
        ? `D-FFP saved ${saved.toFixed(2)} s, ${pct.toFixed(1)} % of FFP's time overhead.`
        : `D-FFP took ${(-saved).toFixed(2)} s longer than FFP here.`;
    }
    byId('compare').textContent = line;
  }
}

function urlRequest(app: App): void {
  const q = new URLSearchParams(location.search);
  const name = q.get('scenario') ?? 'CR90';
  const num = (key: string, lo: number, hi: number): number | undefined => {
    const raw = q.get(key);
    if (raw === null) return undefined;
    const v = Number(raw);
    if (!Number.isInteger(v) || v < lo || v > hi) throw new Error(`URL parameter ${key}: must be a whole number from ${lo} to ${hi} (got "${raw}")`);
    return v;
  };
  try {
    const drones = num('drones', 1, 200);
    const seed = num('seed', 0, Number.MAX_SAFE_INTEGER);
    const speed = q.get('speed');
    if (speed !== null) {
      const v = Number(speed);
      if (![0.25, 0.5, 1, 2, 4, 8, 16].includes(v)) throw new Error(`URL parameter speed: must be one of 0.25, 0.5, 1, 2, 4, 8, 16 (got "${speed}")`);
      app.speed = v;
      byId<HTMLSelectElement>('speed').value = String(v);
    }
    const failed = app.loadNamed(name, drones, seed);
    if (failed !== null) {
      app.loadNamed('CR90');
      showError(`URL parameter scenario: ${failed}`);
    }
  } catch (e) {
    app.loadNamed('CR90');
    showError(errorText(e));
  }
}

async function main(): Promise<void> {
  window.addEventListener('error', (e) => showError(e.message));
  window.addEventListener('unhandledrejection', (e) => showError(errorText(e.reason)));
  // dffp.js finds its .wasm with new URL(..., import.meta.url): Vite emits it beside the
  // bundle, or inlines it as a data: URL in the single-file build.
  await init();
  const app = new App();
  urlRequest(app);
  const api = {
    version: core.version(),
    scenarios: () => core.scenarios() as ScenarioInfo[],
    run: (req: unknown) => core.run(req) as RunReport,
    lab: {
      load: (s: string | Scenario, opts: { drones?: number; seed?: number } = {}) =>
        typeof s === 'string' ? app.loadNamed(s, opts.drones, opts.seed) : app.load(s),
      play: () => app.setRunning(true),
      pause: () => app.setRunning(false),
      step: () => app.stepControl(),
      runToEnd: () => app.runToEnd(),
      reports: () => app.lab.panes.map((p) => p.sim.report(app.lab.baseline ?? undefined) as RunReport),
      baseline: () => app.lab.baseline,
      time: () => app.lab.time,
      state: () => app.lab.panes.map((p) => Array.from(p.state)),
      layout: () => layout(),
      params: () => structuredClone(app.params),
      screenPosition: (pane: number, i: number) => app.screenPosition(pane, i),
      worldToClient: (pane: number, x: number, y: number) => app.worldToClient(pane, x, y),
      frames: () => app.frames,
      firstFrameAt: () => app.firstFrameAt,
    },
  };
  (window as unknown as { dffp: typeof api }).dffp = api;
  requestAnimationFrame(app.frame);
  document.documentElement.dataset.ready = 'true';
}

void main();
