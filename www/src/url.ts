// The page's address: `?scenario=HO`, `?scenario=random&drones=25&seed=3`, `&speed=8`,
// `&protocols=dffp,sdffp` (left, right), `&fuzz`.
// Bad values show a message naming the parameter, and the page loads CR90.

import { MAX_PAGE_DRONES, type App } from './app';
import { SPEEDS, type Clock } from './clock';
import { errorText, showError } from './errors';
import { PROTOCOLS } from './protocols';
import type { ProtocolName } from './types';

function protocols(q: URLSearchParams): ProtocolName[] | undefined {
  const raw = q.get('protocols');
  if (raw === null) return undefined;
  const list = raw.split(',').map((s) => s.trim().toLowerCase());
  if (list.length !== 2 || !list.every((p) => (PROTOCOLS as readonly string[]).includes(p))) {
    throw new Error(`URL parameter protocols: must be two of ${PROTOCOLS.join(', ')}, comma-separated (got "${raw}")`);
  }
  return list as ProtocolName[];
}

function whole(q: URLSearchParams, key: string, lo: number, hi: number): number | undefined {
  const raw = q.get(key);
  if (raw === null) return undefined;
  const v = Number(raw);
  if (raw.trim() === '' || !Number.isInteger(v) || v < lo || v > hi) {
    throw new Error(`URL parameter ${key}: must be a whole number from ${lo} to ${hi} (got "${raw}")`);
  }
  return v;
}

/** Loads what the address asks for. */
export function applyUrl(app: App, clock: Clock, search: string): void {
  const q = new URLSearchParams(search);
  const name = q.get('scenario') ?? 'CR90';
  try {
    const drones = whole(q, 'drones', 1, MAX_PAGE_DRONES);
    const seed = whole(q, 'seed', 0, Number.MAX_SAFE_INTEGER);
    const ps = protocols(q);
    if (ps) app.protocols = ps;
    const speed = q.get('speed');
    if (speed !== null) {
      const v = Number(speed);
      if (!(SPEEDS as readonly number[]).includes(v)) {
        throw new Error(`URL parameter speed: must be one of ${SPEEDS.join(', ')} (got "${speed}")`);
      }
      clock.setSpeed(v);
    }
    const failed = app.loadNamed(name, drones, seed);
    if (failed !== null) {
      app.loadNamed('CR90');
      showError(`URL parameter scenario: ${failed}`);
    }
  } catch (e) {
    app.loadNamed('CR90');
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
