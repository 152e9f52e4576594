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
  const { page, errors } = await openLab(env, 'runs=10&speed=20');
  const before = await armState(page);
  assert.equal(before.cell, '', 'the arm is idle before any episode');

  await page.getByRole('button', { name: 'Step episode', exact: true }).click();
  await waitForStatus(page, 'Paused: episode 1 of 100');
  await page.waitForFunction(() => document.getElementById('arm-canvas').dataset.cell !== '');
  const seen = new Set();
  const tools = new Set();
  // Sample the animation for a while: the arm must visit more than one place.
  for (let i = 0; i < 20; i++) {
    const s = await armState(page);
    seen.add(s.cell);
    tools.add(s.tool);
    await page.waitForTimeout(60);
  }
  assert.ok(seen.size > 1, `the arm moved between cells (saw ${[...seen]})`);
  assert.ok(tools.size > 1, 'the tool position changed');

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
