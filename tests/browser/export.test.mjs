// Export JSON downloads exactly what the CLI prints for the same settings
// (QSD_BIN is the release `qsd` binary); Export CSV has the documented header.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const SETTINGS = { grid: '3x3', alpha: '0.3', gamma: '0.9', epsilon: '0.1', 'max-steps': '10', episodes: '100', runs: '50', scale: '0.1', seed: '1' };

function qsdBin() {
  const bin = process.env.QSD_BIN;
  // Never skip silently: without the CLI there is nothing to compare with.
  assert.ok(bin, 'QSD_BIN is not set: point it at the release qsd binary (e.g. QSD_BIN=target/release/qsd)');
  assert.ok(existsSync(bin), `QSD_BIN=${bin} does not exist`);
  return bin;
}

async function downloaded(page, buttonName) {
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: buttonName, exact: true }).click(),
  ]);
  return { name: download.suggestedFilename(), text: await readFile(await download.path(), 'utf8') };
}

const trimNewline = (s) => s.replace(/\r?\n$/, '');

test('Export JSON equals `qsd train --format json` for the same settings', async () => {
  const bin = qsdBin();
  const args = ['train', ...Object.entries(SETTINGS).flatMap(([k, v]) => [`--${k}`, v]), '--format', 'json'];
  const cli = execFileSync(bin, args, { encoding: 'utf8', maxBuffer: 64 << 20 });

  const hash = new URLSearchParams(SETTINGS).toString();
  const { page, errors } = await openLab(env, hash);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const { name, text } = await downloaded(page, 'Export JSON');
  assert.equal(name, 'qsd-train.json');
  assert.ok(trimNewline(text) === trimNewline(cli), `the download differs from the CLI output:\n page: ${text.slice(0, 300)}…\n cli:  ${cli.slice(0, 300)}…`);
  assert.deepEqual(errors, []);

  // CSV: the documented header, one row per episode, the JSON's numbers.
  const csv = await downloaded(page, 'Export CSV');
  assert.equal(csv.name, 'qsd-train.csv');
  const lines = csv.text.trimEnd().split('\n');
  assert.equal(lines[0], 'episode,success_rate,mean_reward,mean_steps,mean_episode_distance,mean_step_distance');
  assert.equal(lines.length, 101);
  const json = JSON.parse(cli);
  const row = lines[100].split(',').map(Number);
  assert.equal(row[0], 100);
  assert.equal(row[1], json.curves.success_rate[99]);
  assert.equal(row[5], json.curves.mean_step_distance[99]);
  await page.close();
});

test('Export figures downloads one PNG per chart', async () => {
  const { page } = await openLab(env, 'runs=20');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const names = [];
  page.on('download', (d) => names.push(d.suggestedFilename()));
  await page.getByRole('button', { name: 'Export figures', exact: true }).click();
  await waitForStatus(page, 'Downloaded qsd-');
  await page.waitForTimeout(500);
  assert.deepEqual(names.sort(), ['qsd-distance.png', 'qsd-reward.png', 'qsd-success.png']);
  await page.close();
});
