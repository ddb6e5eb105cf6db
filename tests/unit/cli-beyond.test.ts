/**
 * `quatlab interpolate` with issue 15's key fields and flags: "t", "omega", "tcb"; --at, --alpha, --tcb,
 * --derivatives; the JSON "times" and null keyIndices; and every bad input of the issue's list exiting 2
 * with one stderr line naming the key and field, nothing on stdout.
 */
import { describe, expect, it } from 'vitest';
import { cli as run } from './cli-run.ts';
import { computeCurve, parseKeyFrameTextWithFields } from '../../src/lib/index.ts';

/** The CLI with `files` as its file system and empty standard input. */
const cli = (argv: string[], files: Record<string, string> = {}) => run(argv, '', files);

const keyFile = (entries: object[]) => JSON.stringify({ keys: entries });
const base = [
  { angle: 0, axis: [0, 0, 1], t: 0 },
  { angle: 1.2, axis: [0, 0, 1], t: 0.5, tcb: [0.5, -0.2, 0.1] },
  { angle: 1.0, axis: [1, 0, 0], t: 2, omega: [0.1, 0.2, 0.3] },
  { angle: 2.0, axis: [0, 1, 1], t: 3 },
];
const files = { 'k.json': keyFile(base) };

describe('key fields and flags', () => {
  it('--frames N with times: N equally spaced times in "times", keyIndices null off the samples, frames as the library computes them', async () => {
    const r = await cli(['interpolate', '--method', 'kochanek-bartels', '--frames', '7', '--keys', 'k.json'], files);
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout) as { frames: number[][]; times: number[]; keyIndices: (number | null)[] };
    expect(out.times).toEqual([0, 0.5, 1, 1.5, 2, 2.5, 3]);
    expect(out.keyIndices).toEqual([0, 1, 4, 6]);
    const f = parseKeyFrameTextWithFields(files['k.json']);
    const lib = computeCurve('kochanek-bartels', f.keys, 7, { times: f.times, tcb: f.tcb });
    expect(out.frames.flat()).toEqual(Array.from(lib.curve.frames));
    const six = JSON.parse((await cli(['interpolate', '--method', 'slerp', '--frames', '5', '--keys', 'k.json'], files)).stdout) as { keyIndices: (number | null)[] };
    expect(six.keyIndices).toEqual([0, null, null, 4]);
  });

  it('--at samples the given times; --derivatives adds angularVelocity and angularAcceleration per sample', async () => {
    const r = await cli(['interpolate', '--method', 'rotation-spline', '--at', '0.25,2,3', '--derivatives', '--keys', 'k.json'], files);
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout) as { times: number[]; angularVelocity: number[][]; angularAcceleration: number[][]; keyIndices: (number | null)[] };
    expect(out.times).toEqual([0.25, 2, 3]);
    expect(out.keyIndices).toEqual([null, null, 1, 2]);
    expect(out.angularVelocity).toHaveLength(3);
    expect(out.angularAcceleration[2]).toHaveLength(3);
  });

  it('--tcb T,C,B for keys without their own; 0,0,0 everywhere equals catmull-rom; --alpha without times', async () => {
    const plain = { 'p.json': keyFile(base.map(({ angle, axis }) => ({ angle, axis }))) };
    const kb = await cli(['interpolate', '--method', 'kochanek-bartels', '--frames', '40', '--tcb', '0,0,0', '--keys', 'p.json'], plain);
    const cr = await cli(['interpolate', '--method', 'catmull-rom', '--frames', '40', '--keys', 'p.json'], plain);
    expect(JSON.parse(kb.stdout).frames).toEqual(JSON.parse(cr.stdout).frames);
    const tense = await cli(['interpolate', '--method', 'kochanek-bartels', '--frames', '40', '--tcb', '0.8,0,0', '--keys', 'p.json'], plain);
    expect(JSON.parse(tense.stdout).frames).not.toEqual(JSON.parse(cr.stdout).frames);
    const chordal = await cli(['interpolate', '--method', 'catmull-rom', '--frames', '40', '--alpha', '1', '--keys', 'p.json'], plain);
    expect(chordal.code).toBe(0);
    expect(JSON.parse(chordal.stdout).frames).not.toEqual(JSON.parse(cr.stdout).frames);
  });

  it('spring honours a key\'s omega and puts keys at their nearest frames; CSV adds a column t', async () => {
    const r = await cli(['interpolate', '--method', 'spring', '--frames', '61', '--keys', 'k.json'], files);
    expect(r.code).toBe(0);
    expect(JSON.parse(r.stdout).keyIndices).toEqual([0, 10, 40, 60]);
    const csv = await cli(['interpolate', '--method', 'slerp', '--frames', '3', '--format', 'csv', '--keys', 'k.json'], files);
    expect(csv.stdout.split('\n')[0]).toBe('frame,t,w,x,y,z,key');
    expect(csv.stdout.split('\n')[2]!.startsWith('1,1.5,')).toBe(true);
  });

  it('--help documents the new fields and flags', async () => {
    const r = await cli(['interpolate', '--help']);
    for (const s of ['--at', '--alpha', '--tcb', '--derivatives', '"t"', '"omega"', '"tcb"', 'catmull-rom', 'kochanek-bartels', 'rotation-spline']) expect(r.stdout).toContain(s);
  });
});

describe('bad input: exit 2, one stderr line naming the key and field, nothing on stdout', () => {
  const bad: [string, string[], object[], RegExp][] = [
    ['times not strictly increasing', ['--method', 'slerp', '--frames', '9'], base.map((e, i) => (i === 2 ? { ...e, t: 0.5 } : e)), /key 2\.t .*increase strictly/],
    ['times on some keys only', ['--method', 'slerp', '--frames', '9'], base.map((e, i) => (i === 3 ? { angle: 2, axis: [0, 1, 1] } : e)), /key 3 lacks "t"/],
    ['a time that is not finite', ['--method', 'slerp', '--frames', '9'], base.map((e, i) => (i === 1 ? { ...e, t: 'NaN' } : e)), /key 1\.t is "NaN", not a finite number/],
    ['tcb not three finite numbers', ['--method', 'kochanek-bartels', '--frames', '9'], base.map((e, i) => (i === 1 ? { ...e, tcb: [1, 2] } : e)), /key 1\.tcb must be an array of 3 numbers/],
    ['omega not three finite numbers', ['--method', 'spring', '--frames', '9'], base.map((e, i) => (i === 2 ? { ...e, omega: [0, 'x', 0] } : e)), /key 2\.omega\[1\] is "x"/],
    ['an omega too large for a frame', ['--method', 'spring', '--frames', '9'], base.map((e, i) => (i === 2 ? { ...e, omega: [0, 0, 9] } : e)), /key 2\.omega: \|ω\|·Δt = .*too large for a frame/],
    ['constraints that contradict each other', ['--method', 'spring', '--frames', '4'], base.map((e, i) => (i === 1 ? { ...e, omega: [0, 0, 1] } : e)), /key 1\.omega: its constraint contradicts/],
    ['--at outside the key times', ['--method', 'slerp', '--at', '0.5,3.5'], base, /at\[1\] = 3\.5 is outside the key times \[0, 3\]/],
    ['--distribute with times', ['--method', 'slerp', '--frames', '9', '--distribute', 'uniform'], base, /--distribute does not apply when the keys carry times/],
    ['--alpha with times', ['--method', 'catmull-rom', '--frames', '9', '--alpha', '0.5'], base, /--alpha does not apply when the keys carry times/],
    ['--alpha for a method without it', ['--method', 'slerp', '--frames', '9', '--alpha', '0.5'], base, /--alpha does not apply to --method slerp/],
    ['--derivatives for a method without it', ['--method', 'squad', '--frames', '9', '--derivatives'], base, /--derivatives does not apply to --method squad/],
    ['--tcb for catmull-rom', ['--method', 'catmull-rom', '--frames', '9', '--tcb', '0,0,0'], base, /--tcb does not apply to --method catmull-rom/],
    ['--at for spring', ['--method', 'spring', '--at', '1'], base, /at: Spring is solved on equally spaced frames/],
    ['--at without key times', ['--method', 'slerp', '--at', '1'], base.map(({ angle, axis }) => ({ angle, axis })), /--at needs key times/],
    ['--tcb with two numbers', ['--method', 'kochanek-bartels', '--frames', '9', '--tcb', '1,2'], base, /--tcb 1,2: expected 3 comma-separated numbers/],
  ];
  for (const [what, args, entries, msg] of bad) {
    it(what, async () => {
      const r = await cli(['interpolate', ...args, '--keys', 'b.json'], { 'b.json': keyFile(entries) });
      expect(r.code).toBe(2);
      expect(r.stdout).toBe('');
      expect(r.stderr.trimEnd().split('\n')).toHaveLength(1);
      expect(r.stderr).toMatch(msg);
    });
  }
});
