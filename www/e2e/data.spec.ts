import { test, expect, type Page } from '@playwright/test';
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { RunReport, Scenario } from '../src/types';
import { cli, downloadText, open, root, tmpPath } from './helpers';

test.describe.configure({ timeout: 120_000 });

/** Runs both panes to the end and returns their reports (baseline included). */
async function reportsAtEnd(page: Page): Promise<RunReport[]> {
  await page.evaluate(() => window.dffp.lab.runToEnd());
  return page.evaluate(() => window.dffp.lab.reports());
}

test('a share link opened in a new page gives the same reports after running to the end', async ({ page, context }) => {
  await open(page, './?scenario=HO&seed=7');
  await page.evaluate(() => {
    const p = window.dffp.lab.params();
    p.dffp.alpha = 22;
    p.comms.noise_sigma_m = 0.8;
    window.dffp.lab.setParams(p);
    for (let k = 0; k < 25; k++) window.dffp.lab.step();
  });
  await page.locator('#speed').selectOption('8');
  const url = await page.evaluate(() => window.dffp.lab.shareUrl());
  const q = new URL(url).searchParams;
  expect(Object.fromEntries(q)).toEqual({ scenario: 'HO', seed: '7', speed: '8', t: '5.00', 'dffp.alpha': '22', 'comms.noise_sigma_m': '0.8' });
  // Copy link puts the same address on the page (and on the clipboard where allowed).
  await page.locator('#btn-share').click();
  await expect(page.locator('#share-box')).toHaveValue(url);

  const other = await context.newPage();
  const problems = await open(other, url);
  expect(await other.evaluate(() => window.dffp.lab.time())).toBeCloseTo(5, 9);
  await expect(other.locator('#speed')).toHaveValue('8');
  expect(await other.evaluate(() => window.dffp.lab.params())).toEqual(await page.evaluate(() => window.dffp.lab.params()));
  await expect(other.locator('#p-dffp-alpha')).toHaveValue('22');
  // The state at t = 5 s is the same, and so is every figure at the end.
  expect(await other.evaluate(() => window.dffp.lab.state())).toEqual(await page.evaluate(() => window.dffp.lab.state()));
  const a = await reportsAtEnd(page), b = await reportsAtEnd(other);
  expect(b).toEqual(a);
  // ... and the command line's, with the same parameters in a file.
  const pf = tmpPath('p.json');
  writeFileSync(pf, JSON.stringify({ dffp: { alpha: 22 }, comms: { noise_sigma_m: 0.8 } }));
  expect(a[1]).toEqual(cli(['run', '--scenario', 'HO', '--seed', '7', '--params', pf, '--json']));
  expect(problems).toEqual([]);
});

test('an edited scenario travels whole in the link, compressed; random missions by count and seed', async ({ page, context }) => {
  await open(page, './');
  const s: Scenario = {
    format: 'dffp-scenario/1',
    name: 'mine',
    description: 'two drones crossing, one late',
    drones: [
      { id: 'a', route: [[0, -150, 40], [0, 150, 40]], avoids: true, depart_s: 0, land: true },
      { id: 'b, "quoted"', route: [[-150, 0, 35], [150, 0, 45]], avoids: true, depart_s: 2.5, land: false },
    ],
    time_limit_s: 300,
  };
  await page.evaluate((s) => window.dffp.lab.load(s), s);
  const url = await page.evaluate(() => window.dffp.lab.shareUrl());
  expect(new URL(url).searchParams.get('sc')).toMatch(/^[A-Za-z0-9_-]+$/);
  const other = await context.newPage();
  await open(other, url);
  expect(await other.evaluate(() => window.dffp.lab.scenario())).toEqual(await page.evaluate(() => window.dffp.lab.scenario()));
  const b = await reportsAtEnd(other);
  expect(b).toEqual(await reportsAtEnd(page));
  expect(b[1]).toEqual(await page.evaluate((s) => window.dffp.run({ scenario: s, protocol: 'dffp' }), s));

  await page.evaluate(() => window.dffp.lab.load('random', { drones: 7, seed: 12 }));
  const r = new URL(await page.evaluate(() => window.dffp.lab.shareUrl())).searchParams;
  expect([r.get('scenario'), r.get('drones'), r.get('seed'), r.has('sc')]).toEqual(['random', '7', '12', false]);
});

test('bad or tampered links show a message and load the default', async ({ page }) => {
  const cases: [string, string][] = [
    ['?t=abc', 'share link: t: must be a time'],
    ['?t=1&dffp.alpha=-3', 'share link: dffp.alpha'],
    ['?t=1&dffp.alpha=zz', 'share link: dffp.alpha: must be a number (got "zz")'],
    ['?sc=!!!', 'share link: sc: not a compressed scenario'],
    ['?sc=AAAA', 'share link: sc: not a compressed scenario'],
    ['?t=0&zzz=1', 'share link: unknown parameter "zzz"'],
    ['?t=0&scenario=NOPE', 'share link: scenario: scenario: unknown scenario "NOPE"'],
    ['?t=0&seed=-1', 'share link: seed: must be a whole number'],
    ['?t=0&speed=3', 'share link: speed: must be one of'],
  ];
  const { format: _, ...defaults } = cli(['params']) as Record<string, unknown>;
  for (const [query, message] of cases) {
    const problems = await open(page, `./${query}`);
    await expect(page.locator('#error')).toContainText(message);
    expect(await page.evaluate(() => window.dffp.lab.scenario().name)).toBe('CR90');
    expect(await page.evaluate(() => window.dffp.lab.params())).toEqual(defaults);
    expect(await page.evaluate(() => window.dffp.lab.frames())).toBeGreaterThan(0);
    expect(problems, query).toEqual([]);
  }
  // A valid compression of something that is not a scenario.
  const bad = await page.evaluate(async () => {
    const s = new Blob(['{"drones": []}']).stream().pipeThrough(new CompressionStream('deflate-raw'));
    const b = new Uint8Array(await new Response(s).arrayBuffer());
    return btoa(String.fromCharCode(...b)).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  });
  await open(page, `./?sc=${bad}`);
  await expect(page.locator('#error')).toContainText('share link: sc: scenario: drones: the scenario has no drones');
});

test('an edited scenario saved from the page runs with dffp run', async ({ page }) => {
  await open(page, './?scenario=CR90');
  await page.getByRole('button', { name: 'Edit scenario' }).click();
  await expect(page.locator('#editor')).toBeVisible();
  // A third drone, then one of CR90's waypoints dragged with the mouse in the D-FFP pane.
  await page.locator('#ed-add-drone').click();
  expect(await page.evaluate(() => window.dffp.lab.scenario().drones.length)).toBe(3);
  const before = (await page.evaluate(() => window.dffp.lab.scenario())).drones[0]!.route[1]!;
  const from = await page.evaluate(([x, y]) => window.dffp.lab.worldToClient(1, x, y), [before[0], before[1]] as [number, number]);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 30, from.y + 10, { steps: 5 });
  await page.mouse.up();
  const after = (await page.evaluate(() => window.dffp.lab.scenario())).drones[0]!.route[1]!;
  expect(Math.hypot(after[0] - before[0], after[1] - before[1])).toBeGreaterThan(10);
  // No drone was dragged: the editor took the pointer.
  expect(await page.evaluate(() => window.dffp.lab.state()[0]!.some((v, i) => i % window.dffp.lab.layout().STRIDE === window.dffp.lab.layout().HELD && v === 1))).toBe(false);
  // Altitude, avoids, depart_s and land of the new drone, in the panel.
  await page.locator('#editor tr[data-drone="2"] input[type=radio]').check();
  await page.getByLabel('point 1 z').fill('55');
  await page.getByLabel('point 1 z').dispatchEvent('change');
  await page.getByLabel('uav3 avoids').uncheck();
  await page.getByLabel('uav3 depart_s').fill('4');
  await page.getByLabel('uav3 depart_s').dispatchEvent('change');
  await page.getByLabel('uav3 lands').uncheck();
  let s = await page.evaluate(() => window.dffp.lab.scenario());
  expect(s.name).toBe('CR90-edited');
  expect(s.drones[2]).toMatchObject({ id: 'uav3', avoids: false, depart_s: 4, land: false });
  expect(s.drones[2]!.route[1]![2]).toBe(55);
  // Both panes restarted with it.
  expect(await page.evaluate(() => window.dffp.lab.time())).toBe(0);
  // Undo takes back the last edit; a bad edit is refused with the core's message.
  await page.locator('#ed-undo').click();
  expect((await page.evaluate(() => window.dffp.lab.scenario())).drones[2]!.land).toBe(true);
  await page.locator('#editor tr[data-drone="0"] input[type=radio]').check();
  await page.locator('#ed-remove-point-1').click();
  await expect(page.locator('#error')).toContainText('editor: scenario: drones[0].route: needs at least 2 points');
  s = await page.evaluate(() => window.dffp.lab.scenario());
  expect(s.drones[0]!.route).toHaveLength(2);
  // Saved as JSON, it runs on the command line to the same report as in the page.
  const saved = await downloadText(page, () => page.locator('#ed-save').click());
  expect(saved.name).toBe('CR90-edited.json');
  const file = tmpPath('edited.json');
  writeFileSync(file, saved.text);
  const want = cli(['run', '--scenario', file, '--protocol', 'dffp', '--json']);
  expect(await page.evaluate((s) => window.dffp.run({ scenario: s, protocol: 'dffp' }), JSON.parse(saved.text))).toEqual(want);
  expect((await reportsAtEnd(page))[1]).toEqual(want);
  // The Export menu's scenario file is the same text.
  await page.locator('#export-menu summary').click();
  expect((await downloadText(page, () => page.locator('#export-scenario').click())).text).toBe(saved.text);
});

test('presets: a ring swapping places, a 4-way crossing, a stream overtaking a slow drone', async ({ page }) => {
  await open(page, './');
  await page.getByRole('button', { name: 'Edit scenario' }).click();
  await page.locator('#ed-ring-n').fill('6');
  await page.locator('#ed-ring').click();
  let s = await page.evaluate(() => window.dffp.lab.scenario());
  expect(s.drones).toHaveLength(6);
  for (const d of s.drones) {
    expect(d.route[1]![0]).toBeCloseTo(-d.route[0]![0], 6);
    expect(d.route[1]![1]).toBeCloseTo(-d.route[0]![1], 6);
  }
  await page.locator('#ed-crossing').click();
  s = await page.evaluate(() => window.dffp.lab.scenario());
  expect(s.drones.map((d) => d.id)).toEqual(['north', 'east', 'south', 'west']);
  await page.locator('#ed-stream-n').fill('2');
  await page.locator('#ed-overtake').click();
  s = await page.evaluate(() => window.dffp.lab.scenario());
  expect(s.drones.map((d) => [d.id, d.avoids])).toEqual([['slow', false], ['s1', true], ['s2', true]]);
  // Every preset flies to the end, in the page as on the command line.
  const r = await reportsAtEnd(page);
  expect(r[1]!.completed).toBe(true);
  const file = tmpPath('overtake.json');
  writeFileSync(file, JSON.stringify(s));
  expect(r[1]).toEqual(cli(['run', '--scenario', file, '--json']));
  // The slow drone is slow: about half the speed cap.
  expect(r[0]!.drones[0]!.time_s!).toBeGreaterThan(150);
});

test('a .kml or .json file dropped anywhere on the page opens it', async ({ page }) => {
  const problems = await open(page, './');
  const drop = (name: string, text: string, target: string) =>
    page.evaluate(([name, text, target]) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], name));
      const el = document.querySelector(target)!;
      el.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
      el.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, [name, text, target] as const);
  await drop('headon.kml', readFileSync(resolve(root, 'src/scenario/ardusim/headon.kml'), 'utf8'), '#chart');
  await expect.poll(() => page.evaluate(() => window.dffp.lab.scenario().name)).toBe('HO');
  const json = JSON.stringify({ drones: [{ id: 'solo', route: [[0, 0, 40], [100, 0, 40]] }] });
  await drop('solo-flight.json', json, 'header');
  await expect.poll(() => page.evaluate(() => window.dffp.lab.scenario().name)).toBe('solo-flight');
  await drop('bad.json', '{"drones": [{"id": "x"}]}', 'canvas');
  await expect(page.locator('#error')).toContainText('bad.json: drones[0]: missing field `route`');
  expect(problems).toEqual([]);
});

test('a PNG of both panes', async ({ page }) => {
  await open(page, './?scenario=SD45');
  await page.locator('#export-menu summary').click();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator('#export-png').click()]);
  expect(dl.suggestedFilename()).toBe('SD45.png');
  const png = readFileSync((await dl.path())!);
  expect([...png.subarray(1, 4)].map((c) => String.fromCharCode(c)).join('')).toBe('PNG');
  const width = png.readUInt32BE(16), height = png.readUInt32BE(20);
  const c = await page.evaluate(() => Array.from(document.querySelectorAll('canvas'), (c) => [c.width, c.height]));
  expect(width).toBe(c[0]![0]! + c[1]![0]! + 8);
  expect(height).toBe(Math.max(c[0]![1]!, c[1]![1]!));
});
