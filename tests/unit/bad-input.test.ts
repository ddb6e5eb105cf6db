/**
 * Issue 14, "Bad input": every function of the public API (the package's root export), called with
 * valid arguments of which one is spoiled at random — a wrong length, NaN, ±Infinity, a string, null,
 * undefined, an object, a spoiled element deep inside an array — either throws the library's InputError
 * or returns finite output (and a unit quaternion where it returns a rotation). Never NaN, never a
 * TypeError from deep inside. The valid arguments alone must give finite output too.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as lib from '../../src/lib/index.ts';
import {
  InputError, eulerToQuat, fromAxisAngle, getPreset, quatToMatrix, sampleCurve, type Mat3, type Quat, type Vec3,
} from '../../src/lib/index.ts';
import { SEED } from './quat-arbitraries.ts';

const RUNS = 40;

const unitQuat: fc.Arbitrary<Quat> = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.2, max: 1, noNaN: true }))
  .map(([x, y, z, w]) => {
    const n = Math.hypot(w, x, y, z);
    return [w / n, x / n, y / n, z / n] as Quat;
  });
const vec3: fc.Arbitrary<Vec3> = fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: 0.1, max: 2, noNaN: true }));
const num = fc.double({ min: -2, max: 2, noNaN: true });
const h = fc.double({ min: 0, max: 1, noNaN: true });
const rotation: fc.Arbitrary<Mat3> = unitQuat.map(quatToMatrix);
/** 2–4 keys within the hemisphere w ≥ 0.2 (no antipodal pairs, no gimbal-lock trouble). */
const keys = fc.array(unitQuat, { minLength: 2, maxLength: 4 });
const frames = keys.map((k) => sampleCurve('slerp', k, 9).frames);
const curve = keys.map((k) => sampleCurve('squad', k, 9));
const vecs = fc.array(vec3, { minLength: 2, maxLength: 4 });
const order = fc.constantFrom(...lib.EULER_ORDERS);
const taitBryan = fc.constantFrom(...lib.EULER_ORDERS.filter((o) => o[0]!.toLowerCase() !== o[2]!.toLowerCase()));
const method = fc.constantFrom(...lib.INTERP_METHODS);

type Spec = { args: fc.Arbitrary<unknown[]>; unit?: boolean };
const t = (...a: fc.Arbitrary<unknown>[]): fc.Arbitrary<unknown[]> => fc.tuple(...a) as fc.Arbitrary<unknown[]>;

/** The valid arguments of every public function, and whether it returns a rotation (unit quaternion). */
const SPECS: Record<string, Spec> = {
  // Algebra and comparisons.
  quat: { args: t(num, num, num, num) },
  identity: { args: t(), unit: true },
  add: { args: t(unitQuat, unitQuat) }, sub: { args: t(unitQuat, unitQuat) }, scale: { args: t(unitQuat, num) },
  mul: { args: t(unitQuat, unitQuat) }, conj: { args: t(unitQuat), unit: true }, dot: { args: t(unitQuat, unitQuat) },
  normSq: { args: t(unitQuat) }, norm: { args: t(unitQuat) }, inverse: { args: t(unitQuat), unit: true },
  normalize: { args: t(unitQuat), unit: true }, negate: { args: t(unitQuat), unit: true },
  maxAbsDiff: { args: t(unitQuat, unitQuat) }, approxEqual: { args: t(unitQuat, unitQuat) }, rotationDistance: { args: t(unitQuat, unitQuat) },
  sameRotation: { args: t(unitQuat, unitQuat) }, isFiniteQuat: { args: t(unitQuat) }, canonical: { args: t(unitQuat), unit: true },
  exp: { args: t(vec3.map((v) => [0, ...v])), unit: true }, log: { args: t(unitQuat) }, pow: { args: t(unitQuat, num), unit: true },
  rotationPower: { args: t(unitQuat, num), unit: true },
  // Rotations.
  rotate: { args: t(unitQuat, vec3) }, fromAxisAngle: { args: t(vec3, num), unit: true }, toAxisAngle: { args: t(unitQuat) },
  compose: { args: t(unitQuat, unitQuat), unit: true }, toRotationVector: { args: t(unitQuat) }, fromRotationVector: { args: t(vec3), unit: true },
  angleBetween: { args: t(unitQuat, unitQuat) }, angleTo: { args: t(unitQuat, unitQuat) }, approxEqualRotation: { args: t(unitQuat, unitQuat, num.map(Math.abs)) },
  fromUnitVectors: { args: t(vec3, vec3), unit: true }, rotationTo: { args: t(vec3, vec3), unit: true },
  rotateTowards: { args: t(unitQuat, unitQuat, num), unit: true },
  rotateX: { args: t(unitQuat, num), unit: true }, rotateY: { args: t(unitQuat, num), unit: true }, rotateZ: { args: t(unitQuat, num), unit: true },
  meanRotation: { args: t(keys), unit: true },
  alignVectors: { args: vecs.chain((a) => t(fc.constant(a), fc.array(vec3, { minLength: a.length, maxLength: a.length }))) },
  randomRotation: { args: t(fc.integer()), unit: true }, randomRotations: { args: t(fc.integer({ min: 0, max: 5 }), fc.integer()) },
  mulberry32: { args: t(fc.integer()) },
  // Matrices and Euler angles.
  matMul: { args: t(rotation, rotation) }, transpose: { args: t(rotation) }, determinant: { args: t(rotation) }, matVec: { args: t(rotation, vec3) },
  elementaryRotation: { args: t(fc.constantFrom('x', 'y', 'z'), num) }, quatToMatrix: { args: t(unitQuat) }, rotationError: { args: t(rotation) },
  checkRotation: { args: t(rotation) }, nearestRotation: { args: t(rotation) }, matrixToQuat: { args: t(rotation), unit: true },
  eulerToMatrix: { args: t(vec3, order) }, matrixToEuler: { args: t(rotation, order) }, eulerToQuat: { args: t(vec3, order), unit: true },
  quatToEuler: { args: t(unitQuat, order) }, isEulerOrder: { args: t(order) },
  // Interoperability.
  toXYZW: { args: t(unitQuat) }, fromXYZW: { args: t(unitQuat), unit: true }, framesToXYZW: { args: t(frames) }, framesFromXYZW: { args: t(frames) },
  quatToMatrix3ColumnMajor: { args: t(unitQuat) }, quatToMatrix4: { args: t(unitQuat) },
  matrixFromColumnMajor: { args: t(unitQuat.map(lib.quatToMatrix4)) }, matrixToColumnMajor: { args: t(rotation) },
  toThreeEuler: { args: t(vec3, taitBryan) },
  fromThreeEuler: { args: t(fc.record({ x: num, y: num, z: num, order: fc.constantFrom('XYZ', 'YZX', 'ZXY', 'XZY', 'YXZ', 'ZYX') as fc.Arbitrary<lib.ThreeEulerOrder> })) },
  // Key frames.
  keyFramesToJson: { args: t(keys) }, parseJsonText: { args: t(keys.map((k) => JSON.stringify(k))) },
  parseKeyFrameText: { args: t(keys.map((k) => JSON.stringify({ keys: k }))) }, parseKeyFrames: { args: t(keys) },
  parseKeyFrame: { args: t(unitQuat, fc.nat(9)), unit: true }, parseQuatEntry: { args: t(unitQuat, fc.constant('q')), unit: true },
  parseAxisAngleEntry: { args: t(fc.record({ angle: num, axis: vec3 }), fc.constant('q')), unit: true },
  parseEulerAngles: { args: t(vec3, order, fc.constant('q')), unit: true }, readEulerOrder: { args: t(order, fc.constant('order')) },
  // Calculus: quatDerivative and angularVelocityToTangent take an angular velocity, angularVelocity the derivative q̇.
  dexp: { args: t(vec3) }, applyDexp: { args: t(vec3, vec3) },
  quatDerivative: { args: t(unitQuat, vec3, fc.constantFrom('space', 'body')) },
  angularVelocity: { args: t(unitQuat, unitQuat, fc.constantFrom('space', 'body')) },
  angularVelocityToTangent: { args: t(unitQuat, vec3) }, tangentToAngularVelocity: { args: t(vec3.map((v) => [v[0] / 2, v[1] / 2, v[2] / 2] as Vec3), vec3) },
  // Batch kernels (checked: lengths, counts and items).
  mulBatch: { args: keys.map((k) => [new Float64Array(4 * k.length), Float64Array.from(k.flat()), Float64Array.from(k.flat()), k.length]) },
  rotateBatch: { args: keys.map((k) => [new Float64Array(3 * k.length), Float64Array.from(k.flat()), Float64Array.from(k.flatMap(() => [1, 2, 3])), k.length]) },
  logBatch: { args: keys.map((k) => [new Float64Array(4 * k.length), Float64Array.from(k.flat()), k.length]) },
  expBatch: { args: keys.map((k) => [new Float64Array(4 * k.length), Float64Array.from(k.flatMap((q) => [0, q[1], q[2], q[3]])), k.length]) },
  matrixToQuatBatch: { args: keys.map((k) => [new Float64Array(4 * k.length), Float64Array.from(k.flatMap((q) => quatToMatrix(q).flat())), k.length]) },
  quatToEulerBatch: { args: t(keys, order).map(([k, o]) => [new Float64Array(3 * (k as Quat[]).length), Float64Array.from((k as Quat[]).flat()), (k as Quat[]).length, o]) },
  eulerToQuatBatch: { args: t(fc.array(vec3, { minLength: 1, maxLength: 4 }), order).map(([v, o]) => [new Float64Array(4 * (v as Vec3[]).length), Float64Array.from((v as Vec3[]).flat()), (v as Vec3[]).length, o]) },
  // Interpolation.
  alignHemispheres: { args: t(keys) }, bezierControlPoints: { args: t(keys) }, deCasteljau: { args: t(keys, h), unit: true },
  curveFromQuats: { args: keys.map((k) => [k, [0, k.length - 1].slice(0, 2).filter((v, i, a) => a.indexOf(v) === i)]) },
  curveToQuats: { args: t(curve) }, frameAt: { args: t(curve, fc.nat(8)), unit: true }, frameCount: { args: t(curve) },
  distributeFrames: { args: t(keys, fc.integer({ min: 4, max: 30 })) }, intervalAngle: { args: t(unitQuat, unitQuat) },
  isInterpMethod: { args: t(method) }, lerp: { args: t(unitQuat, unitQuat, h) }, nlerp: { args: t(unitQuat, unitQuat, h), unit: true },
  linEuler: { args: t(vec3, vec3, h) }, prepareKeys: { args: t(keys) }, validateKeys: { args: t(keys) },
  sampleCurve: { args: t(method, keys, fc.integer({ min: 4, max: 20 })) },
  sampleCurveInto: { args: t(method, keys, fc.integer({ min: 4, max: 20 })).map(([m, k, n]) => [new Float64Array(4 * (n as number)), m, k, n]) }, sampleLinMat: { args: t(keys, fc.integer({ min: 4, max: 20 })) },
  slerp: { args: t(unitQuat, unitQuat, h), unit: true },
  slerpPow64: { args: t(unitQuat, unitQuat, h), unit: true }, slerpPow65: { args: t(unitQuat, unitQuat, h), unit: true },
  slerpPow66: { args: t(unitQuat, unitQuat, h), unit: true }, slerpPow67: { args: t(unitQuat, unitQuat, h), unit: true },
  squad: { args: t(unitQuat, unitQuat, unitQuat, unitQuat, h), unit: true }, squadControlPoints: { args: t(keys) },
  squadInnerPoint: { args: t(unitQuat, unitQuat, unitQuat), unit: true },
  // Analysis.
  velocity: { args: t(frames) }, angularSpeed: { args: t(frames) }, arcLength: { args: t(frames) }, maxRotationBetween: { args: t(frames, frames) }, curvature: { args: t(frames) },
  energy: { args: t(frames) }, unitNormDeviation: { args: t(frames) }, maxUnitNormDeviation: { args: t(frames) },
  keyDerivativeJumps: { args: t(curve) }, comparisonEnergy: { args: t(frames) },
  // Methods, Spring and presets.
  getPreset: { args: t(fc.constantFrom(...lib.PRESET_NAMES)) }, isMethod: { args: t(method) }, parseMethodList: { args: t(method) },
  computeCurve: { args: t(method, keys, fc.integer({ min: 4, max: 12 })) }, spring: { args: t(keys, fc.integer({ min: 4, max: 12 })) },
  createSpringSolver: { args: t(keys, fc.integer({ min: 4, max: 12 })) },
  computeCurveInSteps: { args: t(method, keys, fc.integer({ min: 4, max: 12 })) },
  // Key times, key fields and curves as functions of time (issue 15).
  frameSteps: { args: t(frames) },
  sampleCurveTimed: { args: t(method, keys, fc.integer({ min: 4, max: 20 })).map(([m, k, n]) => [m, k, n, { times: (k as unknown[]).map((_, i) => 0.5 * i) }]) },
  createInterpCurve: { args: t(method, keys) }, createCurve: { args: t(method, keys) },
  parseKeyFramesWithFields: { args: t(keys) }, parseKeyFrameTextWithFields: { args: t(keys.map((k) => JSON.stringify(k))) }, reportSchedule: { args: t(fc.integer({ min: 4, max: 60 }), fc.integer({ min: 2, max: 4 })) },
};

/** Public functions outside the property, each with its reason. */
const EXEMPT: Record<string, string> = {
  InputError: 'the error class itself',
  slerpFlat: 'a flat kernel documented as unchecked (offsets into caller-owned buffers); slerp is its checked form',
};

/** Batch kernels whose items are documented as unchecked (src/lib/quat/batch.ts): only their array types, lengths and counts are held here. */
const ITEMS_UNCHECKED = new Set(['mulBatch', 'rotateBatch']);

const BAD_VALUES: unknown[] = [Number.NaN, Infinity, -Infinity, 'abc', '1', null, undefined, {}, [], true];

/** Spoils one argument: replaced outright, its length changed, or one element (at any depth) replaced. */
function spoil(args: unknown[]): fc.Arbitrary<unknown[]> {
  if (args.length === 0) return fc.constant([Number.NaN]);
  return fc.tuple(fc.nat(args.length - 1), fc.constantFrom(...BAD_VALUES), fc.nat(1000), fc.constantFrom('replace', 'shorter', 'longer', 'element')).map(([i, bad, pick, how]) => {
    const out = structuredClone(args);
    const a = out[i];
    const isArr = Array.isArray(a) || ArrayBuffer.isView(a);
    if (how === 'replace' || !isArr) {
      out[i] = bad;
    } else if (how === 'shorter' || how === 'longer') {
      const arr = Array.from(a as ArrayLike<unknown>);
      out[i] = how === 'shorter' ? arr.slice(0, Math.max(0, arr.length - 1 - (pick % 2))) : [...arr, ...(pick % 2 ? [0] : [0, 0])];
      if (ArrayBuffer.isView(a)) out[i] = Float64Array.from(out[i] as number[]);
    } else {
      // Walk down to a random leaf of nested arrays and replace it.
      let holder = a as unknown[];
      let k = pick % Math.max(1, (holder as ArrayLike<unknown>).length);
      while (Array.isArray(holder[k]) && (holder[k] as unknown[]).length > 0) {
        holder = holder[k] as unknown[];
        k = pick % holder.length;
      }
      if ((holder as ArrayLike<unknown>).length === 0) out[i] = bad;
      else if (ArrayBuffer.isView(holder)) (holder as unknown as Float64Array)[k] = typeof bad === 'number' ? bad : Number.NaN;
      else holder[k] = bad;
    }
    return out;
  });
}

/** The first non-finite number anywhere in v (a path to it), or null. */
function nonFinite(v: unknown, path = 'result', depth = 0): string | null {
  if (typeof v === 'number') return Number.isFinite(v) ? null : `${path} = ${v}`;
  if (depth > 4 || v === null || typeof v !== 'object') return null;
  if (ArrayBuffer.isView(v)) {
    const a = v as unknown as ArrayLike<number>;
    for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i]!)) return `${path}[${i}] = ${a[i]}`;
    return null;
  }
  for (const [k, x] of Object.entries(v)) {
    const r = nonFinite(x, `${path}.${k}`, depth + 1);
    if (r) return r;
  }
  return null;
}

function call(name: string, args: unknown[]): { threw: unknown } | { value: unknown } {
  const fn = (lib as unknown as Record<string, (...a: unknown[]) => unknown>)[name]!;
  try {
    const value = fn(...args);
    // A generator (mulberry32) or a solver: call or step it, so what it returns is checked too.
    if (typeof value === 'function') return { value: (value as () => unknown)() };
    if (value && typeof value === 'object' && 'step' in value) return { value: (value as { step(): unknown }).step() };
    return { value };
  } catch (threw) {
    return { threw };
  }
}

function checkOutcome(name: string, spec: Spec, args: unknown[], spoiled: boolean): void {
  const r = call(name, args);
  if ('threw' in r) {
    const e = r.threw as Error;
    expect(e instanceof InputError, `${name}(${describeArgs(args)}) threw ${e?.name}: ${e?.message}`).toBe(true);
    expect(spoiled, `${name} threw for valid arguments ${describeArgs(args)}: ${e.message}`).toBe(true);
    return;
  }
  const bad = nonFinite(r.value);
  expect(bad, `${name}(${describeArgs(args)}) returned ${bad}`).toBeNull();
  if (spec.unit) {
    const q = r.value as Quat;
    expect(Math.abs(Math.hypot(q[0], q[1], q[2], q[3]) - 1), `${name}(${describeArgs(args)}) is not unit`).toBeLessThan(1e-9);
  }
}

function describeArgs(args: unknown[]): string {
  return args.map((a) => (ArrayBuffer.isView(a) ? `Float64Array(${(a as Float64Array).length})` : JSON.stringify(a) ?? String(a))).join(', ').slice(0, 300);
}

describe('every public function, given bad input, throws InputError or returns finite (unit) output', () => {
  it('every function of the root export has a spec here or a stated exemption', () => {
    const fns = Object.keys(lib).filter((k) => typeof (lib as Record<string, unknown>)[k] === 'function');
    const missing = fns.filter((k) => !(k in SPECS) && !(k in EXEMPT));
    expect(missing).toEqual([]);
    expect(Object.keys(SPECS).filter((k) => !fns.includes(k))).toEqual([]);
    expect(fns.length).toBeGreaterThan(120);
  });

  for (const [name, spec] of Object.entries(SPECS)) {
    it(`${name}: valid arguments give finite${spec.unit ? ', unit' : ''} output; one spoiled argument gives InputError or finite output`, () => {
      fc.assert(fc.property(spec.args, (args) => checkOutcome(name, spec, args, false)), { seed: SEED, numRuns: 10 });
      const spoiled = ITEMS_UNCHECKED.has(name)
        ? spec.args.chain(spoil).filter((args) => args.every((a, i) => i === 0 || !ArrayBuffer.isView(a) || (a as Float64Array).every(Number.isFinite)))
        : spec.args.chain(spoil);
      fc.assert(fc.property(spoiled, (args) => checkOutcome(name, spec, args, true)), { seed: SEED, numRuns: RUNS });
    });
  }
});

describe('the cases the issue names', () => {
  it("eulerToQuat([0, π/2], 'XYZ') and [0, 1, 2, 3] are InputErrors that say how many angles the order takes", () => {
    expect(() => eulerToQuat([0, Math.PI / 2], 'XYZ')).toThrow(/"XYZ" needs 3 angles, got \[0, 1\.57/);
    expect(() => eulerToQuat([0, 1, 2, 3], 'XYZ')).toThrow(InputError);
  });
  it("rotate(q, [1, 1]) and slerp(q, [NaN, 0, 0, 0], .5) are InputErrors naming the argument", () => {
    const q = fromAxisAngle([0, 0, 1], 1);
    expect(() => lib.rotate(q, [1, 1] as unknown as Vec3)).toThrow(/rotate: r must be \[x, y, z\] \(3 numbers\), got \[1, 1\]/);
    expect(() => lib.slerp(q, [Number.NaN, 0, 0, 0], 0.5)).toThrow(/slerp: q has a non-finite component: q\[0\] is NaN/);
  });
  it('one- and two-axis Euler sequences build rotations as scipy does; reading angles back asks for three axes', () => {
    expect(lib.sameRotation(eulerToQuat([0.4], 'z'), fromAxisAngle([0, 0, 1], 0.4))).toBe(true);
    // Extrinsic 'zx': first about z, then about the fixed x.
    expect(lib.sameRotation(eulerToQuat([0.4, 0.9], 'zx'), lib.mul(fromAxisAngle([1, 0, 0], 0.9), fromAxisAngle([0, 0, 1], 0.4)))).toBe(true);
    expect(lib.sameRotation(eulerToQuat([0.4, 0.9], 'ZX'), lib.mul(fromAxisAngle([0, 0, 1], 0.4), fromAxisAngle([1, 0, 0], 0.9)))).toBe(true);
    expect(() => lib.quatToEuler(getPreset('table51').keys[0]!, 'zx' as lib.EulerOrder)).toThrow(/needs three axes.*e\.g\. "zxz"/);
    expect(() => eulerToQuat([1, 2], 'zz' as lib.EulerSequence)).toThrow(/consecutive axes must differ/);
  });
});
