// The simulation wrapper: two core `Sim`s (FFP and D-FFP) on one clock, the baseline, trails.
// No physics here: every number comes from the WASM core.

import * as core from '../pkg/dffp.js';
import type { Layout, Params, ProtocolName, RunReport, Scenario } from './types';

export const PROTOCOLS: ProtocolName[] = ['ffp', 'dffp'];

/** Recent positions of one drone, for its trail (metres). */
export interface Trail {
  xs: number[];
  ys: number[];
}

const TRAIL_EVERY_STEPS = 5; // one point per 0.1 s of flight
const TRAIL_MAX = 6000;

export class Pane {
  readonly protocol: ProtocolName;
  sim: core.Sim;
  state: Float64Array = new Float64Array(0);
  trails: Trail[] = [];
  report: RunReport | null = null;

  constructor(protocol: ProtocolName, scenario: Scenario, params: Params, seed: number) {
    this.protocol = protocol;
    this.sim = new core.Sim(scenario, protocol, params, seed);
    this.refresh();
    this.trails = Array.from({ length: this.sim.droneCount() }, () => ({ xs: [], ys: [] }));
    this.recordTrail();
  }

  refresh(): void {
    this.state = this.sim.state();
  }

  recordTrail(): void {
    const L = layout();
    for (let i = 0; i < this.trails.length; i++) {
      const t = this.trails[i]!;
      const o = i * L.stride;
      if (this.state[o + L.status] === 3) continue; // landed
      t.xs.push(this.state[o + L.x]!);
      t.ys.push(this.state[o + L.x + 1]!);
      if (t.xs.length > TRAIL_MAX) {
        t.xs.splice(0, t.xs.length - TRAIL_MAX);
        t.ys.splice(0, t.ys.length - TRAIL_MAX);
      }
    }
  }

  free(): void {
    this.sim.free();
  }
}

let cachedLayout: Layout | null = null;
export function layout(): Layout {
  cachedLayout ??= core.stateLayout() as Layout;
  return cachedLayout;
}

/** Both panes, one scenario, one clock. */
export class Lab {
  scenario: Scenario;
  params: Params;
  seed: number;
  panes: Pane[];
  baseline: number | null = null;
  stepsDone = 0;
  /** Drone held by a pointer, if any, and where. */
  held: { index: number; x: number; y: number } | null = null;

  constructor(scenario: Scenario, params: Params, seed: number) {
    this.scenario = scenario;
    this.params = params;
    this.seed = seed;
    this.panes = PROTOCOLS.map((p) => new Pane(p, scenario, params, seed));
    this.computeBaseline();
    this.updateReports();
  }

  computeBaseline(): void {
    this.baseline = core.baselineTime(this.scenario, this.params, this.seed) ?? null;
  }

  get dt(): number {
    return this.panes[0]!.sim.dt();
  }

  get time(): number {
    return this.panes[0]!.sim.time();
  }

  get done(): boolean {
    return this.panes.every((p) => p.sim.done());
  }

  /** Advances both panes by `n` physics steps (past the end only while a drone is held). */
  step(n: number): void {
    for (let k = 0; k < n; k++) {
      const going = this.held !== null || !this.done;
      if (!going) break;
      // The core keeps a held drone where grab/moveHeld put it; only the end-of-run stop differs.
      for (const p of this.panes) {
        if (this.held) p.sim.stepAlways(1);
        else p.sim.step(1);
      }
      this.stepsDone++;
      if (this.stepsDone % TRAIL_EVERY_STEPS === 0) {
        for (const p of this.panes) {
          p.refresh();
          p.recordTrail();
        }
      }
    }
    for (const p of this.panes) p.refresh();
  }

  grab(index: number, x: number, y: number): void {
    this.held = { index, x, y };
    for (const p of this.panes) p.sim.hold(index, x, y);
    for (const p of this.panes) p.refresh();
  }

  moveHeld(x: number, y: number): void {
    if (!this.held) return;
    this.held.x = x;
    this.held.y = y;
    for (const p of this.panes) {
      p.sim.hold(this.held.index, x, y);
      p.refresh();
    }
  }

  drop(): void {
    if (!this.held) return;
    for (const p of this.panes) {
      p.sim.release(this.held.index);
      p.refresh();
    }
    this.held = null;
  }

  setParams(params: Params): void {
    for (const p of this.panes) p.sim.setParams(params);
    this.params = params;
    this.computeBaseline();
  }

  updateReports(): void {
    for (const p of this.panes) p.report = p.sim.report(this.baseline ?? undefined) as RunReport;
  }

  free(): void {
    for (const p of this.panes) p.free();
  }
}
