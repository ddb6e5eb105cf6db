/** The key-frame file parser (DESIGN.md "Key-frame file"): every form, every error naming its entry. */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  InputError,
  TABLE51_ANGLE_AXIS,
  eulerToMatrix,
  fromAxisAngle,
  keyFramesToJson,
  parseKeyFrameText,
  parseKeyFrames,
  quatToMatrix,
  rotationDistance,
  type Quat,
} from '../../src/lib/index.ts';
import { fcOptions, unitQuat } from './quat-arbitraries.ts';

const TOL = 1e-12;

function errorOf(fn: () => unknown): InputError {
  try {
    fn();
  } catch (err) {
    expect(err).toBeInstanceOf(InputError);
    return err as InputError;
  }
  throw new Error('expected an InputError');
}

describe('parseKeyFrames: the forms', () => {
  it('reads the example of DESIGN.md: a quaternion, an axis-angle entry and an Euler entry', () => {
    const keys = parseKeyFrames({
      keys: [
        { w: 0.8776, x: 0.1516, y: 0.4549, z: 0 },
        { angle: 1.9, axis: [-1, 0, 0] },
        { euler: [0.1, 0.2, 0.3], order: 'xyz' },
      ],
    });
    expect(keys).toHaveLength(3);
    const n = Math.hypot(0.8776, 0.1516, 0.4549);
    expect(rotationDistance(keys[0], [0.8776 / n, 0.1516 / n, 0.4549 / n, 0])).toBeLessThanOrEqual(TOL);
    expect(rotationDistance(keys[1], [Math.cos(0.95), -Math.sin(0.95), 0, 0])).toBeLessThanOrEqual(TOL);
    const m = quatToMatrix(keys[2]);
    const ref = eulerToMatrix([0.1, 0.2, 0.3], 'xyz');
    expect(Math.max(...m.flatMap((r, i) => r.map((x, j) => Math.abs(x - ref[i][j]))))).toBeLessThanOrEqual(TOL);
  });

  it('a bare array is read like { keys }, and [w, x, y, z] arrays are quaternions', () => {
    const a = parseKeyFrames([[0, 0, 2, 0], { w: 1, x: 0, y: 0, z: 0 }]);
    expect(a).toEqual([[0, 0, 1, 0], [1, 0, 0, 0]]);
  });

  it('non-unit quaternions are normalized and keep their sign', () => {
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 1e-3, max: 1e3, noNaN: true }), (q, s) => {
        const [k] = parseKeyFrames([{ w: -s * q[0], x: -s * q[1], y: -s * q[2], z: -s * q[3] }]);
        return Math.max(...k.map((c, i) => Math.abs(c + q[i]))) <= TOL;
      }),
      fcOptions,
    );
  });

  it('an Euler entry without order uses the report’s xyz, and upper-case orders are intrinsic', () => {
    const [a, b] = parseKeyFrames([{ euler: [0.3, 0.2, 0.1] }, { euler: [0.1, 0.2, 0.3], order: 'ZYX' }]);
    // Extrinsic xyz (a1, a2, a3) is intrinsic ZYX (a3, a2, a1).
    expect(rotationDistance(a, b)).toBeLessThanOrEqual(TOL);
  });

  it('the axis need not be unit length, and a zero axis with angle 0 is the identity', () => {
    const [a, b] = parseKeyFrames([{ angle: 1, axis: [0, 0, 7] }, { angle: 0, axis: [0, 0, 0] }]);
    expect(rotationDistance(a, fromAxisAngle([0, 0, 1], 1))).toBeLessThanOrEqual(TOL);
    expect(b).toEqual([1, 0, 0, 0]);
  });

  it('reads the Table 5.1 fixture to the presets’ angle-axis values', () => {
    const keys = parseKeyFrameText(readFileSync('tests/fixtures/table51.json', 'utf8'), 'table51.json');
    expect(keys).toHaveLength(TABLE51_ANGLE_AXIS.length);
    keys.forEach((q, i) => {
      const { axis, angle } = TABLE51_ANGLE_AXIS[i];
      expect(rotationDistance(q, fromAxisAngle(axis, angle))).toBeLessThanOrEqual(TOL);
    });
  });
});

describe('parseKeyFrames: every error names the entry', () => {
  const cases: [string, unknown, RegExp][] = [
    ['not an object', 42, /^key 1 is 42, not an object/],
    ['null', null, /^key 1 is null, not an object/],
    ['a string', 'q', /^key 1 is "q", not an object/],
    ['none of the forms', { a: 1 }, /^key 1 is none of the forms.*fields: a/],
    ['an empty object', {}, /^key 1 is none of the forms/],
    ['two forms at once', { w: 1, x: 0, y: 0, z: 0, angle: 1, axis: [1, 0, 0] }, /^key 1 mixes fields/],
    ['a quaternion lacking z', { w: 1, x: 0, y: 0 }, /^key 1 lacks "z"/],
    ['a quaternion with a string', { w: 'NaN', x: 0, y: 0, z: 0 }, /^key 1\.w is "NaN", not a finite number/],
    ['a quaternion with Infinity', { w: Infinity, x: 0, y: 0, z: 0 }, /^key 1\.w is Infinity, not a finite number/],
    ['the zero quaternion', { w: 0, x: 0, y: 0, z: 0 }, /^key 1 is the zero quaternion/],
    ['the zero quaternion as an array', [0, 0, 0, 0], /^key 1 is the zero quaternion/],
    ['an array of the wrong length', [1, 0, 0], /^key 1: an array entry must be \[w, x, y, z\]/],
    ['an array with null', [1, 0, null, 0], /^key 1\[2\] is null, not a finite number/],
    ['a zero axis with a non-zero angle', { angle: 0.5, axis: [0, 0, 0] }, /^key 1 has a zero axis with the non-zero angle 0\.5/],
    ['an axis of two numbers', { angle: 0.5, axis: [1, 0] }, /^key 1\.axis must be an array of 3 numbers/],
    ['an angle that is a string', { angle: '1', axis: [1, 0, 0] }, /^key 1\.angle is "1", not a finite number/],
    ['an axis-angle lacking axis', { angle: 1 }, /^key 1 lacks "axis"/],
    ['an unknown order', { euler: [0, 0, 0], order: 'xyx2' }, /^key 1\.order is "xyx2", not an Euler order/],
    ['an order that is not a string', { euler: [0, 0, 0], order: 3 }, /^key 1\.order is 3, not an Euler order/],
    ['an order without euler', { order: 'xyz' }, /^key 1 has "order" but lacks "euler"/],
    ['Euler angles with NaN', { euler: [0, Number.NaN, 0] }, /^key 1\.euler\[1\] is NaN, not a finite number/],
    ['Euler angles of the wrong length', { euler: [0, 0] }, /^key 1\.euler must be an array of 3 numbers/],
  ];
  it.each(cases)('%s is an InputError naming key 1', (_name, bad, message) => {
    const err = errorOf(() => parseKeyFrames({ keys: [{ w: 1, x: 0, y: 0, z: 0 }, bad] }));
    expect(err.message).toMatch(message);
  });

  it('the file itself must be { keys: [...] } or an array, and not empty', () => {
    expect(errorOf(() => parseKeyFrames(3)).message).toMatch(/must be \{ "keys": \[\.\.\.\] \} or an array, got 3/);
    expect(errorOf(() => parseKeyFrames({ frames: [] })).message).toMatch(/must be \{ "keys"/);
    expect(errorOf(() => parseKeyFrames({ keys: 'x' })).message).toMatch(/"keys" must be an array/);
    expect(errorOf(() => parseKeyFrames([])).message).toMatch(/empty/);
  });
});

describe('parseKeyFrameText and keyFramesToJson', () => {
  it('malformed JSON is an InputError naming the source and the line and column', () => {
    const err = errorOf(() => parseKeyFrameText('{ "keys": [\n  { "w": 1, }\n] }', 'my.json'));
    expect(err.message).toMatch(/^my\.json: malformed JSON at line 2, column 13/);
    expect(errorOf(() => parseKeyFrameText('', 'empty.json')).message).toMatch(/^empty\.json: malformed JSON/);
  });

  it('entry errors are prefixed with the source', () => {
    expect(errorOf(() => parseKeyFrameText('[[1,0,0,0],[0,0,0,0]]', 'k.json')).message).toMatch(/^k\.json: key 1 is the zero quaternion/);
  });

  it('keyFramesToJson writes a file that reads back bit for bit', () => {
    fc.assert(
      fc.property(fc.array(unitQuat, { minLength: 1, maxLength: 6 }), (keys) => {
        const back = parseKeyFrameText(keyFramesToJson(keys));
        // Unit inputs are renormalized on reading: equal within one rounding, and the sign is kept.
        return back.every((q: Quat, i) => Math.max(...q.map((c, j) => Math.abs(c - keys[i][j]))) <= 4e-16);
      }),
      fcOptions,
    );
    const text = keyFramesToJson([[-0, 1, 0, 0]]);
    expect(text).toBe('{ "keys": [\n  { "w": 0, "x": 1, "y": 0, "z": 0 }\n] }\n');
  });

  it('keyFramesToJson refuses a non-finite component rather than writing it', () => {
    expect(() => keyFramesToJson([[Number.NaN, 0, 0, 0]])).toThrow(RangeError);
  });
});
