// Lesson files: a guided sequence of steps a teacher can copy and edit
// (web/lessons/NAME.json). This module reads and checks one; a malformed file
// gets a message naming the problem (which step, which key), never a broken
// page. Pure functions: the page's lesson panel is lesson-panel.js, a step's facts
// (predictions revealed, claims checked) lesson-facts.js.

import { claimProblem, pathProblem } from './lesson-facts.js';

/**
 * What a step may ask the page to do, in order ("train" and "sweep" wait until they have
 * finished; the inspector's steps until the core has answered). `show-q` and `show-tour` tick
 * the inspector's boxes; `step-move`, `step-episode` and `finish-run` are its buttons;
 * `pick-state` and `live-state` pick the step's `pick` state or go back to the live one.
 */
export const ACTIONS = ['keep', 'train', 'sweep', 'show-greedy', 'show-optimum', 'show-q', 'show-tour', 'step-move', 'step-episode', 'finish-run', 'pick-state', 'live-state'];

/** A step's keys. */
const STEP_KEYS = ['text', 'settings', 'do', 'question', 'teacher', 'predict', 'reveal', 'check', 'show', 'pick'];

/** Why a step's prediction is malformed, or null: `{ ask, choices: [..] }` or `{ ask, number: { min, max, unit } }`. */
function predictProblem(p) {
  if (!p || typeof p !== 'object' || Array.isArray(p)) return '"predict" must be an object { ask, choices | number }';
  if (typeof p.ask !== 'string' || !p.ask.trim()) return '"predict" needs "ask", the question asked before Do it';
  if (p.choices !== undefined) {
    if (!Array.isArray(p.choices) || p.choices.length < 2 || p.choices.length > 6 || !p.choices.every((c) => typeof c === 'string' && c.trim())) return '"predict.choices" must be 2 to 6 strings';
    return null;
  }
  const n = p.number;
  if (!n || typeof n !== 'object' || !Number.isFinite(n.min) || !Number.isFinite(n.max) || n.min >= n.max) return '"predict" needs "choices" or "number": { min, max } with min < max';
  return null;
}

/** Why a step's reveal is malformed, or null: `{ text, values: { name: { of, percent?, decimals?, unit? } } }`. */
function revealProblem(r) {
  if (!r || typeof r !== 'object' || typeof r.text !== 'string' || !r.text.trim()) return '"reveal" must be { text, values }';
  const values = r.values ?? {};
  if (typeof values !== 'object' || Array.isArray(values)) return '"reveal.values" must be an object';
  for (const [name, spec] of Object.entries(values)) {
    const problem = pathProblem(spec?.of);
    if (problem) return `"reveal.values.${name}": ${problem}`;
  }
  for (const [, name] of r.text.matchAll(/\{([a-z0-9_]+)\}/g)) if (!values[name]) return `"reveal.text" names {${name}}, which "values" does not define`;
  return null;
}

/** Why a step's picked state is malformed, or null: `{ state: "0000-0001", arm: cell or null }`. */
function pickProblem(p) {
  if (!p || typeof p !== 'object' || typeof p.state !== 'string' || !/^[01-]+$/.test(p.state)) return '"pick" must be { state: text of 0, 1 and - (one per cell), arm }';
  if (p.arm !== null && p.arm !== undefined && !(Number.isInteger(p.arm) && p.arm >= 0 && p.arm < p.state.length)) return '"pick.arm" must be a cell (0-based) or null';
  return null;
}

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
    for (const key of Object.keys(step)) if (!STEP_KEYS.includes(key)) return fail(`${at}: unknown key "${key}" (allowed: ${STEP_KEYS.join(', ')})`);
    if (typeof step.text !== 'string' || !step.text.trim()) return fail(`${at}: "text" must be a non-empty string`);
    for (const key of ['question', 'teacher', 'show']) if (step[key] !== undefined && typeof step[key] !== 'string') return fail(`${at}: "${key}" must be a string`);
    if (step.show !== undefined && !/^[a-z][a-z0-9-]*$/.test(step.show)) return fail(`${at}: "show" must be the id of an element of the page`);
    const problem = (step.predict !== undefined && predictProblem(step.predict))
      || (step.reveal !== undefined && revealProblem(step.reveal))
      || (step.pick !== undefined && pickProblem(step.pick));
    if (problem) return fail(`${at}: ${problem}`);
    if (step.predict !== undefined && step.reveal === undefined) return fail(`${at}: a step that asks a prediction needs "reveal", what the page shows after Do it`);
    if (step.check !== undefined && !Array.isArray(step.check)) return fail(`${at}: "check" must be a list of claims`);
    for (const claim of step.check ?? []) {
      const p = claimProblem(claim);
      if (p) return fail(`${at}: check: ${p}`);
    }
    const settings = step.settings ?? {};
    if (typeof settings !== 'object' || Array.isArray(settings)) return fail(`${at}: "settings" must be an object of link keys and values`);
    for (const [key, value] of Object.entries(settings)) {
      if (!knownKey(key)) return fail(`${at}: settings key "${key}" is not a link key of the page`);
      if (typeof value !== 'string' && typeof value !== 'number' && typeof value !== 'boolean') return fail(`${at}: settings "${key}" must be a string or a number`);
    }
    const actions = step.do ?? [];
    if (!Array.isArray(actions) || actions.some((a) => !ACTIONS.includes(a))) return fail(`${at}: "do" must be a list of ${ACTIONS.join(', ')}`);
    if (actions.includes('pick-state') && !step.pick) return fail(`${at}: "do" has pick-state, so the step needs "pick"`);
    steps.push({
      text: step.text, question: step.question ?? '', settings, do: actions, teacher: step.teacher ?? '',
      predict: step.predict ?? null, reveal: step.reveal ?? null, check: step.check ?? [], show: step.show ?? '', pick: step.pick ?? null,
    });
  }
  return { lesson: { title: data.title, about: data.about ?? '', steps } };
}
