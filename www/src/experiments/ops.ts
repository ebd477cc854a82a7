// The experiments' work, run inside a worker (worker.ts lists these in its OPS). Each is made of
// the core's one-run call (runRecords: `dffp run --json`'s object and its runs CSV records) and
// its row figures, so every number comes from the core; the page only groups and orders.

import * as core from '../../pkg/dffp.js';
import type { Baseline, RunReport, Setting, SweepRow } from '../types';
import { flatNumbers, rowFromFlat } from './flat';

const utf8 = new TextDecoder();

/** What `dffp.run` takes. */
export interface RunRequest {
  scenario: unknown;
  protocol?: string;
  params?: unknown;
  seed?: number;
  drones?: number;
}

/** One run and its runs CSV records. */
export interface Flown {
  result: RunReport;
  csv: string;
}

/** Flies a request. `baseline`: the no-avoidance run's time and conflicts when already known;
 * undefined flies it too, as `dffp run` does. */
export function fly(request: RunRequest, baseline?: Baseline): Flown {
  // The CSV crosses as UTF-8 bytes (a plain array of them, from the JSON-compatible serialiser).
  const r = core.runRecords(request, baseline) as { result: RunReport; csv: number[] };
  return { result: r.result, csv: utf8.decode(Uint8Array.from(r.csv)) };
}

/** The request's no-avoidance run: its mission time, s (null if even that does not complete),
 * and its conflicts (for the domino effect), as `sim::baseline` gives them. The run is flown
 * once: its own baseline is not needed for these two figures. */
export function baseline(request: RunRequest): Baseline {
  const r = fly({ ...request, protocol: 'none' }, { time_s: null, conflicts: 0 }).result;
  return { time_s: r.mission_time_s, conflicts: r.conflicts };
}

/** A table's unit: the baseline, then each protocol against it (table 5.1's none, FFP, D-FFP). */
export function unit(a: { request: RunRequest; protocols: string[] }): Flown[] {
  const b = baseline(a.request);
  return a.protocols.map((p) => fly({ ...a.request, protocol: p }, b));
}

/** `params` with a sweep setting's four D-FFP values. */
export function applySetting(params: unknown, s: Setting): unknown {
  const p = structuredClone(params) as { dffp: Record<string, number> };
  p.dffp = { ...p.dffp, fr_dist: s.fr_dist, alpha: s.alpha, dir_factor: s.dir_factor, dir_ratio: s.dir_ratio };
  return p;
}

export interface ChunkArgs {
  settings: Setting[];
  missions: string[];
  params: unknown;
  seeds: number[];
  /** `[mission][seed]` no-avoidance runs' time and conflicts. */
  baselines: Baseline[][];
  seeded: boolean;
  collisionDistance: number;
}

/** Sweep rows: each setting flown on every mission with every seed (missions in order, the
 * seeds within each, as `dffp sweep`), with its runs CSV records. */
export function sweepChunk(a: ChunkArgs): { rows: SweepRow[]; csv: string[] } {
  const rows: SweepRow[] = [];
  const csv: string[] = [];
  for (const setting of a.settings) {
    const params = applySetting(a.params, setting);
    const runs: RunReport[] = [];
    let text = '';
    a.missions.forEach((m, i) => {
      a.seeds.forEach((seed, k) => {
        const f = fly({ scenario: m, protocol: 'dffp', params, seed }, a.baselines[i]?.[k] ?? { time_s: null, conflicts: 0 });
        runs.push(f.result);
        text += f.csv;
      });
    });
    const flat = core.rowFigures(flatNumbers(runs), a.seeds.length, a.collisionDistance, a.seeded);
    rows.push(rowFromFlat(setting, flat, runs));
    csv.push(text);
  }
  return { rows, csv };
}

/** One pane's trajectory CSV (header included). */
export function trajectory(a: { request: RunRequest; every: number }): string {
  return utf8.decode(core.trajectoryCsv(a.request, a.every));
}
