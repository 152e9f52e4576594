// The export buttons: the finished result's JSON, the curves as CSV, the
// charts as figures, the sweep's JSON (export.js makes the files).

import { curvesToCsv, download } from './export.js';
import { say } from './notices.js';

const $ = (id) => document.getElementById(id);

/** @param {object} app the page (main.js) */
export function createExports(app) {
  const { session, views } = app;

  $('export-json').addEventListener('click', () => {
    const { result } = session;
    if (!result) return say('Nothing to export yet: train to the end first.', true);
    download('qsd-train.json', result.json, 'application/json');
    say('Downloaded qsd-train.json.', true);
  });

  $('export-csv').addEventListener('click', () => {
    const curves = session.run.curves ?? session.result?.parsed.curves;
    if (!curves) return say('Nothing to export yet: train first.', true);
    download('qsd-train.csv', curvesToCsv(curves), 'text/csv');
    say('Downloaded qsd-train.csv.', true);
  });

  $('export-figures').addEventListener('click', async () => {
    const format = $('figure-format').value;
    const files = await views.charts.figures(format);
    const sweepFigure = await views.sweep.figure(format);
    if (sweepFigure) files.push(sweepFigure);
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
