// Nothing overlapping, nothing cut off: the words the renderers placed (drone labels, the
// limits' tags, the time, the selection's box, the vectors' letters) cover neither each other
// nor a drone in CR90, HO, 3D and RING8 at their key moments; no banner on opening the editor
// (the banner is for the lab's own errors); the panes, metrics and closest-pair chart inside
// the viewport at 1366x768 and 1920x1080 (projector on).
import { expect, test, type Page } from '@playwright/test';
import { type Box, hit, open } from './helpers';

/** Pairs of boxes that intersect, where one is a placed label or both are words. */
async function collisions(page: Page): Promise<string[]> {
  const out: string[] = [];
  for (const k of [0, 1]) {
    for (const where of ['plan', 'side'] as const) {
      const boxes = (await page.evaluate(([k, w]) => window.dffp.lab.labelBoxes(k, w), [k, where] as const)) as Box[];
      for (let i = 0; i < boxes.length; i++) {
        for (let j = i + 1; j < boxes.length; j++) {
          const a = boxes[i]!, b = boxes[j]!;
          const words = a.kind !== 'drone' && b.kind !== 'drone';
          const label = a.kind === 'label' || b.kind === 'label';
          if ((words || label) && hit(a, b)) out.push(`pane ${k} ${where}: ${JSON.stringify(a)} × ${JSON.stringify(b)}`);
        }
      }
    }
  }
  return out;
}

for (const name of ['CR90', 'HO', '3D', 'RING8']) {
  test(`${name}: no label covers another word or a drone at its key moments`, async ({ page }) => {
    await open(page, `?scenario=${name}`);
    const ids = await page.locator('#moments button').evaluateAll((bs) => bs.map((b) => (b as HTMLElement).dataset.moment!));
    expect(ids.length).toBeGreaterThan(0);
    for (const m of ids) {
      await page.evaluate((m) => window.dffp.lab.jump(m), m);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const labels = await page.evaluate(() => window.dffp.lab.labelBoxes(1, 'plan').filter((b) => b.kind === 'label').length);
      expect(labels, `${m}: labels drawn`).toBeGreaterThan(0);
      expect(await collisions(page), m).toEqual([]);
    }
  });
}

test('opening the scenario editor shows no banner', async ({ page }) => {
  const problems = await open(page, './');
  await page.locator('#btn-edit').click();
  await page.waitForTimeout(500);
  await expect(page.locator('#error')).toBeHidden();
  await page.locator('#btn-edit').click();
  await page.waitForTimeout(300);
  await expect(page.locator('#error')).toBeHidden();
  // A window error event without an Error object (what Chromium sends for a ResizeObserver
  // loop) is the browser's, not the lab's: no banner.
  await page.evaluate(() => window.dispatchEvent(new ErrorEvent('error', { message: 'ResizeObserver loop completed with undelivered notifications.' })));
  await expect(page.locator('#error')).toBeHidden();
  expect(problems).toEqual([]);
});

async function inside(page: Page, sel: string): Promise<void> {
  const vp = page.viewportSize()!;
  const r = await page.locator(sel).first().boundingBox();
  expect(r, sel).not.toBeNull();
  expect(r!.y, `${sel} top`).toBeGreaterThanOrEqual(0);
  expect(r!.x, `${sel} left`).toBeGreaterThanOrEqual(0);
  expect(r!.y + r!.height, `${sel} bottom`).toBeLessThanOrEqual(vp.height + 1);
  expect(r!.x + r!.width, `${sel} right`).toBeLessThanOrEqual(vp.width + 1);
}

for (const [w, h, projector] of [[1366, 768, false], [1920, 1080, true]] as const) {
  test(`at ${w}x${h}${projector ? ' (projector)' : ''} the panes, the metrics and the closest-pair chart are in the viewport`, async ({ page }) => {
    await page.setViewportSize({ width: w, height: h });
    await open(page, '?scenario=CR90');
    if (projector) {
      await page.locator('#projector').click();
      await page.mouse.move(w / 2, h / 2);
      await page.waitForTimeout(400);
    }
    for (const sel of ['.pane[data-pane="0"] .plan', '.pane[data-pane="1"] .plan', '#metrics-0', '#metrics-1', '#chart']) await inside(page, sel);
    // The page itself does not scroll: the sidebar scrolls on its own, the toolbar stays.
    expect(await page.evaluate(() => document.scrollingElement!.scrollHeight <= window.innerHeight + 1)).toBe(true);
  });
}

test("a key moment frames what matters in each pane: 3D's closest D-FFP pair is in view in FFP's pane too", async ({ page }) => {
  await open(page, '?scenario=3D');
  for (const m of ['closest-0', 'closest-1']) {
    await page.evaluate((m) => window.dffp.lab.jump(m), m);
    const moments = await page.evaluate(() => window.dffp.lab.keyMoments());
    const pair = moments.closest.find((c) => `closest-${c.pane}` === m)!.pair;
    for (const k of [0, 1]) {
      const box = (await page.locator(`.pane[data-pane="${k}"] canvas.plan-canvas`).boundingBox())!;
      for (const i of pair) {
        const p = await page.evaluate(([k, i]) => window.dffp.lab.screenPosition(k, i), [k, i] as const);
        expect(p.x, `${m}: pane ${k}, drone ${i}`).toBeGreaterThan(box.x + 10);
        expect(p.x).toBeLessThan(box.x + box.width - 10);
        expect(p.y).toBeGreaterThan(box.y + 10);
        expect(p.y).toBeLessThan(box.y + box.height - 10);
      }
    }
  }
});
