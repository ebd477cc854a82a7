import { test, expect } from '@playwright/test';
import { open, planCanvas } from './helpers';
import { COLOURS } from '../src/view/render/style';
import { CROWD_SAFETY_PX, CROWD_SPACING_PX, detailFor, FULL, LABEL_SPACING_PX, RING_MIN_PX, routeShown, ROUTE_MIN_PX, spacingOf } from '../src/view/render/lod';

// The level of detail: what the panes draw of each thing at which size on the screen. First the
// rule itself (a pure function of sizes in pixels), then the page at two zooms of the same crowd,
// read through `dffp.lab.drawn()` and in the pixels.

const sizes = { spacingPx: 100, safetyPx: 20, fieldPx: 30, ringPx: 40, drones: 5, cap: 1000 };

test('the level of detail, as a rule: full detail with room, a crowd of dots with one filled lobe, the lowest past the cap', () => {
  // Room for everything: what the renderer drew before.
  expect(detailFor(sizes)).toEqual(FULL);
  // A crowd: dots, the lobes' filled level alone, no rings, dashes, waypoints, labels or vectors.
  const crowd = detailFor({ ...sizes, spacingPx: CROWD_SPACING_PX - 1, safetyPx: 5, drones: 1000 });
  expect(crowd).toEqual({ ...FULL, drone: 'dot', lobes: 'fill', rings: false, ringDash: false, safety: false, routeDash: false, waypoints: false, labels: false, vectors: false });
  // Just enough room for arrowheads, not for labels.
  const between = detailFor({ ...sizes, spacingPx: CROWD_SPACING_PX });
  expect(between.drone).toBe('icon');
  expect([between.labels, between.lobes, between.ringDash, between.rings]).toEqual([false, 'one', false, true]);
  expect(detailFor({ ...sizes, spacingPx: LABEL_SPACING_PX }).labels).toBe(true);
  // Rings and circles go below a few pixels, whatever the spacing.
  expect(detailFor({ ...sizes, ringPx: RING_MIN_PX - 0.1 }).rings).toBe(false);
  expect(detailFor({ ...sizes, ringPx: RING_MIN_PX }).rings).toBe(true);
  // The clear collision circles: with room at any size (as before); in a crowd once clear of the dots.
  expect(detailFor({ ...sizes, safetyPx: 1 }).safety).toBe(true);
  expect(detailFor({ ...sizes, spacingPx: 10, safetyPx: CROWD_SAFETY_PX - 0.1 }).safety).toBe(false);
  expect(detailFor({ ...sizes, spacingPx: 10, safetyPx: CROWD_SAFETY_PX }).safety).toBe(true);
  // A field under a pixel and a half across: neither disc nor lobe.
  const tiny = detailFor({ ...sizes, fieldPx: 1 });
  expect([tiny.discs, tiny.lobes]).toEqual([false, 'none']);
  // Past the page's cap: the lowest detail even with room (zoomed in on 10,000).
  const over = detailFor({ ...sizes, drones: 1001 });
  expect([over.drone, over.lobes, over.discs, over.labels]).toEqual(['dot', 'none', false, false]);
  // The spacing: the pane's area shared by the drones in view; routes below a few pixels go.
  expect(spacingOf(400, 100, 4)).toBe(100);
  expect(spacingOf(400, 100, 0)).toBe(Number.POSITIVE_INFINITY);
  expect([routeShown(ROUTE_MIN_PX - 0.5), routeShown(ROUTE_MIN_PX)]).toEqual([false, true]);
});

test('1,000 drones: dots and one lobe level seen whole, arrowheads, every lobe level and labels zoomed in; ?lod=off draws full detail', async ({ page }) => {
  test.slow();
  const problems = await open(page, './?scenario=random&drones=1000&seed=5');
  await page.evaluate(() => window.dffp.lab.pause());
  const drawn = () => page.evaluate(() => window.dffp.lab.drawn());
  const whole = await drawn();
  for (const d of whole) {
    expect(d!.spacingPx).toBeLessThan(CROWD_SPACING_PX);
    expect(d!.drone).toBe('dot');
    expect(d!.labels).toBe(false);
    expect(d!.rings).toBe(false);
  }
  // The D-FFP pane fills its lobes at one level; the layers keep their order.
  expect(whole[1]!.lobes).toBe('fill');
  expect(whole[1]!.order).toEqual(['background', 'fieldmap', 'fields', 'trails', 'safety', 'vectors', 'scale', 'selection', 'fieldmap-legend', 'pair-distance', 'drones', 'danger', 'labels']);
  // Every dot in its colour (filled if it avoids, white if not) at its drone's place.
  const own = await page.evaluate(
    ({ sel, colours }) => {
      const c = document.querySelector<HTMLCanvasElement>(sel)!;
      const r = c.getBoundingClientRect();
      const px = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      const st = window.dffp.lab.state()[1]!;
      const L = window.dffp.lab.layout();
      let seen = 0, right = 0;
      for (let i = 0; i < 1000; i++) {
        const p = window.dffp.lab.screenPosition(1, i);
        const x = Math.round(p.x - r.left), y = Math.round(p.y - r.top);
        if (x < 0 || y < 0 || x >= c.width || y >= c.height) continue;
        const o = (y * c.width + x) * 4;
        const hex = `#${[px[o]!, px[o + 1]!, px[o + 2]!].map((v) => v.toString(16).padStart(2, '0')).join('')}`.toUpperCase();
        const want = st[i * L.STRIDE + L.AVOIDS] === 1 ? colours[i % colours.length]!.toUpperCase() : '#FFFFFF';
        seen++;
        if (hex === want) right++;
      }
      return right / Math.max(1, seen);
    },
    { sel: planCanvas(1), colours: COLOURS },
  );
  expect(own).toBeGreaterThan(0.7);
  // Zoomed in nine times round the middle of pane 1: a few dozen drones in view, drawn in full.
  const box = (await page.locator(planCanvas(1)).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let k = 0; k < 16; k++) await page.mouse.wheel(0, -100);
  await expect.poll(async () => (await drawn())[1]!.spacingPx, { timeout: 10_000 }).toBeGreaterThan(LABEL_SPACING_PX);
  const near = (await drawn())[1]!;
  expect(near.inView).toBeLessThan(100);
  expect([near.drone, near.lobes, near.rings, near.ringDash, near.labels]).toEqual(['icon', 'all', true, true, true]);
  expect(near.spacingPx).toBeGreaterThan(LABEL_SPACING_PX);
  // With the labels come their boxes, laid out clear of each other.
  const labels = await page.evaluate(() => window.dffp.lab.labelBoxes(1, 'plan'));
  expect(labels.filter((b: { kind: string }) => b.kind === 'label').length).toBeGreaterThan(0);
  // The same crowd at the old renderer's full detail.
  await page.goto('./?scenario=random&drones=1000&seed=5&lod=off');
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  const full = (await drawn())[1]!;
  expect([full.drone, full.lobes, full.rings, full.safety]).toEqual(['icon', 'one', true, true]);
  expect(problems).toEqual([]);
});

test('past the cap: 2,000 drones fly, at the lowest detail, with a warning that says so', async ({ page }) => {
  test.slow();
  const problems = await open(page, './?scenario=random&drones=2000&seed=3');
  const warning = page.locator('#crowd-warning');
  await expect(warning).toBeVisible();
  await expect(warning).toContainText('2000');
  await expect(warning).toContainText('1000');
  expect(await page.evaluate(() => window.dffp.lab.state()[0]!.length > 0)).toBe(true);
  const d = await page.evaluate(() => window.dffp.lab.drawn());
  for (const p of d) expect([p!.drone, p!.lobes, p!.discs, p!.labels]).toEqual(['dot', 'none', false, false]);
  // Back under the cap, the warning goes.
  await page.evaluate(() => window.dffp.lab.load('random', { drones: 50, seed: 3 }));
  await expect(warning).toBeHidden();
  expect(problems).toEqual([]);
});
