// The autosave's store in the browser: one IndexedDB object store through
// idb-keyval. `write` is a single readwrite transaction, so a snapshot's
// records, its manifest and the deletion of the records it replaced commit
// together. A QuotaExceededError arrives as the transaction's error and is
// passed on as it is (the core reports it as "storage full").

import { createStore, getMany, keys, promisifyRequest, type UseStore } from 'idb-keyval';
import type { AutosaveStore } from './autosave.ts';

export const AUTOSAVE_DB_NAME = 'keyframe-editor';
export const AUTOSAVE_STORE_NAME = 'autosave';

/**
 * How long the first access may take before storage counts as unavailable:
 * some browsers (private modes, blocked storage) never answer an open.
 */
const OPEN_TIMEOUT_MS = 3000;

function withTimeout<T>(promise: Promise<T>, ms: number): Promise<T> {
  return new Promise<T>((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('IndexedDB did not open in time')), ms);
    promise.then(
      (value) => {
        clearTimeout(timer);
        resolve(value);
      },
      (error: unknown) => {
        clearTimeout(timer);
        reject(error);
      },
    );
  });
}

/** The IndexedDB store, or null where there is no IndexedDB (or opening it throws at once). */
export function idbAutosaveStore(): AutosaveStore | null {
  if (typeof indexedDB === 'undefined') return null;
  let store: UseStore;
  try {
    store = createStore(AUTOSAVE_DB_NAME, AUTOSAVE_STORE_NAME);
  } catch {
    return null;
  }
  let opened = false;
  return {
    async keys() {
      const all = opened ? keys(store) : withTimeout(keys(store), OPEN_TIMEOUT_MS);
      const result = await all;
      opened = true;
      return result.filter((key): key is string => typeof key === 'string');
    },
    getMany: (wanted) => getMany([...wanted], store),
    write: (puts, deletes) =>
      store('readwrite', (objects) => {
        for (const [key, value] of puts) objects.put(value, key);
        for (const key of deletes) objects.delete(key);
        return promisifyRequest(objects.transaction);
      }),
  };
}
