/**
 * The Spring worker of the script embed (`dist/embed/quatlab-widgets.js`).
 *
 * A page may not start a module worker from another origin's URL, and the script embed usually is on
 * another origin than the page using it. So the embed build carries the worker's code inside the one
 * script and starts it from a `blob:` URL, which belongs to the page's own origin. Where even that is
 * refused (a host whose Content-Security-Policy has no `blob:` for workers), the worker fails to load
 * before it ever answers: then the same handler runs on the main thread, in chunks, and the request
 * that was waiting is sent again. The widgets never see the difference.
 *
 * scripts/build-embed.ts resolves `src/worker/spawn.ts` to this module for that build only; the site
 * keeps its same-origin module worker file.
 */
import SpringWorker from '../worker/spring.worker.ts?worker&inline';
import { mainThreadWorker } from '../worker/main-thread.ts';
import type { WorkerLike } from '../worker/client.ts';
import type { WorkerRequest, WorkerResponse } from '../worker/protocol.ts';

/** Where the solver of a worker made by `createEmbedWorker` runs now: for tests and the Embedding page. */
export type EmbedWorkerMode = 'blob-worker' | 'main-thread';

/** A WorkerLike over the inline (blob) worker that falls back to the main thread if the worker cannot load. */
export function createEmbedWorker(): WorkerLike & { readonly mode: EmbedWorkerMode } {
  let heard = false;
  let lastSolve: WorkerRequest | undefined;
  let mode: EmbedWorkerMode = 'blob-worker';
  const outer: WorkerLike & { mode: EmbedWorkerMode } = {
    onmessage: null,
    onerror: null,
    get mode() {
      return mode;
    },
    postMessage(msg) {
      if (msg.type === 'solve') lastSolve = msg;
      inner.postMessage(msg);
    },
    terminate() {
      inner.terminate();
    },
  };
  const deliver = (msg: WorkerResponse) => outer.onmessage?.({ data: msg });
  const mainThread = () => {
    const w = mainThreadWorker();
    w.onmessage = (e) => deliver(e.data);
    return w;
  };
  const toMainThread = () => {
    mode = 'main-thread';
    inner.terminate();
    inner = mainThread();
    if (lastSolve) inner.postMessage(lastSolve);
  };

  let inner: WorkerLike;
  try {
    const w = new SpringWorker() as unknown as WorkerLike;
    w.onmessage = (e) => {
      heard = true;
      deliver(e.data);
    };
    w.onerror = (e) => {
      // A load failure (CSP, no blob: support) comes before any answer; a crash after one is reported.
      if (!heard) {
        (e as unknown as Event).preventDefault?.();
        toMainThread();
      } else {
        outer.onerror?.(e);
      }
    };
    inner = w;
  } catch {
    mode = 'main-thread';
    inner = mainThread();
  }
  return outer;
}

/** This module stands in for src/worker/spawn.ts in the embed build, under the same name. */
export { createEmbedWorker as spawnSpringWorker };
