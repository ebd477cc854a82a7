// An error as the one line the page shows, in the page's language. The core's messages are
// English (the command line's words). Every error of the core carries a `kind` (src/wasm.rs):
// for a checked number the stable code of its fixed wording (src/error.rs `Problem`), from which
// the page words it with the catalogue, the field's path and the numbers read off the message
// in the wording's order; null for any other, which stays the core's English and is marked as
// English where it is shown (`untranslated`).

import type { Problem } from '../generated/core';
import { type Key, lang, numText, t } from '../i18n';

/** The core's English messages the page shows as they are (for a `lang` mark where shown). */
export const untranslated = new Set<string>();

/** The numbers of each kind's wording, in order (src/error.rs: "must be between LO and HI (got V)"). */
const NUMBERS: Record<Problem, string[]> = {
  not_finite: ['got'],
  not_positive: ['got'],
  negative: ['got'],
  out_of_range: ['lo', 'hi', 'got'],
  not_above: ['bound', 'got'],
  no_such_parameter: [],
};

/** `message` in the page's words: the prefixes and the field's path kept (names), the problem
 * from the catalogue; null when the message is not the kind's wording. */
function worded(message: string, kind: Problem): string | null {
  const at = message.search(/: (?:must|no such) /);
  if (at < 0) return null;
  const head = message.slice(0, at);
  const cut = head.lastIndexOf(': ');
  const [context, field] = cut < 0 ? ['', head] : [head.slice(0, cut + 2), head.slice(cut + 2)];
  const rest = message.slice(at + 2);
  const vars: Record<string, string> = { field };
  if (kind === 'not_above') vars.other = rest.match(/above (\S+) =/)?.[1] ?? '';
  // The wording's own numbers ("greater than 0") come first; the kind's are its last ones.
  const names = NUMBERS[kind];
  const numbers = (rest.replace(/above \S+ =/, '').match(/-?(?:\d+(?:\.\d+)?(?:e[+-]?\d+)?|NaN|inf)/g) ?? []).slice(-names.length || Infinity);
  if (names.length > 0 && numbers.length !== names.length) return null;
  names.forEach((n, k) => {
    vars[n] = numText(numbers[k]!);
  });
  return `${context}${t(`coreErr.${kind}` as Key, vars)}`;
}

export function errorText(e: unknown): string {
  if (!(e instanceof Error)) return String(e);
  if (lang() === 'en' || !('kind' in e)) return e.message;
  const kind = (e as Error & { kind: Problem | null }).kind;
  const words = kind ? worded(e.message, kind) : null;
  if (words !== null) return words;
  untranslated.add(e.message);
  return e.message;
}
