// Export figures draws what there is, under the core's words (crate/src/study/captions.rs: the
// titles `qsd figures` prints): after a sweep alone only the sweep's figures, after a Train
// alone only the training ones, both when both. An SVG names its configuration and its
// curves; a PNG is drawn at 2× (1920×1200); the export says it is working while it runs and
// keeps the button disabled meanwhile.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** Clicks Export figures in `format` and collects every download until the status names them. */
async function exportFigures(page, format) {
  await page.getByLabel('Figure format').selectOption(format);
  const files = [];
  const saving = [];
  const onDownload = (d) => saving.push(d.path().then(async (path) => files.push({ name: d.suggestedFilename(), bytes: await readFile(path) })));
  page.on('download', onDownload);
  // The working message is seen while the export runs, the button disabled with it.
  const seen = page.waitForFunction(() => {
    const w = document.getElementById('figures-working');
    return !w.hidden && /^Exporting figures…/.test(w.textContent) && document.getElementById('export-figures').disabled;
  }, null, { polling: 'raf', timeout: 20_000 });
  await page.getByRole('button', { name: 'Export figures', exact: true }).click();
  await seen;
  await waitForStatus(page, 'Downloaded qsd-', 60_000);
  const said = await page.locator('#status').textContent();
  const count = said.split(', ').length;
  // Every download the status names has arrived.
  while (saving.length < count) await page.waitForEvent('download', { timeout: 10_000 });
  await Promise.all(saving);
  page.off('download', onDownload);
  assert.ok(await page.locator('#figures-working').isHidden(), 'the working message clears');
  assert.equal(await page.locator('#export-figures').isDisabled(), false, 'the button is back');
  return files.sort((a, b) => a.name.localeCompare(b.name));
}

/** A PNG's width and height, from its IHDR chunk. */
function pngSize(bytes) {
  assert.equal(bytes.subarray(1, 4).toString('latin1'), 'PNG');
  return [bytes.readUInt32BE(16), bytes.readUInt32BE(20)];
}

const kinds = (files) => files.map((f) => f.name.replace(/^qsd-(train|sweep)-.*-(\w+)\.\w+$/, '$1 $2'));

test('after a sweep alone, Export figures gives only the sweep’s figures, titled, at 2×', async () => {
  const { page, errors } = await openLab(env, 'runs=20&episodes=40&scales=0,0.1,0.2');
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'Sweep finished', 60_000);
  const png = await exportFigures(page, 'png');
  assert.deepEqual(kinds(png), ['sweep normalised', 'sweep tradeoff']);
  for (const f of png) assert.deepEqual(pngSize(f.bytes), [1920, 1200], `${f.name} is drawn at 2×`);
  const svg = await exportFigures(page, 'svg');
  assert.deepEqual(kinds(svg), ['sweep normalised', 'sweep tradeoff']);
  const fig8 = svg[0].bytes.toString('utf8');
  assert.match(fig8, /Fig\. 8 — Normalised distance metrics against s, 3×3/);
  assert.match(fig8, /3×3 \(objects G5\) · rule qsd \(Q-SD \(Eq\. 3\)\) · s = 0, 0\.1, 0\.2 · 20 runs × 40 episodes · seed 1/);
  for (const name of ['total distance', 'minimum distance', 'distance episode count', 'Fig. 8 rule', "paper's pick: s = 0.10"]) {
    assert.match(fig8, new RegExp(name), `the legend names ${name}`);
  }
  for (const s of ['0.00', '0.10', '0.20']) assert.match(fig8, new RegExp(`>${s}</text>`), `a tick at s = ${s}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('after a Train alone only the training figures; after both, both', async () => {
  const { page, errors } = await openLab(env, 'runs=20&episodes=30&scale=0.2&scales=0,0.2');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const svg = await exportFigures(page, 'svg');
  assert.deepEqual(kinds(svg), ['train distance', 'train reward', 'train success']);
  assert.ok(svg.every((f) => f.name.startsWith('qsd-train-3x3-qsd-s0.20-seed1-')), svg.map((f) => f.name).join(', '));
  const reward = svg.find((f) => f.name.endsWith('reward.svg')).bytes.toString('utf8');
  assert.match(reward, /Fig\. 5 — Average reward per episode, 3×3/);
  assert.match(reward, />Q-SD, s = 0\.20</, 'the legend names the run in plain words');
  assert.match(reward, /shaded: 95% interval of the mean over runs/);
  // Episode ticks are whole numbers.
  const ticks = [...reward.matchAll(/text-anchor="middle"[^>]*>(\d+(?:\.\d+)?)<\/text>/g)].map((m) => m[1]);
  assert.ok(ticks.length >= 3 && ticks.every((t) => /^\d+$/.test(t)), `episode ticks: ${ticks}`);
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'Sweep finished', 60_000);
  const both = await exportFigures(page, 'png');
  assert.deepEqual(kinds(both), ['sweep normalised', 'sweep tradeoff', 'train distance', 'train reward', 'train success']);
  assert.deepEqual(errors, []);
  await page.close();
});
