// The page's one session object: the settings (state.js's state, mirrored in
// the URL hash) and everything else the page holds while it is open: the run
// it shows, the last finished result and sweep, the kept curves, what the core
// said about the settings. Controllers read and write these fields; no module
// keeps state of its own.

/**
 * @typedef {object} Run  the training run the page is showing
 * @property {number} id          the page's id for it, echoed by the worker (older runs' messages are dropped)
 * @property {string} key         JSON of its config ('' before one)
 * @property {object|null} config the config it trains
 * @property {'idle'|'running'|'paused'|'finished'|'lost'} status  ('lost': the worker crashed under it)
 * @property {Record<string, Float64Array>|null} curves  the curves so far
 * @property {object|null} progress  the core's `{episode, episodes, runs, runs_done, block_start, block_end, fraction}`
 * @property {boolean} stepping   the next progress answers Step episode
 * @property {boolean} preview    a dragged slider's preview of fewer runs (training.js): drawn, never kept, exported or saved
 */

/**
 * @typedef {object} Result  a finished training
 * @property {string} json       result_json() verbatim (what Export JSON downloads)
 * @property {object} config     the config it was trained with
 * @property {object} parsed     JSON.parse(json)
 * @property {number} runId      the Run id it finished (differs from run.id once another run starts)
 */

/**
 * @typedef {object} ActiveSweep  a sweep in progress
 * @property {number[]} scales
 * @property {object} config     the base config (its scale is replaced per job)
 * @property {number} workers
 * @property {import('./sweep-pool.js').SweepPool|null} pool
 */

/**
 * Make the session for a page opened with `state` (parsed from its link).
 * @param {Record<string, any>} state the settings; kept as the same object for the page's whole life
 */
export function createSession(state) {
  return {
    /** Every control's value (state.js); loading a link replaces its fields in place. */
    state,
    /** @type {Run} */
    run: { id: 0, key: '', config: null, status: 'idle', curves: null, stderr: null, progress: null, stepping: false, preview: false },
    /** @type {object|null} the config last sent to training (Train or Step episode) */
    trainConfig: null,
    /** @type {Result|null} the last finished training (kept through worker restarts, cleared by Reset) */
    result: null,
    sweep: {
      /** @type {ActiveSweep|null} the sweep in progress */
      active: null,
      /** @type {{ json: string, parsed: object }|null} the last finished sweep */
      last: null,
      /** workers the last sweep used */
      workers: 0,
      /** @type {import('./sweep-pool.js').SweepPool|null} the last sweep's pool (empty once it stops) */
      pool: null,
    },
    /** @type {{ label: string, color: string, curves: Record<string, Float64Array> }[]} curves kept for comparison */
    kept: [],
    /** curves ever kept (picks the next one's colour, so colours do not repeat after a removal) */
    keptTotal: 0,
    /** @type {object|null} the shown layout's shortest tour (the core's optimum) plus `key`, what it depends on */
    optimum: null,
    /** @type {Map<string, object>} arm geometry per grid ("RxC"), from the worker */
    geometry: new Map(),
    /** the grid the pictures show (an episode of another grid is cleared) */
    shownGrid: null,
    /** grid, objects and poses the pictures were last drawn for (grid-sync.js) */
    drawnLayout: '',
    /** grids whose arm poses were asked of the worker and have not arrived */
    geometryAsked: new Set(),
    /** @type {{field: string, allowed: string|null, got: string|null, message: string}|null} the core's objection to the settings, typed, or null */
    coreError: null,
    /** the pending retrain after a settings change (training.js) */
    retrainTimer: 0,
    /** steps per second the engine trained at in this page (0: not measured yet) */
    stepsPerSecond: 0,
    /** the answer the page waits for; older answers are dropped */
    seq: { validate: 0, optimum: 0 },
    engine: {
      /** the core's schema has been installed and the link read (once: not again after a restart) */
      schemaLoaded: false,
      /** the link has been read into the settings through the core's rule */
      linkRead: false,
      /** restarts after a crash of a loaded engine */
      restarts: 0,
      /** how the worker's idle warm-up ended ({ms, finished, error}), null until it has */
      warmUp: null,
      /** the most bytes a Q-table file may have (the core's q_file_max_bytes(), from `ready`) */
      qFileMaxBytes: 0,
    },
    /** The inspector (inspector.js): one run stepped move by move in the engine worker. */
    inspect: {
      /** config JSON + '#' + run of the worker's inspector ('' when none) */
      key: '',
      /** @type {object|null} its config, and `run` its core run (0-based; the page's run 1 is 0) */
      config: null,
      run: 0,
      /** @type {object|null} the worker's latest `inspected` answer */
      answer: null,
      /** the table picture shows the inspector (not an animated episode) */
      active: false,
      /** @type {'run'|'loaded'} what the inspector's picture shows: the inspected run or the loaded Q-table */
      source: 'run',
      /** @type {{state: string, arm: number|null}|null} the state picked (state-picker.js; null: the live one) */
      pick: null,
      /** a state is to be picked (Pick a state ticked; `pick` follows once the inspector answers) */
      picking: false,
      /** @type {{state: string, cols: number, algorithm: string}|null} the layout the inspector last drew (the picker's buttons follow it) */
      shownLayout: null,
      /** @type {Promise<void>} the requests in flight, one after another */
      queue: Promise.resolve(),
      /** @type {object|null} the loaded Q-table's `loaded-q` answer */
      loaded: null,
      /** @type {string|null} the text last saved (for the tests) */
      savedText: null,
    },
    /** @type {Promise<void>} the record's saves for a reload, in order (reload.js) */
    saving: Promise.resolve(),
    /** @type {string|null} the hash the page last wrote (its own hashchange is ignored) */
    writtenHash: null,
    /** an edited link is being read: the link view must not write the old settings over it */
    hashPending: false,
    /** Learning spreads (spread.js): the inspected run as it was after episode `episode`. */
    spread: {
      /** the scrubber's position (its answer, once in, is `answer.episode`) */
      episode: 0,
      /** @type {number|null} the episode asked for next (a drag's latest position), or null */
      want: null,
      /** @type {Promise<void>|null} the requests in flight, or null */
      pending: null,
      /** config JSON + '#' + run of the answer ('' before one) */
      key: '',
      /** @type {object|null} the config of the answer */
      config: null,
      /** @type {object|null} the core's `learning_spread` answer, or null before one */
      answer: null,
      /** @type {string|null} why the last position could not be shown, or null */
      error: null,
    },
    /** @type {{config: object, cells: number[], played: object|null}|null} Be the arm's episode (be-the-arm.js), or null */
    play: null,
    /** @type {Result|null} the result the current edit started from: the "before" ghost (settings.js) */
    ghostBase: null,
    /** @type {{ field: string, at: number }} the last edit of a config field (a drag is one edit) */
    lastEdit: { field: '', at: -Infinity },
    /** an edit of the same field within this long of the last one continues it (ms; settings.js) */
    editPauseMs: 1500,
    /** the s slider is held (its drag is one edit) */
    dragging: false,
    /** @type {string|null} the config key the status's "Finished" sentence describes */
    statusAbout: null,
    /** a settings change could not retrain by itself (a problem, a long run, a sweep) */
    retrainBlocked: false,
  };
}
