/** Frame distribution of report 6.2 and hemisphere alignment (footnote 7). */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { InputError, alignHemispheres, apportion, distributeFrames, getPreset, intervalAngle, type Quat } from '../../src/lib/internals.ts';
import { curveRuns, keySequence, pointRuns, unit } from './interp-helpers.ts';

const steps = (ki: Int32Array) => Array.from(ki.subarray(1), (v, i) => v - ki[i]!);

describe('distributeFrames (report 6.2)', () => {
  it('places key 0 at frame 0 and the last key at frame n − 1, strictly increasing, for both modes', () => {
    fc.assert(
      fc.property(keySequence(2, 8), fc.integer({ min: 0, max: 2000 }), fc.constantFrom('angle' as const, 'uniform' as const), (keys, extra, mode) => {
        const n = keys.length + extra;
        const ki = distributeFrames(keys, n, mode);
        expect(ki.length).toBe(keys.length);
        expect(ki[0]).toBe(0);
        expect(ki[ki.length - 1]).toBe(n - 1);
        expect(Math.min(...steps(ki))).toBeGreaterThanOrEqual(1);
        expect(steps(ki).reduce((a, b) => a + b, 0)).toBe(n - 1);
      }),
      { ...pointRuns, numRuns: 200 },
    );
  });

  it("'angle' makes each interval's steps proportional to its angle within one frame (cos θ_i = |q_i·q_{i+1}|)", () => {
    fc.assert(
      fc.property(keySequence(2, 8), fc.integer({ min: 50, max: 5000 }), (keys, n) => {
        const ki = distributeFrames(keys, n, 'angle');
        const theta = keys.slice(1).map((q, i) => intervalAngle(keys[i]!, q));
        const total = theta.reduce((a, b) => a + b, 0);
        let worst = 0;
        let lifted = 0;
        steps(ki).forEach((s, i) => {
          const quota = ((n - 1) * theta[i]!) / total;
          // The floor of one step can only push a count up, and only where the quota is below one.
          if (quota >= 1) worst = Math.max(worst, Math.abs(s - quota));
          else lifted = Math.max(lifted, s);
        });
        expect(worst).toBeLessThan(1);
        if (lifted > 0) expect(lifted).toBe(1);
      }),
      { ...pointRuns, numRuns: 200 },
    );
  });

  it('the angle ignores the sign of q_{i+1}: cos θ = |q_i·q_{i+1}|, so flipped keys distribute alike', () => {
    fc.assert(
      fc.property(keySequence(3, 6), (keys) => {
        const flipped = keys.map((q, i) => (i % 2 ? ([-q[0], -q[1], -q[2], -q[3]] as Quat) : q));
        expect(Array.from(distributeFrames(flipped, 400))).toEqual(Array.from(distributeFrames(keys, 400)));
      }),
      curveRuns,
    );
  });

  it("'uniform' gives every interval the same steps, to one", () => {
    const ki = distributeFrames(getPreset('table51').keys, 550, 'uniform');
    const s = steps(ki);
    expect(Math.max(...s) - Math.min(...s)).toBeLessThanOrEqual(1);
    expect(Array.from(ki)).toEqual([0, 110, 220, 330, 440, 549]);
  });

  it('zero-angle intervals (repeated keys) still get one step, and identical keys fall back to equal steps', () => {
    const q: Quat = [0.5, 0.5, 0.5, 0.5];
    const r: Quat = [1, 0, 0, 0];
    expect(steps(distributeFrames([q, q, r], 101))).toEqual([1, 99]);
    expect(steps(distributeFrames([q, q, q], 11))).toEqual([5, 5]);
    expect(steps(distributeFrames([q, r], 2))).toEqual([1]);
  });

  it('an interval angle intervalAngle(p, q) is accurate for tiny angles and symmetric under q → −q', () => {
    fc.assert(
      fc.property(unit, fc.double({ min: 1e-12, max: 1.5, noNaN: true }), (p, t) => {
        const u: Quat = [-p[1], p[0], p[3], -p[2]];
        const q: Quat = [Math.cos(t) * p[0] + Math.sin(t) * u[0], Math.cos(t) * p[1] + Math.sin(t) * u[1], Math.cos(t) * p[2] + Math.sin(t) * u[2], Math.cos(t) * p[3] + Math.sin(t) * u[3]];
        expect(Math.abs(intervalAngle(p, q) - t)).toBeLessThan(1e-15 + 1e-15 * t);
        expect(intervalAngle(p, [-q[0], -q[1], -q[2], -q[3]])).toBe(intervalAngle(p, q));
      }),
      pointRuns,
    );
  });

  it('rejects fewer than two keys, too few frames, a fractional count and an unknown mode with an InputError', () => {
    const k = getPreset('table51').keys;
    expect(() => distributeFrames(k.slice(0, 1), 10)).toThrow(/at least two keys/);
    expect(() => distributeFrames(k, 5)).toThrow(/cannot hold 6 key frames/);
    expect(() => distributeFrames(k, 10.5)).toThrow(InputError);
    expect(() => distributeFrames(k, 10, 'arc' as never)).toThrow(/unknown distribution "arc"/);
    expect(() => apportion([1, 2], 1)).toThrow(/cannot give each of 2 intervals/);
  });
});

describe('alignHemispheres (report footnote 7)', () => {
  it('makes every consecutive dot product non-negative, keeps the first key and each rotation', () => {
    fc.assert(
      fc.property(fc.array(unit, { minLength: 1, maxLength: 10 }), (keys) => {
        const a = alignHemispheres(keys);
        expect(a[0]).toEqual([...keys[0]!]);
        for (let i = 1; i < a.length; i++) {
          const d = a[i - 1]![0] * a[i]![0] + a[i - 1]![1] * a[i]![1] + a[i - 1]![2] * a[i]![2] + a[i - 1]![3] * a[i]![3];
          expect(d).toBeGreaterThanOrEqual(0);
          const same = a[i]!.every((c, j) => c === keys[i]![j]) || a[i]!.every((c, j) => c === -keys[i]![j]!);
          expect(same).toBe(true);
        }
      }),
      pointRuns,
    );
  });
});
