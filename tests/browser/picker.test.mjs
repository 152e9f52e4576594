// Inside the learner, any state and the greedy tour: the state picker (keyboard alone, and
// click / shift+click on the table) shows the core's own row() for the picked state, in the
// screen readers' table as on the picture; Live state goes back; the greedy tour is drawn
// with one number per step of the core's greedy_tour(), each inside the cell that step
// chooses, also for a loaded Q-table (LoadedQ.play) and a 6×6 table on a phone.
// Screenshots go to /tmp/picker-shots/.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch, openLab } from './harness.mjs';
import { loadCore } from './core-node.mjs';
import { greedyCells } from '../../web/js/views/q-values.js';
import { badgeRadius } from '../../web/js/views/tour-path.js';
import { cellName, q3 } from '../../web/js/views/update-text.js';

const SHOTS = '/tmp/picker-shots';
const AWARE = { preset: 'paper-3x3', scale: '0.1', runs: '20', seed: '7', algorithm: 'aware' };
const QSD = { preset: 'paper-3x3', scale: '0.1', runs: '20', seed: '7' };
const SIX = 'preset=paper-3x3&grid=6x6&objects=0%2C1%2C3%2C5%2C6%2C8%2C10%2C13%2C15%2C17%2C18%2C20%2C22%2C25%2C27%2C29%2C30%2C32%2C34&max-steps=40&runs=5&seed=7&scale=0.1';
const hashOf = (s) => new URLSearchParams(s).toString();

let env;
let core;
before(async () => {
  env = await launch();
  core = await loadCore();
  await mkdir(SHOTS, { recursive: true });
});
after(async () => { await env?.close(); });

/** The core's config for page settings. */
async function configOf(settings) {
  return (await core.resolve(Object.entries(settings))).config;
}

/** The screen readers' table as [{cell, kind, value, highest}], G1 first. */
async function accessibleRow(page) {
  const cells = await page.locator('#q-table td').allTextContents();
  return cells.map((text) => {
    const m = text.match(/^G(\d+) \((object|clean|not clean)\): (−?\d+\.\d{3})( \(highest)?/);
    assert.ok(m, `a Q-table cell reads "G…(kind): value": ${text}`);
    return { cell: Number(m[1]) - 1, kind: m[2], value: m[3], highest: Boolean(m[4]) };
  });
}

/** The page's accessible table is the core's row: each value to 3 decimals, the greedy cells, each cell's kind. */
async function assertShowsRow(page, state, row, what) {
  const shown = await accessibleRow(page);
  const greedy = new Set(greedyCells(row));
  const kinds = { '-': 'object', 1: 'clean', 0: 'not clean' };
  assert.deepEqual(shown, row.map((v, g) => ({ cell: g, kind: kinds[state[g]], value: q3(v), highest: greedy.has(g) })), what);
  assert.deepEqual(await page.evaluate(() => window.qsdLab.tableInspect.values), row, `${what}: the picture's values`);
}

const waitPick = (page, state, arm) => page.waitForFunction(
  ([s, a]) => window.qsdLab.tableInspect?.state === s && window.qsdLab.tableInspect.arm === a && window.qsdLab.tableInspect.chosen === null,
  [state, arm],
);

/** Press a key `n` times outside any text box, waiting for each answer (episodes in the inspector). */
async function episodes(page, n) {
  for (let i = 1; i <= n; i++) {
    await page.locator('body').press('e');
    await page.waitForFunction((k) => window.qsdLab.inspect?.position.episode === k + 1 && window.qsdLab.inspect.position.step === 0, i);
  }
}

/** Turn picking on and wait until the picker shows (its buttons built for the shown table). */
async function startPicking(page) {
  await page.getByRole('checkbox', { name: 'Pick a state' }).check();
  await page.waitForFunction(() => window.qsdLab.pick && !document.getElementById('state-picker').hidden);
}

test('keyboard alone: pick a state and the arm (aware) and see the core’s row for them, in the table for screen readers', async () => {
  const config = await configOf(AWARE);
  const { page, errors } = await openLab(env, hashOf(AWARE));
  const ins = new core.qsd.Inspector(config, 0);
  ins.finish();
  await page.getByLabel('Show Q-values').focus();
  await page.keyboard.press('Space');
  // On past Step move, Back and To end of episode to Finish this run; then Pick a state.
  for (let i = 0; i < 4; i++) await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'finish-run');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.qsdLab.inspect?.position.finished && window.qsdLab.tableInspect?.values);
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'pick-state');
  await page.keyboard.press('Space');
  await page.waitForFunction(() => window.qsdLab.pick && !document.getElementById('state-picker').hidden);
  const start = await page.evaluate(() => window.qsdLab.pick);
  const last = ins.records(1)[0];
  assert.deepEqual(start, { state: last.state, arm: last.arm ?? null }, 'picking starts from the state shown (the last move’s S)');

  // Tab into the cells (Show greedy tour comes between) and set G1 clean, every other cell not:
  // Enter or Space on a cell flips it; G5 holds an object, so its button takes no focus.
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  const target = '1000-0000';
  let state = start.state;
  for (const g of [0, 1, 2, 3, 5, 6, 7, 8]) {
    assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), `${cellName(g)} clean`);
    if (state[g] !== target[g]) {
      await page.keyboard.press(g % 2 ? 'Space' : 'Enter');
      state = `${state.slice(0, g)}${target[g]}${state.slice(g + 1)}`;
      await waitPick(page, state, start.arm);
    }
    await page.keyboard.press('Tab');
  }
  assert.equal(state, target);
  assert.equal(await page.getByRole('button', { name: 'G1 clean' }).getAttribute('aria-pressed'), 'true');
  assert.equal(await page.getByRole('button', { name: 'G2 clean' }).getAttribute('aria-pressed'), 'false');

  // The arm, in the Arm over list: not moved yet, then over G1.
  assert.equal(await page.evaluate(() => document.activeElement.id), 'pick-arm');
  await page.keyboard.press('Home');
  await waitPick(page, state, null);
  const notMoved = Array.from(ins.row(state, undefined));
  await assertShowsRow(page, state, notMoved, 'G1 clean, the arm not moved yet');
  // The run never starts an episode with G1 clean, so that row is untouched, and the caption says so.
  assert.ok(notMoved.every((v) => v === 0));
  assert.match(await page.locator('#anim-caption').textContent(), /every value still 0: nothing learned for this state yet/);
  await page.keyboard.press('ArrowDown');
  await waitPick(page, state, 0);
  const overG1 = Array.from(ins.row(state, 0));
  assert.notDeepEqual(overG1, notMoved, 'for aware the arm’s cell changes the row (else this test shows nothing)');
  await assertShowsRow(page, state, overG1, 'G1 clean, the arm over G1');
  assert.match(await page.locator('#q-table-caption').textContent(), /picked state S with G1 clean, the arm over G1/);
  assert.match(await page.locator('#h-pick-arm').textContent(), /aware rule learns a row for each arm cell/);
  assert.match(await page.locator('#anim-caption').textContent(), /picked state S with G1 clean, the arm over G1$/);
  await page.locator('.inspector').screenshot({ path: `${SHOTS}/picker-keyboard-panel-1280.png` });
  await page.locator('.scene').screenshot({ path: `${SHOTS}/picker-keyboard-scene-1280.png` });

  // Live state, from the keyboard: back to the last move's state.
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'pick-live');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.qsdLab.pick === null && document.getElementById('state-picker').hidden);
  await page.waitForFunction((s) => window.qsdLab.tableInspect?.state === s && window.qsdLab.tableInspect.chosen !== null, last.state);
  assert.equal(await page.getByRole('checkbox', { name: 'Pick a state' }).isChecked(), false);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'pick-state', 'the focus stays near (not lost with the hidden picker)');
  ins.free();
  assert.deepEqual(errors, []);
  await page.close();
});

test('click and shift+click on the table pick a state; it stays picked while stepping, its values the core’s after each move', async () => {
  const config = await configOf(QSD);
  const { page, errors } = await openLab(env, hashOf(QSD));
  await episodes(page, 3);
  const ins = new core.qsd.Inspector(config, 0);
  for (let i = 0; i < 3; i++) ins.step_episode();
  await page.getByLabel('Show Q-values').check();
  await startPicking(page);
  const objects = await page.evaluate(() => window.qsdLab.state.objects.length);
  const start = await page.evaluate(() => window.qsdLab.pick);
  const canvas = page.locator('#table-canvas');
  assert.match(await canvas.getAttribute('aria-label'), /Click a free cell to mark it clean or not clean; shift\+click puts the arm/);
  const centre = (g) => page.evaluate((c) => window.qsdLab.cellCentre(c), g);
  // Clean G1 and G9 exactly, the rest not, by clicks; then the arm over G3 by shift+click.
  let expected = start.state;
  for (let g = 0; g < 9; g++) {
    const want = g === 0 || g === 8 ? '1' : '0';
    if (expected[g] === '-' || expected[g] === want) continue;
    await canvas.click({ position: await centre(g) });
    expected = `${expected.slice(0, g)}${want}${expected.slice(g + 1)}`;
    await waitPick(page, expected, start.arm);
  }
  assert.equal(expected, '1000-0001');
  await canvas.click({ position: await centre(2), modifiers: ['Shift'] });
  await waitPick(page, expected, 2);
  // A click on the object cell changes nothing (and does not toggle the layout's object either).
  await canvas.click({ position: await centre(4) });
  await page.waitForTimeout(150);
  assert.deepEqual(await page.evaluate(() => window.qsdLab.pick), { state: '1000-0001', arm: 2 });
  assert.equal(await page.evaluate(() => window.qsdLab.state.objects.length), objects, 'the layout is unchanged');
  await assertShowsRow(page, expected, Array.from(ins.row(expected, 2)), 'the clicked state');
  assert.match(await page.locator('#h-pick-arm').textContent(), /qsd rule learns one row per state/);
  // qsd ignores the arm: the same row wherever it is.
  assert.deepEqual(Array.from(ins.row(expected, 2)), Array.from(ins.row(expected, 7)));

  // Step on: the picked state stays, with the values learned since.
  for (let m = 1; m <= 12; m++) {
    await page.locator('body').press('m');
    ins.step_move();
    await page.waitForFunction((n) => window.qsdLab.inspect?.position.moves === n, Number(ins.position().moves));
  }
  await waitPick(page, expected, 2);
  await assertShowsRow(page, expected, Array.from(ins.row(expected, 2)), 'after 12 more moves');
  assert.match(await page.locator('#u-move').textContent(), new RegExp(`move ${ins.records(1)[0].step}:`), 'the update panel follows the live move');
  // The greedy tour starts at the start state: over a picked state it is not drawn, and the
  // sentence says so (a start state's path under another state's values would mislead).
  await page.getByLabel('Show greedy tour').check();
  await page.waitForFunction(() => /not drawn over a picked state/.test(document.getElementById('tour-text').textContent));
  assert.equal(await page.evaluate(() => window.qsdLab.tourDrawn), null, 'no tour drawn over the picked state');
  await page.locator('.scene').screenshot({ path: `${SHOTS}/picker-clicked-tour-1280.png` });
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  await page.locator('.scene').screenshot({ path: `${SHOTS}/picker-clicked-tour-390.png` });
  await page.locator('.inspector').screenshot({ path: `${SHOTS}/picker-panel-390.png` });
  // Every picker button is a 44 px touch target on a phone, and nothing scrolls sideways.
  const small = await page.evaluate(() => [...document.querySelectorAll('#state-picker button, #state-picker select, #pick-state, #show-tour')]
    .map((e) => {
      // A checkbox's target is the box and its label together (as the phone test measures).
      const r = e.getBoundingClientRect();
      const label = e.type === 'checkbox' ? document.querySelector(`label[for="${e.id}"]`).getBoundingClientRect() : r;
      return { id: e.id || e.getAttribute('aria-label'), w: Math.max(r.right, label.right) - Math.min(r.left, label.left), h: Math.max(r.bottom, label.bottom) - Math.min(r.top, label.top) };
    })
    .filter((t) => t.w < 44 || t.h < 44));
  assert.deepEqual(small, [], 'picker targets under 44 px');
  assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth), 'no sideways scrolling at 390 px');
  ins.free();
  assert.deepEqual(errors, []);
  await page.close();
});

/** The drawn tour's places, each step's cell read back from the picture. */
async function drawnTour(page) {
  return page.evaluate(() => ({
    count: Number(document.getElementById('table-canvas').dataset.tourSteps),
    cells: window.qsdLab.tourDrawn.map((p) => window.qsdLab.cellAt(p.x, p.y)),
    steps: window.qsdLab.tourDrawn,
    size: window.qsdLab.cellSize,
  }));
}

/** Numbered badges at one cell do not sit on each other (folded steps share their "+n"). */
function assertApart(steps, size) {
  const r = badgeRadius(size);
  for (const a of steps) {
    for (const b of steps) {
      if (a.step < b.step && a.cell === b.cell && (a.x !== b.x || a.y !== b.y)) {
        assert.ok(Math.hypot(a.x - b.x, a.y - b.y) >= 2 * r, `steps ${a.step} and ${b.step} apart in ${cellName(a.cell)}`);
      }
    }
  }
}

test('Show greedy tour draws the core’s greedy tour: one number per step, each in its cell, the sentence in words', async () => {
  const config = await configOf(QSD);
  const { page, errors } = await openLab(env, hashOf(QSD));
  // One move in: the table is nearly untrained, so the greedy tour meets ties, repeats and the object.
  await page.getByRole('button', { name: 'Step move', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.inspect?.position.moves === 1);
  await page.locator('body').press('t');
  await page.waitForFunction(() => document.getElementById('show-tour').checked && window.qsdLab.tourDrawn);
  const ins = new core.qsd.Inspector(config, 0);
  ins.step_move();
  let tour = ins.greedy_tour();
  let seq = Array.from(tour.sequence);
  let drawn = await drawnTour(page);
  assert.equal(drawn.count, seq.length, 'as many numbers as the core’s tour has steps');
  assert.deepEqual(drawn.cells, seq, 'each number inside the cell its step chooses');
  assert.ok(new Set(seq).size < seq.length, 'this tour repeats cells (else the test shows nothing about repeats)');
  assertApart(drawn.steps, drawn.size);
  const text = await page.locator('#tour-text').textContent();
  assert.ok(text.includes(seq.map(cellName).join(' → ')), `the sentence lists the core’s tour: ${text}`);
  assert.match(text, tour.terminated ? /it cleans the table/ : /does not clean the table/);
  assert.match(await page.locator('#table-note').textContent(), /numbered badges are the greedy tour/);
  await page.locator('.scene').screenshot({ path: `${SHOTS}/tour-untrained-1280.png` });

  // Trained to the end, with Q-values: the tour of the learned table.
  await page.getByRole('button', { name: 'Finish this run' }).click();
  await page.waitForFunction(() => window.qsdLab.inspect?.position.finished);
  await page.getByLabel('Show Q-values').check();
  await page.waitForFunction(() => window.qsdLab.tableInspect?.values);
  ins.finish();
  tour = ins.greedy_tour();
  seq = Array.from(tour.sequence);
  drawn = await drawnTour(page);
  assert.deepEqual(await page.evaluate(() => window.qsdLab.inspect.greedy.sequence), seq);
  assert.equal(drawn.count, seq.length);
  assert.deepEqual(drawn.cells, seq);
  await page.locator('.scene').screenshot({ path: `${SHOTS}/tour-trained-1280.png` });
  await page.locator('.inspector').screenshot({ path: `${SHOTS}/tour-trained-panel-1280.png` });
  await page.setViewportSize({ width: 390, height: 844 });
  // The table is drawn again at the phone's size (whenever the resize reaches it): the same tour.
  await page.waitForFunction((cells) => JSON.stringify(window.qsdLab.tourDrawn.map((p) => window.qsdLab.cellAt(p.x, p.y))) === JSON.stringify(cells), seq)
    .catch(() => {});
  drawn = await drawnTour(page);
  assert.deepEqual(drawn.cells, seq, 'on a phone too');
  await page.locator('.scene').screenshot({ path: `${SHOTS}/tour-trained-390.png` });

  // Off again: no tour, no sentence.
  await page.getByLabel('Show greedy tour').uncheck();
  await page.waitForFunction(() => !window.qsdLab.tourDrawn && document.getElementById('tour-text').hidden);
  assert.equal(await page.evaluate(() => document.getElementById('table-canvas').dataset.tourSteps), undefined);
  ins.free();
  assert.deepEqual(errors, []);
  await page.close();
});

test('a start cell: badge 0 there, the first move’s arrow from it, and the sentence says so', async () => {
  const settings = { ...QSD, start: '2' };
  const config = await configOf(settings);
  assert.equal(config.start, 2);
  const ins = new core.qsd.Inspector(config, 0);
  ins.finish();
  const seq = Array.from(ins.greedy_tour().sequence);
  ins.free();
  const { page, errors } = await openLab(env, hashOf(settings));
  await page.getByRole('button', { name: 'Finish this run' }).click();
  await page.waitForFunction(() => window.qsdLab.inspect?.position.finished);
  await page.getByLabel('Show greedy tour').check();
  await page.waitForFunction(() => window.qsdLab.tourDrawn);
  const drawn = await drawnTour(page);
  assert.deepEqual(drawn.cells, seq);
  const zero = await page.evaluate(() => window.qsdLab.tourBadges.filter((b) => b.text === '0').map((b) => window.qsdLab.cellAt(b.x, b.y)));
  assert.deepEqual(zero, [2], 'one badge 0, on G3');
  assert.match(await page.locator('#tour-text').textContent(), /from the arm's start over G3 \(badge 0\): /);
  await page.locator('.scene').screenshot({ path: `${SHOTS}/tour-start-G3-1280.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a loaded Q-table: its greedy tour (LoadedQ.play) drawn, and a picked state shows its row', async () => {
  const config = await configOf(QSD);
  const ins = new core.qsd.Inspector(config, 4);
  ins.finish();
  const text = ins.save_q();
  ins.free();
  const loaded = core.qsd.load_q(text);
  const play = loaded.play();
  const seq = Array.from(play.tour.sequence);
  const dir = await mkdtemp(join(tmpdir(), 'qsd-pick-'));
  const file = join(dir, 'run5.json');
  await writeFile(file, text);

  const { page, errors } = await openLab(env, hashOf(QSD));
  // Loaded first, before any run is inspected: the picture is the table's own.
  await page.locator('#load-q').setInputFiles(file);
  await page.waitForFunction(() => window.qsdLab.loadedQ && window.qsdLab.tableInspect?.values);
  await page.getByLabel('Show greedy tour').check();
  await page.waitForFunction(() => window.qsdLab.tourDrawn);
  assert.equal(await page.evaluate(() => window.qsdLab.inspect), null, 'no run inspected yet');
  let drawn = await drawnTour(page);
  assert.deepEqual(drawn.cells, seq, 'the loaded table’s tour, as qsd play prints it');
  assert.match(await page.locator('#tour-text').textContent(), /Greedy tour of the loaded table run5\.json/);
  await startPicking(page);
  await page.getByRole('button', { name: 'G7 clean' }).click();
  await waitPick(page, '0000-0100', null);
  await assertShowsRow(page, '0000-0100', Array.from(loaded.row('0000-0100', undefined)), 'the loaded table at a picked state');
  assert.match(await page.locator('#anim-caption').textContent(), /Loaded Q-table run5\.json: picked state S with G7 clean/);
  await page.waitForFunction(() => window.qsdLab.tourDrawn === null);
  assert.match(await page.locator('#tour-text').textContent(), /starts at the start state, so it is not drawn over a picked state/);
  // Back to the table's own state: its tour is drawn again, from the start.
  await page.getByRole('checkbox', { name: 'Pick a state' }).uncheck();
  await page.waitForFunction(() => window.qsdLab.tourDrawn);
  drawn = await drawnTour(page);
  assert.deepEqual(drawn.cells, seq, 'the table’s own tour, from the start');
  await startPicking(page);

  // Another layout: the loaded 3×3 table no longer fits, so the picture shows the inspected 3×4 run.
  await page.getByLabel('Columns').selectOption('4');
  await page.waitForFunction(() => window.qsdLab.config.grid === '3x4');
  await page.getByLabel('Show greedy tour').uncheck();
  await page.getByLabel('Show greedy tour').check();
  await page.waitForFunction(() => window.qsdLab.inspect?.position && window.qsdLab.tableInspect?.state.length === 12);
  assert.equal(await page.evaluate(() => window.qsdLab.pick.state.length), 12, 'the picked state starts again on the new layout');
  await page.getByRole('checkbox', { name: 'Pick a state' }).uncheck();
  await page.waitForFunction(() => window.qsdLab.tourDrawn && window.qsdLab.tableInspect?.state.length === 12);
  assert.match(await page.locator('#tour-text').textContent(), /Greedy tour of run 1/);
  loaded.free();
  assert.deepEqual(errors, []);
  await page.close();
});

test('a 6×6 table on a phone: the tour’s numbers each in their cell, apart, the picker usable', async () => {
  const { page, errors } = await openLab(env, SIX);
  await page.setViewportSize({ width: 390, height: 844 });
  await page.getByRole('button', { name: 'Finish this run' }).click();
  await page.waitForFunction(() => window.qsdLab.inspect?.position.finished);
  await page.getByLabel('Show Q-values').check();
  await page.getByLabel('Show greedy tour').check();
  await page.waitForFunction(() => window.qsdLab.tourDrawn && window.qsdLab.tableInspect?.values);
  const seq = await page.evaluate(() => window.qsdLab.inspect.greedy.sequence);
  const drawn = await drawnTour(page);
  assert.ok(drawn.size < 64, `small cells (${drawn.size} px)`);
  assert.equal(drawn.count, seq.length);
  assert.deepEqual(drawn.cells, seq);
  assertApart(drawn.steps, drawn.size);
  await page.locator('.scene').screenshot({ path: `${SHOTS}/tour-6x6-390.png` });
  await startPicking(page);
  assert.equal(await page.locator('#pick-cells button').count(), 36);
  assert.equal(await page.locator('#pick-cells button:disabled').count(), 19, 'the object cells cannot be cleaned');
  await page.getByRole('button', { name: 'G3 clean' }).click();
  await page.waitForFunction(() => window.qsdLab.tableInspect?.chosen === null);
  await page.locator('.inspector').screenshot({ path: `${SHOTS}/picker-6x6-panel-390.png` });
  await page.locator('.scene').screenshot({ path: `${SHOTS}/picker-6x6-scene-390.png` });
  assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth), 'no sideways scrolling');
  assert.deepEqual(errors, []);
  await page.close();
});
