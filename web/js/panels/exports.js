// The export buttons: the finished result's JSON, the curves as CSV, the
// charts as figures, the sweep's JSON and its Tables III–VI as CSV. The core
// writes and names every data file (the worker's export-file message), with
// the same code as `qsd train|sweep --format json|csv|tables-csv`, so a
// download is byte for byte the CLI's output and its name says what it holds
// (`qsd-train-3x3-qsd-s0.10-seed1.csv`). A file's message says what it is:
// the shown run's finished result, an earlier run's, or partial curves.

import { download } from './export.js';
import { figureFile } from '../views/figure.js';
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
    if (run.preview) return say('A preview is not exported: release the slider for the full run.', true);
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

  /** The next frame, painted: a status set before slow work is seen before it starts. */
  const painted = () => new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));

  /**
   * What Export figures draws: the training charts when a run has curves, the sweep's when
   * there is a sweep (either alone, or both), each under the core's words for its result
   * (the worker's figure-words message, what `qsd figures` prints).
   */
  async function figureSpecs() {
    const out = [];
    const { run, result, sweep } = session;
    const config = result?.config ?? run.config;
    if (config && views.charts.hasData()) {
      const { words, stem } = await app.engine.request({ type: 'figure-words', of: 'train', config });
      for (const f of views.charts.figureSpecs(words)) out.push({ ...f, name: `${stem}-${f.name.replace(/^qsd-/, '')}` });
    }
    if (sweep.last) {
      const { words, pick, stem } = await app.engine.request({ type: 'figure-words', of: 'sweep', json: sweep.last.json });
      for (const f of views.sweep.figureSpecs(words, pick)) out.push({ ...f, name: `${stem}-${f.name.replace(/^qsd-/, '')}` });
    }
    return out;
  }

  const figuresButton = $('export-figures');
  const working = $('figures-working');
  figuresButton.addEventListener('click', async () => {
    if (session.run.preview) return say('A preview is not exported: release the slider for the full run.', true);
    const format = $('figure-format').value;
    // A slow export says so, and the button waits for it (nothing of the session changes).
    figuresButton.disabled = true;
    working.hidden = false;
    working.textContent = 'Exporting figures…';
    const started = performance.now();
    try {
      const specs = await figureSpecs();
      if (!specs.length) return say('Nothing to export yet: train or run a sweep first.', true);
      const files = [];
      for (const [i, f] of specs.entries()) {
        working.textContent = `Exporting figures… ${i + 1} of ${specs.length}`;
        await painted();
        files.push(await figureFile(f.name, f.figure, format));
      }
      for (const f of files) download(f.name, f.blob);
      working.dataset.ms = String(Math.round(performance.now() - started));
      say(`Downloaded ${files.map((f) => f.name).join(', ')}.`, true);
    } catch (e) {
      say(`Could not export the figures: ${e.message}`, true);
    } finally {
      working.hidden = true;
      working.textContent = '';
      figuresButton.disabled = false;
    }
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
