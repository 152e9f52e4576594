// Be the arm: a student plays an episode with the keyboard alone, and the page scores it as the
// core does. The ring around G5 is recognised as the shortest tour and set beside the learner's
// greedy tour from the exported result; a detour's distance equals the core's play_moves (run
// under Node from the same wasm) and an independent sum of the cells' distances; the step limit
// ends an episode; a change of the settings ends a game on the old table. Screenshots go to
// /tmp/qsd-shots/.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { launch, openLab } from './harness.mjs';
import { loadCore } from './core-node.mjs';

const SHOTS = '/tmp/qsd-shots';
const HASH = 'preset=paper-3x3&scale=0.1&runs=20&seed=7';

let env;
let core;
before(async () => {
  env = await launch();
  core = await loadCore();
  await mkdir(SHOTS, { recursive: true });
});
after(async () => { await env?.close(); });

const settled = (page) => page.evaluate(() => window.qsdLab.settled());

/** Clean the cells (0-based) in order, each from the keyboard: focus its button, press Enter. */
async function playCells(page, cells) {
  for (const g of cells) {
    const before = await page.evaluate(() => window.qsdLab.play?.played?.moves.length ?? 0);
    await page.getByRole('button', { name: new RegExp(`^Clean G${g + 1}\\b`) }).focus();
    await page.keyboard.press('Enter');
    await page.waitForFunction((n) => (window.qsdLab.play?.played?.moves.length ?? 0) === n, before + 1);
  }
  await settled(page);
}

/** Euclidean distance in cells between two cells of a 3-column table, as the learner's f32 table holds it. */
const cellDistance = (a, b) => Math.fround(Math.hypot((a % 3) - (b % 3), Math.floor(a / 3) - Math.floor(b / 3)));

test('the ring around the object is the shortest tour, set beside the learner’s greedy tour', async () => {
  const { page, errors } = await openLab(env, HASH);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await settled(page);
  const greedy = JSON.parse(await page.evaluate(() => window.qsdLab.lastResultJson)).greedy;
  await page.getByRole('button', { name: 'Be the arm' }).click();
  await settled(page);
  const ring = [0, 1, 2, 5, 8, 7, 6, 3];
  await playCells(page, ring);
  const played = await page.evaluate(() => window.qsdLab.play.played);
  assert.equal(played.terminated, true);
  assert.equal(played.shortest, true, 'the ring is the shortest tour');
  assert.equal(played.distance, 7);
  const text = await page.locator('#play-result').textContent();
  assert.match(text, /your tour 7\.00 in 8 moves/);
  assert.match(text, /That is the shortest tour there is!/);
  const learner = greedy.terminated ? `${Number(greedy.sequence_distance).toFixed(2)} in ${greedy.sequence.length} moves` : 'does not clean the table';
  assert.ok(text.includes(learner), `the learner's tour from the result's greedy (${learner}): ${text}`);
  assert.equal(await page.locator('#play-rows tr').count(), 8, 'one row per move');
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.locator('#panel-play').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${SHOTS}/be-the-arm-1280.png` });
  await page.setViewportSize({ width: 390, height: 844 });
  await page.locator('#play-result').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${SHOTS}/be-the-arm-390.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a detour is scored as the core scores it: an object, a repeat, each move’s distance', async () => {
  const { page, errors } = await openLab(env, HASH);
  await page.getByRole('button', { name: 'Be the arm' }).click();
  await settled(page);
  const cells = [0, 4, 2, 0, 8];
  await playCells(page, cells);
  const played = await page.evaluate(() => window.qsdLab.play.played);
  const config = await page.evaluate(() => window.qsdLab.config);
  const native = core.qsd.play_moves(config, Uint32Array.from(cells));
  assert.deepEqual(played, JSON.parse(JSON.stringify(native)), 'the page shows the core’s own scoring');
  assert.deepEqual(played.moves.map((m) => m.outcome), ['cleaned', 'object', 'cleaned', 'repeat', 'cleaned']);
  let sum = 0;
  for (let i = 1; i < cells.length; i += 1) sum += cellDistance(cells[i - 1], cells[i]);
  assert.ok(Math.abs(played.distance - sum) < 1e-9, `distance ${played.distance} = the cells' distances ${sum}`);
  const rows = await page.locator('#play-rows tr').allTextContents();
  assert.match(rows[1], /G5.*object.*−1\.00/, 'the object move is named');
  assert.match(await page.locator('#play-now').textContent(), new RegExp(`5 moves so far: reward ${played.reward.toFixed(2)}, distance ${played.distance.toFixed(2)}`));
  // Take back a move: the core scores the shorter list.
  await page.getByRole('button', { name: 'Take back a move' }).click();
  await page.waitForFunction(() => window.qsdLab.play.played.moves.length === 4);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the step limit ends the episode; new settings end a game on the old table', async () => {
  const { page, errors } = await openLab(env, HASH);
  await page.getByRole('button', { name: 'Be the arm' }).click();
  await settled(page);
  await playCells(page, Array(10).fill(0)); // paper-3x3 allows 10 moves
  const played = await page.evaluate(() => window.qsdLab.play.played);
  assert.equal(played.truncated, true);
  assert.match(await page.locator('#play-result').textContent(), /The step limit ended your episode after 10 moves/);
  // An eleventh move is refused by the page, the game unchanged.
  await page.getByRole('button', { name: /^Clean G2/ }).click({ force: true }); // aria-disabled: it says why
  await settled(page);
  assert.equal(await page.evaluate(() => window.qsdLab.play.played.moves.length), 10);
  // The preset switch to 4x4: the 3x3 game is over, its board hidden.
  await page.getByLabel('Preset').selectOption('paper-4x4');
  await settled(page);
  assert.equal(await page.evaluate(() => window.qsdLab.play), null);
  assert.equal(await page.locator('#play-board').isHidden(), true);
  await page.getByRole('button', { name: 'Be the arm' }).click();
  await settled(page);
  assert.equal(await page.getByRole('button', { name: /^Clean G/ }).count(), 16, 'a 4x4 board');
  assert.deepEqual(errors, []);
  await page.close();
});
