// The URL hash is the shareable state: controls update it, opening a link
// restores it, and a bad value in a link is replaced by its default with a
// visible warning that names it.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const hashOf = (page) => new URL(page.url()).hash.slice(1);
const param = (page, key) => new URLSearchParams(hashOf(page)).get(key);

test('moving the s slider (with the keyboard) updates the URL', async () => {
  const { page } = await openLab(env);
  const slider = page.getByLabel('Scale factor s', { exact: true });
  await slider.focus();
  for (let i = 0; i < 12; i++) await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => location.hash.includes('scale=0.12'));
  assert.equal(param(page, 'scale'), '0.12');
  assert.equal(await page.getByLabel('Scale factor s (exact)').inputValue(), '0.12');
  // Typing in a box updates it too, with the CLI's flag name.
  await page.getByLabel('Max steps').fill('25');
  await page.waitForFunction(() => location.hash.includes('max-steps=25'));
  await page.close();
});

test('a link opens with its values', async () => {
  const { page } = await openLab(env, 'preset=paper-4x4&alpha=0.5&gamma=0.8&epsilon=0.2&max-steps=20&episodes=50&runs=77&scale=0.06&seed=42');
  assert.equal(await page.getByLabel('Preset').inputValue(), 'paper-4x4');
  assert.equal(await page.getByLabel('Learning rate α').inputValue(), '0.5');
  assert.equal(await page.getByLabel('Discount γ').inputValue(), '0.8');
  assert.equal(await page.getByLabel('Exploration ε').inputValue(), '0.2');
  assert.equal(await page.getByLabel('Max steps').inputValue(), '20');
  assert.equal(await page.getByLabel('Episodes', { exact: true }).inputValue(), '50');
  assert.equal(await page.getByLabel('Runs', { exact: true }).inputValue(), '77');
  assert.equal(await page.getByLabel('Seed', { exact: true }).inputValue(), '42');
  assert.equal(await page.getByLabel('Scale factor s', { exact: true }).inputValue(), '0.06');
  assert.equal(await page.getByLabel('Scale factor s (exact)').inputValue(), '0.06');
  // The 4×4 preset's sweep scales are the paper's.
  assert.equal(await page.getByLabel('Scales', { exact: true }).inputValue(), '0,0.04,0.06,0.08,0.1,0.12');
  assert.equal(await page.locator('#url-warnings').isVisible(), false);
  const config = await page.evaluate(() => ({ ...window.qsdLab.state }));
  assert.equal(config.grid, '4x4');
  assert.deepEqual(config.objects, [5, 6, 9, 10]);
  await page.close();
});

test('a bad value in the link shows a warning naming it and uses the default', async () => {
  const { page } = await openLab(env, 'alpha=abc&runs=0&gamma=0.95&grid=7x7');
  const warning = page.getByRole('alert').filter({ hasText: 'could not be used' });
  await warning.waitFor();
  const text = await warning.textContent();
  assert.match(text, /URL value alpha=abc: must be in \(0, 1\], got "abc"; using 0\.3/);
  assert.match(text, /URL value runs=0: must be in \[1, 1000000\]/);
  assert.match(text, /URL value grid=7x7 has rows or columns the page does not show \(2 to 6 each; the qsd command line allows 1 to 8\)/);
  assert.equal(await page.getByLabel('Learning rate α').inputValue(), '0.3');
  assert.equal(await page.getByLabel('Runs', { exact: true }).inputValue(), '1000');
  assert.equal(await page.getByLabel('Discount γ').inputValue(), '0.95', 'good values in the same link are kept');
  // The URL is rewritten with the values actually used.
  await page.waitForFunction(() => location.hash.includes('alpha=0.3'));
  await page.close();
});

test('a link edited while the page redraws its views is read, never written over by the old settings', async () => {
  const { page, errors } = await openLab(env, 'scale=0.02');
  // The hashchange comes a task later; a redraw before it (any event or engine message) must not
  // put the old settings' link back.
  await page.evaluate(() => { location.hash = 'scale=0.3&episodes=30'; window.qsdLab.flushViews(); });
  await page.waitForFunction(() => document.getElementById('f-scale-exact').value === '0.3');
  await page.evaluate(() => window.qsdLab.settled());
  assert.match(page.url(), /scale=0\.3/);
  assert.equal(await page.evaluate(() => window.qsdLab.linkOfSettings), new URL(page.url()).hash.slice(1));
  assert.deepEqual(errors, []);
  await page.close();
});

test('pasting a new link into the same tab loads it', async () => {
  const { page } = await openLab(env, 'scale=0.02');
  await page.evaluate(() => { location.hash = 'scale=0.2&episodes=30&classroom=1'; });
  await page.waitForFunction(() => document.getElementById('f-scale-exact').value === '0.2');
  assert.equal(await page.getByLabel('Episodes', { exact: true }).inputValue(), '30');
  assert.equal(await page.getByLabel('Learning rate α').isVisible(), false, 'classroom mode from the link');
  await page.close();
});

test('the last edit of the link wins: a second edit 0–10 ms after the first, and a burst of 200 edits in one task', async () => {
  const { page, errors } = await openLab(env, 'scale=0.02&runs=10');
  for (const gap of [0, 1, 3, 5, 10]) {
    await page.evaluate((ms) => new Promise((resolve) => {
      location.hash = 'scale=0.3&runs=10';
      setTimeout(() => { location.hash = 'scale=0.5&runs=10'; resolve(); }, ms);
    }), gap);
    await page.evaluate(() => window.qsdLab.settled());
    assert.equal(await page.evaluate(() => window.qsdLab.state.scale), 0.5, `a second edit ${gap} ms after the first`);
    assert.equal(param(page, 'scale'), '0.5', `the link keeps the second edit (${gap} ms)`);
    await page.evaluate(() => { location.hash = 'scale=0.02&runs=10'; });
    await page.evaluate(() => window.qsdLab.settled());
  }
  // Edits are read one at a time, the link as it is then: a burst is a read or two, and ends on its last.
  await page.evaluate(() => { for (let i = 1; i <= 200; i++) location.hash = `runs=10&scale=${(i / 200).toFixed(3)}`; });
  await page.evaluate(() => window.qsdLab.settled());
  assert.equal(await page.evaluate(() => window.qsdLab.state.scale), 1);
  assert.equal(param(page, 'scale'), '1');
  assert.deepEqual(errors, []);
  await page.close();
});
