// `window.dffp`, the scripting API: the command line's objects from the browser console.
// Whole runs go to a worker (they return Promises); `dffp.lab` drives the live panes.

import type { App } from './app';
import type { Clock } from './clock';
import { core } from './core';
import { errorText, showError } from './errors';
import type { Fuzzer } from './fuzz';
import { SCENARIOS, STATE, STATUS, type Params, type RunReport, type Scenario, type ScenarioInfo } from './types';

export function makeApi(app: App, clock: Clock, fuzzer: () => Fuzzer | null) {
  return {
    version: core.version(),
    /** The built-in scenarios: [{name, description, drones}]. */
    scenarios: (): ScenarioInfo[] => structuredClone(SCENARIOS),
    /** `dffp run --json` in a worker: {scenario, protocol?, params?, seed?, drones?}. */
    run: (req: unknown) => app.pool.call('run', { request: req }) as Promise<RunReport>,
    lab: {
      /** A built-in name (with `drones` and `seed` for random), or a scenario object (defaults
       * filled in and checked by the core); returns the error shown, or null. */
      load: (s: string | object, opts: { drones?: number; seed?: number } = {}) => {
        if (typeof s === 'string') return app.loadNamed(s, opts.drones, opts.seed);
        try {
          return app.load(core.checkScenario(s) as Scenario);
        } catch (e) {
          showError(errorText(e));
          return errorText(e);
        }
      },
      play: () => clock.setRunning(true),
      pause: () => clock.setRunning(false),
      step: () => clock.stepControl(),
      runToEnd: () => clock.runToEnd(),
      /** The reports of the panes, as `dffp run --json`, once the baseline has landed. */
      reports: async () => {
        await app.baselineReady();
        app.lab.updateReports();
        return app.lab.panes.map((p) => p.report as RunReport);
      },
      baseline: () => app.baselineReady(),
      time: () => app.lab.time,
      /** Each pane's per-frame state as a plain array (offsets in `layout()`). */
      state: () => app.lab.panes.map((p) => Array.from(p.state)),
      layout: () => ({ ...STATE }),
      status: () => ({ ...STATUS }),
      params: () => structuredClone(app.params),
      setParams: (p: Params) => app.applyParams(p),
      scenario: () => structuredClone(app.lab.scenario),
      screenPosition: (pane: number, i: number) => app.screenPosition(pane, i),
      worldToClient: (pane: number, x: number, y: number) => app.worldToClient(pane, x, y),
      frames: () => app.frames,
      firstFrameAt: () => app.firstFrameAt,
      chartPoints: () => app.chart.points,
      trailPoints: () => app.lab.panes.reduce((n, p) => n + p.trails.reduce((m, t) => m + t.length, 0), 0),
    },
    fuzz: {
      stop: () => fuzzer()?.stop(),
      stats: () => fuzzer()?.stats() ?? null,
    },
  };
}

export type Api = ReturnType<typeof makeApi>;
