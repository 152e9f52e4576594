// The page's store: the one session (session.js) and the views drawn from it.
// A controller changes the session, then calls `changed()`; once per task every
// registered view re-derives what it shows from the session (TF Playground's
// "the page is a view of the state"). A view that throws is reported and the
// others still draw, so one broken picture can never leave the link, the
// status or the legend describing an older configuration.

/**
 * @typedef {object} Store
 * @property {object} session                    the page's one mutable state
 * @property {(name: string, render: (session: object) => void) => void} view  register a view
 * @property {() => void} changed                the session changed: every view draws again (batched)
 * @property {() => void} flush                  draw every view now
 * @property {number} renders                    passes drawn so far (the tests wait on it)
 */

/**
 * @param {object} session
 * @param {(name: string, error: Error) => void} [onError] a view failed (default: console.error)
 * @returns {Store}
 */
export function createStore(session, onError = (name, e) => console.error(`view ${name}: ${e?.stack ?? e}`)) {
  /** @type {{ name: string, render: (session: object) => void }[]} */
  const views = [];
  let pending = false;
  const store = {
    session,
    renders: 0,
    view(name, render) {
      views.push({ name, render });
    },
    changed() {
      if (pending) return;
      pending = true;
      queueMicrotask(store.flush);
    },
    flush() {
      pending = false;
      store.renders += 1;
      for (const v of views) {
        try {
          v.render(session);
        } catch (e) {
          onError(v.name, e);
        }
      }
    },
  };
  return store;
}
