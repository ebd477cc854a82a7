// The experiments' results as HTML tables: table 5.1 and 5.2 beside the thesis's figures, and
// the sweep as a sortable table. Display only: every number is the command line's (one seed)
// or the core's statistics (several seeds, shown as mean ± the 95 % interval's half-width).

import { type Key, num, t } from '../i18n';
import { el } from '../view/dom';
import { shortName } from '../view/names';
import { termEl } from '../view/terms';
import { DEFAULT_SEED, THESIS, type CellStats, type Output, type RunReport, type SeededResult, type Summary, type SweepResult, type SweepRow } from '../types';

/** `v` with `d` decimals, or a dash. */
export function fmt(v: number | null | undefined, d = 2): string {
  return num(v, d);
}

/** "mean ± half-width" of a summary (the mean alone with one value). */
export function meanCi(s: Summary | undefined, d = 2): string {
  if (!s || s.mean === null) return '—';
  const half = s.ci95 ? (s.ci95[1] - s.ci95[0]) / 2 : null;
  return half === null ? fmt(s.mean, d) : `${fmt(s.mean, d)} ± ${fmt(half, d)}`;
}

function summaryTitle(s: Summary | undefined): string {
  if (!s) return '';
  const ci = s.ci95 ? t('xt.ci', { lo: fmt(s.ci95[0]), hi: fmt(s.ci95[1]) }) : t('xt.one');
  return t('xt.summary', { runs: t('xt.runs', { n: s.n }), missing: s.missing ? t('xt.missing', { n: s.missing }) : '', ci, sd: fmt(s.sd), min: fmt(s.min), max: fmt(s.max) });
}

/** A setting's value as the core gives it (its shortest decimal), with the page's decimal sign. */
export function shortest(v: number): string {
  return num(v, Number.isInteger(v) ? 0 : Math.min(6, String(v).split('.')[1]?.length ?? 0));
}

export const isSeeded = (o: Output): o is SeededResult => !Array.isArray(o) && 'cells' in o;
export const isSweep = (o: Output): o is SweepResult => !Array.isArray(o) && 'ranked' in o;

/** One cell's figures for display: a run's, or the means over its seeds. */
interface Figures {
  scenario: string;
  protocol: string;
  time: number | null;
  overhead: number | null;
  minSep: number | null;
  below: boolean;
  cell: CellStats | null;
  run: RunReport;
}

function figures(o: Output, cd: number): Figures[] {
  if (Array.isArray(o)) {
    return o.map((r) => ({ scenario: r.scenario, protocol: r.protocol, time: r.mission_time_s, overhead: r.overhead_s, minSep: r.min_separation_m, below: r.min_separation_m !== null && r.min_separation_m < cd, cell: null, run: r }));
  }
  if (!isSeeded(o)) return [];
  const mean = (c: CellStats, f: string) => (c.stats[f]?.missing ? null : (c.stats[f]?.mean ?? null));
  return o.cells.map((c) => ({ scenario: c.scenario, protocol: c.protocol, time: mean(c, 'mission_time_s'), overhead: mean(c, 'overhead_s'), minSep: mean(c, 'min_separation_m'), below: c.below_collision_runs > 0, cell: c, run: c.runs[0]! }));
}

/** A figure cell: the value (mean ± half-width with seeds), marked when below the distance. */
function valueCell(f: Figures, field: 'overhead_s' | 'min_separation_m' | 'mission_time_s', mark: boolean): HTMLTableCellElement {
  const v = field === 'overhead_s' ? f.overhead : field === 'min_separation_m' ? f.minSep : f.time;
  const dnf = !f.cell && field === 'overhead_s' && !f.run.completed;
  const td = el('td', { class: 'num' }, f.cell ? meanCi(f.cell.stats[field]) : dnf ? 'DNF' : fmt(v));
  if (f.cell) td.title = summaryTitle(f.cell.stats[field]);
  if (mark && f.below) {
    td.classList.add('bad');
    const where = f.cell ? t('xt.belowIn', { k: f.cell.below_collision_runs, n: f.cell.runs.length, w: fmt(f.cell.worst_min_separation_m) }) : '';
    td.title = `${td.title ? `${td.title}; ` : ''}${t('xt.below')}${where}`;
  }
  return td;
}

/** Table 5.1's means (baseline, FFP overhead, FFP min, D-FFP overhead, D-FFP min) and
 * D-FFP's cut of the mean overhead, as src/experiments/headline.rs computes them. */
export function headline(o: Output, cd: number): { means: number[] | null; cut: number | null; below: string[] } {
  const fs = figures(o, cd);
  const rows: Figures[][] = [];
  for (let k = 0; k + 2 < fs.length; k += 3) rows.push(fs.slice(k, k + 3));
  let means: number[] | null = rows.length ? [0, 0, 0, 0, 0] : null;
  for (const [none, ffp, dffp] of rows) {
    const v = [none?.time, ffp?.overhead, ffp?.minSep, dffp?.overhead, dffp?.minSep];
    if (!means || v.some((x) => x === null || x === undefined)) {
      means = null;
      break;
    }
    v.forEach((x, i) => {
      means![i]! += (x as number) / rows.length;
    });
  }
  const cut = means && means[1]! > 0 ? 100 * (1 - means[3]! / means[1]!) : null;
  return { means, cut, below: fs.filter((f) => f.protocol !== 'none' && f.below).map((f) => `${f.scenario} ${shortName(f.protocol)}`) };
}

export interface RowActions {
  /** Opens a scenario in the live panes with the experiment's parameters and this seed. */
  open: (scenario: string, seed: number, drones?: number) => void;
}

function openButton(label: string, title: string, go: () => void): HTMLButtonElement {
  const b = el('button', { type: 'button', class: 'xp-open', title }, label);
  b.addEventListener('click', go);
  return b;
}

/** A column heading from the catalogue, with its "ST" (the thesis's time overhead) defined where it appears. */
function withTerms(h: string): (Node | string)[] {
  const at = h.search(/\bST\b/);
  return at < 0 ? [h] : [h.slice(0, at), termEl('ST', 'st'), h.slice(at + 2)];
}

/** Table 5.1 beside the thesis's, with the headline and the cells below the distance marked. */
export function table51(o: Output, cd: number, act: RowActions): HTMLElement {
  const fs = figures(o, cd);
  const seeded = isSeeded(o);
  const keys: Key[] = ['xt.scenario', 'xt.base', 'xt.ffpSt', 'xt.ffpMin', 'xt.dffpSt', 'xt.dffpMin', 'xt.thesisBase', 'xt.thesisFfpSt', 'xt.thesisFfpMin', 'xt.thesisDffpSt', 'xt.thesisDffpMin'];
  const head = el('tr', {}, ...[...keys.map((k) => t(k)), ''].map((h) => el('th', {}, ...withTerms(h))));
  const body = el('tbody');
  THESIS.table_5_1.forEach((th, k) => {
    const [none, ffp, dffp] = [fs[3 * k], fs[3 * k + 1], fs[3 * k + 2]];
    if (!none || !ffp || !dffp) return;
    const seed = Number(none.run.seed);
    body.append(
      el(
        'tr',
        { 'data-scenario': th.scenario },
        el('th', { scope: 'row' }, th.scenario),
        valueCell(none, 'mission_time_s', false),
        valueCell(ffp, 'overhead_s', false),
        valueCell(ffp, 'min_separation_m', true),
        valueCell(dffp, 'overhead_s', false),
        valueCell(dffp, 'min_separation_m', true),
        ...[th.min_time_s, th.ffp_overhead_s, th.ffp_min_m, th.dffp_overhead_s, th.dffp_min_m].map((v) => el('td', { class: 'num thesis' }, fmt(v))),
        el('td', {}, openButton(t('xt.open'), t('xt.openScenario', { name: th.scenario, seed }), () => act.open(th.scenario, seed))),
      ),
    );
  });
  const h = headline(o, cd);
  const tm = (f: (r: (typeof THESIS.table_5_1)[number]) => number) => THESIS.table_5_1.reduce((s, r) => s + f(r), 0) / THESIS.table_5_1.length;
  const foot = el('tfoot');
  if (h.means) {
    foot.append(
      el(
        'tr',
        {},
        el('th', { scope: 'row' }, t(seeded ? 'xt.meanOfMeans' : 'xt.mean')),
        ...h.means.map((v) => el('td', { class: 'num' }, fmt(v))),
        ...[tm((r) => r.min_time_s), tm((r) => r.ffp_overhead_s), tm((r) => r.ffp_min_m), tm((r) => r.dffp_overhead_s), tm((r) => r.dffp_min_m)].map((v) => el('td', { class: 'num thesis' }, fmt(v))),
        el('td'),
      ),
    );
  }
  const lines = [
    h.cut === null
      ? t('xt.dnf')
      : t('xt.cut', { v: num(h.cut, 1), thesis: num(THESIS.overhead_cut_pct, 1) }),
  ];
  if (h.below.length) lines.push(t('xt.belowCd', { cd, some: seeded ? t('xt.someSeed') : '', list: h.below.join(', ') }));
  return el('div', { class: 'xp-result' }, el('table', { class: 'xp-table' }, el('thead', {}, head), body, foot), ...lines.map((l, i) => el('p', { class: i === 0 ? 'xp-headline' : 'xp-below' }, l)));
}

/** The mean over drones of each drone's minimum separation, m (the thesis's "promedio dist. min."). */
function meanMin(r: RunReport): number | null {
  const v = r.drones.map((d) => d.min_separation_m).filter((m): m is number => m !== null);
  return v.length ? v.reduce((a, b) => a + b, 0) / v.length : null;
}

/** Table 5.2 beside the thesis's (for the thesis's drone counts). */
export function table52(o: Output, cd: number, act: RowActions): HTMLElement {
  const fs = figures(o, cd);
  const seeded = isSeeded(o);
  const cols = seeded
    ? [t('xt.drones'), t('xt.total'), t('xt.overhead'), t('xt.minD'), t('xt.worst'), t('xt.runsBelow', { cd }), t('xt.collisions'), t('xt.thesisTotal'), t('xt.meanMin'), t('xt.collisions'), '']
    : [t('xt.drones'), t('xt.total'), t('xt.overhead'), t('xt.meanMinM'), t('xt.collisions'), t('xt.thesisTotal'), t('xt.meanMin'), t('xt.collisions'), ''];
  const body = el('tbody');
  for (const f of fs) {
    const n = f.run.drones.length;
    const th = THESIS.table_5_2.find((r) => r[0] === n);
    const seed = Number(f.run.seed);
    const cells: HTMLElement[] = [el('th', { scope: 'row' }, String(n)), valueCell(f, 'mission_time_s', false), valueCell(f, 'overhead_s', false)];
    if (f.cell) {
      cells.push(valueCell(f, 'min_separation_m', true), el('td', { class: 'num' }, fmt(f.cell.worst_min_separation_m)), el('td', { class: 'num' }, `${num(100 * f.cell.below_collision_share, 0)} %`), el('td', { class: 'num' }, meanCi(f.cell.stats.possible_collisions, 1)));
    } else {
      cells.push(el('td', { class: 'num' }, fmt(meanMin(f.run))), el('td', { class: `num${Number(f.run.possible_collisions) ? ' bad' : ''}` }, String(f.run.possible_collisions)));
    }
    cells.push(...(th ? [fmt(th[1]), fmt(th[2]), String(th[3])] : ['—', '—', '—']).map((v) => el('td', { class: 'num thesis' }, v)));
    cells.push(el('td', {}, openButton(t('xt.open'), t('xt.openRandom', { seed }), () => act.open('random', seed, n))));
    body.append(el('tr', { 'data-drones': String(n) }, ...cells));
  }
  const note = t('xt.note52', { each: seeded ? t('xt.eachSeed') : '' });
  return el('div', { class: 'xp-result' }, el('table', { class: 'xp-table' }, el('thead', {}, el('tr', {}, ...cols.map((c) => el('th', {}, c)))), body), el('p', { class: 'xp-below' }, note));
}

/** Any protocols (`--protocols`): one row per run or cell, with the field's measures, and no
 * thesis columns (the thesis flew FFP and D-FFP only). */
export function protocolTable(o: Output, cd: number, act: RowActions): HTMLElement {
  const fs = figures(o, cd);
  const seeded = isSeeded(o);
  const cols = [t('xt.scenario'), t('xt.protocol'), t('xt.overhead'), t('xt.minSep'), ...(seeded ? [t('xt.worst')] : []), 'LoS', t('xt.conflicts'), t('xt.routeEff'), ''];
  const body = el('tbody');
  for (const f of fs) {
    const r = f.run;
    const n = r.drones.length;
    const random = r.scenario.startsWith('random-');
    const seed = Number(r.seed);
    const field = (k: 'los_events' | 'conflicts' | 'route_efficiency', d: number) => (f.cell ? meanCi(f.cell.stats[k], d) : fmt(r[k] === null ? null : Number(r[k]), d));
    const cells: HTMLElement[] = [el('th', { scope: 'row' }, random ? t('xt.random', { n }) : r.scenario), el('td', {}, f.protocol), valueCell(f, 'overhead_s', false), valueCell(f, 'min_separation_m', true)];
    if (f.cell) cells.push(el('td', { class: 'num' }, fmt(f.cell.worst_min_separation_m)));
    cells.push(el('td', { class: 'num' }, field('los_events', f.cell ? 1 : 0)), el('td', { class: 'num' }, field('conflicts', f.cell ? 1 : 0)), el('td', { class: 'num' }, field('route_efficiency', 3)));
    cells.push(el('td', {}, openButton(t('xt.open'), t('xt.openRun', { seed }), () => (random ? act.open('random', seed, n) : act.open(r.scenario, seed)))));
    body.append(el('tr', { 'data-protocol': f.protocol }, ...cells));
  }
  const note = t('xt.noteField');
  return el('div', { class: 'xp-result' }, el('table', { class: 'xp-table' }, el('thead', {}, el('tr', {}, ...cols.map((c) => el('th', {}, c)))), body), el('p', { class: 'xp-below' }, note));
}

export interface SweepActions {
  apply: (row: SweepRow) => void;
  openMission: (row: SweepRow, mission: string, seed: number) => void;
}

type SortKey = 'rank' | 'fr_dist' | 'alpha' | 'dir_factor' | 'dir_ratio' | 'total' | 'min' | 'worst' | 'safe';

/** Rows shown at most (a big grid's table would make the page slow; the CSV has them all). */
export const MAX_TABLE_ROWS = 400;

/** The sweep's rows as a table sortable by any column (click a header; again to reverse). */
export class SweepTable {
  readonly root = el('div', { class: 'xp-result' });
  private key: SortKey = 'rank';
  private dir = 1;

  constructor(
    private readonly result: SweepResult,
    private readonly missions: string[],
    private readonly cd: number,
    private readonly act: SweepActions,
  ) {
    this.render();
  }

  private value(row: SweepRow, rank: number, key: SortKey): number {
    switch (key) {
      case 'rank': return rank;
      case 'total': return row.total_overhead_s ?? Number.POSITIVE_INFINITY;
      case 'min': return row.stats?.min_separation_m.mean ?? row.min_separation_m ?? Number.NEGATIVE_INFINITY;
      case 'worst': return row.min_separation_m ?? Number.NEGATIVE_INFINITY;
      case 'safe': return row.safe ? 0 : 1;
      default: return row.setting[key];
    }
  }

  sortBy(key: SortKey): void {
    this.dir = this.key === key ? -this.dir : 1;
    this.key = key;
    this.render();
  }

  private render(): void {
    const seeded = this.result.seeds !== undefined;
    const ns = this.result.seeds?.length ?? 1;
    const rows = this.result.ranked.map((row, k) => ({ row, rank: k + 1 }));
    rows.sort((a, b) => this.dir * (this.value(a.row, a.rank, this.key) - this.value(b.row, b.rank, this.key)) || a.rank - b.rank);
    const cols: [SortKey | null, string][] = [
      ['rank', t('xt.rank')], ['fr_dist', 'fr_dist'], ['alpha', 'alpha'], ['dir_factor', 'dir_factor'], ['dir_ratio', 'dir_ratio'],
      ['total', t(seeded ? 'xt.totalStCi' : 'xt.totalSt')],
      ...(seeded ? ([['min', t('xt.minSepCi')], ['worst', t('xt.worst')]] as [SortKey, string][]) : ([['worst', t('xt.minSep')]] as [SortKey, string][])),
      ['safe', t('xt.safe')],
      ...this.missions.map((m): [null, string] => [null, t('xt.missionSt', { m })]),
      [null, ''],
    ];
    const head = el('tr', {}, ...cols.map(([key, label]) => {
      const th = el('th', key ? { scope: 'col', 'aria-sort': key === this.key ? (this.dir > 0 ? 'ascending' : 'descending') : 'none' } : {}, ...withTerms(label));
      if (key) {
        th.classList.add('sortable');
        th.tabIndex = 0;
        th.title = t('xt.sortBy', { label });
        th.addEventListener('click', () => this.sortBy(key));
        th.addEventListener('keydown', (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); this.sortBy(key); } });
      }
      return th;
    }));
    const body = el('tbody');
    for (const { row, rank } of rows.slice(0, MAX_TABLE_ROWS)) {
      const s = row.setting;
      const tr = el('tr', { 'data-rank': String(rank), class: row.safe ? 'safe' : '' });
      tr.append(el('td', { class: 'num' }, String(rank)), ...[s.fr_dist, s.alpha, s.dir_factor, s.dir_ratio].map((v) => el('td', { class: 'num' }, shortest(v))));
      tr.append(el('td', { class: 'num' }, seeded ? meanCi(row.stats?.total_overhead_s) : fmt(row.total_overhead_s)));
      if (seeded) tr.append(el('td', { class: 'num' }, meanCi(row.stats?.min_separation_m)));
      const worst = el('td', { class: 'num' }, fmt(row.min_separation_m));
      if (row.min_separation_m !== null && row.min_separation_m < this.cd) worst.classList.add('bad');
      tr.append(worst, el('td', {}, t(row.safe ? 'xt.yes' : 'xt.no')));
      this.missions.forEach((m, i) => {
        const runs = row.runs.slice(i * ns, (i + 1) * ns);
        const mean = runs.every((r) => r.overhead_s !== null) ? runs.reduce((a, r) => a + r.overhead_s!, 0) / runs.length : null;
        const td = el('td', { class: 'num' });
        td.append(openButton(fmt(mean), `${t('xt.openMission', { m, seed: Number(runs[0]?.seed) })}${ns > 1 ? t('xt.meanSeeds', { n: ns }) : ''}`, () => this.act.openMission(row, m, Number(runs[0]?.seed ?? DEFAULT_SEED))));
        tr.append(td);
      });
      tr.append(el('td', {}, openButton(t('xt.apply'), t('xt.applyTitle'), () => this.act.apply(row))));
      body.append(tr);
    }
    const note = rows.length > MAX_TABLE_ROWS ? [el('p', { class: 'xp-below' }, t('xt.first', { max: MAX_TABLE_ROWS, n: rows.length }))] : [];
    this.root.replaceChildren(el('table', { class: 'xp-table xp-sweep' }, el('thead', {}, head), body), ...note);
  }
}
