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
  ];
  for (const [data, want] of cases) {
    const r = checkLesson(data, known);
    assert.ok(r.error?.startsWith(want), `${JSON.stringify(data)}: ${r.error}`);
  }
  assert.deepEqual(checkLesson(good, known).lesson.steps[0].do, []);
});
