// Compare on the stage: Keep pins a finished result as A; the result shown now is B. One
// sentence says B's effect against A with its 95% interval, computed by the core from the two
// results' curves and standard errors (compare_effect, through the worker); the page only
// chooses the pair and shows the sentence.

const $ = (id) => document.getElementById(id);

/** The pinned result A: the latest kept curve that was a finished result (it carries its JSON). */
export function pinned(kept) {
  for (let i = kept.length - 1; i >= 0; i--) if (kept[i].json) return kept[i];
  return null;
}

/** @param {object} app the page (main.js) */
export function createCompare(app) {
  const { session } = app;
  /** What the sentence shown describes ('' none), and the request in flight for it. */
  let shownFor = '';
  let asked = '';

  function show(text, about) {
    shownFor = about;
    $('compare-text').textContent = text;
    $('compare-text').hidden = !text;
  }

  /** Draw the comparison of the pinned A with the finished result B shown now (none: hidden). */
  function render() {
    const a = pinned(session.kept);
    const { result, run } = session;
    const b = result && result.runId === run.id ? result : null;
    if (!a || !b || JSON.stringify(b.config) === a.key || !app.engine.ready) {
      if (shownFor) show('', '');
      asked = '';
      return;
    }
    const about = `${a.key}|${b.runId}|${session.keptTotal}`;
    if (about === shownFor || about === asked) return;
    asked = about;
    app.engine.request({ type: 'compare', a: a.json, b: b.json }).then(
      (answer) => {
        if (asked !== about) return; // another pair was asked for since
        asked = '';
        show(answer.effect ? answer.effect.sentence : `No comparison: ${answer.error.message}`, about);
      },
      () => { if (asked === about) asked = ''; },
    );
  }

  return { render };
}
