// The guided scenarios: for each built-in, what to watch for (written from this model's
// behaviour at the thesis's defaults, every figure in it flown by the core at those defaults:
// the runs, their key moments, the law and the scenario's geometry), the key moments to jump
// to, and the result line, ours beside the thesis's. Our figures come from a worker flying the run
// (`dffp.run`, the command line's numbers); the thesis's from the core's copy of table 5.1,
// written into the generated types.

import type { Clock } from '../model/clock';
import { errorText } from '../model/errors';
import { KEY_MOMENT_MAX_DRONES, keyMoments, type Moments } from '../model/keymoments';
import type { LabModel } from '../model/lab';
import { withParam } from '../model/params';
import type { Pool } from '../services/pool';
import { type Key, num, t } from '../i18n';
import { paramLabel } from '../controllers/controls';
import { core } from '../core';
import { DEFAULT_PARAMS, DEFAULT_SEED, type Params, type Scenario, SLIDERS, THESIS_TABLE_5_1, type RunReport } from '../types';
import { decodeCurves } from '../view/law-plots';
import { byId, el } from '../view/dom';
import { shortName } from '../view/names';
import type { Panes } from '../view/panes';
import { figures, whyNote } from './thesis';

interface Guide {
  /** What to watch for: the message `guide.NAME`, written from the unattended run at the
   * thesis's defaults and seed (and said to be so when the settings differ), its figures
   * filled in by `defaultFacts`. */
  text: Key;
  /** Which moment to offer first. */
  first: 'lobe' | 'closest';
  /** A setting to try where D-FFP breaks the collision distance; what it gives is flown. */
  tryIt?: { path: string; value: number };
}

export const GUIDES: Record<string, Guide> = {
  CR90: { text: 'guide.CR90', first: 'lobe', tryIt: { path: 'dffp.dir_ratio', value: 0.25 } },
  SD45: { text: 'guide.SD45', first: 'lobe' },
  OD45: { text: 'guide.OD45', first: 'lobe' },
  HO: { text: 'guide.HO', first: 'lobe', tryIt: { path: 'dffp.dir_ratio', value: 0.3 } },
  TO: { text: 'guide.TO', first: 'lobe' },
  '3D': { text: 'guide.3D', first: 'closest' },
};

/** Whether the guide's words (written at the thesis's defaults, seed 5, FFP against D-FFP)
 * describe what the panes fly now. */
function atDefaults(model: LabModel): boolean {
  return JSON.stringify(model.params) === JSON.stringify(DEFAULT_PARAMS) && model.lab.seed === DEFAULT_SEED && model.lab.panes.map((p) => p.protocol).join() === 'ffp,dffp';
}


const DEG = 180 / Math.PI;

/** The guide's figures, as words: everything the texts quote, flown at the thesis's defaults. */
type Facts = Record<string, string>;

/** A scenario's geometry, as the guides quote it: the angle between the first two drones'
 * first legs, how far the second starts behind the first and ends short of it, and the 3-D
 * case's climb and cruise. */
function geometry(s: Scenario): Facts {
  const [a, b] = s.drones;
  const out: Facts = {};
  if (!a || !b) return out;
  const leg = (d: typeof a) => [d.route[1]![0] - d.route[0]![0], d.route[1]![1] - d.route[0]![1]] as const;
  const [u, v] = [leg(a), leg(b)];
  const cos = (u[0] * v[0] + u[1] * v[1]) / (Math.hypot(...u) * Math.hypot(...v));
  const cross = Math.acos(Math.max(-1, Math.min(1, cos))) * DEG;
  out.cross = num(cross, 0);
  // Two drones reaching the crossing together see each other this far off their headings.
  out.bearing = num((180 - cross) / 2, 0);
  const apart = (p: readonly number[], q: readonly number[]) => Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!);
  out.behind = num(apart(a.route[0]!, b.route[0]!), 0);
  out.short = num(apart(a.route.at(-1)!, b.route.at(-1)!), 0);
  const zs = b.route.map((p) => p[2]);
  out.climb = num(Math.max(...zs) - Math.min(...zs), 0);
  out.cruiseZ = String(a.route[0]![2]);
  // The number in the thesis's name (SD45: 45).
  out.named = s.name.replace(/\D/g, '');
  return out;
}

/** The figures of the law at `p`: the lobe's half-width, the pushes and the pull, FFP's reach,
 * and the distance inside which D-FFP's full push beats the pull. */
function lawFacts(p: Params): Facts {
  const c = decodeCurves(core.lawCurves(p, 401));
  const { max_speed: pull, repulsion_gain: gain } = p.control;
  // The push in the lobe is gamma * gain * max speed: it beats the pull where gamma * gain >= 1.
  let beat = 0;
  c.distance.forEach((d, k) => {
    if ((c.dffpGamma[k] ?? 0) * gain >= 1) beat = d;
  });
  return {
    hw: num(c.halfWidth * DEG, 0),
    floorPush: num(c.floor * gain * pull, 0),
    maxPush: num(gain * pull, 0),
    pull: num(pull, 0),
    reach0: num(c.reach[0], Number.isInteger(c.reach[0]) ? 0 : 1),
    beat: num(beat, 0),
    cd: num(p.metrics.collision_distance_m, 0),
    margin: num(p.dffp.limit_margin, 0),
  };
}

export class GuidePanel {
  readonly #model: LabModel;
  readonly #panes: Panes;
  readonly #clock: Clock;
  readonly #pool: Pool;
  #ours: (RunReport | null)[] = [];
  /** The same runs with the ArduSim-like model switched the other way. */
  #other: (RunReport | null)[] | null = null;
  /** Where the "why does this differ" note goes, after the result line. */
  readonly #why = el('div', { id: 'why' });
  #whyOpen = false;
  /** The "Try it" button of the current guide, and the D-FFP run its setting gives. */
  #tryButton: HTMLButtonElement | null = null;
  #tried: RunReport | null = null;
  #moments: Moments | null = null;
  #forGen = -1;
  /** The result line's runs wait this long after the last change of a slider, ms. */
  #timer: number | undefined;
  /** The guide's figures at the thesis's defaults, by scenario (flown once each). */
  readonly #facts = new Map<string, Promise<Facts>>();

  constructor(model: LabModel, clock: Clock, panes: Panes, pool: Pool) {
    this.#model = model;
    this.#panes = panes;
    this.#clock = clock;
    this.#pool = pool;
    byId('result-line').after(this.#why);
    model.on('loaded', () => this.#show());
    model.on('changed', () => this.#show());
    byId('moments').addEventListener('click', (e) => {
      const b = (e.target as HTMLElement).closest<HTMLButtonElement>('button[data-moment]');
      if (b) void this.jump(b.dataset.moment!);
    });
  }

  /** The key moments of the current scenario (flown on first use). */
  momentsNow(): Moments {
    const model = this.#model;
    if (!this.#moments || this.#forGen !== model.generation) {
      this.#moments = keyMoments(model.lab.scenario, model.lab.by, model.params, model.lab.seed, model.lab.panes.map((p) => p.protocol));
      this.#forGen = model.generation;
    }
    return this.#moments;
  }

  /** Jumps both panes to a key moment ('lobe', or 'closest-K' for pane K) and pauses there,
   * with the drone concerned selected. A run changed by hand is flown again from the start
   * first: the moment belongs to the unattended run. Returns the step reached. */
  async jump(which: string): Promise<number | null> {
    const model = this.#model;
    this.#clock.setRunning(false);
    if (model.lab.touched) model.reload();
    const m = this.momentsNow();
    const c = which.startsWith('closest-') ? m.closest.find((x) => x.pane === Number(which.slice(8))) : undefined;
    const at = which === 'lobe' && m.lobe ? { tick: m.lobe.tick, pane: m.lobe.pane, drones: [m.lobe.drone, m.lobe.obstacle] } : c ? { tick: c.tick, pane: c.pane, drones: [...c.pair] } : null;
    if (!at) return null;
    await model.seek(at.tick);
    model.select(at.drones[0]!, at.pane);
    this.#panes.reveal(at.pane, at.drones);
    return at.tick;
  }

  /** "Try it": the whole run again from t = 0 with the setting, playing, so that what the panes
   * end on is the figure the button states (flown with the same setting by `#fly`). */
  tryIt(path: string, value: number): void {
    if (this.#model.restartWith(withParam(this.#model.params, path, value)) === null) this.#clock.setRunning(true);
  }

  /** The "Try it" button says the setting and, once flown, what D-FFP does with it. */
  #labelTry(): void {
    const b = this.#tryButton;
    const g = GUIDES[this.#model.lab.scenario.name]?.tryIt;
    if (!b || !g) return;
    const info = SLIDERS.find((x) => x.path === g.path);
    const setting = t('try.setting', { name: info ? paramLabel(info) : g.path, v: num(g.value, 2) });
    const r = this.#tried;
    b.textContent = r ? t('try.gives', { setting, min: num(r.min_separation_m, 1), over: num(r.overhead_s, 1) }) : t('try.plain', { setting });
  }

  #show(): void {
    const model = this.#model;
    const s = model.lab.scenario;
    const g = GUIDES[s.name];
    byId('guide-title').textContent = g ? t('guide.title', { name: s.name }) : s.name;
    const text = byId('guide-text');
    text.textContent = '';
    this.#tryButton = null;
    if (g) {
      if (!atDefaults(model)) text.append(el('p', { class: 'guide-defaults' }, t('guide.defaults', { seed: DEFAULT_SEED })));
      const words = el('p', { class: 'guide-words' }, t('result.flying'));
      text.append(words);
      const gen = model.generation;
      this.#defaultFacts().then(
        (f) => {
          if (gen === model.generation) words.textContent = t(g.text, f);
        },
        (e) => {
          if (gen === model.generation) words.textContent = t('result.error', { e: errorText(e) });
        },
      );
      if (g.tryIt) {
        const { path, value } = g.tryIt;
        const b = el('button', { type: 'button', 'data-try': path });
        b.addEventListener('click', () => this.tryIt(path, value));
        text.append(b);
        this.#tryButton = b;
      }
    }
    this.#moments = null;
    const box = byId('moments');
    box.textContent = '';
    if (model.lab.n <= KEY_MOMENT_MAX_DRONES && model.lab.n > 1) {
      const add = (id: string, label: string) => box.append(el('button', { type: 'button', 'data-moment': id }, label));
      const dffp = model.lab.panes.findIndex((p) => p.protocol === 'dffp');
      const lobe = () => {
        if (dffp >= 0) add('lobe', t('moment.lobe'));
      };
      const closest = [...model.lab.panes.entries()];
      // A guide that leads with the closest approach leads with D-FFP's.
      if (g?.first === 'closest') closest.sort(([, a], [, b]) => Number(b.protocol === 'dffp') - Number(a.protocol === 'dffp'));
      if (g?.first !== 'closest') lobe();
      for (const [k, p] of closest) add(`closest-${k}`, t('moment.closest', { p: shortName(p.protocol) }));
      if (g?.first === 'closest') lobe();
    }
    this.#result();
  }

  /** What the current guide quotes, at the thesis's defaults: FFP's and D-FFP's runs (from the
   * workers, as `dffp run`), their key moments, the law and the scenario's geometry. */
  #defaultFacts(): Promise<Facts> {
    const model = this.#model;
    const s = model.lab.scenario;
    const by = model.lab.by;
    const key = by ? by.name : JSON.stringify(s);
    let got = this.#facts.get(key);
    if (got) return got;
    const protocols = ['ffp', 'dffp'] as const;
    const runs = protocols.map(
      (protocol) => this.#pool.call('run', { request: { scenario: by ? by.name : s, protocol, params: DEFAULT_PARAMS, seed: DEFAULT_SEED } }) as Promise<RunReport>,
    );
    got = Promise.all(runs).then(([ffp, dffp]) => {
      const m = keyMoments(s, by, DEFAULT_PARAMS, DEFAULT_SEED, [...protocols]);
      const dt = model.lab.dt;
      const close = m.closest.find((c) => c.pane === 1);
      const f: Facts = { ...geometry(s), ...lawFacts(DEFAULT_PARAMS) };
      const cd = DEFAULT_PARAMS.metrics.collision_distance_m;
      const { floor_min: lo, ceiling_max: hi, limit_margin: margin } = DEFAULT_PARAMS.dffp;
      const cruise = Number(f.cruiseZ);
      Object.assign(f, {
        min0: num(ffp!.min_separation_m, ffp!.min_separation_m !== null && ffp!.min_separation_m >= 50 ? 0 : 1),
        min1: num(dffp!.min_separation_m, 1),
        over0: num(ffp!.overhead_s, 0),
        over1: num(dffp!.overhead_s, 1),
        inside1: t((dffp!.min_separation_m ?? Infinity) < cd ? 'guide.inside' : 'guide.outside'),
        lobeD: num(m.lobe?.distance, 0),
        lobeT: num(m.lobe ? m.lobe.tick * dt : null, 1),
        closeD: num(close?.distance, 1),
        closeT: num(close ? close.tick * dt : null, 1),
        cruise: num(cruise, 0),
        floor: num(Math.max(lo, cruise - margin), 0),
        ceiling: num(Math.min(hi, cruise + margin), 0),
      });
      return f;
    });
    this.#facts.set(key, got);
    // A failure is not kept: the next showing flies it again.
    got.catch(() => this.#facts.delete(key));
    return got;
  }

  /** Ours (from a worker) beside the thesis's. */
  #result(): void {
    const model = this.#model;
    const line = byId('result-line');
    const s = model.lab.scenario;
    const row = THESIS_TABLE_5_1.find((r) => r.scenario === s.name);
    const gen = model.generation;
    const render = () => {
      const parts: string[] = [];
      const ours = this.#ours;
      if (ours.length && ours.every((r) => r)) {
        parts.push(t('result.ours', { runs: ours.map((r, k) => figures(model.lab.panes[k]!.protocol, r!.overhead_s, r!.min_separation_m)).join(' · ') }));
      } else parts.push(t('result.flying'));
      if (row) {
        parts.push(t('result.thesis', { runs: `${figures('ffp', row.ffp_overhead_s, row.ffp_min_m)} · ${figures('dffp', row.dffp_overhead_s, row.dffp_min_m)}` }));
      } else if (s.name === '3D') {
        parts.push(t('result.thesis3d'));
      }
      line.textContent = `${t('result.head')} ${parts.join(' ')}`;
      this.#labelTry();
      this.#why.replaceChildren(whyNote(s.name, model.params, model.lab.panes.map((p) => p.protocol), this.#other));
      // Kept open across a redraw once the reader opened it.
      if (this.#whyOpen) this.#why.querySelector('details')!.open = true;
      this.#why.querySelector('details')!.addEventListener('toggle', (e) => {
        this.#whyOpen = (e.target as HTMLDetailsElement).open;
      });
    };
    this.#ours = [];
    this.#other = null;
    this.#tried = null;
    render();
    if (model.lab.n > KEY_MOMENT_MAX_DRONES) {
      line.textContent = '';
      this.#why.replaceChildren();
      return;
    }
    window.clearTimeout(this.#timer);
    const version = model.paramsVersion;
    this.#timer = window.setTimeout(() => {
      if (gen === model.generation && version === model.paramsVersion) this.#fly(gen, render);
    }, 300);
  }

  #fly(gen: number, render: () => void): void {
    const model = this.#model;
    const version = model.paramsVersion;
    const s = model.lab.scenario;
    const line = byId('result-line');
    const by = model.lab.by;
    const fly = (params: Params) =>
      model.lab.panes.map((p) => {
        const request = { scenario: by ? by.name : s, protocol: p.protocol, params, seed: model.lab.seed, ...(by?.drones ? { drones: by.drones } : {}) };
        return this.#pool.call('run', { request }) as Promise<RunReport>;
      });
    const flipped = structuredClone(model.params);
    flipped.ardusim.enabled = !flipped.ardusim.enabled;
    const n = model.lab.panes.length;
    // What "Try it" gives D-FFP: the same run with its setting, flown as `restartWith` flies it.
    const g = GUIDES[s.name]?.tryIt;
    const trying = g && model.lab.panes.some((p) => p.protocol === 'dffp') ? [this.#pool.call('run', { request: { scenario: by ? by.name : s, protocol: 'dffp', params: withParam(model.params, g.path, g.value), seed: model.lab.seed } }) as Promise<RunReport>] : [];
    Promise.all([...fly(model.params), ...fly(flipped), ...trying]).then(
      (reports) => {
        if (gen !== model.generation || version !== model.paramsVersion) return;
        this.#ours = reports.slice(0, n);
        this.#other = reports.slice(n, 2 * n);
        this.#tried = reports[2 * n] ?? null;
        render();
      },
      (e) => {
        if (gen === model.generation) line.textContent = t('result.error', { e: errorText(e) });
      },
    );
  }
}
