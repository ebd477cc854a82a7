// The lab's state and its one way to change it: the scenario in the panes, the parameters, the
// seed, the drawing options, the selected drone and the views; loading a scenario or new
// parameters goes through here, and the modules (clock, drag, metrics, chart, controls, the
// inspector, the side view, the plots, the guide) listen.

import { core } from './core';
import { byId } from './dom';
import { crash, errorText, hasCrashed, showError } from './errors';
import { baselineKey, getParam, withParam } from './params';
import { Lab, DEFAULT_PROTOCOLS, type ByName } from './sim';
import { drawPane, ISO_LEVELS, type DrawOptions, type FieldShapes } from './render';
import { View } from './view';
import { SideView } from './sideview';
import type { RandomArea } from './types';
import { Pool, Cancelled } from './workers';
import { PerfCounters } from './perf';
import { SeparationChart } from './charts';
import { Sliders, scenarioButtons } from './controls';
import { renderMetrics } from './metrics';
import { drawsLobe, shortName, title } from './protocols';
import { DEFAULT_PARAMS, SCENARIOS, SLIDERS, STATE, STATUS, type Baseline, type Inspection, type Params, type ProtocolName, type Scenario } from './types';
export { TITLES } from './protocols';

/** A jump in time costing more drone-steps than this (about a tenth of a second) goes by
 * slices, the page live between them. */
const SYNC_SEEK_WORK = 100_000;
/** Drone-steps per slice of a long jump. */
const SLICE_WORK = 50_000;

/** The most drones the page flies (the URL and the N field are checked against it). */
export const MAX_PAGE_DRONES = 1000;

type Event = 'loaded' | 'changed' | 'selected' | 'seeked' | 'frame';
type Listener = () => void;

export class App {
  lab!: Lab;
  params: Params;
  readonly defaults: Params;
  seed = 5;
  protocols: ProtocolName[] = [...DEFAULT_PROTOCOLS];
  /** Bumped by every load: work started for an older lab (a fast-forward, a baseline) stops. */
  generation = 0;
  /** Bumped by every change of the parameters, so cached results know they are stale. */
  paramsVersion = 0;
  readonly opt: DrawOptions = { vectors: false, fields: true, trails: true, routes: true, scale: 1 };
  readonly canvases: HTMLCanvasElement[];
  readonly sideCanvases: HTMLCanvasElement[];
  readonly views: View[];
  readonly sideViews: SideView[];
  /** Workers for whole runs (dffp.run, the experiments). */
  readonly pool = new Pool();
  /** One worker for the live panes' baseline, so that a new scenario can stop a long flight
   * for the old one without touching anything else. */
  private readonly baselines = new Pool(1);
  readonly chart: SeparationChart;
  /** The drone being inspected (its index, the same in every pane), or null. */
  selected: number | null = null;
  /** The pane whose step the inspector shows. */
  inspectPane = 1;
  /** Keep the selected drone in the middle of each pane. */
  follow = false;
  /** The user zoomed or panned: a resize keeps their view instead of fitting again. */
  userView = false;
  /** A long jump in time under way (see `seek`), and where it goes. */
  seeking: Promise<void> | null = null;
  private seekTarget = 0;
  private readonly sliders: Sliders;
  private readonly buttons: Map<string, HTMLButtonElement>;
  private field: FieldShapes | null = null;
  private baselineFor = '';
  private baselineBusy = false;
  private baselineWaiters: ((v: number | null) => void)[] = [];
  private lastMetrics = 0;
  private readonly listeners: Record<Event, Listener[]> = { loaded: [], changed: [], selected: [], seeked: [], frame: [] };
  private cache: { key: string; value: (Inspection | null)[] } = { key: '', value: [] };
  firstFrameAt: number | null = null;
  frames = 0;
  /** Step and drawing times, for the perf read-out and the bench. */
  readonly perf = new PerfCounters();
  /** Drawn over each pane after it (the scenario editor's waypoints). */
  readonly overlays: ((ctx: CanvasRenderingContext2D, pane: number, view: View) => void)[] = [];

  constructor() {
    this.defaults = structuredClone(DEFAULT_PARAMS);
    this.params = structuredClone(this.defaults);
    this.canvases = Array.from(document.querySelectorAll<HTMLCanvasElement>('.pane canvas.plan-canvas'));
    this.sideCanvases = Array.from(document.querySelectorAll<HTMLCanvasElement>('.pane canvas.side-canvas'));
    this.views = this.canvases.map(() => new View());
    this.sideViews = this.sideCanvases.map(() => new SideView());
    this.chart = new SeparationChart(byId('chart'));
    this.buttons = scenarioButtons(SCENARIOS, (n) => this.loadNamed(n));
    this.sliders = new Sliders(SLIDERS, (path, v) => this.applyParams(withParam(this.params, path, v)));
    this.sliders.show(this.params);
    byId('defaults').addEventListener('click', () => this.applyParams(structuredClone(this.defaults)));
    // Opaque canvases (every frame paints the whole ground): the compositor need not blend them
    // with the page, which in software rendering is a good part of a frame.
    for (const c of [...this.canvases, ...this.sideCanvases]) c.getContext('2d', { alpha: false });
    for (const c of [...this.canvases, ...this.sideCanvases]) new ResizeObserver(() => this.resize(false)).observe(c);
    this.computeField();
  }

  /** Calls `fn` after every load ('loaded'), change of parameters or state by hand ('changed'),
   * new selection ('selected'), jump in time ('seeked'), or drawn frame ('frame'). */
  on(event: Event, fn: Listener): void {
    this.listeners[event].push(fn);
  }

  emit(event: Event): void {
    for (const fn of this.listeners[event]) fn();
  }

  /** Loads a built-in or random scenario (for random, `area` 'ardusim' or 'auto', or a
   * `density` in drones per km²); returns the error shown, if any. */
  loadNamed(name: string, drones?: number, seed?: number, where: RandomArea = {}): string | null {
    try {
      const s = core.getScenario(name, drones ?? null, seed ?? this.seed, where.area ?? null, where.density ?? null) as Scenario;
      if (seed !== undefined) this.seed = seed;
      return this.load(s, { name, drones: name.toLowerCase() === 'random' ? (drones ?? null) : null });
    } catch (e) {
      showError(errorText(e));
      return errorText(e);
    }
  }

  /** Starts the current scenario again at t = 0, loaded the same way. */
  reload(): string | null {
    return this.load(this.lab.scenario, this.lab.by);
  }

  /** Starts a scenario in every pane at t = 0 (`by`: it was loaded by that name, see
   * `ByName`); returns the error shown, if any. */
  load(s: Scenario, by: ByName | null = null): string | null {
    let lab: Lab;
    try {
      lab = new Lab(s, this.params, this.seed, this.protocols, by);
    } catch (e) {
      showError(errorText(e));
      return errorText(e);
    }
    this.lab?.free();
    this.lab = lab;
    this.generation++;
    this.baselineFor = '';
    if (this.baselineBusy) {
      this.baselines.cancel();
      this.baselineBusy = false;
    }
    this.cache.key = '';
    lab.onRewrite = () => this.chart.truncateAfter(lab.time);
    lab.onSample = () => this.chart.sample(lab);
    if (this.selected !== null && this.selected >= lab.n) this.selected = null;
    showError(null);
    for (const [n, b] of this.buttons) b.setAttribute('aria-pressed', String(n === s.name));
    byId('description').textContent = s.description;
    this.lab.panes.forEach((p, k) => {
      const h = document.getElementById(`pane-title-${k}`);
      if (h) h.textContent = title(p.protocol);
    });
    this.chart.reset(
      this.lab.panes.map((p) => shortName(p.protocol)),
      getParam(this.params, 'metrics.collision_distance_m'),
    );
    this.requestBaseline();
    this.resize(true);
    this.updateMetrics(true);
    this.emit('loaded');
    return null;
  }

  /** Flies `next` in the panes (left to right), restarting the scenario at t = 0. */
  setProtocols(next: ProtocolName[]): void {
    const before = this.protocols;
    this.protocols = next;
    if (this.lab && this.load(this.lab.scenario) !== null) this.protocols = before;
  }

  /** New parameters, live in every pane; a bad set is refused with a message. */
  applyParams(p: Params): void {
    try {
      this.lab.setParams(p);
      this.params = p;
      showError(null);
    } catch (e) {
      showError(errorText(e));
    }
    this.paramsVersion++;
    this.sliders.show(this.params);
    this.computeField();
    this.requestBaseline();
    this.updateMetrics(true);
    this.emit('changed');
  }

  /** Selects drone `i` for the inspector (null: none); `pane` is the pane it was picked in. */
  select(i: number | null, pane?: number): void {
    const valid = i !== null && i >= 0 && i < this.lab.n ? i : null;
    if (pane !== undefined && pane >= 0 && pane < this.lab.panes.length) this.inspectPane = pane;
    if (valid === this.selected && pane === undefined) return;
    this.selected = valid;
    this.cache.key = '';
    this.emit('selected');
    this.draw();
  }

  /** Goes to physics step `tick` of the recorded run in every pane. A short way goes at once;
   * a long one (going back flies the run again from the start: many drones, many steps) goes
   * by slices with the page live between them, the latest target winning. Resolves there. */
  seek(tick: number): Promise<void> {
    const lab = this.lab;
    const work = (tick < lab.tick ? tick : tick - lab.tick) * lab.n;
    this.seekTarget = tick;
    if (work <= SYNC_SEEK_WORK && !this.seeking) {
      lab.seek(tick);
      this.afterSeek();
      return Promise.resolve();
    }
    if (this.seeking) return this.seeking;
    const gen = this.generation;
    const slice = Math.max(1, Math.floor(SLICE_WORK / lab.n));
    this.seeking = new Promise<void>((resolve) => {
      const go = () => {
        if (gen !== this.generation || hasCrashed()) return resolve();
        try {
          if (lab.seekSlice(this.seekTarget, slice)) {
            this.afterSeek();
            return resolve();
          }
        } catch (e) {
          crash(e);
          return resolve();
        }
        this.draw();
        setTimeout(go, 0);
      };
      go();
    }).finally(() => {
      this.seeking = null;
    });
    return this.seeking;
  }

  private afterSeek(): void {
    this.updateMetrics(true);
    this.emit('seeked');
    this.draw();
  }

  /** The selected drone's step in each pane (null where it has none), computed once per step. */
  inspections(): (Inspection | null)[] {
    const i = this.selected;
    if (i === null) return this.lab.panes.map(() => null);
    const key = `${this.generation}:${this.lab.tick}:${i}:${this.paramsVersion}:${this.lab.held?.index ?? -1}`;
    if (key !== this.cache.key) {
      this.cache = { key, value: this.lab.panes.map((p) => p.inspect(i, this.lab.ids)) };
    }
    return this.cache.value;
  }

  /** Flies the no-avoidance baseline in a worker when what it depends on changed; the page
   * goes on meanwhile and the overheads appear when it lands. One flight at a time: a slider
   * dragged through fifty values while a 1,000-drone baseline flies queues one more flight,
   * for the last value, not fifty. */
  private requestBaseline(): void {
    const key = baselineKey(this.params);
    if (key === this.baselineFor) return;
    this.baselineFor = key;
    this.lab.baseline = null;
    if (this.baselineBusy) return;
    this.baselineBusy = true;
    const gen = this.generation;
    const lab = this.lab;
    const params = this.params;
    const landed = (v: Baseline) => {
      this.baselineBusy = false;
      if (gen !== this.generation) return this.requestBaselineAgain();
      if (baselineKey(this.params) !== key) return this.requestBaselineAgain();
      lab.baseline = v.time_s ?? null;
      lab.baselineConflicts = Number(v.conflicts);
      this.updateMetrics(true);
      for (const w of this.baselineWaiters.splice(0)) w(lab.baseline);
    };
    this.baselines.call('baseline', { scenario: lab.scenario, params, seed: lab.seed }).then(landed, (e) => {
      // Cancelled by a load, which has already started the new lab's own flight.
      if (e instanceof Cancelled) return;
      this.baselineBusy = false;
      showError(`baseline: ${errorText(e)}`);
    });
  }

  /** A flight for the current lab and parameters, after one for older ones landed. */
  private requestBaselineAgain(): void {
    this.baselineFor = '';
    this.requestBaseline();
  }

  /** Resolves with the baseline of the current lab once it is known. */
  baselineReady(): Promise<number | null> {
    const key = baselineKey(this.params);
    if (key === this.baselineFor && this.lab.baseline !== null) return Promise.resolve(this.lab.baseline);
    return new Promise((r) => this.baselineWaiters.push(r));
  }

  private computeField(): void {
    this.field = { levels: ISO_LEVELS, lines: ISO_LEVELS.map((l) => core.isoLine(l, this.params, 240)) };
  }

  /** Sizes the canvases to their boxes; `refit` also fits the views to the scenario (a load,
   * the Fit button), otherwise the zoom and pan are kept. */
  resize(refit: boolean): void {
    if (!this.lab) return;
    const dpr = window.devicePixelRatio || 1;
    for (const c of [...this.canvases, ...this.sideCanvases]) {
      c.width = Math.max(1, Math.round(c.clientWidth * dpr));
      c.height = Math.max(1, Math.round(c.clientHeight * dpr));
    }
    if (refit) this.userView = false;
    this.canvases.forEach((c, k) => {
      const v = this.views[k]!;
      if (!this.userView) {
        const margin = Math.max(40, getParam(this.params, 'ffp.fr_dist') * 0.5);
        v.fit(this.lab.scenario, c.clientWidth, c.clientHeight, margin);
      } else v.resize(c.clientWidth, c.clientHeight);
    });
    this.draw();
  }

  /** Fits every view to the scenario again. */
  fit(): void {
    this.follow = false;
    byId('follow').setAttribute('aria-pressed', 'false');
    this.resize(true);
  }

  /** After pane `k`'s view was zoomed or panned: the other panes take the same view. */
  syncViews(k: number): void {
    const v = this.views[k];
    if (!v) return;
    this.views.forEach((w, j) => {
      if (j !== k) w.follow(v);
    });
    this.draw();
  }

  /** Frames drones `drones` of pane `pane` in every view (a key moment): centred on them, and
   * zoomed in, never out, until their fields (the larger reach) fill most of the pane. */
  reveal(pane: number, drones: number[]): void {
    const p = this.lab.panes[pane];
    const v = this.views[pane];
    if (!p || !v || !drones.length) return;
    const pts = drones.map((i) => [p.state[i * STATE.STRIDE + STATE.X]!, p.state[i * STATE.STRIDE + STATE.X + 1]!] as const);
    const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
    const reach = Math.max(this.params.ffp.fr_dist + this.params.ffp.alpha, this.params.dffp.fr_dist + this.params.dffp.alpha);
    const span = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)) + 2 * reach;
    v.zoomAt(Math.max(1, (0.9 * Math.min(v.width, v.height)) / span / v.scale), v.width / 2, v.height / 2);
    v.cx = (Math.max(...xs) + Math.min(...xs)) / 2;
    v.cy = (Math.max(...ys) + Math.min(...ys)) / 2;
    this.userView = true;
    this.syncViews(pane);
  }

  private followSelected(): void {
    const i = this.selected;
    if (!this.follow || i === null) return;
    this.lab.panes.forEach((p, k) => {
      const v = this.views[k]!;
      const o = i * STATE.STRIDE;
      v.cx = p.state[o + STATE.X]!;
      v.cy = p.state[o + STATE.X + 1]!;
    });
  }

  draw(): void {
    this.followSelected();
    const ins = this.inspections();
    const opt = this.opt;
    this.lab.panes.forEach((p, k) => {
      const c = this.canvases[k];
      const ctx = c?.getContext('2d');
      if (!c || !ctx) return;
      const dpr = c.width / Math.max(1, c.clientWidth);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      const sel = this.selected === null ? null : { drone: this.selected, inspection: ins[k] ?? null };
      drawPane(ctx, p, this.lab.scenario, this.views[k]!, this.params, drawsLobe(p.protocol) ? this.field : null, opt, sel);
      for (const o of this.overlays) o(ctx, k, this.views[k]!);
      const side = this.sideCanvases[k];
      const sctx = side?.getContext('2d');
      if (side && sctx) {
        const sd = side.width / Math.max(1, side.clientWidth);
        sctx.setTransform(sd, 0, 0, sd, 0, 0);
        this.sideViews[k]!.draw(sctx, p, this.lab.scenario, side.clientWidth, side.clientHeight, this.reference(), this.params, opt);
      }
    });
    this.frames++;
    if (this.firstFrameAt === null) this.firstFrameAt = performance.now();
    this.emit('frame');
  }

  /** The drone whose track the side views follow: the selected one, else the first that avoids. */
  reference(): number {
    if (this.selected !== null) return this.selected;
    const k = this.lab.scenario.drones.findIndex((d) => d.avoids);
    return Math.max(0, k);
  }

  /** Re-reads the reports and redraws the metrics (at most five times a second unless forced). */
  updateMetrics(force: boolean): void {
    const now = performance.now();
    if (!force && now - this.lastMetrics < 200) return;
    this.lastMetrics = now;
    const t0 = performance.now();
    this.lab.updateReports();
    this.chart.sample(this.lab);
    this.chart.update(this.lab.time);
    renderMetrics(this.lab, getParam(this.params, 'metrics.collision_distance_m'), getParam(this.params, 'metrics.stall_s'));
    this.perf.metricsMs += performance.now() - t0;
  }

  /** Index of the live drone nearest to a canvas point within `radius` px, or -1. */
  nearestDrone(pane: number, px: number, py: number, radius: number): number {
    const st = this.lab.panes[pane]!.state;
    const v = this.views[pane]!;
    let best = -1, bestD = radius;
    for (let i = 0; i * STATE.STRIDE < st.length; i++) {
      const o = i * STATE.STRIDE;
      if (st[o + STATE.STATUS] === STATUS.Landed) continue;
      const d = Math.hypot(v.sx(st[o + STATE.X]!) - px, v.sy(st[o + STATE.X + 1]!) - py);
      if (d <= bestD) {
        bestD = d;
        best = i;
      }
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
    const st = this.lab.panes[pane]!.state;
    return this.worldToClient(pane, st[i * STATE.STRIDE + STATE.X]!, st[i * STATE.STRIDE + STATE.X + 1]!);
  }

  /** Where drone i is drawn in pane k's side view, in client pixels. */
  sideScreenPosition(pane: number, i: number): { x: number; y: number } {
    const st = this.lab.panes[pane]!.state;
    const o = i * STATE.STRIDE;
    const sv = this.sideViews[pane]!;
    const r = this.sideCanvases[pane]!.getBoundingClientRect();
    const p = sv.toScreen(st[o + STATE.X]!, st[o + STATE.X + 1]!, st[o + STATE.X + 2]!);
    return { x: r.left + p.x, y: r.top + p.y };
  }
}
