/**
 * Starts the site's Spring worker: the same-origin module worker file that Vite bundles from this URL.
 * The script embed's build resolves this module to src/embed/worker.ts instead (an inline worker, since a
 * page may not start a module worker from another origin): see scripts/build-embed.ts.
 */
import type { WorkerLike } from './client.ts';

/** The module worker of `spring.worker.ts`, or null where Workers are unavailable. */
export function spawnSpringWorker(): WorkerLike | null {
  if (typeof Worker === 'undefined') return null;
  try {
    return new Worker(new URL('./spring.worker.ts', import.meta.url), { type: 'module' }) as unknown as WorkerLike;
  } catch {
    return null;
  }
}
