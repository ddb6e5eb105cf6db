/** The Spring handler on the calling thread behind the Worker interface: the fallback where no worker can run. */
import { createSpringHandler } from './handler.ts';
import type { WorkerLike } from './client.ts';

/** A WorkerLike that runs the handler on this thread; after `terminate` it delivers nothing more. */
export function mainThreadWorker(): WorkerLike {
  const w: WorkerLike = {
    onmessage: null,
    onerror: null,
    postMessage: (msg) => handle(msg),
    terminate: () => {
      w.onmessage = null;
    },
  };
  const handle = createSpringHandler((msg) => w.onmessage?.({ data: msg }));
  return w;
}
