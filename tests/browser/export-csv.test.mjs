// The page's data files are the CLI's, byte for byte, because the core writes them for both
// (crate/src/study/export): Export CSV is `qsd train --format csv` and the sweep panel's Export
// tables CSV is `qsd sweep --format tables-csv` for the same settings (QSD_BIN is the release
// `qsd` binary), on 3×3 and 4×4 and under several update rules. File names say what they hold.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { downloaded, launch, openLab, qsd, statusText, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const STDERR_HEADER = 'success_rate_stderr,clean_success_rate_stderr,mean_reward_stderr,mean_steps_stderr,mean_episode_distance_stderr,mean_step_distance_stderr';
const CSV_HEADER = `episode,success_rate,clean_success_rate,mean_reward,mean_steps,mean_episode_distance,mean_step_distance,${STDERR_HEADER}`;

const flags = (settings) => Object.entries(settings).flatMap(([k, v]) => [`--${k}`, v]);

/** Asserts `page` equals `cli` byte for byte, showing where they part when they do not. */
function assertSameBytes(page, cli, what) {
  if (page === cli) return;
  let at = 0;
  while (at < page.length && page[at] === cli[at]) at += 1;
  assert.fail(`${what} differs from the CLI's at character ${at} of ${cli.length}:\n page: …${page.slice(Math.max(0, at - 80), at + 80)}…\n cli:  …${cli.slice(Math.max(0, at - 80), at + 80)}…`);
}

// Two grids, four update rules (the fast Q/Q-SD loop and the dense rivals), one run (its
// standard errors are empty cells) and a non-default seed.
const TRAINS = [
  { stem: 'qsd-train-3x3-qsd-s0.10-seed1', settings: { grid: '3x3', algorithm: 'qsd', runs: '30', episodes: '60', scale: '0.1', seed: '1' } },
  { stem: 'qsd-train-3x3-q-s0.00-seed5', settings: { grid: '3x3', algorithm: 'q', runs: '30', episodes: '60', scale: '0', seed: '5' } },
  { stem: 'qsd-train-3x3-sarsa-s0.15-seed2', settings: { grid: '3x3', algorithm: 'sarsa', runs: '1', episodes: '40', scale: '0.15', seed: '2' } },
  { stem: 'qsd-train-4x4-qsd-s0.08-seed1', settings: { grid: '4x4', algorithm: 'qsd', runs: '10', episodes: '60', scale: '0.08', seed: '1' } },
  // s = 0.125 keeps its third decimal, so it never shares a name with 0.13.
  { stem: 'qsd-train-4x4-expected-sarsa-s0.125-seed3', settings: { grid: '4x4', algorithm: 'expected-sarsa', runs: '10', episodes: '40', scale: '0.125', seed: '3' } },
];

for (const { stem, settings } of TRAINS) {
  test(`Export CSV equals \`qsd train --format csv\` for ${new URLSearchParams(settings)}`, async () => {
    const cli = qsd(['train', ...flags(settings), '--format', 'csv']);
    const { page, errors } = await openLab(env, new URLSearchParams(settings).toString());
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
    await page.evaluate(() => window.qsdLab.settled());

    const csv = await downloaded(page, 'Export CSV');
    assert.equal(csv.name, `${stem}.csv`);
    assert.match(await statusText(page), new RegExp(`^Downloaded ${stem.replaceAll('.', '\\.')}\\.csv: the curves of the finished result of `));
    assertSameBytes(csv.text, cli, 'the downloaded CSV');
    // What the CLI prints is what the core's JSON holds: the header, every row, the errors.
    const lines = csv.text.split('\n');
    assert.equal(lines[0], CSV_HEADER);
    assert.equal(lines.length, 1 + Number(settings.episodes) + 1, 'one row per episode and a final newline');
    const json = JSON.parse(await page.evaluate(() => window.qsdLab.lastResultJson));
    const last = lines.at(-2).split(',');
    assert.equal(Number(last[0]), Number(settings.episodes));
    assert.equal(Number(last[5]), json.curves.mean_episode_distance.at(-1));
    const se = json.curves_stderr.mean_episode_distance.at(-1);
    assert.equal(last[11] === '' ? null : Number(last[11]), se, 'the standard error (null: empty)');
    if (settings.runs === '1') assert.ok(last.slice(7).every((c) => c === ''), 'one run: every error cell empty');
    else assert.ok(last.slice(7).every((c) => c !== ''), 'every error cell filled');

    const exported = await downloaded(page, 'Export JSON');
    assert.equal(exported.name, `${stem}.json`);
    assert.deepEqual(errors, []);
    await page.close();
  });
}

const SWEEPS = [
  { settings: { grid: '3x3', runs: '20', episodes: '40', seed: '1' }, scales: '0,0.1,0.2', stem: 'qsd-sweep-3x3-qsd-s0.00-0.20-seed1', paperRows: [true, true, true] },
  { settings: { grid: '4x4', algorithm: 'sarsa', runs: '8', episodes: '30', seed: '4' }, scales: '0.08,0.05', stem: 'qsd-sweep-4x4-sarsa-s0.05-0.08-seed4', paperRows: [true, false] },
];

for (const { settings, scales, stem, paperRows } of SWEEPS) {
  test(`Export tables CSV equals \`qsd sweep --format tables-csv\` for ${new URLSearchParams(settings)}&scales=${scales}`, async () => {
    const cli = qsd(['sweep', ...flags(settings), '--scales', scales, '--format', 'tables-csv']);
    const { page, errors } = await openLab(env, new URLSearchParams(settings).toString());
    await page.getByLabel('Scales', { exact: true }).fill(scales);
    await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
    await waitForStatus(page, 'Sweep finished', 120_000);
    await page.evaluate(() => window.qsdLab.settled());

    const tables = await downloaded(page, 'Export tables CSV');
    assert.equal(tables.name, `${stem}-tables.csv`);
    assert.match(await statusText(page), new RegExp(`^Downloaded ${stem.replaceAll('.', '\\.')}-tables\\.csv: Tables III–VI of the sweep`));
    assertSameBytes(tables.text, cli, 'the downloaded tables CSV');
    // Against the sweep JSON's rows: ours, the normalised values, the paper's where it has some.
    const sweep = JSON.parse(await page.evaluate(() => window.qsdLab.sweepJson));
    const [header, ...rows] = tables.text.trimEnd().split('\n');
    assert.equal(header.split(',').length, 14);
    assert.ok(header.startsWith('s,max_success,success_episode,total_distance,min_distance,distance_episode,normalised_total_distance,'), header);
    assert.equal(rows.length, sweep.results.length);
    rows.forEach((line, i) => {
      const cells = line.split(',');
      const r = sweep.results[i];
      assert.equal(Number(cells[0]), r.scale);
      assert.equal(Number(cells[1]), r.table.max_success_rate);
      assert.equal(Number(cells[3]), r.table.total_distance);
      assert.equal(Number(cells[6]), r.normalised.total_distance);
      assert.equal(r.paper !== null, paperRows[i], `the paper tried s = ${r.scale}`);
      if (paperRows[i]) assert.equal(Number(cells[11]), r.paper.total_distance);
      else assert.deepEqual(cells.slice(9), ['', '', '', '', ''], 'no published row: empty cells');
    });

    const json = await downloaded(page, 'Export sweep JSON');
    assert.equal(json.name, `${stem}.json`);
    assertSameBytes(json.text.trimEnd(), qsd(['sweep', ...flags(settings), '--scales', scales, '--format', 'json']).trimEnd(), 'the sweep JSON');
    assert.deepEqual(errors, []);
    await page.close();
  });
}
