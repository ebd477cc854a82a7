// `window.dffp`, the scripting API: the command line's objects from the browser console.
// Whole runs go to a worker (they return Promises); `dffp.lab` drives the live panes, and
// `dffp.lab.inspect(pane, drone)` takes a drone's control step apart.

import type { Fuzzer } from './controllers/fuzz';
import { core } from './core';
import type { Clock } from './model/clock';
import { errorText } from './model/errors';
import type { LabModel } from './model/lab';
import type { Baselines } from './services/baseline';
import type { Pool } from './services/pool';
import type { Announcer } from './teaching/announcer';
import type { GuidePanel } from './teaching/guide';
import type { Help } from './teaching/help';
import type { Inspector } from './teaching/inspector';
import type { Lessons } from './teaching/lessons';
import { SCENARIOS, STATE, STATUS, type Params, type RandomArea, type RunReport, type Scenario, type ScenarioInfo } from './types';
import type { SeparationChart } from './view/chart';
import type { LawPlots } from './view/law-plots';
import { showError } from './view/errors';
import type { Panes } from './view/panes';
import type { Strip } from './view/strip';

/** The teaching parts of the page, for the scripting API. */
export interface Teaching {
  inspector: Inspector;
  plots: LawPlots;
  guide: GuidePanel;
  help: Help;
  announcer: Announcer;
  lessons: Lessons;
}

/** The page's parts the API drives. */
export interface Page {
  model: LabModel;
  clock: Clock;
  panes: Panes;
  chart: SeparationChart;
  strip: Strip;
  baselines: Baselines;
  pool: Pool;
}

export function makeApi({ model, clock, panes, chart, strip, baselines, pool }: Page, teach: Teaching, fuzzer: () => Fuzzer | null) {
  const pane = (k: number) => {
    const p = model.lab.panes[k];
    if (!p) throw new Error(`pane: no pane ${k} (there are ${model.lab.panes.length})`);
    return p;
  };
  let stopped: ((tick: number) => void) | null = null;
  clock.on('stopped', (t) => {
    stopped?.(t);
    stopped = null;
  });
  return {
    /** The version and the commit the core was built from, as `dffp --version` prints them. */
    version: core.version(),
    /** The built-in scenarios: [{name, description, drones}]. */
    scenarios: (): ScenarioInfo[] => structuredClone(SCENARIOS),
    /** `dffp run --json` in a worker: {scenario, protocol?, params?, seed?, drones?}. */
    run: (req: unknown) => pool.call('run', { request: req }) as Promise<RunReport>,
    /** The lessons in order: [{id, title}]. */
    lessons: () => teach.lessons.list(),
    /** Opens lesson `id`, resolving to its state once its question can be checked; with no id,
     * the lesson open now (null: none). */
    lesson: (id?: string) => (id === undefined ? Promise.resolve(teach.lessons.state()) : teach.lessons.open(id)),
    lab: {
      /** A built-in name (with `drones` and `seed` for random), or a scenario object (defaults
       * filled in and checked by the core); returns the error shown, or null. */
      load: (s: string | object, opts: { drones?: number; seed?: number } & RandomArea = {}) => {
        if (typeof s === 'string') return model.loadNamed(s, opts.drones, opts.seed, opts);
        try {
          return model.load(core.checkScenario(s) as Scenario);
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
        await baselines.ready();
        model.lab.updateReports();
        return model.lab.panes.map((p) => p.report as RunReport);
      },
      baseline: () => baselines.ready(),
      time: () => model.lab.time,
      /** Each pane's per-frame state as a plain array (offsets in `layout()`). */
      state: () => model.lab.panes.map((p) => Array.from(p.state)),
      layout: () => ({ ...STATE }),
      status: () => ({ ...STATUS }),
      params: () => structuredClone(model.params),
      setParams: (p: Params) => model.applyParams(p),
      scenario: () => structuredClone(model.lab.scenario),
      /** The panes' protocols, left to right, and the seed of the run. */
      panesProtocols: () => model.lab.panes.map((p) => p.protocol),
      seed: () => model.lab.seed,
      /** How the scenario was loaded, when by name ({name, drones}), else null. */
      loadedBy: () => (model.lab.by ? { ...model.lab.by } : null),
      /** Drone `i`'s last control step in pane `k` taken apart, as `dffp inspect --json`
       * prints it; its `input` fed to `dffp step` gives its `output`. Null when it has none. */
      inspect: (k: number, i: number) => {
        const p = pane(k);
        if (!Number.isInteger(i) || i < 0 || i >= p.n) throw new Error(`drone: no drone ${i} (there are ${p.n})`);
        return p.inspect(i, model.lab.ids);
      },
      /** Selects drone `i` for the inspector (in pane `k`), or none with null. */
      select: (i: number | null, k?: number) => model.select(i, k),
      selected: () => ({ drone: model.selected, pane: model.inspectPane }),
      /** Goes to physics step `tick` of the recorded run (paused there). */
      seek: async (tick: number) => {
        clock.setRunning(false);
        await model.seek(tick);
        return model.lab.tick;
      },
      stepBack: () => clock.stepBack(),
      tick: () => model.lab.tick,
      horizon: () => model.lab.horizon,
      /** The key moments of the scenario, flown unattended; `jump('lobe')` or `jump('closest-K')`. */
      keyMoments: () => teach.guide.momentsNow(),
      jump: (which: string) => teach.guide.jump(which),
      /** The law's plots as drawn: the curves' marks and the inspected obstacles' dots. */
      law: () => ({ halfWidth: teach.plots.curves.halfWidth, floor: teach.plots.curves.floor, reach: teach.plots.curves.reach, dots: teach.plots.dots }),
      polarToClient: (angle: number, r: number) => teach.plots.polarToClient(angle, r),
      announcements: () => [...teach.announcer.log],
      view: (k: number) => {
        const v = panes.plans[k]!.camera;
        return { cx: v.cx, cy: v.cy, scale: v.scale };
      },
      chartLegend: () => chart.legendText(),
      /** What each pane's plan drew in its last frame: the level of detail (see view/render/lod.ts),
       * the drones' spacing on the screen and the layers' order. */
      drawn: () => panes.plans.map((v) => v.drawn),
      /** Pane `k`'s field map as last drawn: its grid (m; cell (i, j) centred at x0 + (i + 1/2)
       * cell, y0 + (j + 1/2) cell), its test drone and what it heard, and its values (m/s, cell
       * j nx + i); null when the field view is off or the pane flies no field. */
      fieldMap: (k: number) => {
        const s = panes.plans[k]?.fieldMap;
        return s ? { ...s, heard: structuredClone(s.heard), values: Array.from(s.values) } : null;
      },
      /** Each pane's closest pair as last drawn: {distance, pair, inside} (inside: drawn red). */
      danger: () => panes.plans.map((v) => (v.closest ? { distance: v.closest.distance, pair: [v.closest.a, v.closest.b], inside: v.closest.inside } : null)),
      /** The run flown ahead: its last step, whether that is the run's end, and each pane's
       * closest approach (null: not flown). */
      ahead: () => {
        const s = model.series;
        return s ? { end: s.end, complete: s.complete, approaches: s.approaches() } : null;
      },
      /** Plays until physics step `tick` (at the speed chosen) and pauses there by itself. */
      playTo: (tick: number) =>
        new Promise<number>((resolve) => {
          stopped = resolve;
          clock.stopAt(tick);
          clock.setRunning(true);
        }),
      speed: (v: number) => clock.setSpeed(v),
      /** The strip under the panes: the run's end, in steps, and its marks. */
      strip: () => strip.summary(),
      /** "Slow near danger" on or off; returns whether the clock is slowed now. */
      slowNearDanger: (on?: boolean) => {
        if (on !== undefined) clock.setSlowNearDanger(on);
        return { on: clock.slowNearDanger, slowed: clock.slowed };
      },
      sideScreenPosition: (k: number, i: number) => panes.sideScreenPosition(k, i),
      /** The boxes of pane `k`'s words and drones as its last frame laid them out, CSS px in its
       * canvas: the plan's or the side view's. */
      labelBoxes: (k: number, where: 'plan' | 'side') => (where === 'side' ? panes.sides[k]!.labels : panes.plans[k]!.labels).boxes.map((b) => ({ ...b })),
      screenPosition: (pane: number, i: number) => panes.screenPosition(pane, i),
      worldToClient: (pane: number, x: number, y: number) => panes.worldToClient(pane, x, y),
      frames: () => panes.frames,
      /** The clock's running totals: frames, simulation ms and drawing ms (see model/perf.ts). */
      perf: () => ({ ...model.perf }),
      firstFrameAt: () => panes.firstFrameAt,
      chartPoints: () => chart.points,
      trailPoints: () => model.lab.panes.reduce((n, p) => n + p.trails.reduce((m, t) => m + t.length, 0), 0),
    },
    fuzz: {
      stop: () => fuzzer()?.stop(),
      stats: () => fuzzer()?.stats() ?? null,
    },
    /** For the crash-screen test only: the core traps at its next step, as a panic would. */
    __armTrap: () => core.__armTrap(),
  };
}

export type Api = ReturnType<typeof makeApi>;
