// What the page keeps across a reload of the same tab: the finished result,
// the kept curves and the last sweep, in IndexedDB (typed arrays are stored
// as they are, so ten thousand episodes of eight kept curves fit), under an
// id this tab keeps in sessionStorage (another tab starts afresh). Storage
// that is unavailable (a private window, a full disk) only means nothing is
// restored; the page never fails for it.

const DB = 'qsd-lab';
const STORE = 'tabs';
const TAB_KEY = 'qsd-lab-tab';

const newId = () => `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`;

/**
 * This tab's id (made once per tab; it survives reloads, not a new tab). window.open and
 * "Duplicate tab" copy sessionStorage, so a copied id may belong to another live tab: each
 * tab holds a Web Lock named after its id for as long as it lives, and a tab that finds its
 * id's lock held takes a new id (atomic, no waiting for an answer that may never come).
 * @type {Promise<string>}
 */
const tabIdReady = (async () => {
  let id = sessionStorage.getItem(TAB_KEY) || newId();
  try {
    // Held until the tab goes away (the callback's promise never settles).
    const claim = (name) => new Promise((resolve) => {
      navigator.locks.request(`qsd-lab-tab:${name}`, { ifAvailable: true }, (lock) => {
        resolve(lock !== null);
        return lock ? new Promise(() => {}) : undefined;
      }).catch(() => resolve(true));
    });
    if (navigator.locks && !(await claim(id))) {
      id = newId();
      await claim(id);
    }
  } catch {
    // No Web Locks (an old browser): the copied id is kept, as before.
  }
  sessionStorage.setItem(TAB_KEY, id);
  return id;
})();

/** This tab's id, once it is known to be this tab's own. */
const tabId = () => tabIdReady;

function open() {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DB, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
}

async function transact(mode, work) {
  const db = await open();
  try {
    return await new Promise((resolve, reject) => {
      const tx = db.transaction(STORE, mode);
      const request = work(tx.objectStore(STORE));
      tx.oncomplete = () => resolve(request?.result);
      tx.onerror = () => reject(tx.error);
      tx.onabort = () => reject(tx.error);
    });
  } finally {
    db.close();
  }
}

/**
 * What is worth keeping of the session: plain data only.
 * @param {object} session
 */
function snapshot(session) {
  return {
    savedAt: Date.now(),
    result: session.result ? { json: session.result.json, config: session.result.config } : null,
    kept: session.kept.map(({ label, plain, key, finished, json, color, curves, stderr }) => ({ label, plain, key, finished, json, color, curves, stderr })),
    keptTotal: session.keptTotal,
    sweep: session.sweep.last ? { json: session.sweep.last.json } : null,
  };
}

/** Save the session's results for a reload of this tab (at most one write in flight). */
export function createPersistence() {
  let writing = Promise.resolve();
  return {
    save(session) {
      const data = snapshot(session);
      writing = writing
        .then(() => tabId())
        .then((id) => transact('readwrite', (store) => store.put(data, id)))
        .catch(() => {});
      return writing;
    },
    /** This tab's id (the key of its record; the browser tests read it). */
    id: () => tabId(),
    /** The saved results of this tab, or null. */
    async load() {
      try {
        const id = await tabId();
        return (await transact('readonly', (store) => store.get(id))) ?? null;
      } catch {
        return null;
      }
    },
  };
}
