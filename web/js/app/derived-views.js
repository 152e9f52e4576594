// The views that describe the settings or the run, each a function of the
// session alone, drawn again by the store (store.js) after every change: the
// link, the pictures' grid, the buttons, the current curve and its caption,
// the greedy gap and summary, the state picker, a status that outlived its
// settings, the core's warnings, the A/B comparison, and the record a reload
// reads. None of them remembers what it drew last time except to skip
// redundant work, so none can be left describing an older configuration.

import { showGrid } from './grid-sync.js';
import { toConfig } from './state.js';
import { gapText, runLabel, runNames } from './labels.js';
import { say } from './notices.js';

const $ = (id) => document.getElementById(id);

/** The JSON key of the settings' config (what a run's `key` is compared with). */
export const settingsKey = (session) => JSON.stringify(toConfig(session.state));

/**
 * The caption of the current curve: whose run it is, and whether it is still the settings'.
 * @returns {{ text: string, title: string }}
 */
export function runCaption(session) {
  const { run, state } = session;
  if (!run.config) return { text: 'current run', title: '' };
  const finished = run.status === 'finished';
  const { label, plain } = runNames(run.config, finished);
  if (run.preview) return { text: `preview: ${state.classroom ? plain : label}, ${run.config.runs} of ${state.runs} runs (all of them when the slider is released)`, title: label };
  if (run.key === settingsKey(session)) return { text: `current run: ${state.classroom ? plain : label}`, title: label };
  return { text: `last run: ${runLabel(run.config, finished)} (not the settings shown now; press Train)`, title: label };
}

/** The sentence under the legend about run 1's greedy tour ('' when there is none to show). */
export function gapCaption(session) {
  const { result, run } = session;
  if (!result || result.runId !== run.id) return '';
  const gap = gapText(result.parsed.greedy);
  if (!gap) return '';
  return JSON.stringify(result.config) === settingsKey(session) ? gap : `For the last run (${runLabel(result.config, true)}): ${gap}`;
}

/** @param {object} app the page (main.js) */
export function registerDerivedViews(app) {
  const { store, session } = app;

  // The link always states the settings (once the link the page was opened with is read,
  // and never while an edited link is still being read: the edit would be lost).
  store.view('link', () => {
    if (session.engine.linkRead && !session.hashPending) app.hash.writeHash();
  });

  // The table and the arm show the settings' grid.
  store.view('grid', () => showGrid(app));

  store.view('buttons', () => app.buttons.update());

  // The current run's curves, drawn again when new ones arrive (or none: after Reset).
  let drawnCurves = [];
  store.view('curves', () => {
    const { run } = session;
    const finished = run.status === 'finished';
    const from = [run.curves, run.stderr, run.config, finished, run.preview];
    if (from.every((v, i) => v === drawnCurves[i])) return;
    drawnCurves = from;
    if (!run.curves || !run.config) return app.views.charts.setCurrent(null, '', '', null);
    const { label, plain } = runNames(run.config, finished);
    const what = run.preview ? `preview, ${run.config.runs} runs` : 'current';
    app.views.charts.setCurrent(run.curves, `${label} (${what})`, `${plain} (${what})`, run.stderr);
  });

  store.view('run-caption', () => {
    const { text, title } = runCaption(session);
    const el = $('current-label');
    if (el.textContent !== text) el.textContent = text;
    el.title = title;
  });

  store.view('gap', () => {
    const text = gapCaption(session);
    const el = $('gap-text');
    if (el.textContent !== text) el.textContent = text;
    el.hidden = !text;
  });

  // A finished run's status sentence describes its settings: once they change (and no new run
  // says otherwise), the status says the numbers are the last run's.
  store.view('status', () => {
    const about = session.statusAbout;
    if (!about || about === settingsKey(session) || session.run.status === 'running') return;
    // With "Retrain on change" a new run follows at once and says so itself.
    if (session.state.auto && !session.retrainBlocked) return;
    session.statusAbout = null;
    const config = JSON.parse(about);
    say(`Settings changed: the curves and figures still show the last run (${runLabel(config, true)}). Press Train for the settings shown now.`, true);
  });

  store.view('greedy-summary', () => app.greedySummary.update());
  store.view('picker', () => app.picker.sync());
  store.view('play', () => app.play.render());
  store.view('spread', () => app.spread.render());
  store.view('warnings', () => app.warnings?.render());
  store.view('compare', () => app.compare?.render());
  // Last: what a reload keeps, written when it changed.
  store.view('persist', () => app.reload.save());
}
