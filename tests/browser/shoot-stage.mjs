// Screenshots of the stage for a person to look at (never asserts): each state the stage
// work changed, at 1280×800, 1280×720, 1920×1080 with presenter=1 and 390×844, written to
// the folder given (default /tmp/qsd-shots).
//
//   node tests/browser/shoot-stage.mjs [--out DIR] [--only NAME]

import { mkdir } from 'node:fs/promises';
import { parseArgs } from 'node:util';
import { launch, openLab, waitForStatus } from './harness.mjs';

const { values: opts } = parseArgs({ options: { out: { type: 'string', default: '/tmp/qsd-shots' }, only: { type: 'string', default: '' } } });
await mkdir(opts.out, { recursive: true });

const SIZES = [
  { name: '1280x800', width: 1280, height: 800, hash: '' },
  { name: '1280x720', width: 1280, height: 720, hash: '' },
  { name: '1920x1080-presenter', width: 1920, height: 1080, hash: 'presenter=1' },
  { name: '390x844', width: 390, height: 844, hash: '' },
];

const env = await launch();
try {
  for (const size of SIZES) {
    if (opts.only && !size.name.includes(opts.only)) continue;
    const { page, errors } = await openLab(env, size.hash);
    await page.setViewportSize({ width: size.width, height: size.height });
    const shot = (what) => page.screenshot({ path: `${opts.out}/${size.name}-${what}.png` });
    await shot('1-ready');
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
    await shot('2-trained');
    await page.getByRole('button', { name: 'Keep', exact: true }).click();
    await page.getByLabel('Scale factor s (exact)').fill('0.2');
    await page.getByLabel('Scale factor s (exact)').press('Enter');
    await page.waitForFunction(() => !document.getElementById('compare-text').hidden || window.qsdLab.run.status === 'finished');
    await waitForStatus(page, 'Finished');
    await page.waitForTimeout(300); // a picture for a person: let the last frame paint
    await shot('3-compare');
    // The curves scrolled into view (on a phone the s control stays docked above them).
    await page.locator('#chart-distance').scrollIntoViewIfNeeded();
    await shot('4-curves-in-view');
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.getByLabel('Rows', { exact: true }).selectOption('4');
    await page.getByLabel('Columns', { exact: true }).selectOption('4');
    await waitForStatus(page, 'Finished');
    await page.waitForTimeout(300);
    await shot('5-warning-4x4-g5');
    console.log(`${size.name}: ${errors.length ? errors.join('; ') : 'no errors'}`);
    await page.close();
  }
} finally {
  await env.close();
}
