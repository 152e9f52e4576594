// The exported files, written by the core (crate/src/export through crate/src/web/export.rs):
// the same functions as `qsd train|sweep --format csv|tables-csv`, so a download is byte for
// byte the CLI's output, and named by the core (`qsd-train-3x3-qsd-s0.10-seed1.csv`).
//
//   { type: 'export-file', id, of: 'train', format: 'json'|'csv', json }   json: result_json()'s text
//   { type: 'export-file', id, of: 'train', format: 'partial-csv', config, progress, curves, stderr }
//                                            the curves of a run still training (Lab's, as the page holds them)
//   { type: 'export-file', id, of: 'sweep', format: 'json'|'tables-csv', json }  json: the sweep's text
//   → { type: 'export-file', id, name, text }   (a JSON export's text is `json` itself, verbatim)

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
