/**
 * The typed client of the Spring worker for the widgets: `solve` posts a request and resolves with the
 * result, or with null once a newer `solve` has superseded it (its late messages are dropped by id).
 * Where Web Workers are unavailable the same handler runs on the main thread, in chunks, instead.
 */
import type { Curve } from '../lib/interp/curve.ts';
import type { Quat } from '../lib/quat/types.ts';
import type { SolverStatus } from '../lib/spring/solver.ts';
import { mainThreadWorker } from './main-thread.ts';
import type { ProgressMessage, SolveOptions, WorkerRequest, WorkerResponse } from './protocol.ts';
import { spawnSpringWorker } from './spawn.ts';

/** A finished solve. `energy` is eq. 6.23 with l = 1, c_k = 1 on the (unit) frames. */
export interface SpringResult {
  curve: Curve;
  energy: number;
  /** The solver's own energy F at the end: the quantity the progress messages carry. */
  objective: number;
  iterations: number;
  ms: number;
  status: SolverStatus;
}

/** The part of a Worker the client uses (a test double can stand in). */
export interface WorkerLike {
  postMessage(msg: WorkerRequest): void;
  onmessage: ((e: { data: WorkerResponse }) => void) | null;
  onerror: ((e: { message?: string }) => void) | null;
  terminate(): void;
}

export interface SpringClient {
  /**
   * Solves Spring for the keys over `frames` frames; `onProgress` sees every progress message of this
   * request. Resolves to null if a newer `solve` (or `cancel`) superseded it; rejects with the worker's
   * error message (bad keys or options, a failed solver).
   */
  solve(keys: readonly Quat[], frames: number, options?: SolveOptions, onProgress?: (p: ProgressMessage) => void): Promise<SpringResult | null>;
  /** Stops the running request; its promise resolves to null. */
  cancel(): void;
  /** Terminates the worker; pending requests resolve to null. */
  dispose(): void;
  /** True when a real Web Worker runs the solver, false for the main-thread fallback. */
  readonly inWorker: boolean;
}

interface Pending {
  id: number;
  resolve: (r: SpringResult | null) => void;
  reject: (e: Error) => void;
  onProgress?: (p: ProgressMessage) => void;
}

/**
 * Creates a client. `makeWorker` defaults to the module worker of `spring.worker.ts`; pass a factory
 * returning null (or have no Worker global) to get the main-thread fallback.
 */
export function createSpringClient(makeWorker: () => WorkerLike | null = spawnSpringWorker): SpringClient {
  const real = makeWorker();
  const worker = real ?? mainThreadWorker();
  let nextId = 1;
  let pending: Pending | null = null;

  function settleSuperseded(): void {
    if (pending) {
      pending.resolve(null);
      pending = null;
    }
  }

  worker.onmessage = (e) => {
    const msg = e.data;
    if (!pending || msg.id !== pending.id) return; // a superseded request's late message
    if (msg.type === 'progress') pending.onProgress?.(msg);
    else if (msg.type === 'done') {
      const p = pending;
      pending = null;
      p.resolve({ curve: msg.curve, energy: msg.energy, objective: msg.objective, iterations: msg.iterations, ms: msg.ms, status: msg.status });
    } else if (msg.type === 'error') {
      const p = pending;
      pending = null;
      p.reject(new Error(msg.message));
    }
  };
  worker.onerror = (e) => {
    const p = pending;
    pending = null;
    p?.reject(new Error(`Spring worker failed: ${e.message ?? 'unknown error'}`));
  };

  return {
    inWorker: real !== null,
    solve(keys, frames, options = {}, onProgress) {
      settleSuperseded();
      const id = nextId++;
      return new Promise<SpringResult | null>((resolve, reject) => {
        pending = { id, resolve, reject, onProgress };
        worker.postMessage({ type: 'solve', id, keys: keys.map((q) => [q[0], q[1], q[2], q[3]] as Quat), frames, options });
      });
    },
    cancel() {
      if (pending) worker.postMessage({ type: 'cancel', id: pending.id });
      settleSuperseded();
    },
    dispose() {
      settleSuperseded();
      worker.terminate();
    },
  };
}
