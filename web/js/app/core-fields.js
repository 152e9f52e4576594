// The core reads its own fields. A control's text, a link's keys and a
// sweep's scale list go to the core (through the worker) and come back as
// values or as typed errors `{kind, field, allowed, got, reason, message}`
// (crate/src/error.rs); this module turns those into what a control shows, and
// finds the control an error is about from its `field`, never from its message.

import { FIELDS, configPairs, fieldOfUrl, presetScales, toConfig } from './state.js';

/** The core's fields shown by the layout editor rather than by a control of their own. */
export const LAYOUT_FIELDS = ['grid', 'objects'];

/** A typed error's words, to read after the value it refused ("“1.5” is out of range …"). */
export function coreReason(error) {
  switch (error.kind) {
    case 'out-of-range': return `is out of range (allowed: ${error.allowed})`;
    case 'unknown-name': return `is not one of ${error.allowed}`;
    default: return `is refused: ${error.reason}`;
  }
}

/** Where the keyboard goes for a field the core named: `{ field }` (a control), `{ focusId }` (the layout editor) or `{}`. */
export function focusFor(field) {
  if (LAYOUT_FIELDS.includes(field)) return { focusId: 'f-rows' };
  const name = fieldOfUrl(field);
  return name ? { field: name } : {};
}

/** @param {object} app the page (main.js) */
export function createCoreFields(app) {
  const { session } = app;

  /** The core's resolution rule on `[[key, text], …]`: `{ config, problems }`. */
  function resolve(pairs) {
    return app.engine.request({ type: 'resolve', pairs });
  }

  /** The core's sweep plan for a Scales text: `{ scales, error }`. */
  function planSweep(scales) {
    return app.engine.request({ type: 'plan-sweep', config: toConfig(session.state), scales });
  }

  /**
   * The core's reading of one of its fields' text, with the rest of the state
   * as it is: `{ value }` or `{ error }` (a reason, read after the value); a
   * preset also gives `with`, the fields it brings.
   */
  async function check(name, text) {
    if (name === 'preset') {
      // A preset brings its values: the core's switch (s and the seed kept) and its scales.
      const answer = await app.engine.request({ type: 'switch-preset', config: toConfig(session.state), preset: text });
      if (answer.error) return { error: coreReason(answer.error) };
      return { value: text, with: { ...answer.config, scales: presetScales(text) } };
    }
    if (name === 'scales') {
      const { error } = await planSweep(text);
      return error?.field === 'scales' ? { error: coreReason(error) } : { value: text };
    }
    const spec = FIELDS[name];
    const answer = await resolve(configPairs(session.state, { [name]: text }));
    const problem = answer.problems.find((p) => p.field === spec.url);
    return problem ? { error: coreReason(problem) } : { value: answer.config[name] };
  }

  return { resolve, planSweep, check };
}
