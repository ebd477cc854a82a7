// The clock: play, pause, speed, one control step, run to the end. One frame loop draws both
// panes; the simulated time it advances is the real time since the last frame times the speed,
// clamped, so a hidden tab resumes where it was instead of racing to catch up.

import type { App } from './app';
import { byId } from './dom';
import { crash, hasCrashed } from './errors';
import { getParam } from './params';

/** The longest frame step, s of real time. */
const MAX_FRAME_S = 0.1;
/** "Run to end" steps for this long (ms) between two yields, so the page stays responsive
 * whatever the drone count (a fixed number of steps is 10 ms with 2 drones, a second with 1,000). */
const SLICE_MS = 30;
/** The speeds offered, as multiples of real time. */
export const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16] as const;

export class Clock {
  running = false;
  speed = 4;
  private acc = 0;
  private last = 0;
  /** The generation the fast-forward belongs to; it stops when another scenario is loaded. */
  private ffGen: number | null = null;
  private ff: Promise<void> | null = null;
  private readonly app: App;

  constructor(app: App) {
    this.app = app;
    app.on('loaded', () => {
      this.acc = 0;
    });
  }

  setRunning(on: boolean): void {
    if (on && this.app.lab.done && !this.app.lab.held) on = false;
    this.running = on;
    const b = byId('play');
    b.textContent = on ? '❚❚ Pause' : '▶ Play';
    b.setAttribute('aria-pressed', String(on));
  }

  setSpeed(v: number): void {
    if (!(SPEEDS as readonly number[]).includes(v)) return;
    this.speed = v;
    byId<HTMLSelectElement>('speed').value = String(v);
  }

  get fastForwarding(): boolean {
    return this.ff !== null;
  }

  /** Physics steps in one control period (0.2 s by default). */
  private periodSteps(): number {
    const period = getParam(this.app.params, 'control.period_s');
    return Math.max(1, Math.round(period / this.app.lab.dt));
  }

  /** One control period (0.2 s by default). */
  stepControl(): void {
    this.app.lab.step(this.periodSteps());
    this.app.updateMetrics(true);
    this.app.draw();
  }

  /** One control period back: the core flies the run again to there, exactly. Pauses. */
  stepBack(): Promise<void> {
    this.setRunning(false);
    const lab = this.app.lab;
    if (lab.tick === 0) return Promise.resolve();
    return this.app.seek(Math.max(0, lab.tick - this.periodSteps()));
  }

  /** The next speed up (+1) or down (-1) the list. */
  changeSpeed(by: 1 | -1): void {
    const k = SPEEDS.indexOf(this.speed as (typeof SPEEDS)[number]);
    const next = SPEEDS[Math.min(SPEEDS.length - 1, Math.max(0, (k < 0 ? 4 : k) + by))];
    if (next !== undefined) this.setSpeed(next);
  }

  /** Runs every pane to the end in chunks, drawing as it goes; resolves when done, or when
   * another scenario is loaded (which stops it). */
  runToEnd(): Promise<void> {
    if (this.ff && this.ffGen === this.app.generation) return this.ff;
    const gen = this.app.generation;
    this.ffGen = gen;
    const ff = new Promise<void>((resolve) => {
      const tick = () => {
        if (hasCrashed() || gen !== this.app.generation) return resolve();
        try {
          const t0 = performance.now();
          const lab = this.app.lab;
          while (!lab.done && performance.now() - t0 < SLICE_MS) lab.step(10);
          this.app.updateMetrics(true);
        } catch (e) {
          crash(e);
          return resolve();
        }
        if (this.app.lab.done) resolve();
        else setTimeout(tick, 0);
      };
      tick();
    }).finally(() => {
      if (this.ff === ff) {
        this.ff = null;
        this.ffGen = null;
      }
    });
    this.ff = ff;
    return ff;
  }

  frame = (now: number): void => {
    if (hasCrashed()) return;
    try {
      const app = this.app;
      const lab = app.lab;
      const dt = Math.min(MAX_FRAME_S, Math.max(0, (now - (this.last || now)) / 1000));
      this.last = now;
      const ffHere = this.ff !== null && this.ffGen === app.generation;
      if (this.running && !ffHere && !app.seeking && (!lab.done || lab.held)) {
        this.acc += dt * this.speed;
        const n = Math.floor(this.acc / lab.dt);
        this.acc -= n * lab.dt;
        const t0 = performance.now();
        if (n > 0) lab.step(n);
        app.perf.stepMs += performance.now() - t0;
      } else this.acc = 0;
      if (this.running && lab.done && !lab.held) this.setRunning(false);
      const t1 = performance.now();
      app.updateMetrics(false);
      app.draw();
      app.perf.drawMs += performance.now() - t1;
      app.perf.frames++;
    } catch (e) {
      crash(e);
      return;
    }
    requestAnimationFrame(this.frame);
  };
}
