/**
 * The one state store behind every widget: key frames and options in, curves out. It validates
 * changes, computes closed-form curves synchronously and Spring in the background, and tells its
 * listeners (`state`, `curves`, `progress`, `cursor`, `selection`, `error` events) what changed.
 * Several elements share one store when composed (the explorer); a lone element owns its own.
 */
import { InputError } from '../lib/quat/errors.ts';
import type { Quat } from '../lib/quat/types.ts';
import { methodColor, methodLabel } from '../charts/palette.ts';
import type { ComputedCurve, Engine, FlatCurve } from './engine-types.ts';
import { defaultState, MAX_KEYS, type WidgetState } from './url-state.ts';
import { checkKeyFields, deleteKeyFields, insertKeyFields, swapKeyFields, type KeyFields } from './key-fields.ts';

/** One method's current curve, ready for drawing. */
export interface CurveEntry {
  readonly method: string;
  readonly label: string;
  readonly color: string;
  readonly curve: FlatCurve;
  /** V(q_i) of report eq. 5.1, i = 1..N−2. */
  readonly velocity: Float64Array;
  /** Report eq. 6.23 (l = 1, c_k = 1) on the curve's unit frames, for Spring's live iterates too. */
  readonly energy: number;
  readonly iterations: number;
  readonly ms: number;
  /** True while an iterative solve is still improving this curve. */
  readonly pending: boolean;
  /**
   * The computation (store generation) the curve belongs to. A Spring curve kept from an earlier one
   * while the new solve starts is drawn, marked pending, but is not a curve of the current state:
   * `curvesSnapshot` leaves it out.
   */
  readonly generation: number;
}

/** The `detail` of a widget's `change` event. */
export interface ChangeDetail {
  /** The methods `curves` holds now (each for the current keys and options). */
  readonly methods: string[];
  /** The methods shown whose curve is final for the current state. */
  readonly final: string[];
  /** The methods shown still being solved: their curve is absent or marked `pending: true`. */
  readonly pending: string[];
}

/** A curve as the `curves` property hands it out. */
export interface CurveSnapshot {
  frames: number[][];
  keyIndices: number[];
  energy: number;
  /** True for an iterate of a solve still running (it belongs to the current keys, but is not final). */
  pending: boolean;
}

/**
 * Spring's progress for the energy chart: one point per reported iteration of the newest solve. Every
 * point, the last included, is the solver's own energy F, the quantity it minimizes: eq. 6.23 (l = 1)
 * with the key weight c_k on interior key frames, plus for `paper` its penalty on frames off the sphere.
 * It equals `CurveEntry.energy` (plain eq. 6.23) only for `fast` with c_k = 1.
 */
export interface SolveTrace {
  readonly method: string;
  readonly iterations: number[];
  /** The solver's own energy F after each reported iteration (not eq. 6.23 alone; see above). */
  readonly energies: number[];
  running: boolean;
  ms: number;
}

/** Above this many frames × closed-form methods, the store computes them in tasks of about SLICE_MS each. */
export const SLICE_FRAME_METHODS = 4000;

/**
 * A task of a sliced computation samples closed-form curves for about this long (ms), then yields to the
 * page: 200 keys × 5000 frames × every method is over a second of work (LinMat alone a quarter of it).
 */
export const SLICE_MS = 12;

/**
 * The slices of `computeSoon` (a widget's first curves, on a page still loading): shorter, so that a
 * slice with the listeners' work after it stays under 12.5 ms, the most a task may take before
 * Lighthouse's 4× slower CPU counts it as blocking.
 */
export const SOON_SLICE_MS = 8;

/** Frames sampled between two looks at the clock in a sliced computation. */
const SLICE_STEP = 64;

const clock = (): number => (typeof performance !== 'undefined' ? performance.now() : Date.now());

/**
 * Runs fn in a new task soon: through a MessageChannel in a page (not clamped to 4 ms as nested
 * setTimeouts are, and the page can still render between tasks), setTimeout elsewhere.
 */
const nextTask: (fn: () => void) => void = (() => {
  if (typeof MessageChannel !== 'function' || typeof document === 'undefined') return (fn: () => void) => void setTimeout(fn, 0);
  const channel = new MessageChannel();
  const queue: (() => void)[] = [];
  channel.port1.onmessage = () => queue.shift()?.();
  return (fn: () => void) => {
    queue.push(fn);
    channel.port2.postMessage(null);
  };
})();

export type StoreEvent = 'state' | 'curves' | 'progress' | 'cursor' | 'selection' | 'error';

const raf: (cb: () => void) => unknown =
  typeof requestAnimationFrame === 'function' ? (cb) => requestAnimationFrame(cb) : (cb) => setTimeout(cb, 0);

/** What a Spring solve is besides the key values: a drag step keeps it, any other edit changes it. */
function solveShape(s: WidgetState): string {
  return JSON.stringify([s.frames, s.keys.length, s.solver, s.ck, s.distribution, s.fields ?? null]);
}

export class WidgetStore extends EventTarget {
  #state: WidgetState;
  readonly engine: Engine;
  /** Curves in the order of `state.methods`. */
  readonly curves = new Map<string, CurveEntry>();
  readonly traces = new Map<string, SolveTrace>();
  /** Messages of what was rejected or failed last, newest last; empty when all is well. */
  errors: string[] = [];
  #cursor = 0;
  #selected = 0;
  #dirty = true;
  #scheduled = false;
  #generation = 0;
  /** Iterative methods wait (see `holdSolves`); `#heldSolve` records that one was skipped meanwhile. */
  #holdSolves = false;
  #heldSolve = false;
  /** Counts curve updates (closed-form and solver progress): the benchmark reads it. */
  updates = 0;
  /** Iterative methods of the current generation that ended in an error (settled, without a curve). */
  #failed = new Set<string>();
  /** Resolvers of `whenSettled` waiting for the current state's curves to be final. */
  #settleWaiters: (() => void)[] = [];
  /** A `releaseWorker` asked for while a solve ran: done when it settles. */
  #releaseWanted = false;
  /** Closed-form methods of the current generation still waiting for their task (see `compute`). */
  #slicing = new Set<string>();
  /** Iterative solves running: method → the generation they solve for and its shape (`solveShape`). */
  #inFlight = new Map<string, { gen: number; shape: string }>();
  /** Methods whose next solve waits for the one in flight, then starts warm from its answer (see `compute`). */
  #queued = new Set<string>();

  constructor(engine: Engine, initial: WidgetState = defaultState()) {
    super();
    this.engine = engine;
    this.#state = initial;
  }

  get state(): WidgetState {
    return this.#state;
  }

  get cursor(): number {
    return this.#cursor;
  }

  /** Sets the playback frame (0..N−1), clamped. */
  setCursor(frame: number): void {
    const f = Math.max(0, Math.min(this.#state.frames - 1, Math.round(frame)));
    if (f === this.#cursor) return;
    this.#cursor = f;
    this.emit('cursor');
  }

  get selected(): number {
    return this.#selected;
  }

  select(i: number): void {
    const k = Math.max(0, Math.min(this.#state.keys.length - 1, i));
    if (k === this.#selected) return;
    this.#selected = k;
    this.emit('selection');
  }

  /**
   * Replaces part of the state after checking it: frames must hold the keys, methods must be known,
   * keys must number 2..MAX_KEYS. A rejected change throws InputError and changes nothing.
   */
  set(patch: Partial<WidgetState>): void {
    let next: WidgetState = { ...this.#state, ...patch };
    // New keys of another count without their own fields: the old times, ω and TCB belong to no key now.
    if (patch.keys && !('fields' in patch) && patch.keys.length !== this.#state.keys.length) next = { ...next, fields: undefined };
    if (next.fields && Object.keys(next.fields).length === 0) next = { ...next, fields: undefined };
    if (next.fields) checkKeyFields(next.fields, next.keys.length);
    if (next.keys.length < 2) throw new InputError(`keys: need at least two key frames, got ${next.keys.length}`);
    if (next.keys.length > MAX_KEYS) throw new InputError(`keys: ${next.keys.length} key frames is more than ${MAX_KEYS}`);
    if (next.frames < next.keys.length) throw new InputError(`frames: ${next.frames} frames cannot hold ${next.keys.length} key frames`);
    for (const m of next.methods) {
      if (!this.engine.methods.includes(m)) throw new InputError(`methods: unknown method "${m}"`);
    }
    if (next.methods.length === 0) throw new InputError('methods: choose at least one method');
    this.#state = next;
    if (this.#selected >= next.keys.length) this.#selected = next.keys.length - 1;
    if (this.#cursor >= next.frames) this.#cursor = next.frames - 1;
    this.#dirty = true;
    this.emit('state');
    this.schedule();
  }

  /** Moves key i; the keys are no longer the preset's. */
  setKey(i: number, q: Quat): void {
    const keys = this.#state.keys.slice();
    keys[i] = q;
    this.set({ keys, preset: undefined });
  }

  /** Inserts a key after key i, halfway (by the chord, renormalized) to the next one, or past the last. */
  addKeyAfter(i: number): void {
    const keys = this.#state.keys.slice();
    const a = keys[i];
    const b = keys[i + 1] ?? keys[i - 1];
    const s = i + 1 < keys.length ? 1 : -1;
    // Continue past the last key by reflecting the previous one through it; otherwise the chord midpoint.
    const raw = s > 0 ? a.map((c, j) => c + b[j]) : a.map((c, j) => 2 * c - b[j]);
    const n = Math.hypot(...raw);
    const q = (n > 1e-9 ? raw.map((c) => c / n) : [a[0], a[1], a[2], a[3]]) as unknown as Quat;
    keys.splice(i + 1, 0, q);
    const frames = Math.max(this.#state.frames, keys.length);
    const fields = this.#state.fields && insertKeyFields(this.#state.fields, i + 1, keys.length - 1);
    this.set({ keys, preset: undefined, frames, fields });
    this.select(i + 1);
  }

  deleteKey(i: number): void {
    if (this.#state.keys.length <= 2) throw new InputError('keys: an interpolation needs at least two key frames');
    const keys = this.#state.keys.slice();
    keys.splice(i, 1);
    this.set({ keys, preset: undefined, fields: this.#state.fields && deleteKeyFields(this.#state.fields, i) });
    this.select(Math.min(i, keys.length - 1));
  }

  /** Swaps key i with its neighbour (delta = −1 earlier, +1 later). */
  moveKey(i: number, delta: -1 | 1): void {
    const j = i + delta;
    const keys = this.#state.keys.slice();
    if (j < 0 || j >= keys.length) return;
    [keys[i], keys[j]] = [keys[j], keys[i]];
    this.set({ keys, preset: undefined, fields: this.#state.fields && swapKeyFields(this.#state.fields, i, j) });
    this.select(j);
  }

  /** Replaces the per-key fields (times, ω, TCB; key-fields.ts); InputError naming key and field when one is bad. */
  setFields(fields: KeyFields | undefined): void {
    this.set({ fields, preset: undefined });
  }

  /**
   * Runs an edit from a control: a good one clears the shown errors, a rejected one (it threw) is shown
   * and changes nothing. Returns whether it was accepted, so the control can return to the state.
   */
  tryEdit(fn: () => void): boolean {
    try {
      fn();
      this.clearErrors();
      return true;
    } catch (e) {
      this.reportError(e instanceof Error ? e.message : String(e));
      return false;
    }
  }

  /** Records an error to show (e.g. a rejected attribute) without changing the state. */
  reportError(message: string): void {
    this.errors = [...this.errors.slice(-4), message];
    this.emit('error');
  }

  clearErrors(): void {
    if (this.errors.length === 0) return;
    this.errors = [];
    this.emit('error');
  }

  /**
   * Holds back the iterative methods (Spring) while `hold` is true: the closed-form curves are computed
   * as always, Spring only once released. A widget holds its solves until it first comes near the
   * viewport, so a chapter page with a dozen Spring widgets solves the one being read, not all twelve
   * at once when it loads. Releasing starts what was held.
   */
  holdSolves(hold: boolean): void {
    if (this.#holdSolves === hold) return;
    this.#holdSolves = hold;
    if (!hold && this.#heldSolve) {
      this.#heldSolve = false;
      // The closed-form curves of this state are computed (or being computed in slices): start only the
      // held solves, in a task of their own (creating the worker and posting 5,000 frames was part of an
      // animation frame, and recomputing every curve restarted a heavy state's slices). A reader's
      // flush starts them at once.
      this.#startHeld = true;
      nextTask(() => this.flushScheduled());
    }
  }

  /**
   * Computes now if anything changed since the last computation (readers call this before reading). A
   * computation that `computeSoon` spread over tasks is finished here: a reader gets every closed-form curve.
   */
  flush(): void {
    this.#sliceNext = false;
    if (!this.#dirty) this.#finishSlices?.();
    this.flushScheduled();
  }

  /** What a scheduled flush does: computes what changed, in slices if `computeSoon` asked for them. */
  private flushScheduled(): void {
    if (this.#dirty) this.compute();
    else if (this.#startHeld) this.startHeld();
  }

  /** The next computation is sliced whatever its size (set by `computeSoon`, cleared by a reader's flush). */
  #sliceNext = false;
  /** Runs what is left of a `computeSoon` computation in this task (undefined when none is in progress). */
  #finishSlices: (() => void) | undefined;

  /**
   * True while the closed-form curves of the current state are not all computed yet: a change not yet
   * flushed, or a computation in slices in progress.
   */
  get computing(): boolean {
    return this.#dirty || this.#slicing.size > 0;
  }

  /**
   * Computes the curves of the state in later tasks instead of now: the closed-form methods in slices of
   * about SOON_SLICE_MS, as a heavy state's (a widget's first curves were one task of 30–50 ms, cold code
   * sampling every frame of every method). Returns true when the curves come later (one `curves` event
   * when the last closed-form curve is in; `computing` is false from then on), false when there was
   * nothing to compute or the state is heavy (then computed now, as `flush`: a heavy state is sliced
   * anyway, and its first task shows the curves already there as they come).
   */
  computeSoon(): boolean {
    if (!this.#dirty) return false;
    if (this.heavy(this.#state)) {
      this.flush();
      return false;
    }
    this.#sliceNext = true;
    nextTask(() => {
      if (this.#sliceNext) this.flushScheduled();
    });
    return true;
  }

  /** Held solves released (see `holdSolves`) and not yet started. */
  #startHeld = false;

  /** Starts the iterative methods held back for the current state (its closed-form curves stay as they are). */
  private startHeld(): void {
    this.#startHeld = false;
    if (this.#holdSolves) {
      this.#heldSolve = true;
      return;
    }
    for (const m of this.#state.methods) if (this.engine.iterative.includes(m) && !this.#inFlight.has(m)) this.startSolve(m, this.#generation);
  }

  private schedule(): void {
    if (this.#scheduled) return;
    this.#scheduled = true;
    raf(() => {
      this.#scheduled = false;
      this.flushScheduled();
    });
  }

  /** A state whose closed-form curves are always computed in slices (frames × closed-form methods over SLICE_FRAME_METHODS). */
  private heavy(s: WidgetState): boolean {
    return s.frames * s.methods.filter((m) => !this.engine.iterative.includes(m)).length > SLICE_FRAME_METHODS;
  }

  private compute(): void {
    this.#dirty = false;
    this.#startHeld = false;
    const gen = ++this.#generation;
    const s = this.#state;
    const opts = { distribution: s.distribution, ck: s.ck, solver: s.solver, fields: s.fields, alpha: s.alpha };
    const closed = s.methods.filter((m) => !this.engine.iterative.includes(m));
    // A heavy state (many frames, many methods) is computed in later tasks of about SLICE_MS each, so no
    // task holds the page: 200 keys × 5000 frames × 11 methods took seconds in one.
    const sliced = this.#sliceNext || this.heavy(s);
    const forced = this.#sliceNext;
    this.#sliceNext = false;
    this.#finishSlices = undefined;
    this.#slicing = new Set(sliced ? closed : []);
    const fresh = new Map<string, CurveEntry>();
    const failures: string[] = [];
    for (const m of s.methods) {
      const old = this.curves.get(m);
      // The last curve stays on screen, marked pending, while its successor is computed, if it has the
      // frames and keys to draw with these keys; it is not a curve of this state (see `generation`).
      const keep = old && old.curve.frames.length === 4 * s.frames && old.curve.keyIndices.length === s.keys.length;
      if (this.engine.iterative.includes(m)) {
        if (keep) fresh.set(m, { ...old, pending: true });
        if (this.#holdSolves) this.#heldSolve = true;
        else {
          // Keys moved, nothing else (a drag step: same frame and key counts and options): the running solve finishes
          // and the newest state is solved next, warm from its answer, so Spring is never more than one
          // curve behind the pointer. Superseding it instead restarts Spring at every step, and a solve
          // longer than a step would never finish while the key moves. Any other change starts at once.
          const running = this.#inFlight.get(m);
          if (running && running.shape === solveShape(s)) this.#queued.add(m);
          else {
            this.#queued.delete(m);
            this.startSolve(m, gen);
          }
        }
        continue;
      }
      if (sliced) {
        if (keep) fresh.set(m, { ...old, pending: true });
        continue;
      }
      try {
        fresh.set(m, this.entry(m, this.engine.compute(m, s.keys, s.frames, opts), false, gen));
      } catch (e) {
        failures.push(`${methodLabel(m)}: ${e instanceof Error ? e.message : String(e)}`);
      }
    }
    for (const m of [...this.traces.keys()]) if (!s.methods.includes(m)) this.traces.delete(m);
    this.curves.clear();
    this.#failed.clear();
    for (const [k, v] of fresh) this.curves.set(k, v);
    if (failures.length > 0) this.reportError(failures.join('; '));
    // `computeSoon`'s slices tell the listeners once, when the last closed-form curve is in: the widget
    // is not shown before (base.ts), and each `curves` event asks every view of it for a draw.
    if (!forced || closed.length === 0) {
      this.updates++;
      this.emit('curves');
    }
    if (sliced) this.computeSliced(closed, gen, opts, forced);
  }

  /**
   * Computes the closed-form methods of generation `gen` in tasks of about SLICE_MS (a method's curve may
   * span several tasks: it is sampled SLICE_STEP frames at a time), telling the listeners after each task
   * that finished one (`finishable`, for `computeSoon`: after the last only).
   */
  private computeSliced(queue: string[], gen: number, opts: { distribution: WidgetState['distribution']; ck: number; solver: WidgetState['solver'] }, finishable = false): void {
    const s = this.#state;
    let steps: { step(count: number): ComputedCurve | null } | undefined;
    let finished = false;
    const next = (budget = finishable ? SOON_SLICE_MS : SLICE_MS): void => {
      if (gen !== this.#generation) return;
      const t0 = clock();
      while (queue.length > 0 && clock() - t0 < budget) {
        const m = queue[0]!;
        try {
          steps ??= this.engine.computeSteps(m, s.keys, s.frames, opts);
          const r = steps.step(SLICE_STEP);
          if (r === null) continue;
          this.curves.set(m, this.entry(m, r, false, gen));
        } catch (e) {
          this.curves.delete(m);
          this.#failed.add(m);
          this.reportError(`${methodLabel(m)}: ${e instanceof Error ? e.message : String(e)}`);
        }
        steps = undefined;
        queue.shift();
        this.#slicing.delete(m);
        finished = true;
      }
      // Each task that finished a curve tells the listeners, so the views draw the curves as they come
      // (one or two per picture) rather than all of them in one long task at the end.
      if (finished && (!finishable || queue.length === 0)) {
        finished = false;
        this.sortCurves();
        this.updates++;
        this.emit('curves');
      }
      if (queue.length > 0) nextTask(() => next());
      else if (this.#finishSlices === finish) this.#finishSlices = undefined;
    };
    // `computeSoon`'s slices: a reader's flush computes the rest at once (see `flush`).
    const finish = (): void => next(Infinity);
    if (finishable) this.#finishSlices = finish;
    nextTask(() => next());
  }

  /** True when `m` has its final curve for the current state, or failed for it (nothing more will come). */
  private settled(m: string): boolean {
    if (this.#failed.has(m)) return true;
    const c = this.curves.get(m);
    if (c) return c.generation === this.#generation && !c.pending && !this.#slicing.has(m);
    // A closed-form method without a curve failed (its error is shown), unless it is still to be computed.
    return !this.engine.iterative.includes(m) && !this.#slicing.has(m);
  }

  /** The `change` event's detail for the curves now. */
  changeDetail(): ChangeDetail {
    const methods: string[] = [];
    for (const [m, c] of this.curves) if (c.generation === this.#generation) methods.push(m);
    const shown = this.#state.methods;
    return { methods, final: shown.filter((m) => this.curves.has(m) && this.settled(m) && !this.#failed.has(m)), pending: shown.filter((m) => !this.settled(m)) };
  }

  /**
   * Resolves once every method shown has its final curve for the state as it is then (at once when it
   * has); a state change meanwhile makes it wait for the new curves. Held solves are not released here.
   */
  whenSettled(): Promise<void> {
    this.flush();
    if (!this.#dirty && this.#state.methods.every((m) => this.settled(m))) return Promise.resolve();
    return new Promise((resolve) => this.#settleWaiters.push(resolve));
  }

  /**
   * Frees the Spring worker (a widget far out of view holds no thread): now if no solve runs, else when
   * it settles. The curves stay; the next solve starts a new worker.
   */
  releaseWorker(): void {
    const running = [...this.traces.values()].some((t) => t.running);
    if (running) {
      this.#releaseWanted = true;
      return;
    }
    this.#releaseWanted = false;
    this.engine.release?.();
  }

  private entry(method: string, r: ComputedCurve, pending: boolean, generation: number): CurveEntry {
    return {
      method,
      label: methodLabel(method),
      color: methodColor(method),
      curve: r.curve,
      velocity: this.engine.velocity(r.curve.frames),
      energy: r.energy,
      iterations: r.iterations,
      ms: r.ms,
      pending,
      generation,
    };
  }

  private startSolve(method: string, gen: number): void {
    const s = this.#state;
    const trace: SolveTrace = { method, iterations: [], energies: [], running: true, ms: 0 };
    this.traces.set(method, trace);
    const started = typeof performance !== 'undefined' ? performance.now() : Date.now();
    let keyIndices: Int32Array | undefined;
    const prev = this.curves.get(method);
    // Warm-start from the previous solution only where it has the key indices a cold start would use,
    // so repeated edits never drift the keys away from the chosen distribution.
    let warm: FlatCurve | undefined;
    // With times or ω the key frames and constraints move with the fields: a cold start then.
    if (!s.fields && prev && prev.curve.frames.length === 4 * s.frames && prev.curve.keyIndices.length === s.keys.length) {
      const ki = this.engine.keyIndices(s.keys, s.frames, s.distribution);
      if (ki.every((v, i) => v === prev.curve.keyIndices[i])) warm = prev.curve;
    }
    const opts = { distribution: s.distribution, ck: s.ck, solver: s.solver, warm, fields: s.fields };
    this.#inFlight.set(method, { gen, shape: solveShape(s) });
    this.emit('progress');
    this.engine
      .solve(method, s.keys, s.frames, opts, (p) => {
        if (gen !== this.#generation) return;
        trace.iterations.push(p.iteration);
        trace.energies.push(p.energy);
        trace.ms = (typeof performance !== 'undefined' ? performance.now() : Date.now()) - started;
        if (p.frames && p.frames.length === 4 * s.frames) {
          keyIndices = p.keyIndices ?? keyIndices ?? this.engine.keyIndices(s.keys, s.frames, s.distribution);
          // p.energy is the solver's F; the entry's energy is eq. 6.23, as for a finished curve.
          const energy = this.engine.energy(p.frames);
          this.curves.set(method, this.entry(method, { curve: { frames: p.frames, keyIndices }, energy, iterations: p.iteration, ms: trace.ms }, true, gen));
          this.updates++;
          this.emit('curves');
        }
        this.emit('progress');
      })
      .then(
        (r) => {
          if (this.#inFlight.get(method)?.gen === gen) this.#inFlight.delete(method);
          if (r === null) return;
          if (gen !== this.#generation) {
            // An earlier state's answer while a newer one waits (see `compute`): drawn, marked pending
            // and left out of `curvesSnapshot`, and the start of the next solve.
            trace.running = false;
            this.curves.set(method, this.entry(method, r, true, gen));
            this.sortCurves();
            this.updates++;
            this.emit('curves');
            this.startQueued(method);
            return;
          }
          trace.running = false;
          trace.ms = r.ms;
          // The last point is the solver's final F, so the line ends where it was heading; r.energy
          // (eq. 6.23) differs from F when c_k ≠ 1 or for `paper`, and would make it jump.
          const last = trace.iterations.length - 1;
          if (r.objective !== undefined && Number.isFinite(r.objective)) {
            if (last >= 0 && trace.iterations[last] === r.iterations) trace.energies[last] = r.objective;
            else {
              trace.iterations.push(r.iterations);
              trace.energies.push(r.objective);
            }
          }
          this.curves.set(method, this.entry(method, r, false, gen));
          this.sortCurves();
          this.updates++;
          if (this.#releaseWanted) this.releaseWorker();
          this.emit('curves');
          this.emit('progress');
        },
        (e: unknown) => {
          if (this.#inFlight.get(method)?.gen === gen) this.#inFlight.delete(method);
          if (gen !== this.#generation) {
            trace.running = false;
            this.startQueued(method);
            return;
          }
          trace.running = false;
          this.curves.delete(method);
          this.#failed.add(method);
          if (this.#releaseWanted) this.releaseWorker();
          this.reportError(`${methodLabel(method)}: ${e instanceof Error ? e.message : String(e)}`);
          this.emit('curves');
          this.emit('progress');
        },
      );
  }

  /** Starts the solve that waited for the one in flight (see `compute`), for the state as it is now. */
  private startQueued(method: string): void {
    if (!this.#queued.delete(method) || !this.#state.methods.includes(method)) return;
    if (this.#holdSolves) this.#heldSolve = true;
    else this.startSolve(method, this.#generation);
  }

  /** Keeps the curve map in the order of `state.methods` after an asynchronous insert. */
  private sortCurves(): void {
    const order = this.#state.methods;
    const sorted = [...this.curves.entries()].sort((a, b) => order.indexOf(a[0]) - order.indexOf(b[0]));
    this.curves.clear();
    for (const [k, v] of sorted) this.curves.set(k, v);
  }

  /**
   * The `curves` property of every widget: method → plain arrays (a copy; safe to keep or serialize),
   * only curves of the current state: a Spring curve of earlier keys still on screen is left out.
   */
  curvesSnapshot(): Record<string, CurveSnapshot> {
    this.flush();
    const out: Record<string, CurveSnapshot> = {};
    for (const [m, c] of this.curves) {
      if (c.generation !== this.#generation) continue;
      const f = c.curve.frames;
      const frames: number[][] = [];
      for (let i = 0; i < f.length; i += 4) frames.push([f[i], f[i + 1], f[i + 2], f[i + 3]]);
      out[m] = { frames, keyIndices: Array.from(c.curve.keyIndices), energy: c.energy, pending: c.pending };
    }
    return out;
  }

  on(type: StoreEvent, fn: () => void): () => void {
    this.addEventListener(type, fn);
    return () => this.removeEventListener(type, fn);
  }

  private emit(type: StoreEvent): void {
    this.dispatchEvent(new Event(type));
    if (type === 'curves' && this.#settleWaiters.length > 0 && !this.#dirty && this.#state.methods.every((m) => this.settled(m))) {
      const waiting = this.#settleWaiters;
      this.#settleWaiters = [];
      for (const resolve of waiting) resolve();
    }
  }

  dispose(): void {
    this.#generation++;
    this.engine.dispose();
    // Nothing more will come: whoever waits for these curves gets them as they are.
    const waiting = this.#settleWaiters;
    this.#settleWaiters = [];
    for (const resolve of waiting) resolve();
  }
}
