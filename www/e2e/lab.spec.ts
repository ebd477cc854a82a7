import { test, expect, type Page } from '@playwright/test';
import type { RunReport } from '../src/types';
import { resolve } from 'node:path';
import { cli, open, planCanvas, root } from './helpers';

test('loads with no console error or warning, and draws', async ({ page }) => {
  const problems = await open(page, './');
  await page.waitForTimeout(1000);
  expect(problems).toEqual([]);
  expect(await page.evaluate(() => window.dffp.lab.frames())).toBeGreaterThan(5);
  await expect(page.locator('#error')).toBeHidden();
});

for (const name of ['CR90', 'SD45', 'OD45', 'HO', 'TO']) {
  test(`${name} runs to the end and matches the CLI`, async ({ page }) => {
    await open(page, `./?scenario=${name}`);
    await page.getByRole('button', { name: 'Run to end' }).click();
    for (const [k, p] of ['ffp', 'dffp'].entries()) {
      const m = page.locator(`#metrics-${k}`);
      await expect(m.locator('[data-m=status]')).toHaveText('finished', { timeout: 30_000 });
      const want = cli(['run', '--scenario', name, '--protocol', p, '--json']) as RunReport;
      await expect(m.locator('[data-m=overhead]')).toHaveText(want.overhead_s!.toFixed(2));
      await expect(m.locator('[data-m=minsep]')).toHaveText(want.min_separation_m!.toFixed(2));
      await expect(m.locator('[data-m=collisions]')).toHaveText(String(want.possible_collisions));
    }
    await expect(page.locator('#compare')).toContainText('D-FFP');
  });
}

test('window.dffp.run gives the CLI object to the last digit', async ({ page }) => {
  await open(page, './');
  for (const [scenario, protocol] of [['OD45', 'ffp'], ['HO', 'dffp'], ['3D', 'dffp']]) {
    const got = await page.evaluate(([s, p]) => window.dffp.run({ scenario: s, protocol: p }), [scenario, protocol]);
    expect(got).toEqual(cli(['run', '--scenario', scenario!, '--protocol', protocol!, '--json']));
  }
  const rnd = await page.evaluate(() => window.dffp.run({ scenario: 'random', drones: 12, seed: 3, protocol: 'dffp' }));
  expect(rnd).toEqual(cli(['run', '--scenario', 'random', '--drones', '12', '--seed', '3', '--json']));
  const err = await page.evaluate(async () => { try { await window.dffp.run({ scenario: 'NOPE' }); return ''; } catch (e) { return (e as Error).message; } });
  expect(err).toContain('unknown scenario "NOPE"');
});

test('dragging a drone moves it in both panes, and the other drone reacts', async ({ page }) => {
  await open(page, './?scenario=CR90');
  const L = await page.evaluate(() => window.dffp.lab.layout());
  // Put uav2 30 m straight ahead of uav1 in the D-FFP pane: inside its lobe.
  const s0 = await page.evaluate(() => window.dffp.lab.state());
  const [x1, y1] = [s0[1]![0]!, s0[1]![1]!];
  const from = await page.evaluate(() => window.dffp.lab.screenPosition(1, 1));
  const to = await page.evaluate(([x, y]) => window.dffp.lab.worldToClient(1, x, y - 30), [x1, y1] as [number, number]);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move((from.x + to.x) / 2, (from.y + to.y) / 2, { steps: 4 });
  await page.mouse.move(to.x, to.y, { steps: 4 });
  const held = await page.evaluate(() => window.dffp.lab.state());
  for (const pane of [0, 1]) {
    expect(held[pane]![L.STRIDE + L.HELD]).toBe(1);
    expect(Math.abs(held[pane]![L.STRIDE + L.X + 1]! - (y1 - 30))).toBeLessThan(2);
    expect(held[pane]![L.STRIDE + L.X]).toBeCloseTo(held[1]![L.STRIDE + L.X]!, 6);
  }
  // Still held, two control periods later: uav1 is pushed back harder than its 10 m/s pull.
  await page.evaluate(() => { const l = window.dffp.lab; l.step(); l.step(); });
  const after = await page.evaluate(() => window.dffp.lab.state());
  const rep = Math.hypot(after[1]![L.REPULSION]!, after[1]![L.REPULSION + 1]!);
  expect(rep).toBeGreaterThan(15);
  await page.mouse.up();
  const released = await page.evaluate(() => window.dffp.lab.state());
  expect(released[0]![L.STRIDE + L.HELD]).toBe(0);
});

async function orangeAt(page: Page, wx: number, wy: number): Promise<boolean> {
  return page.evaluate(([x, y, sel]) => {
    const lab = window.dffp.lab;
    const p = lab.worldToClient(1, x, y);
    const c = document.querySelector(sel) as HTMLCanvasElement;
    const r = c.getBoundingClientRect();
    const k = c.width / r.width;
    const d = c.getContext('2d')!.getImageData(Math.round((p.x - r.left) * k), Math.round((p.y - r.top) * k), 1, 1).data;
    return d[0]! - d[2]! > 40;
  }, [wx, wy, planCanvas(1)] as [number, number, string]);
}

test('the lobe turns with the heading (pixels)', async ({ page }) => {
  await open(page, './');
  const scenario = { name: 'turn', drones: [{ id: 'solo', route: [[0, 0, 40], [0, 60, 40], [400, 60, 40]] }] };
  await page.evaluate((s) => window.dffp.lab.load(s), scenario);
  const L = await page.evaluate(() => window.dffp.lab.layout());
  const where = async () => (await page.evaluate(() => window.dffp.lab.state()))[1] as number[];
  let s = await where();
  expect(s[L.HEADING]).toBeCloseTo(0, 6);
  await page.waitForTimeout(100);
  expect(await orangeAt(page, s[L.X]!, s[L.X + 1]! + 80)).toBe(true);
  expect(await orangeAt(page, s[L.X]! + 80, s[L.X + 1]!)).toBe(false);
  // Fly until it has turned east, toward its second waypoint.
  for (let k = 0; k < 200; k++) {
    await page.evaluate(() => window.dffp.lab.step());
    s = await where();
    if (Math.abs(s[L.HEADING]! - Math.PI / 2) < 0.02 && s[L.X + 1]! > 50) break;
  }
  expect(Math.abs(s[L.HEADING]! - Math.PI / 2)).toBeLessThan(0.02);
  await page.waitForTimeout(100);
  expect(await orangeAt(page, s[L.X]! + 80, s[L.X + 1]!)).toBe(true);
  expect(await orangeAt(page, s[L.X]!, s[L.X + 1]! + 80)).toBe(false);
});

test('bad URL input shows a message and still loads', async ({ page }) => {
  await open(page, './?scenario=XX9');
  await expect(page.locator('#error')).toContainText('unknown scenario "XX9"');
  await page.goto('./?scenario=random&drones=abc');
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.locator('#error')).toContainText('URL parameter drones');
  expect(await page.evaluate(() => window.dffp.lab.frames())).toBeGreaterThan(0);
});

test('the single file opens from file:// and draws', async ({ page }) => {
  const problems = await open(page, `file://${resolve(root, 'www/dist/dffp-lab.html')}`);
  await page.waitForTimeout(500);
  const inked = await page.evaluate((sel) => {
    const c = document.querySelector(sel) as HTMLCanvasElement;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i]! - d[i + 2]! > 40) n++;
    return n;
  }, planCanvas(1));
  expect(inked).toBeGreaterThan(100); // the lobe and the red drone are drawn
  expect(problems).toEqual([]);
});
