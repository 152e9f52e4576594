// The throughput meter under the status line: how many environment steps a second the
// training engine takes while it trains, so a teacher sees the engine at work. The worker
// measures it inside its own advance() calls and sends it with every progress report; the
// meter only writes to the page while the page can be seen and the figure it shows changes,
// so a hidden meter costs nothing.

/**
 * A rate as the meter words it: three significant figures, in thousands or millions.
 * @param {number} perSecond steps per second (> 0)
 * @returns {string}
 */
export function rateText(perSecond) {
  const [value, unit] = perSecond >= 1e6 ? [perSecond / 1e6, ' million'] : perSecond >= 1e3 ? [perSecond / 1e3, ' thousand'] : [perSecond, ''];
  const digits = value >= 100 ? 0 : value >= 10 ? 1 : 2;
  return `${value.toFixed(unit ? digits : 0)}${unit} steps a second`;
}

/**
 * The meter on element `el` (hidden until the first figure).
 * @param {HTMLElement} el
 * @param {Document} [doc]
 */
export function createMeter(el, doc = document) {
  let shown = '';
  return {
    /** Show `perSecond` (0 or less: nothing measured yet, the meter stays as it is). */
    show(perSecond) {
      if (!(perSecond > 0) || doc.hidden) return;
      const text = `Engine: ${rateText(perSecond)}`;
      if (text !== shown) {
        el.textContent = text;
        shown = text;
      }
      if (el.hidden) el.hidden = false;
    },
    /** Hide the meter (no run, or a new one not measured yet). */
    hide() {
      if (!el.hidden) el.hidden = true;
    },
  };
}
