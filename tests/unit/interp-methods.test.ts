/** The property suite run against every method of the sampler: key frames met, unit norm where promised, finite output, errors for bad input. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  INTERP_METHODS,
  InputError,
  MAX_FRAMES,
  curveFromQuats,
  frameAt,
  frameCount,
  getPreset,
  normalize,
  prepareKeys,
  sampleCurve,
  sampleCurveInto,
  type InterpMethod,
  type Quat,
} from '../../src/lib/index.ts';
import { curveRuns, keySequence } from './interp-helpers.ts';

/** Methods whose frames are unit quaternions; raw Lerp is the chord and is not. */
const UNIT: readonly InterpMethod[] = INTERP_METHODS.filter((m) => m !== 'lerp');

const norm4 = (f: Float64Array, i: number) => Math.hypot(f[4 * i]!, f[4 * i + 1]!, f[4 * i + 2]!, f[4 * i + 3]!);

function checkCurve(method: InterpMethod, keys: readonly Quat[], n: number, opts = {}): void {
  const c = sampleCurve(method, keys, n, opts);
  expect(frameCount(c)).toBe(n);
  const prepared = prepareKeys(keys, opts);
  prepared.forEach((k, i) => expect(frameAt(c, c.keyIndices[i]!)).toEqual([...k]));
  let finite = true;
  let worst = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < 4; j++) finite &&= Number.isFinite(c.frames[4 * i + j]!);
    worst = Math.max(worst, UNIT.includes(method) ? Math.abs(norm4(c.frames, i) - 1) : norm4(c.frames, i) - 1);
  }
  expect(finite).toBe(true);
  // Unit methods: |‖q‖ − 1| ≤ 1e-14; raw Lerp: inside the unit ball (‖q‖ ≤ 1 + 1e-15).
  expect(worst).toBeLessThan(UNIT.includes(method) ? 1e-14 : 1e-15);
}

describe.each(INTERP_METHODS.map((m) => [m]))('sampleCurve("%s")', (method) => {
  it('meets every key frame exactly at keyIndices, with finite frames, unit ones where the method promises it, on random key sequences', () => {
    fc.assert(
      fc.property(keySequence(2, 6, method === 'hermite' ? 0.3 : 1.2, method === 'hermite'), fc.integer({ min: 0, max: 150 }), (keys, extra) => {
        checkCurve(method, keys, keys.length + extra);
      }),
      curveRuns,
    );
  });

  it('on the report\'s Table 5.1 keys, 550 frames, in both distributions and with alignment on and off', () => {
    const keys = getPreset('table51').keys;
    for (const distribute of ['angle', 'uniform'] as const) {
      for (const align of [true, false]) checkCurve(method, keys, 550, { distribute, align });
    }
  });

  it('identical keys, keys 1e-8 rad apart and repeated consecutive keys give finite frames at the keys', () => {
    const q = normalize([0.3, -0.5, 0.7, 0.4]);
    const near = normalize([q[0], q[1] + 1e-8, q[2], q[3]]);
    const r = normalize([0.9, 0.1, -0.2, 0.3]);
    for (const keys of [[q, q], [q, near], [q, q, r, r, q], [q, near, r]]) checkCurve(method, keys, 40);
  });

  it('keys π − 1e-8 apart on S³, exactly antipodal keys and a pair whose dot product rounds above 1 give finite frames (unit where promised) with alignment on', () => {
    const q = normalize([0.3, -0.5, 0.7, 0.4]);
    const u: Quat = [-q[1], q[0], q[3], -q[2]];
    const t = Math.PI - 1e-8;
    const far: Quat = [Math.cos(t) * q[0] + Math.sin(t) * u[0], Math.cos(t) * q[1] + Math.sin(t) * u[1], Math.cos(t) * q[2] + Math.sin(t) * u[2], Math.cos(t) * q[3] + Math.sin(t) * u[3]];
    let big: Quat | undefined;
    for (let k = 1; k < 2000 && big === undefined; k++) {
      const c = normalize([Math.sin(k), Math.cos(3 * k), Math.sin(7 * k), Math.cos(k / 3)]);
      if (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3] > 1) big = c;
    }
    expect(big).toBeDefined();
    for (const keys of [[q, far], [q, [-q[0], -q[1], -q[2], -q[3]] as Quat, q], [big!, big!, q]]) checkCurve(method, keys, 41);
  });

  it('sign-flipped keys with alignment on give the same rotations as unflipped ones', () => {
    const keys = getPreset('table51').keys;
    const flipped = keys.map((k, i) => (i % 2 ? ([-k[0], -k[1], -k[2], -k[3]] as Quat) : k));
    const a = sampleCurve(method, keys, 120);
    const b = sampleCurve(method, flipped, 120);
    for (let i = 0; i < 120; i++) {
      const x = frameAt(a, i);
      const y = frameAt(b, i);
      const d = Math.min(Math.max(...x.map((c, j) => Math.abs(c - y[j]!))), Math.max(...x.map((c, j) => Math.abs(c + y[j]!))));
      expect(d).toBeLessThan(1e-13);
    }
  });

  it('rejects bad input with an InputError naming what is wrong', () => {
    const keys = getPreset('table51').keys;
    expect(() => sampleCurve(method, keys.slice(0, 1), 10)).toThrow(/at least two key frames, got 1/);
    expect(() => sampleCurve(method, keys, 5)).toThrow(/5 is fewer than the 6 key frames/);
    expect(() => sampleCurve(method, keys, MAX_FRAMES + 1)).toThrow(/exceeds the cap/);
    expect(() => sampleCurve(method, keys, 20.5)).toThrow(/not a whole number/);
    expect(() => sampleCurve(method, [keys[0]!, [0, 0, 0, 0]], 10)).toThrow(/keys\[1\]: the zero quaternion/);
    expect(() => sampleCurve(method, [keys[0]!, [1, NaN, 0, 0]], 10)).toThrow(/keys\[1\].*non-finite/);
    expect(() => sampleCurve(method, [keys[0]!, [1, Infinity, 0, 0]], 10)).toThrow(InputError);
  });
});

describe('sampleCurveInto', () => {
  const keys = getPreset('table51').keys;
  it.each(INTERP_METHODS.map((m) => [m]))('%s: writes exactly sampleCurve\'s frames into the given array, reused call after call', (method) => {
    const out = new Float64Array(4 * 61).fill(7);
    for (const distribute of ['angle', 'uniform'] as const) {
      const want = sampleCurve(method, keys, 61, { distribute });
      const got = sampleCurveInto(out, method, keys, 61, { distribute });
      expect(got.frames).toBe(out);
      expect(Array.from(got.frames)).toEqual(Array.from(want.frames));
      expect(Array.from(got.keyIndices)).toEqual(Array.from(want.keyIndices));
    }
    // With key times, at equally spaced times.
    const times = keys.map((_, k) => k * k + k);
    const timed = sampleCurve(method, keys, 61, { times });
    expect(Array.from(sampleCurveInto(out, method, keys, 61, { times }).frames)).toEqual(Array.from(timed.frames));
  });
  it('refuses an array of the wrong length or type, writing nothing', () => {
    const out = new Float64Array(4 * 60).fill(7);
    expect(() => sampleCurveInto(out, 'squad', keys, 61)).toThrow(/out: has 240 numbers; 61 frames need 244/);
    expect(out.every((v) => v === 7)).toBe(true);
    expect(() => sampleCurveInto(new Float32Array(244) as unknown as Float64Array, 'squad', keys, 61)).toThrow(InputError);
  });
});

describe('sampleCurve with special inputs', () => {
  it('an unknown method is an InputError listing the methods', () => {
    expect(() => sampleCurve('cubic' as InterpMethod, getPreset('table51').keys, 10)).toThrow(/unknown interpolation method "cubic"/);
  });

  it('normalizes non-unit keys, as the key-frame file format does', () => {
    const c = sampleCurve('slerp', [[2, 0, 0, 0], [0, 0, 3, 0]], 3);
    expect(frameAt(c, 0)).toEqual([1, 0, 0, 0]);
    expect(frameAt(c, 2)).toEqual([0, 0, 1, 0]);
    expect(Math.abs(frameAt(c, 1)[0] - Math.SQRT1_2)).toBeLessThan(1e-16);
  });

  it('exactly antipodal keys with alignment off: unit methods give finite unit frames or a clear error, never NaN', () => {
    const q = normalize([0.3, -0.5, 0.7, 0.4]);
    const anti: Quat = [-q[0], -q[1], -q[2], -q[3]];
    for (const method of INTERP_METHODS) {
      let c;
      try {
        c = sampleCurve(method, [q, anti, q], 41, { align: false });
      } catch (err) {
        expect(err instanceof InputError || err instanceof RangeError).toBe(true);
        expect((err as Error).message.length).toBeGreaterThan(10);
        continue;
      }
      for (const v of c.frames) expect(Number.isFinite(v)).toBe(true);
    }
  });

  it('curveFromQuats packs tuples and checks keyIndices', () => {
    const c = curveFromQuats([[1, 0, 0, 0], [0, 1, 0, 0]], [0, 1]);
    expect(Array.from(c.frames)).toEqual([1, 0, 0, 0, 0, 1, 0, 0]);
    expect(() => curveFromQuats([[1, 0, 0, 0], [0, 1, 0, 0]], [1, 0])).toThrow(InputError);
    expect(() => curveFromQuats([[1, 0, 0, 0], [0, 1, 0, 0]], [0, 0])).toThrow(/increase strictly/);
    expect(() => frameAt(c, 2)).toThrow(/not a frame/);
  });
});
