// The page in English and in Spanish: the catalogues complete and alike, the language from the
// address, the browser and the switch, no English word left in the translated parts at
// ?lang=es, and the Spanish decimal comma in the metrics.
import { expect, type Page, test } from '@playwright/test';
import { en, type Msg } from '../src/i18n/en';
import { es, esCore } from '../src/i18n/es';
import { SCENARIOS, SLIDERS } from '../src/generated/core';
import { LESSON_TEXTS } from '../src/teaching/lesson-texts';
import { open } from './helpers';

/** The lessons' fixed English words (titles, choices, buttons). */
const englishLessonTexts = () => [
  ...Object.values(LESSON_TEXTS.en.ui).filter((v): v is string => typeof v === 'string'),
  ...Object.values(LESSON_TEXTS.en.texts).flatMap((l) => [l.title, l.tryThis, ...Object.values(l.choices ?? {})]),
];

const forms = (m: Msg) => (typeof m === 'string' ? [m] : Object.values(m).filter((x): x is string => typeof x === 'string'));
const holes = (m: Msg) => new Set(forms(m).flatMap((s) => [...s.matchAll(/\{(\w+)\}/g)].map((x) => x[1])));
const words = (s: string) => s.match(/[A-Za-z]{3,}/g) ?? [];

/** The parts of the page whose texts come from the catalogue. */
const TRANSLATED = ['#top', '#transport', '.pane-head', '.metrics', '#pane-hint', '#params-panel', '#side summary', '#compare'];

/** Words of the English catalogue that its Spanish twin does not use (product and protocol
 * names, symbols and the parameters' own names are in both), and common English words that a
 * text written outside the catalogue would carry. */
function englishOnly(): string[] {
  const esWords = new Set(Object.values(es).flatMap(forms).flatMap(words).map((w) => w.toLowerCase()));
  const common = ['the', 'and', 'with', 'from', 'for', 'drone', 'drones', 'pane', 'left', 'right', 'step', 'time', 'speed', 'show', 'open', 'all', 'now', 'max', 'min'];
  const all = new Set([...Object.values(en).flatMap(forms).flatMap(words), ...common].map((w) => w.toLowerCase()));
  return [...all].filter((w) => !esWords.has(w));
}

test('every key of the English catalogue is in the Spanish one, with the same placeholders and plural forms', () => {
  const missing = Object.keys(en).filter((k) => !(k in es));
  expect(missing).toEqual([]);
  const extra = Object.keys(es).filter((k) => !(k in en));
  expect(extra).toEqual([]);
  for (const [k, m] of Object.entries(en) as [keyof typeof en, Msg][]) {
    const other = es[k];
    expect([...holes(other)].sort(), `placeholders of ${k}`).toEqual([...holes(m)].sort());
    expect(typeof other, `plural or not: ${k}`).toBe(typeof m);
    if (typeof m !== 'string') expect(typeof other !== 'string' && other.other, `the "other" form of ${k}`).toBeTruthy();
    for (const s of forms(other)) expect(s.trim(), `an empty text: ${k}`).not.toBe('');
  }
});

test('the lessons in Spanish: the same lessons with the same choices, every text written', () => {
  const { en: a, es: b } = LESSON_TEXTS;
  expect(Object.keys(b.texts)).toEqual(Object.keys(a.texts));
  for (const [id, l] of Object.entries(a.texts)) {
    const o = b.texts[id]!;
    expect(Object.keys(o.choices ?? {}), `choices of ${id}`).toEqual(Object.keys(l.choices ?? {}));
    for (const x of [o.title, o.tryThis, ...Object.values(o.choices ?? {})]) expect(x.trim(), id).not.toBe('');
    expect(o.title, `${id} is translated`).not.toBe(l.title);
  }
  expect(Object.keys(b.ui)).toEqual(Object.keys(a.ui));
});

test("the core's texts the page shows (built-ins' descriptions, parameters' labels) are all in Spanish", () => {
  const keys = [...SCENARIOS.map((s) => `scenario.${s.name}`), ...SLIDERS.map((p) => `param.${p.path}`)];
  expect(keys.filter((k) => !esCore[k])).toEqual([]);
});

test('?lang=es: no English word left in the controls and metrics, a decimal comma in the metrics', async ({ page }) => {
  const problems = await open(page, '?lang=es&scenario=HO');
  await expect(page.locator('html')).toHaveAttribute('lang', 'es');
  await page.evaluate(() => window.dffp.lab.runToEnd());
  await expect(page.locator('#metrics-1 [data-m="minsep"]')).toHaveText(/^\d+,\d\d$/);
  await expect(page.locator('#metrics-1 [data-m="time"]')).toHaveText(/^\d+,\d$/);
  const english = englishOnly();
  const found = await page.evaluate(
    ({ selectors, english }) => {
      const bad = new Set(english);
      const hits: string[] = [];
      const check = (where: string, text: string) => {
        for (const w of text.match(/[A-Za-z]{3,}/g) ?? []) if (bad.has(w.toLowerCase())) hits.push(`${where}: "${w}" in "${text.trim().slice(0, 80)}"`);
      };
      // A part in another language on purpose (the switch's "English") says so with `lang`.
      const foreign = (e: Element | null) => !!e?.closest('[lang]:not(html)') && e?.closest('[lang]')?.getAttribute('lang') !== 'es';
      for (const sel of selectors) {
        for (const root of document.querySelectorAll(sel)) {
          const walk = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
          for (let n = walk.nextNode(); n; n = walk.nextNode()) {
            const e = n.parentElement;
            // A scenario's name (CROSS4, CONVERGE) is a name, not a word.
            if (e && !foreign(e) && e.closest('[hidden]') === null && !e.hasAttribute('data-scenario')) check(sel, n.textContent ?? '');
          }
          for (const e of [root, ...root.querySelectorAll('*')]) {
            if (foreign(e)) continue;
            for (const a of ['title', 'aria-label', 'placeholder', 'aria-valuetext']) {
              const v = e.getAttribute(a);
              if (v) check(`${sel} [${a}]`, v);
            }
          }
        }
      }
      return hits;
    },
    { selectors: TRANSLATED, english },
  );
  expect(found).toEqual([]);
  expect(problems).toEqual([]);
});

/** Short English words that no Spanish text of the page uses: a text written outside the
 * catalogue carries some of them. */
const ENGLISH_WORDS = ['the', 'and', 'with', 'from', 'for', 'which', 'this', 'that', 'its', 'drone', 'pane', 'step', 'time', 'speed', 'show', 'open', 'all', 'now', 'heading', 'floor', 'last', 'lobe', 'push', 'closest', 'pass', 'run', 'seeds', 'seed', 'workers', 'missions', 'settings', 'lesson', 'predict', 'watch', 'right', 'left', 'when', 'what', 'press', 'click', 'must', 'got', 'between', 'greater', 'finite', 'number', 'heard', 'position', 'distance', 'attraction', 'repulsion', 'command', 'obstacle', 'table', 'sweep', 'grid', 'cancel', 'protocols', 'presets', 'waypoint', 'route', 'undo', 'done', 'name', 'limit', 'escape', 'space', 'arrows', 'pan', 'help', 'close'];

/** Strings the check lets through: product, protocol and scenario names, units, symbols and the
 * parameters' own names (a parameter's field name is its path in either language). */
const ALLOWED = /^(?:D-FFP|SD-FFP|FFP|ORCA|ArduSim|D-FFP Lab|uav\d+|[A-Z]+\d*|dffp[\w\-./ ]*|[a-z_]+\.[a-z_.]+|fr_dist|t_dist|dir_factor|dir_ratio|max_speed|Esc|Tab|Shift|Page Up|Page Down|Ctrl\+Z|CSV|JSON|PNG|KML|N|DNF|Español|English)$/;

/** Every text of the page now (text nodes, title, aria-label, placeholder, alt, aria-valuetext)
 * that is an English catalogue value the Spanish one does not share, or carries an English-only
 * word. A part in another language on purpose says so with `lang` (the switch's "English", the
 * command line's own words), a scenario's name is a name, code is the command line's. */
async function englishLeft(page: Page, state: string, english: string[], values: string[]): Promise<string[]> {
  return page.evaluate(
    ({ state, english, values, allowed }) => {
      const bad = new Set(english);
      const same = new Set(values);
      const ok = new RegExp(allowed);
      const hits: string[] = [];
      const check = (where: string, raw: string) => {
        const text = raw.replace(/\s+/g, ' ').trim();
        if (text === '' || ok.test(text)) return;
        if (same.has(text)) {
          hits.push(`${state} ${where}: "${text.slice(0, 80)}" is an English catalogue text`);
          return;
        }
        // The command line's own words (`dffp run --csv`) stay English, and a parameter's or a
        // field's name is its path (metrics.collision_distance_m, depart_s).
        const words = text.replace(/\bdffp(?: [a-z]+)?|--[\w-]+|\b[a-z]\w*(?:[._]\w+)+/g, ' ');
        // Whole words in any alphabet ("allá" is not "all").
        for (const w of words.match(/\p{L}{3,}/gu) ?? []) {
          if (bad.has(w.toLowerCase()) && !ok.test(w)) {
            hits.push(`${state} ${where}: "${w}" in "${text.slice(0, 90)}"`);
            return;
          }
        }
      };
      const skip = (e: Element | null) =>
        !e ||
        !!e.closest('script, style, code, kbd, [data-scenario]') ||
        (!!e.closest('[lang]:not(html)') && e.closest('[lang]')?.getAttribute('lang') !== 'es');
      const where = (e: Element) => `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''}${e.className && typeof e.className === 'string' ? `.${e.className.split(' ')[0]}` : ''}`;
      const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
      for (let n = walk.nextNode(); n; n = walk.nextNode()) {
        const e = n.parentElement;
        if (!skip(e)) check(where(e!), n.textContent ?? '');
      }
      for (const e of document.querySelectorAll('*')) {
        if (skip(e) && !e.matches('[data-scenario]')) continue;
        for (const a of ['title', 'aria-label', 'placeholder', 'alt', 'aria-valuetext']) {
          const v = e.getAttribute(a);
          if (v) check(`${where(e)}[${a}]`, v);
        }
      }
      check('<title>', document.title);
      return hits;
    },
    { state, english, values, allowed: ALLOWED.source },
  );
}

test('?lang=es: no English text anywhere in the page, in each of its main states', async ({ page }) => {
  test.setTimeout(240_000);
  const english = [...new Set([...englishOnly(), ...ENGLISH_WORDS])];
  const esValues = new Set(Object.values(es).flatMap(forms));
  const values = [...Object.values(en).flatMap(forms), ...englishLessonTexts()].filter((s) => !/\{\w+\}/.test(s) && !esValues.has(s) && !ALLOWED.test(s));
  const found: string[] = [];
  const scan = async (state: string) => found.push(...(await englishLeft(page, state, english, values)));

  // The first visit: the simple view with the overlay and its legend.
  await open(page, '?lang=es&scenario=HO', true, true);
  await scan('first visit');
  await page.locator('#intro-close').click();
  await page.evaluate(() => window.dffp.lab.runToEnd());
  await scan('simple view, run ended');

  // Advanced, mid-run, with the inspector open on a drone and the help dialog.
  await open(page, '?lang=es&scenario=HO');
  await page.evaluate(() => window.dffp.lab.seek(Math.round(20 / 0.02)));
  const at = await page.evaluate(() => window.dffp.lab.screenPosition(1, 0));
  await page.mouse.click(at.x, at.y);
  await expect(page.locator('#inspector-body table').first()).toBeVisible();
  await scan('Advanced, inspector open');
  await page.locator('#help-open').click();
  await expect(page.locator('#help')).toBeVisible();
  await scan('help open');
  await page.keyboard.press('Escape');

  // The Experiments view with table 5.1 run (15 missions).
  await page.locator('#btn-experiments').click();
  await page.locator('#xp-run').click();
  await expect(page.locator('tr[data-scenario="TO"]')).toBeVisible({ timeout: 90_000 });
  await scan('Experiments, table 5.1');
  await page.locator('#xp-tabs, .xp-tabs').locator('[data-tab=sweep]').click();
  await scan('Experiments, sweep tab');
  await page.locator('#btn-experiments').click();
  await page.locator('#btn-edit').click();
  await scan('scenario editor');

  // A lesson asking, then explaining.
  await open(page, '?lang=es&lesson=head', false, true);
  await expect.poll(() => page.evaluate(async () => (await window.dffp.lesson())?.phase), { timeout: 30_000 }).toBe('question');
  await scan('lesson question');
  await page.locator('#lesson button[data-choice=right]').click();
  await page.locator('#lesson .lesson-skip').click();
  await expect.poll(() => page.evaluate(async () => (await window.dffp.lesson())?.phase), { timeout: 90_000 }).toBe('explained');
  await scan('lesson explained');

  // An error the core found, shown in the page.
  await open(page, '?lang=es&dffp.fr_dist=-5');
  // The core's check, worded from its detail: the field's path, the bound and the value.
  await expect(page.locator('#error')).toHaveText(`${es['err.share']}`.replace('{e}', 'dffp.fr_dist: debe ser mayor que 0 (se recibió -5)'));
  await scan('an error shown');
  // A range's bounds and the value in the language's decimal sign, the field still its path.
  await page.evaluate(() => {
    const p = window.dffp.lab.params();
    p.dffp.dir_ratio = 1.5;
    window.dffp.lab.setParams(p);
  });
  await expect(page.locator('#error')).toHaveText('params: dffp.dir_ratio: debe estar entre 0 y 1 (se recibió 1,5)');
  expect(found).toEqual([]);
});

test('the language follows the browser, and the switch reloads the same run in the other one', async ({ browser }) => {
  const ctx = await browser.newContext({ locale: 'es-ES' });
  const page = await ctx.newPage();
  await open(page, '?scenario=HO');
  await expect(page.locator('#play')).toHaveText(es.play as string);
  await expect(page.locator('#lang')).toHaveValue('es');
  await page.evaluate(() => window.dffp.lab.seek(100));
  await page.locator('#lang').selectOption('en');
  await page.waitForURL(/lang=en/);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.locator('#play')).toHaveText(en.play);
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  // The same scenario and time, from the share link.
  await expect(page.locator('#guide-title')).toContainText('HO');
  await expect.poll(() => page.evaluate(() => window.dffp.lab.time())).toBeCloseTo(2, 5);
  // The choice is kept: without ?lang= the page stays English in this Spanish browser.
  await page.goto('?scenario=HO');
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.locator('#play')).toHaveText(en.play);
  await ctx.close();
});
