// Downloads: the page saves what the core wrote (the worker's export-file
// message, worker-export.js) or a figure's Blob, as a file.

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
