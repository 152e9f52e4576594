// Learning spreads: the scrubber over the inspected run's episodes. Moved with the keyboard
// and typed into, it shows Q(start state, ·) equal bit for bit (as f32) to the native CLI's
// Q-table of that run trained for that many episodes (`qsd train --episodes k --save-q --run
// r`), the heat map's "seen N of M states" from the core's counts, a refusal of a bad episode
// naming the field and its range, and no axe violation. A 4×4 run is scrubbed to its end (the
// time printed, never asserted). Screenshots go to /tmp/h-scrub-*.png.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtemp, readFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch, openLab, qsd } from './harness.mjs';

let env;
let dir;
before(async () => {
  env = await launch();
  dir = await mkdtemp(join(tmpdir(), 'qsd-scrub-'));
});
after(async () => { await env?.close(); });

const settled = (page) => page.evaluate(() => window.qsdLab.settled());

/** Q(start state, ·) of run `run` after `episodes` episodes, from the native CLI's Q-table file. */
function nativeStartRow(settings, run, episodes) {
  const file = join(dir, `q-${run}-${episodes}.json`);
  const args = ['train', ...Object.entries({ ...settings, episodes: String(episodes) }).flatMap(([k, v]) => [`--${k}`, v]), '--run', String(run), '--save-q', file, '--format', 'json'];
  qsd(args);
  return readFile(file, 'utf8').then((text) => {
    const q = JSON.parse(text);
    const start = q.rows.find((r) => /^[0-]+$/.test(r.state) && r.arm === undefined);
    return { q: start.q.map((v) => Math.fround(v)), moves: q.moves };
  });
}

/** The scrubber is at episode `k` and its answer is in. */
async function shownAt(page, k) {
  await page.waitForFunction((n) => window.qsdLab.spread.episode === n && window.qsdLab.spread.answer?.episode === n, k);
  await settled(page);
  return page.evaluate(() => window.qsdLab.spread.answer);
}

/** axe-core's WCAG 2.2 AA violations in the page as it is now (as lesson.test.mjs runs it). */
async function violations(page) {
  await page.addScriptTag({ content: await readFile(new URL('../../node_modules/axe-core/axe.min.js', import.meta.url), 'utf8') });
  return page.evaluate(async () => {
    const result = await window.axe.run(document, { runOnly: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'] });
    return result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).slice(0, 4).join(', ')}`);
  });
}

const SETTINGS = { preset: 'paper-3x3', scale: '0.1', runs: '20', seed: '7' };

test('the scrubber shows the native run’s Q(start state, ·) after episode k, moved by keyboard and typed', async () => {
  const { page, errors } = await openLab(env, new URLSearchParams(SETTINGS).toString());
  await page.getByLabel('Run to inspect').fill('8');
  await page.getByLabel('Run to inspect').press('Enter');
  const box = page.getByLabel('After episode, as a number');
  await box.fill('40');
  await box.press('Enter');
  const at40 = await shownAt(page, 40);
  assert.equal(at40.run, 7, 'the page’s run 8 is the core’s run 7');
  const native = await nativeStartRow(SETTINGS, 7, 40);
  assert.deepEqual(at40.row, native.q, 'Q(start state, ·) after 40 episodes, bit for bit');
  assert.ok(at40.row.some((v) => v !== 0), 'something is learned after 40 episodes');
  assert.equal(at40.moves, native.moves, 'the moves taken in 40 episodes');
  // The table on the page shows those values (3 decimals, G1 first).
  const cells = await page.locator('#spread-q-body td').allTextContents();
  assert.equal(cells.length, 9);
  at40.row.forEach((v, g) => {
    if (g === 4) return assert.match(cells[g], /^G5: object/);
    const shown = v.toFixed(3).replace('-', '−');
    assert.ok(cells[g].startsWith(`G${g + 1}: ${shown === '−0.000' ? '0.000' : shown}`), `${cells[g]} shows ${v}`);
  });
  const summary = await page.locator('#spread-summary').textContent();
  assert.match(summary, new RegExp(`seen ${at40.seen} of 256 states`));
  assert.ok(at40.seen > 1 && at40.seen < 256, `${at40.seen} states seen`);
  assert.equal(at40.levels.flatMap((l) => l.visits).reduce((a, b) => a + b, 0), at40.moves, 'every visit is a move');
  assert.match(await page.locator('#spread-why').textContent(), new RegExp(`^${256 - at40.seen} states have never been visited`));

  // The keyboard: one episode on, then Home (before any learning) and End (the run's last).
  const range = page.getByRole('slider', { name: 'After episode' });
  await range.focus();
  await page.keyboard.press('ArrowRight');
  const at41 = await shownAt(page, 41);
  assert.equal(await box.inputValue(), '41', 'the number follows the slider');
  assert.ok(at41.moves > at40.moves);
  await page.keyboard.press('Home');
  const at0 = await shownAt(page, 0);
  assert.ok(at0.row.every((v) => v === 0) && at0.seen === 0, 'before any learning every value is 0');
  assert.match(await page.locator('#spread-summary').textContent(), /before its first episode/);
  await page.keyboard.press('End');
  const last = await shownAt(page, 100);
  assert.deepEqual(last.row, (await nativeStartRow(SETTINGS, 7, 100)).q, 'after the last episode: the trained run');
  assert.match(await page.locator('#spread-tour').textContent(), /^Greedy tour of run 8 after episode 100/);

  // A bad episode: a visible one-line error naming the field and its range; the shown one stays.
  await box.fill('500');
  await box.press('Enter');
  await page.locator('#e-spread').waitFor({ state: 'visible' });
  assert.match(await page.locator('#e-spread').textContent(), /^After episode: must be a whole number 0 to 100/);
  assert.equal((await page.evaluate(() => window.qsdLab.spread.answer)).episode, 100);
  await box.fill('60');
  await box.press('Enter');
  await shownAt(page, 60);
  assert.equal(await page.locator('#e-spread').isHidden(), true, 'the error goes once the episode is good');

  // Another run picked: the scrubber follows it at the same episode.
  await page.getByLabel('Run to inspect').fill('3');
  await page.getByLabel('Run to inspect').press('Enter');
  await page.waitForFunction(() => window.qsdLab.spread.answer?.run === 2);
  await settled(page);
  const run3 = await page.evaluate(() => window.qsdLab.spread.answer);
  assert.deepEqual(run3.row, (await nativeStartRow(SETTINGS, 2, 60)).q, 'run 3 after 60 episodes');

  for (const [width, height] of [[1280, 800], [390, 844]]) {
    await page.setViewportSize({ width, height });
    await page.locator('#spread').scrollIntoViewIfNeeded();
    await page.evaluate(() => window.qsdLab.flushViews());
    await page.screenshot({ path: `/tmp/h-scrub-3x3-${width}.png` });
    assert.deepEqual(await violations(page), [], `axe at ${width}×${height}`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('a 4×4 run scrubs to its end: 4096 states, seen counted, the native table', async () => {
  const settings = { preset: 'paper-4x4', scale: '0.1', runs: '5', seed: '3', episodes: '2000' };
  const { page, errors } = await openLab(env, new URLSearchParams(settings).toString());
  const range = page.getByRole('slider', { name: 'After episode' });
  await range.focus();
  const t0 = Date.now();
  await page.keyboard.press('End');
  await page.waitForFunction(() => window.qsdLab.spread.answer?.episode === 2000);
  const ms = Date.now() - t0;
  const last = await shownAt(page, 2000);
  console.log(`# scrubbing a 4x4 run to episode 2000 (${last.moves} moves) took ${ms} ms, key to answer`);
  assert.equal(last.states, 4096);
  assert.match(await page.locator('#spread-summary').textContent(), new RegExp(`seen ${last.seen} of 4096 states`));
  assert.equal(last.levels.length, 13, '12 free cells: 0 to 12 clean');
  assert.deepEqual(last.row, (await nativeStartRow(settings, 0, 2000)).q);
  await page.keyboard.press('PageDown');
  await page.waitForFunction(() => window.qsdLab.spread.answer?.episode < 2000);
  await settled(page);
  // Once more, the engine warm: the figure a class sees after the first scrub.
  const k = await page.evaluate(() => window.qsdLab.spread.episode);
  const t1 = Date.now();
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction((n) => window.qsdLab.spread.answer?.episode === n, k - 1);
  console.log(`# and to episode ${k - 1} again: ${Date.now() - t1} ms`);
  await settled(page);
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    await page.setViewportSize({ width, height });
    await page.locator('#spread').scrollIntoViewIfNeeded();
    await page.evaluate(() => window.qsdLab.flushViews());
    await page.screenshot({ path: `/tmp/h-scrub-4x4-${width}.png` });
  }
  assert.deepEqual(errors, []);
  await page.close();
});
