import { test, expect, type Page } from '@playwright/test';
import { open, sideCanvas } from './helpers';

/** The colour of the side view of pane k at a client point. */
function pixelAt(page: Page, k: number, x: number, y: number): Promise<number[]> {
  return page.evaluate(
    ([sel, cx, cy]) => {
      const c = document.querySelector(sel) as HTMLCanvasElement;
      const r = c.getBoundingClientRect();
      const s = c.width / r.width;
      return Array.from(c.getContext('2d')!.getImageData(Math.round((cx - r.left) * s), Math.round((cy - r.top) * s), 1, 1).data.slice(0, 3));
    },
    [sideCanvas(k), x, y] as [string, number, number],
  );
}

test('3D: the side view draws the D-FFP drone at its altitude inside its virtual floor and ceiling', async ({ page }) => {
  await open(page, './?scenario=3D');
  // 59.9 s, the closest approach: uav1 climbs over down2, which has come down to 13 m.
  await page.getByRole('button', { name: 'Closest: D-FFP' }).click();
  const L = await page.evaluate(() => window.dffp.lab.layout());
  const st = (await page.evaluate(() => window.dffp.lab.state()))[1]!;
  const z = (i: number) => st[i * L.STRIDE + L.X + 2]!;
  expect(st[L.FLOOR]).toBe(20);
  expect(st[L.CEILING]).toBe(40);
  expect(z(0)).toBeGreaterThan(30);
  expect(z(2)).toBeLessThan(15);
  const uav1 = await page.evaluate(() => window.dffp.lab.sideScreenPosition(1, 0));
  const down2 = await page.evaluate(() => window.dffp.lab.sideScreenPosition(1, 2));
  // Altitude is up the screen, in proportion.
  expect(down2.y).toBeGreaterThan(uav1.y);
  const perMetre = (down2.y - uav1.y) / (z(0) - z(2));
  expect(perMetre).toBeGreaterThan(0.5);
  // The ceiling and the floor: Okabe-Ito vermillion lines (213, 94, 0), 25 px behind it along the track (the label is ahead).
  for (const limit of [40, 20]) {
    const y = uav1.y + (z(0) - limit) * perMetre;
    let found = false;
    for (const dy of [-1, 0, 1]) {
      const [r, g, b] = await pixelAt(page, 1, uav1.x - 25, y + dy);
      if (r! > 180 && g! < 140 && b! < 80) found = true;
    }
    expect(found, `the ${limit} m limit is drawn`).toBe(true);
  }
  // uav1 itself: its blue icon where the side view says it is.
  const [r, , b] = await pixelAt(page, 1, uav1.x, uav1.y);
  expect(b! - r!).toBeGreaterThan(80);
  // The FFP pane draws no limits: FFP never pushes vertically.
  const ffp = await page.evaluate(() => window.dffp.lab.sideScreenPosition(0, 0));
  const [fr, fg, fb] = await pixelAt(page, 0, ffp.x - 25, ffp.y + (z(0) - 40) * perMetre);
  expect(fr! > 180 && fg! < 140 && fb! < 80).toBe(false);
});

test('a drag in the side view lifts a drone, in both panes, and lets it go', async ({ page }) => {
  await open(page, './?scenario=CR90');
  await page.evaluate(() => window.dffp.lab.seek(200));
  const L = await page.evaluate(() => window.dffp.lab.layout());
  const z0 = (await page.evaluate(() => window.dffp.lab.state()))[1]![L.X + 2]!;
  const from = await page.evaluate(() => window.dffp.lab.sideScreenPosition(1, 0));
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x, from.y - 20, { steps: 4 });
  await page.mouse.move(from.x, from.y - 40, { steps: 4 });
  const held = await page.evaluate(() => window.dffp.lab.state());
  const to = await page.evaluate(() => window.dffp.lab.sideScreenPosition(1, 0));
  for (const pane of [0, 1]) {
    expect(held[pane]![L.HELD]).toBe(1);
    expect(held[pane]![L.X + 2]).toBeGreaterThan(z0 + 10);
    expect(held[pane]![L.X + 2]).toBeCloseTo(held[1]![L.X + 2]!, 9);
  }
  // Lifted straight up: the side view shows it where the pointer is.
  expect(Math.abs(to.y - (from.y - 40))).toBeLessThan(2);
  expect(Math.abs(to.x - from.x)).toBeLessThan(2);
  await page.mouse.up();
  const after = await page.evaluate(() => window.dffp.lab.state());
  expect(after[0]![L.HELD]).toBe(0);
  expect(after[1]![L.HELD]).toBe(0);
});
