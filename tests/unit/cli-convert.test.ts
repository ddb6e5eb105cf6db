/** The command line's `convert` (DESIGN.md "Command line"): conversions, exit codes and every bad input. */
import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { runCli, type CliIO } from '../../src/cli/main.ts';
import { cli } from './cli-run.ts';
import { EULER_ORDERS, rotate, type Quat, type Vec3 } from '../../src/lib/index.ts';
import { rng } from '../bench/harness.ts';

const TOL = 1e-12;

async function convert(from: string, to: string, input: unknown, extra: string[] = []): Promise<unknown[]> {
  const r = await cli(['convert', '--from', from, '--to', to, ...extra], JSON.stringify(input));
  expect(r.stderr).toBe('');
  expect(r.code).toBe(0);
  return JSON.parse(r.stdout) as unknown[];
}

// Independent references: elementary rotations composed here, and the matrix of q from rotate (prop. 21).
type M = number[][];
const ELEM: Record<string, (a: number) => M> = {
  x: (a) => [[1, 0, 0], [0, Math.cos(a), -Math.sin(a)], [0, Math.sin(a), Math.cos(a)]],
  y: (a) => [[Math.cos(a), 0, Math.sin(a)], [0, 1, 0], [-Math.sin(a), 0, Math.cos(a)]],
  z: (a) => [[Math.cos(a), -Math.sin(a), 0], [Math.sin(a), Math.cos(a), 0], [0, 0, 1]],
};
const mm = (a: M, b: M): M => a.map((r) => [0, 1, 2].map((j) => r[0] * b[0][j] + r[1] * b[1][j] + r[2] * b[2][j]));
function refEuler(a: number[], order: string): M {
  const f = [...order.toLowerCase()].map((ax, i) => ELEM[ax](a[i]));
  return order === order.toLowerCase() ? mm(mm(f[2], f[1]), f[0]) : mm(mm(f[0], f[1]), f[2]);
}
function refQuat(q: Quat): M {
  const c = [rotate(q, [1, 0, 0]), rotate(q, [0, 1, 0]), rotate(q, [0, 0, 1])];
  return [0, 1, 2].map((i) => [c[0][i], c[1][i], c[2][i]]);
}
const matDiff = (a: M, b: M): number => Math.max(...a.flatMap((r, i) => r.map((x, j) => Math.abs(x - b[i][j]))));

/** Seeded test angles: random ones plus identity, 1e-9, 180° turns and both gimbal locks of every order. */
function testAngles(order: string): number[][] {
  const r = rng(42);
  const out: number[][] = [];
  for (let i = 0; i < 200; i++) out.push([0, 1, 2].map(() => (2 * r() - 1) * Math.PI));
  const locks = order[0].toLowerCase() === order[2].toLowerCase() ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2];
  for (const l of locks) out.push([0.7, l, -0.4], [-2.5, l, 3]);
  out.push([0, 0, 0], [1e-9, -1e-9, 1e-9], [Math.PI, 0, 0], [0, 0, Math.PI], [Math.PI, Math.PI, Math.PI]);
  return out;
}

describe('runCli', () => {
  it('prints the usage with exit code 0 for no arguments and for --help', async () => {
    for (const argv of [[], ['--help']]) {
      const r = await cli(argv);
      expect(r.code).toBe(0);
      expect(r.stdout).toMatch(/usage:[\s\S]*convert/);
      expect(r.stderr).toBe('');
    }
    const r = await cli(['convert', '--help']);
    expect(r.stdout).toMatch(/euler:ORDER/);
  });

  it('an unknown command is exit code 2 with one line on stderr and nothing on stdout', async () => {
    const r = await cli(['frobnicate']);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toMatch(/^quatlab: unknown command "frobnicate" \(commands: [a-z, ]*convert[a-z, ]*; see --help\)\n$/);
  });

  it('a failure that is not bad input is exit code 1', async () => {
    const io: CliIO = {
      readStdin: () => Promise.reject(new Error('stdin closed')),
      readFile: () => Promise.reject(new Error('unused')),
      stdout: () => undefined,
      stderr: () => undefined,
    };
    expect(await runCli(['convert', '--from', 'quat', '--to', 'matrix'], io)).toBe(1);
  });
});

describe('convert: conversions agree with independent formulas within 1e-12', () => {
  it.each(EULER_ORDERS)('euler:%s → matrix and → quat equal the composed elementary rotations', async (order) => {
    const input = testAngles(order);
    const mats = (await convert(`euler:${order}`, 'matrix', input)) as M[];
    const quats = (await convert(`euler:${order}`, 'quat', input)) as Quat[];
    input.forEach((a, i) => {
      const ref = refEuler(a, order);
      expect(matDiff(mats[i], ref)).toBeLessThanOrEqual(TOL);
      expect(matDiff(refQuat(quats[i]), ref)).toBeLessThanOrEqual(TOL);
    });
  });

  it.each(EULER_ORDERS)('matrix → euler:%s and quat → euler:%s give angles of the same rotation', async (order) => {
    const refs = testAngles(order).map((a) => refEuler(a, order));
    const fromMat = (await convert('matrix', `euler:${order}`, refs)) as number[][];
    const quats = (await convert('matrix', 'quat', refs)) as Quat[];
    const fromQuat = (await convert('quat', `euler:${order}`, quats)) as number[][];
    refs.forEach((ref, i) => {
      expect(matDiff(refEuler(fromMat[i], order), ref)).toBeLessThanOrEqual(TOL);
      expect(matDiff(refEuler(fromQuat[i], order), ref)).toBeLessThanOrEqual(TOL);
    });
  });

  it('at gimbal lock, matrix → euler:xyz returns a3 = 0 as report B.2 does', async () => {
    const [a] = (await convert('matrix', 'euler:xyz', [refEuler([0.7, Math.PI / 2, -0.4], 'xyz')])) as number[][];
    expect(a[2]).toBe(0);
    expect(Math.abs(a[1] - Math.PI / 2)).toBeLessThanOrEqual(TOL);
    expect(Math.abs(a[0] - 1.1)).toBeLessThanOrEqual(TOL);
  });

  it('quat → axis-angle gives a unit axis and an angle in [0, π]; axis-angle → quat inverts it', async () => {
    const r = rng(7);
    const qs: Quat[] = Array.from({ length: 300 }, () => [2 * r() - 1, 2 * r() - 1, 2 * r() - 1, 2 * r() - 1] as Quat);
    qs.push([0, 0, 0, 1], [1, 0, 0, 0], [-1, 0, 0, 0], [0, 3, 4, 0]);
    const aa = (await convert('quat', 'axis-angle', qs)) as { angle: number; axis: Vec3 }[];
    const back = (await convert('axis-angle', 'quat', aa)) as Quat[];
    aa.forEach(({ angle, axis }, i) => {
      expect(angle).toBeGreaterThanOrEqual(0);
      expect(angle).toBeLessThanOrEqual(Math.PI);
      expect(Math.abs(Math.hypot(...axis) - 1)).toBeLessThanOrEqual(1e-15);
      expect(matDiff(refQuat(back[i]), refQuat(qs[i]))).toBeLessThanOrEqual(TOL);
    });
  });

  it('matrix → quat is exact for 180° turns and gives w ≥ 0', async () => {
    const mats = [[[1, 0, 0], [0, -1, 0], [0, 0, -1]], [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], [[-1, 0, 0], [0, -1, 0], [0, 0, 1]], [[0, 1, 0], [1, 0, 0], [0, 0, -1]]];
    const qs = (await convert('matrix', 'quat', mats)) as Quat[];
    const s = Math.SQRT1_2;
    const expected: Quat[] = [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, s, s, 0]];
    qs.forEach((q, i) => expect(Math.max(...q.map((c, j) => Math.abs(Math.abs(c) - Math.abs(expected[i][j]))))).toBeLessThanOrEqual(TOL));
    qs.forEach((q) => expect(q[0]).toBeGreaterThanOrEqual(0));
  });

  it('quat input accepts { w, x, y, z } objects and normalizes non-unit quaternions', async () => {
    const out = (await convert('quat', 'quat', [{ w: 0, x: 0, y: 0, z: 5 }, [2, 0, 0, 0]])) as Quat[];
    expect(out).toEqual([[0, 0, 0, 1], [1, 0, 0, 0]]);
  });

  it('prints numbers at full precision, one item per line, and −0 as 0', async () => {
    const r = await cli(['convert', '--from', 'quat', '--to', 'quat'], '[[-0, -1, 0, 0], [0.1, 0.2, 0.3, 0.4]]');
    expect(r.stdout).not.toMatch(/-0[,\]]/);
    const n = Math.hypot(0.1, 0.2, 0.3, 0.4);
    expect(r.stdout).toBe(`[\n  [0,-1,0,0],\n  [${[0.1 / n, 0.2 / n, 0.3 / n, 0.4 / n].join(',')}]\n]\n`);
  });

  it('reads --in FILE and --in - (stdin), and an empty array gives an empty array', async () => {
    const file = await cli(['convert', '--from', 'quat', '--to', 'matrix', '--in', 'k.json'], '', { 'k.json': '[[1,0,0,0]]' });
    expect(JSON.parse(file.stdout)).toEqual([[[1, 0, 0], [0, 1, 0], [0, 0, 1]]]);
    const stdin = await cli(['convert', '--from', 'quat', '--to', 'matrix', '--in', '-'], '[[1,0,0,0]]');
    expect(stdin.stdout).toBe(file.stdout);
    expect((await cli(['convert', '--from=quat', '--to=quat'], '[]')).stdout).toBe('[]\n');
  });

  it('--orthonormalize turns a scaled matrix into its rotation', async () => {
    const m = refEuler([0.3, 0.2, 0.1], 'xyz');
    const [q] = (await convert('matrix', 'quat', [m.map((r) => r.map((x) => 1.01 * x))], ['--orthonormalize'])) as Quat[];
    expect(matDiff(refQuat(q), m)).toBeLessThanOrEqual(TOL);
  });
});

describe('convert: bad input is exit code 2, one line on stderr naming the problem, nothing on stdout', () => {
  const cases: [string, string[], string, RegExp][] = [
    ['malformed JSON', ['--from', 'quat', '--to', 'matrix'], '[[1,0,0,0],', /stdin: malformed JSON/],
    ['an input that is not an array', ['--from', 'quat', '--to', 'matrix'], '{"w":1}', /must be a JSON array/],
    ['an unknown Euler order in --from', ['--from', 'euler:xyq', '--to', 'quat'], '[]', /unknown Euler order "xyq"/],
    ['an unknown Euler order in --to', ['--from', 'quat', '--to', 'euler:XYx'], '[]', /--to euler:XYx: unknown Euler order/],
    ['an unknown representation', ['--from', 'rotor', '--to', 'quat'], '[]', /--from rotor: unknown representation/],
    ['a zero axis with a non-zero angle', ['--from', 'axis-angle', '--to', 'quat'], '[{"angle":0,"axis":[0,0,0]},{"angle":1,"axis":[0,0,0]}]', /item 1 has a zero axis with the non-zero angle 1/],
    ['a "NaN" string', ['--from', 'quat', '--to', 'matrix'], '[[1,0,0,0],["NaN",0,0,0]]', /item 1\[0\] is "NaN", not a finite number/],
    ['a number that overflows to Infinity', ['--from', 'euler:xyz', '--to', 'quat'], '[[0,1e999,0]]', /item 0\[1\] is Infinity/],
    ['a null angle', ['--from', 'euler:ZYZ', '--to', 'quat'], '[[0,0,null]]', /item 0\[2\] is null/],
    ['a reflection', ['--from', 'matrix', '--to', 'quat'], '[[[1,0,0],[0,1,0],[0,0,1]],[[1,0,0],[0,1,0],[0,0,-1]]]', /item 1: not a rotation matrix: a reflection/],
    ['a scaled matrix', ['--from', 'matrix', '--to', 'quat'], '[[[1.01,0,0],[0,1.01,0],[0,0,1.01]]]', /item 0: not a rotation matrix: scaled by 1\.01/],
    ['a matrix off by 1e-5 in one entry', ['--from', 'matrix', '--to', 'euler:xyz'], '[[[1,0,0],[0,1,0.00001],[0,0,1]]]', /item 0: not a rotation matrix: not orthonormal/],
    ['a reflection even with --orthonormalize', ['--from', 'matrix', '--to', 'quat', '--orthonormalize'], '[[[-1,0,0],[0,1,0],[0,0,1]]]', /item 0: cannot orthonormalize/],
    ['a matrix of the wrong shape', ['--from', 'matrix', '--to', 'quat'], '[[[1,0,0],[0,1,0]]]', /item 0 must be a 3×3 matrix/],
    ['a matrix row of the wrong length', ['--from', 'matrix', '--to', 'quat'], '[[[1,0,0],[0,1],[0,0,1]]]', /item 0\[1\] must be an array of 3 numbers/],
    ['the zero quaternion', ['--from', 'quat', '--to', 'axis-angle'], '[[1,0,0,0],[0,0,0,0]]', /item 1 is the zero quaternion/],
    ['a quaternion of three numbers', ['--from', 'quat', '--to', 'matrix'], '[[1,0,0]]', /item 0 must be an array of 4 numbers/],
    ['a quaternion object lacking w', ['--from', 'quat', '--to', 'matrix'], '[{"x":1,"y":0,"z":0}]', /item 0 lacks "w"/],
    ['an axis-angle item that is a number', ['--from', 'axis-angle', '--to', 'quat'], '[3]', /item 0 must be \{ "angle"/],
    ['Euler angles of the wrong length', ['--from', 'euler:xyz', '--to', 'quat'], '[[1,2]]', /item 0 must be an array of 3 numbers/],
    ['a missing --to', ['--from', 'quat'], '[]', /option --to is required/],
    ['an unknown option', ['--from', 'quat', '--to', 'quat', '--fast'], '[]', /unknown option --fast/],
    ['a repeated option', ['--from', 'quat', '--to', 'quat', '--from', 'matrix'], '[]', /--from is given more than once/],
    ['an option without its value', ['--to', 'quat', '--from'], '[]', /--from needs a value/],
    ['a stray argument', ['quat', '--to', 'quat'], '[]', /unexpected argument "quat"/],
    ['--orthonormalize with a non-matrix input', ['--from', 'quat', '--to', 'quat', '--orthonormalize'], '[]', /applies only to --from matrix/],
    ['a file that does not exist', ['--from', 'quat', '--to', 'quat', '--in', 'nope.json'], '', /cannot read nope\.json \(ENOENT\)/],
  ];
  it.each(cases)('%s', async (_name, args, stdin, message) => {
    const r = await cli(['convert', ...args], stdin);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toMatch(/^quatlab: [^\n]*\n$/);
    expect(r.stderr).toMatch(message);
  });
});

describe('the real command line', () => {
  it('npx tsx src/cli/main.ts convert runs as a process: exit 0 with output, and exit 2 with empty stdout on bad input', () => {
    const run = (input: string) =>
      spawnSync('npx', ['tsx', 'src/cli/main.ts', 'convert', '--from', 'euler:xyz', '--to', 'quat'], { input, encoding: 'utf8' });
    const good = run('[[0, 0, 3.141592653589793]]');
    expect(good.status).toBe(0);
    const [q] = JSON.parse(good.stdout) as Quat[];
    expect(Math.abs(q[3] - 1)).toBeLessThanOrEqual(TOL);
    const bad = run('[[0, "x", 0]]');
    expect(bad.status).toBe(2);
    expect(bad.stdout).toBe('');
    expect(bad.stderr).toBe('quatlab: item 0[1] is "x", not a finite number\n');
  });
});
