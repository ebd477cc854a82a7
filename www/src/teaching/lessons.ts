// Lessons: a short ordered path from one field to the whole lab, each in predict-observe-explain
// form. A lesson sets the panes up, asks a question before Play, flies the runs its answer is
// read from (a worker, `dffp run --json`: never written in), pauses the clock by itself at the
// key moment (a pane's closest approach, read off the run flown ahead), draws a callout on the
// canvas at the cause (the step taken apart there: what caught the obstacle), explains with the
// runs' numbers, and offers a setting to try (the run then starts again, so its numbers are
// current). `?lesson=ID` opens one; the progress is kept in localStorage. Words: lesson-texts.ts.

import type { Clock } from '../model/clock';
import { errorText } from '../model/errors';
import type { LabModel } from '../model/lab';
import { withParam } from '../model/params';
import type { Pool } from '../services/pool';
import { core } from '../core';
import { DEFAULT_PARAMS, type Params, type Protocol, type RunReport, type Scenario } from '../types';
import { byId, el } from '../view/dom';
import { fixed } from '../view/format';
import { shortName } from '../view/names';
import type { Panes } from '../view/panes';
import { font } from '../view/render/style';
import { type Cause, causeText, type LessonFacts, TEXTS, UI } from './lesson-texts';

/** localStorage key: the ids of the lessons seen through to their explanation. */
const PROGRESS_KEY = 'dffp-lessons';

/** How a lesson sets the panes up. */
interface Setup {
  /** A built-in name (or 'random'), or a scenario made here. */
  scenario: string | (() => Scenario);
  drones?: number;
  seed?: number;
  protocols: Protocol[];
  /** Parameters changed from the thesis's defaults: [path, value]. */
  params: [string, number][];
  /** Show the side views in the simple first view too. */
  sideViews?: boolean;
}

interface LessonDef {
  id: string;
  setup: Setup;
  /** The pane whose closest approach the run pauses at. */
  pane: number;
  /** The question's right answer, read off the runs: a choice's id, or a number (m). */
  answer: (f: LessonFacts) => string | number;
  /** For a number: a guess this close (m) is right. */
  tolerance?: number;
  /** The setting to try: the setup it gives. */
  tryThis: (s: Setup) => Setup;
}

/** The choice of the pane with the smaller of two values (`same` within `eps`, when offered). */
const smaller = (a: number | null | undefined, b: number | null | undefined, eps: number | null): string => {
  if (typeof a !== 'number' || typeof b !== 'number') return typeof a !== 'number' ? 'right' : 'left';
  if (eps !== null && Math.abs(a - b) <= eps) return 'same';
  return a < b ? 'left' : 'right';
};
const larger = (a: number | null | undefined, b: number | null | undefined, eps: number | null) => smaller(b, a, eps);

/** One drone flying past an obstacle that hovers 20 m off its track (its waypoint is its
 * start): the plainest case of one field. */
function oneField(): Scenario {
  return core.checkScenario({
    name: 'ONE-FIELD',
    description: 'One drone flies past an obstacle hovering 20 m off its track.',
    drones: [
      { id: 'uav', route: [[-250, 0, 40], [250, 0, 40]] },
      { id: 'obstacle', route: [[0, 20, 40], [0, 20, 40]], avoids: false, land: false },
    ],
  }) as Scenario;
}

const CROSSINGS = ['SD45', 'OD45', 'TO', 'CR90'];
const withParams = (s: Setup, extra: [string, number][]): Setup => ({ ...s, params: [...s.params.filter(([p]) => !extra.some(([q]) => q === p)), ...extra] });

export const LESSONS: LessonDef[] = [
  {
    id: 'one-field',
    setup: { scenario: oneField, protocols: ['ffp', 'dffp'], params: [] },
    pane: 1,
    answer: (f) => smaller(f.min[0], f.min[1], 0.5),
    tryThis: (s) => withParams(s, [['dffp.dir_factor', 2]]),
  },
  {
    id: 'head',
    setup: { scenario: 'HO', protocols: ['ffp', 'dffp'], params: [] },
    pane: 1,
    answer: (f) => smaller(f.min[0], f.min[1], null),
    tryThis: (s) => withParams(s, [['dffp.dir_ratio', 0.3]]),
  },
  {
    id: 'lobe',
    setup: { scenario: 'CR90', protocols: ['ffp', 'dffp'], params: [] },
    pane: 1,
    answer: (f) => f.min[1] ?? Number.NaN,
    tolerance: 3,
    tryThis: (s) => withParams(s, [['dffp.dir_ratio', 0.25]]),
  },
  {
    id: 'crossings',
    setup: { scenario: 'SD45', protocols: ['ffp', 'dffp'], params: [] },
    pane: 1,
    answer: (f) => larger(f.overhead[0], f.overhead[1], null),
    tryThis: (s) => ({ ...s, scenario: CROSSINGS[(CROSSINGS.indexOf(String(s.scenario)) + 1) % CROSSINGS.length]! }),
  },
  {
    id: 'vertical',
    setup: { scenario: '3D', protocols: ['ffp', 'dffp'], params: [], sideViews: true },
    pane: 1,
    answer: (f) => larger(f.overhead[0], f.overhead[1], null),
    tryThis: (s) => withParams(s, [['dffp.dir_ratio', 0.5]]),
  },
  {
    id: 'crowds',
    // Seed 5 (the command line's default): at the thesis's defaults FFP's stand-offs cost it
    // minutes, while D-FFP slips through and once passes inside the collision distance.
    setup: { scenario: 'random', drones: 25, seed: 5, protocols: ['ffp', 'dffp'], params: [] },
    pane: 1,
    answer: (f) => larger(f.collisions[0] ?? 0, f.collisions[1] ?? 0, 0),
    tryThis: (s) => ({ ...s, drones: (s.drones ?? 25) === 25 ? 50 : 25 }),
  },
  {
    id: 'beyond',
    setup: { scenario: 'HO', protocols: ['dffp', 'sdffp'], params: [] },
    pane: 0,
    answer: (f) => ((f.min[1] ?? 0) >= f.cd ? 'yes' : 'no'),
    tryThis: (s) => ({ ...s, protocols: ['dffp', s.protocols[1] === 'orca' ? 'sdffp' : 'orca'] }),
  },
];

export interface LessonState {
  id: string;
  title: string;
  /** 'flying': the answer's runs are in the air; 'question': asked; 'watching': answered,
   * playing to the moment; 'explained': paused there, explained. */
  phase: 'flying' | 'question' | 'watching' | 'explained';
  /** The right answer, from the runs (null while they fly). */
  answer: string | number | null;
  given: string | number | null;
  correct: boolean | null;
  /** The key moment: its physics step and pane. */
  tick: number | null;
  pane: number;
  facts: LessonFacts | null;
  cause: Cause | null;
  error: string | null;
}

interface Current {
  def: LessonDef;
  setup: Setup;
  state: LessonState;
  gen: number;
  /** The runs flying, resolving when the question can be checked. */
  ready: Promise<void>;
}

export class Lessons {
  readonly #model: LabModel;
  readonly #clock: Clock;
  readonly #panes: Panes;
  readonly #pool: Pool;
  readonly #box: HTMLElement;
  #cur: Current | null = null;
  /** Set while the lesson itself loads or applies a setting (not the user). */
  #own = false;
  #timer: ReturnType<typeof setTimeout> | undefined;
  #callout: { pane: number; tick: number; drone: number; text: string } | null = null;
  /** Hides the run ahead (the strip's future) while a question waits for its answer. */
  onVeil: (on: boolean) => void = () => {};

  constructor(model: LabModel, clock: Clock, panes: Panes, pool: Pool) {
    this.#model = model;
    this.#clock = clock;
    this.#panes = panes;
    this.#pool = pool;
    this.#box = byId('lesson');
    byId('lessons-open').addEventListener('click', () => (this.#box.hidden ? this.showList() : this.close()));
    clock.on('stopped', (tick) => {
      const c = this.#cur;
      if (c && c.state.tick === tick) this.#explain();
    });
    // The user loaded another scenario: the lesson is left (its list stays).
    model.on('loaded', () => {
      if (!this.#own && this.#cur) {
        this.#leave();
        this.showList();
      }
    });
    // The user moved a slider: the lesson's run is flown again with it, from the start.
    model.on('changed', () => {
      if (this.#own || !this.#cur) return;
      clearTimeout(this.#timer);
      this.#timer = setTimeout(() => this.#userSetting(), 300);
    });
    panes.addOverlay((ctx, k, camera) => {
      const c = this.#callout;
      if (!c || c.pane !== k || model.lab.tick !== c.tick) return;
      const f = model.lab.panes[k]?.frame;
      if (!f) return;
      drawCallout(ctx, camera.sx(f.x(c.drone)), camera.sy(f.y(c.drone)), camera.width, camera.height, c.text);
    });
  }

  /** The lessons in order: [{id, title}]. */
  list(): { id: string; title: string }[] {
    return LESSONS.map((l) => ({ id: l.id, title: TEXTS[l.id]!.title }));
  }

  /** The lesson open now, as it stands (null: none). */
  state(): LessonState | null {
    return this.#cur ? structuredClone(this.#cur.state) : null;
  }

  /** Ids of the lessons seen through. */
  progress(): string[] {
    try {
      const v = JSON.parse(localStorage.getItem(PROGRESS_KEY) ?? '[]');
      return Array.isArray(v) ? v.filter((x): x is string => typeof x === 'string') : [];
    } catch {
      return [];
    }
  }

  #markDone(id: string): void {
    const done = new Set(this.progress());
    done.add(id);
    try {
      localStorage.setItem(PROGRESS_KEY, JSON.stringify([...done]));
    } catch {
      // Not kept: the page goes on.
    }
  }

  /** Opens lesson `id` (its first setup); resolves once its question can be checked. */
  open(id: string): Promise<LessonState> {
    const def = LESSONS.find((l) => l.id === id);
    if (!def) return Promise.reject(new Error(UI.badLesson(id, LESSONS.map((l) => l.id))));
    return this.#start(def, def.setup);
  }

  /** Applies the lesson's "try this" and starts its run again. */
  tryThis(): Promise<LessonState> | null {
    const c = this.#cur;
    return c ? this.#start(c.def, c.def.tryThis(c.setup)) : null;
  }

  /** Answers the question (a choice's id, or a number for a guess). */
  answer(given: string | number): void {
    const c = this.#cur;
    if (!c || c.state.phase === 'flying') return;
    c.state.given = given;
    const a = c.state.answer;
    c.state.correct = typeof a === 'number' ? Math.abs(Number(given) - a) <= (c.def.tolerance ?? 0) : a === given;
    c.state.phase = 'watching';
    this.#render();
  }

  /** Plays to the key moment (it pauses there by itself). */
  play(): void {
    const c = this.#cur;
    if (!c || c.state.tick === null) return;
    if (this.#model.lab.tick >= c.state.tick) {
      this.#own = true;
      this.#model.reload();
      this.#own = false;
    }
    this.#clock.stopAt(c.state.tick);
    this.#clock.setRunning(true);
  }

  /** Goes straight to the key moment, paused, explained. */
  async skip(): Promise<void> {
    const c = this.#cur;
    if (!c || c.state.tick === null) return;
    this.#clock.setRunning(false);
    await this.#model.seek(c.state.tick);
    this.#explain();
  }

  close(): void {
    this.#leave();
    this.#box.hidden = true;
  }

  #leave(): void {
    this.onVeil(false);
    document.body.classList.remove('in-lesson');
    this.#cur = null;
    this.#callout = null;
    this.#clock.stopAt(null);
    document.body.classList.remove('side-views');
  }

  async #start(def: LessonDef, setup: Setup): Promise<LessonState> {
    const model = this.#model, clock = this.#clock;
    clock.setRunning(false);
    this.#callout = null;
    let params: Params = structuredClone(DEFAULT_PARAMS);
    for (const [path, v] of setup.params) params = withParam(params, path, v);
    this.#own = true;
    let failed: string | null = null;
    try {
      const same = setup.protocols.length === model.protocols.length && setup.protocols.every((p, k) => p === model.protocols[k]);
      if (!same) model.setProtocols(setup.protocols);
      model.applyParams(params);
      failed = typeof setup.scenario === 'string' ? model.loadNamed(setup.scenario, setup.drones, setup.seed ?? model.seed) : model.load(setup.scenario());
    } catch (e) {
      failed = errorText(e);
    } finally {
      this.#own = false;
    }
    document.body.classList.toggle('side-views', setup.sideViews === true);
    document.body.classList.add('in-lesson');
    this.onVeil(true);
    clock.setSlowNearDanger(true);
    const state: LessonState = { id: def.id, title: TEXTS[def.id]!.title, phase: 'flying', answer: null, given: null, correct: null, tick: null, pane: def.pane, facts: null, cause: null, error: failed };
    const cur: Current = { def, setup, state, gen: model.generation, ready: Promise.resolve() };
    this.#cur = cur;
    this.#box.hidden = false;
    this.#render();
    if (failed === null) {
      cur.ready = (async () => {
        // The key moment is read off the run flown ahead.
        await model.ahead;
        if (this.#cur !== cur || cur.gen !== model.generation) return;
        const a = model.series?.approaches()[def.pane];
        if (a && a.tick >= 0) {
          state.tick = a.tick;
          clock.stopAt(a.tick);
        }
        await this.#fly(cur, a && a.tick >= 0 ? { time: a.tick * model.lab.dt, distance: a.distance } : null);
      })();
      await cur.ready;
    }
    return this.state()!;
  }

  /** The runs the answer and the texts are read from: each pane's protocol, with the settings
   * in force, as `dffp run --json` flies them. */
  async #fly(cur: Current, moment: { time: number; distance: number } | null): Promise<void> {
    const model = this.#model;
    const lab = model.lab;
    const by = lab.by;
    try {
      const reports = await Promise.all(
        lab.panes.map((p) => this.#pool.call('run', { request: { scenario: by ? by.name : lab.scenario, protocol: p.protocol, params: model.params, seed: lab.seed, ...(by?.drones ? { drones: by.drones } : {}) } }) as Promise<RunReport>),
      );
      if (this.#cur !== cur || cur.gen !== model.generation) return;
      const p = model.params;
      const facts: LessonFacts = {
        scenario: lab.scenario.name,
        names: lab.panes.map((q) => shortName(q.protocol)),
        min: reports.map((r) => r.min_separation_m),
        overhead: reports.map((r) => r.overhead_s),
        collisions: reports.map((r) => r.possible_collisions),
        pane: cur.def.pane,
        time: moment?.time ?? Number.NaN,
        distance: moment?.distance ?? Number.NaN,
        cd: p.metrics.collision_distance_m,
        dirFactor: p.dffp.dir_factor,
        dirRatio: p.dffp.dir_ratio,
        ffpReach: p.ffp.fr_dist + p.ffp.alpha,
        dffpReach: p.dffp.fr_dist + p.dffp.alpha,
        drones: lab.n,
      };
      cur.state.facts = facts;
      cur.state.answer = cur.def.answer(facts);
      cur.state.phase = 'question';
    } catch (e) {
      if (this.#cur === cur) cur.state.error = errorText(e);
    }
    if (this.#cur === cur) this.#render();
  }

  /** A slider moved during a lesson: its run starts again with the setting, asked again. */
  #userSetting(): void {
    const c = this.#cur;
    if (!c) return;
    const model = this.#model;
    const changed: [string, number][] = [];
    for (const [section, values] of Object.entries(model.params)) {
      if (typeof values !== 'object' || values === null) continue;
      for (const [k, v] of Object.entries(values as Record<string, unknown>)) {
        const d = (DEFAULT_PARAMS as unknown as Record<string, Record<string, unknown>>)[section]?.[k];
        if (typeof v === 'number' && v !== d) changed.push([`${section}.${k}`, v]);
      }
    }
    void this.#start(c.def, { ...c.setup, params: changed });
  }

  /** At the key moment: the cause, the callout, the check, the explanation. */
  #explain(): void {
    const c = this.#cur;
    const model = this.#model;
    if (!c || c.state.tick === null) return;
    const a = model.series?.approaches()[c.def.pane];
    const lab = model.lab;
    const pane = lab.panes[c.def.pane];
    if (a && pane) {
      const f = pane.frame;
      const [i, j] = a.pair;
      // The drone that avoids, of the pair, is the one whose step shows the cause.
      const who = f.avoids(i) ? i : j;
      const other = who === i ? j : i;
      model.select(who, c.def.pane);
      const ins = pane.inspect(who, lab.ids);
      const term = ins?.explanation.obstacles.find((t) => t.index === other);
      if (term) c.state.cause = { drone: lab.ids[who]!, obstacle: lab.ids[other]!, catch: term.catch, distance: term.distance, offNose: (term.theta_self * 180) / Math.PI };
      const text = `${UI.at(fixed(a.distance, 1), fixed(a.tick * lab.dt, 1))} ${c.state.cause ? causeText(c.state.cause) : ''}`;
      this.#callout = { pane: c.def.pane, tick: a.tick, drone: who, text };
      this.#panes.reveal(c.def.pane, [i, j]);
    }
    c.state.phase = 'explained';
    this.onVeil(false);
    this.#markDone(c.def.id);
    this.#render();
  }

  /** The list of lessons, with the progress. */
  showList(): void {
    this.#box.hidden = false;
    if (!this.#cur) this.#render();
  }

  #render(): void {
    const box = this.#box;
    box.textContent = '';
    const done = new Set(this.progress());
    const list = el('ol', { class: 'lesson-list' });
    // Numbered, the titles on hover and for the screen reader, when a lesson is open; in full
    // when choosing one.
    const short = this.#cur !== null;
    for (const [k, l] of LESSONS.entries()) {
      const name = TEXTS[l.id]!.title;
      const mark = done.has(l.id) ? ` ${UI.done}` : '';
      const b = el('button', { type: 'button', 'aria-current': String(this.#cur?.def.id === l.id), title: name, ...(short ? { 'aria-label': `${k + 1}. ${name}${mark}` } : {}) }, short ? `${k + 1}${mark}` : `${k + 1}. ${name}${mark}`);
      b.addEventListener('click', () => void this.open(l.id));
      list.append(el('li', {}, b));
    }
    const head = el('div', { class: 'lesson-head' }, el('h2', { id: 'lesson-title' }, UI.lessons), el('span', { class: 'lesson-progress' }, UI.progress(done.size, LESSONS.length)));
    const close = el('button', { type: 'button', class: 'lesson-close' }, UI.close);
    close.addEventListener('click', () => this.close());
    head.append(close);
    box.append(head, list);
    const c = this.#cur;
    if (!c) return;
    const t = TEXTS[c.def.id]!;
    const s = c.state;
    const k = LESSONS.indexOf(c.def) + 1;
    box.append(el('h3', {}, UI.heading(k, LESSONS.length, t.title)));
    if (s.error) {
      box.append(el('p', { class: 'warn', role: 'alert' }, s.error));
      return;
    }
    const f = s.facts;
    if (!f) {
      box.append(el('p', {}, UI.flying));
      return;
    }
    box.append(el('p', {}, t.intro(f)));
    const q = el('fieldset', { class: 'lesson-question' }, el('legend', {}, `${UI.predict}: ${t.question(f)}`));
    if (t.choices) {
      for (const [id, label] of Object.entries(t.choices)) {
        const b = el('button', { type: 'button', 'data-choice': id, 'aria-pressed': String(s.given === id) }, label);
        b.addEventListener('click', () => this.answer(id));
        q.append(b);
      }
    } else {
      const input = el('input', { type: 'number', id: 'lesson-guess', min: '0', step: '0.1', inputmode: 'decimal' });
      if (typeof s.given === 'number') input.value = String(s.given);
      const check = el('button', { type: 'button' }, UI.check);
      const go = () => {
        if (input.value.trim() !== '' && Number.isFinite(Number(input.value))) this.answer(Number(input.value));
      };
      check.addEventListener('click', go);
      input.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') go();
      });
      q.append(el('label', { for: 'lesson-guess' }, UI.yourGuess), input, check);
    }
    box.append(q);
    if (s.phase === 'question') return;
    const given = t.choices && typeof s.given === 'string' ? (t.choices[s.given] ?? s.given) : `${fixed(Number(s.given), 1)} m`;
    if (s.phase === 'watching') {
      box.append(el('p', {}, UI.answered(given)));
      const play = el('button', { type: 'button', class: 'lesson-play' }, UI.play);
      play.addEventListener('click', () => this.play());
      const skip = el('button', { type: 'button', class: 'lesson-skip' }, UI.skip);
      skip.addEventListener('click', () => void this.skip());
      box.append(el('div', { class: 'row' }, play, skip));
      return;
    }
    const answer = t.choices && typeof s.answer === 'string' ? (t.choices[s.answer] ?? s.answer) : `${fixed(Number(s.answer), 1)} m`;
    box.append(el('p', { class: s.correct ? 'lesson-right' : 'lesson-wrong', role: 'status' }, `${s.correct ? UI.right : UI.wrong} ${UI.theRun}: ${answer}.`));
    box.append(el('p', {}, t.explain(f)));
    const tryB = el('button', { type: 'button', class: 'lesson-try' }, `${UI.tryThis}: ${t.tryThis}`);
    tryB.addEventListener('click', () => void this.tryThis());
    const row = el('div', { class: 'row' }, tryB);
    const next = LESSONS[k];
    if (next) {
      const nb = el('button', { type: 'button' }, `${UI.next}: ${TEXTS[next.id]!.title}`);
      nb.addEventListener('click', () => void this.open(next.id));
      row.append(nb);
    }
    box.append(row);
  }
}

/** The callout: a box of words near the pane's edge, an arrow from it to the drone at (px, py). */
function drawCallout(ctx: CanvasRenderingContext2D, px: number, py: number, w: number, h: number, text: string): void {
  ctx.save();
  ctx.font = font(13, true);
  const maxW = Math.min(260, w - 40);
  const lines: string[] = [];
  let line = '';
  for (const word of text.split(' ')) {
    const next = line ? `${line} ${word}` : word;
    if (ctx.measureText(next).width > maxW && line) {
      lines.push(line);
      line = word;
    } else line = next;
  }
  if (line) lines.push(line);
  const bw = maxW + 16, bh = lines.length * 17 + 12;
  // On the side of the pane away from the drone, clear of the read-out at the top right.
  const bx = px > w / 2 ? 12 : w - bw - 12;
  const by = Math.min(h - bh - 30, Math.max(72, py > h / 2 ? py - bh - 60 : py + 60));
  ctx.strokeStyle = '#1d1d1b';
  ctx.lineWidth = 2;
  ctx.beginPath();
  const ax = bx + bw / 2, ay = by + (py > by ? bh : 0);
  ctx.moveTo(ax, ay);
  ctx.lineTo(px, py);
  ctx.stroke();
  // The arrow's head at the drone.
  const ang = Math.atan2(py - ay, px - ax);
  ctx.beginPath();
  ctx.moveTo(px, py);
  ctx.lineTo(px - 12 * Math.cos(ang - 0.4), py - 12 * Math.sin(ang - 0.4));
  ctx.lineTo(px - 12 * Math.cos(ang + 0.4), py - 12 * Math.sin(ang + 0.4));
  ctx.closePath();
  ctx.fillStyle = '#1d1d1b';
  ctx.fill();
  ctx.fillStyle = '#fffbe6';
  ctx.fillRect(bx, by, bw, bh);
  ctx.strokeRect(bx, by, bw, bh);
  ctx.fillStyle = '#1d1d1b';
  ctx.textBaseline = 'top';
  for (const [k, l] of lines.entries()) ctx.fillText(l, bx + 8, by + 7 + k * 17);
  ctx.restore();
}
