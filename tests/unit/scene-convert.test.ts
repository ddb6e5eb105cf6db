/** The view boundary of src/scene/convert.ts: three.js order, the hyperplane projection and its inverse. */
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { normalize } from '../../src/lib/quat/algebra.ts';
import { rotate } from '../../src/lib/quat/rotation.ts';
import type { Quat } from '../../src/lib/quat/types.ts';
import { getPreset } from '../../src/lib/presets/index.ts';
import { findHyperplane, fromThree, keptCoords, liftFromSphere, project, projectFrames, toThree } from '../../src/scene/convert.ts';
import { mulberry32 as rng } from '../../src/lib/spring/solver.ts';

const TOL = 1e-12;


function randomUnit(r: () => number): Quat {
  return normalize([r() * 2 - 1, r() * 2 - 1, r() * 2 - 1, r() * 2 - 1]);
}

describe('toThree and fromThree', () => {
  it('toThree moves w last, and three.js then rotates vectors exactly as rotate does', () => {
    const r = rng(11);
    for (let n = 0; n < 50; n++) {
      const q = randomUnit(r);
      const q3 = toThree(q, new Quaternion());
      expect([q3.x, q3.y, q3.z, q3.w]).toEqual([q[1], q[2], q[3], q[0]]);
      const v: [number, number, number] = [r() - 0.5, r() - 0.5, r() - 0.5];
      const a = new Vector3(...v).applyQuaternion(q3);
      const b = rotate(q, v);
      expect(Math.max(Math.abs(a.x - b[0]), Math.abs(a.y - b[1]), Math.abs(a.z - b[2]))).toBeLessThan(1e-12);
    }
  });

  it('fromThree inverts toThree and toThree writes into a given target', () => {
    const target = new Quaternion();
    const q: Quat = [0.5, -0.5, 0.5, 0.5];
    expect(toThree(q, target)).toBe(target);
    expect(fromThree(target)).toEqual(q);
  });
});

describe('project', () => {
  it('project keeps the three other coordinates in storage order', () => {
    const q: Quat = [1, 2, 3, 4];
    expect(project(q)).toEqual([1, 2, 3]);
    expect(project(q, 'z')).toEqual([1, 2, 3]);
    expect(project(q, 'y')).toEqual([1, 2, 4]);
    expect(project(q, 'x')).toEqual([1, 3, 4]);
    expect(project(q, 'w')).toEqual([2, 3, 4]);
    expect(keptCoords('z')).toEqual(['w', 'x', 'y']);
    expect(keptCoords('w')).toEqual(['x', 'y', 'z']);
  });

  it('project puts the Table 5.1 keys on the unit sphere, since all have z = 0', () => {
    for (const q of getPreset('table51').keys) {
      expect(Math.abs(Math.hypot(...project(q, 'z')) - 1)).toBeLessThan(TOL);
    }
  });

  it('project puts a unit quaternion off the hyperplane strictly inside the sphere, at radius √(1 − z²)', () => {
    const q = normalize([0.6, 0.2, -0.3, 0.5]);
    expect(Math.hypot(...project(q, 'z'))).toBeCloseTo(Math.sqrt(1 - q[3] * q[3]), 14);
    expect(Math.hypot(...project(q, 'z'))).toBeLessThan(1);
  });

  it('projectFrames agrees with project frame by frame and reuses a large enough buffer', () => {
    const r = rng(5);
    const qs = Array.from({ length: 7 }, () => randomUnit(r));
    const flat = new Float64Array(qs.flat());
    for (const d of ['w', 'x', 'y', 'z'] as const) {
      const out = new Float32Array(64);
      const got = projectFrames(flat, d, out);
      expect(got).toBe(out);
      qs.forEach((q, i) => {
        const p = project(q, d);
        for (let k = 0; k < 3; k++) expect(Math.abs(got[3 * i + k] - p[k])).toBeLessThan(1e-7); // float32
      });
    }
  });

  it('projectFrames rejects a buffer whose length is not a multiple of 4', () => {
    expect(() => projectFrames(new Float64Array(6))).toThrow(/not a multiple of 4/);
  });

  it('project rejects an unknown coordinate by name', () => {
    expect(() => project([1, 0, 0, 0], 'v' as never)).toThrow(/one of w, x, y, z/);
  });
});

describe('liftFromSphere', () => {
  it('liftFromSphere inverts project on the hyperplane z = 0 (the quaternion itself, not only its rotation)', () => {
    const r = rng(23);
    for (let n = 0; n < 50; n++) {
      const q = normalize([r() - 0.5, r() - 0.5, r() - 0.5, 0]);
      const back = liftFromSphere(project(q, 'z'), 'z');
      for (let k = 0; k < 4; k++) expect(Math.abs(back[k] - q[k])).toBeLessThan(TOL);
    }
  });

  it('liftFromSphere gives a unit quaternion holding the dropped coordinate at keepValue, from any non-zero point', () => {
    const q = liftFromSphere([3, -4, 12], 'x', 0.6);
    expect(q[1]).toBe(0.6);
    expect(Math.hypot(...q)).toBeCloseTo(1, 14);
    // The kept coordinates point along p, scaled to √(1 − 0.36) = 0.8.
    expect(q[0] / 3).toBeCloseTo(0.8 / 13, 14);
    expect(q[2] / -4).toBeCloseTo(0.8 / 13, 14);
    expect(q[3] / 12).toBeCloseTo(0.8 / 13, 14);
  });

  it('liftFromSphere rejects the zero point and a keepValue outside (−1, 1)', () => {
    expect(() => liftFromSphere([0, 0, 0])).toThrow(/non-zero/);
    expect(() => liftFromSphere([1, 0, 0], 'z', 1)).toThrow(/keepValue 1/);
    expect(() => liftFromSphere([1, 0, NaN])).toThrow(/finite/);
  });
});

describe('findHyperplane', () => {
  it('findHyperplane finds z = 0 for the Table 5.1 keys', () => {
    expect(findHyperplane(getPreset('table51').keys)).toEqual({ dropped: 'z', value: 0 });
  });

  it('findHyperplane finds another fixed coordinate and its value', () => {
    const keys = [liftFromSphere([1, 2, 3], 'x', 0.3), liftFromSphere([-1, 0, 2], 'x', 0.3)];
    const h = findHyperplane(keys);
    expect(h?.dropped).toBe('x');
    expect(h?.value).toBeCloseTo(0.3, 14);
  });

  it('findHyperplane returns null for general keys, which go to the rotation-vector ball', () => {
    const r = rng(3);
    expect(findHyperplane([randomUnit(r), randomUnit(r), randomUnit(r)])).toBeNull();
  });
});
