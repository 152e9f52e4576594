// The shortest cleaning tour (the core's optimum): the dashed reference line
// on the distance chart, the gap sentence after training, the tour animation,
// and Keep's labels naming the algorithm and the distance model.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('the distance chart draws the shortest tour per step (7/8 on the paper 3x3) and the gap is reported', async () => {
  const { page, errors } = await openLab(env, 'runs=30&episodes=60&scale=0.1');
  await page.waitForFunction(() => window.qsdLab.reference !== null);
  assert.equal(await page.evaluate(() => window.qsdLab.reference), 7 / 8);
  assert.equal(Number(await page.locator('#chart-distance').getAttribute('data-reference')), 7 / 8);
  assert.match(await page.locator('#reference-label').textContent(), /shortest tour \(0\.875 per step, 7\.00 in all\)/);

  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const greedy = await page.evaluate(() => JSON.parse(window.qsdLab.lastResultJson).greedy);
  assert.equal(greedy.optimal_tour_length, 7);
  const gap = page.locator('#gap-text');
  assert.equal(await gap.isVisible(), true);
  const expected = greedy.gap === null
    ? /does not clean the table.*shortest tour \(7\.00\)/
    : Math.round(greedy.gap * 100) <= 0
      ? /moves as little as the shortest tour \(7\.00\)/
      : new RegExp(`moves ${Math.round(greedy.gap * 100)}% further than the shortest tour \\(7\\.00\\)`);
  assert.match(await gap.textContent(), expected);
  assert.match(await page.getByRole('status').textContent(), /shortest tour \(7\.00\)/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the reference follows the layout: 4x4 paper layout, then none for a refused one', async () => {
  const { page } = await openLab(env, 'preset=paper-4x4');
  await page.waitForFunction(() => window.qsdLab.optimum?.key?.includes('4x4'));
  const opt = await page.evaluate(() => window.qsdLab.optimum);
  assert.equal(opt.tour.length, 12);
  assert.ok(Math.abs(await page.evaluate(() => window.qsdLab.reference) - opt.optimal_tour_length / opt.optimal_steps) < 1e-12);
  await page.evaluate(() => { location.hash = 'grid=5x5&objects=none'; });
  await page.waitForFunction(() => window.qsdLab.reference === null);
  assert.equal(await page.locator('#chart-distance').getAttribute('data-reference'), '');
  await page.close();
});

test('Show shortest tour animates the optimal tour on the table and the arm', async () => {
  const { page, errors } = await openLab(env, 'speed=20');
  await page.waitForFunction(() => window.qsdLab.optimum !== null);
  await page.getByRole('button', { name: 'Show shortest tour' }).click();
  await page.waitForFunction(() => document.getElementById('arm-canvas').dataset.kind === 'optimum');
  assert.match(await page.locator('#anim-caption').textContent(), /Shortest tour: 8 moves, distance 7\.00/);
  assert.match(await page.getByRole('status').textContent(), /G4 → G7 → G8 → G9 → G6 → G3 → G2 → G1/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('Keep labels name the algorithm and the distance model', async () => {
  const { page } = await openLab(env, 'runs=5&episodes=5&scale=0.1&algorithm=q&distance=paper-literal');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByRole('button', { name: 'Keep' }).click();
  await page.getByText('More settings').click();
  await page.getByLabel('Algorithm').selectOption('qsd');
  await page.getByLabel('Distance model').selectOption('euclidean');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByRole('button', { name: 'Keep' }).click();
  const legend = await page.locator('#legend').textContent();
  // In plain words: the rule by its name, the distance model only when it is not the default.
  assert.match(legend, /Q-learning, s = 0\.10, distance: paper, literal/);
  assert.match(legend, /Q-SD, s = 0\.10(?!, distance)/);
  assert.doesNotMatch(legend, /euclidean|qsd,/);
  await page.close();
});

test('the per-episode distance view draws the whole shortest tour (7.00) and is kept in the URL', async () => {
  const { page, errors } = await openLab(env);
  await page.waitForFunction(() => window.qsdLab.reference !== null);
  await page.getByLabel('Distance shown').selectOption('episode');
  await page.waitForFunction(() => location.hash.includes('distance-view=episode'));
  assert.equal(Number(await page.locator('#chart-distance').getAttribute('data-reference')), 7);
  assert.equal(await page.locator('#distance-title').textContent(), 'Average distance per episode');
  await page.getByLabel('Distance shown').selectOption('step');
  assert.equal(Number(await page.locator('#chart-distance').getAttribute('data-reference')), 7 / 8);
  assert.deepEqual(errors, []);
  await page.close();
});
