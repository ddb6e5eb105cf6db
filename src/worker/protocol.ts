/**
 * The Spring worker's messages (DESIGN.md, "Spring worker protocol"): typed, with request ids, frames as
 * Float64Arrays that are transferred, never copied twice.
 */
import type { Curve } from '../lib/interp/curve.ts';
import type { Quat } from '../lib/quat/types.ts';
import type { SpringOptions } from '../lib/spring/create.ts';
import type { SolverStatus } from '../lib/spring/solver.ts';

/** Options of a solve request: either solver's options plus `solver` (default `fast`). */
export type SolveOptions = SpringOptions;

/** Client → worker: solve Spring for these keys over `frames` frames. Supersedes every older request. */
export interface SolveRequest {
  type: 'solve';
  id: number;
  keys: Quat[];
  frames: number;
  options?: SolveOptions;
}

/** Client → worker: stop request `id` (if it is still running) without starting another. */
export interface CancelRequest {
  type: 'cancel';
  id: number;
}

export type WorkerRequest = SolveRequest | CancelRequest;

/** Worker → client, at most every ~16 ms while a request runs. */
export interface ProgressMessage {
  type: 'progress';
  id: number;
  /** Iterations done so far (all stages of the paper schedule). */
  iteration: number;
  /** The solver's own energy F on its current frames. */
  energy: number;
  /** Stage of the paper solver's schedule (0-based; always 0 for `fast`). */
  stage: number;
  /** A copy of the current frames (throttled further), with their key indices. */
  frames?: Float64Array;
  keyIndices?: Int32Array;
}

/** Worker → client: the request finished. */
export interface DoneMessage {
  type: 'done';
  id: number;
  /** Unit frames and key indices. */
  curve: Curve;
  /** Report eq. 6.23 with l = 1, c_k = 1 on the returned frames (as the CLI reports it). */
  energy: number;
  /** The solver's own energy F at the end, the quantity of `ProgressMessage.energy` (with c_k, and for `paper` its penalty). */
  objective: number;
  iterations: number;
  /** Wall time from receiving the request to finishing, in ms, yields included. */
  ms: number;
  /** Why the solver stopped. */
  status: SolverStatus;
}

/** Worker → client: the request failed; `message` says why (bad input names the offending value). */
export interface ErrorMessage {
  type: 'error';
  id: number;
  message: string;
}

export type WorkerResponse = ProgressMessage | DoneMessage | ErrorMessage;
