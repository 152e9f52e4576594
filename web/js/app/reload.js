// A reload of the tab keeps the work: after every finished result, Keep,
// removal and finished sweep the session's results are saved (persist.js);
// when the page starts again in the same tab they are shown as they were,
// and the status line says so.

import { say } from './notices.js';
import { createPersistence } from './persist.js';
import { runLabel } from './labels.js';

/** A report's curves as the typed arrays the charts draw (JSON's null, "no value", as NaN). */
function typed(curves) {
  return Object.fromEntries(Object.entries(curves).map(([k, v]) => [k, Float64Array.from(v, (x) => (x === null ? NaN : x))]));
}

/** @param {object} app the page (main.js) */
export function createReload(app) {
  const { session, views } = app;
  const persistence = createPersistence();

  /** Show a restored finished result as the current run. */
  function showResult({ json, config }) {
    const { run } = session;
    const parsed = JSON.parse(json);
    run.id += 1;
    const stderr = parsed.curves_stderr ? typed(parsed.curves_stderr) : null;
    Object.assign(run, { key: JSON.stringify(config), config, status: 'finished', curves: typed(parsed.curves), stderr, progress: null });
    session.result = { json, config, parsed, runId: run.id };
    app.training.showCurrent(run.curves, true, run.stderr);
    app.greedySummary.update();
  }

  return {
    /** Save what a reload should keep (call after it changed). */
    save: () => persistence.save(session),

    /** Show what this tab saved before a reload, if anything. */
    async restore() {
      const saved = await persistence.load();
      if (!saved) return;
      const parts = [];
      if (saved.result) {
        showResult(saved.result);
        parts.push(`the result of ${runLabel(saved.result.config, true)}`);
      }
      if (saved.kept?.length) {
        session.kept.push(...saved.kept);
        session.keptTotal = Math.max(session.keptTotal, saved.keptTotal ?? saved.kept.length);
        views.charts.setKept(session.kept);
        parts.push(`${saved.kept.length} kept curve${saved.kept.length === 1 ? '' : 's'}`);
      }
      if (saved.sweep) {
        session.sweep.last = { json: saved.sweep.json, parsed: JSON.parse(saved.sweep.json) };
        views.sweep.show(session.sweep.last.parsed);
        parts.push('the last sweep');
      }
      if (parts.length) say(`Restored from before the reload: ${parts.join('; ')}.`, true);
      app.buttons.update();
    },
  };
}
