import { test, expect, type Page } from '@playwright/test';
import { open } from './helpers';

// The page's robustness where the renderer does not matter: a tab that was hidden (frozen)
// resumes where it was, a drag ends however the pointer leaves, and a trap inside the WASM
// stops the page with a message and a working Reset.

/** The largest step of simulated time between two frames over `ms` of play. */
async function largestStep(page: Page, ms: number): Promise<number> {
  return page.evaluate(async (ms) => {
    const lab = window.dffp.lab;
    let last = lab.time(), largest = 0;
    const t0 = performance.now();
    while (performance.now() - t0 < ms) {
      await new Promise((r) => requestAnimationFrame(r));
      const t = lab.time();
      largest = Math.max(largest, t - last);
      last = t;
    }
    return largest;
  }, ms);
}

test('a hidden tab resumes without a jump', async ({ page }) => {
  await open(page, './?scenario=TO&speed=1');
  await page.evaluate(() => window.dffp.lab.play());
  await page.waitForTimeout(500);
  // Hidden as a background tab is: the browser stops giving the page animation frames (here
  // withheld for 2 s; headless Chromium never hides a page), while timers and workers go on.
  const out = await page.evaluate(async () => {
    const lab = window.dffp.lab;
    const real = window.requestAnimationFrame.bind(window);
    const withheld: FrameRequestCallback[] = [];
    window.requestAnimationFrame = (cb) => {
      withheld.push(cb);
      return 0;
    };
    await new Promise((r) => setTimeout(r, 100));
    const before = lab.time();
    await new Promise((r) => setTimeout(r, 2000));
    const hidden = lab.time() - before;
    window.requestAnimationFrame = real;
    for (const cb of withheld.splice(0)) real(cb);
    await new Promise((r) => real(r));
    await new Promise((r) => real(r));
    return { hidden, resumed: lab.time() - before };
  });
  // Nothing moves while hidden; back, it goes on from where it was: at most the clock's
  // 0.1 s clamp in the first frame (times the speed), not the 2 s it was away.
  expect(out.hidden).toBe(0);
  expect(out.resumed).toBeGreaterThan(0);
  expect(out.resumed).toBeLessThanOrEqual(0.15);
  // Then it plays at real time again, each frame a small step.
  expect(await largestStep(page, 400)).toBeLessThanOrEqual(0.1 + 1e-9);
  // The same for a main thread that stalls 2 s (a long task, a debugger pause).
  const jump = await page.evaluate(async () => {
    const lab = window.dffp.lab;
    await new Promise((r) => requestAnimationFrame(r));
    const t0 = lab.time(), w = performance.now();
    while (performance.now() - w < 2000) { /* busy */ }
    await new Promise((r) => requestAnimationFrame(r));
    await new Promise((r) => requestAnimationFrame(r));
    return lab.time() - t0;
  });
  expect(jump).toBeGreaterThan(0);
  expect(jump).toBeLessThanOrEqual(0.25);
});

/** Grabs drone 1 of CR90 in the D-FFP pane with the mouse and moves it a little. */
async function grab(page: Page): Promise<{ x: number; y: number }> {
  await open(page, './?scenario=CR90');
  const from = await page.evaluate(() => window.dffp.lab.screenPosition(1, 1));
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 20, from.y + 10, { steps: 3 });
  expect(await held(page)).toEqual([1, 1]);
  return from;
}

/** The HELD flag of drone 1 in each pane. */
async function held(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const L = window.dffp.lab.layout();
    return window.dffp.lab.state().map((s) => s[L.STRIDE + L.HELD]!);
  });
}

/** Where drone 1 is in the D-FFP pane, m. */
async function where(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const L = window.dffp.lab.layout();
    const s = window.dffp.lab.state()[1]!;
    return [s[L.STRIDE + L.X]!, s[L.STRIDE + L.X + 1]!];
  });
}

test('a drag released outside the canvas and the window ends cleanly', async ({ page }) => {
  const from = await grab(page);
  // Out of the canvas, then out of the window altogether, and released there.
  await page.mouse.move(from.x, 990, { steps: 3 });
  await page.mouse.move(-40, -40, { steps: 3 });
  expect(await held(page)).toEqual([1, 1]);
  await page.mouse.up();
  expect(await held(page)).toEqual([0, 0]);
  // Nothing follows the mouse any more, and the lab plays on.
  const at = await where(page);
  await page.mouse.move(from.x + 100, from.y + 100, { steps: 3 });
  expect(await where(page)).toEqual(at);
  await page.evaluate(() => window.dffp.lab.step());
  expect(await where(page)).not.toEqual(at);
  await expect(page.locator('canvas.dragging')).toHaveCount(0);
});

for (const [what, fire] of [
  ['cancelled by the browser (pointercancel)', 'pointercancel'],
  ['the capture lost (lostpointercapture)', 'lostpointercapture'],
  ['the window losing focus (blur)', 'blur'],
] as const) {
  test(`a drag ends cleanly when ${what}`, async ({ page }) => {
    const from = await grab(page);
    await page.evaluate((fire) => {
      if (fire === 'blur') window.dispatchEvent(new Event('blur'));
      else {
        const c = document.querySelector('.pane[data-pane="1"] canvas.plan-canvas')!;
        // The mouse is pointer 1 in Chromium.
        c.dispatchEvent(new PointerEvent(fire, { pointerId: 1, bubbles: true }));
      }
    }, fire);
    expect(await held(page)).toEqual([0, 0]);
    const at = await where(page);
    await page.mouse.move(from.x + 80, from.y + 80, { steps: 3 });
    await page.mouse.up();
    expect(await where(page)).toEqual(at);
    // A new drag works as before.
    const now = await page.evaluate(() => window.dffp.lab.screenPosition(1, 1));
    await page.mouse.move(now.x, now.y);
    await page.mouse.down();
    await page.mouse.move(now.x + 30, now.y, { steps: 3 });
    expect(await held(page)).toEqual([1, 1]);
    await page.mouse.up();
    expect(await held(page)).toEqual([0, 0]);
  });
}

test('a trap inside the WASM shows the crash screen, and Reset brings back a working page', async ({ page }) => {
  const problems = await open(page, './?scenario=HO');
  await page.evaluate(() => window.dffp.lab.play());
  await page.waitForTimeout(300);
  await expect(page.locator('#crash')).toBeHidden();
  // The next step of the core traps, as a panic would (panic = abort).
  await page.evaluate(() => window.dffp.__armTrap());
  await expect(page.locator('#crash')).toBeVisible({ timeout: 5000 });
  await expect(page.locator('#crash-message')).toContainText('unreachable');
  await expect(page.locator('#crash-reset')).toBeFocused();
  // The page has stopped: no more frames.
  const frames = await page.evaluate(() => window.dffp.lab.frames());
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => window.dffp.lab.frames())).toBe(frames);
  expect(problems.join('\n')).toContain('the test trap (__armTrap) went off');
  // Reset reloads the same address: a live page, the same scenario, frames drawn again.
  await Promise.all([page.waitForEvent('load'), page.locator('#crash-reset').click()]);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.locator('#crash')).toBeHidden();
  expect(await page.evaluate(() => window.dffp.lab.scenario().name)).toBe('HO');
  await page.evaluate(() => window.dffp.lab.play());
  await page.waitForTimeout(500);
  expect(await page.evaluate(() => window.dffp.lab.time())).toBeGreaterThan(0.2);
  expect(await page.evaluate(() => window.dffp.lab.frames())).toBeGreaterThan(5);
});

test('stalled drones are marked and counted; a large mission from the address loads', async ({ page }) => {
  // Loading the second pane grows the WASM memory, which detaches the first pane's view of
  // its state: the page renews it (this address used to fall back to CR90 with a TypeError).
  const problems = await open(page, './?scenario=random&drones=50&seed=1');
  await expect(page.locator('#error')).toBeHidden();
  expect(await page.evaluate(() => window.dffp.lab.scenario().name)).toBe('random-50');
  await page.evaluate(() => window.dffp.lab.runToEnd());
  // Seed 1 leaves six D-FFP drones stalled at the end (tests/stalls.rs): counted under the pane.
  const m = page.locator('#metrics-1');
  await expect(m.locator('[data-m=stalled]')).toHaveText('6', { timeout: 30_000 });
  await expect(m.locator('[data-m=status]')).toHaveText('time limit — stalled');
  const flags = await page.evaluate(() => {
    const L = window.dffp.lab.layout();
    const s = window.dffp.lab.state()[1]!;
    let n = 0;
    for (let o = L.STALLED; o < s.length; o += L.STRIDE) n += s[o]!;
    return n;
  });
  expect(flags).toBe(6);
  expect(problems).toEqual([]);
});
