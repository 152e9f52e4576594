// Which buttons can act now, from the session: aria-disabled (they still take
// a press and say why not) and Train's "blocked" look.

const $ = (id) => document.getElementById(id);

function setAvailable(id, available) {
  $(id).setAttribute('aria-disabled', available ? 'false' : 'true');
}

/** @param {object} app the page (main.js) */
export function createButtons(app) {
  const { session } = app;

  function update() {
    const { run, result, sweep, kept, optimum } = session;
    // Train, Step episode and Run sweep always take a press: when they cannot
    // act they say why (and focus the bad control), which a greyed-out button cannot.
    $('train').classList.toggle('blocked', Boolean(app.validation.configProblem()) || !app.engine.ready || Boolean(sweep.active));
    setAvailable('pause', run.status === 'running');
    setAvailable('reset', run.status !== 'idle' || Boolean(sweep.active));
    setAvailable('cancel-sweep', Boolean(sweep.active));
    setAvailable('export-json', Boolean(result));
    setAvailable('export-csv', Boolean(run.curves || result));
    setAvailable('show-greedy', Boolean(result));
    setAvailable('show-optimum', Boolean(optimum));
    setAvailable('keep', Boolean(run.curves));
    setAvailable('clear-kept', kept.length > 0);
    setAvailable('use-optimum', Boolean(sweep.last));
    setAvailable('use-balanced', Boolean(sweep.last));
    setAvailable('export-sweep', Boolean(sweep.last));
    setAvailable('export-tables', Boolean(sweep.last));
  }

  return { update };
}
