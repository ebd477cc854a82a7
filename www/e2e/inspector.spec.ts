import { test, expect, type Page } from '@playwright/test';
import type { Inspection } from '../src/types';
import { cli, cliStep, open } from './helpers';

const PROTOCOLS = ['ffp', 'dffp'];

/** Every drone's step in both panes at the current time, from the page. */
async function inspectAll(page: Page): Promise<{ pane: number; drone: number; ins: Inspection }[]> {
  return page.evaluate(() => {
    const lab = window.dffp.lab;
    const out: { pane: number; drone: number; ins: Inspection }[] = [];
    const n = lab.scenario().drones.length;
    for (const pane of [0, 1]) {
      for (let drone = 0; drone < n; drone++) {
        const ins = lab.inspect(pane, drone);
        if (ins) out.push({ pane, drone, ins });
      }
    }
    return out;
  });
}

test('dffp.lab.inspect on several states of several scenarios: dffp step gives its command, dffp inspect the same object', async ({ page }) => {
  test.setTimeout(180_000);
  await open(page, './');
  const cases: [string, number[]][] = [
    ['CR90', [4, 20, 27.3, 27.6]],
    ['HO', [17.3, 22, 29.1]],
    ['SD45', [33.7]],
    ['OD45', [22.6, 24.3]],
    ['TO', [142.2]],
    ['3D', [12.3, 35, 59.9]],
  ];
  let withObstacles = 0;
  let compared = 0;
  for (const [name, times] of cases) {
    await page.evaluate((n) => window.dffp.lab.load(n), name);
    for (const t of times) {
      const tick = Math.round(t / 0.02);
      expect(await page.evaluate((k) => window.dffp.lab.seek(k), tick)).toBe(tick);
      const all = await inspectAll(page);
      expect(all.length).toBeGreaterThan(0);
      // The input fed to `dffp step`, as text: the same command to the last bit.
      const outputs = cliStep(all.map((a) => a.ins.input));
      for (const [k, a] of all.entries()) expect(outputs[k], `${name} t=${t} pane ${a.pane} drone ${a.drone}`).toEqual(a.ins.output);
      // The whole breakdown, against the command line's own inspector at the same step.
      for (const a of all) {
        const want = cli(['inspect', '--scenario', name, '--protocol', PROTOCOLS[a.pane]!, '--time', String(tick * 0.02), '--drone', String(a.drone), '--json']);
        expect(a.ins, `${name} t=${t} pane ${a.pane} drone ${a.drone}`).toEqual(want);
        compared++;
        if (a.ins.explanation.obstacles.length > 0) withObstacles++;
      }
    }
  }
  expect(compared).toBeGreaterThan(40);
  expect(withObstacles).toBeGreaterThan(20);
});

test('a click selects a drone: the panel shows its step in numbers, live while playing, still while paused', async ({ page }) => {
  await open(page, './?scenario=HO');
  await page.evaluate(() => window.dffp.lab.seek(Math.round(20 / 0.02)));
  const at = await page.evaluate(() => window.dffp.lab.screenPosition(1, 0));
  await page.mouse.click(at.x, at.y);
  expect(await page.evaluate(() => window.dffp.lab.selected())).toEqual({ drone: 0, pane: 1 });
  const panel = page.locator('#inspector-body');
  await expect(panel).toContainText('uav1');
  await expect(panel).toContainText('What it heard');
  const ins = (await page.evaluate(() => window.dffp.lab.inspect(1, 0)))!;
  const c = ins.output.command;
  await expect(panel).toContainText(`(${c.map((x) => x.toFixed(2)).join(', ')}) m/s`);
  await expect(panel).toContainText(ins.explanation.obstacles[0]!.distance.toFixed(2));
  // 19.8 s: uav2 is 5 degrees off uav1's nose, 62 m away.
  expect(ins.explanation.obstacles[0]!.catch).toBe('own');
  await expect(panel).toContainText('its own lobe');
  // A click is not a drag: the drone was not held, the run is the command line's.
  expect(await page.evaluate(() => window.dffp.lab.state()[1]![8])).toBe(0);
  // Paused, the rows stand still.
  const still = await panel.textContent();
  await page.waitForTimeout(600);
  expect(await panel.textContent()).toBe(still);
  // Playing, they follow the run.
  await page.evaluate(() => window.dffp.lab.play());
  await page.waitForTimeout(700);
  await page.evaluate(() => window.dffp.lab.pause());
  await expect(panel).not.toHaveText(still!);
  // The other pane's step of the same drone, from the switch.
  await panel.getByRole('button', { name: 'FFP', exact: true }).click();
  await expect(panel).toContainText('FFP');
  await expect(panel).toContainText('omnidirectional');
  await expect(panel).not.toContainText('F1 (its lobe)');
});

test('the pane draws the line to what the drone heard, in the colour of what caught it', async ({ page }) => {
  await open(page, './');
  // uav1 flies north; a hovering drone that does not avoid sits 84 m away, 31 degrees right:
  // with a lobe three times as wide (dir_factor 2, half-width 45 degrees) it is in uav1's own
  // lobe, half-way between the lobe's 0.6 and 0.3 iso-lines.
  const scenario = {
    name: 'lines',
    drones: [
      { id: 'uav1', route: [[0, 0, 40], [0, 400, 40]] },
      { id: 'still', route: [[43.3, 72, 40], [43.3, 73, 40]], avoids: false, land: false },
    ],
  };
  await page.evaluate((s) => window.dffp.lab.load(s), scenario);
  await page.evaluate(() => {
    const p = window.dffp.lab.params();
    p.dffp.dir_factor = 2;
    window.dffp.lab.setParams(p);
    window.dffp.lab.seek(11);
  });
  const steps = await page.evaluate(() => [window.dffp.lab.inspect(0, 0)!, window.dffp.lab.inspect(1, 0)!]);
  expect(steps.map((s) => s.explanation.obstacles[0]!.catch)).toEqual(['omni', 'own']);
  const pixel = (pane: number) =>
    page.evaluate(
      ([k, sel]) => {
        const lab = window.dffp.lab;
        const e = lab.inspect(k, 0)!.explanation;
        const o = e.obstacles[0]!.pos;
        const p = lab.worldToClient(k, (e.pos[0] + o[0]) / 2, (e.pos[1] + o[1]) / 2);
        const c = document.querySelector(sel) as HTMLCanvasElement;
        const r = c.getBoundingClientRect();
        const s = c.width / r.width;
        // The line is 2.5 px wide: across it, the pixel most like its colour (the least blue for
        // D-FFP's orange, the least red for FFP's blue).
        let best: number[] | null = null;
        for (const dx of [-1, -0.5, 0, 0.5, 1]) {
          const d = c.getContext('2d')!.getImageData(Math.round((p.x - r.left + dx) * s), Math.round((p.y - r.top) * s), 1, 1).data;
          const at = k === 1 ? 2 : 0;
          if (best === null || d[at]! < best[at]!) best = [d[0]!, d[1]!, d[2]!];
        }
        return best!;
      },
      [pane, `.pane[data-pane="${pane}"] canvas.plan-canvas`] as [number, string],
    );
  await page.evaluate(() => window.dffp.lab.select(null));
  await page.waitForTimeout(100);
  const before = [await pixel(0), await pixel(1)];
  await page.evaluate(() => window.dffp.lab.select(0, 1));
  await page.waitForTimeout(100);
  const after = [await pixel(0), await pixel(1)];
  // FFP: Okabe-Ito blue (0, 114, 178) where there was the disc's pale fill.
  expect(after[0]![0]).toBeLessThan(60);
  expect(after[0]![2]).toBeGreaterThan(140);
  expect(before[0]![0]).toBeGreaterThan(150);
  // D-FFP: Okabe-Ito orange (230, 159, 0) where there was the lobe's pale fill.
  expect(after[1]![0]).toBeGreaterThan(200);
  expect(after[1]![2]).toBeLessThan(60);
  expect(before[1]![2]).toBeGreaterThan(100);
});

test('a drone that does not avoid: attraction only, said in words', async ({ page }) => {
  await open(page, './?scenario=3D');
  // 20 s: up1 is climbing, its route regardless of uav1.
  await page.evaluate(() => window.dffp.lab.seek(Math.round(20 / 0.02)));
  const ins = (await page.evaluate(() => window.dffp.lab.inspect(1, 1)))!;
  expect(ins.input.protocol).toBe('none');
  expect(ins.explanation.obstacles).toEqual([]);
  expect(cliStep([ins.input])[0]).toEqual(ins.output);
  await page.evaluate(() => window.dffp.lab.select(1, 1));
  await expect(page.locator('#inspector-body')).toContainText('it does not avoid, attraction only');
  // A drone still waiting to depart has no step: the panel says why.
  await page.evaluate(() => window.dffp.lab.seek(10));
  expect(await page.evaluate(() => window.dffp.lab.inspect(1, 2))).toBeNull();
  await page.evaluate(() => window.dffp.lab.select(2, 1));
  await expect(page.locator('#inspector-body')).toContainText('down2 is waiting to depart');
  // Bad arguments are one-line errors.
  const err = await page.evaluate(() => {
    try {
      window.dffp.lab.inspect(1, 9);
      return '';
    } catch (e) {
      return (e as Error).message;
    }
  });
  expect(err).toBe('drone: no drone 9 (there are 4)');
});
