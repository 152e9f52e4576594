// The page's actions: the only way the session changes in answer to the user or
// the engine. A control, a panel or an engine message asks for an action; the
// action does its work through the controllers it concerns (each of which
// changes only its own part of the session) and ends with the store's redraw,
// so every view re-derives what it shows from the session (store.js). The
// controllers never call each other: where one change concerns two of them,
// the action here does both. (TF Playground: a handler changes the state and
// calls one reset(); todomvc's app.js is the one place that wires.)
//
// tests/unit/architecture.test.mjs holds the page to this: outside this file,
// main.js, derived-views.js and lab-hook.js, a module reaches another only
// through `app.actions`, the engine, the store, the views and the validation's
// and core's questions.

import { FIELDS } from './state.js';
import { say, showRunError } from './notices.js';
import { applyPageSettings } from './page-settings.js';

/**
 * @param {object} app the page (main.js): the session, the store, the views, the engine and the controllers
 */
export function createActions(app) {
  const { store } = app;

  /** Every action ends here: the views draw again once the task is over. */
  function done(value) {
    store.changed();
    return value;
  }

  /**
   * Say that work is finished only once what a reload keeps is written (IndexedDB is
   * asynchronous): a reload the moment the status says "finished" loses nothing. The save
   * starts now, not at the end of the task; the word is dropped when newer work has begun
   * meanwhile (`still()` false), whose own status stands.
   */
  async function sayWhenSaved(text, still) {
    app.reload.save();
    await app.session.saving;
    if (still()) say(text, true);
    return done();
  }

  /** What follows new settings: the inspected run, a played episode and the run are the settings' again. */
  function follow() {
    app.inspector.settingsChanged();
    app.play.settingsChanged();
    app.spread.follow();
    app.training.settingsChanged();
  }

  const actions = {
    // ------------------------------------------------------------ settings --

    /** A control (or the layout editor, or a sweep's pick) put a new valid value in field `name`. */
    setField(name) {
      app.settings.fieldChanged(name);
      if (FIELDS[name]?.config) actions.configChanged();
      return done();
    },

    /** The s slider was released after a drag: the full run replaces the drag's preview. */
    dragEnded() {
      app.training.settingsChanged();
      return done();
    },

    /** The config the settings describe changed: the core checks it, the inspector and the run follow. */
    configChanged() {
      showRunError(null);
      app.validation.requestValidation();
      follow();
      return done();
    },

    /**
     * Read a link (`hash`) into the settings through the core's rule; resolves to false when a
     * newer link was read meanwhile (the last one wins).
     */
    async loadLink(hash, options) {
      const latest = await app.hash.loadHash(hash, options);
      if (latest) {
        app.settings.showControls();
        applyPageSettings(app);
        app.validation.requestValidation();
        app.lessons.show();
      }
      return done(latest);
    },

    /**
     * A lesson step's settings, read as a link would be: the inspector and a played episode
     * follow them, the run does not (Do it trains when the step says so).
     */
    async lessonSettings(hash) {
      const latest = await actions.loadLink(hash, { what: 'Lesson setting' });
      if (latest) {
        app.inspector.settingsChanged();
        app.play.settingsChanged();
        app.spread.follow();
      }
      return done(latest);
    },

    /** The user edited the link: read it; the run follows the settings it holds. */
    async linkEdited(hash) {
      const latest = await actions.loadLink(hash);
      if (!latest) return done(false);
      app.hash.writeHash({ read: hash });
      follow();
      return done(true);
    },

    // ------------------------------------------------------------ training --

    /** Train (or resume a paused run of the same settings). */
    train: () => app.training.train().then(done),
    pause: () => done(app.training.pause()),
    /** Step episode: one more episode of the settings' run, shown as it is trained. */
    stepEpisode: () => app.training.stepEpisode().then(done),
    /** Reset: no run, no result, no sweep in progress. */
    reset() {
      if (app.session.sweep.active) app.sweeps.cancelSweep();
      app.training.reset();
      return done();
    },

    // ------------------------------------------------------- kept curves --

    keep: () => done(app.kept.keep()),
    clearKept: () => done(app.kept.clear()),
    removeKept: (index) => done(app.kept.remove(index)),

    // -------------------------------------------------------------- sweep --

    /** Run a sweep of the settings; resolves once it has started or was refused. */
    sweep: () => app.sweeps.run().then(done),
    cancelSweep: () => done(app.sweeps.cancel()),
    /** The pool's reports are assembled (`json`): the last sweep, said once it is saved. */
    sweepDone(json) {
      const text = app.sweeps.onSweepDone(json);
      const last = app.session.sweep.last;
      done();
      return sayWhenSaved(text, () => app.session.sweep.last === last && !app.session.sweep.active);
    },
    /** Put a pick of the last sweep (`key` of its JSON, called `name`) in the s control. */
    usePick(key, name) {
      if (app.sweeps.pickScale(key, name)) {
        app.settings.showControls();
        actions.setField('scale');
      }
      return done();
    },

    // ---------------------------------------------------------- inspector --

    /** One inspector step: 'move', 'back', 'episode' or 'finish'. */
    inspectStep: (op) => app.inspector.step(op).then(done),
    /** Show the inspected state (Show Q-values or the tour ticked, another run picked). */
    inspectShow: () => app.inspector.showNow().then(done),
    /** Redraw what the inspector shows (a box unticked, a loaded table to show). */
    inspectRedraw: () => app.inspector.redraw().then(done),
    /** Pick a state (on) or go back to the live one (off). */
    pickState: (on) => app.inspector.setPicking(on).then(done),
    /** Change the picked state (`change` edits `{state, arm}`) and show it. */
    editPick: (change) => app.inspector.editPick(change).then(done),
    /** Save the inspected run's Q-table (trained to its end first, as the CLI saves it). */
    saveQ: () => app.inspector.saveQ().then(done),
    /** Learning spreads: show the inspected run as it was after episode `k`. */
    spreadTo: (k) => app.spread.to(k).then(done),
    /** Another run picked to inspect: the scrubber, if shown, follows it. */
    spreadFollow: () => app.spread.follow().then(done),
    /** An episode is animated on the table picture: the inspector lets go of it. */
    releaseInspector: () => done(app.inspector.release()),

    // -------------------------------------------------------- be the arm --

    /** Start an episode the student plays on the settings' table. */
    playStart: () => app.play.start().then(done),
    /** The student cleans cell `g` (0-based). */
    playMove: (g) => app.play.move(g).then(done),
    playUndo: () => app.play.undo().then(done),

    // ------------------------------------------------------------- engine --

    /** The worker's `ready` after a restart: check the settings again, finish an interrupted sweep. */
    engineBack() {
      app.validation.requestValidation();
      app.sweeps.assembleAgain();
      return done();
    },
    /** The worker's first `ready`: read the link, then what this tab kept before a reload. */
    async engineLoaded() {
      await actions.loadLink(location.hash);
      await app.reload.restore();
      app.session.engine.linkRead = true;
      return done();
    },
    progress: (msg) => done(app.training.onProgress(msg)),
    /** The worker's `finished`: the result, said once it is saved for a reload. */
    finished(msg) {
      const text = app.training.onFinished(msg);
      done();
      if (text === null) return Promise.resolve();
      const { result } = app.session;
      return sayWhenSaved(text, () => app.session.result === result && app.session.run.status === 'finished');
    },
    configError: (msg) => done(app.training.onConfigError(msg)),
    engineLost: () => done(app.training.onEngineLost()),
  };
  return actions;
}
