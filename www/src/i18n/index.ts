// The page's words in the reader's language: a message catalogue per language (en.ts, es.ts,
// keyed alike: tsc fails when the Spanish one lacks a key, and an e2e test when a message's
// placeholders or plural forms differ), `t(key, vars)` with `{name}` placeholders and plural
// forms picked by `Intl.PluralRules`, and numbers with the language's decimal sign.
//
// Hand-written rather than a library: what the page needs is a lookup, placeholders and two
// plural categories. The smallest maintained-looking library, rosetta (298 bytes), gives the
// lookup and placeholders but no plurals; the ICU MessageFormat ones (intl-messageformat,
// @lingui/core, i18next) cost several to tens of KB gzipped, against a single offline file
// within about 1 KB of its 250 KB budget. The browser's `Intl` does the language rules.
//
// The language is fixed when the page loads (`?lang=`, then the choice remembered by the
// switch, then the browser's languages), so every module, including one that builds a text at
// import, reads the same one; the switch reloads the page. No DOM here: the model and the
// workers may call `t` too.

import { en, enCore, type Key, type Msg } from './en';
import { es, esCore } from './es';

export type { Key };
export type Lang = 'en' | 'es';
/** The languages the page speaks, each with its own name for itself (for the switch). */
export const LANGS: Record<Lang, string> = { en: 'English', es: 'Español' };
const CATALOGUES: Record<Lang, Record<Key, Msg>> = { en, es };
/** localStorage key of the language picked with the switch. */
export const LANG_KEY = 'dffp-lang';

const isLang = (s: string | null | undefined): s is Lang => s === 'en' || s === 'es';

/** `?lang=`, then the stored choice, then the first of the browser's languages the page speaks. */
function detect(): Lang {
  const g = globalThis as { location?: { search: string }; navigator?: { languages?: readonly string[] }; localStorage?: { getItem(key: string): string | null } };
  const asked = new URLSearchParams(g.location?.search ?? '').get('lang');
  if (isLang(asked)) return asked;
  try {
    const kept = g.localStorage?.getItem(LANG_KEY);
    if (isLang(kept)) return kept;
  } catch {
    /* storage off (some file:// pages): the browser's languages decide */
  }
  for (const l of g.navigator?.languages ?? []) {
    const base = l.slice(0, 2).toLowerCase();
    if (isLang(base)) return base;
  }
  return 'en';
}

const current: Lang = detect();
const plurals = new Intl.PluralRules(current);
const integers = new Intl.NumberFormat(current, { maximumFractionDigits: 0, useGrouping: false });
// The language's decimal sign, from Intl ("," in Spanish).
const decimalSign = new Intl.NumberFormat(current).formatToParts(0.5).find((p) => p.type === 'decimal')?.value ?? '.';

/** The page's language. */
export function lang(): Lang {
  return current;
}

/** The message `key` with `{name}` replaced by `vars.name`; a plural message picks its form by
 * `vars.n` (`one`, `other`, and whatever else the language's rules name, `other` when absent).
 * A number in `vars` is written with `num` when whole, else as the caller formatted it. */
export function t(key: Key, vars: Record<string, string | number> = {}): string {
  const m = CATALOGUES[current][key] ?? en[key];
  let s: string;
  if (m === undefined) return key;
  if (typeof m === 'string') s = m;
  else {
    const n = Number(vars.n ?? 0);
    s = m[plurals.select(n) as keyof typeof m] ?? m.other;
  }
  return s.replace(/\{(\w+)\}/g, (all, name: string) => {
    const v = vars[name];
    return v === undefined ? all : typeof v === 'number' ? (Number.isInteger(v) ? integers.format(v) : num(v, 2)) : v;
  });
}

const CORE: Record<Lang, Record<string, string>> = { en: enCore, es: esCore };

/** A text the core owns in English (`scenario.NAME`'s description, `param.PATH`'s label) in the
 * page's language: the catalogue's words where it has them, else the core's `english`. The
 * English catalogue holds only rewordings, so the core's words are not carried twice. */
export function coreText(key: string, english: string): string {
  return CORE[current][key] ?? english;
}

/** `v` to `decimals` places with the language's decimal sign, or a dash where there is no
 * number (null, undefined, NaN, infinite). The digits are `toFixed`'s, the exact binary value
 * rounded, as the command line prints them (Rust's `{:.2}`); Intl.NumberFormat would round the
 * shortest decimal instead (1.005 to 1.01 where the command line says 1.00), so only its decimal
 * sign is taken. */
export function num(v: number | null | undefined, decimals: number): string {
  if (typeof v !== 'number' || !Number.isFinite(v)) return '—';
  const s = (Object.is(v, -0) ? 0 : v).toFixed(decimals);
  return decimalSign === '.' ? s : s.replace('.', decimalSign);
}

/** A number as the core wrote it in a message ("-5", "1.5", "NaN"), with the page's decimal sign. */
export function numText(s: string): string {
  return decimalSign !== '.' && /^-?\d+\.\d+(e-?\d+)?$/.test(s) ? s.replace('.', decimalSign) : s;
}
