// The scenario editor's presets: conflicts the thesis did not fly, to start from. Plain
// scenario objects (the core checks them like any file): a ring of N drones swapping places,
// a 4-way crossing, and a stream of N drones overtaking a slow one.

import { num, t } from '../i18n';
import type { DroneSpec, Scenario } from '../types';

/** Flight altitude, m: the thesis's missions. */
const ALT = 40;
/** Most drones a preset makes. */
export const MAX_PRESET_DRONES = 200;

const drone = (id: string, route: [number, number, number][], avoids = true): DroneSpec => ({ id, route, avoids, depart_s: 0, land: true });

const scenario = (name: string, description: string, drones: DroneSpec[]): Scenario => ({ format: 'dffp-scenario/1', name, description, drones, time_limit_s: 600 });

const round3 = (v: number) => Math.round(v * 1000) / 1000 + 0;

function count(n: number, lo: number, what: string): number {
  if (!Number.isInteger(n) || n < lo || n > MAX_PRESET_DRONES) throw new Error(t('ed.count', { what, lo, hi: MAX_PRESET_DRONES, got: String(n) }));
  return n;
}

/** N drones on a circle (200 m, or wider so that neighbours start 40 m apart), each flying to
 * the point opposite: every track crosses the centre at once. */
export function ring(n: number): Scenario {
  count(n, 2, 'ring');
  const r = Math.max(200, (40 * n) / (2 * Math.PI));
  const drones = Array.from({ length: n }, (_, k) => {
    const a = (2 * Math.PI * k) / n;
    const x = round3(r * Math.sin(a)), y = round3(r * Math.cos(a));
    return drone(`r${k + 1}`, [[x, y, ALT], [round3(-x), round3(-y), ALT]]);
  });
  return scenario('ring', t('ed.desc.ring', { n, r: num(r, 0) }), drones);
}

/** Four drones from north, east, south and west to the opposite side, 200 m out. */
export function crossing(): Scenario {
  const d = 200;
  const legs: [string, number, number][] = [['north', 0, d], ['east', d, 0], ['south', 0, -d], ['west', -d, 0]];
  return scenario('crossing', t('ed.desc.crossing'), legs.map(([id, x, y]) => drone(id, [[x, y, ALT], [-x + 0, -y + 0, ALT]])));
}

/** A slow drone that does not avoid, and a stream of N drones 80 m apart catching it on its
 * track. Its waypoints are 40 m apart, inside the 50 m attraction slow-down distance, so it
 * flies at half the speed cap the whole way. */
export function overtake(n: number): Scenario {
  count(n, 1, 'overtake');
  const end = 800;
  const slow: [number, number, number][] = [];
  for (let y = 0; y < end; y += 40) slow.push([0, y, ALT]);
  slow.push([0, end, ALT]);
  const stream = Array.from({ length: n }, (_, k) => drone(`s${k + 1}`, [[0, -200 - 80 * k, ALT], [0, end + 100, ALT]]));
  return scenario('overtake', t('ed.desc.overtake', { n }), [drone('slow', slow, false), ...stream]);
}
