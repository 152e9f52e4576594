// Inside the learner: Step move, Back, the keys, the run picker and Show Q-values show the
// core's own records and rows (the wasm Inspector under Node, same config, same run); the
// saved Q-table is byte for byte `qsd train --save-q` (QSD_BIN), loads back, and a bad file
// is refused with the core's message. Screenshots go to /tmp/inspector-shots/.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, readFile, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch, openLab, qsd, waitForStatus } from './harness.mjs';
import { loadCore } from './core-node.mjs';
import { updateText } from '../../web/js/views/update-text.js';

const SHOTS = '/tmp/inspector-shots';
const SETTINGS = { preset: 'paper-3x3', scale: '0.1', runs: '20', seed: '7' };
const HASH = new URLSearchParams(SETTINGS).toString();

let env;
let core;
let config;
let rule;
before(async () => {
  env = await launch();
  core = await loadCore();
  ({ config } = await core.resolve(Object.entries(SETTINGS)));
  rule = core.qsd.schema().rules.find((r) => r.name === config.algorithm); // the rule's own words
  await mkdir(SHOTS, { recursive: true });
});
after(async () => { await env?.close(); });

/** The core's first `n` records of run `run` (0-based), straight from the wasm Inspector. */
function coreRecords(run, n) {
  const ins = new core.qsd.Inspector(config, run);
  const out = Array.from({ length: n }, () => ins.step_move());
  return { ins, out };
}

const panel = (page) => page.locator('#u-equation').textContent();
const moves = (page) => page.evaluate(() => window.qsdLab.inspect?.position.moves ?? 0);

async function press(page, name, expectMoves) {
  await page.getByRole('button', { name, exact: true }).click();
  await page.waitForFunction((m) => window.qsdLab.inspect?.position.moves === m, expectMoves);
}

test('Step move and Back show the core’s records for the same seed, run 1 = core run 0', async () => {
  const { page, errors } = await openLab(env, HASH);
  const { out } = coreRecords(0, 5);
  for (let i = 0; i < 5; i++) {
    await press(page, 'Step move', i + 1);
    assert.deepEqual(await page.evaluate(() => window.qsdLab.inspect.record), out[i], `move ${i + 1} is the core’s record`);
    assert.equal(await panel(page), updateText(out[i], config, rule).equation);
  }
  assert.match(await page.locator('#u-choice').textContent(), /greedy|random move \(ε\)/);
  await press(page, 'Back one move', 4);
  assert.deepEqual(await page.evaluate(() => window.qsdLab.inspect.record), out[3], 'Back shows the move before');
  assert.equal(await panel(page), updateText(out[3], config, rule).equation);
  await press(page, 'Step move', 5);
  assert.deepEqual(await page.evaluate(() => window.qsdLab.inspect.record), out[4], 'the same move again, exactly');
  // The keys: M and B outside text boxes; an M typed into the seed box is only typed.
  await page.locator('body').press('m');
  await page.waitForFunction(() => window.qsdLab.inspect.position.moves === 6);
  await page.locator('body').press('b');
  await page.waitForFunction(() => window.qsdLab.inspect.position.moves === 5);
  // E: to the end of the episode; Q: Show Q-values.
  await page.locator('body').press('e');
  await page.waitForFunction(() => window.qsdLab.inspect.position.step === 0 && window.qsdLab.inspect.position.episode === 2);
  await page.locator('body').press('q');
  await page.waitForFunction(() => document.getElementById('show-q').checked && window.qsdLab.tableInspect?.values);
  await page.locator('body').press('b');
  await page.waitForFunction(() => window.qsdLab.inspect.position.episode === 1);
  const atEnd = await moves(page);
  await page.locator('#f-seed').focus();
  await page.keyboard.press('m');
  await page.waitForTimeout(200);
  assert.equal(await moves(page), atEnd, 'a key in a text box does not step');
  assert.deepEqual(errors, []);
  await page.close();
});

test('Show Q-values draws the row the choice was made from, with the new value, and a table for screen readers', async () => {
  const { page, errors } = await openLab(env, HASH);
  const { ins, out } = coreRecords(0, 3);
  for (let i = 0; i < 3; i++) await press(page, 'Step move', i + 1);
  await page.getByLabel('Show Q-values').check();
  await page.waitForFunction(() => window.qsdLab.tableInspect?.values);
  const shown = await page.evaluate(() => window.qsdLab.tableInspect);
  const r = out[2];
  const row = Array.from(ins.row(r.state, r.arm ?? undefined));
  row[r.action] = r.q_before;
  assert.deepEqual(shown.values, row, 'the values before the move');
  assert.equal(shown.chosen, r.action);
  assert.equal(shown.after, r.q_after);
  assert.equal(await page.locator('#q-table td').count(), 9);
  assert.match(await page.locator('#q-table').textContent(), /G5 \(object\)/);
  assert.ok(await page.locator('#q-legend').isVisible());
  await page.locator('.inspector').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${SHOTS}/q-values-1280.png`, fullPage: false });
  await page.locator('.scene').screenshot({ path: `${SHOTS}/q-values-scene-1280.png` });
  await page.locator('.inspector').screenshot({ path: `${SHOTS}/inspector-panel-1280.png` });
  // Unchecked: the picture keeps the state, without the numbers.
  await page.getByLabel('Show Q-values').uncheck();
  await page.waitForFunction(() => window.qsdLab.tableInspect && window.qsdLab.tableInspect.values === null);
  await page.getByLabel('Show Q-values').check();
  // New settings (the page retrains by itself, whose live episodes then take the picture): a new inspected run, from its start (the old one's moves are not theirs).
  await page.getByLabel('Scale factor s (exact)').fill('0.2');
  await page.waitForFunction(() => window.qsdLab.inspect?.position.moves === 0 && window.qsdLab.inspect.record === null);
  assert.equal(await page.locator('#update-panel').isHidden(), true);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the run picker inspects another run; the greedy summary covers all runs', async () => {
  const { page, errors } = await openLab(env, HASH);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const tours = await page.evaluate(() => JSON.parse(window.qsdLab.lastResultJson).greedy.tours);
  const summary = await page.locator('#greedy-summary').textContent();
  assert.match(summary, new RegExp(`${(100 * tours.runs / 20).toFixed(1)}% of 20 runs clean the table`));
  await page.getByLabel('Run to inspect').fill('3');
  await page.getByLabel('Run to inspect').press('Enter');
  await page.getByLabel('Run to inspect').blur();
  await press(page, 'Step move', 1);
  assert.equal(await page.evaluate(() => window.qsdLab.inspectRun), 2, 'run 3 in the page is core run 2');
  assert.deepEqual(await page.evaluate(() => window.qsdLab.inspect.record), coreRecords(2, 1).out[0]);
  await page.getByRole('button', { name: 'Finish this run' }).click();
  await page.waitForFunction(() => window.qsdLab.inspect.position.finished);
  await page.waitForFunction(() => /run 3: |run 3 does not/.test(document.getElementById('greedy-summary').textContent));
  assert.ok(await page.locator('#gap-histogram').isVisible());
  // The trained run's last update, with learned values on the table.
  await page.getByLabel('Show Q-values').check();
  await page.waitForFunction(() => window.qsdLab.tableInspect?.values);
  await page.locator('.scene').screenshot({ path: `${SHOTS}/q-values-trained-1280.png` });
  await page.locator('.inspector').screenshot({ path: `${SHOTS}/inspector-trained-1280.png` });
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  await page.locator('.inspector').screenshot({ path: `${SHOTS}/inspector-trained-390.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('Save is byte for byte qsd train --save-q --run R; it loads back; a bad file is refused with the core’s message', async () => {
  const dir = await mkdtemp(join(tmpdir(), 'qsd-q-'));
  const cliFile = join(dir, 'cli.json');
  const args = ['train', ...Object.entries(SETTINGS).flatMap(([k, v]) => [`--${k}`, v]), '--save-q', cliFile, '--run', '1'];
  qsd(args);
  const cli = await readFile(cliFile, 'utf8');

  const { page, errors } = await openLab(env, HASH);
  await page.getByLabel('Run to inspect').fill('2');
  await page.getByLabel('Run to inspect').blur();
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save this run’s Q-table' }).click()]);
  assert.equal(download.suggestedFilename(), 'qsd-q-table-run2.json');
  const text = await readFile(await download.path(), 'utf8');
  assert.ok(text === cli, `the saved file equals qsd train --save-q --run 1 (${text.length} vs ${cli.length} characters)`);

  await page.locator('#load-q').setInputFiles(cliFile);
  await page.waitForFunction(() => window.qsdLab.loadedQ);
  const loaded = await page.evaluate(() => window.qsdLab.loadedQ);
  assert.equal(loaded.text, cli, 'the loaded table writes back the same text');
  const play = JSON.parse(qsd(['play', '--q', cliFile, '--format', 'json']));
  assert.deepEqual(loaded.play.tour, play.tour, 'its greedy tour is qsd play’s');
  assert.match(await page.locator('#q-file-text').textContent(), /run 2 \(--run 1\)/);
  await page.locator('.inspector').screenshot({ path: `${SHOTS}/loaded-q-1280.png` });
  await page.getByRole('button', { name: 'Play the loaded table’s greedy tour' }).click();
  await page.waitForFunction(() => document.getElementById('arm-canvas').dataset.kind === 'greedy');

  const bad = join(dir, 'bad.json');
  await writeFile(bad, cli.replace('"0000-0000"', '"00000-000"'));
  let expected = '';
  try { core.qsd.load_q(await readFile(bad, 'utf8')); } catch (e) { expected = e.message; }
  assert.ok(expected, 'the core refuses the bad file');
  await page.locator('#load-q').setInputFiles(bad);
  await page.waitForFunction(() => !document.getElementById('q-file-error').hidden);
  assert.equal(await page.getByRole('alert').filter({ hasText: 'bad.json' }).textContent(), `bad.json was refused: ${expected}`);
  await page.locator('#q-file-error').screenshot({ path: `${SHOTS}/refused-q-1280.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('screenshots: the Q-values view and the inspector at 390 × 844', async () => {
  const { page, errors } = await openLab(env, HASH);
  await page.setViewportSize({ width: 390, height: 844 });
  for (let i = 0; i < 4; i++) await press(page, 'Step move', i + 1);
  await page.getByLabel('Show Q-values').check();
  await page.waitForFunction(() => window.qsdLab.tableInspect?.values);
  await page.locator('.scene').screenshot({ path: `${SHOTS}/q-values-scene-390.png` });
  await page.locator('.inspector').screenshot({ path: `${SHOTS}/inspector-panel-390.png` });
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  if (overflow > 0) {
    console.log(await page.evaluate(() => [...document.querySelectorAll('body *')].filter((e) => e.getBoundingClientRect().right > window.innerWidth + 1).slice(0, 8).map((e) => `${e.tagName}#${e.id}.${e.className} ${Math.round(e.getBoundingClientRect().right)}`)));
  }
  assert.ok(overflow <= 0, `no sideways scrolling at 390 px (${overflow} px too wide)`);
  // 6×6 (a checkerboard of objects and G1: 17 free cells, within the core’s memory limit): numbers still fit.
  await page.close();
  const big = await openLab(env, 'preset=paper-3x3&grid=6x6&objects=0%2C1%2C3%2C5%2C6%2C8%2C10%2C13%2C15%2C17%2C18%2C20%2C22%2C25%2C27%2C29%2C30%2C32%2C34&max-steps=40&runs=5&seed=7&scale=0.1');
  await big.page.setViewportSize({ width: 390, height: 844 });
  await checkSixBySix(big.page);
  assert.deepEqual([...errors, ...big.errors], []);
  await big.page.close();
});

async function checkSixBySix(page) {
  await page.getByRole('button', { name: 'Finish this run' }).click();
  await page.waitForFunction(() => window.qsdLab.inspect?.position.finished);
  await page.getByLabel('Show Q-values').check();
  await page.waitForFunction(() => window.qsdLab.tableInspect?.values);
  await page.locator('.scene').screenshot({ path: `${SHOTS}/q-values-6x6-390.png` });
}
