import { test, expect } from '@playwright/test';
import { resolve } from 'node:path';
import type { RunReport } from '../src/types';
import { cli, cliStep, open, root, sideCanvas } from './helpers';

// The single offline file, from file://, with everything this page teaches with.
test('the single file: inspector, key moments, side view, plots, help, scrubbing, keyboard', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = await open(page, `file://${resolve(root, 'www/dist/dffp-lab.html')}?scenario=3D`);
  // A key moment, and the inspector there: the command line's own breakdown.
  await page.getByRole('button', { name: 'Closest: D-FFP' }).click();
  const tick = await page.evaluate(() => window.dffp.lab.tick());
  const ins = (await page.evaluate(() => window.dffp.lab.inspect(1, 0)))!;
  expect(ins).toEqual(cli(['inspect', '--scenario', '3D', '--time', String(tick * 0.02), '--drone', '0', '--json']));
  expect(cliStep([ins.input])[0]).toEqual(ins.output);
  await expect(page.locator('#inspector-body')).toContainText('virtual floor / ceiling');
  // The side view draws: its ceiling and floor band in vermillion somewhere.
  const inked = await page.evaluate((sel) => {
    const c = document.querySelector(sel) as HTMLCanvasElement;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i]! > 180 && d[i + 1]! < 130 && d[i + 2]! < 60) n++;
    return n;
  }, sideCanvas(1));
  expect(inked).toBeGreaterThan(100);
  // The plots and the result line (flown in a worker started from a data: URL).
  expect((await page.evaluate(() => window.dffp.lab.law())).dots.length).toBeGreaterThan(0);
  const want = cli(['run', '--scenario', '3D', '--protocol', 'dffp', '--json']) as RunReport;
  await expect(page.locator('#result-line')).toContainText(`D-FFP +${want.overhead_s!.toFixed(1)} s`, { timeout: 30_000 });
  // Step back, the help, a keyboard drag.
  await page.getByRole('button', { name: 'Step back' }).click();
  expect(await page.evaluate(() => window.dffp.lab.tick())).toBe(tick - 10);
  await page.keyboard.press('?');
  await expect(page.getByRole('dialog', { name: 'How to read the lab' })).toBeVisible();
  await page.keyboard.press('Escape');
  // The dialog's close event (a task after Escape) gives the focus back to its "?" button: wait
  // for it, or the focus given below could be taken back before the arrow key.
  await expect(page.locator('#help-open')).toBeFocused();
  await page.locator('.pane[data-pane="1"] .drone-key').first().focus();
  await expect(page.locator('.pane[data-pane="1"] .drone-key').first()).toBeFocused();
  const x0 = (await page.evaluate(() => window.dffp.lab.state()))[0]![0]!;
  await page.keyboard.press('ArrowRight');
  const s = await page.evaluate(() => window.dffp.lab.state());
  expect(s[0]![0]).toBeCloseTo(x0 + 5, 9);
  expect(s[1]![0]).toBeCloseTo(s[0]![0]!, 9);
  expect(problems).toEqual([]);
});
