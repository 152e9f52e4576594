// Measures what a burst of link edits costs the page's main thread: 200 hash edits in one task
// (a script, or a user holding a key in the address bar), then the page settles on the last.
// Prints the long tasks' total (ms) and whether the last edit won. Not a test: a measurement
// (issue 20, item 6). Usage: node tests/browser/measure-link-edits.mjs [--edits N] [--repeat K]
import { launch, openLab } from './harness.mjs';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const edits = arg('edits', 200);
const repeat = arg('repeat', 3);

const env = await launch();
try {
  for (let k = 0; k < repeat; k++) {
    const { page } = await openLab(env, 'runs=10');
    await page.evaluate(() => window.qsdLab.settled());
    const r = await page.evaluate(async (n) => {
      const long = [];
      const observer = new PerformanceObserver((list) => long.push(...list.getEntries().map((e) => e.duration)));
      observer.observe({ type: 'longtask', buffered: false });
      const t0 = performance.now();
      for (let i = 1; i <= n; i++) location.hash = `runs=10&scale=${(i / n).toFixed(3)}`;
      const edit = performance.now() - t0; // the edits themselves (the script's own task)
      await new Promise((res) => setTimeout(res, 0));
      await window.qsdLab.settled();
      const total = performance.now() - t0;
      await new Promise((res) => setTimeout(res, 100));
      observer.disconnect();
      return { total, edit, long: long.reduce((a, b) => a + b, 0), longest: Math.max(0, ...long), scale: window.qsdLab.state.scale };
    }, edits);
    console.log(`${edits} edits: the edits' own task ${r.edit.toFixed(0)} ms, settled after ${r.total.toFixed(0)} ms; long tasks ${r.long.toFixed(0)} ms (longest ${r.longest.toFixed(0)} ms); ends on s = ${r.scale}`);
    await page.close();
  }
} finally {
  await env.close();
}
