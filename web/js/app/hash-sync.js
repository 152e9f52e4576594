// The URL hash ↔ the settings: the page writes the hash whenever a setting
// changes, reloads the settings from a pasted or edited link, and copies the
// link (TF Playground's shareable state).

import { say, showUrlWarnings } from './notices.js';
import { parseHash, serialiseHash } from './state.js';
import { shareLink } from './share-link.js';

const $ = (id) => document.getElementById(id);

/** @param {object} app the page (main.js) */
export function createHashSync(app) {
  const { session } = app;
  /** Links read so far; the read of an edited link in progress (null: none), and whether the link changed again meanwhile. */
  let loads = 0;
  let reading = null;
  let editedAgain = false;

  /**
   * Put the settings in the hash (without a history entry). A link edited by the user and not
   * read yet (its hashchange still to come) is never written over: it wins, and is read next.
   * `read` (the edited link just read) is written over by its plain form, even when it reads as
   * the settings already shown, but only while it is still the link shown: a newer edit is not.
   */
  function writeHash({ read = null } = {}) {
    const hash = serialiseHash(session.state);
    const shown = location.hash.replace(/^#/, '');
    const ours = session.writtenHash === null || shown === session.writtenHash || (read !== null && shown === read.replace(/^#/, ''));
    if (!ours) return;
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

  /**
   * Edits of the link are coalesced: one is read at a time, and edits that arrive meanwhile only
   * mark it edited again, so that after the read the link as it is then (the last edit) is read
   * next. A burst of 200 edits costs a read or two, not 200, and the last edit always wins.
   */
  window.addEventListener('hashchange', () => {
    if (!session.engine.schemaLoaded || location.hash.replace(/^#/, '') === session.writtenHash) return;
    session.hashPending = true;
    if (reading) {
      editedAgain = true;
      return;
    }
    reading = (async () => {
      try {
        do {
          editedAgain = false;
          await app.actions.linkEdited(location.hash);
        } while (editedAgain);
      } finally {
        reading = null;
        session.hashPending = false;
      }
    })();
  });

  $('copy-link').addEventListener('click', async () => {
    writeHash();
    // The students' link unless the teacher asks for the teacher/presenter view (share-link.js).
    const keep = $('link-teacher').checked;
    const link = shareLink(location.href, keep);
    const what = keep || link === location.href ? 'it opens the lab with these settings' : 'it opens the lab with these settings, without the teacher notes or large type';
    try {
      await navigator.clipboard.writeText(link);
      say(`Link copied: ${what}.`, true);
    } catch {
      say(`Copy this link (${what}): ${link}`, true);
    }
  });

  $('dismiss-url-warnings').addEventListener('click', () => { $('url-warnings').hidden = true; });

  return { writeHash, loadHash };
}
