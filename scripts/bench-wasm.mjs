// ns per environment step of the optimised wasm core (web/pkg) under Node, through the same
// `Lab` binding the page's worker uses. Usage: node scripts/bench-wasm.mjs PRESET RUNS
import { readFile } from 'node:fs/promises';
import init, { Lab, default_config } from '../web/pkg/qsd.js';

const [preset = 'paper-3x3', runs = '1000'] = process.argv.slice(2);
await init({ module_or_path: await readFile(new URL('../web/pkg/qsd_bg.wasm', import.meta.url)) });

function once() {
  const config = { ...default_config(preset), runs: Number(runs), scale: 0.1 };
  const lab = new Lab(config);
  const start = process.hrtime.bigint();
  while (!lab.advance(1e7)) { /* train */ }
  const ns = Number(process.hrtime.bigint() - start);
  const steps = JSON.parse(lab.result_json()).total_steps;
  lab.free();
  return ns / steps;
}

once(); // warm up the JIT tiers
const best = Math.min(once(), once(), once());
console.log(best.toFixed(2));
