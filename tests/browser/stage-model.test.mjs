// A model-based test of the stage's one-state design: seeded random sequences of 300 user
// actions (preset, rows and columns, objects, s by box and by keys, algorithm, distance model,
// run to inspect, Step move, Back, pick a state, Keep, Train, a sweep, a reload, lesson steps)
// at two window sizes. After each action settles (window.qsdLab.settled: nothing in flight) the
// page must agree with its own settings: no page error, the link is the settings' link, every
// picture shows the settings' grid, the caption, the status, the legend and the inspector
// describe the settings and the run shown. At the end the page's own link, opened in a fresh
// tab, trains to the same Export JSON.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, waitEngineReady, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** A small seeded generator (mulberry32), so a failing sequence can be replayed. */
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

// QSD_MODEL_ACTIONS shortens a run while debugging; CI runs the full 300.
const ACTIONS_PER_SEQUENCE = Number(process.env.QSD_MODEL_ACTIONS ?? 300);
/** Small enough that every training is quick; the presets bring their own (1000 runs). */
const START = 'runs=40&episodes=30&scales=0,0.2';

/** The actions, each `[weight, name, (page, pick) => Promise]`. */
const ACTIONS = [
  [2, 'preset', async (page, pick) => page.getByLabel('Preset', { exact: true }).selectOption(pick(['paper-3x3', 'paper-4x4', 'replica-3x3']))],
  [3, 'rows', async (page, pick) => page.getByLabel('Rows', { exact: true }).selectOption(pick(['2', '3', '4']))],
  [3, 'columns', async (page, pick) => page.getByLabel('Columns', { exact: true }).selectOption(pick(['2', '3', '4']))],
  [4, 'object', async (page, pick) => {
    const n = await page.locator('#cell-editor button').count();
    await page.locator('#cell-editor button').nth(pick([...Array(n).keys()])).click();
  }],
  [6, 's box', async (page, pick) => page.getByLabel('Scale factor s (exact)').fill(pick(['0', '0.05', '0.1', '0.2', '0.3']))],
  [4, 's keys', async (page, pick) => {
    await page.getByLabel('Scale factor s', { exact: true }).focus();
    const key = pick(['ArrowRight', 'ArrowLeft']);
    for (let k = 0, n = pick([1, 3, 10]); k < n; k++) await page.keyboard.press(key);
  }],
  [2, 'algorithm', async (page, pick) => page.getByLabel('Algorithm').selectOption(pick(['qsd', 'q', 'sarsa', 'expected-sarsa', 'shaped', 'aware']))],
  [2, 'distance', async (page, pick) => page.getByLabel('Distance model').selectOption(pick(['euclidean', 'metres', 'joint', 'time']))],
  [3, 'run to inspect', async (page, pick) => {
    await page.getByLabel('Run to inspect').fill(String(pick([1, 2, 3, 5])));
    await page.getByLabel('Run to inspect').press('Enter');
  }],
  [6, 'step move', async (page) => page.getByRole('button', { name: 'Step move', exact: true }).click()],
  [3, 'back', async (page) => page.getByRole('button', { name: 'Back one move', exact: true }).click()],
  [2, 'show Q-values', async (page) => page.getByRole('checkbox', { name: 'Show Q-values' }).click()],
  [2, 'pick a state', async (page) => page.getByRole('checkbox', { name: 'Pick a state' }).click()],
  [3, 'keep', async (page) => page.getByRole('button', { name: 'Keep', exact: true }).click()],
  [4, 'train', async (page) => page.getByRole('button', { name: 'Train', exact: true }).click()],
  [1, 'sweep', async (page) => {
    await page.getByLabel('Scales', { exact: true }).fill('0,0.2');
    await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  }],
  [1, 'reload', async (page) => {
    await page.reload();
    await waitEngineReady(page, 30_000);
  }],
  [1, 'lesson step', async (page, pick) => {
    const step = pick([1, 2, 3]);
    await page.evaluate((n) => { location.hash = `${location.hash.slice(1)}&lesson=what-does-s-do&step=${n}`; }, step);
  }],
];

/** What the page shows, as the invariants need it. */
function snapshot() {
  const lab = window.qsdLab;
  const v = lab.views;
  const config = lab.config;
  const key = JSON.stringify(config);
  return {
    hash: location.hash.slice(1),
    link: lab.linkOfSettings,
    grid: config.grid,
    objects: [...config.objects].sort((a, b) => a - b),
    key,
    v,
    status: document.getElementById('status').textContent,
    caption: document.getElementById('anim-caption').textContent,
    inspectRunBox: document.getElementById('f-inspect-run').value,
    inspectRun: lab.inspectRun,
    stageWarnings: [...document.querySelectorAll('#stage-warnings li')].map((li) => li.textContent),
    coreError: document.getElementById('core-error').hidden && document.getElementById('layout-error').hidden ? null : 'shown',
  };
}

function checkInvariants(s, where) {
  assert.equal(s.hash, s.link, `${where}: the link is the settings' link`);
  assert.equal(s.v.tableGrid, s.grid, `${where}: the table shows the settings' grid`);
  assert.deepEqual(s.v.tableObjects, s.objects, `${where}: the table shows the settings' objects`);
  const [rows, cols] = s.grid.split('x').map(Number);
  assert.equal(s.v.armCells, rows * cols, `${where}: the arm's top view has the settings' cells`);
  assert.deepEqual(s.v.armObjects, s.objects, `${where}: the arm's top view has the settings' objects`);
  if (s.v.runKey === s.key) assert.ok(s.v.currentLabel.startsWith('current run'), `${where}: the caption says current run (${s.v.currentLabel})`);
  else if (s.v.runKey) assert.ok(s.v.currentLabel.startsWith('last run'), `${where}: an older run is called the last run (${s.v.currentLabel})`);
  if (/^Finished:/.test(s.status)) assert.equal(s.v.runKey, s.key, `${where}: a "Finished" status is the settings' run (${s.status.slice(0, 60)})`);
  if (s.v.inspectActive) {
    assert.ok(s.v.inspectKey.startsWith(`${s.key}#`), `${where}: the inspector shows the settings' run`);
    assert.equal(Number(s.inspectRunBox), s.inspectRun + 1, `${where}: the inspector shows the run asked for`);
    assert.ok(s.caption.includes(`run ${s.inspectRun + 1}`) || s.caption.startsWith('Loaded'), `${where}: the caption names the inspected run (${s.caption})`);
  }
  assert.equal(new Set(s.v.legend).size, s.v.legend.length, `${where}: no curve listed twice (${s.v.legend.join(' | ')})`);
  if (s.v.ghostKey) assert.ok(!s.v.keptKeys.includes(s.v.ghostKey), `${where}: the ghost is not also kept`);
  if (s.v.warnings?.key === s.key) assert.deepEqual(s.stageWarnings, s.v.warnings.list.map((w) => w.message), `${where}: the stage shows the settings' warnings`);
  else assert.deepEqual(s.stageWarnings, [], `${where}: no warning of other settings`);
}

for (const [seed, width, height] of [[17, 1280, 800], [29, 390, 844]]) {
  test(`${ACTIONS_PER_SEQUENCE} seeded random actions at ${width}×${height} (seed ${seed}): every view agrees with the settings`, async () => {
    const random = rng(seed);
    const pick = (xs) => xs[Math.floor(random() * xs.length)];
    const total = ACTIONS.reduce((n, [w]) => n + w, 0);
    const choose = () => {
      let r = random() * total;
      for (const a of ACTIONS) if ((r -= a[0]) < 0) return a;
      return ACTIONS[ACTIONS.length - 1];
    };
    const { page, errors } = await openLab(env, START);
    await page.setViewportSize({ width, height });
    page.on('dialog', (d) => d.dismiss()); // a long-run confirm: not started
    await page.getByText('More settings').click();
    const done = [];
    for (let i = 0; i < ACTIONS_PER_SEQUENCE; i++) {
      const [, name, act] = choose();
      done.push(name);
      const where = `action ${i + 1} (${name}; before it: ${done.slice(-6, -1).join(', ')})`;
      await act(page, pick);
      if (name === 'reload') await page.getByText('More settings').click();
      await page.evaluate(() => window.qsdLab.settled());
      assert.deepEqual(errors, [], `${where}: no page error`);
      checkInvariants(await page.evaluate(snapshot), where);
    }
    // The page's own link, in a fresh tab, trains to the same result: first a table that
    // surely trains (the paper's, keeping the sequence's s, seed and page settings).
    await page.getByLabel('Preset', { exact: true }).selectOption('paper-3x3');
    await page.evaluate(() => window.qsdLab.settled());
    if (await page.evaluate(() => window.qsdLab.run.key !== JSON.stringify(window.qsdLab.config))) {
      await page.getByRole('button', { name: 'Train', exact: true }).click();
      await page.evaluate(() => window.qsdLab.settled());
    }
    const mine = await page.evaluate(() => (window.qsdLab.run.key === JSON.stringify(window.qsdLab.config) ? window.qsdLab.lastResultJson : null));
    assert.ok(mine, 'the last settings trained to the end');
    const link = await page.evaluate(() => location.hash.slice(1));
    const fresh = await openLab(env, link);
    await fresh.page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(fresh.page, 'Finished', 120_000);
    assert.equal(await fresh.page.evaluate(() => window.qsdLab.lastResultJson), mine, 'the link trains to the same Export JSON');
    assert.deepEqual(fresh.errors, []);
    await fresh.page.close();
    console.log(`# seed ${seed} at ${width}×${height}: ${Object.entries(done.reduce((m, n) => ({ ...m, [n]: (m[n] ?? 0) + 1 }), {})).map(([n, c]) => `${n} ${c}`).join(', ')}`);
    await page.close();
  });
}
