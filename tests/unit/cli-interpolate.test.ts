/** The command line's `interpolate` (DESIGN.md "Command line"): output formats, options, exit codes and bad input. */
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { cli } from './cli-run.ts';
import { INTERP_METHODS, MAX_FRAMES, energy, getPreset, sampleCurve } from '../../src/lib/index.ts';

interface Output {
  method: string;
  frames: number[][];
  keyIndices: number[];
  energy: number | null;
  iterations: number;
  ms: number;
}

/** The numbers of a Float64Array as the CLI prints them: full precision, −0 as 0. */
const printed = (a: Float64Array) => Array.from(a, (v) => (v === 0 ? 0 : v));

const table51 = readFileSync(new URL('../fixtures/table51.json', import.meta.url), 'utf8');

describe('quatlab interpolate', () => {
  it('done-when: --method squad --frames 550 --keys table51.json prints 550 unit quaternions whose key frames sit at keyIndices', async () => {
    const r = await cli(['interpolate', '--method', 'squad', '--frames', '550', '--keys', 'table51.json'], '', { 'table51.json': table51 });
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout) as Output;
    expect(out.method).toBe('squad');
    expect(out.frames.length).toBe(550);
    for (const q of out.frames) expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
    const keys = getPreset('table51').keys;
    expect(out.keyIndices.length).toBe(keys.length);
    // The fixture holds the report's angle–axis entries; the keys sit at their frames as the same rotations.
    out.keyIndices.forEach((f, k) => {
      const q = out.frames[f]!;
      const key = keys[k]!;
      const d = Math.min(Math.max(...q.map((c, j) => Math.abs(c - key[j]!))), Math.max(...q.map((c, j) => Math.abs(c + key[j]!))));
      expect(d).toBeLessThan(1e-15);
    });
    expect(out.iterations).toBe(0);
    expect(out.ms).toBeGreaterThanOrEqual(0);
  });

  it('reports energy as eq. 6.23 with l = 1 on the printed frames, which equal the library sampler bit for bit', async () => {
    for (const method of INTERP_METHODS) {
      const r = await cli(['interpolate', '--method', method, '--frames', '120', '--preset', 'table51']);
      expect(r.code).toBe(0);
      const out = JSON.parse(r.stdout) as Output;
      const c = sampleCurve(method, getPreset('table51').keys, 120);
      expect(out.frames.flat()).toEqual(printed(c.frames));
      expect(out.keyIndices).toEqual(Array.from(c.keyIndices));
      expect(out.energy).toBe(energy(c.frames, { l: 'one' }));
    }
  });

  it('passes --distribute, --align, --order, --squad-ends, --omega0/--omega1 and --hermite to the sampler', async () => {
    const keys = getPreset('table51').keys;
    const cases: [string[], Parameters<typeof sampleCurve>][] = [
      [['--method', 'slerp', '--distribute', 'uniform'], ['slerp', keys, 60, { distribute: 'uniform' }]],
      [['--method', 'slerp', '--align', 'off'], ['slerp', keys, 60, { align: false }]],
      [['--method', 'lineuler', '--order', 'ZYX'], ['lineuler', keys, 60, { order: 'ZYX' }]],
      [['--method', 'squad', '--squad-ends', 'phantom'], ['squad', keys, 60, { squadEnds: 'phantom' }]],
      [['--method', 'hermite', '--omega0', '1,0,-0.5', '--omega1', '0,2,0', '--hermite', 'naive'], ['hermite', keys, 60, { omega0: [1, 0, -0.5], omega1: [0, 2, 0], hermite: 'naive' }]],
    ];
    for (const [args, call] of cases) {
      const r = await cli(['interpolate', ...args, '--frames', '60', '--preset', 'table51']);
      expect(r.stderr).toBe('');
      expect((JSON.parse(r.stdout) as Output).frames.flat()).toEqual(printed(sampleCurve(...call).frames));
    }
  });

  it('prints CSV with the header frame,w,x,y,z,key and the key index on key frames only', async () => {
    const r = await cli(['interpolate', '--method', 'slerp', '--frames', '12', '--preset', 'table51', '--format', 'csv']);
    expect(r.code).toBe(0);
    const lines = r.stdout.trim().split('\n');
    expect(lines[0]).toBe('frame,w,x,y,z,key');
    expect(lines.length).toBe(13);
    const c = sampleCurve('slerp', getPreset('table51').keys, 12);
    const keyed = lines.slice(1).map((l) => l.split(',')).filter((f) => f[5] !== '');
    expect(keyed.map((f) => Number(f[0]))).toEqual(Array.from(c.keyIndices));
    expect(keyed.map((f) => Number(f[5]))).toEqual([0, 1, 2, 3, 4, 5]);
    expect(lines.slice(1).map((l) => l.split(',').slice(1, 5).map(Number)).flat()).toEqual(printed(c.frames));
  });

  it('reads keys from stdin with --keys -', async () => {
    const r = await cli(['interpolate', '--method', 'nlerp', '--frames', '5', '--keys', '-'], '[{"w":1,"x":0,"y":0,"z":0},{"angle":1,"axis":[0,0,2]}]');
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout) as Output;
    expect(out.frames[4]![3]).toBeCloseTo(Math.sin(0.5), 15);
  });

  it('gives energy null when a raw Lerp frame is the zero quaternion (antipodal keys, alignment off)', async () => {
    const r = await cli(['interpolate', '--method', 'lerp', '--frames', '3', '--align', 'off', '--keys', '-'], '[[1,0,0,0],[-1,0,0,0]]');
    expect(r.code).toBe(0);
    expect((JSON.parse(r.stdout) as Output).energy).toBeNull();
  });

  const bad: [string, string[], string, RegExp][] = [
    ['fewer than two keys', ['--method', 'slerp', '--frames', '5', '--keys', '-'], '[[1,0,0,0]]', /at least two key frames, got 1/],
    ['N smaller than the number of keys', ['--method', 'slerp', '--frames', '3', '--preset', 'table51'], '', /3 is fewer than the 6 key frames/],
    ['N above the cap', ['--method', 'slerp', '--frames', String(MAX_FRAMES + 1), '--preset', 'table51'], '', /exceeds the cap of 1000000/],
    ['N not a whole number', ['--method', 'slerp', '--frames', '1e3', '--preset', 'table51'], '', /--frames 1e3: expected a whole number/],
    ['an unknown method', ['--method', 'cubic', '--frames', '10', '--preset', 'table51'], '', /unknown method "cubic" \(one of lineuler, /],
    ['an unknown preset', ['--method', 'slerp', '--frames', '10', '--preset', 'nope'], '', /unknown preset "nope"/],
    ['an unknown option', ['--method', 'slerp', '--frames', '10', '--preset', 'table51', '--speed', '2'], '', /unknown option --speed/],
    ['an option of another method', ['--method', 'slerp', '--frames', '10', '--preset', 'table51', '--squad-ends', 'clamp'], '', /--squad-ends does not apply to --method slerp/],
    ['a bad distribution', ['--method', 'slerp', '--frames', '10', '--preset', 'table51', '--distribute', 'arc'], '', /--distribute arc: expected one of angle, uniform/],
    ['a bad --align', ['--method', 'slerp', '--frames', '10', '--preset', 'table51', '--align', 'yes'], '', /--align yes: expected one of on, off/],
    ['a bad format', ['--method', 'slerp', '--frames', '10', '--preset', 'table51', '--format', 'xml'], '', /--format xml/],
    ['a bad Euler order', ['--method', 'lineuler', '--frames', '10', '--preset', 'table51', '--order', 'xxy'], '', /--order xxy/],
    ['a bad omega', ['--method', 'hermite', '--frames', '10', '--preset', 'table51', '--omega0', '1,x,2'], '', /--omega0 component 1/],
    ['both --keys and --preset', ['--method', 'slerp', '--frames', '10', '--preset', 'table51', '--keys', '-'], '', /exactly one of --keys/],
    ['a missing key file', ['--method', 'slerp', '--frames', '10', '--keys', 'none.json'], '', /cannot read none.json/],
    ['a zero quaternion key', ['--method', 'slerp', '--frames', '10', '--keys', '-'], '[[1,0,0,0],[0,0,0,0]]', /1/],
    ['malformed JSON', ['--method', 'slerp', '--frames', '10', '--keys', '-'], '[[1,0,0,0],', /malformed JSON/],
  ];
  for (const [what, args, stdin, message] of bad) {
    it(`exits 2 with one line on stderr and nothing on stdout for ${what}`, async () => {
      const r = await cli(['interpolate', ...args], stdin);
      expect(r.code).toBe(2);
      expect(r.stdout).toBe('');
      expect(r.stderr.split('\n').filter(Boolean).length).toBe(1);
      expect(r.stderr).toMatch(message);
    });
  }

  it('prints its usage with --help, listing every method', async () => {
    const r = await cli(['interpolate', '--help']);
    expect(r.code).toBe(0);
    for (const m of INTERP_METHODS) expect(r.stdout).toContain(m);
  });

  it('runs as a real process through npm run cli (the done-when command)', () => {
    const p = spawnSync('npx', ['tsx', 'src/cli/main.ts', 'interpolate', '--method', 'squad', '--frames', '550', '--keys', 'table51.json'], { encoding: 'utf8' });
    expect(p.status).toBe(0);
    const out = JSON.parse(p.stdout) as Output;
    expect(out.frames.length).toBe(550);
    expect(out.keyIndices[out.keyIndices.length - 1]).toBe(549);
  }, 30000);
});
