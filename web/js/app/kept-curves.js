// Keep: curves kept in the charts for comparison (Keep, Clear kept, and the
// legend's remove buttons).

import { keptColor } from '../views/charts.js';
import { say } from './notices.js';
import { runNames } from './labels.js';

const $ = (id) => document.getElementById(id);

/** @param {object} app the page (main.js) */
export function createKeptCurves(app) {
  const { session, views } = app;

  /** Keep the current curve (with its JSON once finished: the comparison reads it). */
  function keep() {
    const { run } = session;
    if (!run.curves) return say('Nothing to keep yet: train first.', true);
    if (run.preview) return say('A preview is not kept: release the slider, and Keep the full run.', true);
    const finished = run.status === 'finished';
    const key = run.key;
    if (session.kept.some((k) => k.key === key && k.finished === finished)) return say('That curve is kept already.', true);
    const { label, plain } = runNames(run.config, finished);
    const copy = (curves) => curves && Object.fromEntries(Object.entries(curves).map(([k, v]) => [k, Float64Array.from(v)]));
    // A finished result keeps its JSON: the comparison with the next result (compare.js) reads it.
    const json = finished && session.result?.runId === run.id ? session.result.json : null;
    session.kept.push({ label, plain, key, finished, json, color: keptColor(session.keptTotal++), curves: copy(run.curves), stderr: copy(run.stderr) });
    // The ghost of the same run would list it twice.
    if (views.charts.ghost?.key === key) views.charts.setGhost(null);
    views.charts.setKept(session.kept);
    say(`Kept the curve ${label}.`, true);
  }

  function clear() {
    session.kept.length = 0;
    views.charts.setKept(session.kept);
    say('Cleared the kept curves.', true);
  }

  /** The legend's remove button for kept curve `index`. */
  function remove(index) {
    session.kept.splice(index, 1);
    views.charts.setKept(session.kept);
    say(`Removed a kept curve; ${session.kept.length} left.`, true);
  }

  $('keep').addEventListener('click', () => app.actions.keep());
  $('clear-kept').addEventListener('click', () => app.actions.clearKept());

  return { keep, clear, remove };
}
