// The figures under each pane (time, overhead against the no-avoidance baseline, minimum
// separation, possible collisions, status) and the line that compares the panes.

import { byId } from './dom';
import type { Lab } from './sim';
import { STATE, type RunReport } from './types';

const NAMES = { none: 'No avoidance', ffp: 'FFP', dffp: 'D-FFP' } as const;

function fmt(v: number | null | undefined, d = 2): string {
  return v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(d);
}

export function renderMetrics(lab: Lab, safety: number, stallS: number): void {
  const base = lab.baseline;
  lab.panes.forEach((p, k) => {
    const r = p.report!;
    const t = p.sim.time();
    const finished = r.completed;
    const timedOut = !finished && p.sim.done();
    const elapsed = finished ? r.mission_time_s : t;
    // Until the run ends, the overhead is at least the time past the baseline.
    const running = base !== null && t > base ? t - base : null;
    const over = finished ? fmt(r.overhead_s) : running !== null ? `≥ ${fmt(running)}` : '—';
    const min = r.min_separation_m;
    // Drones stalled now: no progress toward their waypoint for metrics.stall_s.
    let stalled = 0;
    for (let o = STATE.STALLED; o < p.state.length; o += STATE.STRIDE) if (p.state[o] === 1) stalled++;
    const box = document.getElementById(`metrics-${k}`);
    if (!box) return;
    box.innerHTML =
      `<span><b>Time</b><span data-m="time">${fmt(elapsed, 1)}</span> s</span>` +
      `<span><b>Overhead</b><span data-m="overhead">${over}</span> s</span>` +
      `<span><b>Min separation</b><span data-m="minsep" class="${min !== null && min < safety ? 'bad' : ''}">${fmt(min)}</span> m</span>` +
      `<span><b>Possible collisions</b><span data-m="collisions" class="${r.possible_collisions ? 'bad' : ''}">${r.possible_collisions}</span></span>` +
      `<span><b>Stalled</b><span data-m="stalled" class="${stalled ? 'bad' : ''}" title="drones with no progress toward their waypoint for ${fmt(stallS, 0)} s">${stalled}</span></span>` +
      `<span><b>Status</b><span data-m="status">${finished ? 'finished' : timedOut ? (r.ended === 'stalled' ? 'time limit — stalled' : 'time limit — not finished') : 'flying'}</span></span>`;
  });
  byId('compare').textContent = compareLine(lab.panes.map((p) => p.report!), lab.panes.map((p) => NAMES[p.protocol]), base);
}

function compareLine(reports: RunReport[], names: string[], base: number | null): string {
  const [a, b] = reports;
  let line = base !== null ? `Baseline with no avoidance: ${fmt(base)} s.` : 'Flying the no-avoidance baseline…';
  if (a && b && a.completed && b.completed && a.mission_time_s !== null && b.mission_time_s !== null && a.overhead_s !== null) {
    const saved = a.mission_time_s - b.mission_time_s;
    const pct = a.overhead_s > 0 ? (100 * saved) / a.overhead_s : 0;
    line =
      saved >= 0
        ? `${names[1]} saved ${saved.toFixed(2)} s, ${pct.toFixed(1)} % of ${names[0]}'s time overhead.`
        : `${names[1]} took ${(-saved).toFixed(2)} s longer than ${names[0]} here.`;
  }
  return line;
}
