// Every lesson file in web/lessons/ is valid; a malformed one is refused with a message
// naming the problem.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdir, readFile } from 'node:fs/promises';
import { checkLesson, NAME, settingsKey } from '../../web/js/panels/lesson.js';
import { fieldOfUrl } from '../../web/js/app/state.js';
import { loadCore } from '../browser/core-node.mjs';

const LESSONS = new URL('../../web/lessons/', import.meta.url);
// The page's link keys, as the page knows them: the core's schema (its wasm under Node) and
// the page's own settings.
await loadCore();
const known = (key) => settingsKey(key, fieldOfUrl);

test('every lesson file is valid and named for its link', async () => {
  const files = (await readdir(LESSONS)).filter((f) => f.endsWith('.json'));
  assert.ok(files.length >= 3, `${files.length} lessons`);
  for (const file of files) {
    assert.match(file.replace(/\.json$/, ''), NAME, file);
    const r = checkLesson(JSON.parse(await readFile(new URL(file, LESSONS), 'utf8')), known);
    assert.ok(!r.error, `${file}: ${r.error}`);
    assert.ok(r.lesson.steps.every((s) => s.question), `${file}: every step asks the class something`);
    assert.ok(r.lesson.steps.every((s) => s.teacher), `${file}: every step has teacher notes`);
    assert.ok(r.lesson.steps.every((s) => s.check.length > 0), `${file}: every step checks the fact its question relies on`);
  }
});

test('a malformed lesson names its problem', () => {
  const good = { title: 'T', steps: [{ text: 'x' }] };
  const cases = [
    [[], 'the file is not a JSON object'],
    [{ steps: [] }, '"title" must be a non-empty string'],
    [{ title: 'T', steps: [] }, '"steps" must be a list of 1 to 50 steps'],
    [{ ...good, colour: 1 }, 'unknown key "colour"'],
    [{ title: 'T', steps: [{ text: '' }] }, 'step 1: "text" must be a non-empty string'],
    [{ title: 'T', steps: [{ text: 'x' }, { text: 'y', settings: { alhpa: '0.1' } }] }, 'step 2: settings key "alhpa" is not a link key'],
    [{ title: 'T', steps: [{ text: 'x', do: ['dance'] }] }, 'step 1: "do" must be a list of keep, train, sweep, show-greedy, show-optimum'],
    [{ title: 'T', steps: [{ text: 'x', predict: { ask: 'How far?' } }] }, 'step 1: "predict" needs "choices" or "number"'],
    [{ title: 'T', steps: [{ text: 'x', predict: { ask: 'Which?', choices: ['a'] } }] }, 'step 1: "predict.choices" must be 2 to 6 strings'],
    [{ title: 'T', steps: [{ text: 'x', predict: { ask: 'How far?', number: { min: 0, max: 9 } } }] }, 'step 1: a step that asks a prediction needs "reveal"'],
    [{ title: 'T', steps: [{ text: 'x', reveal: { text: 'got {v}', values: {} } }] }, 'step 1: "reveal.text" names {v}'],
    [{ title: 'T', steps: [{ text: 'x', reveal: { text: '{v}', values: { v: { of: 'results.table' } } } }] }, 'step 1: "reveal.values.v": "results.table" starts with results'],
    [{ title: 'T', steps: [{ text: 'x', check: [{ value: 'result.table.total_distance', op: '<<', than: 1 }] }] }, 'step 1: check: check op must be one of'],
    [{ title: 'T', steps: [{ text: 'x', check: [{ value: 'result.greedy.sequence|median', op: '=', than: 1 }] }] }, 'step 1: check: "result.greedy.sequence|median" uses |median'],
    [{ title: 'T', steps: [{ text: 'x', do: ['pick-state'] }] }, 'step 1: "do" has pick-state, so the step needs "pick"'],
    [{ title: 'T', steps: [{ text: 'x', teacher: 3 }] }, 'step 1: "teacher" must be a string'],
  ];
  for (const [data, want] of cases) {
    const r = checkLesson(data, known);
    assert.ok(r.error?.startsWith(want), `${JSON.stringify(data)}: ${r.error}`);
  }
  assert.deepEqual(checkLesson(good, known).lesson.steps[0].do, []);
});

test('a fact is read from the sources by its path, reduced and shown as the page shows it', async () => {
  const { read, holds, revealText } = await import('../../web/js/panels/lesson-facts.js');
  const sources = { result: { greedy: { sequence: [7, 7, 7] }, table: { max_success_rate: 0.858 } }, sweep: { results: [{ scale: 0, v: 1 }, { scale: 0.2, v: 2 }] }, inspect: { next: [0, 0.3, -1] } };
  assert.deepEqual(read(sources, 'result.greedy.sequence|distinct'), { value: 1 });
  assert.deepEqual(read(sources, 'sweep.results[scale=0.2].v'), { value: 2 });
  assert.deepEqual(read(sources, 'inspect.next|argmax'), { value: 1 });
  assert.deepEqual(read(sources, 'inspect.next[2]'), { value: -1 });
  assert.deepEqual(read(sources, 'pinned.table'), { error: 'no result is kept yet' });
  assert.equal(holds(sources, { value: 'inspect.next|nonzero', op: '=', than: 2 }).ok, true);
  assert.equal(holds(sources, { value: 'inspect.next|nonzero', op: '=', than: 3 }).ok, false);
  assert.deepEqual(revealText(sources, { text: '{p} on {c}: {s}', values: { p: { of: 'result.table.max_success_rate', percent: true }, c: { of: 'inspect.next|argmax', cell: true }, s: { of: 'result.greedy.sequence', cells: true } } }), { text: '85.8% on G2: G8 → G8 → G8' });
});
