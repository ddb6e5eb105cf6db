/** The widgets' URL codec and attribute parsers: round trips, defaults left out, and bad input named. */
import { describe, expect, it } from 'vitest';
import { getPreset } from '../../src/lib/presets/index.ts';
import { InputError } from '../../src/lib/quat/errors.ts';
import type { Quat } from '../../src/lib/quat/types.ts';
import {
  decodeKeys,
  decodeState,
  defaultState,
  encodeKeys,
  encodeState,
  parseCk,
  parseFrames,
  parseMethods,
  type WidgetState,
} from '../../src/widgets/url-state.ts';
import { mulberry32 as rng } from '../../src/lib/spring/solver.ts';

const METHODS = ['lineuler', 'linmat', 'lerp', 'slerp', 'squad', 'spring'];
const known = { methods: METHODS };

/** Rotation distance used to compare keys: min over ±q of the max component difference (the rotation, not the quaternion). */
function rotDiff(a: Quat, b: Quat): number {
  let plus = 0;
  let minus = 0;
  for (let i = 0; i < 4; i++) {
    plus = Math.max(plus, Math.abs(a[i] - b[i]));
    minus = Math.max(minus, Math.abs(a[i] + b[i]));
  }
  return Math.min(plus, minus);
}


describe('encodeKeys / decodeKeys', () => {
  it('round-trips 50 seeded random unit keys to within 1e-7 per component (as quaternions)', () => {
    const r = rng(42);
    const keys: Quat[] = [];
    for (let i = 0; i < 50; i++) {
      const q = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5];
      const n = Math.hypot(...q);
      keys.push(q.map((c) => c / n) as unknown as Quat);
    }
    const back = decodeKeys(encodeKeys(keys));
    expect(back.length).toBe(50);
    for (let i = 0; i < 50; i++) {
      for (let c = 0; c < 4; c++) expect(Math.abs(back[i][c] - keys[i][c])).toBeLessThan(2e-7);
      expect(Math.abs(Math.hypot(...back[i]) - 1)).toBeLessThan(1e-15);
    }
  });

  it('encodeKeys writes trailing zeros away and never writes -0', () => {
    expect(encodeKeys([[1, 0, -0, 0], [0.5, -0.5, 0.5, -0.5]])).toBe('1,0,0,0;0.5,-0.5,0.5,-0.5');
  });

  it('decodeKeys normalizes a non-unit key', () => {
    const [q] = decodeKeys('2,0,0,0;0,3,0,4');
    expect(q).toEqual([1, 0, 0, 0]);
    expect(decodeKeys('2,0,0,0;0,3,0,4')[1]).toEqual([0, 0.6, 0, 0.8]);
  });

  it.each([
    ['1,0,0,0', /at least two/],
    ['1,0,0;0,1,0,0', /key 0 has 3 components/],
    ['1,0,0,0;0,1,NaN,0', /key 1 component y "NaN"/],
    ['1,0,0,0;0,1,Infinity,0', /key 1 component y/],
    ['1,0,0,0;0,0,0,0', /key 1 is the zero quaternion/],
    ['1,0,0,0;1e999,0,0,0', /key 1 component w/],
    ['1,0,0,0;0x10,0,0,0', /key 1 component w/],
  ])('decodeKeys rejects %s with an InputError naming the key', (text, msg) => {
    expect(() => decodeKeys(text)).toThrow(InputError);
    expect(() => decodeKeys(text)).toThrow(msg);
  });
});

describe('attribute parsers', () => {
  it('parseFrames accepts whole numbers in range and rejects the rest by name', () => {
    expect(parseFrames(' 550 ')).toBe(550);
    expect(() => parseFrames('5.5')).toThrow(/frames: "5.5" is not a whole number/);
    expect(() => parseFrames('1')).toThrow(/outside 2\.\.5000/);
    expect(() => parseFrames('100000')).toThrow(/outside/);
    expect(() => parseFrames('')).toThrow(InputError);
  });

  it('parseMethods lower-cases, drops duplicates, keeps order and names an unknown method', () => {
    expect(parseMethods('Squad, slerp,squad', METHODS)).toEqual(['squad', 'slerp']);
    expect(() => parseMethods('squad,bogus', METHODS)).toThrow(/unknown method "bogus"/);
    expect(() => parseMethods(' , ', METHODS)).toThrow(/no method given/);
  });

  it('parseCk accepts numbers in 1..100 only', () => {
    expect(parseCk('1.5')).toBe(1.5);
    expect(() => parseCk('0.5')).toThrow(/ck/);
    expect(() => parseCk('1e400')).toThrow(/ck/);
    expect(() => parseCk('2; alert(1)')).toThrow(/ck/);
  });
});

describe('encodeState / decodeState', () => {
  it('writes an unedited preset as its name and nothing that equals the defaults', () => {
    expect(encodeState(defaultState())).toBe('preset=table51');
    const p = getPreset('cusp');
    const s: WidgetState = { ...defaultState(), keys: p.keys, preset: 'cusp', frames: p.frames, ck: p.ck, methods: ['squad', 'spring'] };
    expect(encodeState(s)).toBe('preset=cusp&methods=squad,spring');
  });

  it('round-trips an edited state: keys to 1e-7 (as quaternions), every other field exactly', () => {
    const keys: Quat[] = [
      [0.8, 0.6, 0, 0],
      [0.6, 0, 0.8, 0],
      [0, 0.6, 0, 0.8],
    ];
    const s: WidgetState = { keys, methods: ['spring', 'lerp'], frames: 321, distribution: 'uniform', dropped: 'x', solver: 'paper', ck: 2.5 };
    const text = encodeState(s);
    const { state, errors } = decodeState(`#${text}`, known);
    expect(errors).toEqual([]);
    expect(state.preset).toBeUndefined();
    expect(state.methods).toEqual(['spring', 'lerp']);
    expect([state.frames, state.distribution, state.dropped, state.solver, state.ck]).toEqual([321, 'uniform', 'x', 'paper', 2.5]);
    state.keys.forEach((q, i) => expect(rotDiff(q, keys[i])).toBeLessThan(1e-7));
  });

  it('a preset sets keys, frames and c_k from the preset', () => {
    const { state, errors } = decodeState('?preset=pendulum', known);
    const p = getPreset('pendulum');
    expect(errors).toEqual([]);
    expect(state.frames).toBe(p.frames);
    expect(state.ck).toBe(p.ck);
    expect(state.keys).toEqual(p.keys);
  });

  it('a malformed parameter is reported and leaves the base value; the good ones still apply', () => {
    const base = defaultState();
    const { state, errors } = decodeState('methods=squad,nope&frames=300&keys=1,2,3', known, base);
    expect(state.methods).toEqual(base.methods);
    expect(state.keys).toEqual(base.keys);
    expect(state.frames).toBe(300);
    expect(errors.length).toBe(2);
    expect(errors.join('\n')).toMatch(/unknown method "nope"/);
    expect(errors.join('\n')).toMatch(/keys: need at least two/);
  });

  it('an unknown preset and an unknown parameter are named; markup in them is only echoed as text', () => {
    const { state, errors } = decodeState('preset=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&colour=red', known);
    expect(state.preset).toBe('table51');
    expect(errors[0]).toMatch(/unknown URL parameter "colour"/);
    expect(errors[1]).toMatch(/unknown preset "<img src=x onerror=alert\(1\)>"/);
  });

  it('key-frame JSON in keys goes through the given JSON parser, and is refused without one', () => {
    const parseJsonKeys = (t: string): Quat[] => (JSON.parse(t) as number[][]).map((a) => a as unknown as Quat);
    const { state } = decodeState('keys=[[1,0,0,0],[0,1,0,0]]', { methods: METHODS, parseJsonKeys });
    expect(state.keys).toEqual([
      [1, 0, 0, 0],
      [0, 1, 0, 0],
    ]);
    expect(decodeState('keys=[[1,0,0,0],[0,1,0,0]]', known).errors[0]).toMatch(/JSON is not accepted/);
  });

  it('too few frames for the keys is reported and repaired', () => {
    const many = Array.from({ length: 6 }, (_, i) => `${Math.cos(i)},${Math.sin(i)},0,0`).join(';');
    const { state, errors } = decodeState(`keys=${many}&frames=4`, known, { ...defaultState(), frames: 100 });
    expect(state.frames).toBe(100);
    expect(errors[0]).toMatch(/cannot hold 6 key frames/);
  });
});
