// The README's pictures are current: made again by the script that made them
// (tests/browser/readme-images.mjs, run by scripts/docs-images.sh) and compared with docs/.
// The reproduction figure is the CLI's SVG text, byte for byte; the page's picture is compared
// pixel by pixel in Chromium (at most 1% of the pixels may differ by more than a small amount,
// for antialiasing), so a change of the stage's layout, its words or its curves shows.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch } from './harness.mjs';
import { DOCS, drawReproduction, shootPage } from './readme-images.mjs';

const STALE = 'run `bash scripts/docs-images.sh` and commit docs/';

let env;
let out;
before(async () => {
  env = await launch();
  out = await mkdtemp(join(tmpdir(), 'qsd-docs-'));
});
after(async () => {
  await env?.close();
  await rm(out, { recursive: true, force: true });
});

test('docs/reproduction.svg is what qsd figures draws now', async () => {
  drawReproduction(out);
  const now = await readFile(join(out, 'reproduction.svg'), 'utf8');
  assert.ok(now.includes('<svg'), 'an SVG');
  assert.equal(now, await readFile(join(DOCS, 'reproduction.svg'), 'utf8'), `docs/reproduction.svg is stale: ${STALE}`);
});

test('docs/page.png shows the stage as the page draws it now', async () => {
  await shootPage(env, out);
  const [a, b] = await Promise.all([readFile(join(out, 'page.png')), readFile(join(DOCS, 'page.png'))]);
  const page = await env.context.newPage();
  const diff = await page.evaluate(async ([x, y]) => {
    const pixels = async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = new OffscreenCanvas(img.width, img.height);
      const ctx = c.getContext('2d');
      ctx.drawImage(img, 0, 0);
      return { w: img.width, h: img.height, data: ctx.getImageData(0, 0, img.width, img.height).data };
    };
    const [p, q] = [await pixels(x), await pixels(y)];
    if (p.w !== q.w || p.h !== q.h) return { size: `${p.w}×${p.h} against ${q.w}×${q.h}` };
    let differ = 0;
    for (let i = 0; i < p.data.length; i += 4) {
      const d = Math.max(...[0, 1, 2].map((k) => Math.abs(p.data[i + k] - q.data[i + k])));
      if (d > 48) differ += 1;
    }
    return { share: differ / (p.w * p.h) };
  }, [a.toString('base64'), b.toString('base64')]);
  await page.close();
  assert.equal(diff.size, undefined, `docs/page.png has another size (${diff.size}): ${STALE}`);
  assert.ok(diff.share <= 0.01, `${(diff.share * 100).toFixed(2)}% of docs/page.png's pixels differ from the page now: ${STALE}`);
});
