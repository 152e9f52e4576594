// Binds the form controls (every element with data-field) to the state
// object. A valid value goes into the state; a bad one stays in its control
// with a message next to it (aria-invalid + aria-describedby) and the state
// keeps the last good value, so nothing is lost by a typo. The core reads its
// own fields (`checkCore`, through the worker), so a box accepts exactly what
// the command line accepts; page-only settings are read here.

import { CHOICES, FIELDS, PAGE_LIMITS, PRESETS, describeRange, formatField, pageLimitProblem, parsePageField } from '../app/state.js';

export class Controls {
  /**
   * @param {Record<string, any>} state the page's state object (mutated)
   * @param {(name: string, value: any) => void} onChange a field took a new valid value
   * @param {() => void} onValidity the set of invalid fields changed
   * @param {(name: string, text: string) => Promise<{ value: any } | { error: string }>} checkCore
   *   the core's reading of one of its fields' text, given the rest of the state
   */
  constructor(state, onChange, onValidity, checkCore) {
    this.state = state;
    this.onChange = onChange;
    this.onValidity = onValidity;
    this.checkCore = checkCore;
    /** Latest read per field, so a slow answer never overwrites a newer one. */
    this.reads = new Map();
    /** @type {Map<string, string>} field name → message shown next to its control */
    this.invalid = new Map();
    /** Reads still waiting for the core's answer (see settled). */
    this.pending = new Set();
    this.inputs = [...document.querySelectorAll('[data-field]')];
    for (const input of this.inputs) {
      input.addEventListener('input', () => {
        const read = this.read(input);
        this.pending.add(read);
        read.finally(() => this.pending.delete(read));
      });
    }
  }

  /**
   * Build what the core's schema states: option lists of its choices and the
   * hints left empty in the page (help and allowed range, the page's own limit
   * where it is tighter).
   */
  describe() {
    for (const input of this.inputs) {
      const name = input.dataset.field;
      const spec = FIELDS[name];
      if (!spec?.core) continue;
      if (input.tagName === 'SELECT' && CHOICES[name]) {
        const options = CHOICES[name].map((o) => new Option(name === 'preset' ? PRESETS[o.name].label : o.label, o.name));
        if (name === 'preset') {
          // Shown only for a link that names no preset on a custom grid (the core's rule 1).
          const none = new Option('None (custom table)', '');
          none.disabled = true;
          options.push(none);
        }
        input.replaceChildren(...options);
      }
      const hint = document.getElementById(`h-${spec.url}`);
      if (hint && (hint.dataset.schema !== undefined || hint.textContent.trim() === '')) {
        hint.dataset.schema = '';
        const limit = PAGE_LIMITS[name];
        const allowed = limit ? `${spec.min} to ${limit} in the page (qsd: up to ${spec.max})` : describeRange(spec);
        hint.textContent = `${spec.help}. Allowed: ${allowed}.`;
      }
    }
  }

  /** Show the state's values in every control and clear their messages. */
  show() {
    for (const input of this.inputs) this.showValue(input);
    for (const name of [...this.invalid.keys()]) this.setError(name, null);
    this.onValidity();
  }

  showValue(input) {
    const name = input.dataset.field;
    const value = this.state[name];
    if (input.type === 'checkbox') input.checked = Boolean(value);
    else if (input.type === 'range') input.value = String(Math.min(Number(input.max), Math.max(Number(input.min), value)));
    else input.value = formatField(name, value);
    if (name === 'speed') {
      document.getElementById('speed-value').textContent = `${value} cells/s`;
      input.setAttribute('aria-valuetext', `${value} cells per second`);
    }
  }

  /** Read one control after the user changed it. */
  async read(input) {
    const name = input.dataset.field;
    if (!FIELDS[name]) return; // a core field before the core's schema has arrived
    const raw = input.type === 'checkbox' ? (input.checked ? '1' : '0') : input.value;
    const seq = (this.reads.get(name) ?? 0) + 1;
    this.reads.set(name, seq);
    let r;
    const spec = FIELDS[name];
    // A choice is one of the core's own names (its schema lists them); text goes to the core.
    if (spec.brings) r = await this.checkCore(name, raw); // a preset: the fields it brings are the core's
    else if (spec.type === 'choice') r = spec.values.includes(raw) ? { value: raw } : { error: `is not one of ${spec.allowed}` };
    else if (spec.core) r = await this.checkCore(name, raw);
    else r = parsePageField(name, raw);
    if (this.reads.get(name) !== seq) return; // the user has typed again since
    if (!('error' in r)) {
      const limit = pageLimitProblem(name, r.value);
      if (limit) r = { error: limit };
    }
    if ('error' in r) {
      const shown = raw.trim() === '' ? 'An empty value' : `“${raw.trim()}”`;
      this.setError(name, `${shown} ${r.error}. ${FIELDS[name].label} keeps ${formatField(name, this.state[name])} until this is fixed.`);
      this.onValidity();
      return;
    }
    if (this.invalid.has(name)) {
      this.setError(name, null);
      this.onValidity();
    }
    // Keep twin controls (the s slider and its exact box) in step.
    for (const other of this.inputs) if (other !== input && other.dataset.field === name) {
      this.state[name] = r.value;
      this.showValue(other);
    }
    if (r.with) Object.assign(this.state, r.with);
    this.state[name] = r.value;
    if (name === 'speed') this.showValue(input);
    this.onChange(name, r.value);
  }

  /** Show (or clear, with null) the message next to a field's control. */
  setError(name, message) {
    const el = document.getElementById(`e-${FIELDS[name]?.url ?? name}`);
    for (const input of this.inputs) {
      if (input.dataset.field !== name || input.type === 'range') continue;
      if (message) input.setAttribute('aria-invalid', 'true');
      else input.removeAttribute('aria-invalid');
    }
    if (el) {
      el.textContent = message ?? '';
      el.hidden = !message;
    }
    if (message) this.invalid.set(name, message);
    else this.invalid.delete(name);
  }

  /**
   * Resolves once every value typed so far has been read by the core, so a button pressed
   * right after typing acts on what was typed, not on the value before it.
   */
  async settled() {
    while (this.pending.size) await Promise.allSettled([...this.pending]);
  }

  /** The first field with a bad value, as { name, message }, or null. */
  firstInvalid() {
    const [entry] = this.invalid;
    return entry ? { name: entry[0], message: entry[1] } : null;
  }

  /** Focus the control of a field (e.g. after Train was refused because of it). */
  focus(name) {
    const input = this.inputs.find((i) => i.dataset.field === name && i.type !== 'range') ?? this.inputs.find((i) => i.dataset.field === name);
    if (!input) return;
    input.closest('details')?.setAttribute('open', '');
    input.focus();
  }
}
