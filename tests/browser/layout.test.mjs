// Custom tables: the layout editor (mouse, keyboard, table picture), the URL,
// the config sent to training, the arm poses, and a layout the core refuses.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, qsd, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('toggling cells puts objects in the URL and in the trained config', async () => {
  const { page, errors } = await openLab(env, 'runs=5&episodes=5');
  const g8 = page.getByRole('button', { name: 'Toggle object on G8' });
  assert.equal(await g8.getAttribute('aria-pressed'), 'false');
  await g8.click();
  assert.equal(await g8.getAttribute('aria-pressed'), 'true');
  await page.waitForFunction(() => location.hash.includes('objects=4,7'));
  // From the keyboard: focus G1, press Enter (and focus stays on it).
  await page.getByRole('button', { name: 'Toggle object on G1' }).focus();
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => location.hash.includes('objects=0,4,7'));
  assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Toggle object on G1');
  // Clicking the middle of the table picture toggles G5 (the paper's object) off.
  await page.locator('#table-canvas').click();
  await page.waitForFunction(() => location.hash.includes('objects=0,7'));

  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  assert.deepEqual(await page.evaluate(() => window.qsdLab.lastTrainConfig.objects), [0, 7]);
  assert.deepEqual(JSON.parse(await page.evaluate(() => window.qsdLab.lastResultJson)).config.objects, [0, 7]);
  // The shortest tour was recomputed for the new layout (7 free cells).
  assert.equal(await page.evaluate(() => window.qsdLab.optimum.tour.length), 7);
  assert.deepEqual(errors, []);
  await page.close();
});

test('Rows and Columns change the grid, its cell buttons and the arm poses; the preset restores the paper layout', async () => {
  const { page, errors } = await openLab(env);
  await page.waitForFunction(() => window.qsdLab.armPoseCount === 9);
  await page.getByLabel('Rows', { exact: true }).selectOption('2');
  await page.getByLabel('Columns', { exact: true }).selectOption('5');
  await page.waitForFunction(() => window.qsdLab.armPoseCount === 10);
  assert.ok((await page.evaluate(() => location.hash)).includes('grid=2x5'));
  assert.equal(await page.locator('#cell-editor button').count(), 10);
  await page.getByLabel('Columns', { exact: true }).selectOption('6');
  await page.getByLabel('Rows', { exact: true }).selectOption('6');
  await page.waitForFunction(() => window.qsdLab.armPoseCount === 36);
  await page.getByLabel('Preset').selectOption('paper-4x4');
  await page.waitForFunction(() => window.qsdLab.armPoseCount === 16);
  assert.deepEqual(await page.evaluate(() => window.qsdLab.state.objects), [5, 6, 9, 10]);
  assert.equal(await page.getByLabel('Rows', { exact: true }).inputValue(), '4');
  assert.equal(await page.getByRole('button', { name: 'Toggle object on G6' }).getAttribute('aria-pressed'), 'true');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a 5x5 all-free layout shows the core’s size message by the editor and Train is refused', async () => {
  const { page, errors } = await openLab(env, 'grid=5x5&objects=none');
  const message = page.locator('#layout-error');
  await message.waitFor({ state: 'visible' });
  assert.match(await message.textContent(), /grid: .*5x5.*25 free cells.*GiB.*32 MiB/);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.locator('#run-error').waitFor({ state: 'visible' });
  assert.match(await page.locator('#run-error').textContent(), /refuses these settings: grid:/);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'f-rows', 'focus goes to the layout editor');
  assert.equal(await page.evaluate(() => window.qsdLab.run.status), 'idle');
  assert.equal(await page.evaluate(() => window.qsdLab.lastTrainConfig), null);
  // Every cell an object: refused too, and the page still answers.
  await page.evaluate(() => { location.hash = 'grid=2x2&objects=0,1,2,3'; });
  await page.waitForFunction(() => document.getElementById('layout-error').textContent.includes('objects'));
  assert.equal(await page.evaluate(() => 1 + 1), 2);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a custom table trains and exports exactly what `qsd train` prints for it', async () => {
  const { page, errors } = await openLab(env, 'grid=2x4&objects=1&runs=30&episodes=40&scale=0.1');
  await page.waitForFunction(() => window.qsdLab.armPoseCount === 8);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Export JSON' }).click(),
  ]);
  const { readFile } = await import('node:fs/promises');
  const text = await readFile(await download.path(), 'utf8');
  const cli = qsd(['train', '--grid', '2x4', '--objects', '1', '--runs', '30', '--episodes', '40', '--scale', '0.1', '--format', 'json']);
  assert.ok(text.trimEnd() === cli.trimEnd(), 'the custom-table JSON equals the CLI output');
  assert.deepEqual(errors, []);
  await page.close();
});
