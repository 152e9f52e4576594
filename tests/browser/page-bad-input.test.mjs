// Bad input on the page (issue 20, defects 7, 11, 14, 15, 16): each gets a clear one-line
// message, never an uncaught error, and the page carries on: a fractional lesson step, a
// Q-table file the CLI refuses (read as bytes, judged by the core), a good file after a
// refused one, a declined long-run confirm in a lesson, an arm that is no cell.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtemp, writeFile, truncate } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch, openLab, statusText, waitForStatus } from './harness.mjs';
import { loadCore } from './core-node.mjs';

const QSD = 'preset=paper-3x3&scale=0.1&runs=20&seed=7';

let env;
let core;
let dir;
before(async () => {
  env = await launch();
  core = await loadCore();
  dir = await mkdtemp(join(tmpdir(), 'qsd-bad-input-'));
});
after(async () => { await env?.close(); });

/** A good Q-table file's text: run 1 of the QSD settings, trained to the end (the core's save_q). */
async function goodQText() {
  const { config } = await core.resolve([...new URLSearchParams(QSD)]);
  const ins = new core.qsd.Inspector(config, 0);
  ins.finish();
  const text = ins.save_q();
  ins.free();
  return text;
}

/** The core's own refusal of a file's bytes (what `qsd play --q` says of it). */
function coreRefusal(bytes) {
  try {
    core.qsd.load_q_bytes(bytes).free();
  } catch (e) {
    return e.message;
  }
  assert.fail('the core accepts these bytes');
}

test('a fractional lesson step (2.5, 1.5, 3.999) is refused with a URL warning, a real step is shown and Next works', async () => {
  for (const step of ['2.5', '1.5', '3.999']) {
    const { page, errors } = await openLab(env, `lesson=what-does-s-do&step=${step}&runs=10`);
    await page.getByRole('region', { name: /What does s do\? — step 1 of 4/ }).waitFor();
    assert.notEqual((await page.locator('#lesson-text').textContent()).trim(), '', `step=${step}: the step has its text`);
    assert.match(await page.locator('#url-warning-list').textContent(), new RegExp(`step=${step.replace('.', '\\.')} is not a whole number; using 1`));
    await page.getByRole('button', { name: 'Next', exact: true }).click();
    await page.getByRole('region', { name: /step 2 of 4/ }).waitFor();
    assert.notEqual((await page.locator('#lesson-text').textContent()).trim(), '');
    assert.match(new URL(page.url()).hash, /step=2(&|$)/);
    assert.deepEqual(errors, [], `step=${step}`);
    await page.close();
  }
});

test('a lesson’s Do it comes back at once when its long-run confirm is declined (train and sweep)', async () => {
  // Each step's own settings (runs=1000) over these make the work long enough to ask first.
  for (const step of [1, 4]) {
    const { page, errors } = await openLab(env, `lesson=what-does-s-do&step=${step}&episodes=10000&max-steps=200`);
    await page.getByRole('region', { name: new RegExp(`step ${step} of 4`) }).waitFor();
    const asked = new Promise((resolve) => page.once('dialog', async (d) => { resolve(d.message()); await d.dismiss(); }));
    const doIt = page.getByRole('button', { name: 'Do it', exact: true });
    await doIt.click();
    assert.match(await asked, /This may take up to about/);
    await waitForStatus(page, 'Not started');
    // Well before any run could have finished: Do it is usable again (not after 120 s or 600 s).
    await page.waitForFunction(() => document.getElementById('lesson-do').getAttribute('aria-disabled') === 'false', null, { timeout: 5_000 });
    assert.equal(await page.evaluate(() => window.qsdLab.run.status), 'idle', `step ${step}: nothing started`);
    assert.equal(await page.evaluate(() => window.qsdLab.sweepRunningWorkers), 0);
    assert.match(await statusText(page), /Not started/, 'the status keeps saying why');
    assert.deepEqual(errors, [], `step ${step}`);
    await page.close();
  }
});

test('Q-table files are read as bytes: a UTF-8 BOM and UTF-16 are refused with the core’s own messages, as the CLI refuses them; an oversized file is refused before it is read', async () => {
  const text = await goodQText();
  const utf8 = Buffer.from(text, 'utf8');
  const files = {
    'bom.json': Buffer.concat([Buffer.from([0xef, 0xbb, 0xbf]), utf8]),
    'utf16le.json': Buffer.concat([Buffer.from([0xff, 0xfe]), Buffer.from(text, 'utf16le')]),
    'utf16-nobom.json': Buffer.from(text, 'utf16le'),
    'version-float.json': Buffer.from(text.replace(/"version":\s*1\b/, '"version": 1.0'), 'utf8'),
  };
  const { page, errors } = await openLab(env, QSD);
  for (const [name, bytes] of Object.entries(files)) {
    const path = join(dir, name);
    await writeFile(path, bytes);
    await page.locator('#load-q').setInputFiles(path);
    const expected = `${name} was refused: ${coreRefusal(new Uint8Array(bytes))}`;
    await page.waitForFunction((t) => document.getElementById('q-file-error').textContent === t, expected)
      .catch(async () => assert.fail(`${name}: expected "${expected}", shown "${await page.locator('#q-file-error').textContent()}"`));
    assert.equal(await page.evaluate(() => window.qsdLab.loadedQ), null, name);
  }
  // A file over the core's limit (a sparse one: nothing is written to disk, nothing read).
  const limit = core.qsd.q_file_max_bytes();
  const huge = join(dir, 'huge.json');
  await writeFile(huge, '');
  await truncate(huge, limit + 1);
  await page.locator('#load-q').setInputFiles(huge);
  await page.waitForFunction(() => /huge\.json was refused: the file is [\d.]+ MiB, larger than 256\.0 MiB/.test(document.getElementById('q-file-error').textContent));
  assert.deepEqual(errors, []);
  await page.close();
});

test('a good Q-table loaded after a refused one clears “Could not load …” from the status', async () => {
  const good = join(dir, 'good.json');
  const bad = join(dir, 'bad.json');
  await writeFile(good, await goodQText());
  await writeFile(bad, '{"format": "not-ours"}');
  const { page, errors } = await openLab(env, QSD);
  await page.locator('#load-q').setInputFiles(bad);
  await waitForStatus(page, 'Could not load bad.json');
  await page.locator('#load-q').setInputFiles(good);
  await page.waitForFunction(() => window.qsdLab.loadedQ?.name === 'good.json');
  await page.evaluate(() => window.qsdLab.settled());
  assert.doesNotMatch(await statusText(page), /Could not load/);
  assert.match(await statusText(page), /Loaded good\.json/);
  assert.equal(await page.locator('#q-file-error').isVisible(), false);
  assert.deepEqual(errors, []);
  await page.close();
});

test('an invalid picked arm (2.5, 1e300, -1) is refused with a clear message, and the inspector carries on', async () => {
  const { page, errors } = await openLab(env, `${QSD}&algorithm=aware`);
  await page.getByLabel('Pick a state').check();
  await page.waitForFunction(() => window.qsdLab.pick && !document.getElementById('state-picker').hidden);
  await page.evaluate(() => window.qsdLab.settled());
  // The arm list given a value that is no cell (as a script or a stale option could).
  for (const value of ['2.5', '1e300', '-1', '4294967295', '9']) {
    await page.evaluate((v) => {
      const select = document.getElementById('pick-arm');
      select.append(new Option(`bad ${v}`, v));
      select.value = v;
      select.dispatchEvent(new Event('change', { bubbles: true }));
    }, value);
    await waitForStatus(page, `Arm over: ${value} is not a cell of this table (a whole number from 0 to 8, or not moved yet); the arm stays not moved yet.`, 5_000)
      .catch(async () => assert.fail(`${value}: status "${await statusText(page)}", pick ${JSON.stringify(await page.evaluate(() => window.qsdLab.pick))}`));
    assert.equal(await page.evaluate(() => window.qsdLab.pick.arm), null, value);
    assert.equal(await page.locator('#pick-arm').inputValue(), '', `${value}: the list shows the arm where it is`);
  }
  // One set on the picked state itself (not through the list) is never sent to the core.
  await page.evaluate(() => { window.qsdLab.pick.arm = -1; });
  await page.getByRole('button', { name: 'G2 clean' }).click();
  await waitForStatus(page, 'Inspector: Arm over: -1 is not a cell of this table');
  await page.waitForFunction(() => window.qsdLab.pick.arm === null && window.qsdLab.tableInspect?.arm === null && window.qsdLab.tableInspect.state[1] === '1');
  // A real cell still works.
  await page.locator('#pick-arm').selectOption({ label: 'G3' });
  await page.waitForFunction(() => window.qsdLab.tableInspect?.arm === 2 && window.qsdLab.pick.arm === 2);
  assert.doesNotMatch(await statusText(page), /Cannot read properties/);
  assert.deepEqual(errors, []);
  await page.close();
});
