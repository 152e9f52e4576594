// The export buttons: the finished result's JSON, the curves as CSV, the
// charts as figures, the sweep's JSON (export.js makes the files). A file
// and its message say what it is: the shown run's finished result, an earlier
// run's (named by its s), or partial curves (runs done N of M).

import { curvesToCsv, download } from './export.js';
import { say } from '../app/notices.js';
import { runLabel } from '../app/labels.js';

const $ = (id) => document.getElementById(id);

/** "runs done 3 of 20, episode 7 of 100" from the core's progress. */
function doneText(p, withEpisode = true) {
  return `runs done ${p.runs_done} of ${p.runs}${withEpisode ? `, episode ${p.episode} of ${p.episodes}` : ''}`;
}

/**
 * The finished result as a file: `qsd-train.<ext>` when it is the shown run's,
 * else named by its s, with a message saying which run it is.
 * @param {object} session
 * @param {'json'|'csv'} ext
 */
function resultFile(session, ext) {
  const { result, run } = session;
  const label = runLabel(result.config, true);
  if (result.runId === run.id) return { name: `qsd-train.${ext}`, about: `the finished result of ${label}` };
  const newer = run.status === 'running' || run.status === 'paused' ? 'not the run in progress' : 'an earlier run';
  return { name: `qsd-train-s${result.config.scale.toFixed(2)}.${ext}`, about: `the finished result of ${label} (${newer})` };
}

/** @param {object} app the page (main.js) */
export function createExports(app) {
  const { session, views } = app;

  $('export-json').addEventListener('click', () => {
    const { result, run } = session;
    if (!result) {
      if (run.progress && run.status !== 'finished') {
        return say(`Training is not finished: ${doneText(run.progress, false)}. Export JSON gives a finished result; pause and Export CSV for the partial curves.`, true);
      }
      return say('Nothing to export yet: train to the end first.', true);
    }
    const { name, about } = resultFile(session, 'json');
    download(name, result.json, 'application/json');
    say(`Downloaded ${name}: ${about}.`, true);
  });

  $('export-csv').addEventListener('click', () => {
    const { run, result } = session;
    if (run.curves && run.status !== 'finished') {
      // Curves of a run still training (or paused, or lost in a crash): each
      // episode averages only the runs that have reached it.
      const name = 'qsd-train-partial.csv';
      const done = doneText(run.progress);
      download(name, `# partial: ${done}\n${curvesToCsv(run.curves)}`, 'text/csv');
      return say(`Downloaded ${name}: partial curves of ${runLabel(run.config, true)}: ${done} (the run is not finished).`, true);
    }
    if (run.curves) {
      download('qsd-train.csv', curvesToCsv(run.curves), 'text/csv');
      return say(`Downloaded qsd-train.csv: the finished curves of ${runLabel(run.config, true)}.`, true);
    }
    if (!result) return say('Nothing to export yet: train first.', true);
    const { name, about } = resultFile(session, 'csv');
    download(name, curvesToCsv(result.parsed.curves), 'text/csv');
    say(`Downloaded ${name}: ${about}.`, true);
  });

  $('export-figures').addEventListener('click', async () => {
    const format = $('figure-format').value;
    const files = await views.charts.figures(format);
    files.push(...(await views.sweep.figures(format)));
    for (const f of files) download(f.name, f.blob);
    say(`Downloaded ${files.map((f) => f.name).join(', ')}.`, true);
  });

  $('export-sweep').addEventListener('click', () => {
    const { last } = session.sweep;
    if (!last) return say('Run a sweep first.', true);
    download('qsd-sweep.json', last.json, 'application/json');
    say('Downloaded qsd-sweep.json.', true);
  });

  return {};
}
