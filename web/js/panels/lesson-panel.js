// The lesson panel: `lesson=NAME` (and `step=N`) in the link opens a guided
// sequence from web/lessons/NAME.json — the step's text, a question for the
// class, Back / Next (each step is a link of its own) and "Do it", which sets
// the step's settings and runs what the step asks (keep, train, sweep, show a
// policy). A malformed or missing lesson gets a message naming the problem.

import { say } from '../app/notices.js';
import { fieldOfUrl, serialiseHash } from '../app/state.js';
import { checkLesson, NAME, settingsKey } from './lesson.js';

const $ = (id) => document.getElementById(id);

/** Resolves once `done()` is true (checked every 50 ms), or after `ms`. */
function until(done, ms = 120_000) {
  return new Promise((resolve) => {
    const start = performance.now();
    const tick = () => (done() || performance.now() - start > ms ? resolve() : setTimeout(tick, 50));
    tick();
  });
}

/** @param {object} app the page (main.js) */
export function createLessonPanel(app) {
  const { session } = app;
  const panel = $('lesson');
  let shown = null; // { name, lesson }

  function close(message) {
    panel.hidden = !message;
    $('lesson-title').textContent = message ? 'Lesson' : '';
    $('lesson-text').textContent = message ?? '';
    $('lesson-question').hidden = true;
    $('lesson-nav').hidden = true;
    shown = null;
  }

  /** The step shown (1-based): the link's, a whole number within the lesson (the link reader refuses a fraction). */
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
    const i = stepOf(lesson);
    const s = lesson.steps[i - 1];
    panel.hidden = false;
    $('lesson-title').textContent = `${lesson.title} — step ${i} of ${lesson.steps.length}`;
    $('lesson-text').textContent = s.text;
    $('lesson-question').hidden = !s.question;
    $('lesson-question-text').textContent = s.question;
    $('lesson-nav').hidden = false;
    $('lesson-back').hidden = i <= 1;
    $('lesson-next').hidden = i >= lesson.steps.length;
    $('lesson-do').hidden = s.do.length === 0 && Object.keys(s.settings).length === 0;
  }

  /** Set the step's settings (through the core's rule, as a link would) without retraining by itself. */
  async function apply(settings) {
    const params = new URLSearchParams(serialiseHash(session.state));
    for (const [k, v] of Object.entries(settings)) params.set(k, String(v));
    clearTimeout(session.retrainTimer);
    session.retrainTimer = 0;
    // The rest of the link is the page's own (valid): a warning is about the lesson's settings.
    await app.actions.loadLink(params.toString().replace(/%2C/gi, ','), { what: 'Lesson setting' });
  }

  async function doIt() {
    if (!shown) return;
    const s = shown.lesson.steps[stepOf(shown.lesson) - 1];
    const button = $('lesson-do');
    button.setAttribute('aria-disabled', 'true');
    try {
      let applied = false;
      const settle = async () => {
        if (applied) return;
        applied = true;
        await apply(s.settings);
      };
      for (const action of s.do) {
        if (action === 'keep') {
          if (session.run.curves) $('keep').click();
          continue;
        }
        await settle();
        if (action === 'train') {
          const before = session.run.id;
          $('train').click();
          // Train decides at once once the controls have settled (a refusal, a declined long-run
          // confirm, or a start): after that and one task, a run that has not started never will.
          await app.views.controls.settled();
          await new Promise((resolve) => setTimeout(resolve, 0));
          if (session.run.id === before && session.run.status !== 'running') return;
          await until(() => session.run.id !== before && session.run.status !== 'running');
        } else if (action === 'sweep') {
          const before = session.sweep.last;
          // Its plan is the core's (a worker request): wait for that decision, not a clock.
          await app.actions.sweep();
          if (!session.sweep.active) return;
          await until(() => !session.sweep.active && session.sweep.last !== before, 600_000);
        } else if (action === 'show-greedy') $('show-greedy').click();
        else if (action === 'show-optimum') $('show-optimum').click();
      }
      await settle();
      if (s.question) say(`Ask the class: ${s.question}`, true);
      // Bring what the question is about into view: the sweep's tables, else the stage's curves
      // (on a wide screen the stage is always in view; on a phone it is above the lesson).
      const about = s.do.includes('sweep') ? $('panel-sweep') : s.do.some((a) => a.startsWith('show-')) ? $('table-canvas') : $('charts-heading').parentElement;
      about.scrollIntoView({ block: 'nearest' });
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

  return { show };
}
