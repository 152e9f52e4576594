// The Fig. 8 pick in context under the sweep's tables: asked of the core (the worker's
// figure-words message: crate/src/study/pick.rs) once a sweep is shown, after it finishes or is
// restored after a reload. The tables stand without it.

/**
 * Show the pick in context of `last` (session.sweep.last) once the core answers, unless
 * another sweep is shown by then.
 * @param {object} app the page (main.js)
 * @param {{ json: string }} last
 */
export function showSweepPick(app, last) {
  app.engine.request({ type: 'figure-words', of: 'sweep', json: last.json })
    .then(({ pick }) => { if (app.session.sweep.last === last) app.views.sweep.showPick(pick); })
    .catch(() => {});
}
