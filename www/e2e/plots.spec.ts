import { test, expect, type Page } from '@playwright/test';
import { open } from './helpers';

/** Whether the polar plot is orange (the D-FFP pattern's fill) at value r, angle a. */
async function orangeAt(page: Page, angle: number, r: number): Promise<boolean> {
  const p = await page.evaluate(([a, v]) => window.dffp.lab.polarToClient(a, v), [angle, r] as [number, number]);
  return page.evaluate(([x, y]) => {
    const c = document.getElementById('polar') as HTMLCanvasElement;
    const b = c.getBoundingClientRect();
    const s = c.width / b.width;
    const d = c.getContext('2d')!.getImageData(Math.round((x - b.left) * s), Math.round((y - b.top) * s), 1, 1).data;
    return d[0]! - d[2]! > 60;
  }, [p.x, p.y] as [number, number]);
}

test('the plots follow the sliders: the lobe widens with a smaller dir_factor, the half-width is marked', async ({ page }) => {
  await open(page, './');
  const deg20 = (20 * Math.PI) / 180;
  expect((await page.evaluate(() => window.dffp.lab.law())).halfWidth).toBeCloseTo(Math.PI / 12, 12);
  await expect(page.locator('#polar-caption')).toContainText('15.0°');
  // F(20°) is the 0.2 floor with dir_factor 6: no fill at 0.45; straight ahead it is 1.
  expect(await orangeAt(page, deg20, 0.45)).toBe(false);
  expect(await orangeAt(page, 0, 0.9)).toBe(true);
  await page.locator('#p-dffp-dir_factor').fill('3');
  await expect(page.locator('#polar-caption')).toContainText('30.0°');
  expect((await page.evaluate(() => window.dffp.lab.law())).halfWidth).toBeCloseTo(Math.PI / 6, 12);
  // F(20°) = cos(60°) = 0.5 now: filled at 0.45, not at 0.55.
  expect(await orangeAt(page, deg20, 0.45)).toBe(true);
  expect(await orangeAt(page, deg20, 0.55)).toBe(false);
  // The omni floor and the field's reach follow too.
  await page.locator('#p-dffp-dir_ratio').fill('0.35');
  await page.locator('#p-ffp-fr_dist').fill('60');
  const law = await page.evaluate(() => window.dffp.lab.law());
  expect(law.floor).toBe(0.35);
  expect(law.reach).toEqual([140.5, 100]);
  await expect(page.locator('#gamma-caption')).toContainText('FFP 60 m');
});

test('while inspecting, each obstacle is a dot on both plots at its θ, F and distance', async ({ page }) => {
  await open(page, './?scenario=HO');
  await page.getByRole('button', { name: 'Lobe catches' }).click();
  const [ins, law] = await page.evaluate(() => {
    const l = window.dffp.lab;
    const s = l.selected();
    return [l.inspect(s.pane, s.drone!)!, l.law()];
  });
  const o = ins.explanation.obstacles[0]!;
  expect(law.dots).toHaveLength(ins.explanation.obstacles.length);
  const d = law.dots[0]!;
  expect(d.value).toBe(o.f1);
  expect(d.gamma).toBe(o.gamma);
  expect(d.distance).toBe(o.distance);
  expect(Math.abs(d.angle)).toBe(o.theta_self);
  expect(d.otherValue).toBe(o.f2);
  // On the polar plot, a dot with a black outline where the obstacle sits.
  const p = await page.evaluate(([a, v]) => window.dffp.lab.polarToClient(a, v), [d.angle, d.value] as [number, number]);
  const px = await page.evaluate(([x, y]) => {
    const c = document.getElementById('polar') as HTMLCanvasElement;
    const b = c.getBoundingClientRect();
    const s = c.width / b.width;
    return Array.from(c.getContext('2d')!.getImageData(Math.round((x - b.left) * s), Math.round((y - b.top) * s), 1, 1).data.slice(0, 3));
  }, [p.x, p.y] as [number, number]);
  expect(px[0]! - px[2]!).toBeGreaterThan(150);
  // The FFP pane's step: the dot sits on FFP's circle, 1 in every direction.
  await page.locator('#inspector-body').getByRole('button', { name: 'FFP', exact: true }).click();
  const ffp = await page.evaluate(() => window.dffp.lab.law().dots);
  expect(ffp.length).toBeGreaterThan(0);
  for (const dot of ffp) expect(dot.value).toBe(1);
});

test('the separation chart shows its latest values in the legend, not blanks', async ({ page }) => {
  await open(page, './?scenario=CR90');
  await page.evaluate(() => window.dffp.lab.seek(500));
  await page.waitForTimeout(300);
  const legend = await page.evaluate(() => window.dffp.lab.chartLegend());
  expect(legend).toMatch(/t\s*(9\.9|10\.0) s/);
  expect(legend).toMatch(/FFP\s*\d+\.\d m/);
  expect(legend).toMatch(/D-FFP\s*\d+\.\d m/);
  expect(legend).toContain('collision10 m');
});
