// The simulation wrapper: one core `Sim` per pane on one clock, their trails. No physics here:
// every number comes from the WASM core; the per-frame state is a view into its memory.

import { core, wasmMemory } from './core';
import { STATE, STATUS, type Params, type ProtocolName, type RunReport, type Scenario } from './types';

/** The protocols of the two panes, left to right, when nothing else is asked. */
export const DEFAULT_PROTOCOLS: ProtocolName[] = ['ffp', 'dffp'];

/** One trail point per this many physics steps (0.1 s of flight at 0.02 s). */
const TRAIL_EVERY_STEPS = 5;
/** Trail points kept per pane, all drones together: the bound holds whatever the run's length,
 * its drone count or any parameter, so a long run cannot grow the page's memory. */
const TRAIL_BUDGET = 240_000;
/** ... and at most this many per drone (10 minutes at one point per 0.1 s). */
const TRAIL_MAX_PER_DRONE = 6000;

/** The recent positions of one drone, a fixed-size ring (metres). */
export class Trail {
  readonly xs: Float64Array;
  readonly ys: Float64Array;
  /** Points stored (at most the capacity). */
  length = 0;
  /** Where the next point goes. */
  private head = 0;

  constructor(capacity: number) {
    this.xs = new Float64Array(capacity);
    this.ys = new Float64Array(capacity);
  }

  push(x: number, y: number): void {
    const cap = this.xs.length;
    if (cap === 0) return;
    this.xs[this.head] = x;
    this.ys[this.head] = y;
    this.head = (this.head + 1) % cap;
    if (this.length < cap) this.length++;
  }

  /** Index into xs/ys of the k-th oldest point stored. */
  at(k: number): number {
    const cap = this.xs.length;
    return (this.head - this.length + k + cap) % cap;
  }

  clear(): void {
    this.length = 0;
    this.head = 0;
  }
}

export class Pane {
  readonly protocol: ProtocolName;
  readonly sim: core.Sim;
  readonly n: number;
  readonly trails: Trail[];
  report: RunReport | null = null;
  private view: Float64Array = new Float64Array(0);

  constructor(protocol: ProtocolName, scenario: Scenario, params: Params, seed: number) {
    this.protocol = protocol;
    this.sim = new core.Sim(scenario, protocol, params, seed);
    this.n = this.sim.droneCount();
    const cap = Math.min(TRAIL_MAX_PER_DRONE, Math.floor(TRAIL_BUDGET / Math.max(1, this.n)));
    this.trails = Array.from({ length: this.n }, () => new Trail(cap));
    this.refresh();
    this.recordTrail();
  }

  /** The per-frame state, `STATE.STRIDE` numbers per drone: a view into WASM memory. A call
   * into the core that grows the memory (another pane loading, say) detaches the old view; the
   * state itself stays where it was, so the view is renewed on the spot. */
  get state(): Float64Array {
    if (this.view.buffer !== wasmMemory().buffer) this.renewView();
    return this.view;
  }

  /** Has the core write the state, and renews the view if the memory moved or grew. */
  refresh(): void {
    this.sim.refresh();
    this.renewView();
  }

  private renewView(): void {
    const ptr = this.sim.statePtr();
    const len = this.sim.stateLen();
    const buf = wasmMemory().buffer;
    if (this.view.buffer !== buf || this.view.byteOffset !== ptr || this.view.length !== len) {
      this.view = new Float64Array(buf, ptr, len);
    }
  }

  recordTrail(): void {
    const st = this.state;
    for (let i = 0; i < this.n; i++) {
      const o = i * STATE.STRIDE;
      if (st[o + STATE.STATUS] === STATUS.Landed) continue;
      this.trails[i]!.push(st[o + STATE.X]!, st[o + STATE.X + 1]!);
    }
  }

  free(): void {
    this.sim.free();
  }
}

/** The panes, one scenario, one clock. */
export class Lab {
  readonly scenario: Scenario;
  params: Params;
  readonly seed: number;
  readonly panes: Pane[];
  /** The no-avoidance mission time, s, once a worker has flown it (null while it flies, or
   * if even that run does not finish). */
  baseline: number | null = null;
  stepsDone = 0;
  /** The drone held by a pointer or the keyboard, if any, and where. */
  held: { index: number; x: number; y: number; z: number } | null = null;

  constructor(scenario: Scenario, params: Params, seed: number, protocols: ProtocolName[] = DEFAULT_PROTOCOLS) {
    this.scenario = scenario;
    this.params = params;
    this.seed = seed;
    const made: Pane[] = [];
    try {
      for (const p of protocols) made.push(new Pane(p, scenario, params, seed));
    } catch (e) {
      for (const p of made) p.free();
      throw e;
    }
    this.panes = made;
    this.updateReports();
  }

  get n(): number {
    return this.panes[0]!.n;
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

  /** Advances every pane by `n` physics steps (past the end only while a drone is held). */
  step(n: number): void {
    for (let k = 0; k < n; k++) {
      if (this.held === null && this.done) break;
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

  /** Holds drone `index` at (x, y) m at its altitude, or at (x, y, z) when z is given. */
  grab(index: number, x: number, y: number, z?: number): void {
    const st = this.panes[0]!.state;
    const alt = z ?? st[index * STATE.STRIDE + STATE.X + 2] ?? 0;
    this.held = { index, x, y, z: alt };
    this.moveHeld(x, y, alt);
  }

  moveHeld(x: number, y: number, z?: number): void {
    if (!this.held) return;
    this.held.x = x;
    this.held.y = y;
    if (z !== undefined) this.held.z = z;
    for (const p of this.panes) {
      p.sim.holdAt(this.held.index, x, y, this.held.z);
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
  }

  updateReports(): void {
    for (const p of this.panes) p.report = p.sim.report(this.baseline ?? undefined) as RunReport;
  }

  free(): void {
    for (const p of this.panes) p.free();
  }
}
