// window.qsdLab: a read-only look at the session for the browser tests (and
// the curious, from the console). Every getter reads the session at call time.

import { serialiseHash, toConfig } from './state.js';

/** @param {object} app the page (main.js) */
export function installLabHook(app) {
  const { session, views } = app;
  window.qsdLab = {
    state: session.state,
    crashWorker: () => app.engine.post({ type: 'crash' }),
    /** A request of the worker's protocol (web/js/engine/worker.js), answered as the page receives it. */
    ask: (msg) => app.engine.request(msg),
    /** Train's pool (train-pool.js): kill block `job`'s worker (terminated, or a wasm panic with `panic`). */
    killTrainWorker: (job = 0, panic = false) => {
      const slot = app.engine.pool.slots[job];
      if (panic) slot?.worker.postMessage({ type: 'crash' });
      else app.engine.pool.kill(job);
    },
    /** Train's workers alive, the blocks of the current training, the crashes recovered and blocks trained again so far. */
    get trainPool() {
      const { pool } = app.engine;
      return { size: pool.size, blocks: pool.training?.blocks?.length ?? 0, crashes: pool.crashes, retrained: pool.retrained, started: pool.started };
    },
    get run() { return { ...session.run }; },
    get lastResultJson() { return session.result?.json ?? null; },
    /** The engine's steps a second in the last finished training (the meter's figure), or 0. */
    get stepsPerSecond() { return session.stepsPerSecond; },
    get keptCount() { return session.kept.length; },
    /** This tab's id: the key of its saved record in IndexedDB (persist.js). */
    tabId: () => app.reload.tabId(),
    /** The engine is loaded and the link has been read into the settings. */
    get engineReady() { return app.engine.ready && session.engine.linkRead; },
    /** How the worker's idle warm-up of the training loops ended ({ms, finished, error}), or null before. */
    get warmUp() { return session.engine.warmUp ?? null; },
    /** The core's config of the current settings (what Train would send). */
    get config() { return toConfig(session.state); },
    /** The chart panel (the chart tests inject curves and read its draw counters). */
    charts: views.charts,
    /** The shortest tour's distance per step drawn on the distance chart, or null. */
    get reference() { return views.charts.reference?.perStep ?? null; },
    get optimum() { return session.optimum; },
    get lastTrainConfig() { return session.trainConfig; },
    get sweepWorkers() { return session.sweep.workers; },
    /** What the open lesson's facts are read from (lesson-panel.js): result, pinned, sweep, optimum, inspect, picked. */
    get lessonSources() { return app.lessons.sources(); },
    /** The last finished sweep's JSON, or null. */
    get sweepJson() { return session.sweep.last?.json ?? null; },
    /** Workers the sweep holds now (0 after Cancel or the end of a sweep: given back to the pool). */
    get sweepRunningWorkers() { return session.sweep.pool?.workers.length ?? 0; },
    /** The inspector's latest answer (record, rows, position, greedy tour), or null. */
    get inspect() { return session.inspect.answer; },
    get inspectRun() { return session.inspect.run; },
    get savedQ() { return session.inspect.savedText; },
    /** Learning spreads: the episode shown and the core's answer for it ({row, greedy, seen, levels, …}), or null. */
    get spread() { return { episode: session.spread.episode, error: session.spread.error, answer: session.spread.answer }; },
    /** Be the arm's episode ({config, cells, played}), or null. */
    get play() { return session.play; },
    get loadedQ() { return session.inspect.loaded; },
    get tableInspect() { return views.table.inspect; },
    /** An episode is being animated on the table and the arm (not yet shown to its end). */
    get animating() { const c = views.animator.current; return Boolean(c && !c.done); },
    /** The picked state ({state, arm}) or null, and where each step of the drawn greedy tour is numbered. */
    get pick() { return session.inspect.pick; },
    get tourDrawn() { return views.table.tourDrawn; },
    get tourBadges() { return views.table.tourBadges; },
    /** The cell under a point of the table picture (CSS pixels from its top-left), a cell's centre, a cell's side. */
    cellAt: (x, y) => views.table.cellAt(x, y),
    cellCentre: (g) => views.table.centreOf(g),
    get cellSize() { return views.table.box?.size ?? null; },
    get armPoseCount() { return session.geometry.get(session.state.grid)?.poses?.length ?? 0; },
    /** The link the settings shown should have (the link view writes it). */
    get linkOfSettings() { return serialiseHash(session.state); },
    /**
     * Resolves once nothing is in flight: the controls read, no retrain pending or training
     * running, no sweep, no link being read, the core's check of these settings answered, the
     * inspector's requests done, the grid's poses arrived; then the store has drawn every view
     * and the record a reload reads is written.
     */
    async settled() {
      const key = () => JSON.stringify(toConfig(session.state));
      const busy = () => !app.engine.ready || !session.engine.linkRead || views.controls.pending.size > 0
        || session.retrainTimer !== 0 || session.run.status === 'running' || session.sweep.active
        || session.hashPending || (session.validated !== key() && !views.controls.firstInvalid())
        || session.geometryAsked.size > 0;
      for (;;) {
        while (busy()) await new Promise((r) => setTimeout(r, 10));
        await session.inspect.queue;
        await session.spread.pending;
        await new Promise((r) => setTimeout(r, 0));
        if (!busy()) break;
      }
      app.store.flush();
      // What a reload keeps is written before the page counts as settled (a test may reload next).
      await session.saving;
    },
    /** Draw every derived view now (the store otherwise batches to the end of the task). */
    flushViews: () => app.store.flush(),
    /**
     * How long a pause between two changes of one field ends an edit (ms; default 1500). A test
     * sets it long, so that moves in a row are one edit however slowly a loaded machine makes them.
     */
    setEditPause: (ms) => { session.editPauseMs = ms; },
    /** End the current edit, as a pause of the user's does (session.editPauseMs): the next one is new. */
    endEdit: () => { session.lastEdit = { field: '', at: -Infinity }; session.dragging = false; },
    /** The store's render passes so far (a test waits for one after an action settles). */
    get renders() { return app.store.renders; },
    /** What each picture and caption describes now, for the model-based test (tests/browser/stage-model.test.mjs). */
    get views() {
      return {
        tableGrid: `${views.table.rows}x${views.table.cols}`,
        tableObjects: [...views.table.objects].sort((a, b) => a - b),
        armCells: views.arm.poses?.length ?? 0,
        armObjects: [...views.arm.objects].sort((a, b) => a - b),
        currentLabel: document.getElementById('current-label').textContent,
        ghostKey: views.charts.ghost?.key ?? null,
        keptKeys: session.kept.map((k) => k.key),
        legend: [...document.querySelectorAll('#legend li > span:nth-child(2)')].map((e) => e.textContent),
        runKey: session.run.key,
        runStatus: session.run.status,
        inspectKey: session.inspect.key,
        inspectActive: session.inspect.active,
        optimumKey: session.optimum?.key ?? null,
        warnings: session.warnings,
      };
    },
    /** Every chart's drawn label boxes (plot.js placeLabels), by chart id; the trade-off chart's as `tradeoff`. */
    get labelBoxes() {
      const out = Object.fromEntries(Object.entries(views.charts.layouts).map(([id, l]) => [id, l.labels ?? []]));
      out.tradeoff = views.sweep.tradeoffLabels ?? [];
      return out;
    },
  };
}
