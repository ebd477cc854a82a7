// The page's address: `?scenario=HO`, `?scenario=random&drones=25&seed=3`, `&speed=8`,
// `&protocols=dffp,sdffp` (left, right), `&fuzz`.
// Bad values show a message naming the parameter, and the page loads CR90.

import { t } from '../i18n';
import { SPEEDS, type Clock } from '../model/clock';
import { errorText } from '../model/errors';
import type { LabModel } from '../model/lab';
import { PROTOCOLS, type Protocol } from '../types';
import { showError } from '../view/errors';

/** What opens a lesson (teaching/lessons.ts), so the address can link one. */
export interface LessonOpener {
  open(id: string): Promise<unknown>;
}

function protocols(q: URLSearchParams): Protocol[] | undefined {
  const raw = q.get('protocols');
  if (raw === null) return undefined;
  const list = raw.split(',').map((s) => s.trim().toLowerCase());
  if (list.length !== 2 || !list.every((p) => (PROTOCOLS as readonly string[]).includes(p))) {
    throw new Error(t('err.urlProtocols', { list: PROTOCOLS.join(', '), got: raw }));
  }
  return list as Protocol[];
}

function whole(q: URLSearchParams, key: string, lo: number, hi: number): number | undefined {
  const raw = q.get(key);
  if (raw === null) return undefined;
  const v = Number(raw);
  if (raw.trim() === '' || !Number.isInteger(v) || v < lo || v > hi) {
    throw new Error(t('err.urlWhole', { key, lo, hi: String(hi), got: raw }));
  }
  return v;
}

/** Loads what the address asks for. */
export function applyUrl(model: LabModel, clock: Clock, search: string, lessons?: LessonOpener): void {
  const q = new URLSearchParams(search);
  const lesson = q.get('lesson');
  if (lesson !== null && lessons) {
    lessons.open(lesson).catch((e) => {
      model.loadNamed('CR90');
      showError(errorText(e));
    });
    return;
  }
  const name = q.get('scenario') ?? 'CR90';
  try {
    // Past the page's cap (MAX_PAGE_DRONES) a crowd is still flown, at the lowest detail and
    // with a warning (view/panes.ts); the core refuses past its own limit, naming it.
    const drones = whole(q, 'drones', 1, Number.MAX_SAFE_INTEGER);
    const seed = whole(q, 'seed', 0, Number.MAX_SAFE_INTEGER);
    const ps = protocols(q);
    if (ps) model.setProtocols(ps);
    const speed = q.get('speed');
    if (speed !== null) {
      const v = Number(speed);
      if (!(SPEEDS as readonly number[]).includes(v)) {
        throw new Error(t('err.urlSpeed', { list: SPEEDS.join(', '), got: speed }));
      }
      clock.setSpeed(v);
    }
    const failed = model.loadNamed(name, drones, seed);
    if (failed !== null) {
      model.loadNamed('CR90');
      showError(t('err.url', { key: 'scenario', e: failed }));
    }
  } catch (e) {
    model.loadNamed('CR90');
    showError(errorText(e));
  }
}

/** The fuzz seed the address asks for (`?fuzz` alone is seed 1), or null. */
export function fuzzSeed(search: string): number | null {
  const q = new URLSearchParams(search);
  if (!q.has('fuzz')) return null;
  const raw = q.get('fuzz') ?? '';
  const v = Number(raw);
  return raw === '' || !Number.isInteger(v) ? 1 : v;
}
