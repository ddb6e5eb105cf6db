/**
 * Interoperability with three.js and gl-matrix (issue 14), checked by running them: xyzw layouts, flat
 * curves for AnimationClip tracks, column-major matrices, Euler order names, and the calls users of those
 * libraries look for (setFromUnitVectors, angleTo, rotateTowards, rotateX/Y/Z), plus the rotation power,
 * approximate equality by angle and seeded random rotations.
 */
import fc from 'fast-check';
import { mat4, quat as glq } from 'gl-matrix';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import {
  angleBetween, angleTo, approxEqualRotation, compose, EULER_ORDERS, eulerToQuat, framesFromXYZW, framesToXYZW, fromAxisAngle, fromThreeEuler,
  fromUnitVectors, fromXYZW, InputError, matrixFromColumnMajor, matrixToColumnMajor, matrixToQuat, mul, pow, quatToEuler, quatToMatrix,
  quatToMatrix3ColumnMajor, quatToMatrix4, randomRotation, randomRotations, rotate, rotateTowards, rotateX, rotateY, rotateZ, rotationPower,
  rotationTo, sameRotation, sampleCurve, toAxisAngle, toThreeEuler, toXYZW, mulberry32, type EulerOrder, type Quat, type Vec3,
} from '../../src/lib/index.ts';
import { maxDiff, SEED, unitQuat, vec3 } from './quat-arbitraries.ts';

const runs = { seed: SEED, numRuns: 100 } as const;
const toThree = (q: Quat): THREE.Quaternion => new THREE.Quaternion().fromArray(toXYZW(q));
const fromThree = (q: THREE.Quaternion): Quat => fromXYZW(q.toArray());
const TAIT_BRYAN = EULER_ORDERS.filter((o) => o[0]!.toLowerCase() !== o[2]!.toLowerCase());
const angles = fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -1.5, max: 1.5, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }));
const nonZero = vec3.filter((v) => Math.hypot(...v) > 1e-6 && Math.hypot(...v) < 1e6);

describe('layouts: xyzw, flat curves, column-major matrices', () => {
  it('toXYZW / fromXYZW round trip and agree with THREE.Quaternion and a gl-matrix quat (same rotation of a vector)', () => {
    fc.assert(fc.property(unitQuat, vec3.filter((v) => Math.hypot(...v) < 1e3), (q, v) => {
      expect(fromXYZW(toXYZW(q))).toEqual(q);
      const t = new THREE.Vector3(...v).applyQuaternion(toThree(q));
      expect(maxDiff(t.toArray(), rotate(q, v))).toBeLessThan(1e-12 * (1 + Math.hypot(...v)));
      const g = glq.fromValues(...toXYZW(q)); // a Float32Array
      expect(maxDiff(fromXYZW(Array.from(g)), q)).toBeLessThan(1e-7);
    }), runs);
    expect(fromXYZW([9, 9, 9, 0.5, 0.5, 0.5, 0.5], 3)).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(fromXYZW([9, 9, 9, 0, 0, 0, 1], 3)).toEqual([1, 0, 0, 0]);
    expect(() => fromXYZW([0, 0, 1])).toThrow(InputError);
  });

  it('framesToXYZW gives a Float32Array that THREE.Quaternion.fromArray reads frame by frame, and framesFromXYZW inverts it', () => {
    const curve = sampleCurve('slerp', [[1, 0, 0, 0], fromAxisAngle([1, 2, 3], 2)], 12);
    const v = framesToXYZW(curve.frames);
    expect(v).toBeInstanceOf(Float32Array);
    for (let i = 0; i < 12; i++) {
      const f: Quat = [curve.frames[4 * i]!, curve.frames[4 * i + 1]!, curve.frames[4 * i + 2]!, curve.frames[4 * i + 3]!];
      expect(maxDiff(fromThree(new THREE.Quaternion().fromArray(v, 4 * i)), f)).toBeLessThan(1e-7);
    }
    const exact = framesToXYZW(curve.frames, Float64Array);
    expect(Array.from(framesFromXYZW(exact))).toEqual(Array.from(curve.frames));
    // A QuaternionKeyframeTrack over these values plays the curve: at a key time it is that frame.
    const track = new THREE.QuaternionKeyframeTrack('.quaternion', Array.from({ length: 12 }, (_, i) => i), v);
    // createInterpolant is public three.js API (KeyframeTrack) that @types/three leaves out.
    const out = (track as unknown as { createInterpolant(): { evaluate(t: number): ArrayLike<number> } }).createInterpolant().evaluate(5);
    expect(maxDiff(fromXYZW(Array.from(out)), Array.from(curve.frames.subarray(20, 24)))).toBeLessThan(1e-7);
  });

  it('quatToMatrix4 is THREE.Matrix4.makeRotationFromQuaternion and gl-matrix mat4.fromQuat; the 3×3 form is Matrix3.setFromMatrix4', () => {
    fc.assert(fc.property(unitQuat, (q) => {
      const m4 = quatToMatrix4(q);
      expect(maxDiff(new THREE.Matrix4().makeRotationFromQuaternion(toThree(q)).elements, m4)).toBeLessThan(4e-15);
      expect(maxDiff(Array.from(mat4.fromQuat(mat4.create(), glq.fromValues(...toXYZW(q)))), m4)).toBeLessThan(1e-6); // Float32
      const m3 = new THREE.Matrix3().setFromMatrix4(new THREE.Matrix4().fromArray(m4));
      expect(maxDiff(m3.elements, quatToMatrix3ColumnMajor(q))).toBeLessThan(1e-15);
    }), runs);
  });

  it('matrixFromColumnMajor reads three\'s Matrix4.elements (translation ignored) and matrixToQuat gives the rotation back', () => {
    fc.assert(fc.property(unitQuat, vec3, (q, t) => {
      const m = new THREE.Matrix4().compose(new THREE.Vector3(...t), toThree(q), new THREE.Vector3(1, 1, 1));
      const back = matrixToQuat(matrixFromColumnMajor(m.elements));
      expect(sameRotation(back, q, 1e-12)).toBe(true);
      expect(maxDiff(matrixToColumnMajor(quatToMatrix(q)), quatToMatrix3ColumnMajor(q))).toBe(0);
    }), runs);
    const projective = new THREE.Matrix4().makePerspective(-1, 1, 1, -1, 1, 10).elements;
    expect(() => matrixFromColumnMajor(projective)).toThrow(/not \[0, 0, 0, 1\]/);
    expect(() => matrixFromColumnMajor([1, 0, 0, 1])).toThrow(/9 \(3×3\) or 16 \(4×4\)/);
  });
});

describe('Euler orders against three.js (run here) and gl-matrix', () => {
  for (const order of TAIT_BRYAN) {
    it(`${order} = three's "${toThreeEuler([0, 0, 0], order).order}" with x, y, z the angles about those axes, and gl-matrix's lower-case name in degrees`, () => {
      fc.assert(fc.property(angles, (a) => {
        const q = eulerToQuat(a, order);
        const e = toThreeEuler(a, order);
        const t = fromThree(new THREE.Quaternion().setFromEuler(new THREE.Euler(e.x, e.y, e.z, e.order)));
        expect(sameRotation(q, t, 1e-14)).toBe(true);
        const deg = 180 / Math.PI;
        const g = glq.fromEuler(glq.create(), e.x * deg, e.y * deg, e.z * deg, e.order.toLowerCase() as 'xyz');
        expect(sameRotation(q, fromXYZW(Array.from(g)), 1e-6)).toBe(true); // gl-matrix's quat is a Float32Array
        // three's Euler read back from the rotation, into quatlab's order of the same name or its extrinsic reverse.
        const te = new THREE.Euler().setFromQuaternion(toThree(q), e.order);
        const back = fromThreeEuler({ x: te.x, y: te.y, z: te.z, order: e.order }, order);
        expect(sameRotation(eulerToQuat(back.angles, back.order), q, 1e-12)).toBe(true);
      }), { seed: SEED, numRuns: 100 });
    });
  }

  it('the report\'s extrinsic xyz is three\'s ZYX, and proper Euler orders have no three.js name', () => {
    expect(toThreeEuler([0.1, 0.2, 0.3], 'xyz')).toEqual({ x: 0.1, y: 0.2, z: 0.3, order: 'ZYX' });
    expect(toThreeEuler([0.1, 0.2, 0.3], 'XYZ')).toEqual({ x: 0.1, y: 0.2, z: 0.3, order: 'XYZ' });
    expect(toThreeEuler([0.1, 0.2, 0.3], 'zxy')).toEqual({ x: 0.2, y: 0.3, z: 0.1, order: 'YXZ' });
    expect(() => toThreeEuler([0, 0, 0], 'zxz')).toThrow(/repeats an axis/);
    expect(() => fromThreeEuler({ x: 0, y: 0, z: 0, order: 'XYZ' }, 'xyz')).toThrow(/"XYZ" or "zyx"/);
  });
});

describe('the calls three.js and gl-matrix users look for', () => {
  it('fromUnitVectors (= rotationTo) turns from onto to like three\'s setFromUnitVectors, the shortest way', () => {
    expect(rotationTo).toBe(fromUnitVectors);
    fc.assert(fc.property(nonZero, nonZero, (a, b) => {
      const q = fromUnitVectors(a, b);
      const r = rotate(q, a);
      const nb = Math.hypot(...b);
      const na = Math.hypot(...a);
      expect(maxDiff(r.map((v) => v / na), b.map((v) => v / nb))).toBeLessThan(1e-12);
      const ua = new THREE.Vector3(...a).normalize();
      const ub = new THREE.Vector3(...b).normalize();
      const t = fromThree(new THREE.Quaternion().setFromUnitVectors(ua, ub));
      if (ua.dot(ub) > -0.999) expect(sameRotation(q, t, 1e-9)).toBe(true);
      expect(q[0]).toBeGreaterThanOrEqual(0);
    }), runs);
    for (const v of [[1, 0, 0], [0, 2, 0], [0, 0, -3], [1, 2, 3]] as Vec3[]) {
      const q = fromUnitVectors(v, [-v[0], -v[1], -v[2]]);
      expect(toAxisAngle(q).angle).toBeCloseTo(Math.PI, 14);
      expect(maxDiff(rotate(q, v), [-v[0], -v[1], -v[2]])).toBeLessThan(1e-14);
    }
  });

  it('angleBetween (= angleTo) is three\'s angleTo (to acos\'s 1e-7) and the full angle: twice the half angle of cor. 4', () => {
    expect(angleTo).toBe(angleBetween);
    fc.assert(fc.property(unitQuat, unitQuat, (p, q) => {
      expect(Math.abs(angleBetween(p, q) - toThree(p).angleTo(toThree(q)))).toBeLessThan(1e-7);
      expect(angleBetween(p, q)).toBeCloseTo(toAxisAngle(mul([p[0], -p[1], -p[2], -p[3]], q)).angle, 12);
    }), runs);
    expect(angleBetween([1, 0, 0, 0], fromAxisAngle([0, 1, 0], 1e-9))).toBeCloseTo(1e-9, 22);
  });

  it('rotateTowards moves by at most step radians, the short way, and lands on the target like three\'s', () => {
    fc.assert(fc.property(unitQuat, unitQuat, fc.double({ min: 0, max: 4, noNaN: true }), (p, q, step) => {
      const r = rotateTowards(p, q, step);
      const total = angleBetween(p, q);
      expect(Math.abs(Math.hypot(...r) - 1)).toBeLessThan(1e-15);
      expect(angleBetween(p, r)).toBeCloseTo(Math.min(step, total), 9);
      expect(angleBetween(r, q)).toBeCloseTo(Math.max(0, total - step), 9);
      const t = fromThree(toThree(p).rotateTowards(toThree(q), step));
      expect(angleBetween(r, t)).toBeLessThan(1e-6);
    }), runs);
  });

  it('rotateX/Y/Z turn about the body axes: q·R_axis(a), as gl-matrix\'s quat.rotateX/Y/Z', () => {
    const glRot = { x: glq.rotateX, y: glq.rotateY, z: glq.rotateZ };
    const ours = { x: rotateX, y: rotateY, z: rotateZ };
    const axes = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] } as const;
    fc.assert(fc.property(unitQuat, fc.double({ min: -7, max: 7, noNaN: true }), fc.constantFrom('x', 'y', 'z'), (q, a, k) => {
      const r = ours[k](q, a);
      expect(sameRotation(r, mul(q, fromAxisAngle(axes[k], a)), 1e-15)).toBe(true);
      expect(sameRotation(r, fromXYZW(Array.from(glRot[k](glq.create(), glq.fromValues(...toXYZW(q)), a))), 1e-6)).toBe(true);
    }), runs);
  });
});

describe('rotation power, approximate equality by angle, random rotations', () => {
  it('pow takes the long way for w < 0 and rotationPower the short way: a 270° turn to the ½ is 135° and −45° (as 45° the other way)', () => {
    const q = fromAxisAngle([0, 0, 1], 1.5 * Math.PI); // w = cos 135° < 0
    expect(q[0]).toBeLessThan(0);
    expect(toAxisAngle(pow(q, 0.5)).angle).toBeCloseTo(0.75 * Math.PI, 14);
    expect(toAxisAngle(rotationPower(q, 0.5)).angle).toBeCloseTo(0.25 * Math.PI, 14);
    fc.assert(fc.property(unitQuat, fc.double({ min: -3, max: 3, noNaN: true }), (p, t) => {
      const r = rotationPower(p, t);
      const theta = angleBetween([1, 0, 0, 0], p);
      // The angle is |t| θ reduced into [0, π] (2π-periodic, symmetric).
      const expected = Math.abs(((((Math.abs(t) * theta) % (2 * Math.PI)) + Math.PI) % (2 * Math.PI)) - Math.PI);
      expect(Math.abs(angleBetween([1, 0, 0, 0], r) - expected)).toBeLessThan(1e-9);
      expect(sameRotation(rotationPower(p, 2), compose(p, p), 1e-12)).toBe(true);
      expect(sameRotation(rotationPower(p, -1), [p[0], -p[1], -p[2], -p[3]], 1e-12)).toBe(true);
    }), runs);
  });

  it('approxEqualRotation compares the full angle with its tolerance in radians, and q ≡ −q', () => {
    const p = fromAxisAngle([1, 2, 3], 0.7);
    const q = compose(p, fromAxisAngle([0, 1, 0], 1e-6));
    expect(approxEqualRotation(p, q, 2e-6)).toBe(true);
    expect(approxEqualRotation(p, q, 5e-7)).toBe(false);
    expect(approxEqualRotation(p, [-p[0], -p[1], -p[2], -p[3]])).toBe(true);
  });

  it('randomRotation is seeded, unit, and uniform on SO(3): E[w²] = 1/4 and E[angle] = π/2 + 2/π over 20 000 draws', () => {
    expect(randomRotation(7)).toEqual(randomRotation(7));
    expect(randomRotations(3, 7)[0]).toEqual(randomRotation(mulberry32(7)));
    const qs = randomRotations(20_000, 11);
    let w2 = 0;
    let angle = 0;
    for (const q of qs) {
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
      w2 += q[0] * q[0];
      angle += angleBetween([1, 0, 0, 0], q);
    }
    // Standard errors: √(1/16 / n) = 0.0018 and ≈ 0.0057; the bounds are about 5 of them.
    expect(Math.abs(w2 / qs.length - 0.25)).toBeLessThan(0.01);
    expect(Math.abs(angle / qs.length - (Math.PI / 2 + 2 / Math.PI))).toBeLessThan(0.03);
  });

  it('quatToEuler of three\'s own Euler round trip uses the same angles (XYZ)', () => {
    const e = new THREE.Euler(0.3, -0.4, 0.5, 'XYZ');
    const q = fromThree(new THREE.Quaternion().setFromEuler(e));
    expect(maxDiff(quatToEuler(q, 'XYZ' as EulerOrder), [0.3, -0.4, 0.5])).toBeLessThan(1e-14);
  });
});
