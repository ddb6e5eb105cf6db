/**
 * The command line and the library under hostile input (issue 13): Spring always returns N frames,
 * scale-invariant orthonormalization, no NaN from tiny or huge numbers, bounded work, exit codes, and a
 * seeded fuzz of `convert` and `interpolate` run in-process: every case either exits 2 with one stderr
 * line and nothing on stdout, or exits 0 with finite unit frames, exactly as many as asked for.
 */
import { spawnSync } from 'node:child_process';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cli, type Run } from './cli-run.ts';
import { MAX_INPUT_BYTES } from '../../src/cli/args.ts';
import {
  apportion,
  createSpringSolver,
  getPreset,
  InputError,
  MAX_FAST_ITERATIONS,
  MAX_FAST_WORK,
  MAX_PAPER_WORK,
  MAX_SPRING_FRAMES,
  matrixToQuat,
  nearestRotation,
  normalize,
  parseKeyFrameText,
  spring,
  type Quat,
} from '../../src/lib/internals.ts';

/** Exit 2, exactly one line on stderr, nothing on stdout. */
function expectBadInput(r: Run, message?: RegExp): void {
  expect(r.code).toBe(2);
  expect(r.stdout).toBe('');
  expect(r.stderr.split('\n')).toHaveLength(2);
  expect(r.stderr.endsWith('\n')).toBe(true);
  expect(r.stderr).not.toMatch(/this is a bug/);
  if (message) expect(r.stderr).toMatch(message);
}

const UNIT_TOL = 1e-15;
const norm = (q: readonly number[]) => Math.hypot(...q);
/** The rotation distance min(|a − b|, |a + b|) (sign ignored). */
const rotDist = (a: readonly number[], b: readonly number[]) =>
  Math.min(Math.hypot(...a.map((v, i) => v - b[i]!)), Math.hypot(...a.map((v, i) => v + b[i]!)));

describe('Spring always returns N frames (issue 13, item 1)', () => {
  for (const opt of [['--tolerance', '0.1'], ['--tolerance', '0.001'], ['--stop-energy', '1e308'], ['--step', '1e308']]) {
    it(`interpolate --solver paper ${opt.join(' ')} --frames 550 --preset cusp prints 550 unit frames`, async () => {
      const r = await cli(['interpolate', '--method', 'spring', '--solver', 'paper', ...opt, '--frames', '550', '--preset', 'cusp']);
      expect(r.code).toBe(0);
      const out = JSON.parse(r.stdout) as { frames: number[][]; keyIndices: number[] };
      expect(out.frames).toHaveLength(550);
      expect(out.keyIndices[out.keyIndices.length - 1]).toBe(549);
      for (const q of out.frames) expect(Math.abs(norm(q) - 1)).toBeLessThan(1e-12);
    });
  }

  it('the library paper solver stopped by its criterion in the first stage still ends on the last stage', () => {
    const cusp = getPreset('cusp');
    const r = spring(cusp.keys, 550, { solver: 'paper', stopEnergy: 1e308 });
    expect(r.curve.frames.length).toBe(4 * 550);
    const s = createSpringSolver(cusp.keys, 550, { solver: 'paper', tolerance: 0.1 });
    const st = s.step();
    expect(st.stage).toBe(st.stages - 1);
    expect(st.frames.length).toBe(4 * 550);
    expect(st.status).toBe('converged');
  });
});

describe('scale-invariant orthonormalization (item 2)', () => {
  // Rz(90°) scaled: its quaternion is [cos 45°, 0, 0, sin 45°].
  const rz90: Quat = [Math.SQRT1_2, 0, 0, Math.SQRT1_2];
  for (const s of [1e160, 1e-150, 1e-310, 1e300]) {
    it(`--orthonormalize of Rz(90°)·${s} gives Rz(90°), not the identity or "singular"`, async () => {
      const m = [[0, -s, 0], [s, 0, 0], [0, 0, s]];
      const r = await cli(['convert', '--from', 'matrix', '--to', 'quat', '--orthonormalize'], JSON.stringify([m]));
      expect(r.code).toBe(0);
      const [q] = JSON.parse(r.stdout) as number[][];
      expect(rotDist(q!, rz90)).toBeLessThan(1e-15);
      expect(rotDist(matrixToQuat(m as never, { orthonormalize: true }), rz90)).toBeLessThan(1e-15);
      const near = nearestRotation(m as never);
      expect(Math.abs(near[1][0] - 1)).toBeLessThan(1e-15);
    });
  }

  it('the zero matrix is still singular', async () => {
    expectBadInput(await cli(['convert', '--from', 'matrix', '--to', 'quat', '--orthonormalize'], '[[[0,0,0],[0,0,0],[0,0,0]]]'), /singular/);
  });
});

describe('no NaN from tiny or huge numbers (item 3)', () => {
  it('an axis of [1e-320, 0, 0] is the x axis: convert gives [cos ½, sin ½, 0, 0]', async () => {
    const r = await cli(['convert', '--from', 'axis-angle', '--to', 'quat'], '[{"angle": 1, "axis": [1e-320, 0, 0]}]');
    expect(r.code).toBe(0);
    const [q] = JSON.parse(r.stdout) as number[][];
    expect(rotDist(q!, [Math.cos(0.5), Math.sin(0.5), 0, 0])).toBeLessThan(1e-15);
  });

  it('normalize([1e-320, 0, 0, 1e-320]) is [√½, 0, 0, √½] with norm 1 to 1e-15 (it was 1.000129)', () => {
    const q = normalize([1e-320, 0, 0, 1e-320]);
    expect(Math.abs(norm(q) - 1)).toBeLessThan(UNIT_TOL);
    expect(rotDist(q, [Math.SQRT1_2, 0, 0, Math.SQRT1_2])).toBeLessThan(1e-15);
    expect(Math.abs(norm(normalize([1e308, 1e308, -1e308, 1e308])) - 1)).toBeLessThan(UNIT_TOL);
  });

  it('every parsed key is finite and unit to 1e-15, for subnormal, tiny and huge components', () => {
    const text = JSON.stringify([
      [1e-320, 0, 0, 1e-320],
      { w: 5e-324, x: 0, y: 0, z: 0 },
      { angle: 2, axis: [1e-320, 1e-321, 0] },
      { angle: 1e300, axis: [1e308, 1e308, 1e308] },
      [1e308, -1e308, 1e308, 1e308],
      { angle: 0, axis: [0, 0, 0] },
    ]);
    const keys = parseKeyFrameText(text, 'keys');
    for (const q of keys) {
      expect(q.every(Number.isFinite)).toBe(true);
      expect(Math.abs(norm(q) - 1)).toBeLessThanOrEqual(UNIT_TOL);
    }
  });

  it('interpolate over tiny keys prints finite unit frames (the CLI printed null before)', async () => {
    const r = await cli(['interpolate', '--method', 'squad', '--frames', '20', '--keys', '-'], '[{"angle":1,"axis":[1e-320,0,0]},{"angle":2,"axis":[0,1e-320,0]},[1e-320,0,0,1e-320]]');
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout) as { frames: number[][] };
    for (const q of out.frames) expect(Math.abs(norm(q) - 1)).toBeLessThan(1e-12);
  });
});

/** The quadratic apportionment the library had: the spec the heap version must match exactly. */
function apportionReference(weights: readonly number[], steps: number): Int32Array {
  const m = weights.length;
  let total = 0;
  for (const w of weights) total += w;
  const equal = !(total > 0) || !Number.isFinite(total);
  const quota = weights.map((w) => (equal ? steps / m : (steps * w) / total));
  const c = new Int32Array(m);
  let sum = 0;
  for (let i = 0; i < m; i++) {
    c[i] = Math.max(1, Math.floor(quota[i]!));
    sum += c[i]!;
  }
  while (sum !== steps) {
    let best = -1;
    for (let i = 0; i < m; i++) {
      const r = quota[i]! - c[i]!;
      if (sum < steps) {
        if (best < 0 || r > quota[best]! - c[best]!) best = i;
      } else if (c[i]! > 1 && (best < 0 || r < quota[best]! - c[best]!)) best = i;
    }
    const delta = sum < steps ? 1 : -1;
    c[best] = c[best]! + delta;
    sum += delta;
  }
  return c;
}

describe('bounded work (item 4)', () => {
  it('apportion matches the largest-remainder loop exactly on random weights (ties, zeros, forced ones)', () => {
    const weight = fc.oneof(fc.double({ min: 0, max: 10, noNaN: true }), fc.constant(0), fc.constant(1), fc.constant(1e-9));
    fc.assert(
      fc.property(fc.array(weight, { minLength: 1, maxLength: 40 }), fc.nat(300), (w, extra) => {
        expect(Array.from(apportion(w, w.length + extra))).toEqual(Array.from(apportionReference(w, w.length + extra)));
      }),
      { seed: 13, numRuns: 3000 },
    );
  });

  it('apportion splits 450,000 steps over 300,000 intervals (the quadratic loop took minutes; this is O(m log m))', () => {
    const w = Array.from({ length: 300_000 }, (_, i) => 0.5 + Math.sin(i));
    const c = apportion(w, 450_000);
    let sum = 0;
    for (const v of c) sum += v;
    expect(sum).toBe(450_000);
    expect(c.every((v) => v >= 1)).toBe(true);
  });

  it('paper iterations beyond the work cap are bad input, named with the cap', async () => {
    expectBadInput(
      await cli(['interpolate', '--method', 'spring', '--solver', 'paper', '--iterations', '100000000', '--frames', '550', '--preset', 'cusp']),
      new RegExp(`cap of ${MAX_PAPER_WORK}`),
    );
    // The benchmark's run (100,000 iterations on 550 frames after the report's first two stages) fits.
    expect(() => createSpringSolver(getPreset('cusp').keys, 550, { solver: 'paper', maxIterations: 100_000 })).not.toThrow();
  });

  it('Spring frames beyond MAX_SPRING_FRAMES and fast iterations beyond MAX_FAST_ITERATIONS are bad input', async () => {
    expectBadInput(await cli(['interpolate', '--method', 'spring', '--frames', '1000000', '--preset', 'cusp']), new RegExp(`cap of ${MAX_SPRING_FRAMES}`));
    expectBadInput(
      await cli(['interpolate', '--method', 'spring', '--iterations', String(MAX_FAST_ITERATIONS + 1), '--frames', '100', '--preset', 'cusp']),
      new RegExp(`cap of ${MAX_FAST_ITERATIONS}`),
    );
  });

  it('the fast solver stops at its work cap on a solve that never converges (pendulum saddle, l = average)', () => {
    const s = createSpringSolver(getPreset('pendulum').keys, 2000, { solver: 'fast', l: 'average', tolerance: 1e-300, maxIterations: 1000 });
    const st = s.step();
    expect(st.status).toBe('max-iterations');
    // MAX_FAST_WORK frames of work at 2000 frames: at most MAX_FAST_WORK / 2000 assemblies and factorizations.
    expect(st.iteration).toBeLessThanOrEqual(MAX_FAST_WORK / 2000 / 2);
  }, 60_000);
});

describe('exit codes (item 5)', () => {
  it('--cw 1e308 is bad input (exit 2, one line), not "this is a bug"', async () => {
    expectBadInput(await cli(['interpolate', '--method', 'spring', '--cw', '1e308', '--frames', '100', '--preset', 'cusp']), /cw must be a number in 0\.\.1000000/);
    expect(() => spring(getPreset('cusp').keys, 100, { cw: 1e308 })).toThrow(InputError);
  });

  it('a UTF-8 byte-order mark at the start of the input is accepted', async () => {
    const r = await cli(['convert', '--from', 'quat', '--to', 'axis-angle'], '\ufeff[[1, 0, 0, 0]]');
    expect(r.code).toBe(0);
    expect(JSON.parse(r.stdout)).toEqual([{ angle: 0, axis: [1, 0, 0] }]);
    const k = await cli(['interpolate', '--method', 'slerp', '--frames', '5', '--keys', '-'], '\ufeff{"keys": [[1,0,0,0],[0,1,0,0]]}');
    expect(k.code).toBe(0);
  });

  it(`stdin larger than ${MAX_INPUT_BYTES} bytes exits 2 with one line (it was a V8 string error, exit 1)`, () => {
    const p = spawnSync('npx', ['tsx', 'src/cli/main.ts', 'convert', '--from', 'quat', '--to', 'quat'], {
      input: Buffer.alloc(MAX_INPUT_BYTES + 1024, 0x20),
      encoding: 'utf8',
      maxBuffer: 1 << 20,
    });
    expect(p.status).toBe(2);
    expect(p.stdout).toBe('');
    expect(p.stderr.trimEnd().split('\n')).toHaveLength(1);
    expect(p.stderr).toMatch(/input cap/);
  }, 60_000);
});

// ---- the fuzz test -------------------------------------------------------------------------------

/** Numbers a hostile file might hold. */
const hostileNumber = fc.oneof(
  fc.double({ noNaN: false }),
  fc.constantFrom(0, -0, 1, -1, 1e-320, -5e-324, 1e308, -1e308, 1e-160, 1e160, 0.5, Math.PI),
  fc.integer({ min: -3, max: 3 }),
);
/** A JSON value of any shape (the parser must reject it cleanly or accept it). */
const anyJson = fc.jsonValue({ maxDepth: 3 });
const vec = (n: number) => fc.oneof(fc.array(hostileNumber, { minLength: n, maxLength: n }), fc.array(hostileNumber, { maxLength: n + 2 }), anyJson);
const quatItem = fc.oneof(vec(4), fc.record({ w: hostileNumber, x: hostileNumber, y: hostileNumber, z: hostileNumber }));
const axisAngleItem = fc.oneof(fc.record({ angle: hostileNumber, axis: vec(3) }), fc.record({ angle: anyJson, axis: vec(3) }, { requiredKeys: [] }));
const eulerItem = vec(3);
const matrixItem = fc.oneof(fc.array(vec(3), { minLength: 3, maxLength: 3 }), anyJson);
const keyItem = fc.oneof(quatItem, axisAngleItem, fc.record({ euler: eulerItem, order: fc.constantFrom('xyz', 'ZYX', 'xyx', 'bogus', 3) }, { requiredKeys: ['euler'] }));

/** Text of a JSON document with hostile touches: a BOM, truncation, trailing junk. */
const asText = (doc: fc.Arbitrary<unknown>) =>
  fc.tuple(doc, fc.constantFrom('plain', 'bom', 'cut', 'junk', 'empty')).map(([d, how]) => {
    const s = JSON.stringify(d) ?? 'null';
    if (how === 'bom') return `\ufeff${s}`;
    if (how === 'cut') return s.slice(0, Math.max(0, s.length - 2));
    if (how === 'junk') return `${s} }`;
    if (how === 'empty') return '';
    return s;
  });

const REPRS = ['quat', 'axis-angle', 'matrix', 'euler:xyz', 'euler:ZYX', 'euler:zxz', 'euler:abc', 'rotor', ''];
const ITEMS: Record<string, fc.Arbitrary<unknown>> = { quat: quatItem, 'axis-angle': axisAngleItem, matrix: matrixItem };

const convertCase = fc
  .record({
    from: fc.constantFrom(...REPRS),
    to: fc.constantFrom(...REPRS),
    ortho: fc.boolean(),
    extra: fc.constantFrom<string[]>([], ['--frames', '3'], ['--in'], ['-x'], ['--to', 'quat']),
  })
  .chain((c) =>
    fc.record({
      argv: fc.constant<string[]>(['convert', '--from', c.from, '--to', c.to, ...(c.ortho ? ['--orthonormalize'] : []), ...c.extra]),
      stdin: asText(fc.oneof(fc.array(ITEMS[c.from] ?? eulerItem, { maxLength: 4 }), anyJson)),
      count: fc.constant(-1),
    }),
  );

const METHODS = ['lineuler', 'linmat', 'lerp', 'nlerp', 'slerp', 'squad', 'bezier', 'hermite', 'spring', 'catmull'];
const framesArg = fc.oneof(fc.integer({ min: 0, max: 60 }).map(String), fc.constantFrom('1e3', '-3', '2.5', '', 'ten', '99999999999', '0x10'));
const optionPool: fc.Arbitrary<string[]> = fc.oneof(
  fc.constantFrom<string[]>([], ['--distribute', 'uniform'], ['--distribute', 'bogus'], ['--align', 'off'], ['--format', 'csv'], ['--format', 'xml']),
  fc.constantFrom<string[]>(['--order', 'ZYX'], ['--squad-ends', 'phantom'], ['--omega0', '1,2,3'], ['--omega1', '1e308,0,0'], ['--hermite', 'naive']),
  fc.constantFrom<string[]>(['--solver', 'paper'], ['--ck', '1e308'], ['--cw', '1e308'], ['--cg', '-1'], ['--tolerance', '0.1'], ['--tolerance', '1e308']),
  fc.constantFrom<string[]>(['--stop-energy', '1e308'], ['--step', '1e308'], ['--iterations', '100000000'], ['--iterations', '3'], ['--schedule', '5,10']),
  fc.constantFrom<string[]>(['--l', 'average'], ['--initial', 'squad'], ['--break-symmetry', '0.01'], ['--seed', 'NaN'], ['--project', 'each'], ['--normalized']),
);

const interpolateCase = fc
  .record({
    method: fc.constantFrom(...METHODS),
    frames: framesArg,
    preset: fc.option(fc.constantFrom('cusp', 'table51', 'nope'), { nil: undefined }),
    opts: fc.array(optionPool, { maxLength: 3 }),
    keys: asText(fc.oneof(fc.array(keyItem, { minLength: 1, maxLength: 6 }), fc.record({ keys: fc.array(keyItem, { maxLength: 5 }) }), anyJson)),
  })
  .map((c) => ({
    argv: ['interpolate', '--method', c.method, '--frames', c.frames, ...(c.preset ? ['--preset', c.preset] : ['--keys', '-']), ...c.opts.flat()],
    stdin: c.keys,
    count: /^\d+$/.test(c.frames) ? Number(c.frames) : -1,
    csv: c.opts.some((o) => o[0] === '--format' && o[1] === 'csv'),
    unit: c.method !== 'lerp',
  }));

/**
 * Checks one run against the contract: bad input cleanly, or finite unit frames, as many as asked.
 * `lerp` is the report's plain linear interpolation, whose frames are inside the unit ball by definition
 * (report 6.1.3): for it the frames must be finite with norm ≤ 1.
 */
function checkContract(r: Run, count: number, csv = false, unit = true): void {
  if (r.code !== 0) {
    expectBadInput(r);
    return;
  }
  expect(r.stderr).toBe('');
  let frames: number[][];
  if (csv) {
    const lines = r.stdout.trimEnd().split('\n').slice(1);
    frames = lines.map((l) => l.split(',').slice(1, 5).map(Number));
  } else {
    const out = JSON.parse(r.stdout) as number[][] | { frames: number[][] };
    frames = Array.isArray(out) ? out.map((x) => (Array.isArray(x) && typeof x[0] === 'number' && x.length === 4 ? (x as number[]) : [1, 0, 0, 0])) : out.frames;
    if (Array.isArray(out)) {
      // convert: every number printed is finite (matrices, Euler angles and axis-angle included).
      expect(r.stdout).not.toMatch(/null|NaN|Infinity/);
    }
  }
  if (count >= 0) expect(frames).toHaveLength(count);
  for (const q of frames) {
    expect(q.every(Number.isFinite)).toBe(true);
    if (q.length === 4 && unit) expect(Math.abs(norm(q) - 1)).toBeLessThan(1e-9);
    if (q.length === 4 && !unit) expect(norm(q)).toBeLessThanOrEqual(1 + 1e-12);
  }
}

describe('fuzz: convert and interpolate under random hostile JSON and options (seeded)', () => {
  it('convert: every case exits 2 with one stderr line and empty stdout, or 0 with finite unit output', async () => {
    await fc.assert(
      fc.asyncProperty(convertCase, async (c) => {
        const r = await cli(c.argv, c.stdin);
        checkContract(r, c.count);
        if (r.code === 0 && c.argv[4] === 'quat') {
          for (const q of JSON.parse(r.stdout) as number[][]) expect(Math.abs(norm(q) - 1)).toBeLessThanOrEqual(2e-16 * 8);
        }
      }),
      { seed: 1313, numRuns: 2500 },
    );
  }, 120_000);

  it('interpolate: every case exits 2 with one stderr line and empty stdout, or 0 with exactly the requested count of finite unit frames', async () => {
    await fc.assert(
      fc.asyncProperty(interpolateCase, async (c) => {
        checkContract(await cli(c.argv, c.stdin), c.count, c.csv, c.unit);
      }),
      { seed: 1314, numRuns: 2500 },
    );
  }, 180_000);
});
