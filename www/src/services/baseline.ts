// The live panes' no-avoidance baseline (the reference of the time overhead), flown on a worker
// of its own so that a new scenario can stop a long flight for the old one without touching
// anything else. It flies again when what it depends on changed (see `baselineKey`); the page
// goes on meanwhile and the model takes the result when it lands. One flight at a time: a slider
// dragged through fifty values while a 1,000-drone baseline flies queues one more flight, for the
// last value, not fifty. A flight that fails is reported with one line (`report`).

import { t } from '../i18n';
import { errorText } from '../model/errors';
import type { LabModel } from '../model/lab';
import { baselineKey } from '../model/params';
import type { Baseline } from '../types';
import { Cancelled, Pool } from './pool';

export class Baselines {
  readonly #worker = new Pool(1);
  /** The key of the last flight asked for. */
  #flownFor = '';
  #busy = false;
  #waiters: ((v: number | null) => void)[] = [];
  readonly #model: LabModel;
  readonly #report: (message: string) => void;

  constructor(model: LabModel, report: (message: string) => void) {
    this.#model = model;
    this.#report = report;
    model.on('loaded', () => {
      this.#flownFor = '';
      if (this.#busy) {
        this.#worker.cancel();
        this.#busy = false;
      }
      this.#request();
    });
    model.on('changed', () => this.#request());
  }

  #request(): void {
    const model = this.#model;
    const key = baselineKey(model.params);
    if (key === this.#flownFor) return;
    this.#flownFor = key;
    if (this.#busy) return;
    this.#busy = true;
    const gen = model.generation;
    const lab = model.lab;
    const landed = (v: Baseline) => {
      this.#busy = false;
      // Flown for an older lab or parameters: a flight for the current ones.
      if (gen !== model.generation || baselineKey(model.params) !== key) {
        this.#flownFor = '';
        this.#request();
        return;
      }
      model.baselineLanded(v.time_s ?? null, Number(v.conflicts));
      for (const w of this.#waiters.splice(0)) w(lab.baseline);
    };
    this.#worker.call('baseline', { scenario: lab.scenario, params: model.params, seed: lab.seed }).then(landed, (e) => {
      // Cancelled by a load, which has already started the new lab's own flight.
      if (e instanceof Cancelled) return;
      this.#busy = false;
      this.#report(t('err.baseline', { e: errorText(e) }));
    });
  }

  /** Resolves with the baseline of the current lab once it is known. */
  ready(): Promise<number | null> {
    const key = baselineKey(this.#model.params);
    const lab = this.#model.lab;
    if (key === this.#flownFor && lab.baseline !== null) return Promise.resolve(lab.baseline);
    return new Promise((r) => this.#waiters.push(r));
  }
}
