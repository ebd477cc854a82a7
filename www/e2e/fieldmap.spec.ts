import { test, expect, type Page } from '@playwright/test';
import { type Box, cliStep, hit, open, planCanvas } from './helpers';

type Shot = {
  x0: number; y0: number; cell: number; nx: number; ny: number; drone: number | null;
  z: number; heading: number; targetZ: number; floor: number; ceiling: number; full: number;
  heard: { pos: [number, number, number]; heading: number }[];
  values: number[];
  legend: { x: number; y: number; w: number; h: number } | null;
};

const shotOf = (page: Page, k: number) => page.evaluate((k) => window.dffp.lab.fieldMap(k) as Shot | null, k);

/** Cells `ks` of `s` given to `dffp step` as the test drone at their centres: |repulsion| as
 * the map's f32 stores it. */
function stepped(s: Shot, protocol: string, ks: number[]): number[] {
  const lines = ks.map((k) => {
    const x = s.x0 + ((k % s.nx) + 0.5) * s.cell, y = s.y0 + (Math.floor(k / s.nx) + 0.5) * s.cell;
    return {
      protocol,
      self: { pos: [x, y, s.z], heading: s.heading, virtual_floor: s.floor, virtual_ceiling: s.ceiling },
      target: [x, y, s.targetZ],
      others: s.heard.map((o) => ({ pos: o.pos, heading: o.heading })),
    };
  });
  return (cliStep(lines) as { repulsion: [number, number, number] }[]).map(({ repulsion: [a, b, c] }) => Math.fround(Math.sqrt(a * a + b * b + c * c)));
}

/** Every `every`-th cell, and every cell at or above `strong` m/s among the first `most`. */
function sample(s: Shot, every: number, strong: number, most: number): number[] {
  const ks = new Set<number>();
  for (let k = 0; k < s.values.length; k += every) ks.add(k);
  let n = 0;
  for (let k = 0; k < s.values.length && n < most; k += 13) {
    if (s.values[k]! < strong) continue;
    ks.add(k);
    n++;
  }
  return [...ks];
}

/** The plan canvas of pane k at canvas point (x, y) CSS px, RGBA. */
const pixel = (page: Page, k: number, x: number, y: number) =>
  page.evaluate(
    ({ sel, x, y }) => {
      const c = document.querySelector<HTMLCanvasElement>(sel)!;
      const dpr = c.width / c.clientWidth;
      return Array.from(c.getContext('2d')!.getImageData(Math.round(x * dpr), Math.round(y * dpr), 1, 1).data);
    },
    { sel: planCanvas(k), x, y },
  );

test('the field map: the core values dffp step gives at every cell sampled, for FFP and D-FFP, a free test drone and a selected one; drawn where it is strong', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = await open(page, './?scenario=CR90');
  await page.evaluate(() => window.dffp.lab.jump('lobe'));
  // The key moment selects a drone: first a test drone outside the scenario.
  await page.evaluate(() => window.dffp.lab.select(null));
  expect(await shotOf(page, 1)).toBeNull();
  // Off: the pixels to compare with.
  const off = await page.evaluate(() => window.dffp.lab.state());
  await page.locator('#show-fieldmap').check();
  for (const [k, protocol] of [[0, 'ffp'], [1, 'dffp']] as const) {
    const s = (await shotOf(page, k))!;
    expect(s.drone).toBeNull();
    expect(s.nx * s.ny).toBe(s.values.length);
    expect(s.heard.length).toBe(2);
    // A free test drone heads north at the drones' mean altitude.
    expect(s.heading).toBe(0);
    const ks = sample(s, 97, 0.3 * s.full, 60);
    const want = stepped(s, protocol, ks);
    expect(ks.map((c) => s.values[c]), protocol).toEqual(want);
    expect(ks.filter((c) => s.values[c]! >= 0.3 * s.full).length).toBeGreaterThan(30);
  }
  // Where the D-FFP map is strong the plan is shaded; where it is zero, the ground is as it was.
  const s = (await shotOf(page, 1))!;
  const state = off[1]!;
  const layout = await page.evaluate(() => window.dffp.lab.layout());
  const drones = [0, 1].map((i) => [state[i * layout.STRIDE + layout.X]!, state[i * layout.STRIDE + layout.X + 1]!]);
  const cellAt = (k: number) => ({ i: k % s.nx, j: Math.floor(k / s.nx) });
  const screen = (k: number) => ({ x: (cellAt(k).i + 0.5) * 4, y: (s.ny - cellAt(k).j - 0.5) * 4 });
  const world = (k: number) => [s.x0 + (cellAt(k).i + 0.5) * s.cell, s.y0 + (cellAt(k).j + 0.5) * s.cell];
  // A strong cell 25-60 m from both drones (off their icons, discs' edges and words), and a
  // cell with no field at all, away from the routes (the corner under the legend is not it).
  const far = (k: number, lo: number, hi: number) => drones.every(([x, y]) => { const d = Math.hypot(world(k)[0]! - x!, world(k)[1]! - y!); return d > lo && d < hi; });
  const strong = s.values.findIndex((v, k) => v >= 0.9 * s.full && far(k, 25, 60) && screen(k).y > 90);
  const quiet = (k: number) => [-1, 0, 1].every((dj) => [-1, 0, 1].every((di) => s.values[k + dj * s.nx + di] === 0));
  const zero = s.values.findIndex((_, k) => quiet(k) && screen(k).x < 200 && screen(k).y > 60 && screen(k).y < 200);
  expect(strong).toBeGreaterThan(-1);
  expect(zero).toBeGreaterThan(-1);
  const onStrong = await pixel(page, 1, screen(strong).x, screen(strong).y);
  const onZero = await pixel(page, 1, screen(zero).x, screen(zero).y);
  await page.locator('#show-fieldmap').uncheck();
  const offStrong = await pixel(page, 1, screen(strong).x, screen(strong).y);
  const offZero = await pixel(page, 1, screen(zero).x, screen(zero).y);
  expect(onZero).toEqual(offZero);
  // Shaded darker (viridis at the strong end is violet over the light ground).
  const lum = (p: number[]) => 0.2126 * p[0]! + 0.7152 * p[1]! + 0.0722 * p[2]!;
  expect(lum(offStrong) - lum(onStrong)).toBeGreaterThan(60);
  // With a drone selected, the test drone is that drone: its heading, its beacons.
  await page.locator('#show-fieldmap').check();
  await page.evaluate(() => window.dffp.lab.select(0, 1));
  const sel = (await shotOf(page, 1))!;
  expect(sel.drone).toBe(0);
  expect(sel.heard.length).toBe(1);
  expect(sel.heading).toBe(state[layout.HEADING]);
  const ks = sample(sel, 61, 0.3 * sel.full, 40);
  const want = stepped(sel, 'dffp', ks);
  expect(ks.map((c) => sel.values[c]), 'selected').toEqual(want);
  // Chromium's advice on the test's own pixel reads is not the page's.
  expect(problems.filter((p) => !p.includes('willReadFrequently'))).toEqual([]);
});

test('with the field map on, its legend covers no word and no label covers it, at the key moments of CR90 and RING8 (a drone selected) and with none', async ({ page }) => {
  await open(page, './?scenario=CR90');
  await page.locator('#show-fieldmap').check();
  for (const name of ['CR90', 'RING8']) {
    await page.evaluate((n) => window.dffp.lab.load(n), name);
    const ids = await page.locator('#moments button').evaluateAll((bs) => bs.map((b) => (b as HTMLElement).dataset.moment!));
    for (const [m, select] of ids.flatMap((m) => [[m, true], [m, false]] as const)) {
      await page.evaluate((m) => window.dffp.lab.jump(m), m);
      if (!select) await page.evaluate(() => window.dffp.lab.select(null));
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      for (const k of [0, 1]) {
        const legend = (await shotOf(page, k))?.legend;
        expect(legend, `${name} ${m} pane ${k}`).toBeTruthy();
        const boxes = (await page.evaluate((k) => window.dffp.lab.labelBoxes(k, 'plan'), k)) as Box[];
        // The legend is among the words laid out.
        expect(boxes.some((b) => b.kind === 'text' && b.x === legend!.x && b.y === legend!.y && b.w === legend!.w && b.h === legend!.h)).toBe(true);
        const out: string[] = [];
        for (let i = 0; i < boxes.length; i++) {
          for (let j = i + 1; j < boxes.length; j++) {
            const a = boxes[i]!, b = boxes[j]!;
            const words = a.kind !== 'drone' && b.kind !== 'drone';
            if ((words || a.kind === 'label' || b.kind === 'label') && hit(a, b)) out.push(`${JSON.stringify(a)} × ${JSON.stringify(b)}`);
          }
        }
        expect(out, `${name} ${m} selected ${select} pane ${k}`).toEqual([]);
      }
    }
  }
});
