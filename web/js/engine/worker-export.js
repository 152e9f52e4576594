// The exported files, written by the core (crate/src/study/export through crate/src/web/export.rs):
// the same functions as `qsd train|sweep --format csv|tables-csv`, so a download is byte for
// byte the CLI's output, and named by the core (`qsd-train-3x3-qsd-s0.10-seed1.csv`).
//
//   { type: 'export-file', id, of: 'train', format: 'json'|'csv', json }   json: result_json()'s text
//   { type: 'export-file', id, of: 'train', format: 'partial-csv', config, progress, curves, stderr }
//                                            the curves of a run still training (Lab's, as the page holds them)
//   { type: 'export-file', id, of: 'sweep', format: 'json'|'tables-csv', json }  json: the sweep's text
//   → { type: 'export-file', id, name, text }   (a JSON export's text is `json` itself, verbatim)
//
// The figures' words (crate/src/study/captions.rs: what `qsd figures` prints), for the page's exported PNG/SVG:
//   { type: 'figure-words', id, of: 'train', config }   config: the run's
//   { type: 'figure-words', id, of: 'sweep', json }     json: the sweep's text
//   → { type: 'figure-words', id, words, pick, stem }   pick: a sweep's Fig. 8 curves, marked picks and
//     the pick in context (sweep_pick; null for a train); stem: the export's file name without its
//     extension (`qsd-train-3x3-qsd-s0.10-seed1`), each figure's name is `stem-reward.png`, …

/** A curves object (Float64Arrays by name, as progress messages carry them) as plain arrays. */
function arrays(curves) {
  return Object.fromEntries(Object.entries(curves ?? {}).map(([k, v]) => [k, Array.from(v)]));
}

/**
 * The file `msg` asks for.
 * @param {object} qsd the wasm core's module
 * @returns {{ name: string, text: string }}
 */
export function exportFile(qsd, msg) {
  if (msg.format === 'partial-csv') {
    const text = qsd.partial_csv(msg.progress, arrays(msg.curves), arrays(msg.stderr));
    return { name: qsd.train_file_name(msg.config, 'partial-csv'), text };
  }
  // JSON.parse rounds correctly, so the core reads back the very numbers it wrote.
  const parsed = JSON.parse(msg.json);
  if (msg.of === 'sweep') {
    const name = qsd.sweep_file_name(parsed.config, parsed.results.map((r) => r.scale), msg.format);
    if (msg.format === 'json') return { name, text: msg.json };
    if (msg.format === 'tables-csv') return { name, text: qsd.sweep_tables_csv(parsed) };
    throw new Error(`format: the page exports a sweep as json or tables-csv, got ${msg.format}`);
  }
  const name = qsd.train_file_name(parsed.config, msg.format);
  return { name, text: msg.format === 'json' ? msg.json : qsd.train_csv(parsed) };
}

/**
 * The words of the figures `msg` asks for.
 * @param {object} qsd the wasm core's module
 * @returns {{ words: object, pick: object|null, stem: string }}
 */
export function figureWords(qsd, msg) {
  const stem = (name) => name.replace(/\.[a-z]+$/, '');
  if (msg.of === 'sweep') {
    const parsed = JSON.parse(msg.json);
    const scales = parsed.results.map((r) => r.scale);
    return { words: qsd.figure_words(parsed.config, scales), pick: qsd.sweep_pick(parsed), stem: stem(qsd.sweep_file_name(parsed.config, scales, 'json')) };
  }
  return { words: qsd.figure_words(msg.config, [msg.config.scale]), pick: null, stem: stem(qsd.train_file_name(msg.config, 'json')) };
}
