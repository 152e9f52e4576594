// The link Copy link hands out: the page's own link, less the teacher's views (teacher=1
// shows a lesson's teacher notes, presenter=1 large type) unless the teacher asks for them,
// so a link given to a class never shows the answers.

/** The link keys that are the teacher's view of the page, not the students'. */
export const TEACHER_KEYS = ['teacher', 'presenter'];

/**
 * `href` with the teacher's view keys dropped from its hash, unless `keep`.
 * @param {string} href the page's link (location.href)
 * @param {boolean} keep include teacher=1 and presenter=1 as they are
 */
export function shareLink(href, keep) {
  if (keep) return href;
  const url = new URL(href);
  const params = new URLSearchParams(url.hash.replace(/^#/, ''));
  for (const key of TEACHER_KEYS) params.delete(key);
  // Commas unescaped, as the page writes them (state.js serialiseHash).
  url.hash = params.toString().replace(/%2C/gi, ',');
  return url.href;
}
