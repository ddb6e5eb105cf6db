/**
 * Throughput of the quaternion core — mul, rotate, log, exp, matrix → quaternion and Euler angles ↔ quaternion
 * on 1e6 seeded inputs
 * (1e5 with --quick) — for quatlab's tuple and batch APIs against three.js and gl-matrix doing the same work
 * in the same run, interleaved, median of several runs.
 *
 * How each library is driven (set-up outside the timed region):
 * - quatlab batch: one call on flat Float64Arrays (wxyz).
 * - quatlab tuple: arrays of `Quat` tuples in, a new tuple per result kept in an output array.
 * - three.js: flat Float64Arrays in its own order (xyzw), read and written through scratch objects with
 *   `fromArray`/`toArray` (its documented buffer interface); `multiplyQuaternions`, `Vector3.applyQuaternion`,
 *   `Quaternion.setFromRotationMatrix` (via `Matrix4.set`), `Quaternion.setFromEuler` (via `Euler.set`) and
 *   `Euler.setFromQuaternion` (angles read from the Euler's x, y, z). three.js has no quaternion log or exp.
 * - gl-matrix (`quat.multiply`, `vec3.transformQuat`, `quat.ln`, `quat.exp`, `quat.fromMat3`), with
 *   `glMatrix.setMatrixArrayType(Float64Array)` so it computes in float64 like the others, driven two ways on
 *   data in its own order (xyzw quaternions, column-major mat3): `glmatrix`, every item its own Float64Array
 *   view into one flat buffer (gl-matrix's one-array-per-value model, nothing copied), and
 *   `glmatrix_scratch`, scratch arrays filled from and emptied into the flat buffers (as three.js does).
 *   `ratio_vs_glmatrix` is taken against the faster of the two.
 * Times are this process's CPU time (harness `cpuClock`), so that time slices given to other processes on
 * a shared machine do not land on one competitor; on an idle machine it equals wall time for this
 * single-threaded work. Fair to every competitor (`timeInterleaved`'s `fair`): each run starts at the next
 * competitor in turn. With a fixed order the tuple API's garbage (a new array per result, 1e6 per call) was
 * collected, by collector threads whose CPU time is counted, in the competitor that always ran next
 * (gl-matrix); rotated, that cost falls on each competitor in a minority of the runs, which the median
 * leaves out. (A forced full collection after the tuple calls was tried: its background sweeping then
 * lands in the next timed region, see `timeInterleaved`.)
 * Before timing, every competitor's output is checked against quatlab's (sign-insensitively for
 * matrix → quaternion) so that all of them do the same work.
 */
import { glMatrix, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import {
  eulerToQuat,
  eulerToQuatBatch,
  exp,
  expBatch,
  log,
  logBatch,
  matrixToQuat,
  matrixToQuatBatch,
  mul,
  mulBatch,
  quatToEuler,
  quatToEulerBatch,
  quatToMatrix,
  rotate,
  rotateBatch,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../src/lib/index.ts';
import { cpuClock, rng, timeInterleaved, type BenchResult } from './harness.ts';

// gl-matrix's typings allow only Float32Array and Array here; the library itself accepts any constructor.
glMatrix.setMatrixArrayType(Float64Array as unknown as Float32ArrayConstructor);

const RATIO_MEANING = 'baseline ms / this ms: above 1 means quatlab is faster';

/** Data in every layout the competitors need. */
interface Data {
  n: number;
  /** Unit quaternions, wxyz and xyzw. */
  a: Float64Array;
  aX: Float64Array;
  b: Float64Array;
  bX: Float64Array;
  /** Points in [−1, 1]³. */
  v: Float64Array;
  /** Pure quaternions [0, u] with |u| ≤ π, wxyz and xyzw. */
  u: Float64Array;
  uX: Float64Array;
  /** The rotation matrices of a, row-major and column-major. */
  m: Float64Array;
  mT: Float64Array;
}

function makeData(n: number): Data {
  const r = rng(0x5eed);
  const normal = () => {
    // Box–Muller: Gaussian components give uniformly distributed unit quaternions after normalizing.
    const u1 = r() || 1e-12;
    return Math.sqrt(-2 * Math.log(u1)) * Math.cos(2 * Math.PI * r());
  };
  const unit = (out: Float64Array, outX: Float64Array) => {
    for (let i = 0; i < n; i++) {
      const w = normal(), x = normal(), y = normal(), z = normal();
      const k = 1 / Math.hypot(w, x, y, z);
      out.set([w * k, x * k, y * k, z * k], 4 * i);
      outX.set([x * k, y * k, z * k, w * k], 4 * i);
    }
  };
  const d: Data = {
    n,
    a: new Float64Array(4 * n),
    aX: new Float64Array(4 * n),
    b: new Float64Array(4 * n),
    bX: new Float64Array(4 * n),
    v: new Float64Array(3 * n),
    u: new Float64Array(4 * n),
    uX: new Float64Array(4 * n),
    m: new Float64Array(9 * n),
    mT: new Float64Array(9 * n),
  };
  unit(d.a, d.aX);
  unit(d.b, d.bX);
  for (let i = 0; i < 3 * n; i++) d.v[i] = 2 * r() - 1;
  for (let i = 0; i < n; i++) {
    const x = 2 * r() - 1, y = 2 * r() - 1, z = 2 * r() - 1;
    const k = (Math.PI * r()) / (Math.hypot(x, y, z) || 1);
    d.u.set([0, x * k, y * k, z * k], 4 * i);
    d.uX.set([x * k, y * k, z * k, 0], 4 * i);
    const q: Quat = [d.a[4 * i], d.a[4 * i + 1], d.a[4 * i + 2], d.a[4 * i + 3]];
    const mm = quatToMatrix(q);
    for (let row = 0; row < 3; row++) {
      for (let col = 0; col < 3; col++) {
        d.m[9 * i + 3 * row + col] = mm[row][col];
        d.mT[9 * i + 3 * col + row] = mm[row][col];
      }
    }
  }
  return d;
}

const quats = (f: Float64Array, n: number): Quat[] => Array.from({ length: n }, (_, i) => [f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]] as Quat);
const vecs = (f: Float64Array, n: number): Vec3[] => Array.from({ length: n }, (_, i) => [f[3 * i], f[3 * i + 1], f[3 * i + 2]] as Vec3);
const views = (f: Float64Array, stride: number, n: number): Float64Array[] => Array.from({ length: n }, (_, i) => f.subarray(stride * i, stride * i + stride));

/** Copies `len` numbers of `src` from offset `o` into the scratch array `dst`. */
function load(dst: Float64Array, src: Float64Array, o: number, len: number): void {
  for (let k = 0; k < len; k++) dst[k] = src[o + k];
}

/** Copies the first `len` numbers of the scratch array `src` into `dst` at offset `o`. */
function store(dst: Float64Array, o: number, src: ArrayLike<number>, len: number): void {
  for (let k = 0; k < len; k++) dst[o + k] = src[k];
}

/** Largest difference between wxyz `ours` and xyzw `theirs` (min over ±q when `signFree`). */
function diffXyzw(ours: Float64Array, theirs: Float64Array, n: number, signFree: boolean): number {
  let worst = 0;
  for (let i = 0; i < n; i++) {
    const o = 4 * i;
    let plus = 0;
    let minus = 0;
    for (let k = 0; k < 4; k++) {
      const t = theirs[o + ((k + 3) % 4)];
      plus = Math.max(plus, Math.abs(ours[o + k] - t));
      minus = Math.max(minus, Math.abs(ours[o + k] + t));
    }
    worst = Math.max(worst, signFree ? Math.min(plus, minus) : plus);
  }
  return worst;
}

function maxDiffFlat(a: Float64Array, b: Float64Array): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst;
}

function assertAgree(what: string, diff: number, tol = 1e-12): void {
  if (!(diff <= tol)) throw new Error(`quat.bench: ${what} disagrees with quatlab by ${diff} (tolerance ${tol}); not the same work`);
}

/** One operation's competitors: each runs over all n items and returns a number derived from its output. */
type Competitors = {
  batch: () => number;
  tuple: () => number;
  glmatrix?: () => number;
  glmatrix_scratch?: () => number;
  three?: () => number;
};

function entries(op: string, times: Record<string, number>, n: number, runs: number, extra: Record<string, string>): BenchResult[] {
  const gl = times.glmatrix === undefined ? undefined : Math.min(times.glmatrix, times.glmatrix_scratch!);
  const three = times.three;
  const ours = (api: 'batch' | 'tuple'): BenchResult => ({
    name: `quat.${op}.${api}`,
    ms: times[api],
    n,
    runs,
    ratio_vs_glmatrix: gl === undefined ? null : gl / times[api],
    ratio_vs_three: three === undefined ? null : three / times[api],
    ratio_meaning: RATIO_MEANING,
    ...extra,
  });
  const out: BenchResult[] = [ours('batch'), ours('tuple')];
  if (gl !== undefined) {
    out.push({ name: `quat.${op}.glmatrix`, ms: times.glmatrix!, n, runs, ...extra });
    out.push({ name: `quat.${op}.glmatrix_scratch`, ms: times.glmatrix_scratch!, n, runs, ...extra });
  }
  if (three !== undefined) out.push({ name: `quat.${op}.three`, ms: three, n, runs, ...extra });
  return out;
}

export function run({ quick }: { quick: boolean }): BenchResult[] {
  const n = quick ? 100_000 : 1_000_000;
  const runs = 9;
  const d = makeData(n);
  const results: BenchResult[] = [];
  const note = {
    clock: 'process CPU time (user + system), median of interleaved runs (order rotated per run)',
    glmatrix_array_type: 'Float64Array (setMatrixArrayType)',
    ratio_vs_glmatrix_baseline: 'the faster of glmatrix (per-item views) and glmatrix_scratch (scratch arrays)',
  };

  const time = (op: string, c: Competitors, extra: Record<string, string> = {}) => {
    const fns: Record<string, () => number> = { batch: c.batch, tuple: c.tuple };
    if (c.glmatrix && c.glmatrix_scratch) Object.assign(fns, { glmatrix: c.glmatrix, glmatrix_scratch: c.glmatrix_scratch });
    if (c.three) fns.three = c.three;
    results.push(...entries(op, timeInterleaved(fns, runs, cpuClock, true), n, runs, { ...note, ...extra }));
  };

  // mul
  {
    const out = new Float64Array(4 * n);
    const outTuple: Quat[] = new Array(n);
    const outThree = new Float64Array(4 * n);
    const outGl = new Float64Array(4 * n);
    const ta = quats(d.a, n), tb = quats(d.b, n);
    const ga = views(d.aX, 4, n), gb = views(d.bX, 4, n), go = views(outGl, 4, n);
    const qa = new Quaternion(), qb = new Quaternion(), qo = new Quaternion();
    const sa = new Float64Array(4), sb = new Float64Array(4), so = new Float64Array(4);
    const outGlS = new Float64Array(4 * n);
    const c: Competitors = {
      batch: () => mulBatch(out, d.a, d.b, n)[4 * n - 1],
      tuple: () => {
        for (let i = 0; i < n; i++) outTuple[i] = mul(ta[i], tb[i]);
        return outTuple[n - 1][0];
      },
      three: () => {
        for (let i = 0; i < n; i++) qo.multiplyQuaternions(qa.fromArray(d.aX, 4 * i), qb.fromArray(d.bX, 4 * i)).toArray(outThree, 4 * i);
        return outThree[4 * n - 1];
      },
      glmatrix: () => {
        for (let i = 0; i < n; i++) glQuat.multiply(go[i], ga[i], gb[i]);
        return outGl[4 * n - 1];
      },
      glmatrix_scratch: () => {
        for (let o = 0; o < 4 * n; o += 4) {
          load(sa, d.aX, o, 4);
          load(sb, d.bX, o, 4);
          store(outGlS, o, glQuat.multiply(so, sa, sb), 4);
        }
        return outGlS[4 * n - 1];
      },
    };
    c.batch(); c.three!(); c.glmatrix!(); c.glmatrix_scratch!();
    assertAgree('three.js multiplyQuaternions', diffXyzw(out, outThree, n, false));
    assertAgree('gl-matrix quat.multiply', diffXyzw(out, outGl, n, false));
    assertAgree('gl-matrix quat.multiply (scratch)', diffXyzw(out, outGlS, n, false));
    time('mul', c);
  }

  // rotate
  {
    const out = new Float64Array(3 * n);
    const outTuple: Vec3[] = new Array(n);
    const outThree = new Float64Array(3 * n);
    const outGl = new Float64Array(3 * n);
    const ta = quats(d.a, n), tv = vecs(d.v, n);
    const ga = views(d.aX, 4, n), gv = views(d.v, 3, n), go = views(outGl, 3, n);
    const q = new Quaternion(), p = new Vector3();
    const sq = new Float64Array(4), sv = new Float64Array(3), so = new Float64Array(3);
    const outGlS = new Float64Array(3 * n);
    const c: Competitors = {
      batch: () => rotateBatch(out, d.a, d.v, n)[3 * n - 1],
      tuple: () => {
        for (let i = 0; i < n; i++) outTuple[i] = rotate(ta[i], tv[i]);
        return outTuple[n - 1][0];
      },
      three: () => {
        for (let i = 0; i < n; i++) p.fromArray(d.v, 3 * i).applyQuaternion(q.fromArray(d.aX, 4 * i)).toArray(outThree, 3 * i);
        return outThree[3 * n - 1];
      },
      glmatrix: () => {
        for (let i = 0; i < n; i++) glVec3.transformQuat(go[i], gv[i], ga[i]);
        return outGl[3 * n - 1];
      },
      glmatrix_scratch: () => {
        for (let i = 0; i < n; i++) {
          load(sq, d.aX, 4 * i, 4);
          load(sv, d.v, 3 * i, 3);
          store(outGlS, 3 * i, glVec3.transformQuat(so, sv, sq), 3);
        }
        return outGlS[3 * n - 1];
      },
    };
    c.batch(); c.three!(); c.glmatrix!(); c.glmatrix_scratch!();
    assertAgree('three.js applyQuaternion', maxDiffFlat(out, outThree));
    assertAgree('gl-matrix vec3.transformQuat', maxDiffFlat(out, outGl));
    assertAgree('gl-matrix vec3.transformQuat (scratch)', maxDiffFlat(out, outGlS));
    time('rotate', c);
  }

  // log (three.js has none)
  {
    const out = new Float64Array(4 * n);
    const outTuple: Quat[] = new Array(n);
    const outGl = new Float64Array(4 * n);
    const ta = quats(d.a, n);
    const ga = views(d.aX, 4, n), go = views(outGl, 4, n);
    const sa = new Float64Array(4), so = new Float64Array(4);
    const outGlS = new Float64Array(4 * n);
    const c: Competitors = {
      batch: () => logBatch(out, d.a, n)[4 * n - 1],
      tuple: () => {
        for (let i = 0; i < n; i++) outTuple[i] = log(ta[i]);
        return outTuple[n - 1][1];
      },
      glmatrix: () => {
        for (let i = 0; i < n; i++) glQuat.ln(go[i], ga[i]);
        return outGl[4 * n - 2];
      },
      glmatrix_scratch: () => {
        for (let o = 0; o < 4 * n; o += 4) {
          load(sa, d.aX, o, 4);
          store(outGlS, o, glQuat.ln(so, sa), 4);
        }
        return outGlS[4 * n - 2];
      },
    };
    c.batch(); c.glmatrix!(); c.glmatrix_scratch!();
    assertAgree('gl-matrix quat.ln', diffXyzw(out, outGl, n, false));
    assertAgree('gl-matrix quat.ln (scratch)', diffXyzw(out, outGlS, n, false));
    time('log', c, { three: 'three.js has no quaternion log' });
  }

  // exp (three.js has none)
  {
    const out = new Float64Array(4 * n);
    const outTuple: Quat[] = new Array(n);
    const outGl = new Float64Array(4 * n);
    const tu = quats(d.u, n);
    const gu = views(d.uX, 4, n), go = views(outGl, 4, n);
    const su = new Float64Array(4), so = new Float64Array(4);
    const outGlS = new Float64Array(4 * n);
    const c: Competitors = {
      batch: () => expBatch(out, d.u, n)[4 * n - 1],
      tuple: () => {
        for (let i = 0; i < n; i++) outTuple[i] = exp(tu[i]);
        return outTuple[n - 1][1];
      },
      glmatrix: () => {
        for (let i = 0; i < n; i++) glQuat.exp(go[i], gu[i]);
        return outGl[4 * n - 2];
      },
      glmatrix_scratch: () => {
        for (let o = 0; o < 4 * n; o += 4) {
          load(su, d.uX, o, 4);
          store(outGlS, o, glQuat.exp(so, su), 4);
        }
        return outGlS[4 * n - 2];
      },
    };
    c.batch(); c.glmatrix!(); c.glmatrix_scratch!();
    assertAgree('gl-matrix quat.exp', diffXyzw(out, outGl, n, false));
    assertAgree('gl-matrix quat.exp (scratch)', diffXyzw(out, outGlS, n, false));
    time('exp', c, { three: 'three.js has no quaternion exp' });
  }

  // matrix → quaternion
  {
    const out = new Float64Array(4 * n);
    const outTuple: Quat[] = new Array(n);
    const outThree = new Float64Array(4 * n);
    const outGl = new Float64Array(4 * n);
    const tm: Mat3[] = Array.from({ length: n }, (_, i) => {
      const o = 9 * i;
      const f = d.m;
      return [
        [f[o], f[o + 1], f[o + 2]],
        [f[o + 3], f[o + 4], f[o + 5]],
        [f[o + 6], f[o + 7], f[o + 8]],
      ] as Mat3;
    });
    const gm = views(d.mT, 9, n), go = views(outGl, 4, n);
    const m4 = new Matrix4(), q = new Quaternion();
    const sm = new Float64Array(9), so = new Float64Array(4);
    const outGlS = new Float64Array(4 * n);
    const f = d.m;
    const c: Competitors = {
      batch: () => matrixToQuatBatch(out, d.m, n)[4 * n - 1],
      tuple: () => {
        for (let i = 0; i < n; i++) outTuple[i] = matrixToQuat(tm[i]);
        return outTuple[n - 1][0];
      },
      three: () => {
        for (let i = 0, o = 0; i < n; i++, o += 9) {
          m4.set(f[o], f[o + 1], f[o + 2], 0, f[o + 3], f[o + 4], f[o + 5], 0, f[o + 6], f[o + 7], f[o + 8], 0, 0, 0, 0, 1);
          q.setFromRotationMatrix(m4).toArray(outThree, 4 * i);
        }
        return outThree[4 * n - 1];
      },
      glmatrix: () => {
        for (let i = 0; i < n; i++) glQuat.fromMat3(go[i], gm[i]);
        return outGl[4 * n - 1];
      },
      glmatrix_scratch: () => {
        for (let i = 0; i < n; i++) {
          load(sm, d.mT, 9 * i, 9);
          store(outGlS, 4 * i, glQuat.fromMat3(so, sm), 4);
        }
        return outGlS[4 * n - 1];
      },
    };
    c.batch(); c.three!(); c.glmatrix!(); c.glmatrix_scratch!();
    assertAgree('three.js setFromRotationMatrix', diffXyzw(out, outThree, n, true));
    assertAgree('gl-matrix quat.fromMat3', diffXyzw(out, outGl, n, true));
    assertAgree('gl-matrix quat.fromMat3 (scratch)', diffXyzw(out, outGlS, n, true));
    time('fromMatrix', c, { tuple_note: 'tuple matrixToQuat also checks that each matrix is a rotation (1e-6)' });
  }

  // Euler angles → quaternion, three.js's default order XYZ (intrinsic, quatlab's 'XYZ'); gl-matrix's
  // quat.fromEuler takes degrees and is left out.
  {
    const angles = new Float64Array(3 * n);
    const r = rng(0xe1e7);
    // The middle angle stays 0.01 rad away from ±π/2, so that three.js's quaternion → Euler (asin, and a
    // gimbal-lock branch at |sin a2| > 0.9999999 that is off by up to 3e-4 rad next to the lock) computes the
    // same rotations as quatlab's to 1e-12 on the same data.
    for (let i = 0; i < n; i++) angles.set([Math.PI * (2 * r() - 1), (Math.PI / 2 - 0.01) * (2 * r() - 1), Math.PI * (2 * r() - 1)], 3 * i);
    const out = new Float64Array(4 * n);
    const outTuple: Quat[] = new Array(n);
    const outThree = new Float64Array(4 * n);
    const ta = vecs(angles, n);
    const e = new Euler(), q = new Quaternion();
    const c: Competitors = {
      batch: () => eulerToQuatBatch(out, angles, n, 'XYZ')[4 * n - 1],
      tuple: () => {
        for (let i = 0; i < n; i++) outTuple[i] = eulerToQuat(ta[i], 'XYZ');
        return outTuple[n - 1][0];
      },
      three: () => {
        for (let i = 0, o = 0; i < n; i++, o += 3) q.setFromEuler(e.set(angles[o], angles[o + 1], angles[o + 2], 'XYZ')).toArray(outThree, 4 * i);
        return outThree[4 * n - 1];
      },
    };
    c.batch(); c.three!();
    assertAgree('three.js Quaternion.setFromEuler', diffXyzw(out, outThree, n, false), 1e-15);
    time('eulerToQuat', c, { glmatrix: 'gl-matrix quat.fromEuler takes degrees: not compared', order: 'XYZ' });

    // Quaternion → Euler angles (three.js: Euler.setFromQuaternion, via its rotation matrix; gl-matrix has none).
    const back = new Float64Array(3 * n);
    const backTuple: Vec3[] = new Array(n);
    const backThree = new Float64Array(3 * n);
    const tq = quats(out, n);
    const qOutX = new Float64Array(4 * n);
    for (let i = 0; i < n; i++) qOutX.set([out[4 * i + 1], out[4 * i + 2], out[4 * i + 3], out[4 * i]], 4 * i);
    const c2: Competitors = {
      batch: () => quatToEulerBatch(back, out, n, 'XYZ')[3 * n - 1],
      tuple: () => {
        for (let i = 0; i < n; i++) backTuple[i] = quatToEuler(tq[i], 'XYZ');
        return backTuple[n - 1][0];
      },
      three: () => {
        for (let i = 0, o = 0; i < n; i++, o += 3) {
          e.setFromQuaternion(q.fromArray(qOutX, 4 * i), 'XYZ');
          backThree[o] = e.x; backThree[o + 1] = e.y; backThree[o + 2] = e.z;
        }
        return backThree[3 * n - 1];
      },
    };
    c2.batch(); c2.three!();
    // The same rotations: both angle sets back to quaternions.
    const qa = eulerToQuatBatch(new Float64Array(4 * n), back, n, 'XYZ');
    const qb = eulerToQuatBatch(new Float64Array(4 * n), backThree, n, 'XYZ');
    const qbX = new Float64Array(4 * n);
    for (let i = 0; i < n; i++) qbX.set([qb[4 * i + 1], qb[4 * i + 2], qb[4 * i + 3], qb[4 * i]], 4 * i);
    assertAgree('three.js Euler.setFromQuaternion (as rotations)', diffXyzw(qa, qbX, n, true), 1e-12);
    assertAgree('quatToEulerBatch round trip', diffXyzw(qa, qOutX, n, true), 1e-12);
    time('quatToEuler', c2, { glmatrix: 'gl-matrix has no quaternion → Euler', order: 'XYZ' });
  }

  return results;
}
