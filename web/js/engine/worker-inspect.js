// The engine worker's inspector: one run of the page's config trained move by
// move (the core's `Inspector`, bit-identical to that run inside batch
// training), and a Q-table loaded from a file (`load_q_bytes`). It lives in the same
// worker as the training Lab and answers the page's `inspect-*` requests
// (protocol in worker.js). Every answer carries what the page draws: the
// latest move's record with its state's row after the update, and the row of
// the state the next move starts from.

/**
 * The handler for the worker's `inspect-*` messages.
 * @param {object} qsd the wasm module (`Inspector`, `load_q`, `load_q_bytes`)
 * @param {(value: any) => any} plain turns serde Maps into plain objects
 * @param {(e: any) => object} typedError the core's typed error as a plain object
 * @param {(e: any) => boolean} isFatal a wasm trap (rethrown: the worker restarts)
 * @returns {(msg: object, post: (m: object) => void) => boolean} false for other messages
 */
export function createInspectHandler(qsd, plain, typedError, isFatal) {
  const held = { inspector: null, loaded: null };

  /** What the page draws after any inspector operation. */
  function view(extra = {}) {
    const ins = held.inspector;
    const position = plain(ins.position());
    const [record] = plain(ins.records(1));
    return {
      ...extra,
      position,
      record: record ?? null,
      // Q(S,·) after the latest update (its S and arm), and Q at the next move's state.
      row: record ? Array.from(ins.row(record.state, record.arm ?? undefined)) : null,
      next: Array.from(ins.row(position.state, position.arm ?? undefined)),
      greedy: plain(ins.greedy_tour()),
    };
  }

  /** Run `fn`, answering `{type: reply, id, error}` with the core's typed error if it throws. */
  function attempt(post, reply, id, fn) {
    try {
      post({ type: reply, id, error: null, ...fn() });
    } catch (e) {
      if (isFatal(e)) throw e;
      post({ type: reply, id, error: typedError(e) });
    }
  }

  function free(key) {
    if (held[key]) held[key].free();
    held[key] = null;
  }

  return function handle(msg, post) {
    const { id } = msg;
    switch (msg.type) {
      case 'inspect':
        free('inspector');
        attempt(post, 'inspected', id, () => {
          held.inspector = new qsd.Inspector(msg.config, msg.run);
          return view();
        });
        return true;
      case 'inspect-step': {
        const ins = held.inspector;
        if (!ins) {
          post({ type: 'error', id, message: 'No run is being inspected: choose Show Q-values or Step move first.' });
          return true;
        }
        attempt(post, 'inspected', id, () => {
          let done = null;
          if (msg.op === 'move') done = plain(ins.step_move());
          else if (msg.op === 'back') done = plain(ins.back());
          else if (msg.op === 'episode') done = plain(ins.step_episode());
          else if (msg.op === 'finish') ins.finish();
          else throw new Error(`unknown inspector step ${msg.op}`);
          return view({ op: msg.op, done });
        });
        return true;
      }
      case 'inspect-row': {
        const source = msg.loaded ? held.loaded : held.inspector;
        if (!source) {
          post({ type: 'error', id, message: msg.loaded ? 'No Q-table is loaded (the engine restarted): load the file again.' : 'No run is being inspected.' });
          return true;
        }
        attempt(post, 'row', id, () => ({ row: Array.from(source.row(msg.state, msg.arm ?? undefined)) }));
        return true;
      }
      case 'save-q':
        if (!held.inspector) post({ type: 'error', id, message: 'No run is being inspected.' });
        else post({ type: 'saved-q', id, text: held.inspector.save_q() });
        return true;
      case 'load-q':
        attempt(post, 'loaded-q', id, () => {
          // A file's bytes (the page's loader) go to the core undecoded, so it judges a
          // byte-order mark or UTF-16 as `qsd play --q` does; text is still taken.
          const loaded = msg.bytes ? qsd.load_q_bytes(msg.bytes) : qsd.load_q(msg.text);
          free('loaded');
          held.loaded = loaded;
          const config = plain(loaded.config());
          const play = plain(loaded.play());
          const start = loaded.start_state(); // the core's text of the layout's start state
          return { config, play, start, row: Array.from(loaded.row(start, undefined)), text: loaded.save_q() };
        });
        return true;
      case 'inspect-close':
        free('inspector');
        free('loaded');
        return true;
      default:
        return false;
    }
  };
}
