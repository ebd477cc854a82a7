// Share links: the scenario (a built-in name, a random mission's count, or the whole edited
// scenario compressed), the parameters that differ from the defaults (by dotted path), the
// seed, the speed and the current time, in the address. Opening one reproduces the run: the
// same scenario, parameters and seed give the same reports, to the last digit. A drag by hand
// is not in the link (nor in any export): the link says what to fly, not what a hand did.
//
//   ?scenario=HO&seed=7&speed=8&t=12.40&dffp.alpha=20
//   ?sc=<base64url of the deflate-raw compressed dffp-scenario/1 JSON>&seed=5&speed=4&t=0.00
//
// Compression is the browser's own CompressionStream('deflate-raw') (no library: it is in every
// browser the lab supports, and the single file stays offline); base64url keeps the link free of
// characters that need escaping. A bad or tampered link shows a message naming the parameter
// and loads the default, CR90.

import { t } from '../i18n';
import { SPEEDS, type Clock } from '../model/clock';
import { core } from '../core';
import { errorText } from '../model/errors';
import { showError } from '../view/errors';
import type { LabModel } from '../model/lab';
import { getParam, withParam } from '../model/params';
import { DEFAULT_PARAMS, DEFAULT_SEED, MAX_PAGE_DRONES, PARAM_PATHS, SCENARIOS, type Params, type Scenario } from '../types';

/** The keys a share link may hold besides the parameters' dotted paths. */
// `lang` is the page's language (i18n/), not part of the run.
// `ardusim=1`: the ArduSim-like model on (a switch, not a number like the other parameters).
const KEYS = ['scenario', 'drones', 'seed', 'speed', 't', 'sc', 'lang', 'ardusim'];
/** The longest scenario a link may expand to (a decompression bomb stops here), bytes. */
const MAX_SCENARIO_BYTES = 20_000_000;
/** The longest time a link may ask for, s (a day, the longest time limit). */
const MAX_T_S = 86_400;

/** Whether the address is a share link (it has a time, a compressed scenario or a parameter);
 * plain `?scenario=HO&seed=3` addresses stay with io/url.ts. */
export function isShareLink(search: string): boolean {
  const q = new URLSearchParams(search);
  return q.has('t') || q.has('sc') || q.has('ardusim') || PARAM_PATHS.some((p) => q.has(p));
}

export function toBase64Url(bytes: Uint8Array): string {
  let bin = '';
  for (let k = 0; k < bytes.length; k += 0x8000) bin += String.fromCharCode(...bytes.subarray(k, k + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

export function fromBase64Url(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new Error('not base64url');
  const bin = atob(text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4));
  return Uint8Array.from(bin, (c) => c.charCodeAt(0));
}

/** Reads a stream whole, stopping past `max` bytes. */
async function readAll(stream: ReadableStream<Uint8Array>, max: number): Promise<Uint8Array> {
  const reader = stream.getReader();
  const parts: Uint8Array[] = [];
  let n = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    n += value.length;
    if (n > max) {
      await reader.cancel();
      throw new Error(`expands past ${max} bytes`);
    }
    parts.push(value);
  }
  const out = new Uint8Array(n);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

export async function deflate(text: string): Promise<string> {
  const s = new Blob([text]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  return toBase64Url(await readAll(s, Number.POSITIVE_INFINITY));
}

export async function inflate(b64: string): Promise<string> {
  const bytes = fromBase64Url(b64);
  const s = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('deflate-raw'));
  return new TextDecoder('utf-8', { fatal: true }).decode(await readAll(s, MAX_SCENARIO_BYTES));
}

const same = (a: unknown, b: unknown) => JSON.stringify(a) === JSON.stringify(b);

/** The link to this run: built-in or random by name, anything else compressed whole. Everything
 * is read before the compression's await: by then another scenario may have been loaded. */
export async function shareUrl(model: LabModel, clock: Clock): Promise<string> {
  const lab = model.lab;
  const s = lab.scenario;
  const q = new URLSearchParams();
  const [seed, time, speed, params] = [lab.seed, lab.time, clock.speed, model.params];
  const random = /^random-(\d+)$/.exec(s.name);
  const builtin = SCENARIOS.some((b) => b.name === s.name) && same(s, core.getScenario(s.name, null, null));
  if (builtin) q.set('scenario', s.name);
  else if (random && same(s, core.getScenario('random', Number(random[1]), seed))) {
    q.set('scenario', 'random');
    q.set('drones', random[1]!);
  } else q.set('sc', await deflate(JSON.stringify(s)));
  q.set('seed', String(seed));
  q.set('speed', String(speed));
  q.set('t', time.toFixed(2));
  for (const p of PARAM_PATHS) {
    const v = getParam(params, p);
    if (v !== getParam(DEFAULT_PARAMS, p)) q.set(p, String(v));
  }
  if (params.ardusim.enabled) q.set('ardusim', '1');
  const base = location.href.split(/[?#]/)[0];
  return `${base}?${q.toString()}`;
}

/** What a link asks for, checked. */
interface Link {
  params: Params;
  seed: number;
  speed: number | null;
  t: number;
  scenario: { name: string; drones?: number } | { inline: Scenario };
}

function whole(q: URLSearchParams, key: string, lo: number, hi: number): number | undefined {
  const raw = q.get(key);
  if (raw === null) return undefined;
  const v = Number(raw);
  if (raw.trim() === '' || !Number.isInteger(v) || v < lo || v > hi) throw new Error(t('err.whole', { key, lo, hi: String(hi), got: raw }));
  return v;
}

async function readLink(search: string): Promise<Link> {
  const q = new URLSearchParams(search);
  for (const k of q.keys()) {
    if (!KEYS.includes(k) && !PARAM_PATHS.includes(k)) throw new Error(t('err.unknownParam', { k }));
  }
  let params = structuredClone(DEFAULT_PARAMS);
  for (const p of PARAM_PATHS) {
    const raw = q.get(p);
    if (raw === null) continue;
    const v = Number(raw);
    if (raw.trim() === '' || !Number.isFinite(v)) throw new Error(t('err.number', { p, got: raw }));
    params = withParam(params, p, v);
  }
  const ardusim = q.get('ardusim');
  if (ardusim !== null) {
    if (ardusim !== '0' && ardusim !== '1') throw new Error(t('err.ardusim', { got: ardusim }));
    params.ardusim.enabled = ardusim === '1';
  }
  try {
    params = core.checkParams(params) as Params;
  } catch (e) {
    throw new Error(errorText(e).replace(/^params: /, ''));
  }
  const seed = whole(q, 'seed', 0, Number.MAX_SAFE_INTEGER) ?? DEFAULT_SEED;
  const speedRaw = q.get('speed');
  let speed: number | null = null;
  if (speedRaw !== null) {
    speed = Number(speedRaw);
    if (!(SPEEDS as readonly number[]).includes(speed)) throw new Error(t('err.speed', { list: SPEEDS.join(', '), got: speedRaw }));
  }
  const tRaw = q.get('t') ?? '0';
  const time = Number(tRaw);
  if (tRaw.trim() === '' || !Number.isFinite(time) || time < 0 || time > MAX_T_S) throw new Error(t('err.t', { max: MAX_T_S, got: tRaw }));
  const sc = q.get('sc');
  let scenario: Link['scenario'];
  if (sc !== null) {
    if (q.has('scenario') || q.has('drones')) throw new Error(t('err.scBoth'));
    let text: string;
    try {
      text = await inflate(sc);
    } catch (e) {
      throw new Error(t('err.scCompressed', { e: errorText(e) }));
    }
    let obj: unknown;
    try {
      obj = JSON.parse(text);
    } catch {
      throw new Error(t('err.scJson'));
    }
    try {
      scenario = { inline: core.checkScenario(obj) as Scenario };
    } catch (e) {
      throw new Error(`sc: ${errorText(e)}`);
    }
  } else {
    const drones = whole(q, 'drones', 1, MAX_PAGE_DRONES);
    scenario = { name: q.get('scenario') ?? 'CR90', ...(drones === undefined ? {} : { drones }) };
  }
  return { params, seed, speed, t: time, scenario };
}

/** Steps the lab to `t` s in chunks (the page keeps drawing), then pauses there. */
async function seek(model: LabModel, clock: Clock, t: number): Promise<void> {
  clock.setRunning(false);
  const gen = model.generation;
  let left = Math.round(t / model.lab.dt);
  while (left > 0 && gen === model.generation && !model.lab.done) {
    const n = Math.min(400, left);
    model.step(n);
    left -= n;
    await new Promise((r) => setTimeout(r, 0));
  }
}

/** Opens a share link: on any problem, a message naming it, and the default scenario. */
export async function applyLink(model: LabModel, clock: Clock, search: string): Promise<void> {
  let link: Link;
  try {
    link = await readLink(search);
  } catch (e) {
    model.loadNamed('CR90');
    showError(t('err.share', { e: errorText(e) }));
    return;
  }
  // The default first, so that the parameters go in before the linked scenario is built.
  model.loadNamed('CR90');
  model.applyParams(link.params);
  if (link.speed !== null) clock.setSpeed(link.speed);
  model.setSeed(link.seed);
  const failed = 'inline' in link.scenario ? model.load(link.scenario.inline) : model.loadNamed(link.scenario.name, link.scenario.drones, link.seed);
  if (failed !== null) {
    model.applyParams(structuredClone(DEFAULT_PARAMS));
    model.setSeed(DEFAULT_SEED);
    model.loadNamed('CR90');
    showError(t('err.shareScenario', { e: failed }));
    return;
  }
  await seek(model, clock, link.t);
}

/** Copies the link to the clipboard, and shows it under the header either way (selected, to
 * copy by hand where the browser refuses the clipboard, e.g. a page opened from file://). */
export async function copyLink(model: LabModel, clock: Clock, button: HTMLButtonElement): Promise<void> {
  const url = await shareUrl(model, clock);
  let box = document.getElementById('share-box') as HTMLInputElement | null;
  if (!box) {
    box = document.createElement('input');
    box.id = 'share-box';
    box.readOnly = true;
    box.setAttribute('aria-label', t('data.share.box'));
    button.after(box);
  }
  box.value = url;
  box.hidden = false;
  let copied = false;
  try {
    await navigator.clipboard.writeText(url);
    copied = true;
  } catch {
    box.select();
  }
  button.textContent = t(copied ? 'data.copied' : 'data.copyBy');
  setTimeout(() => {
    button.textContent = t('data.share');
  }, 2500);
}
