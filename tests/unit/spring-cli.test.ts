/** `interpolate --method spring` (issue 4): both solvers, their options, the JSON fields, and bad options. */
import { describe, expect, it } from 'vitest';
import { cli } from './cli-run.ts';
import { energy, getPreset, spring } from '../../src/lib/index.ts';

describe('interpolate --method spring', () => {
  it('prints the fast solver\u2019s unit frames with energy = eq. 6.23 (l = 1, c_k = 1) on them, iterations and ms', async () => {
    const r = await cli(['interpolate', '--method', 'spring', '--preset', 'cusp', '--frames', '200', '--ck', '1.3']);
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout) as { method: string; frames: number[][]; keyIndices: number[]; energy: number; iterations: number; ms: number };
    expect(out.method).toBe('spring');
    expect(out.frames).toHaveLength(200);
    const flat = Float64Array.from(out.frames.flat());
    expect(out.energy).toBeCloseTo(energy(flat, { l: 'one' }), 18);
    for (const q of out.frames) expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-12);
    expect(out.iterations).toBeGreaterThan(0);
    expect(out.ms).toBeGreaterThan(0);
    const lib = spring(getPreset('cusp').keys, 200, { ck: 1.3 });
    expect(out.energy).toBe(lib.energy);
  });

  it('runs the paper solver with --schedule and per-stage --iterations, counting every iteration', async () => {
    const r = await cli(['interpolate', '--method', 'spring', '--solver', 'paper', '--preset', 'table51', '--frames', '110', '--schedule', '22,110', '--iterations', '30,20', '--step', '0.04', '--initial', 'squad']);
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout) as { iterations: number; energy: number };
    expect(out.iterations).toBe(50);
    const lib = spring(getPreset('table51').keys, 110, { solver: 'paper', schedule: [{ frames: 22, iterations: 30 }, { frames: 110, iterations: 20 }], step: 0.04, initial: 'squad' });
    expect(out.energy).toBe(lib.energy);
  });

  it('exits 2 with one line naming the option for bad spring options', async () => {
    for (const [argv, pattern] of [
      [['--solver', 'slow'], /--solver slow: expected one of fast, paper/],
      [['--ck', 'abc'], /--ck abc: expected a finite number/],
      [['--step', '0.1'], /--step applies to --solver paper only/],
      [['--solver', 'paper', '--schedule', '22,x'], /--schedule 22,x: entry 1/],
      [['--solver', 'paper', '--schedule', '22,50', '--iterations', '1,2,3,4'], /4 entries for 3 schedule stages/],
      [['--l', 'half'], /--l half/],
      [['--break-symmetry', '-1'], /breakSymmetry/],
    ] as const) {
      const r = await cli(['interpolate', '--method', 'spring', '--preset', 'table51', '--frames', '110', ...argv]);
      expect(r.code, argv.join(' ')).toBe(2);
      expect(r.stdout).toBe('');
      expect(r.stderr).toMatch(pattern);
      expect(r.stderr.trim().split('\n')).toHaveLength(1);
    }
  });
});
