// Export JSON downloads exactly what the CLI prints for the same settings
// (QSD_BIN is the release `qsd` binary), named by the core; Export CSV has the documented
// header (export-csv.test.mjs checks it byte for byte against the CLI's).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { downloaded, launch, openLab, qsd, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const SETTINGS = { grid: '3x3', alpha: '0.3', gamma: '0.9', epsilon: '0.1', 'max-steps': '10', episodes: '100', runs: '50', scale: '0.1', seed: '1' };

const trimNewline = (s) => s.replace(/\r?\n$/, '');

/** The index of the first character where `a` and `b` differ, or -1 when they are equal. */
function firstDifference(a, b) {
  if (a === b) return -1;
  let i = 0;
  while (i < a.length && a[i] === b[i]) i += 1;
  return i;
}

/** Trains on the page with `settings` in the URL hash; asserts Export JSON is byte for byte
 * what `qsd train` prints for the same flags. Returns the open page and the CLI's output. */
async function exportEqualsCli(settings) {
  const args = ['train', ...Object.entries(settings).flatMap(([k, v]) => [`--${k}`, v]), '--format', 'json'];
  const cli = qsd(args);

  const hash = new URLSearchParams(settings).toString();
  const { page, errors } = await openLab(env, hash);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const { name, text } = await downloaded(page, 'Export JSON');
  const c = JSON.parse(cli).config;
  assert.equal(name, `qsd-train-${c.grid}-${c.algorithm}-s${c.scale.toFixed(2)}-seed${c.seed}.json`, 'named by what it holds');
  assert.equal(JSON.parse(text).config.distance, settings.distance ?? 'euclidean', 'the page took the distance model from the URL');
  const at = firstDifference(trimNewline(text), trimNewline(cli));
  assert.ok(at < 0, `the download differs from the CLI output at character ${at}:\n page: …${text.slice(Math.max(0, at - 80), at + 80)}…\n cli:  …${cli.slice(Math.max(0, at - 80), at + 80)}…`);
  assert.deepEqual(errors, []);
  return { page, cli };
}

test('Export JSON equals `qsd train --format json` for the same settings', async () => {
  const { page, cli } = await exportEqualsCli(SETTINGS);

  // CSV: the documented header (the curves, then their standard errors), one row per episode,
  // the JSON's numbers.
  const csv = await downloaded(page, 'Export CSV');
  assert.equal(csv.name, 'qsd-train-3x3-qsd-s0.10-seed1.csv');
  const lines = csv.text.trimEnd().split('\n');
  assert.equal(lines[0], 'episode,success_rate,clean_success_rate,mean_reward,mean_steps,mean_episode_distance,mean_step_distance,success_rate_stderr,clean_success_rate_stderr,mean_reward_stderr,mean_steps_stderr,mean_episode_distance_stderr,mean_step_distance_stderr');
  assert.equal(lines.length, 101);
  const json = JSON.parse(cli);
  const row = lines[100].split(',').map(Number);
  assert.equal(row[0], 100);
  assert.equal(row[1], json.curves.success_rate[99]);
  assert.equal(row[2], json.curves.clean_success_rate[99]);
  assert.equal(row[6], json.curves.mean_step_distance[99]);
  assert.equal(row[12], json.curves_stderr.mean_step_distance[99]);
  await page.close();
});

// The replica reading (success = clean, the arm over G1, Algorithm 2 as printed), and the arm
// staying where the last episode ended: the same bytes as the CLI, the link carrying them.
for (const extra of [{ preset: 'replica-3x3', distance: 'paper-literal' }, { start: 'stay', success: 'clean' }]) {
  test(`Export JSON equals \`qsd train --format json\` with ${JSON.stringify(extra)}`, async () => {
    const { page, cli } = await exportEqualsCli({ ...SETTINGS, ...extra });
    const { config } = JSON.parse(cli);
    assert.equal(config.success, 'clean');
    assert.equal(config.start, extra.start === 'stay' ? 'stay' : 0);
    await page.close();
  });
}

// The metres table and the UR10's joint-space and move-time costs (inverse kinematics through
// libm on both sides): the optimum and the gap in `greedy` once differed in the last digits.
for (const distance of ['metres', 'joint', 'time']) {
  test(`Export JSON equals \`qsd train --format json\` with --distance ${distance}`, async () => {
    const { page, cli } = await exportEqualsCli({ ...SETTINGS, distance });
    const { greedy } = JSON.parse(cli);
    assert.ok(greedy.optimal_tour_length > 0 && greedy.gap !== null, `${distance}: the CLI's greedy has an optimum and a gap`);
    await page.close();
  });
}

test('Export figures downloads one PNG per chart, named for the run', async () => {
  const { page } = await openLab(env, 'runs=20');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const names = [];
  const all = new Promise((resolve) => page.on('download', (d) => { names.push(d.suggestedFilename()); if (names.length === 3) resolve(); }));
  await page.getByRole('button', { name: 'Export figures', exact: true }).click();
  await waitForStatus(page, 'Downloaded qsd-');
  await all;
  const stem = 'qsd-train-3x3-qsd-s0.00-seed1';
  assert.deepEqual(names.sort(), [`${stem}-distance.png`, `${stem}-reward.png`, `${stem}-success.png`]);
  await page.close();
});
