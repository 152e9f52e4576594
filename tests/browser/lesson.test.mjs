// Lesson links: lesson=NAME opens a guided sequence; "Do it" sets the step's settings and
// runs it, then reveals the result beside the class's prediction; Next / Back move through
// the steps, each a link of its own. Every step of every lesson in web/lessons/ is run here:
// no page error, what its question is about in view, and each fact it relies on (its
// `check`) holds on the CLI's numbers at the lesson's own settings (QSD_BIN), which are the
// page's numbers byte for byte. Teacher notes show with teacher=1 only, and Copy link leaves
// teacher=1 and presenter=1 out unless asked.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { launch, openLab, qsd, waitForStatus } from './harness.mjs';
import { holds } from '../../web/js/panels/lesson-facts.js';

const LESSONS = new URL('../../web/lessons/', import.meta.url);
const NAMES = readdirSync(LESSONS).filter((f) => f.endsWith('.json')).map((f) => f.replace(/\.json$/, '')).sort();
const lessonOf = (name) => JSON.parse(readFileSync(new URL(`${name}.json`, LESSONS), 'utf8'));

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** The CLI's flags for a core config (the JSON's snake_case keys are its flags' names). */
function flagsOf(config) {
  const flags = [];
  for (const [key, value] of Object.entries(config)) {
    if (key === 'preset' && value === null) continue;
    let text = value;
    if (key === 'objects') text = value.length ? value.join(',') : 'none';
    else if (key === 'start') text = value === null ? 'none' : String(value);
    flags.push(`--${key.replace(/_/g, '-')}`, String(text));
  }
  return flags;
}

const cliCache = new Map();
/** What `qsd ARGS --format json` prints (once per argument list). */
function cli(args) {
  const key = args.join(' ');
  // Training is spread over one thread: four engineers share two cores (the output is the same for any count).
  const threads = args[0] === 'optimum' ? [] : ['--threads', '1'];
  if (!cliCache.has(key)) cliCache.set(key, qsd([...args, ...threads, '--format', 'json'], { maxBuffer: 256 << 20 }));
  return cliCache.get(key);
}

/**
 * The step's sources as the CLI computes them at the page's settings: the page's result, kept
 * result and sweep must be the CLI's JSON for their configs (byte for byte for a training),
 * the shortest tour the CLI's; the inspector's numbers are the core's own (through the wasm).
 */
function cliSources(page) {
  const out = { inspect: page.inspect, picked: page.picked };
  for (const key of ['result', 'pinned']) {
    if (!page[key]) continue;
    const text = cli(['train', ...flagsOf(page[key].config)]);
    assert.deepEqual(page[key], JSON.parse(text), `the page's ${key} is the CLI's for its settings`);
    out[key] = JSON.parse(text);
  }
  if (page.rawResult) assert.equal(page.rawResult.replace(/\n$/, ''), cli(['train', ...flagsOf(page.result.config)]).replace(/\n$/, ''), 'Export JSON is byte for byte the CLI');
  if (page.sweep) {
    const scales = page.sweep.results.map((r) => r.scale).join(',');
    const text = cli(['sweep', ...flagsOf(page.sweep.config), '--scales', scales]);
    assert.deepEqual(page.sweep, JSON.parse(text), 'the page\'s sweep is the CLI\'s');
    out.sweep = JSON.parse(text);
  }
  if (page.optimum) {
    const opt = JSON.parse(cli(['optimum', ...flagsOf(page.optimumConfig)]));
    assert.equal(page.optimum.optimal_tour_length, opt.optimal_tour_length, 'the page\'s shortest tour is the CLI\'s');
    assert.deepEqual(page.optimum.tour, opt.tour);
    out.optimum = opt;
  }
  return out;
}

/** Press Do it and wait until the step has run and the page has settled. */
async function doIt(page) {
  await page.getByRole('button', { name: 'Do it', exact: true }).click();
  await page.waitForFunction(() => document.getElementById('lesson-do').getAttribute('aria-disabled') === 'false', null, { timeout: 900_000 });
  await page.evaluate(() => window.qsdLab.settled());
}

/** Whether the element with `id` is at least partly inside the window. */
const inView = (page, id) => page.evaluate((i) => {
  const r = document.getElementById(i).getBoundingClientRect();
  return r.bottom > 0 && r.top < window.innerHeight && r.width > 0;
}, id);

/** The sources the page holds now, and the config its shortest tour is of. */
const pageSources = (page) => page.evaluate(() => {
  const s = window.qsdLab.lessonSources;
  return { ...s, rawResult: window.qsdLab.lastResultJson, optimumConfig: window.qsdLab.config };
});

for (const name of NAMES) {
  test(`lesson ${name}: every step runs without a page error and its facts hold on the CLI's numbers`, async () => {
    const lesson = lessonOf(name);
    const n = lesson.steps.length;
    const { page, errors } = await openLab(env, `lesson=${name}`);
    for (const [i, step] of lesson.steps.entries()) {
      const at = `${name} step ${i + 1}`;
      await page.getByRole('region', { name: new RegExp(`step ${i + 1} of ${n}`) }).waitFor();
      assert.ok(step.teacher && step.teacher.length > 40, `${at} has teacher notes`);
      assert.equal(await page.locator('#lesson-teacher').isVisible(), false, `${at}: a student's link shows no teacher notes`);
      if (step.predict?.choices) await page.getByRole('radio', { name: step.predict.choices[0], exact: true }).check();
      else if (step.predict?.number) await page.getByLabel('Your prediction').fill(String(step.predict.number.min));
      await doIt(page);
      if (step.reveal) {
        const reveal = page.locator('#lesson-reveal');
        assert.ok(await reveal.isVisible(), `${at}: the result is revealed`);
        const text = await reveal.textContent();
        assert.doesNotMatch(text, /cannot show|…|NaN|undefined/, `${at}: ${text}`);
        if (step.predict) assert.match(text, /^You predicted .+; the page shows /, `${at}: ${text}`);
      }
      if (step.show) assert.ok(await inView(page, step.show), `${at}: #${step.show} is in view after Do it`);
      const sources = cliSources(await pageSources(page));
      for (const claim of step.check) {
        const r = holds(sources, claim);
        assert.ok(r.ok, `${at}: ${claim.why ?? ''}: ${r.text}`);
      }
      assert.ok(step.check.length > 0, `${at} checks the fact its question relies on`);
      assert.deepEqual(errors, [], at);
      if (i + 1 < n) {
        await page.getByRole('button', { name: 'Next', exact: true }).click();
        assert.match(new URL(page.url()).hash, new RegExp(`step=${i + 2}(&|$)`));
      }
    }
    await page.close();
  });
}

test('there are at least six lessons, among them the three new ones', () => {
  assert.ok(NAMES.length >= 6, NAMES.join(', '));
  for (const needed of ['what-does-s-do', 'how-close-to-the-shortest-tour', 'large-s-breaks-the-task', 'values-spreading', 'reproduce-table-iii', 'be-the-arm']) assert.ok(NAMES.includes(needed), needed);
});

test('a claim that does not hold is reported (the checks can fail)', () => {
  const sources = { result: { table: { max_success_rate: 0.86 } }, pinned: { table: { max_success_rate: 0.62 } } };
  assert.equal(holds(sources, { value: 'result.table.max_success_rate', op: '<', than: 'pinned.table.max_success_rate' }).ok, false);
  assert.equal(holds(sources, { value: 'result.table.max_success_rate', op: '>', than: 'pinned.table.max_success_rate', by: 0.3 }).ok, false);
  assert.equal(holds(sources, { value: 'result.table.max_success_rate', op: 'between', range: [0.9, 1] }).ok, false);
  assert.equal(holds(sources, { value: 'sweep.optimum_scale', op: '=', than: 0.1 }).ok, false, 'a missing source fails');
  assert.equal(holds(sources, { value: 'result.table.max_success_rate', op: '>', than: 'pinned.table.max_success_rate', by: 0.2 }).ok, true);
});

test('teacher notes: absent from a student\'s link, shown with teacher=1; Copy link drops teacher=1 and presenter=1 unless asked', async () => {
  const student = await openLab(env, 'lesson=what-does-s-do&runs=10');
  await student.page.getByRole('region', { name: /step 1 of 4/ }).waitFor();
  assert.equal(await student.page.locator('#lesson-teacher').isVisible(), false);
  assert.equal((await student.page.locator('#lesson-teacher-text').textContent()).trim(), '', 'the notes are not even in the page');
  await student.page.close();

  await env.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: env.url });
  const { page, errors } = await openLab(env, 'lesson=what-does-s-do&runs=10&teacher=1&presenter=1');
  const notes = page.getByRole('complementary', { name: 'Teacher notes' });
  await notes.waitFor();
  assert.match(await notes.textContent(), /Answer: about 86%/);
  await page.getByRole('button', { name: 'Next', exact: true }).click();
  await page.getByRole('region', { name: /step 2 of 4/ }).waitFor();
  assert.match(await notes.textContent(), /hardly any less/, 'each step has its own notes');

  const copied = async () => {
    await page.getByRole('button', { name: 'Copy link', exact: true }).click();
    await waitForStatus(page, 'Link copied');
    return new URL(await page.evaluate(() => navigator.clipboard.readText())).hash;
  };
  const plain = await copied();
  assert.doesNotMatch(plain, /teacher=|presenter=/, `the students' link: ${plain}`);
  assert.match(plain, /lesson=what-does-s-do/);
  assert.match(plain, /step=2/);
  assert.match(page.url(), /teacher=1/, 'the teacher\'s own page keeps its notes');
  await page.getByLabel('Include teacher/presenter view in the link').check();
  const full = await copied();
  assert.match(full, /teacher=1/);
  assert.match(full, /presenter=1/);

  const other = await openLab(env, plain.slice(1));
  await other.page.getByRole('region', { name: /step 2 of 4/ }).waitFor();
  assert.equal(await other.page.locator('#lesson-teacher').isVisible(), false, 'the copied link opens without the notes');
  await other.page.close();
  assert.deepEqual(errors, []);
  await page.close();
});

test('a prediction is revealed beside the result; a bad prediction or step gets one line, never an exception', async () => {
  const { page, errors } = await openLab(env, 'lesson=what-does-s-do');
  await page.getByRole('region', { name: /step 1 of 4/ }).waitFor();
  const box = page.getByLabel('Your prediction');
  for (const [bad, why] of [['lots', /is not a number/], ['150', /is out of range: type a number from 0 to 100/]]) {
    await box.fill(bad);
    await page.getByRole('button', { name: 'Do it', exact: true }).click();
    const line = page.locator('#lesson-predict-error');
    await line.waitFor();
    assert.match(await line.textContent(), why);
    assert.equal(await page.evaluate(() => window.qsdLab.run.status), 'idle', 'nothing ran');
  }
  await box.fill('70');
  await doIt(page);
  assert.equal(await page.locator('#lesson-predict-error').isVisible(), false);
  assert.match(await page.locator('#lesson-reveal').textContent(), /^You predicted 70%; the page shows a highest success rate of 85\.8%/);
  await page.getByRole('button', { name: 'Next', exact: true }).click();
  await page.getByRole('region', { name: /step 2 of 4/ }).waitFor();
  assert.equal(await page.locator('#lesson-reveal').isVisible(), false, 'a new step reveals nothing before its Do it');
  await doIt(page);
  assert.match(await page.locator('#lesson-reveal').textContent(), /^You made no prediction; the page shows a mean distance per episode of 13\.23 cells with s = 0\.1 against 13\.38/);
  assert.equal(await page.evaluate(() => window.qsdLab.keptCount), 1, 'the s = 0 result was kept');
  assert.deepEqual(errors, []);
  await page.close();

  const far = await openLab(env, 'lesson=what-does-s-do&step=9&runs=10');
  await far.page.getByRole('region', { name: /step 4 of 4/ }).waitFor();
  assert.match(await far.page.locator('#lesson-message').textContent(), /^This lesson has 4 steps, so there is no step 9: showing step 4\.$/);
  assert.deepEqual(far.errors, []);
  await far.page.close();
});

test('a lesson that cannot be opened says why, and the lab works', async () => {
  for (const [name, why] of [['no-such-lesson', /no-such-lesson\.json was not found/], ['Bad_Name', /not a name|lowercase words/]]) {
    const { page } = await openLab(env, `lesson=${name}&runs=10`);
    await page.waitForFunction(() => !document.getElementById('lesson').hidden || document.getElementById('url-warnings').hidden === false);
    const text = `${await page.locator('#lesson').textContent()} ${await page.locator('#url-warnings').textContent()}`;
    assert.match(text, why);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
    await page.close();
  }
});

/** axe-core's WCAG 2.2 AA violations in the page as it is now (as phone.test.mjs runs it). */
async function violations(page) {
  await page.addScriptTag({ content: await readFile(new URL('../../node_modules/axe-core/axe.min.js', import.meta.url), 'utf8') });
  return page.evaluate(async () => {
    const result = await window.axe.run(document, { runOnly: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'] });
    return result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).slice(0, 4).join(', ')}`);
  });
}

test('axe-core finds no WCAG 2.2 AA violation in a lesson: a prediction asked, refused, revealed, with teacher notes, on a desktop and a phone', async () => {
  const found = [];
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    const { page, errors } = await openLab(env, 'lesson=how-close-to-the-shortest-tour&step=2&runs=20&teacher=1');
    await page.setViewportSize({ width, height });
    await page.getByRole('region', { name: /step 2 of 4/ }).waitFor();
    for (const v of await violations(page)) found.push(`${width}: choices: ${v}`);
    await page.getByRole('radio', { name: 'About 9', exact: true }).check();
    await doIt(page);
    for (const v of await violations(page)) found.push(`${width}: revealed: ${v}`);
    await page.getByRole('button', { name: 'Back', exact: true }).click();
    await page.getByRole('region', { name: /step 1 of 4/ }).waitFor();
    await page.getByLabel('Your prediction').fill('many');
    await page.getByRole('button', { name: 'Do it', exact: true }).click();
    await page.locator('#lesson-predict-error').waitFor();
    for (const v of await violations(page)) found.push(`${width}: refused: ${v}`);
    assert.deepEqual(errors, []);
    await page.close();
  }
  assert.deepEqual(found, []);
});
