// Step episode trains exactly one episode round and the arm animates it:
// the arm view's drawn state (data-cell, the cell the arm is over or
// heading to) changes; the greedy policy can be shown once training is done.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const armState = (page) => page.locator('#arm-canvas').evaluate((c) => ({ cell: c.dataset.cell, yaw: c.dataset.baseYaw, tool: c.dataset.tool, kind: c.dataset.kind }));

test('Step episode advances one episode and moves the arm', async () => {
  // At 4 cells a second an episode is shown for a couple of seconds: frames enough on a loaded machine.
  const { page, errors } = await openLab(env, 'runs=10&speed=4');
  const before = await armState(page);
  assert.equal(before.cell, '', 'the arm is idle before any episode');

  // Record every cell and tool position the arm view draws, as it draws them,
  // so a slow machine (fewer frames) cannot make the animation look still.
  await page.evaluate(() => {
    const c = document.getElementById('arm-canvas');
    window.armSeen = { cells: new Set(), tools: new Set() };
    new MutationObserver(() => {
      if (c.dataset.cell !== '') window.armSeen.cells.add(c.dataset.cell);
      window.armSeen.tools.add(c.dataset.tool);
    }).observe(c, { attributes: true, attributeFilter: ['data-cell', 'data-tool'] });
  });
  await page.getByRole('button', { name: 'Step episode', exact: true }).click();
  await waitForStatus(page, 'Paused: episode 1 of 100');
  // The arm must visit more than one cell, and its tool must move.
  await page.waitForFunction(() => window.armSeen.cells.size > 1 && window.armSeen.tools.size > 1, null, { timeout: 30_000 })
    .catch(() => {});
  const seen = await page.evaluate(() => ({ cells: [...window.armSeen.cells], tools: window.armSeen.tools.size }));
  assert.ok(seen.cells.length > 1, `the arm moved between cells (saw ${seen.cells})`);
  assert.ok(seen.tools > 1, 'the tool position changed');

  await page.getByRole('button', { name: 'Step episode', exact: true }).click();
  await waitForStatus(page, 'Paused: episode 2 of 100');
  assert.equal(await page.evaluate(() => window.qsdLab.run.progress.episode), 2);
  assert.deepEqual(errors, []);
  await page.close();
});

test('Show greedy policy animates the finished result’s cleaning sequence', async () => {
  const { page } = await openLab(env, 'runs=50&speed=20');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const sequence = await page.evaluate(() => JSON.parse(window.qsdLab.lastResultJson).greedy.sequence);
  await page.getByRole('button', { name: 'Show greedy policy' }).click();
  await page.waitForFunction(() => document.getElementById('arm-canvas').dataset.kind === 'greedy');
  // At 20 cells/s the whole sequence is shown within a second or so; the arm ends on its last cell.
  await page.waitForFunction((last) => document.getElementById('arm-canvas').dataset.cell === String(last), sequence.at(-1), { timeout: 5000 });
  assert.match(await page.locator('#anim-caption').textContent(), /Greedy policy/);
  await page.close();
});
