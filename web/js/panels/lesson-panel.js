// The lesson panel: `lesson=NAME` (and `step=N`) in the link opens a guided
// sequence from web/lessons/NAME.json — the step's text, a prediction asked
// first (lesson-predict.js), Back / Next (each step is a link of its own) and
// "Do it", which sets the step's settings and runs what the step asks
// (lesson-do.js), then reveals the result beside the prediction (lesson-facts.js)
// and brings what the question is about into view. `teacher=1` shows the step's
// teacher notes. A malformed or missing lesson, or a step it does not have, gets
// a one-line message naming the problem.

import { fieldOfUrl } from '../app/state.js';
import { pinned } from '../app/compare.js';
import { checkLesson, NAME, settingsKey } from './lesson.js';
import { revealText } from './lesson-facts.js';
import { predictionProblem, readPrediction, showPrediction } from './lesson-predict.js';
import { runStep } from './lesson-do.js';

const $ = (id) => document.getElementById(id);

/** A JSON text parsed once (the same text gives the same object). */
const parsed = new Map();
function parseOnce(text) {
  if (typeof text !== 'string') return null;
  if (!parsed.has(text)) {
    if (parsed.size > 8) parsed.clear();
    parsed.set(text, JSON.parse(text));
  }
  return parsed.get(text);
}

/** Bring `el` into view unless it is already wholly in the window (or as much of it as fits). */
function bringIntoView(el) {
  const r = el.getBoundingClientRect();
  const h = window.innerHeight || document.documentElement.clientHeight;
  const inView = r.top >= 0 && (r.bottom <= h || r.top < h * 0.25);
  // Centred when it fits, so a bar docked at the top of a phone's screen never covers it.
  if (!inView) el.scrollIntoView({ block: r.height > h * 0.6 ? 'start' : 'center' });
}

/** The element a step's question is about: its `show`, else the sweep's tables, the table picture or the curves. */
function aboutOf(step) {
  if (step.show && $(step.show)) return $(step.show);
  if (step.do.includes('sweep')) return $('panel-sweep');
  if (step.do.some((a) => a.startsWith('show-') || a.includes('state') || a.startsWith('step-') || a === 'finish-run')) return $('table-canvas');
  return $('charts-heading').parentElement;
}

/** @param {object} app the page (main.js) */
export function createLessonPanel(app) {
  const { session } = app;
  const panel = $('lesson');
  let shown = null; // { name, lesson }
  /** The lesson and step the panel shows now ("name#step"): its prediction form is kept while it is. */
  let shownStep = '';
  /** The step whose result has been revealed ("name#step", '' none): its question stays shown. */
  let revealedStep = '';

  function close(message) {
    panel.hidden = !message;
    $('lesson-title').textContent = message ? 'Lesson' : '';
    $('lesson-text').textContent = '';
    $('lesson-message').textContent = message ?? '';
    $('lesson-message').hidden = !message;
    for (const id of ['lesson-question', 'lesson-nav', 'lesson-predict', 'lesson-reveal', 'lesson-teacher']) $(id).hidden = true;
    shown = null;
    shownStep = '';
  }

  /** The step shown (1-based), within the lesson. */
  const stepOf = (lesson) => Math.min(lesson.steps.length, Math.max(1, Math.round(session.state.step) || 1));

  async function load(name) {
    if (!NAME.test(name)) return { error: `the name must be lowercase words joined by hyphens, got "${name}"` };
    let data;
    try {
      const response = await fetch(new URL(`../../lessons/${name}.json`, import.meta.url));
      if (!response.ok) return { error: `web/lessons/${name}.json was not found (${response.status})` };
      data = JSON.parse(await response.text());
    } catch (e) {
      return { error: `web/lessons/${name}.json is not valid JSON (${e.message})` };
    }
    return checkLesson(data, (key) => settingsKey(key, fieldOfUrl));
  }

  /** What a step's facts are read from: the core's JSON the page holds now. */
  function sources() {
    return {
      result: parseOnce(session.result?.json),
      pinned: parseOnce(pinned(session.kept)?.json),
      sweep: parseOnce(session.sweep.last?.json),
      optimum: session.optimum,
      inspect: session.inspect.answer,
      picked: session.inspect.pickedRow ?? null,
    };
  }

  /** Show the lesson and step the settings name (after the link is read, and on every change of it). */
  async function show() {
    const { lesson: name } = session.state;
    if (!name) return close(null);
    if (shown?.name !== name) {
      const r = await load(name);
      if (r.error) return close(`The lesson "${name}" cannot be opened: ${r.error}.`);
      shown = { name, lesson: r.lesson };
    }
    const { lesson } = shown;
    const asked = Math.round(session.state.step) || 1;
    const i = stepOf(lesson);
    const s = lesson.steps[i - 1];
    panel.hidden = false;
    $('lesson-title').textContent = `${lesson.title} — step ${i} of ${lesson.steps.length}`;
    $('lesson-message').hidden = asked === i;
    $('lesson-message').textContent = asked === i ? '' : `This lesson has ${lesson.steps.length} steps, so there is no step ${asked}: showing step ${i}.`;
    $('lesson-text').textContent = s.text;
    // A step that asks a prediction first keeps its question (which may tell) until Do it.
    $('lesson-question').hidden = !s.question || (Boolean(s.predict) && revealedStep !== `${name}#${i}`);
    $('lesson-question-text').textContent = s.question;
    $('lesson-teacher').hidden = !(session.state.teacher && s.teacher);
    $('lesson-teacher-text').textContent = session.state.teacher ? s.teacher : '';
    $('lesson-nav').hidden = false;
    $('lesson-back').hidden = i <= 1;
    $('lesson-next').hidden = i >= lesson.steps.length;
    // A step with nothing to run still has a Do it when it reveals or shows something.
    $('lesson-do').hidden = s.do.length === 0 && Object.keys(s.settings).length === 0 && !s.reveal && !s.show;
    // A new step starts with an empty prediction and nothing revealed; the same step (its
    // settings read again while Do it runs) keeps what the class typed.
    const key = `${name}#${i}`;
    if (key !== shownStep) {
      shownStep = key;
      showPrediction(s.predict);
      $('lesson-reveal').hidden = true;
      $('lesson-reveal').textContent = '';
      revealedStep = '';
      $('lesson-question').hidden = !s.question || Boolean(s.predict);
    }
  }

  /** After Do it: what the class predicted beside what the page shows. */
  function reveal(s, prediction) {
    if (!s.reveal) return;
    const r = revealText(sources(), s.reveal);
    const said = 'error' in r ? `The page cannot show the result yet: ${r.error}; do the lesson's earlier steps first.` : `The page shows ${r.text}`;
    const before = !s.predict ? '' : prediction.text ? `You predicted ${prediction.text}; ` : 'You made no prediction; ';
    $('lesson-reveal').textContent = `${before}${before ? said.charAt(0).toLowerCase() + said.slice(1) : said}`;
    $('lesson-reveal').hidden = false;
    $('lesson-question').hidden = !s.question;
    revealedStep = shownStep;
  }

  async function doIt() {
    if (!shown) return;
    const s = shown.lesson.steps[stepOf(shown.lesson) - 1];
    const prediction = readPrediction(s.predict);
    if (prediction.error) return predictionProblem(prediction.error);
    predictionProblem(null);
    const button = $('lesson-do');
    if (button.getAttribute('aria-disabled') === 'true') return;
    button.setAttribute('aria-disabled', 'true');
    try {
      if (!(await runStep(app, s))) return;
      app.store.flush?.();
      reveal(s, prediction);
      bringIntoView(aboutOf(s));
    } catch (e) {
      // Never an exception on the page: say what went wrong in the lesson's own line.
      $('lesson-message').textContent = `Do it stopped: ${e.message}`;
      $('lesson-message').hidden = false;
    } finally {
      button.setAttribute('aria-disabled', 'false');
    }
  }

  /** Go to another step: the link says which (it stays shareable), the settings stay as they are. */
  function go(by) {
    session.state.step = Math.max(1, Math.min(shown.lesson.steps.length, stepOf(shown.lesson) + by));
    show();
    $('lesson-title').focus();
  }

  $('lesson-do').addEventListener('click', doIt);
  $('lesson-back').addEventListener('click', () => go(-1));
  $('lesson-next').addEventListener('click', () => go(1));
  $('lesson-close').addEventListener('click', () => {
    Object.assign(session.state, { lesson: '', step: 1 });
    close(null);
  });

  return { show, sources };
}
