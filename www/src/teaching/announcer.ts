// The live region: what matters, in words, for a screen-reader user following a run — the
// closest approach so far as it crosses round distances, a possible collision, a drone
// finishing, the run finishing, a jump in time. Only while the run goes forward by itself or
// by a step: scrubbing says where it landed, once. Each message is kept until the next.

import { num, t } from '../i18n';
import type { LabModel } from '../model/lab';
import { byId } from '../view/dom';
import { shortName } from '../view/names';
import type { Panes } from '../view/panes';

/** The closest approach is announced when it first drops under each of these, m. */
const THRESHOLDS = [100, 50, 30, 20, 15, 10, 5, 2];
/** Individual drones finishing are announced up to this many drones. */
const MAX_NAMED_DRONES = 10;

/** Names as a list: "a, b and c" in the page's language. */
function list(names: string[]): string {
  return names.length < 2 ? names.join('') : t('say.and', { a: names.slice(0, -1).join(', '), b: names.at(-1)! });
}

interface PaneWatch {
  below: number;
  collisions: number;
  finished: Set<number>;
}

export class Announcer {
  readonly #model: LabModel;
  readonly #el: HTMLElement;
  #watch: PaneWatch[] = [];
  #wasDone = false;
  #lastTick = 0;
  /** Messages said so far (for the tests; the live region holds the latest). */
  readonly log: string[] = [];

  constructor(model: LabModel, panes: Panes) {
    this.#model = model;
    this.#el = byId('announce');
    model.on('loaded', () => this.#reset());
    panes.on('frame', () => this.#check());
    model.on('seeked', () => {
      this.#sync();
      this.say(t('say.at', { t: num(model.lab.time, 1) }));
    });
  }

  say(text: string): void {
    this.log.push(text);
    if (this.log.length > 200) this.log.splice(0, 100);
    this.#el.textContent = text;
  }

  #reset(): void {
    this.#sync();
    const lab = this.#model.lab;
    this.say(t('say.loaded', { name: lab.scenario.name, drones: t('drones', { n: lab.n }), protocols: list(lab.panes.map((p) => shortName(p.protocol))) }));
  }

  /** Takes the run as it is now without announcing it (after a load or a jump). */
  #sync(): void {
    const lab = this.#model.lab;
    this.#lastTick = lab.tick;
    this.#wasDone = lab.done;
    this.#watch = lab.panes.map((p) => {
      const m = p.report?.min_separation_m ?? Infinity;
      return {
        below: THRESHOLDS.filter((t) => m < t).length,
        collisions: Number(p.report?.possible_collisions ?? 0),
        finished: new Set(p.report?.drones.flatMap((d, i) => (d.time_s === null ? [] : [i])) ?? []),
      };
    });
  }

  #check(): void {
    const lab = this.#model.lab;
    if (lab.tick < this.#lastTick) {
      this.#sync();
      return;
    }
    if (lab.tick === this.#lastTick) return;
    this.#lastTick = lab.tick;
    const out: string[] = [];
    lab.panes.forEach((p, k) => {
      const w = this.#watch[k];
      const r = p.report;
      if (!w || !r) return;
      const name = shortName(p.protocol);
      const m = r.min_separation_m;
      if (m !== null) {
        const below = THRESHOLDS.filter((t) => m < t).length;
        if (below > w.below) {
          w.below = below;
          out.push(t('say.closest', { name, d: num(m, 1), pair: this.#pair(k, m) }));
        }
      }
      const pairs = Number(r.possible_collisions);
      if (pairs > w.collisions) {
        w.collisions = pairs;
        out.push(t('say.collision', { name, n: pairs, cd: this.#model.params.metrics.collision_distance_m }));
      }
      const newly = r.drones.flatMap((d, i) => (d.time_s !== null && !w.finished.has(i) ? [i] : []));
      for (const i of newly) w.finished.add(i);
      if (newly.length && lab.n <= MAX_NAMED_DRONES) {
        for (const i of newly) out.push(t('say.finished', { name, id: r.drones[i]!.id, t: num(r.drones[i]!.time_s, 1) }));
      } else if (newly.length) out.push(t('say.finishedN', { name, n: w.finished.size, all: lab.n }));
    });
    if (lab.done && !this.#wasDone) {
      this.#wasDone = true;
      const parts = lab.panes.map((p) => {
        const r = p.report;
        const over = r?.overhead_s;
        return t('say.summary', {
          name: shortName(p.protocol),
          done: t(r?.completed ? 'say.completed' : 'say.notCompleted'),
          overhead: over !== null && over !== undefined ? t('say.overhead', { v: num(over, 1) }) : '',
          min: num(r?.min_separation_m, 1),
          collisions: Number(r?.possible_collisions ?? 0),
        });
      });
      out.push(t('say.end', { parts: parts.join('; ') }));
    }
    if (out.length) this.say(out.join(' '));
  }

  /** " between A and B" for the pair at distance `m` now, when it is them now. */
  #pair(k: number, m: number): string {
    const lab = this.#model.lab;
    const f = lab.panes[k]!.frame;
    const ids: string[] = [];
    for (let i = 0; i < f.n; i++) {
      if (Math.abs(f.nearest(i) - m) < 1e-6) ids.push(lab.ids[i]!);
    }
    return ids.length === 2 ? t('say.pair', { a: ids[0]!, b: ids[1]! }) : '';
  }
}
