// The page loads cleanly: no console or page errors (page and worker), every
// documented control is reachable by its accessible name, and it says Ready.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { cp, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch, openLab, waitForStatus } from './harness.mjs';
import { startServer, WEB_ROOT } from './server.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('the page loads with no console error and names every control', async () => {
  const { page, errors } = await openLab(env);
  await waitForStatus(page, 'Ready');
  for (const label of ['Scale factor s', 'Scale factor s (exact)', 'Learning rate α', 'Discount γ', 'Exploration ε', 'Max steps', 'Episodes', 'Runs', 'Seed', 'Scales', 'Animation speed', 'Success means', 'Start cell']) {
    assert.equal(await page.getByLabel(label, { exact: true }).count(), 1, `one control labelled "${label}"`);
  }
  assert.equal(await page.getByLabel('Scale factor s', { exact: true }).getAttribute('type'), 'range');
  const preset = page.getByLabel('Preset', { exact: true });
  // The core's presets, plus a disabled "None" shown only for a link that names none.
  const choosable = preset.locator('option:not([disabled])');
  assert.deepEqual(await choosable.allTextContents(), ['Paper 3×3', 'Paper 4×4', 'Replica 3×3 (Tables III, V)', 'Replica 4×4 (Tables IV, VI)']);
  assert.deepEqual(await choosable.evaluateAll((os) => os.map((o) => o.value)), ['paper-3x3', 'paper-4x4', 'replica-3x3', 'replica-4x4']);
  // Hints state the core's ranges, with the page's own limit where it is tighter.
  assert.match(await page.locator('#h-alpha').textContent(), /\(0, 1\]/);
  assert.match(await page.locator('#h-runs').textContent(), /1 to 100000 in the page \(qsd: up to 1000000\)/);
  for (const name of ['Train', 'Pause', 'Step episode', 'Reset', 'Run sweep', 'Export JSON', 'Export CSV', 'Export figures', 'Keep', 'Show greedy policy']) {
    assert.equal(await page.getByRole('button', { name, exact: true }).count(), 1, `one button "${name}"`);
  }
  // The arm geometry came from the worker, so the arm view is drawn (not "Loading…").
  await page.waitForFunction(() => document.getElementById('arm-canvas').dataset.baseYaw !== undefined);
  // Give late errors (e.g. from the worker) a moment to surface.
  await page.waitForTimeout(300);
  assert.deepEqual(errors, []);
  await page.close();
});

test('at 1280×800 the stage and the panels stand side by side without horizontal scrolling', async () => {
  const { page } = await openLab(env);
  const { scrollWidth, clientWidth, stageRight, panelsLeft } = await page.evaluate(() => ({
    scrollWidth: document.documentElement.scrollWidth,
    clientWidth: document.documentElement.clientWidth,
    stageRight: document.getElementById('stage').getBoundingClientRect().right,
    panelsLeft: document.getElementById('panels').getBoundingClientRect().left,
  }));
  assert.ok(scrollWidth <= clientWidth, `no horizontal scroll (${scrollWidth} > ${clientWidth})`);
  assert.ok(stageRight <= panelsLeft, 'the stage on the left, the panels on the right');
  await page.close();
});

test('without the wasm build the page says so plainly, and stays usable', async () => {
  // Serve a copy of web/ without pkg/: the worker's module cannot load.
  const root = await mkdtemp(join(tmpdir(), 'qsd-web-'));
  await cp(WEB_ROOT, root, { recursive: true, filter: (src) => !src.startsWith(join(WEB_ROOT, 'pkg')) });
  const server = await startServer({ root });
  const page = await env.context.newPage();
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  try {
    await page.goto(`${server.url}#runs=10`);
    const banner = page.locator('#engine-error');
    // Three attempts (with short back-off), then a clear message and a Retry button.
    await page.waitForFunction(() => document.getElementById('engine-error-text').textContent.includes('could not be loaded'), null, { timeout: 15_000 });
    assert.equal(await banner.isVisible(), true);
    assert.equal(await page.getByRole('button', { name: 'Retry loading' }).isVisible(), true);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    assert.match(await page.locator('#status').textContent(), /still loading|not available/);
    // The link is kept as it was (only the core can read it), and nothing throws.
    await page.getByLabel('Scale factor s (exact)').fill('0.2');
    assert.equal(new URL(page.url()).hash, '#runs=10');
    assert.deepEqual(pageErrors, [], 'no uncaught exceptions in the page');
  } finally {
    await page.close();
    await server.close();
    await rm(root, { recursive: true, force: true });
  }
});
