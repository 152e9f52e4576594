// The export buttons: the finished result's JSON, the curves as CSV, the
// charts as figures, the sweep's JSON and its Tables III–VI as CSV. The core
// writes and names every data file (the worker's export-file message), with
// the same code as `qsd train|sweep --format json|csv|tables-csv`, so a
// download is byte for byte the CLI's output and its name says what it holds
// (`qsd-train-3x3-qsd-s0.10-seed1.csv`). A file's message says what it is:
// the shown run's finished result, an earlier run's, or partial curves.

import { download } from './export.js';
import { say } from '../app/notices.js';
import { runLabel } from '../app/labels.js';

const $ = (id) => document.getElementById(id);

const MIME = { json: 'application/json', csv: 'text/csv', 'partial-csv': 'text/csv', 'tables-csv': 'text/csv' };

/** "runs done 3 of 20, episode 7 of 100" from the core's progress. */
function doneText(p, withEpisode = true) {
  return `runs done ${p.runs_done} of ${p.runs}${withEpisode ? `, episode ${p.episode} of ${p.episodes}` : ''}`;
}

/** What the finished result is, for its message: the shown run's, or an earlier one's. */
function resultAbout(session) {
  const { result, run } = session;
  const label = runLabel(result.config, true);
  if (result.runId === run.id) return `the finished result of ${label}`;
  const newer = run.status === 'running' || run.status === 'paused' ? 'not the run in progress' : 'an earlier run';
  return `the finished result of ${label} (${newer})`;
}

/** @param {object} app the page (main.js) */
export function createExports(app) {
  const { session, views } = app;

  /**
   * Has the core write and name the file `request` describes, then downloads it.
   * @param {object} request the export-file message (worker-export.js), without type and id
   * @param {(name: string) => string} message what the status says once it is downloaded
   */
  async function save(request, message) {
    let file;
    try {
      file = await app.engine.request({ type: 'export-file', ...request });
    } catch (e) {
      return say(`Could not export: ${e.message}`, true);
    }
    download(file.name, file.text, MIME[request.format]);
    say(message(file.name), true);
  }

  $('export-json').addEventListener('click', () => {
    const { result, run } = session;
    if (!result) {
      if (run.progress && run.status !== 'finished') {
        return say(`Training is not finished: ${doneText(run.progress, false)}. Export JSON gives a finished result; pause and Export CSV for the partial curves.`, true);
      }
      return say('Nothing to export yet: train to the end first.', true);
    }
    const about = resultAbout(session);
    return save({ of: 'train', format: 'json', json: result.json }, (name) => `Downloaded ${name}: ${about}.`);
  });

  $('export-csv').addEventListener('click', () => {
    const { run, result } = session;
    if (run.curves && run.status !== 'finished') {
      // Curves of a run still training (or paused, or lost in a crash): each
      // episode averages only the runs that have reached it.
      const done = doneText(run.progress);
      const label = runLabel(run.config, true);
      const request = { of: 'train', format: 'partial-csv', config: run.config, progress: run.progress, curves: run.curves, stderr: run.stderr };
      return save(request, (name) => `Downloaded ${name}: partial curves of ${label}: ${done} (the run is not finished).`);
    }
    if (!result) return say('Nothing to export yet: train first.', true);
    const about = resultAbout(session);
    return save({ of: 'train', format: 'csv', json: result.json }, (name) => `Downloaded ${name}: the curves of ${about}.`);
  });

  $('export-figures').addEventListener('click', async () => {
    const format = $('figure-format').value;
    const files = await views.charts.figures(format);
    files.push(...(await views.sweep.figures(format)));
    for (const f of files) download(f.name, f.blob);
    say(`Downloaded ${files.map((f) => f.name).join(', ')}.`, true);
  });

  /** The last sweep as `format` (json, tables-csv). */
  function saveSweep(format, what) {
    const { last } = session.sweep;
    if (!last) return say('Run a sweep first.', true);
    return save({ of: 'sweep', format, json: last.json }, (name) => `Downloaded ${name}: ${what}.`);
  }

  $('export-sweep').addEventListener('click', () => saveSweep('json', 'the sweep’s complete result'));
  $('export-tables').addEventListener('click', () => saveSweep('tables-csv', 'Tables III–VI of the sweep, a row per s, beside the paper’s'));

  return {};
}
