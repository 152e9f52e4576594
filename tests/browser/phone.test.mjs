// Phones, tablets and accessibility: at 390×844 and 768×1024 nothing scrolls
// sideways, the scene stacks, the results come before the settings, every
// touch target is at least 44 px, wide tables scroll inside themselves, the
// focus ring reaches 3:1; and axe-core (WCAG 2.2 AA rules) finds nothing in
// the page's main states.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
let axe;
before(async () => {
  env = await launch();
  axe = await readFile(new URL('../../node_modules/axe-core/axe.min.js', import.meta.url), 'utf8');
});
after(async () => { await env?.close(); });

/** What a phone or tablet user would measure, read in the page. */
function measure() {
  const top = (selector) => document.querySelector(selector).getBoundingClientRect().top + window.scrollY;
  // A control's touch target: the control, and its label when the label works it (checkboxes).
  const target = (e) => {
    const r = e.getBoundingClientRect();
    const label = e.type === 'checkbox' && e.id ? document.querySelector(`label[for="${e.id}"]`) : null;
    if (!label) return r;
    const l = label.getBoundingClientRect();
    return { width: Math.max(r.right, l.right) - Math.min(r.left, l.left), height: Math.max(r.bottom, l.bottom) - Math.min(r.top, l.top) };
  };
  const small = [...document.querySelectorAll('button, input, select, summary, a[href]')]
    .filter((e) => e.getBoundingClientRect().width > 0)
    .map((e) => ({ e, r: target(e) }))
    .filter(({ r }) => r.width < 44 || r.height < 44)
    .map(({ e, r }) => `${e.tagName.toLowerCase()}#${e.id || e.textContent.trim()} ${Math.round(r.width)}×${Math.round(r.height)}`);
  return {
    scrollWidth: document.documentElement.scrollWidth,
    clientWidth: document.documentElement.clientWidth,
    tableWidth: document.getElementById('table-canvas').getBoundingClientRect().width,
    sceneTop: top('.stage-scene'),
    chartsTop: top('[aria-labelledby="charts-heading"]'),
    settingsTop: top('[aria-labelledby="settings-heading"]'),
    small,
  };
}

/** WCAG contrast of two `rgb(…)` colours. */
function contrast(a, b) {
  const lum = (c) => {
    const [r, g, bl] = c.match(/\d+/g).slice(0, 3).map((v) => {
      const s = Number(v) / 255;
      return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

for (const [width, height] of [[390, 844], [768, 1024]]) {
  test(`at ${width}×${height} the results come first, nothing scrolls sideways and every target is 44 px`, async () => {
    const { page } = await openLab(env, 'runs=20&episodes=30&scales=0,0.1,0.2,0.3,0.4,0.5,0.6,0.7');
    await page.setViewportSize({ width, height });
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
    await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
    await waitForStatus(page, 'Sweep finished');
    await page.getByText('More settings').click();
    const m = await page.evaluate(measure);
    assert.ok(m.scrollWidth <= m.clientWidth, `no horizontal scrolling (${m.scrollWidth} > ${m.clientWidth})`);
    assert.ok(m.sceneTop < m.settingsTop && m.chartsTop < m.settingsTop, 'the table and the curves come before the settings');
    assert.ok(m.tableWidth >= (width < 640 ? 300 : 200), `the table is drawn large enough (${m.tableWidth} px)`);
    assert.deepEqual(m.small, [], 'touch targets under 44 px');
    await page.close();
  });
}

test('the focus ring is at least 3:1 against the panels', async () => {
  const { page } = await openLab(env);
  await page.getByRole('button', { name: 'Step episode', exact: true }).focus();
  await page.keyboard.press('Shift+Tab');
  await page.keyboard.press('Tab');
  const [ring, panel, backdrop] = await page.evaluate(() => {
    const style = getComputedStyle(document.activeElement);
    return [style.outlineColor, getComputedStyle(document.querySelector('.panel')).backgroundColor, getComputedStyle(document.body).backgroundColor];
  });
  assert.ok(contrast(ring, panel) >= 3, `focus ring ${ring} on ${panel}: ${contrast(ring, panel).toFixed(2)}:1`);
  assert.ok(contrast(ring, backdrop) >= 3, `focus ring ${ring} on ${backdrop}: ${contrast(ring, backdrop).toFixed(2)}:1`);
  await page.close();
});

/** axe-core's WCAG 2.2 AA violations in the page as it is now. */
async function violations(page) {
  await page.addScriptTag({ content: axe });
  return page.evaluate(async () => {
    const result = await window.axe.run(document, { runOnly: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'] });
    return result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).slice(0, 4).join(', ')}`);
  });
}

test('axe-core finds no WCAG 2.2 AA violation in the main states, on a desktop and a phone', async () => {
  const states = [
    ['loaded', 'runs=20', async () => {}],
    ['a bad link', 'alpha=abc&toString=1&grid=9x9', async () => {}],
    ['a bad value in a control', 'runs=20', async (page) => {
      await page.getByLabel('Learning rate α').fill('7');
      await page.waitForFunction(() => document.getElementById('f-alpha').getAttribute('aria-invalid') === 'true');
    }],
    ['trained twice (a ghost and a kept curve), then swept', 'runs=20&episodes=30&scales=0,0.1', async (page) => {
      await page.getByRole('button', { name: 'Train', exact: true }).click();
      await waitForStatus(page, 'Finished');
      await page.getByRole('button', { name: 'Keep', exact: true }).click();
      await page.getByLabel('Scale factor s (exact)').fill('0.1');
      await page.waitForFunction(() => window.qsdLab.run.config?.scale === 0.1 && window.qsdLab.run.status === 'finished');
      await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
      await waitForStatus(page, 'Sweep finished');
    }],
    ['classroom mode', 'classroom=1&runs=20', async () => {}],
    ['Q-values shown, the inspector open after three moves, a refused Q-table file', 'runs=20', async (page) => {
      await page.getByLabel('Show Q-values').check();
      for (let m = 1; m <= 3; m++) {
        await page.getByRole('button', { name: 'Step move', exact: true }).click();
        await page.waitForFunction((n) => window.qsdLab.inspect?.position.moves === n, m);
      }
      await page.locator('#load-q').setInputFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"format": "other"}') });
      await page.waitForFunction(() => !document.getElementById('q-file-error').hidden);
    }],
    ['a picked state with the greedy tour shown', 'runs=20', async (page) => {
      await page.getByLabel('Show Q-values').check();
      await page.getByLabel('Show greedy tour').check();
      await page.getByLabel('Pick a state').check();
      await page.waitForFunction(() => !document.getElementById('state-picker').hidden && /not drawn over a picked state/.test(document.getElementById('tour-text').textContent));
      await page.getByRole('button', { name: 'G2 clean' }).click();
      await page.waitForFunction(() => window.qsdLab.tableInspect?.state[1] === '1');
    }],
  ];
  const found = [];
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    for (const [name, hash, act] of states) {
      const { page } = await openLab(env, hash);
      await page.setViewportSize({ width, height });
      await act(page);
      for (const v of await violations(page)) found.push(`${width}px, ${name}: ${v}`);
      await page.close();
    }
  }
  assert.deepEqual(found, []);
});
