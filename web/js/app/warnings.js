// The core's warnings about the settings (settings that train but make success impossible or
// the numbers meaningless, e.g. a step limit below the free cells): one line each on the stage,
// and beside the control each names (`field` is the CLI/URL key).

import { fieldOfUrl, toConfig } from './state.js';

const $ = (id) => document.getElementById(id);

/** @param {object} app the page (main.js) */
export function createWarnings(app) {
  const { session } = app;
  let drawn = '';

  /** Draw `session.warnings` if it describes the settings shown (validation.js fills it). */
  function render() {
    const w = session.warnings;
    const current = w && w.key === JSON.stringify(toConfig(session.state)) ? w.list : [];
    const text = JSON.stringify(current);
    if (text === drawn) return;
    drawn = text;
    const list = $('stage-warnings');
    list.replaceChildren(...current.map((x) => Object.assign(document.createElement('li'), { textContent: x.message })));
    list.hidden = current.length === 0;
    // Beside each control a warning names (its hint line gets the warning after it).
    for (const el of document.querySelectorAll('.field-warning')) el.remove();
    for (const x of current) {
      const name = fieldOfUrl(x.field);
      const input = name && document.querySelector(`[data-field="${name}"]`);
      const field = input?.closest('.field') ?? (x.field === 'grid' || x.field === 'objects' ? $('layout-error')?.parentElement : null);
      if (!field) continue;
      const p = Object.assign(document.createElement('p'), { className: 'field-warning', textContent: `Warning: ${x.message}` });
      field.append(p);
    }
  }

  return { render };
}
