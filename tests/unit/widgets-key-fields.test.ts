/**
 * The widgets' per-key fields (times, ω, TCB) and the ω arrows: bad fields are InputErrors naming key and
 * field; fields follow their keys through add, delete and reorder; the sphere arrow is the key's
 * velocity ½ω·q projected, and dragging its tip gives back the ω it was drawn from.
 */
import { describe, expect, it } from 'vitest';
import { mul } from '../../src/lib/quat/algebra.ts';
import { InputError } from '../../src/lib/quat/errors.ts';
import { fromAxisAngle } from '../../src/lib/quat/rotation.ts';
import type { Quat, Vec3 } from '../../src/lib/quat/types.ts';
import { checkKeyFields, type KeyFields, deleteKeyFields, insertKeyFields, parseTriple, swapKeyFields, withKeyField } from '../../src/widgets/key-fields.ts';
import { frameStep, frameTime, keyTimes, meanKeyInterval, nearestFrame, omegaFromSphereTip, sphereArrow } from '../../src/widgets/omega.ts';
import { decodeState, defaultState, encodeState, type Dropped } from '../../src/widgets/url-state.ts';
import { createEngine } from '../../src/widgets/engine.ts';
import { METHODS } from '../../src/lib/methods.ts';
import { keyFramesWithFieldsJson } from '../../src/widgets/key-fields.ts';
import { parseKeyFrameTextWithFields } from '../../src/lib/quat/keyframes.ts';

const TOL = 1e-12;

describe('checkKeyFields', () => {
  it('accepts strictly increasing finite times and finite triples', () => {
    expect(() => checkKeyFields({ times: [0, 0.5, 2], omega: [null, [0, 1, 0], null], tcb: [[0.5, 0, -0.2], null, null] }, 3)).not.toThrow();
  });
  it.each<[KeyFields, number, RegExp]>([
    [{ times: [0, 1] }, 3, /2 times for 3 keys/],
    [{ times: [0, 1, 1] }, 3, /key 2\.t is 1, not above key 1\.t/],
    [{ times: [0, Number.NaN, 2] }, 3, /key 1\.t is NaN, not a finite number/],
    [{ omega: [null, [0, Number.POSITIVE_INFINITY, 0], null] }, 3, /key 1\.omega\[1\] is Infinity, not a finite number/],
    [{ tcb: [null, null, [1, 2] as unknown as [number, number, number]] }, 3, /key 2\.tcb must be an array of 3 numbers/],
  ])('rejects %j for %i keys with an InputError naming key and field', (f, n, re) => {
    expect(() => checkKeyFields(f, n)).toThrow(InputError);
    expect(() => checkKeyFields(f, n)).toThrow(re);
  });
});

describe('fields follow their keys', () => {
  const f = { times: [0, 2, 6], omega: [[1, 0, 0] as Vec3, null, null], tcb: [null, [0.5, 0, 0] as const, null] };
  it('insertKeyFields puts a new key halfway in time, without ω or TCB', () => {
    const g = insertKeyFields(f, 1, 3);
    expect(g.times).toEqual([0, 1, 2, 6]);
    expect(g.omega).toEqual([[1, 0, 0], null, null, null]);
    expect(g.tcb).toEqual([null, null, [0.5, 0, 0], null]);
    expect(insertKeyFields(f, 3, 3).times).toEqual([0, 2, 6, 9]);
  });
  it('deleteKeyFields drops the key, and an all-empty ω list', () => {
    const g = deleteKeyFields(f, 0);
    expect(g.times).toEqual([2, 6]);
    expect(g.omega).toBeUndefined();
    expect(g.tcb).toEqual([[0.5, 0, 0], null]);
  });
  it('swapKeyFields moves ω and TCB with the keys and leaves the times in place', () => {
    const g = swapKeyFields(f, 0, 1);
    expect(g.times).toEqual([0, 2, 6]);
    expect(g.omega).toEqual([null, [1, 0, 0], null]);
    expect(g.tcb).toEqual([[0.5, 0, 0], null, null]);
  });
  it('withKeyField sets one entry and forgets the list when it empties', () => {
    expect(withKeyField(undefined, 'omega', 1, [0, 0, 2], 3)).toEqual({ omega: [null, [0, 0, 2], null] });
    expect(withKeyField({ omega: [null, [0, 0, 2], null] }, 'omega', 1, null, 3)).toBeUndefined();
  });
});

describe('parseTriple', () => {
  it('reads "x, y, z" with commas or spaces', () => {
    expect(parseTriple(' 0.1, -2e-1  3 ', 'w')).toEqual([0.1, -0.2, 3]);
  });
  it.each(['1, 2', '1, 2, NaN', '1, x, 3', '1, 2, 3, 4'])('rejects "%s" with an InputError', (t) => {
    expect(() => parseTriple(t, 'key 1: "omega"')).toThrow(/key 1: "omega"/);
  });
});

describe('time of frames', () => {
  const s = { ...defaultState(), frames: 11, fields: { times: [1, 2, 6] } };
  it('frames sample N equally spaced times from the first key to the last, ends included', () => {
    expect(frameStep(s)).toBeCloseTo(0.5, 15);
    expect(frameTime(s, 0)).toBe(1);
    expect(frameTime(s, 10)).toBeCloseTo(6, 15);
    expect(nearestFrame(s, 2)).toBe(2);
    expect(nearestFrame(s, 99)).toBe(10);
  });
  it('without times a frame is one unit of time and the keys sit at their frames', () => {
    const u = { ...defaultState(), frames: 11 };
    expect(frameStep(u)).toBe(1);
    expect(keyTimes({ ...u, keys: u.keys.slice(0, 3) }, [0, 4, 10])).toEqual([0, 4, 10]);
    expect(meanKeyInterval([0, 4, 10])).toBe(5);
  });
});

describe('ω arrows', () => {
  const q: Quat = mul(fromAxisAngle([0, 0, 1], 0.7), fromAxisAngle([1, 0, 0], 0.4));
  it('the object arrow is ω itself; the sphere arrow is τ·½ω·q projected (the derivative of exp(ωt/2)q at t = 0)', () => {
    const w: Vec3 = [0.3, -0.2, 0.5];
    const h = 1e-6;
    const ahead = mul(fromAxisAngle([w[0], w[1], w[2]], Math.hypot(...w) * h), q);
    const a = sphereArrow(q, w, 2, 'w', 1);
    // Dropping w keeps x, y, z.
    const rate = [1, 2, 3].map((k) => (ahead[k] - q[k]) / h);
    a.vector.forEach((v, i) => expect(v).toBeCloseTo(2 * rate[i], 5));
    expect(a.origin).toEqual([q[1], q[2], q[3]]);
  });
  it.each<[Dropped, 1 | -1]>([
    ['z', 1],
    ['w', -1],
    ['x', 1],
  ])('dragging the sphere tip (dropped %s, sign %i) back where it was drawn gives the same ω', (dropped, sign) => {
    const w: Vec3 = [0.3, -0.2, 0.5];
    const a = sphereArrow(q, w, 3, dropped, sign);
    const tip: Vec3 = [a.origin[0] + a.vector[0], a.origin[1] + a.vector[1], a.origin[2] + a.vector[2]];
    const back = omegaFromSphereTip(q, tip, 3, dropped, sign, w);
    back.forEach((v, i) => expect(Math.abs(v - w[i])).toBeLessThan(TOL));
  });
});

describe('key fields in files and links', () => {
  const keys: Quat[] = [fromAxisAngle([1, 0, 0], 0), fromAxisAngle([0, 1, 0], 1.2), fromAxisAngle([1, 1, 0], 1.8)];
  const fields = { times: [0, 0.5, 2.25], omega: [null, [0, 0.6, -0.1] as Vec3, null], tcb: [null, null, [0.5, -0.25, 1] as const] };
  it('keyFramesWithFieldsJson reads back through the library parser with the same keys and fields', () => {
    const r = parseKeyFrameTextWithFields(keyFramesWithFieldsJson(keys, fields));
    expect(r.times).toEqual(fields.times);
    expect(r.omega).toEqual(fields.omega);
    expect(r.tcb).toEqual(fields.tcb);
    // The parser normalizes again: a unit key may move by an ulp.
    r.keys.forEach((q, i) => q.forEach((c, j) => expect(Math.abs(c - keys[i][j])).toBeLessThan(1e-15)));
  });
  it('a link of a state with fields restores the fields (numbers rounded to 7 decimals)', () => {
    const state = { ...defaultState(), keys, preset: undefined, fields };
    const engine = createEngine();
    const { state: back, errors } = decodeState(encodeState(state), { methods: METHODS, parseJsonKeys: (t) => engine.parseKeyFields(t, 'URL keys') });
    expect(errors).toEqual([]);
    expect(back.fields).toEqual(fields);
    back.keys.forEach((q, i) => q.forEach((c, j) => expect(Math.abs(c - keys[i][j])).toBeLessThan(1e-7)));
  });
});
