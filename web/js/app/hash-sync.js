// The URL hash ↔ the settings: the page writes the hash whenever a setting
// changes, reloads the settings from a pasted or edited link, and copies the
// link (TF Playground's shareable state).

import { say, showUrlWarnings } from './notices.js';
import { parseHash, serialiseHash } from './state.js';

const $ = (id) => document.getElementById(id);

/** @param {object} app the page (main.js) */
export function createHashSync(app) {
  const { session } = app;
  /** Links read so far, and edited links still being read. */
  let loads = 0;
  let pending = 0;

  /**
   * Put the settings in the hash (without a history entry). A link edited by the user and not
   * read yet (its hashchange still to come) is never written over: it wins, and is read next.
   * `force` (once an edited link has been read) writes its plain form even when it reads as the
   * settings already shown.
   */
  function writeHash({ force = false } = {}) {
    const hash = serialiseHash(session.state);
    const shown = location.hash.replace(/^#/, '');
    if (!force && session.writtenHash !== null && shown !== session.writtenHash) return;
    if (hash === session.writtenHash && shown === hash) return;
    session.writtenHash = hash;
    history.replaceState(null, '', `#${hash}`);
  }

  /**
   * Load a hash into the state (once the core's schema is known, and on a
   * pasted or edited link): its config keys through the core's rule. Resolves to false when a
   * newer link was read meanwhile. What the new settings do to the page is the action's
   * (actions.js loadLink).
   */
  async function loadHash(hash, { warn = true, what = 'URL' } = {}) {
    const seq = ++loads;
    const { state: parsed, warnings } = await parseHash(hash, app.core.resolve, what);
    // A newer link (a quick second edit) is being read: the last one wins, in order.
    if (seq !== loads) return false;
    const { state } = session;
    for (const key of Object.keys(state)) delete state[key];
    Object.assign(state, parsed);
    if (warn) showUrlWarnings(warnings);
    return true;
  }

  window.addEventListener('hashchange', async () => {
    if (!session.engine.schemaLoaded || location.hash.replace(/^#/, '') === session.writtenHash) return;
    pending += 1;
    session.hashPending = true;
    try {
      await app.actions.linkEdited(location.hash);
    } finally {
      pending -= 1;
      session.hashPending = pending > 0;
    }
  });

  $('copy-link').addEventListener('click', async () => {
    writeHash();
    try {
      await navigator.clipboard.writeText(location.href);
      say('Link copied: it opens the lab with these settings.', true);
    } catch {
      say(`Copy this link: ${location.href}`, true);
    }
  });

  $('dismiss-url-warnings').addEventListener('click', () => { $('url-warnings').hidden = true; });

  return { writeHash, loadHash };
}
