/**
 * The `fast` Spring solver: damped Newton on unit quaternions with the exact block-banded Hessian, which
 * reaches the minimum of the report's discrete energy (eqs. 6.23–6.26, 6.40–6.43) in a handful of steps.
 *
 * Why Newton: F's Hessian is badly conditioned (its eigenvalues span about 1e7–1e8 at 550 frames: the
 * smooth, long-wavelength bends of the curve cost almost nothing), so gradient descent — the report's
 * algorithm — and even L-BFGS need thousands of iterations. But every term of F touches only three
 * consecutive frames, so in the tangent coordinates of `tangent.ts` the Hessian is banded (half-bandwidth
 * 8) and a Newton step costs one O(N) banded Cholesky. Levenberg–Marquardt damping H + μI handles
 * Hessians that are not positive definite (far from the minimum, or at a saddle), and every step is
 * accepted only if F does not rise, so the energy never increases and no NaN is ever kept. Close to the
 * minimum, where a full Newton step was predicted well, the next steps reuse its Hessian factor with the
 * new gradient (chord steps: a gradient and two triangular solves), which also tells when F is within the
 * tolerance of the minimum without assembling the Hessian again. A solve that converged keeps its last
 * factor with its frames (weakly, by the frames array), and a warm re-solve from those frames — a key
 * dragged a little — starts with chord steps on it: no assembly and no factorization unless those steps
 * stall, in which case Newton takes over as from any warm guess.
 * Unit norm holds by construction (each step ends in a normalization) and key frames are never written.
 */
import { InputError } from '../quat/errors.ts';
import type { Quat } from '../quat/types.ts';
import type { Curve } from '../interp/curve.ts';
import { bandCholesky, bandCholeskySolve, createBandMatrix, type BandMatrix } from './banded.ts';
import { springEnergy, springGradient } from './energy.ts';
import { createSpringProblem } from './problem.ts';
import { enforceConstraints, springConstraints } from './constraints.ts';
import {
  breakSymmetry,
  initialCurve,
  maxAbs,
  MAX_FAST_ITERATIONS,
  MAX_FAST_WORK,
  springKeys,
  positiveInteger,
  positiveNumber,
  type SolverState,
  type SpringSolver,
  type SpringSolverOptions,
} from './solver.ts';
import { retract, TANGENT_BANDWIDTH, tangentGradient, tangentNewtonSystem } from './tangent.ts';

/** Options of the fast solver. */
export interface FastOptions extends SpringSolverOptions {
  /**
   * Warm start: a previous solution with the same frame count and key count (e.g. before one key was
   * dragged). Its frames are the initial guess, its key indices are kept, and the new keys are written
   * at them; the initial-guess options are then ignored. When `frames` is the very array a converged fast
   * solve ended with (`spring(...).curve.frames`, or a finished solver's `state.frames`), or a copy of the
   * most recent such array (to 1e-12, as the worker's replies come back), and the problem has the same
   * shape and energy options, the re-solve also reuses that solve's Hessian factor (chord steps; typically
   * three steps and no Hessian assembly at all). The minimum reached is the same either way.
   */
  readonly warm?: Curve;
}

/**
 * The Hessian factor a fast solve ended with, kept for a warm re-solve from its frames: `frames` of a
 * finished solver (the array `spring()` returns, or `state.frames`) → the Cholesky factor of the tangent
 * Hessian last assembled on the way there, with what it was a factor of. Weak: it lives as long as the frames.
 */
interface KeptFactor {
  readonly factor: BandMatrix;
  readonly isKey: Uint8Array;
  readonly l: 'one' | 'average';
  readonly ck: number;
  readonly cw: number;
}
const keptFactors = new WeakMap<Float64Array, KeptFactor>();
/**
 * The most recent kept factor and its frames, held strongly (one entry: at most one factor, ~27 numbers a
 * frame): a warm start whose frames are a copy of those — the Spring worker's reply comes back as a
 * structured clone, normalized — finds it too.
 */
let lastKept: { readonly frames: Float64Array; readonly kept: KeptFactor } | null = null;
/** Largest component difference at which a copy of kept frames still counts as those frames. */
const SAME_FRAMES = 1e-12;

/** The factor kept for these warm frames: by the array itself, or by a copy of the last kept frames. */
function keptFor(frames: Float64Array): KeptFactor | undefined {
  const k = keptFactors.get(frames);
  if (k || !lastKept || lastKept.frames.length !== frames.length) return k;
  const f = lastKept.frames;
  for (let i = 0; i < f.length; i++) if (!(Math.abs(f[i] - frames[i]) <= SAME_FRAMES)) return undefined;
  return lastKept.kept;
}

/** Largest tangent step per frame and Newton iteration (|δ| = 0.5 is a rotation of the frame by ~27°). */
const MAX_STEP = 0.5;
/** Damping tries per iteration before the solver gives up on a step ("stalled"). */
const MAX_TRIES = 40;

/**
 * The warm start's initial guess: the previous frames, re-projected to unit length, with every moved key
 * written at its index and its move r = Q_new·Q_old⁻¹ carried into the two neighbouring key intervals as
 * r^w, w falling linearly from 1 at the key to 0 at the neighbouring keys, so the guess bends smoothly
 * into the new key instead of kinking at it (Newton then needs one or two steps). Returns null when a
 * key changed hemisphere (Q_new·Q_old < 0): the old frames are on the wrong side, so start cold.
 */
function warmFrames(warm: Curve, keys: readonly Quat[], n: number): Float64Array | null {
  if (warm.frames.length !== 4 * n) {
    throw new InputError(`Spring warm start has ${warm.frames.length >> 2} frames, expected ${n}`);
  }
  const ki = warm.keyIndices;
  if (ki.length !== keys.length) {
    throw new InputError(`Spring warm start has ${ki.length} keys, expected ${keys.length}`);
  }
  const f = Float64Array.from(warm.frames);
  for (let o = 0; o < 4 * n; o += 4) {
    const w = f[o], x = f[o + 1], y = f[o + 2], z = f[o + 3];
    const r = Math.sqrt(w * w + x * x + y * y + z * z);
    if (!(r > 0) || !Number.isFinite(r)) throw new InputError(`Spring warm start frame ${o >> 2} is zero or not finite`);
    if (r !== 1) { f[o] = w / r; f[o + 1] = x / r; f[o + 2] = y / r; f[o + 3] = z / r; }
  }
  for (let k = 0; k < keys.length; k++) {
    const o = 4 * ki[k];
    const ow = f[o], ox = f[o + 1], oy = f[o + 2], oz = f[o + 3];
    const [qw, qx, qy, qz] = keys[k];
    if (ow * qw + ox * qx + oy * qy + oz * qz < 0) return null;
    if (ow === qw && ox === qx && oy === qy && oz === qz) continue;
    // The move r = Q_new·Q_old⁻¹ = [cos φ, sin φ·u] (φ ≤ π/2: same hemisphere), and r^w = [cos wφ, sin wφ·u]
    // (report def. 16: r^w = exp(w log r), with log and exp of defs. 14 and 15).
    let mw = qw * ow + qx * ox + qy * oy + qz * oz;
    let mx = -qw * ox + qx * ow - qy * oz + qz * oy;
    let my = -qw * oy + qy * ow - qz * ox + qx * oz;
    let mz = -qw * oz + qz * ow - qx * oy + qy * ox;
    const mr = Math.sqrt(mw * mw + mx * mx + my * my + mz * mz);
    mw /= mr; mx /= mr; my /= mr; mz /= mr;
    const sv = Math.sqrt(mx * mx + my * my + mz * mz);
    if (!(sv > 0)) continue;
    const phi = Math.atan2(sv, mw);
    const ux = mx / sv, uy = my / sv, uz = mz / sv;
    for (let side = 0; side < 2; side++) {
      const a = side === 0 ? (k > 0 ? ki[k - 1] : ki[k]) : ki[k];
      const b = side === 0 ? ki[k] : k + 1 < keys.length ? ki[k + 1] : ki[k];
      for (let j = a + 1; j < b; j++) {
        const wgt = side === 1 ? (b - j) / (b - a) : (j - a) / (b - a);
        const c = Math.cos(wgt * phi), sn = Math.sin(wgt * phi);
        const rx = sn * ux, ry = sn * uy, rz = sn * uz;
        const p = 4 * j;
        const pw = f[p], px = f[p + 1], py = f[p + 2], pz = f[p + 3];
        // r^w · q_j, normalized.
        const nw = c * pw - rx * px - ry * py - rz * pz;
        const nx = c * px + rx * pw + ry * pz - rz * py;
        const ny = c * py - rx * pz + ry * pw + rz * px;
        const nz = c * pz + rx * py - ry * px + rz * pw;
        const nr = Math.sqrt(nw * nw + nx * nx + ny * ny + nz * nz);
        f[p] = nw / nr; f[p + 1] = nx / nr; f[p + 2] = ny / nr; f[p + 3] = nz / nr;
      }
    }
  }
  keys.forEach((q, k) => f.set(q, 4 * ki[k]));
  return f;
}

/**
 * Creates the fast solver for the keys over n frames (key frames included). Each `step()` iteration is
 * one accepted step: a Newton step, or a chord step reusing the last Newton step's Hessian factor.
 * Throws InputError for bad keys or options.
 */
export function createFastSolver(keys: readonly Quat[], n: number, opts: FastOptions = {}): SpringSolver {
  const maxIterations = positiveInteger('maxIterations', opts.maxIterations, 100);
  if (maxIterations > MAX_FAST_ITERATIONS) {
    throw new InputError(`Spring option maxIterations is ${maxIterations}, more than the fast solver's cap of ${MAX_FAST_ITERATIONS}`);
  }
  const tolerance = positiveNumber('tolerance', opts.tolerance, 1e-10);
  let frames: Float64Array;
  let keyIndices: Int32Array;
  const q = springKeys(keys, n, opts);
  const warm = opts.warm ? warmFrames(opts.warm, q, n) : null;
  if (opts.warm && warm) {
    frames = warm;
    keyIndices = Int32Array.from(opts.warm.keyIndices);
  } else {
    const init = initialCurve(keys, n, opts);
    frames = init.curve.frames;
    keyIndices = init.curve.keyIndices;
  }
  // The penalty c_g vanishes on the sphere, where this solver stays.
  // Angular velocity at keys (issue 15): frames pinned or following another, exactly, from the start on.
  const constraints = springConstraints(q, keyIndices, n, opts.omega, opts.frameTime ?? 1);
  const problem = createSpringProblem(n, keyIndices, { l: opts.l, ck: opts.ck, cw: opts.cw }, constraints);
  breakSymmetry(frames, keyIndices, opts.breakSymmetry ?? 0, opts.seed ?? 1);
  if (constraints) enforceConstraints(constraints, frames);
  const bandwidth = constraints ? constraints.bandwidth : TANGENT_BANDWIDTH;

  const m = 3 * n;
  /** A copy of the assembled Hessian for damping tries after the first; allocated when one is needed. */
  let hess: BandMatrix | null = null;
  /** The Cholesky factor in use (shared, read-only, while it is a kept one: see `ownWork`). */
  let work: BandMatrix | null = null;
  /** True once `work` is this solver's own, which Newton iterations overwrite. */
  let ownWork = false;
  const grad = new Float64Array(m);
  const delta = new Float64Array(m);
  /** Euclidean gradient of F at the current frames, valid while `gradReady`; `candAmbient` the candidate's. */
  let ambient = new Float64Array(4 * n);
  let candAmbient = new Float64Array(4 * n);
  let gradReady = false;
  let cand: Float64Array = new Float64Array(4 * n);
  let mu = 0;
  /** True while `work` holds a positive definite Cholesky factor (of H + μI at some earlier iterate). */
  let haveFactor = false;
  /**
   * True while `work` holds the Cholesky factor of an undamped Hessian whose quadratic model just
   * predicted an accepted full step to 10%: the next iterations try that factor again (see `chord`).
   */
  let factorFresh = false;
  /** The predicted decrease of the last chord step, to see that chord steps still shrink fast. */
  let lastChordPred = Infinity;
  /** The ratio pred/lastChordPred of the chord step before the last (Infinity when there was none). */
  let lastChordRate = Infinity;
  /** Work so far in frames: n per Hessian assembly, per Cholesky factorization and per chord step; at most MAX_FAST_WORK. */
  let work_ = 0;
  /** Books n frames of work; false (and status `max-iterations`) when that would pass MAX_FAST_WORK. */
  function spend(): boolean {
    if (work_ + n > MAX_FAST_WORK) {
      state.status = 'max-iterations';
      return false;
    }
    work_ += n;
    return true;
  }

  const kept = opts.warm ? keptFor(opts.warm.frames) : undefined;
  const useKept = kept !== undefined && kept.factor.b === bandwidth && kept.factor.n === m && kept.l === (opts.l ?? 'one') && kept.ck === problem.ck && kept.cw === problem.cw && sameBytes(kept.isKey, problem.isKey);
  const state: SolverState = {
    frames,
    keyIndices,
    iteration: 0,
    // With a kept factor the first iteration is a chord step, which needs this gradient.
    energy: useKept ? springGradient(problem, frames, ambient) : springEnergy(problem, frames),
    gradientNorm: Infinity,
    stage: 0,
    stages: 1,
    done: false,
    status: 'running',
  };
  if (!Number.isFinite(state.energy)) throw new InputError('Spring: the initial guess has a non-finite energy');
  if (useKept) {
    // Warm re-solve from the frames of a finished solve: start with chord steps on its last factor.
    work = kept.factor;
    haveFactor = true;
    factorFresh = true;
    gradReady = true;
  }

  /** Evaluates F and its gradient at `cand` into `candAmbient`; on acceptance they become the current ones. */
  function evaluateCandidate(): number {
    return springGradient(problem, cand, candAmbient);
  }
  /** Makes `cand` (evaluated by {@link evaluateCandidate}, energy Ec) the current frames. */
  function accept(Ec: number): void {
    const old = state.frames;
    state.frames = cand;
    cand = old;
    const g = ambient;
    ambient = candAmbient;
    candAmbient = g;
    gradReady = true;
    state.energy = Ec;
  }

  /** The step δ = −(factored H)⁻¹ grad into `delta`; returns gᵀδ, ‖δ‖² and the largest per-frame |δ_j|. */
  function solveStep(): { gd: number; dd: number; big: number } {
    bandCholeskySolve(work!, grad, delta);
    let gd = 0, dd = 0, big = 0;
    for (let j = 0; j < n; j++) {
      const a = -delta[3 * j], b = -delta[3 * j + 1], c = -delta[3 * j + 2];
      delta[3 * j] = a; delta[3 * j + 1] = b; delta[3 * j + 2] = c;
      gd += grad[3 * j] * a + grad[3 * j + 1] * b + grad[3 * j + 2] * c;
      const s = a * a + b * b + c * c;
      dd += s;
      if (s > big) big = s;
    }
    return { gd, dd, big: Math.sqrt(big) };
  }

  /**
   * A chord (simplified Newton) iteration: the gradient at the current frames with the Hessian factor of
   * the previous iteration, whose frames differ from these by one small, well-predicted Newton step. It
   * costs a gradient and two triangular solves instead of a Hessian assembly and factorization. The
   * factor is positive definite, so δ is a descent direction, and its decrement ½gᵀH⁻¹g estimates how far
   * F is above the minimum. Returns 'done' (status set) when that is below tolerance·F or the work cap is
   * reached, 'step' when it took an accepted step (after which a Newton iteration follows if chord steps
   * shrink too slowly to be worth going on), or 'newton' when a full Newton iteration must follow instead
   * (the step was too long or did not descend).
   */
  function chord(): 'done' | 'step' | 'newton' {
    factorFresh = false;
    if (!spend()) return 'done';
    const E = state.energy;
    if (!gradReady) springGradient(problem, state.frames, ambient);
    tangentGradient(problem, state.frames, ambient, grad);
    state.gradientNorm = maxAbs(grad);
    if (!Number.isFinite(state.gradientNorm)) return 'newton';
    const { gd, big } = solveStep();
    const pred = -0.5 * gd;
    if (!Number.isFinite(pred)) return 'newton';
    if (!(pred > tolerance * E)) {
      state.status = 'converged';
      return 'done';
    }
    if (big > MAX_STEP) return 'newton';
    // Linear convergence at a rate below 1e-2 per step, or back to Newton after this step: the step is
    // paid for and still descends, and the Newton iteration then starts closer to the minimum.
    const slow = pred > 1e-2 * lastChordPred;
    retract(problem, state.frames, delta, 1, cand);
    const Ec = evaluateCandidate();
    if (!(Number.isFinite(Ec) && Ec <= E)) return 'newton';
    const rho = (E - Ec) / pred;
    accept(Ec);
    if (!slow && Math.abs(rho - 1) < 0.1) {
      // Chord steps converge linearly: with each decrease θ times the one before, what remains after this
      // step is about θ·pred/(1 − θ). Once two successive rates agree that this is below a tenth of the
      // tolerance, F is within tolerance·F of the minimum without another gradient and solve to see it.
      const theta = Math.max(pred / lastChordPred, lastChordRate);
      if (theta < 1 && (theta * pred) / (1 - theta) <= 0.1 * tolerance * Ec) state.status = 'converged';
      lastChordRate = lastChordPred === Infinity ? Infinity : pred / lastChordPred;
      factorFresh = true;
      lastChordPred = pred;
    }
    return 'step';
  }

  /** One iteration; returns true if it took a step, and sets `status` when the solver is done. */
  function iterate(): boolean {
    if (factorFresh) {
      const c = chord();
      if (c === 'done') return false;
      if (c === 'step') return true;
    }
    return newton();
  }

  /** One Newton iteration; returns true if it took a step, and sets `status` when the solver is done. */
  function newton(): boolean {
    if (!spend()) return false;
    if (!ownWork) {
      work = createBandMatrix(m, bandwidth);
      ownWork = true;
    }
    // Assembled straight into `work`, which the first factorization overwrites; only when a damping try
    // follows is the Hessian assembled again into `hess`, a copy for the further tries.
    const E = tangentNewtonSystem(problem, state.frames, grad, work!, ambient);
    haveFactor = false;
    gradReady = true;
    state.gradientNorm = maxAbs(grad);
    if (!Number.isFinite(E) || !Number.isFinite(state.gradientNorm)) {
      throw new Error('Spring fast solver: the energy or its gradient became non-finite (this is a bug: frames are unit)');
    }
    let scale = 0;
    for (let r = 0; r < m; r++) scale = Math.max(scale, Math.abs(work!.data[r * (bandwidth + 1)]));
    const muMin = 1e-12 * (scale || 1);
    let pristine = true;
    let saved = false;
    for (let tries = 0; tries < MAX_TRIES; tries++) {
      if (!spend()) return false;
      if (!pristine) {
        if (!saved) {
          if (!spend()) return false;
          hess ??= createBandMatrix(m, bandwidth);
          tangentNewtonSystem(problem, state.frames, grad, hess, ambient);
          saved = true;
        }
        work!.data.set(hess!.data);
      }
      pristine = false;
      if (!bandCholesky(work!, mu)) {
        haveFactor = false;
        mu = Math.max(10 * mu, muMin);
        continue;
      }
      haveFactor = true;
      const { gd, dd, big } = solveStep();
      const t = big > MAX_STEP ? MAX_STEP / big : 1;
      // Model decrease for the step tδ: −t gᵀδ − ½t² δᵀHδ, where δᵀHδ = −gᵀδ − μ‖δ‖².
      const pred = -t * gd - 0.5 * t * t * (-gd - mu * dd);
      if (!(pred > tolerance * E) || !Number.isFinite(pred)) {
        // Newton decrement below the tolerance: F is within ~tolerance·F of a stationary point. If the
        // Hessian needed damping there, it is not a minimum (e.g. the symmetric pendulum).
        state.status = mu > muMin * 1e3 ? 'stationary' : 'converged';
        return false;
      }
      retract(problem, state.frames, delta, t, cand);
      const Ec = evaluateCandidate();
      if (Number.isFinite(Ec) && Ec <= E) {
        accept(Ec);
        const rho = (E - Ec) / pred;
        // An undamped Newton step whose quadratic model was exact to 1% and whose decrease was below
        // √tolerance·F: Newton converges quadratically, so the next decrease would be below tolerance·F.
        // Stop now rather than assemble and factor once more to find that out.
        if (mu === 0 && t === 1 && Math.abs(rho - 1) < 0.01 && pred <= Math.sqrt(tolerance) * E) {
          state.status = 'converged';
        }
        // A full undamped step the model predicted well: the next iteration tries this factor again.
        factorFresh = mu === 0 && t === 1 && Math.abs(rho - 1) < 0.1;
        lastChordPred = Infinity;
        lastChordRate = Infinity;
        mu = rho > 0.75 ? (mu / 10 < muMin ? 0 : mu / 10) : rho < 0.25 ? Math.max(4 * mu, muMin) : mu;
        return true;
      }
      mu = Math.max(10 * mu, muMin);
    }
    state.status = 'stalled';
    return false;
  }

  return {
    state,
    step(iterations = Infinity): SolverState {
      for (let k = 0; k < iterations && !state.done; k++) {
        if (state.iteration >= maxIterations) {
          state.status = 'max-iterations';
          state.done = true;
          break;
        }
        if (iterate()) state.iteration++;
        if (state.status !== 'running') {
          state.done = true;
          if (haveFactor && state.status === 'converged') {
            const k: KeptFactor = { factor: work!, isKey: problem.isKey, l: opts.l ?? 'one', ck: problem.ck, cw: problem.cw };
            keptFactors.set(state.frames, k);
            lastKept = { frames: state.frames, kept: k };
          }
          break;
        }
      }
      return state;
    },
  };
}

function sameBytes(a: Uint8Array, b: Uint8Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** Runs the fast solver to the end and returns its final state. */
export function solveFast(keys: readonly Quat[], n: number, opts: FastOptions = {}): SolverState {
  return createFastSolver(keys, n, opts).step();
}
