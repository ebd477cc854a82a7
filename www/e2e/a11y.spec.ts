import { test, expect, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { open } from './helpers';

/** axe-core's serious and critical violations on the page as it is now. */
async function serious(page: Page): Promise<string[]> {
  const r = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice']).analyze();
  return r.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.impact}: ${v.id} (${v.help}) at ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
}

test('axe-core: no serious or critical violation, with the inspector, the help, the overlay and projector mode', async ({ page }) => {
  test.setTimeout(120_000);
  await open(page, './?scenario=HO', true);
  // The first-visit overlay is up.
  await expect(page.getByRole('dialog', { name: 'What the lab draws' })).toBeVisible();
  expect(await serious(page)).toEqual([]);
  await page.getByRole('button', { name: 'Got it' }).click();
  // A drone inspected, at a moment with an obstacle in its lobe.
  await page.getByRole('button', { name: 'Lobe catches' }).click();
  await expect(page.locator('#inspector-body')).toContainText('What it heard');
  expect(await serious(page)).toEqual([]);
  // The help dialog.
  await page.getByRole('button', { name: /^Help/ }).click();
  await expect(page.getByRole('dialog', { name: 'How to read the lab' })).toBeVisible();
  expect(await serious(page)).toEqual([]);
  await page.keyboard.press('Escape');
  // Projector mode, and a random mission of many drones (the pane canvas takes the focus then).
  await page.getByRole('button', { name: 'Projector' }).click();
  await page.evaluate(() => window.dffp.lab.load('random', { drones: 30, seed: 2 }));
  expect(await serious(page)).toEqual([]);
});

test('the first-visit overlay names what is drawn, is dismissed for good, and its legend is in the help', async ({ page, context }) => {
  await open(page, './', true);
  const intro = page.getByRole('dialog', { name: 'What the lab draws' });
  await expect(intro).toBeVisible();
  for (const thing of ['full repulsion', 'where the field ends', 'iso-lines', '10 m collision distance', 'attraction', 'trail']) {
    await expect(intro).toContainText(thing);
  }
  // The controls stay usable under it (it is not modal): Play works.
  await page.getByRole('button', { name: 'Play' }).click();
  await expect(page.locator('#play')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('Escape');
  await expect(intro).toBeHidden();
  // Remembered: a new visit in the same browser does not show it again.
  const again = await context.newPage();
  await again.goto('./');
  await again.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(again.getByRole('dialog', { name: 'What the lab draws' })).toBeHidden();
  // The "?" button opens the help, which holds the same legend.
  await again.getByRole('button', { name: /^Help/ }).click();
  const help = again.getByRole('dialog', { name: 'How to read the lab' });
  await expect(help).toContainText('iso-lines of γ(d)·F(θ)');
  await expect(help.locator('canvas.specimen')).toBeVisible();
});

test('prefers-reduced-motion, visible focus', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await open(page, './');
  // Nothing moves by itself: the clock starts paused, and no transition runs.
  expect(await page.evaluate(() => window.dffp.lab.time())).toBe(0);
  const duration = await page.locator('#play').evaluate((e) => getComputedStyle(e).transitionDuration);
  expect(duration).toBe('0s');
  // The keyboard focus is drawn.
  await page.locator('#play').focus();
  await page.keyboard.press('Tab');
  const outline = await page.evaluate(() => getComputedStyle(document.activeElement!).outlineStyle);
  expect(outline).toBe('solid');
});

test('at 1400 x 1050 everything but the lower sidebar is above the fold; a landscape tablet keeps the panes side by side', async ({ page }) => {
  await page.setViewportSize({ width: 1400, height: 1050 });
  await open(page, './?scenario=CR90');
  for (const sel of ['#metrics-0', '#metrics-1', '.pane[data-pane="1"] canvas.side-canvas', '#guide', '#moments']) {
    const b = (await page.locator(sel).boundingBox())!;
    expect(b.y + b.height, sel).toBeLessThanOrEqual(1050);
  }
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.waitForTimeout(200);
  const [a, b] = [(await page.locator('.pane[data-pane="0"]').boundingBox())!, (await page.locator('.pane[data-pane="1"]').boundingBox())!];
  expect(b.x).toBeGreaterThan(a.x + a.width - 1);
  expect(Math.abs(a.y - b.y)).toBeLessThan(1);
});

test('projector mode: controls out of the way until wanted, Escape leaves', async ({ page }) => {
  await open(page, './?scenario=HO');
  await page.getByRole('button', { name: 'Projector' }).click();
  await expect(page.locator('body')).toHaveClass(/projector/);
  // The clock is tucked under the bottom edge, all but a strip of it...
  const top = () => page.locator('#transport').evaluate((e) => e.getBoundingClientRect().top);
  expect(await top()).toBeGreaterThan(1000 - 20);
  // ... and comes out for the keyboard's focus (or the pointer).
  await page.locator('#play').focus();
  await expect.poll(top).toBeLessThan(1000 - 30);
  await page.locator('#play').blur();
  await page.keyboard.press('Escape');
  await expect(page.locator('body')).not.toHaveClass(/projector/);
});
