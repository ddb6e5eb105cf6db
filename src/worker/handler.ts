/**
 * The Spring worker's message handler as a plain function, so Node tests drive it: one request in flight,
 * the newest wins, progress throttled, errors returned as messages. It never touches worker globals;
 * `spring.worker.ts` binds it to `self`.
 */
import { comparisonEnergy } from '../lib/methods.ts';
import { createSpringSolver } from '../lib/spring/create.ts';
import type { SpringSolver } from '../lib/spring/solver.ts';
import type { ProgressMessage, SolveRequest, WorkerResponse } from './protocol.ts';

/** Posts a response, with the buffers to transfer. */
export type Post = (msg: WorkerResponse, transfer?: Transferable[]) => void;

/** Timing knobs and the scheduler, injectable for tests. */
export interface HandlerOptions {
  /** Clock in ms (default performance.now). */
  clock?: () => number;
  /** Runs fn soon, after pending messages are seen (default setTimeout(fn, 0)). */
  schedule?: (fn: () => void) => void;
  /** Iterate for about this long before yielding (default 8 ms). */
  chunkMs?: number;
  /** At most one progress message per this many ms (default 16). */
  progressMs?: number;
  /** At most one progress message with frames per this many ms (default 50). */
  framesMs?: number;
}

interface Job {
  id: number;
  solver: SpringSolver;
  start: number;
  lastProgress: number;
  lastFrames: number;
}

type Transferable = ArrayBuffer;

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

/** Checks the shape of a solve request; returns a message naming what is wrong, or null. */
function badRequest(m: SolveRequest): string | null {
  if (!Array.isArray(m.keys)) return 'solve: keys must be an array of [w, x, y, z]';
  if (!Number.isInteger(m.frames)) return `solve: frames must be a whole number, got ${String(m.frames)}`;
  if (m.options !== undefined && (typeof m.options !== 'object' || m.options === null)) return 'solve: options must be an object';
  return null;
}

/**
 * Creates the handler: call the returned function with every message the worker receives. A `solve`
 * starts a job and supersedes the running one (whose messages simply stop); `cancel` stops a job.
 */
export function createSpringHandler(post: Post, opts: HandlerOptions = {}): (msg: unknown) => void {
  const clock = opts.clock ?? (() => performance.now());
  const schedule = opts.schedule ?? ((fn: () => void) => void setTimeout(fn, 0));
  const chunkMs = opts.chunkMs ?? 8;
  const progressMs = opts.progressMs ?? 16;
  const framesMs = opts.framesMs ?? 50;
  let current: Job | null = null;

  function fail(id: number, e: unknown): void {
    post({ type: 'error', id, message: errorText(e) });
  }

  function run(job: Job): void {
    if (current !== job) return; // superseded or cancelled while waiting
    try {
      const t0 = clock();
      const s = job.solver.state;
      while (!s.done && clock() - t0 < chunkMs) job.solver.step(1);
      if (!Number.isFinite(s.energy)) throw new Error(`Spring: the energy became non-finite at iteration ${s.iteration}`);
      const t = clock();
      if (s.done) {
        current = null;
        const frames = Float64Array.from(s.frames);
        for (let i = 0; i < frames.length; i += 4) {
          const r = Math.hypot(frames[i], frames[i + 1], frames[i + 2], frames[i + 3]);
          if (r !== 1) for (let c = 0; c < 4; c++) frames[i + c] /= r;
        }
        for (const k of s.keyIndices) frames.set(s.frames.subarray(4 * k, 4 * k + 4), 4 * k);
        const keyIndices = Int32Array.from(s.keyIndices);
        post(
          { type: 'done', id: job.id, curve: { frames, keyIndices }, energy: comparisonEnergy(frames) ?? 0, objective: s.energy, iterations: s.iteration, ms: t - job.start, status: s.status },
          [frames.buffer as ArrayBuffer, keyIndices.buffer as ArrayBuffer],
        );
        return;
      }
      if (t - job.lastProgress >= progressMs) {
        job.lastProgress = t;
        const msg: ProgressMessage = { type: 'progress', id: job.id, iteration: s.iteration, energy: s.energy, stage: s.stage };
        const transfer: Transferable[] = [];
        if (t - job.lastFrames >= framesMs) {
          job.lastFrames = t;
          msg.frames = Float64Array.from(s.frames);
          msg.keyIndices = Int32Array.from(s.keyIndices);
          transfer.push(msg.frames.buffer as ArrayBuffer, msg.keyIndices.buffer as ArrayBuffer);
        }
        post(msg, transfer);
      }
      schedule(() => run(job));
    } catch (e) {
      if (current === job) current = null;
      fail(job.id, e);
    }
  }

  return (raw: unknown): void => {
    const msg = raw as { type?: unknown; id?: unknown };
    const id = typeof msg?.id === 'number' ? msg.id : -1;
    if (msg === null || typeof msg !== 'object' || (msg.type !== 'solve' && msg.type !== 'cancel')) {
      fail(id, `worker: unknown message type ${String(msg?.type)}`);
      return;
    }
    if (msg.type === 'cancel') {
      if (current?.id === id) current = null;
      return;
    }
    const req = raw as SolveRequest;
    current = null; // the newest request wins, even if it turns out to be invalid
    const bad = badRequest(req);
    if (bad) {
      fail(id, bad);
      return;
    }
    let solver: SpringSolver;
    const start = clock();
    try {
      solver = createSpringSolver(req.keys, req.frames, req.options ?? {});
    } catch (e) {
      fail(id, e);
      return;
    }
    const job: Job = { id, solver, start, lastProgress: start, lastFrames: -Infinity };
    current = job;
    schedule(() => run(job));
  };
}
