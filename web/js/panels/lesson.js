// Lesson files: a guided sequence of steps a teacher can copy and edit
// (web/lessons/NAME.json). This module reads and checks one; a malformed file
// gets a message naming the problem (which step, which key), never a broken
// page. Pure functions: the page's lesson panel is lesson-panel.js.

/** What a step may ask the page to do, in order ("train" waits until it has finished). */
export const ACTIONS = ['keep', 'train', 'sweep', 'show-greedy', 'show-optimum'];

/**
 * Whether a step's settings may name `key`: any link key of the page but the lesson's own.
 * @param {(key: string) => string|undefined} fieldOfUrl state.js's lookup
 */
export function settingsKey(key, fieldOfUrl) {
  return fieldOfUrl(key) !== undefined && key !== 'lesson' && key !== 'step';
}

/** A lesson's name in a link: lowercase words joined by hyphens. */
export const NAME = /^[a-z0-9]+(-[a-z0-9]+)*$/;

/**
 * Check a parsed lesson file.
 * @param {any} data the parsed JSON
 * @param {(key: string) => boolean} knownKey whether a settings key is a URL key of the page
 * @returns {{ lesson: { title: string, about: string, steps: object[] } } | { error: string }}
 */
export function checkLesson(data, knownKey) {
  const fail = (error) => ({ error });
  if (!data || typeof data !== 'object' || Array.isArray(data)) return fail('the file is not a JSON object');
  if (typeof data.title !== 'string' || !data.title.trim()) return fail('"title" must be a non-empty string');
  if (data.about !== undefined && typeof data.about !== 'string') return fail('"about" must be a string');
  if (!Array.isArray(data.steps) || data.steps.length === 0 || data.steps.length > 50) return fail('"steps" must be a list of 1 to 50 steps');
  for (const key of Object.keys(data)) if (!['title', 'about', 'steps'].includes(key)) return fail(`unknown key "${key}" (allowed: title, about, steps)`);
  const steps = [];
  for (const [i, step] of data.steps.entries()) {
    const at = `step ${i + 1}`;
    if (!step || typeof step !== 'object' || Array.isArray(step)) return fail(`${at} is not an object`);
    for (const key of Object.keys(step)) if (!['text', 'settings', 'do', 'question'].includes(key)) return fail(`${at}: unknown key "${key}" (allowed: text, settings, do, question)`);
    if (typeof step.text !== 'string' || !step.text.trim()) return fail(`${at}: "text" must be a non-empty string`);
    if (step.question !== undefined && typeof step.question !== 'string') return fail(`${at}: "question" must be a string`);
    const settings = step.settings ?? {};
    if (typeof settings !== 'object' || Array.isArray(settings)) return fail(`${at}: "settings" must be an object of link keys and values`);
    for (const [key, value] of Object.entries(settings)) {
      if (!knownKey(key)) return fail(`${at}: settings key "${key}" is not a link key of the page`);
      if (typeof value !== 'string' && typeof value !== 'number' && typeof value !== 'boolean') return fail(`${at}: settings "${key}" must be a string or a number`);
    }
    const actions = step.do ?? [];
    if (!Array.isArray(actions) || actions.some((a) => !ACTIONS.includes(a))) return fail(`${at}: "do" must be a list of ${ACTIONS.join(', ')}`);
    steps.push({ text: step.text, question: step.question ?? '', settings, do: actions });
  }
  return { lesson: { title: data.title, about: data.about ?? '', steps } };
}
