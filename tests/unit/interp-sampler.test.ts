/**
 * The stepwise sampler (issue 13: the widgets sample 5000 frames of every method a bounded run of frames
 * per task): filled in steps of any size, every method gives exactly the frames, key indices, times and
 * energy of one `sampleCurve` / `sampleCurveTimed` / `computeCurve` call, bit for bit.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { INTERP_METHODS, InputError, computeCurve, getPreset, sampleCurve, sampleCurveTimed, type Quat } from '../../src/lib/index.ts';
import { createCurveSampler } from '../../src/lib/interp/sample.ts';
import { computeCurveInSteps } from '../../src/lib/methods.ts';
import { curveRuns, keySequence } from './interp-helpers.ts';

/** Fills a sampler in steps of `size` frames; returns how many calls it took and checks `written` grows. */
function fillInSteps(s: ReturnType<typeof createCurveSampler>, size: number): number {
  let calls = 0;
  let last = s.written;
  for (;;) {
    calls++;
    const done = s.fill(size);
    expect(s.written).toBeGreaterThanOrEqual(last);
    last = s.written;
    if (done) break;
    // Not done: at least `size` more frames were written (a Catmull–Rom / KB interval run is written whole).
    expect(calls).toBeLessThan(1e6);
  }
  expect(s.written).toBe(s.curve.frames.length / 4);
  return calls;
}

describe('createCurveSampler', () => {
  it('gives sampleCurve’s frames exactly, for every method, in steps of 1, 7 and 333 frames', () => {
    fc.assert(
      fc.property(keySequence(3, 6, 0.6, true), fc.integer({ min: 0, max: 40 }), (keys, extra) => {
        // Near the identity: Hermite's log chart is singular at −1.
        const n = keys.length + 3 * extra;
        for (const m of INTERP_METHODS) {
          const ref = sampleCurve(m, keys, n);
          for (const size of [1, 7, 333]) {
            const s = createCurveSampler(m, keys, n);
            fillInSteps(s, size);
            expect(s.curve.keyIndices).toEqual(ref.keyIndices);
            expect(s.curve.frames).toEqual(ref.frames);
          }
        }
      }),
      { ...curveRuns, numRuns: 15 },
    );
  });

  it('with key times, gives sampleCurveTimed’s frames, times and intervals exactly (equally spaced and given times)', () => {
    const keys = getPreset('table51').keys.slice(0, 5);
    const times = [0, 0.4, 1.5, 2, 3.25];
    const at = [3.25, 0, 1.2, 0.4, 2.9, 2, 0.01];
    for (const m of INTERP_METHODS) {
      for (const opts of [{ times }, { times, at }]) {
        const ref = sampleCurveTimed(m, keys, 301, opts);
        const s = createCurveSampler(m, keys, 301, opts);
        fillInSteps(s, 5);
        expect(s.curve.frames).toEqual(ref.curve.frames);
        expect(s.curve.keyIndices).toEqual(ref.curve.keyIndices);
        expect(s.times).toEqual(ref.times);
        expect(s.interval).toEqual(ref.interval);
      }
    }
  });

  it('splits an interval of a frame-by-frame method but not a range run: 2 keys, 1000 frames, 100 a step', () => {
    const keys: Quat[] = [[1, 0, 0, 0], [Math.cos(1), Math.sin(1), 0, 0]];
    // LinMat is evaluated frame by frame: 10 steps of 100 frames.
    expect(fillInSteps(createCurveSampler('linmat', keys, 1000), 100)).toBe(10);
    // Catmull–Rom's one interval is one range run (its recurrence is not restarted): written in one step.
    expect(fillInSteps(createCurveSampler('catmull-rom', keys, 1000), 100)).toBe(1);
  });

  it('checks its input when created, as sampleCurve does', () => {
    const keys = getPreset('table51').keys;
    expect(() => createCurveSampler('slerp', keys, 2)).toThrow(InputError);
    expect(() => createCurveSampler('nope' as never, keys, 100)).toThrow(/unknown interpolation method "nope"/);
    expect(() => createCurveSampler('slerp', [[0, 0, 0, 0], [1, 0, 0, 0]] as Quat[], 10)).toThrow(InputError);
  });
});

describe('computeCurveInSteps', () => {
  it('returns null until the last step, then computeCurve’s curve and energy; later steps return the same result', () => {
    const keys = getPreset('cusp').keys;
    for (const m of INTERP_METHODS) {
      const ref = computeCurve(m, keys, 550);
      const steps = computeCurveInSteps(m, keys, 550);
      expect(steps.frames).toBe(550);
      let r = steps.step(50);
      let calls = 1;
      while (r === null) {
        r = steps.step(50);
        calls++;
      }
      // 550 frames, 50 a step: at least 11 steps unless a range run is written whole.
      if (m !== 'catmull-rom' && m !== 'kochanek-bartels') expect(calls).toBe(11);
      expect(r.curve.frames).toEqual(ref.curve.frames);
      expect(r.curve.keyIndices).toEqual(ref.curve.keyIndices);
      expect(r.energy).toBe(ref.energy);
      expect(r.ms).toBeGreaterThanOrEqual(0);
      expect(steps.step(50)).toBe(r);
    }
  });

  it('adds rotation-spline derivatives and times as computeCurve does', () => {
    const keys = getPreset('table51').keys.slice(0, 4);
    const opts = { times: [0, 0.5, 2, 3], derivatives: true };
    const ref = computeCurve('rotation-spline', keys, 101, opts);
    const steps = computeCurveInSteps('rotation-spline', keys, 101, opts);
    let r = steps.step(10);
    while (r === null) r = steps.step(10);
    expect(r.times).toEqual(ref.times);
    expect(r.angularVelocity).toEqual(ref.angularVelocity);
    expect(r.angularAcceleration).toEqual(ref.angularAcceleration);
  });

  it('refuses Spring and unknown names with an InputError', () => {
    const keys = getPreset('table51').keys;
    expect(() => computeCurveInSteps('spring', keys, 100)).toThrow(/closed-form method "spring"/);
    expect(() => computeCurveInSteps('nope' as never, keys, 100)).toThrow(InputError);
  });
});
