// What the page tells the user: the status live region (what the lab is
// doing), the message under the run buttons, the engine banner and the
// warnings about a link's bad values.

const $ = (id) => document.getElementById(id);

let lastSaid = 0;
let sayTimer = 0;

/**
 * Update the status live region (role="status"). Progress arrives ten times
 * a second; screen readers are spared all but about one update a second,
 * while `urgent` news (finished, paused, errors) is said at once.
 * @param {string} text
 * @param {boolean} [urgent]
 */
export function say(text, urgent = false) {
  clearTimeout(sayTimer);
  const now = performance.now();
  if (urgent || now - lastSaid > 1000) {
    $('status').textContent = text;
    lastSaid = now;
  } else {
    sayTimer = setTimeout(() => say(text, true), 1000 - (now - lastSaid));
  }
}

/**
 * Show (or clear, with null) the message under the run buttons, e.g. why Train was refused.
 * @param {string|null} message
 */
export function showRunError(message) {
  $('run-error').textContent = message ?? '';
  $('run-error').hidden = !message;
}

/**
 * Show the training engine's banner (crash, failed load).
 * @param {string} message
 * @param {boolean} [canRetry] offer the Retry loading button
 */
export function showEngineError(message, canRetry = false) {
  $('engine-error-text').textContent = message;
  $('engine-error').hidden = false;
  $('retry-engine').hidden = !canRetry;
}

/**
 * List the link's unusable values (hidden when there are none).
 * @param {string[]} warnings
 */
export function showUrlWarnings(warnings) {
  $('url-warning-list').replaceChildren(...warnings.map((w) => Object.assign(document.createElement('li'), { textContent: w })));
  $('url-warnings').hidden = warnings.length === 0;
}
