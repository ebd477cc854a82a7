// The Experiments view: table 5.1, table 5.2 (any drone counts), the table 4.1 sweep and a grid
// the user sets, run on the page's workers with a progress bar and a cancel button, with the
// lab's current parameters and any number of seeds. Results as tables beside the thesis's
// figures, the sweep as a sortable table and a heatmap; rows open their run in the live panes,
// "apply" loads a setting into the sliders. The page stays responsive: the main thread only
// draws what the workers send back.

import { core } from '../core';
import { lang, num, t } from '../i18n';
import { byId, el } from '../view/dom';
import { errorText } from '../model/errors';
import { showError } from '../view/errors';
import type { LabModel } from '../model/lab';
import { getParam } from '../model/params';
import { SHORT } from '../view/names';
import {
  AVOIDING_PROTOCOLS,
  CANONICAL,
  DEFAULT_PARAMS,
  DEFAULT_SEED,
  GRID_AXES,
  PARAM_PATHS,
  SWEEP_MISSIONS,
  TABLE_4_1_GRID,
  TABLE_5_2_SIZES,
  DEFAULT_PROTOCOLS,
  type Kind,
  type Output,
  type Params,
  type Setting,
  type SweepRow,
} from '../types';
import { Cancelled } from '../services/pool';
import { download } from './download';
import { Heatmap } from './heatmap';
import { experimentPlan, type Finished, type Plan, type Runner } from './run';
import { whyTables } from '../teaching/thesis';
import { isSeeded, isSweep, protocolTable, shortest, SweepTable, table51, table52 } from './tables';

type Tab = 'table' | 'random' | 'sweep' | 'grid';

const TABS: [Tab, string][] = [
  ['table', t('xp.tab.table')],
  ['random', t('xp.tab.random')],
  ['sweep', t('xp.tab.sweep')],
  ['grid', t('xp.tab.grid')],
];

/** The protocols as the thesis names them in a sentence: "no avoidance, FFP and D-FFP". */
function protocolList(kind: Kind): string {
  // "No avoidance" in a sentence is lower case; the protocols' names are names.
  const names = DEFAULT_PROTOCOLS[kind].map((p) => (p === 'none' ? SHORT[p].charAt(0).toLocaleLowerCase() + SHORT[p].slice(1) : SHORT[p]));
  return list(names);
}

/** Names as a list, "a, b and c", in the page's language. */
function list(names: readonly string[]): string {
  return names.length > 1 ? t('say.and', { a: names.slice(0, -1).join(', '), b: names.at(-1)! }) : names.join('');
}

/** Each tab's line of help, its numbers the core's (table 4.1's size is the default sweep's). */
function tabHelp(tab: Tab): string {
  switch (tab) {
    case 'table':
      return t('xp.help.table', { n: CANONICAL.length, protocols: protocolList('table') });
    case 'random': {
      const p = protocolList('random');
      return t('xp.help.random', { protocols: p.charAt(0).toLocaleUpperCase() + p.slice(1) });
    }
    case 'sweep':
      return t('xp.help.sweep', { n: experimentPlan('sweep').size.units, protocols: protocolList('sweep'), missions: list(SWEEP_MISSIONS) });
    case 'grid':
      return t('xp.help.grid', { protocols: protocolList('sweep'), n: SWEEP_MISSIONS.length });
  }
}

/** `params` with a sweep setting's values, as the core's sweep flew them. */
const withSetting = (params: Params, s: Setting): Params => core.applySetting(params, Float64Array.from(GRID_AXES, (a) => s[a])) as Params;

/** Builds a number input. */
function numberInput(id: string, value: string, size = 6): HTMLInputElement {
  return el('input', { id, type: 'text', inputmode: 'decimal', autocomplete: 'off', size: String(size), value });
}

export class ExperimentsView {
  readonly root: HTMLElement;
  private tab: Tab = 'table';
  private last: Partial<Record<Tab, Finished>> = {};
  private readonly results = el('div', { id: 'xp-results', 'aria-live': 'polite' });
  private readonly progress = el('progress', { id: 'xp-progress', max: '1', value: '0' });
  private readonly status = el('span', { id: 'xp-status' });
  // The fuzzer (controllers/fuzz.ts) leaves Run alone: a junk seed count could keep every core busy for minutes.
  private readonly runButton = el('button', { id: 'xp-run', type: 'button', class: 'primary', 'data-nofuzz': '' }, t('xp.run'));
  private readonly cancelButton = el('button', { id: 'xp-cancel', type: 'button', disabled: '' }, t('xp.cancel'));
  private readonly note = el('p', { class: 'xp-note' });
  private readonly help = el('p', { class: 'xp-help' });
  private readonly tabButtons = new Map<Tab, HTMLButtonElement>();
  private readonly seedIn = numberInput('xp-seed', String(DEFAULT_SEED), 8);
  private readonly seedsIn = numberInput('xp-seeds', '1', 5);
  private readonly dronesIn = numberInput('xp-drones', TABLE_5_2_SIZES.join(', '), 14);
  private readonly gridIns = new Map<string, HTMLInputElement>();
  /** The protocols the tables fly besides `none`: FFP and D-FFP (table 5.1) or D-FFP (5.2) as
   * the thesis did, or any others (SD-FFP, ORCA), as `--protocols` on the command line. */
  private readonly protocolIns = new Map<string, HTMLInputElement>();
  private readonly exportCsv = el('button', { id: 'xp-csv', type: 'button', disabled: '', 'data-nofuzz': '' }, t('xp.csv'));
  private readonly exportJson = el('button', { id: 'xp-json', type: 'button', disabled: '', 'data-nofuzz': '' }, t('xp.json'));

  constructor(
    private readonly model: LabModel,
    private readonly runner: Runner,
    private readonly show: (view: 'lab' | 'experiments') => void,
  ) {
    const tabs = el('div', { class: 'xp-tabs', role: 'tablist', 'aria-label': t('xp.tabs') });
    for (const [tab, label] of TABS) {
      const b = el('button', { type: 'button', role: 'tab', 'data-tab': tab, 'aria-selected': 'false' }, label);
      b.addEventListener('click', () => this.select(tab));
      tabs.append(b);
      this.tabButtons.set(tab, b);
    }
    const grid = el('fieldset', { class: 'xp-grid', 'data-for': 'grid' }, el('legend', {}, t('xp.grid')));
    for (const a of GRID_AXES) {
      const v = TABLE_4_1_GRID[a];
      const [from, to] = [v[0]!, v[v.length - 1]!];
      const step = v.length > 1 ? Math.round((v[1]! - v[0]!) * 1e9) / 1e9 : 1;
      const row = el('div', { class: 'xp-axis' }, el('span', {}, a));
      for (const [k, val] of [['from', from], ['to', to], ['step', step]] as const) {
        const input = numberInput(`xp-${a}-${k}`, shortest(val), 5);
        input.setAttribute('aria-label', t('xp.axis', { a, k: t(`xp.${k}`) }));
        this.gridIns.set(`${a}.${k}`, input);
        row.append(input);
      }
      grid.append(row);
    }
    const protocols = el('fieldset', { class: 'xp-protocols', 'data-for': 'tables' }, el('legend', {}, t('xp.protocols')));
    for (const p of AVOIDING_PROTOCOLS) {
      const box = el('input', { type: 'checkbox', id: `xp-protocol-${p}` }) as HTMLInputElement;
      this.protocolIns.set(p, box);
      protocols.append(el('label', {}, box, ` ${SHORT[p]}`));
    }
    const form = el(
      'div',
      { class: 'xp-form' },
      el('label', {}, `${t('xp.seed')} `, this.seedIn),
      el('label', { title: t('xp.seeds.title') }, `${t('xp.seeds')} `, this.seedsIn),
      el('label', { 'data-for': 'random' }, `${t('xp.drones')} `, this.dronesIn),
      protocols,
      grid,
      this.runButton,
      this.cancelButton,
      this.progress,
      this.status,
    );
    this.runButton.addEventListener('click', () => void this.run());
    this.cancelButton.addEventListener('click', () => this.runner.cancel());
    for (const input of [this.seedIn, this.seedsIn, this.dronesIn, ...this.gridIns.values()]) {
      input.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') void this.run();
      });
    }
    this.exportCsv.addEventListener('click', () => this.download('csv'));
    this.exportJson.addEventListener('click', () => this.download('json'));
    this.root = el(
      'section',
      { id: 'experiments', 'aria-label': t('xp.title') },
      el('h2', {}, t('xp.title')),
      this.note,
      tabs,
      this.help,
      form,
      this.results,
      el('div', { class: 'xp-export' }, this.exportCsv, this.exportJson),
    );
    model.on('changed', () => this.updateNote());
    this.select('table');
  }

  /** Says which parameters the experiments fly (the lab's, now). */
  updateNote(): void {
    const changed = PARAM_PATHS.filter((p) => getParam(this.model.params, p) !== getParam(DEFAULT_PARAMS, p));
    const value = (p: (typeof PARAM_PATHS)[number]) => {
      const v = getParam(this.model.params, p);
      return typeof v === 'number' ? shortest(v) : String(v);
    };
    this.note.textContent = t('xp.note', {
      n: this.runner.pool.size,
      changed: changed.length ? t('xp.changed', { list: changed.map((p) => `${p} = ${value(p)}`).join(', ') }) : t('xp.defaults'),
    });
  }

  select(tab: Tab): void {
    this.tab = tab;
    for (const [k, b] of this.tabButtons) b.setAttribute('aria-selected', String(k === tab));
    this.help.textContent = tabHelp(tab);
    this.root.dataset.tab = tab;
    // Each table starts from the thesis's own protocols (FFP and D-FFP; D-FFP for table 5.2).
    if (tab === 'table' || tab === 'random') for (const [p, b] of this.protocolIns) b.checked = (DEFAULT_PROTOCOLS[tab] as readonly string[]).includes(p);
    this.updateNote();
    this.renderResult();
  }

  /** The options of the current tab's form, as dffp.table/random/sweep take them. */
  options(): { kind: Kind; opts: Record<string, unknown> } {
    const kind: Kind = this.tab === 'grid' ? 'sweep' : this.tab;
    const parse = (text: string, what: string): number => {
      // Either decimal sign: the page writes its numbers with the language's.
      const v = Number(text.trim().replace(',', '.'));
      if (text.trim() === '' || !Number.isFinite(v)) throw new Error(t('xp.notNumber', { kind, what, got: text }));
      return v;
    };
    const read = (input: HTMLInputElement, what: string) => parse(input.value, what);
    const opts: Record<string, unknown> = { params: this.model.params, seed: read(this.seedIn, 'seed') };
    const seeds = read(this.seedsIn, 'seeds');
    if (seeds !== 1) opts.seeds = seeds;
    if (kind !== 'sweep') {
      const picked = [...this.protocolIns].filter(([, b]) => b.checked).map(([p]) => p);
      // The thesis's own set stays the plain request (the same object as without the boxes).
      const thesis = DEFAULT_PROTOCOLS[kind].filter((p) => this.protocolIns.has(p));
      if (picked.join() !== thesis.join()) opts.protocols = picked;
    }
    if (kind === 'random') {
      opts.drones = this.dronesIn.value
        .split(/[\s,]+/)
        .filter((s) => s !== '')
        .map((s, k) => parse(s, `drones[${k}]`));
    }
    if (this.tab === 'grid') {
      const grid: Record<string, unknown> = {};
      for (const a of GRID_AXES) {
        const get = (k: string) => read(this.gridIns.get(`${a}.${k}`)!, `grid: ${a}.${k}`);
        grid[a] = { from: get('from'), to: get('to'), step: get('step') };
      }
      opts.grid = grid;
    }
    return { kind, opts };
  }

  /** Runs the current tab's experiment; resolves when it is done, failed or cancelled. */
  async run(): Promise<void> {
    if (this.runner.busy) return;
    let plan: Plan;
    try {
      const { kind, opts } = this.options();
      plan = experimentPlan(kind, opts);
    } catch (e) {
      showError(errorText(e));
      return;
    }
    showError(null);
    const tab = this.tab;
    this.runButton.disabled = true;
    this.cancelButton.disabled = false;
    this.progress.value = 0;
    this.status.textContent = t('xp.starting');
    this.root.dataset.running = 'true';
    try {
      const f = await this.runner.run(plan, (p) => {
        this.progress.value = p.total ? p.done / p.total : 0;
        this.status.textContent = t('xp.progress', { done: p.done, total: p.total });
      });
      this.finished(tab, f);
    } catch (e) {
      if (e instanceof Cancelled) {
        this.progress.value = 0;
        this.status.textContent = t('xp.cancelled');
      }
      else {
        this.status.textContent = t('xp.failed');
        showError(errorText(e));
      }
    } finally {
      this.runButton.disabled = false;
      this.cancelButton.disabled = true;
      delete this.root.dataset.running;
    }
  }

  /** Shows a finished experiment (the view's or dffp.table/random/sweep's) under its tab. */
  finished(tab: Tab, f: Finished): void {
    this.last[tab] = f;
    if (tab === this.tab) this.renderResult();
  }

  /** What the status line says of a finished run. */
  private static summary(f: Finished): string {
    return t('xp.summary', { missions: f.plan.size.missions, s: num(f.wallS, 2), n: f.workers });
  }

  /** Which tab a finished run belongs to (a sweep with a grid given is "your grid"). */
  static tabOf(f: Finished, grid: boolean): Tab {
    return f.plan.kind === 'sweep' ? (grid ? 'grid' : 'sweep') : f.plan.kind;
  }

  /** The tab now shown. */
  get current(): Tab {
    return this.tab;
  }

  private renderResult(): void {
    const f = this.last[this.tab];
    this.exportCsv.disabled = this.exportJson.disabled = !f;
    if (!this.runner.busy) {
      this.status.textContent = f ? ExperimentsView.summary(f) : '';
      this.progress.value = f ? 1 : 0;
    }
    if (!f) {
      this.results.replaceChildren(el('p', { class: 'xp-empty' }, t('xp.empty')));
      return;
    }
    const cd = f.plan.params.metrics.collision_distance_m;
    const open = (scenario: string, seed: number, drones?: number) => this.open(f.plan.params, scenario, seed, drones);
    const o: Output = f.output;
    if (isSweep(o)) {
      const apply = (row: SweepRow) => this.apply(f.plan.params, row);
      const openMission = (row: SweepRow, m: string, seed: number) => this.open(withSetting(f.plan.params, row.setting), m, seed);
      const summary = el(
        'p',
        { class: 'xp-headline' },
        t('xp.sweepHead', { settings: o.ranked.length, missions: SWEEP_MISSIONS.length, seeds: o.seeds ? t('xp.timesSeeds', { n: o.seeds.length }) : '', all: o.missions, safe: o.safe_settings, cd }),
      );
      const table = new SweepTable(o, [...SWEEP_MISSIONS], cd, { apply, openMission });
      const heat = new Heatmap(o, apply);
      // Where the thesis's own D-FFP setting ranks among these (none when the grid lacks it).
      const d = DEFAULT_PARAMS.dffp;
      const at = o.ranked.findIndex((r) => r.setting.fr_dist === d.fr_dist && r.setting.alpha === d.alpha && r.setting.dir_factor === d.dir_factor && r.setting.dir_ratio === d.dir_ratio);
      const rank = at >= 0 ? { at: at + 1, of: o.ranked.length, safe: o.safe_settings } : null;
      this.results.replaceChildren(summary, whyTables(f.plan.params, rank), el('h3', {}, t('xp.heatmap')), heat.root, el('h3', {}, t('xp.every')), table.root);
    } else if (!f.plan.size.thesis) {
      this.results.replaceChildren(protocolTable(o, cd, { open }));
    } else if (f.plan.kind === 'table') {
      this.results.replaceChildren(table51(o, cd, { open }), whyTables(f.plan.params));
    } else {
      this.results.replaceChildren(table52(o, cd, { open }));
    }
    if (isSeeded(o)) this.results.prepend(el('p', { class: 'xp-below' }, t('xp.seeded', { n: o.seeds.length, first: o.seeds[0]!, last: o.seeds[o.seeds.length - 1]!, interval: lang() === 'en' ? o.interval : t('xp.interval') })));
  }

  /** Opens a scenario in the live panes with `params` and `seed`, and goes to the lab. */
  private open(params: Params, scenario: string, seed: number, drones?: number): void {
    this.model.applyParams(structuredClone(params));
    this.model.loadNamed(scenario, drones, seed);
    this.show('lab');
  }

  /** Loads a sweep setting into the sliders and the live panes, and goes to the lab. */
  private apply(params: Params, row: SweepRow): void {
    this.model.applyParams(withSetting(params, row.setting));
    this.show('lab');
  }

  private download(what: 'csv' | 'json'): void {
    const f = this.last[this.tab];
    if (!f) return;
    const name = this.tab === 'table' ? 'table-5-1' : this.tab === 'random' ? 'table-5-2' : this.tab === 'sweep' ? 'sweep' : 'grid';
    if (what === 'csv') download(`${name}.csv`, f.csv, 'text/csv');
    else download(`${name}.json`, `${JSON.stringify(f.output, null, 2)}\n`, 'application/json');
  }

  /** The finished run of a tab (for tests and the API). */
  result(tab: Tab): Finished | undefined {
    return this.last[tab];
  }

  focus(): void {
    byId('xp-run').focus();
  }
}
