// Downloads: the core's result JSON verbatim, the curves as CSV, figures.

/** The CSV columns, in order (the curve names of the core). */
export const CSV_COLUMNS = ['success_rate', 'clean_success_rate', 'mean_reward', 'mean_steps', 'mean_episode_distance', 'mean_step_distance'];

/**
 * Offer a file for download.
 * @param {string} name file name
 * @param {Blob|string} content text is saved as-is (UTF-8), with no re-serialisation
 * @param {string} [type] MIME type for text content
 */
export function download(name, content, type = 'text/plain') {
  const blob = content instanceof Blob ? content : new Blob([content], { type });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  // Revoke later: revoking at once can cancel the download in some browsers.
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/**
 * The curves as CSV, one row per episode (1-based). Episodes no run has
 * reached yet (NaN) are left empty, which spreadsheets and pandas read as missing.
 * @param {Record<string, ArrayLike<number>>} curves
 * @returns {string}
 */
export function curvesToCsv(curves) {
  const n = Math.max(...CSV_COLUMNS.map((c) => curves[c]?.length ?? 0));
  const lines = [`episode,${CSV_COLUMNS.join(',')}`];
  for (let e = 0; e < n; e++) {
    const cells = CSV_COLUMNS.map((c) => {
      const v = curves[c]?.[e];
      return Number.isFinite(v) ? String(v) : '';
    });
    lines.push(`${e + 1},${cells.join(',')}`);
  }
  return `${lines.join('\n')}\n`;
}
