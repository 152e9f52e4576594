// Warms the core's training loops in a freshly loaded worker, while it is idle.
//
// V8 compiles a wasm function lazily, on its first call, in its baseline tier (Liftoff), and
// optimises it (TurboFan) only after it has run for a while, in the background; wasm has no
// on-stack replacement, so the optimised code serves the *next* call. The training loop runs
// about ten times slower in the baseline tier, so the first Train after the page loaded took
// three to four times as long as the next one (paper-3x3 in Node: 179 ms, then 34-53 ms;
// the first slice alone 57 ms for 200 000 steps, against 12 ms once optimised).
//
// So, once the engine is ready, the worker trains two small labs, one per rule of the fast loop
// (Q-SD and Q-learning, each with its own copy; the other rules run on the dense loop of
// learner/rivals.rs, and are rarely chosen),
// in short slices, each its own task: a message from the page is handled between two slices,
// and real work (a training or a sweep job) ends the warm-up, since it warms the loops itself.
// The core has no global state: nothing a warm-up trains can change another lab's numbers.

/** Runs per warm-up lab (paper-3x3, 100 episodes: about 45 000 steps each). */
const WARM_RUNS = '50';
/** Steps per warm-up slice: about 1.5 ms in the baseline tier. */
const WARM_SLICE = 5_000;
/** The rules whose fast loops are warmed, one lab each. */
const WARM_RULES = ['qsd', 'q'];

/**
 * Start warming up in the background.
 * @param {any} qsd the wasm core's bindings (resolve_config, Lab)
 * @param {() => boolean} busy true once real work has started (a training's lab or a sweep job
 *   exists): the warm-up then stops for good
 * @param {(end: { ms: number, finished: boolean, error: string | null }) => void} [onEnd] told how it
 *   ended: `finished`, or stopped early by real work or by an `error` (the tests check there is none)
 */
export function warmUp(qsd, busy, onEnd = () => {}) {
  const rules = [...WARM_RULES];
  const t0 = performance.now();
  let lab = null;

  const end = (finished, error = null) => {
    if (lab) lab.free();
    lab = null;
    onEnd({ ms: performance.now() - t0, finished, error });
  };

  const slice = () => {
    if (busy()) return end(false);
    try {
      if (!lab) {
        const algorithm = rules.shift();
        if (!algorithm) return end(true);
        const { config } = qsd.resolve_config([
          ['preset', 'paper-3x3'], ['runs', WARM_RUNS], ['algorithm', algorithm], ['scale', '0.1'],
        ]);
        lab = new qsd.Lab(config);
      }
      const done = lab.advance(WARM_SLICE);
      // What the worker reads after a slice (postProgress), and at the end its report (the greedy
      // walk, serialising): compiled and warmed too.
      lab.curves();
      lab.curves_stderr();
      lab.live_episode();
      lab.progress();
      if (done) {
        lab.result_json();
        lab.free();
        lab = null;
      }
    } catch (e) {
      // Only an optimisation: a failure ends it quietly for the user, and is reported.
      return end(false, String(e?.message ?? e));
    }
    setTimeout(slice, 0);
  };
  setTimeout(slice, 0);
}
