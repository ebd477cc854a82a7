// Messages to the user: a one-line error under the header (bad input), and the crash screen for
// the one thing that should never happen, an error inside the core, with a way back.

import { errorText, untranslated } from '../model/errors';
import { byId, el } from './dom';

/** Shows a one-line message naming what was wrong (null hides it). A part of it that is the
 * core's English, untranslated, is marked `lang="en"` (a screen reader reads it as English). */
export function showError(msg: string | null): void {
  const box = byId('error');
  box.hidden = msg === null;
  const english = msg === null ? undefined : [...untranslated].find((u) => msg.endsWith(u));
  if (msg === null || english === undefined) box.textContent = msg ?? '';
  else box.replaceChildren(msg.slice(0, msg.length - english.length), el('span', { lang: 'en' }, english));
}

let crashed = false;

/** Stops the page on an internal error and offers a reset: after a trap inside the WASM its
 * memory may be half-updated, so the reset reloads the page at the same address. */
export function crash(e: unknown): void {
  if (crashed) return;
  crashed = true;
  // The stack, for a bug report (the screen shows the one-line message).
  console.error(e);
  const box = byId('crash');
  byId('crash-message').textContent = errorText(e);
  box.hidden = false;
  byId<HTMLButtonElement>('crash-reset').focus();
}

export function wireCrashScreen(): void {
  byId('crash-reset').addEventListener('click', () => location.reload());
}
