// The core's wasm under Node, as the page's worker uses it: its schema installed into
// state.js, and its resolution rule for parseHash.

import { readFile } from 'node:fs/promises';
import { installSchema } from '../../web/js/app/state.js';

/** @returns {Promise<{ qsd: object, resolve: (pairs: string[][]) => Promise<object> }>} */
export async function loadCore() {
  const qsd = await import('../../web/pkg/qsd.js');
  qsd.initSync({ module: await readFile(new URL('../../web/pkg/qsd_bg.wasm', import.meta.url)) });
  installSchema(qsd.schema());
  return { qsd, resolve: async (pairs) => qsd.resolve_config(pairs) };
}
