// The lab's state and its one way to change it: the scenario in the panes, the parameters, the
// seed, the drawing options; loading a scenario or new parameters goes through here, and the
// modules (clock, drag, metrics, chart, controls) listen.

import { core } from './core';
import { byId } from './dom';
import { errorText, showError } from './errors';
import { baselineKey, getParam, withParam } from './params';
import { Lab, DEFAULT_PROTOCOLS } from './sim';
import { drawPane, ISO_LEVELS, type DrawOptions, type FieldShapes } from './render';
import { View } from './view';
import { Pool, Cancelled } from './workers';
import { SeparationChart } from './charts';
import { Sliders, scenarioButtons } from './controls';
import { renderMetrics } from './metrics';
import { DEFAULT_PARAMS, SCENARIOS, SLIDERS, STATE, STATUS, type Params, type ProtocolName, type Scenario } from './types';

/** The pane titles, by protocol. */
export const TITLES: Record<ProtocolName, string> = {
  none: 'No avoidance',
  ffp: 'FFP — omnidirectional',
  dffp: 'D-FFP — directional',
};

/** The most drones the page flies (the URL and the N field are checked against it). */
export const MAX_PAGE_DRONES = 1000;

type Listener = () => void;

export class App {
  lab!: Lab;
  params: Params;
  readonly defaults: Params;
  seed = 5;
  protocols: ProtocolName[] = [...DEFAULT_PROTOCOLS];
  /** Bumped by every load: work started for an older lab (a fast-forward, a baseline) stops. */
  generation = 0;
  readonly opt: DrawOptions = { vectors: false, fields: true, trails: true, routes: true };
  readonly canvases: HTMLCanvasElement[];
  readonly views: View[];
  readonly pool = new Pool();
  readonly chart: SeparationChart;
  private readonly sliders: Sliders;
  private readonly buttons: Map<string, HTMLButtonElement>;
  private field: FieldShapes | null = null;
  private baselineFor = '';
  private baselineWaiters: ((v: number | null) => void)[] = [];
  private lastMetrics = 0;
  private readonly listeners: Record<'loaded' | 'changed', Listener[]> = { loaded: [], changed: [] };
  firstFrameAt: number | null = null;
  frames = 0;
  /** Drawn over each pane after it (the scenario editor's waypoints). */
  readonly overlays: ((ctx: CanvasRenderingContext2D, pane: number, view: View) => void)[] = [];

  constructor() {
    this.defaults = structuredClone(DEFAULT_PARAMS);
    this.params = structuredClone(this.defaults);
    this.canvases = Array.from(document.querySelectorAll<HTMLCanvasElement>('.pane canvas'));
    this.views = this.canvases.map(() => new View());
    this.chart = new SeparationChart(byId('chart'));
    this.buttons = scenarioButtons(SCENARIOS, (n) => this.loadNamed(n));
    this.sliders = new Sliders(SLIDERS, (path, v) => this.applyParams(withParam(this.params, path, v)));
    this.sliders.show(this.params);
    byId('defaults').addEventListener('click', () => this.applyParams(structuredClone(this.defaults)));
    for (const c of this.canvases) new ResizeObserver(() => this.resize()).observe(c);
    this.computeField();
  }

  /** Calls `fn` after every load ('loaded') or after the parameters or the state changed by hand. */
  on(event: 'loaded' | 'changed', fn: Listener): void {
    this.listeners[event].push(fn);
  }

  private emit(event: 'loaded' | 'changed'): void {
    for (const fn of this.listeners[event]) fn();
  }

  /** Loads a built-in or random scenario; returns the error shown, if any. */
  loadNamed(name: string, drones?: number, seed?: number): string | null {
    try {
      const s = core.getScenario(name, drones ?? null, seed ?? this.seed) as Scenario;
      if (seed !== undefined) this.seed = seed;
      return this.load(s);
    } catch (e) {
      showError(errorText(e));
      return errorText(e);
    }
  }

  /** Starts a scenario in every pane at t = 0; returns the error shown, if any. */
  load(s: Scenario): string | null {
    let lab: Lab;
    try {
      lab = new Lab(s, this.params, this.seed, this.protocols);
    } catch (e) {
      showError(errorText(e));
      return errorText(e);
    }
    this.lab?.free();
    this.lab = lab;
    this.generation++;
    this.baselineFor = '';
    showError(null);
    for (const [n, b] of this.buttons) b.setAttribute('aria-pressed', String(n === s.name));
    byId('description').textContent = s.description;
    this.chart.reset(
      this.lab.panes.map((p) => TITLES[p.protocol].split(' ')[0]!),
      getParam(this.params, 'metrics.collision_distance_m'),
    );
    this.requestBaseline();
    this.resize();
    this.updateMetrics(true);
    this.emit('loaded');
    return null;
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
    this.sliders.show(this.params);
    this.computeField();
    this.requestBaseline();
    this.updateMetrics(true);
    this.emit('changed');
  }

  /** Flies the no-avoidance baseline in a worker when what it depends on changed; the page
   * goes on meanwhile and the overheads appear when it lands. */
  private requestBaseline(): void {
    const key = baselineKey(this.params);
    if (key === this.baselineFor) return;
    this.baselineFor = key;
    const gen = this.generation;
    const lab = this.lab;
    lab.baseline = null;
    this.pool
      .call('baselineTime', { scenario: lab.scenario, params: this.params, seed: lab.seed })
      .then(
        (v) => {
          if (gen !== this.generation || key !== this.baselineFor) return;
          lab.baseline = v ?? null;
          this.updateMetrics(true);
          for (const w of this.baselineWaiters.splice(0)) w(lab.baseline);
        },
        (e) => {
          if (!(e instanceof Cancelled)) showError(`baseline: ${errorText(e)}`);
        },
      );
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

  resize(): void {
    if (!this.lab) return;
    const dpr = window.devicePixelRatio || 1;
    this.canvases.forEach((c, k) => {
      const w = c.clientWidth, h = c.clientHeight;
      c.width = Math.max(1, Math.round(w * dpr));
      c.height = Math.max(1, Math.round(h * dpr));
      const margin = Math.max(40, getParam(this.params, 'ffp.fr_dist') * 0.5);
      this.views[k]!.fit(this.lab.scenario, w, h, margin);
    });
    this.draw();
  }

  draw(): void {
    this.lab.panes.forEach((p, k) => {
      const c = this.canvases[k];
      const ctx = c?.getContext('2d');
      if (!c || !ctx) return;
      const dpr = c.width / Math.max(1, c.clientWidth);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      drawPane(ctx, p, this.lab.scenario, this.views[k]!, this.params, p.protocol === 'dffp' ? this.field : null, this.opt, TITLES[p.protocol]);
      for (const o of this.overlays) o(ctx, k, this.views[k]!);
    });
    this.frames++;
    if (this.firstFrameAt === null) this.firstFrameAt = performance.now();
  }

  /** Re-reads the reports and redraws the metrics (at most five times a second unless forced). */
  updateMetrics(force: boolean): void {
    const now = performance.now();
    if (!force && now - this.lastMetrics < 200) return;
    this.lastMetrics = now;
    this.lab.updateReports();
    this.chart.sample(this.lab);
    renderMetrics(this.lab, getParam(this.params, 'metrics.collision_distance_m'));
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
    const st = this.lab.panes[pane]!.state;
    return this.worldToClient(pane, st[i * STATE.STRIDE + STATE.X]!, st[i * STATE.STRIDE + STATE.X + 1]!);
  }
}
