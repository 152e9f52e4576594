// Screenshots of a lesson for a person to look at (never asserts): a step with a prediction
// before and after Do it, and a step with teacher notes, at 1280×800 and 390×844, written
// to the folder given (default /tmp/qsd-lesson-shots).
//
//   node tests/browser/shoot-lesson.mjs [--out DIR]

import { mkdir } from 'node:fs/promises';
import { parseArgs } from 'node:util';
import { launch, openLab } from './harness.mjs';

const { values: opts } = parseArgs({ options: { out: { type: 'string', default: '/tmp/qsd-lesson-shots' } } });
await mkdir(opts.out, { recursive: true });

const SIZES = [
  { name: '1280x800', width: 1280, height: 800 },
  { name: '390x844', width: 390, height: 844 },
];

/** Press Do it and wait until the step has run and the page has settled. */
async function doIt(page) {
  await page.getByRole('button', { name: 'Do it', exact: true }).click();
  await page.waitForFunction(() => document.getElementById('lesson-do').getAttribute('aria-disabled') === 'false', null, { timeout: 600_000 });
  await page.evaluate(() => window.qsdLab.settled());
}

const env = await launch();
try {
  for (const size of SIZES) {
    const { page, errors } = await openLab(env, 'lesson=what-does-s-do&step=1&teacher=1');
    await page.setViewportSize({ width: size.width, height: size.height });
    const shot = (what, full = false) => page.screenshot({ path: `${opts.out}/${size.name}-${what}.png`, fullPage: full });
    const lesson = page.locator('#lesson');
    await lesson.scrollIntoViewIfNeeded();
    await shot('1-predict-teacher');
    await page.getByLabel('Your prediction').fill('95');
    await doIt(page);
    await shot('2-after-do-it');
    await lesson.scrollIntoViewIfNeeded();
    await shot('3-revealed');
    // A step with choices, in another lesson: the greedy tours.
    await page.evaluate(() => { location.hash = 'lesson=how-close-to-the-shortest-tour&step=2&teacher=1'; });
    await page.getByRole('region', { name: /step 2 of 4/ }).waitFor();
    await page.getByRole('radio', { name: 'About 9', exact: true }).check();
    await lesson.scrollIntoViewIfNeeded();
    await shot('4-choices');
    await doIt(page);
    await shot('5-choices-after-do-it');
    await lesson.scrollIntoViewIfNeeded();
    await shot('6-choices-revealed');
    // Inside the learner: the first move's update, revealed beside the predicted value.
    await page.evaluate(() => { location.hash = 'lesson=values-spreading&step=1&teacher=1'; });
    await page.getByRole('region', { name: /step 1 of 5/ }).waitFor();
    await doIt(page);
    await page.getByRole('button', { name: 'Next', exact: true }).click();
    await page.getByLabel('Your prediction').fill('0.3');
    await doIt(page);
    await shot('7-values-after-do-it');
    await lesson.scrollIntoViewIfNeeded();
    await shot('8-values-revealed');
    // Be the arm: a picked state's values, the ★ the class predicted.
    await page.evaluate(() => { location.hash = 'lesson=be-the-arm&step=3&teacher=1'; });
    await page.getByRole('region', { name: /step 3 of 4/ }).waitFor();
    await page.getByRole('radio', { name: 'G9, the last dirty cell', exact: true }).check();
    await doIt(page);
    await shot('9-picked-state-after-do-it');
    await lesson.scrollIntoViewIfNeeded();
    await shot('10-picked-state-revealed');
    console.log(`${size.name}: ${errors.length ? errors.join('; ') : 'no errors'}`);
    await page.close();
  }
} finally {
  await env.close();
}
