// The sweep as a heatmap over two chosen parameters: each cell is one setting, the others
// either fixed at chosen values or the best setting for that pair (by least overhead, safe
// first, as the ranking; or by the largest worst-case separation). Coloured by total overhead,
// mean minimum separation or worst-case separation; cells whose setting keeps every run at or
// above the collision distance are outlined. A click applies the cell's setting.

import { t } from '../i18n';
import { el } from '../view/dom';
import { GRID_AXES as AXES, type GridAxis as AxisName, type SweepResult, type SweepRow } from '../types';
import { fmt, shortest } from './tables';

type Metric = 'total' | 'min' | 'worst';
type RankBy = 'overhead' | 'worst';

const METRICS: Record<Metric, { label: string; better: 'low' | 'high'; unit: string }> = {
  total: { label: t('hm.total'), better: 'low', unit: 's' },
  min: { label: t('hm.min'), better: 'high', unit: 'm' },
  worst: { label: t('hm.worst'), better: 'high', unit: 'm' },
};

/** Viridis, dark (worse) to light (better): readable in grey and by most colour-blind eyes. */
const VIRIDIS = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]] as const;

function colour(v: number): string {
  const x = Math.max(0, Math.min(1, v)) * (VIRIDIS.length - 1);
  const k = Math.min(VIRIDIS.length - 2, Math.floor(x));
  const a = VIRIDIS[k]!, b = VIRIDIS[k + 1]!, f = x - k;
  const c = a.map((v, i) => Math.round(v + (b[i]! - v) * f));
  return `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
}

function metricOf(row: SweepRow, m: Metric): number | null {
  if (m === 'total') return row.total_overhead_s;
  if (m === 'min') return row.stats?.min_separation_m.mean ?? row.min_separation_m;
  return row.min_separation_m;
}

function select<T extends string>(label: string, options: [T, string][], value: T, onChange: (v: T) => void): HTMLLabelElement {
  const s = el('select');
  for (const [v, text] of options) s.append(el('option', { value: v }, text));
  s.value = value;
  s.addEventListener('change', () => onChange(s.value as T));
  return el('label', {}, `${label} `, s);
}

export class Heatmap {
  readonly root = el('div', { class: 'xp-heatmap' });
  private x: AxisName = 'fr_dist';
  private y: AxisName = 'alpha';
  private metric: Metric = 'total';
  private rankBy: RankBy = 'overhead';
  private mode: 'best' | 'fixed' = 'best';
  private fixed: Partial<Record<AxisName, number>> = {};
  private readonly values: Record<AxisName, number[]>;

  constructor(
    private readonly result: SweepResult,
    private readonly apply: (row: SweepRow) => void,
  ) {
    const vals = (a: AxisName) => [...new Set(result.ranked.map((r) => r.setting[a]))].sort((p, q) => p - q);
    this.values = Object.fromEntries(AXES.map((a) => [a, vals(a)])) as Record<AxisName, number[]>;
    // Start on the two axes that vary most.
    const varying = [...AXES].sort((a, b) => this.values[b].length - this.values[a].length);
    this.x = varying[0]!;
    this.y = varying[1]!;
    if (result.seeds) this.rankBy = 'overhead';
    this.render();
  }

  /** The best setting of a cell, or null when no setting has these values. */
  private pick(xv: number, yv: number): SweepRow | null {
    let best: SweepRow | null = null;
    for (const row of this.result.ranked) {
      const s = row.setting;
      if (s[this.x] !== xv || s[this.y] !== yv) continue;
      if (this.mode === 'fixed' && AXES.some((a) => a !== this.x && a !== this.y && this.fixed[a] !== undefined && s[a] !== this.fixed[a])) continue;
      if (!best) best = row;
      else if (this.rankBy === 'worst' && (row.min_separation_m ?? -Infinity) > (best.min_separation_m ?? -Infinity)) best = row;
      if (this.rankBy === 'overhead') break; // the ranking already puts the best first
    }
    return best;
  }

  private controls(): HTMLElement {
    const axes = AXES.map((a): [AxisName, string] => [a, a]);
    const others = AXES.filter((a) => a !== this.x && a !== this.y);
    const box = el(
      'div',
      { class: 'xp-heat-controls' },
      select('x', axes, this.x, (v) => { if (v === this.y) this.y = this.x; this.x = v; this.render(); }),
      select('y', axes, this.y, (v) => { if (v === this.x) this.x = this.y; this.y = v; this.render(); }),
      select(t('hm.colour'), (Object.keys(METRICS) as Metric[]).map((m): [Metric, string] => [m, METRICS[m].label]), this.metric, (v) => { this.metric = v; this.render(); }),
      select(t('hm.others'), [['best', t('hm.bestOf')], ['fixed', t('hm.fixedAt')]], this.mode, (v) => { this.mode = v; this.render(); }),
    );
    if (this.mode === 'fixed') {
      for (const a of others) {
        const vs = this.values[a];
        if (this.fixed[a] === undefined || !vs.includes(this.fixed[a]!)) this.fixed[a] = vs[0];
        box.append(select(a, vs.map((v): [string, string] => [String(v), shortest(v)]), String(this.fixed[a]), (v) => { this.fixed[a] = Number(v); this.render(); }));
      }
    } else {
      box.append(select(t('hm.bestBy'), [['overhead', t('hm.byOverhead')], ['worst', t('hm.byWorst')]], this.rankBy, (v) => { this.rankBy = v; this.render(); }));
    }
    return box;
  }

  render(): void {
    const xs = this.values[this.x], ys = this.values[this.y];
    const picks = ys.map((yv) => xs.map((xv) => this.pick(xv, yv)));
    const m = METRICS[this.metric];
    const nums = picks.flat().map((r) => (r ? metricOf(r, this.metric) : null)).filter((v): v is number => v !== null);
    const lo = Math.min(...nums), hi = Math.max(...nums);
    const table = el('table', { class: 'xp-heat', 'aria-label': t('hm.over', { m: m.label, x: this.x, y: this.y }) });
    table.append(el('tr', {}, el('th', { class: 'corner' }, `${this.y} \\ ${this.x}`), ...xs.map((v) => el('th', { scope: 'col' }, shortest(v)))));
    ys.forEach((yv, j) => {
      const tr = el('tr', {}, el('th', { scope: 'row' }, shortest(yv)));
      xs.forEach((xv, i) => {
        const row = picks[j]![i]!;
        const v = row ? metricOf(row, this.metric) : null;
        const td = el('td');
        if (row) {
          const at = v === null || hi === lo ? 0.5 : (v - lo) / (hi - lo);
          const good = m.better === 'low' ? 1 - at : at;
          // How many of the cell's settings (every value of the other two) are safe: what tells
          // the cells apart when the best of each is safe.
          const all = this.result.ranked.filter((r) => r.setting[this.x] === xv && r.setting[this.y] === yv);
          const safe = all.filter((r) => r.safe).length;
          const b = el('button', { type: 'button', class: `xp-cell${row.safe ? ' feasible' : ''}`, 'data-x': String(xv), 'data-y': String(yv) }, v === null ? 'DNF' : fmt(v, 1), el('small', { class: 'xp-safe' }, t('hm.safeN', { k: safe, n: all.length })));
          b.style.background = v === null ? '#777' : colour(good);
          b.style.color = good > 0.6 ? '#111' : '#fff';
          const s = row.setting;
          b.title = t('hm.cell', {
            setting: AXES.map((a) => `${a} ${shortest(s[a])}`).join(', '),
            t: fmt(row.total_overhead_s),
            w: fmt(row.min_separation_m),
            safe: t(row.safe ? 'hm.isSafe' : 'hm.notSafe'),
            k: safe,
            n: all.length,
            x: this.x,
            y: this.y,
          });
          b.addEventListener('click', () => this.apply(row));
          td.append(b);
        }
        tr.append(td);
      });
      table.append(tr);
    });
    const legend = el(
      'p',
      { class: 'xp-below' },
      t('hm.legend', {
        m: m.label,
        unit: m.unit,
        seeds: this.result.seeds ? t('hm.everySeed') : '',
        mode: this.mode === 'best' ? t('hm.best', { by: t(this.rankBy === 'overhead' ? 'hm.byOverhead' : 'hm.byWorst') }) : t('hm.fixed'),
      }),
    );
    // The colour scale with its end values and unit, worse (dark) to better (light).
    const [worse, better] = m.better === 'low' ? [hi, lo] : [lo, hi];
    const bar = el(
      'div',
      { class: 'xp-colourbar', role: 'img', 'aria-label': t('hm.bar', { m: m.label, worse: fmt(worse, 1), better: fmt(better, 1), unit: m.unit }) },
      el('span', {}, `${fmt(worse, 1)} ${m.unit}`),
      el('span', { class: 'xp-ramp', style: `background: linear-gradient(to right, ${VIRIDIS.map((c) => `rgb(${c.join(', ')})`).join(', ')})` }),
      el('span', {}, `${fmt(better, 1)} ${m.unit} (${m.label})`),
    );
    this.root.replaceChildren(this.controls(), table, bar, legend);
  }
}
