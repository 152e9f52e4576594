// A reload of the tab keeps the work: after every finished result, Keep,
// removal and finished sweep the session's results are saved (persist.js);
// when the page starts again in the same tab they are shown as they were,
// and the status line says so. What is read back is judged before it is
// shown (a record may be corrupt, or written by another build): a part that
// does not hold is dropped with a note in the status and cleared from the
// record, so it is never tried again, and the rest of the page carries on.

import { say } from './notices.js';
import { createPersistence } from './persist.js';
import { runLabel } from './labels.js';
import { showSweepPick } from './sweep-pick.js';

/** A report's curves as the typed arrays the charts draw (JSON's null, "no value", as NaN). */
function typed(curves) {
  return Object.fromEntries(Object.entries(curves).map(([k, v]) => [k, Float64Array.from(v, (x) => (x === null ? NaN : x))]));
}

const isObject = (v) => typeof v === 'object' && v !== null && !Array.isArray(v);

/** Curves as a report or a kept set holds them: named lists of numbers (null: no value), one length. */
function curvesProblem(curves, what) {
  if (!isObject(curves) || Object.keys(curves).length === 0) return `${what} are not named curves`;
  let length = -1;
  for (const [name, list] of Object.entries(curves)) {
    const ok = (Array.isArray(list) || list instanceof Float64Array)
      && Array.prototype.every.call(list, (x) => x === null || typeof x === 'number');
    if (!ok) return `${what}: ${name.slice(0, 40)} is not a list of numbers`;
    if (length >= 0 && list.length !== length) return `${what} differ in length`;
    length = list.length;
  }
  return null;
}

/** JSON text of an object, or a problem. */
function parseObject(text, what) {
  if (typeof text !== 'string') return { problem: `${what} is not text` };
  try {
    const value = JSON.parse(text);
    return isObject(value) ? { value } : { problem: `${what} is not a JSON object` };
  } catch (e) {
    return { problem: `${what} is not valid JSON` };
  }
}

/** @param {object} app the page (main.js) */
export function createReload(app) {
  const { session, views } = app;
  const persistence = createPersistence();

  /** The core's judgement of a saved config (the worker's `validate`): a problem, or null. */
  async function configProblem(config) {
    if (!isObject(config)) return 'it has no config';
    try {
      const { error } = await app.engine.request({ type: 'validate', config });
      return error ? `its config: ${String(error.message).slice(0, 80)}` : null;
    } catch (e) {
      return `its config could not be checked (${String(e.message).slice(0, 80)})`;
    }
  }

  /** A saved result ready to show ({json, config, parsed}), or {problem}. */
  async function checkResult(saved) {
    if (!isObject(saved)) return { problem: 'it is not a result' };
    const { value: parsed, problem } = parseObject(saved.json, 'its result.json');
    if (problem) return { problem };
    const curves = curvesProblem(parsed.curves, 'its curves')
      ?? (parsed.curves_stderr == null ? null : curvesProblem(parsed.curves_stderr, 'its error bars'));
    if (curves) return { problem: curves };
    const config = await configProblem(saved.config);
    if (config) return { problem: config };
    return { json: saved.json, config: saved.config, parsed };
  }

  /** A kept curve as Keep made it (kept-curves.js), or a problem. */
  function keptProblem(k) {
    if (!isObject(k)) return 'a kept curve is not one';
    for (const key of ['label', 'plain', 'key', 'color']) if (typeof k[key] !== 'string') return `a kept curve has no ${key}`;
    if (k.json !== null && k.json !== undefined && parseObject(k.json, 'x').problem) return 'a kept curve’s result is not valid JSON';
    return curvesProblem(k.curves, 'a kept curve’s values')
      ?? (k.stderr == null ? null : curvesProblem(k.stderr, 'a kept curve’s error bars'));
  }

  /** A saved sweep ({json, parsed}), or {problem}: the parts the sweep view reads. */
  async function checkSweep(saved) {
    if (!isObject(saved)) return { problem: 'it is not a sweep' };
    const { value: parsed, problem } = parseObject(saved.json, 'its sweep.json');
    if (problem) return { problem };
    if (!Array.isArray(parsed.results) || parsed.results.length === 0
      || !parsed.results.every((r) => isObject(r) && typeof r.scale === 'number' && isObject(r.table))) {
      return { problem: 'its results are not a sweep’s' };
    }
    const config = await configProblem(parsed.config);
    if (config) return { problem: config };
    return { json: saved.json, parsed };
  }

  /** Show a restored finished result as the current run. */
  function showResult({ json, config, parsed }) {
    const { run } = session;
    run.id += 1;
    const stderr = parsed.curves_stderr ? typed(parsed.curves_stderr) : null;
    Object.assign(run, { key: JSON.stringify(config), config, status: 'finished', curves: typed(parsed.curves), stderr, progress: null });
    session.result = { json, config, parsed, runId: run.id };
  }

  /** Take back a result that failed while it was shown: the page as before it. */
  function unshowResult() {
    session.result = null;
    Object.assign(session.run, { key: '', config: null, status: 'idle', curves: null, stderr: null, progress: null });
  }

  /** Show what this tab saved before a reload (each part judged first); the status says what. */
  async function restore() {
    const saved = await persistence.load();
    if (!saved) return;
    const parts = [];
    const dropped = [];
    if (!isObject(saved)) {
      dropped.push('the record is not one');
    } else {
      if (saved.result != null) {
        const r = await checkResult(saved.result);
        try {
          if (r.problem) throw new Error(r.problem);
          showResult(r);
          parts.push(`the result of ${runLabel(r.config, true)}`);
        } catch (e) {
          if (!r.problem) unshowResult();
          dropped.push(`the result: ${e.message}`);
        }
      }
      if (saved.kept != null) {
        if (!Array.isArray(saved.kept)) dropped.push('the kept curves: they are not a list');
        else {
          const problems = saved.kept.map(keptProblem);
          const good = saved.kept.filter((_, i) => problems[i] === null);
          const bad = problems.filter((p) => p !== null);
          if (bad.length) dropped.push(`${bad.length} kept curve${bad.length === 1 ? '' : 's'}: ${bad[0]}`);
          if (good.length) {
            const before = session.kept.length;
            try {
              session.kept.push(...good);
              const total = Number.isInteger(saved.keptTotal) && saved.keptTotal >= 0 ? saved.keptTotal : good.length;
              session.keptTotal = Math.max(session.keptTotal, total, good.length);
              views.charts.setKept(session.kept);
              parts.push(`${good.length} kept curve${good.length === 1 ? '' : 's'}`);
            } catch (e) {
              session.kept.length = before;
              views.charts.setKept(session.kept);
              dropped.push(`the kept curves: ${e.message}`);
            }
          }
        }
      }
      if (saved.sweep != null) {
        const r = await checkSweep(saved.sweep);
        try {
          if (r.problem) throw new Error(r.problem);
          session.sweep.last = { json: r.json, parsed: r.parsed };
          views.sweep.show(r.parsed);
          showSweepPick(app, session.sweep.last);
          parts.push('the last sweep');
        } catch (e) {
          if (!r.problem) {
            session.sweep.last = null;
            views.sweep.show(null);
          }
          dropped.push(`the sweep: ${e.message}`);
        }
      }
    }
    const restored = parts.length ? `Restored from before the reload: ${parts.join('; ')}.` : '';
    if (dropped.length) {
      // What failed is cleared from the record (the session holds only what held), so it is never retried.
      await persistence.save(session);
      const note = `A saved result could not be restored (${dropped.join('; ')}) and was cleared.`;
      say(restored ? `${restored} ${note}` : note, true);
    } else if (restored) say(restored, true);
  }

  /** What a reload keeps, as the last save wrote it: a save is due when it differs. */
  let saved = null;
  const keptOf = () => session.kept.map((k) => k.color).join(',');

  return {
    /**
     * Save what a reload should keep when it changed since the last save: the last result, the
     * kept curves and the last sweep (a view of the store: derived-views.js). Not before the
     * record has been read back, which an empty page would otherwise overwrite.
     */
    save() {
      if (!session.engine.linkRead) return;
      const now = { result: session.result, kept: keptOf(), sweep: session.sweep.last };
      if (saved && now.result === saved.result && now.kept === saved.kept && now.sweep === saved.sweep) return;
      saved = now;
      // Saves go one after another (persist.js), so the last one written is the newest; settled() waits on it.
      session.saving = persistence.save(session);
    },

    /** This tab's id (its record's key in IndexedDB). */
    tabId: () => persistence.id(),

    /** Show what this tab saved before a reload, if anything; never throws (the page starts regardless). */
    async restore() {
      try {
        await restore();
      } catch (e) {
        // A last net: whatever went wrong, the record is not read again.
        await persistence.save(session).catch(() => {});
        say(`A saved result could not be restored (${String(e?.message ?? e).slice(0, 80)}) and was cleared.`, true);
      }
    },
  };
}
