import { test, expect } from '@playwright/test';
import { open } from './helpers';

test('every shortcut', async ({ page }) => {
  await open(page, './?scenario=CR90');
  await page.locator('body').click({ position: { x: 5, y: 1000 } });
  const lab = {
    time: () => page.evaluate(() => window.dffp.lab.time()),
    view: () => page.evaluate(() => [window.dffp.lab.view(0), window.dffp.lab.view(1)]),
  };
  // Space: play, then pause.
  await page.keyboard.press(' ');
  await expect(page.locator('#play')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press(' ');
  await expect(page.locator('#play')).toHaveAttribute('aria-pressed', 'false');
  // → one control period, ← one back.
  await page.keyboard.press('r');
  expect(await lab.time()).toBe(0);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  expect(await lab.time()).toBeCloseTo(0.4, 9);
  await page.keyboard.press('ArrowLeft');
  expect(await lab.time()).toBeCloseTo(0.2, 9);
  // r: back to 0.
  await page.keyboard.press('r');
  expect(await lab.time()).toBe(0);
  // + and −: the speed.
  await expect(page.locator('#speed')).toHaveValue('4');
  await page.keyboard.press('+');
  await expect(page.locator('#speed')).toHaveValue('8');
  await page.keyboard.press('-');
  await page.keyboard.press('-');
  await expect(page.locator('#speed')).toHaveValue('2');
  // 1 – 6: the scenarios.
  for (const [k, name] of ['CR90', 'SD45', 'OD45', 'HO', 'TO', '3D'].entries()) {
    await page.keyboard.press(String(k + 1));
    await expect(page.locator(`#scenarios button[data-scenario="${name}"]`)).toHaveAttribute('aria-pressed', 'true');
  }
  // i: the inspector closes, and opens on a drone.
  await expect(page.locator('#inspector')).toHaveAttribute('open', '');
  await page.keyboard.press('i');
  await expect(page.locator('#inspector')).not.toHaveAttribute('open', '');
  await page.keyboard.press('i');
  await expect(page.locator('#inspector')).toHaveAttribute('open', '');
  expect((await page.evaluate(() => window.dffp.lab.selected())).drone).toBe(0);
  // ] and [ zoom both panes together; Shift+arrows pan; f fits again.
  const fitted = await lab.view();
  await page.keyboard.press(']');
  const zoomed = await lab.view();
  expect(zoomed[0]!.scale).toBeCloseTo(fitted[0]!.scale * 1.25, 9);
  expect(zoomed[1]!.scale).toBe(zoomed[0]!.scale);
  await page.keyboard.press('[');
  await page.keyboard.press('[');
  expect((await lab.view())[0]!.scale).toBeCloseTo(fitted[0]!.scale / 1.25, 9);
  await page.keyboard.press('Shift+ArrowRight');
  const panned = await lab.view();
  expect(panned[0]!.cx).toBeGreaterThan(fitted[0]!.cx);
  expect(panned[1]!.cx).toBe(panned[0]!.cx);
  await page.keyboard.press('f');
  expect(await lab.view()).toEqual(fitted);
  // p: the page-speed read-out, and again to hide it.
  await page.keyboard.press('p');
  await expect(page.locator('#perf-readout')).toBeVisible();
  await page.keyboard.press('p');
  await expect(page.locator('#perf-readout')).toBeHidden();
  // ?: the help dialog, with every shortcut; Escape closes it.
  await page.keyboard.press('?');
  const help = page.getByRole('dialog', { name: 'How to read the lab' });
  await expect(help).toBeVisible();
  await expect(help.locator('#shortcuts')).toContainText('play / pause');
  await expect(help.locator('#shortcuts tr')).toHaveCount(16);
  await page.keyboard.press('Escape');
  await expect(help).toBeHidden();
  // Escape again: stop inspecting.
  await page.keyboard.press('Escape');
  expect((await page.evaluate(() => window.dffp.lab.selected())).drone).toBeNull();
});

test('wheel and pinch zoom both panes together', async ({ page }) => {
  await open(page, './?scenario=HO');
  const before = await page.evaluate(() => window.dffp.lab.view(0));
  const box = (await page.locator('.pane[data-pane="0"] canvas.plan-canvas').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -100);
  const wheeled = await page.evaluate(() => [window.dffp.lab.view(0), window.dffp.lab.view(1)]);
  expect(wheeled[0]!.scale).toBeCloseTo(before.scale * 1.15, 9);
  expect(wheeled[1]).toEqual(wheeled[0]);
  // A pinch: two touch pointers moving apart on the D-FFP pane.
  const scale = await page.evaluate(() => {
    const c = document.querySelector('.pane[data-pane="1"] canvas.plan-canvas') as HTMLCanvasElement;
    const r = c.getBoundingClientRect();
    const at = (type: string, id: number, x: number) =>
      c.dispatchEvent(new PointerEvent(type, { pointerId: id, pointerType: 'touch', clientX: r.left + x, clientY: r.top + 40, bubbles: true, cancelable: true }));
    at('pointerdown', 11, 100);
    at('pointerdown', 12, 200);
    at('pointermove', 12, 300);
    at('pointerup', 11, 100);
    at('pointerup', 12, 300);
    return [window.dffp.lab.view(0).scale, window.dffp.lab.view(1).scale];
  });
  expect(scale[1]).toBeCloseTo(wheeled[0]!.scale * 2, 9);
  expect(scale[0]).toBe(scale[1]);
});

test('Tab to a drone, the arrow keys move it in both panes, and it is let go with the key', async ({ page }) => {
  await open(page, './?scenario=CR90');
  await page.evaluate(() => window.dffp.lab.seek(100));
  const L = await page.evaluate(() => window.dffp.lab.layout());
  // From the left pane's protocol picker, the last control before its plan, Tab reaches the
  // first drone of the left pane.
  await page.locator('.pane[data-pane="0"] .picker select').focus();
  await page.keyboard.press('Tab');
  await expect(page.locator('.pane[data-pane="0"] .drone-key').first()).toBeFocused();
  expect(await page.evaluate(() => window.dffp.lab.selected())).toEqual({ drone: 0, pane: 0 });
  // A number key picks another drone in the pane with the focus.
  await page.keyboard.press('2');
  await expect(page.locator('.pane[data-pane="0"] .drone-key').nth(1)).toBeFocused();
  const s0 = (await page.evaluate(() => window.dffp.lab.state()))[0]!;
  const [x0, y0, z0] = [s0[L.STRIDE + L.X]!, s0[L.STRIDE + L.X + 1]!, s0[L.STRIDE + L.X + 2]!];
  // Held while the key is down: 3 presses east, one north, one up.
  await page.keyboard.down('ArrowRight');
  const held = await page.evaluate(() => window.dffp.lab.state());
  expect(held[0]![L.STRIDE + L.HELD]).toBe(1);
  expect(held[1]![L.STRIDE + L.HELD]).toBe(1);
  await page.keyboard.up('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('PageUp');
  const s = await page.evaluate(() => window.dffp.lab.state());
  for (const pane of [0, 1]) {
    expect(s[pane]![L.STRIDE + L.X]).toBeCloseTo(x0 + 15, 9);
    expect(s[pane]![L.STRIDE + L.X + 1]).toBeCloseTo(y0 + 5, 9);
    expect(s[pane]![L.STRIDE + L.X + 2]).toBeCloseTo(z0 + 2, 9);
    // Released with the last key, as a pointer is lifted.
    expect(s[pane]![L.STRIDE + L.HELD]).toBe(0);
  }
  // Shift moves it in finer steps.
  await page.keyboard.press('Shift+ArrowLeft');
  expect((await page.evaluate(() => window.dffp.lab.state()))[1]![L.STRIDE + L.X]).toBeCloseTo(x0 + 14, 9);
  // Space on a drone plays and pauses the clock.
  await page.keyboard.press(' ');
  await expect(page.locator('#play')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press(' ');
  // The focus is visible: an outline round the drone's button.
  const outline = await page.locator('.pane[data-pane="0"] .drone-key').nth(1).evaluate((e) => getComputedStyle(e).outlineStyle);
  expect(outline).toBe('solid');
});

test('Follow keeps the selected drone in the middle of each pane; Fit ends it', async ({ page }) => {
  await open(page, './?scenario=SD45');
  await page.evaluate(() => window.dffp.lab.select(1, 1));
  await page.getByRole('button', { name: 'Follow' }).click();
  await expect(page.getByRole('button', { name: 'Follow' })).toHaveAttribute('aria-pressed', 'true');
  await page.evaluate(() => window.dffp.lab.seek(600));
  await page.waitForTimeout(100);
  const L = await page.evaluate(() => window.dffp.lab.layout());
  const [st, views] = await page.evaluate(() => [window.dffp.lab.state(), [window.dffp.lab.view(0), window.dffp.lab.view(1)]] as const);
  for (const k of [0, 1]) {
    expect(views[k]!.cx).toBe(st[k]![L.STRIDE + L.X]);
    expect(views[k]!.cy).toBe(st[k]![L.STRIDE + L.X + 1]);
  }
  await page.getByRole('button', { name: 'Fit' }).click();
  await expect(page.getByRole('button', { name: 'Follow' })).toHaveAttribute('aria-pressed', 'false');
});
