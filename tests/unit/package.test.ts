/**
 * The npm package (issue 7 item 6): builds dist/lib into a staging folder, packs it with `npm pack`,
 * installs the tarball into an empty temporary project and uses it from Node ESM, from TypeScript
 * (nodenext and bundler resolution) and from a bundler, comparing its numbers with the source's.
 */
import { execFile, execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { createFilter, build as viteBuild } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { buildLib, importsOf, ROOT, type LibBuild } from '../../scripts/build-lib.ts';
import { getPreset, maxAbsDiff, rotationDistance, slerp, spring, squad, squadControlPoints, type Quat } from '../../src/lib/index.ts';

const TOL = 1e-12;
const PKG = JSON.parse(readFileSync(resolve(ROOT, 'package.json'), 'utf8')) as { name: string; version: string };
const TSC = resolve(ROOT, 'node_modules/typescript/bin/tsc');
const execFileAsync = promisify(execFile);

/**
 * The environment for child npm commands: `npm test` exports its own location (npm_config_local_prefix,
 * npm_config_prefix, npm_package_*), which must not steer an install meant for the temporary project.
 */
function childEnv(): NodeJS.ProcessEnv {
  const env: NodeJS.ProcessEnv = {};
  for (const [k, v] of Object.entries(process.env)) {
    if (/^npm_(package_|lifecycle_|command$|config_(local_prefix|prefix|global|global_prefix)$)/i.test(k)) continue;
    env[k] = v;
  }
  return env;
}

function run(cmd: string, args: string[], cwd: string): string {
  return execFileSync(cmd, args, { cwd, env: childEnv(), encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

const TABLE51 = getPreset('table51').keys;
const SPRING_FRAMES = 25;

/** Runs in the temporary project with the installed package; prints its results as JSON (doubles round-trip exactly). */
const NODE_CHECK = `
import { slerp, squad, squadControlPoints, spring, quatToMatrix, getPreset, InputError } from '${PKG.name}';
const keys = getPreset('table51').keys;
const s = squadControlPoints(keys);
const r = spring(keys, ${SPRING_FRAMES});
let springError = null;
try { spring([[1, 0, 0, 0]], 5); } catch (e) { springError = { isInputError: e instanceof InputError, message: String(e.message) }; }
console.log(JSON.stringify({
  slerpHalf: slerp([1, 0, 0, 0], [0.5, 0, 0, Math.sqrt(3) / 2], 0.5),
  squad: [0, 0.25, 0.5, 1].map((h) => squad(keys[1], keys[2], s[1], s[2], h)),
  spring: { frames: Array.from(r.curve.frames), keyIndices: Array.from(r.curve.keyIndices), energy: r.energy, iterations: r.iterations },
  matrix: quatToMatrix([Math.SQRT1_2, Math.SQRT1_2, 0, 0]),
  springError,
}));
`;

/** Compiled with the project's TypeScript; the @ts-expect-error lines fail the compile if the types were missing or `any`. */
const TS_CONSUMER = `
import { slerp, spring, squad, squadControlPoints, type Curve, type MethodResult, type Quat } from '${PKG.name}';
const q: Quat = slerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5);
const s: Quat[] = squadControlPoints([q, q, q]);
const m: Quat = squad(q, q, s[0], s[1], 0.5);
const r: MethodResult = spring([q, m], 5);
const c: Curve = r.curve;
const n: number = c.frames[0] + (r.energy ?? 0);
// @ts-expect-error the interpolation parameter h is a number
slerp(q, q, 'half');
// @ts-expect-error a quaternion has four components
const bad: Quat = [1, 0, 0];
export { n, bad };
`;

interface NodeCheck {
  slerpHalf: Quat;
  squad: Quat[];
  spring: { frames: number[]; keyIndices: number[]; energy: number; iterations: number };
  matrix: number[][];
  springError: { isInputError: boolean; message: string } | null;
}

describe(`the npm package ${PKG.name}`, () => {
  let tmp: string;
  let stage: string;
  let project: string;
  let lib: LibBuild;
  let packed: { filename: string; files: { path: string }[] };

  beforeAll(() => {
    tmp = mkdtempSync(join(tmpdir(), 'quatlab-package-'));
    // A staging copy, so the test neither writes the work tree's dist/ nor races another build of it.
    stage = join(tmp, 'stage');
    project = join(tmp, 'project');
    mkdirSync(project, { recursive: true });
    lib = buildLib(join(stage, 'dist/lib'));
    for (const f of ['package.json', 'README.md', 'LICENSE']) {
      if (existsSync(resolve(ROOT, f))) copyFileSync(resolve(ROOT, f), join(stage, f));
    }
    packed = (JSON.parse(run('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', tmp], stage)) as (typeof packed)[])[0]!;

    writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', version: '1.0.0', private: true, type: 'module' }));
    // --prefer-offline: the npm cache serves what it has (all of it after `npm ci`), the registry the rest.
    run('npm', ['install', '--prefix', project, '--no-audit', '--no-fund', '--prefer-offline', join(tmp, packed.filename)], project);
  });

  afterAll(() => {
    if (tmp) rmSync(tmp, { recursive: true, force: true });
  });

  it('the library build emits every module of src/lib that index.ts reaches, with its declaration', () => {
    const emitted = lib.modules;
    for (const f of ['index.js', 'methods.js', 'quat/algebra.js', 'quat/matrix.js', 'interp/slerp.js', 'interp/squad.js', 'spring/fast.js', 'analysis/curvature.js', 'presets/index.js']) {
      expect(emitted).toContain(f);
    }
    for (const f of emitted) {
      expect(existsSync(resolve(ROOT, 'src/lib', f.replace(/\.js$/, '.ts'))), `source of ${f}`).toBe(true);
      expect(existsSync(join(lib.outDir, f.replace(/\.js$/, '.d.ts'))), `declaration of ${f}`).toBe(true);
    }
    expect(lib.declarations).toContain('index.d.ts');
  });

  it('no emitted file imports three, d3 or any other package, and no specifier keeps a .ts extension', () => {
    const files = readdirSync(lib.outDir, { recursive: true, encoding: 'utf8' }).filter((f) => f.endsWith('.js') || f.endsWith('.d.ts'));
    expect(files.length).toBeGreaterThanOrEqual(2 * lib.modules.length - 2);
    for (const f of files) {
      for (const spec of importsOf(join(lib.outDir, f))) {
        expect(spec, `${f} imports ${spec}`).not.toMatch(/^(three|d3)(-[a-z]+)?(\/|$)/);
        expect(spec, `${f} imports ${spec}`).toMatch(/^\.\.?\/.*\.js$/);
      }
    }
  });

  it('the tarball holds dist/lib, package.json and README only, and package.json exports types and import of dist/lib/index.js', () => {
    const paths = packed.files.map((f) => f.path);
    expect(paths).toContain('package.json');
    expect(paths).toContain('dist/lib/index.js');
    expect(paths).toContain('dist/lib/index.d.ts');
    for (const p of paths) expect(p).toMatch(/^(package\.json|README\.md|LICENSE|dist\/lib\/.+\.(js|d\.ts))$/);
    // The work tree's own `files` field, not just the staging copy: nothing from src/, tests/ or the site.
    const dry = (JSON.parse(run('npm', ['pack', '--dry-run', '--json', '--ignore-scripts'], ROOT)) as { files: { path: string }[] }[])[0]!;
    for (const f of dry.files) expect(f.path).toMatch(/^(package\.json|README\.md|LICENSE|dist\/lib\/.+)$/);
    const pkg = JSON.parse(readFileSync(join(project, 'node_modules', PKG.name, 'package.json'), 'utf8')) as {
      exports: Record<string, { types: string; import: string }>;
    };
    expect(pkg.exports['.']).toMatchObject({ types: './dist/lib/index.d.ts', import: './dist/lib/index.js' });
  });

  describe('imported from Node ESM in the temporary project', () => {
    let out: NodeCheck;
    beforeAll(() => {
      out = JSON.parse(run(process.execPath, ['--input-type=module', '-e', NODE_CHECK], project)) as NodeCheck;
    });

    it('slerp halfway from 1 to the 120° turn about z is the 60° turn [cos 30°, 0, 0, sin 30°] (eq. 6.13), to 1e-12', () => {
      expect(maxAbsDiff(out.slerpHalf, [Math.sqrt(3) / 2, 0, 0, 0.5])).toBeLessThan(TOL);
    });

    it('squad through Table 5.1 keys 1 and 2 is the key at h = 0 and 1 and eq. 6.14 in between, to 1e-12', () => {
      const s = squadControlPoints(TABLE51);
      const [q1, q2] = [TABLE51[1]!, TABLE51[2]!];
      expect(maxAbsDiff(out.squad[0], q1)).toBeLessThan(TOL);
      expect(maxAbsDiff(out.squad[3], q2)).toBeLessThan(TOL);
      for (const [i, h] of [[1, 0.25], [2, 0.5]] as const) {
        // Eq. 6.14 written out: slerp(slerp(q_i, q_{i+1}, h), slerp(s_i, s_{i+1}, h), 2h(1 − h)).
        const expected = slerp(slerp(q1, q2, h), slerp(s[1]!, s[2]!, h), 2 * h * (1 - h));
        expect(maxAbsDiff(out.squad[i], expected)).toBeLessThan(TOL);
        expect(maxAbsDiff(out.squad[i], squad(q1, q2, s[1]!, s[2]!, h))).toBe(0);
      }
    });

    it('spring over Table 5.1 returns unit frames through the keys (as rotations), the same curve as the source', () => {
      const f = out.spring.frames;
      expect(f.length).toBe(4 * SPRING_FRAMES);
      for (let i = 0; i < f.length; i += 4) expect(Math.abs(Math.hypot(f[i]!, f[i + 1]!, f[i + 2]!, f[i + 3]!) - 1)).toBeLessThan(TOL);
      const frame = (k: number): Quat => [f[4 * k]!, f[4 * k + 1]!, f[4 * k + 2]!, f[4 * k + 3]!];
      out.spring.keyIndices.forEach((k, j) => expect(rotationDistance(frame(k), TABLE51[j]!), `key ${j}`).toBeLessThan(TOL));
      const source = spring(TABLE51, SPRING_FRAMES);
      expect(out.spring.keyIndices).toEqual(Array.from(source.curve.keyIndices));
      expect(out.spring.iterations).toBe(source.iterations);
      expect(Math.max(...f.map((v, i) => Math.abs(v - source.curve.frames[i]!)))).toBeLessThan(TOL);
      expect(out.spring.energy).toBeCloseTo(source.energy!, 12);
    });

    it('quatToMatrix of the 90° turn about x is [[1, 0, 0], [0, 0, −1], [0, 1, 0]], to 1e-12', () => {
      const expected = [[1, 0, 0], [0, 0, -1], [0, 1, 0]];
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(Math.abs(out.matrix[r]![c]! - expected[r]![c]!)).toBeLessThan(TOL);
    });

    it('bad input throws the package\'s own InputError, naming what is wrong', () => {
      expect(out.springError).not.toBeNull();
      expect(out.springError!.isInputError).toBe(true);
      expect(out.springError!.message).toMatch(/key/i);
    });
  });

  it('its types resolve for a TypeScript consumer under moduleResolution nodenext and bundler', async () => {
    writeFileSync(join(project, 'consumer.ts'), TS_CONSUMER);
    const base = { strict: true, noEmit: true, types: [], lib: ['ES2022'], skipLibCheck: false };
    const configs = {
      'tsconfig.nodenext.json': { ...base, module: 'nodenext', moduleResolution: 'nodenext' },
      'tsconfig.bundler.json': { ...base, module: 'esnext', moduleResolution: 'bundler' },
    };
    // Both compiles at once: each is mostly waiting on the file system.
    const outputs = await Promise.all(
      Object.entries(configs).map(async ([name, compilerOptions]) => {
        writeFileSync(join(project, name), JSON.stringify({ compilerOptions, files: ['consumer.ts'] }));
        try {
          await execFileAsync(process.execPath, [TSC, '-p', name], { cwd: project, env: childEnv(), encoding: 'utf8' });
          return [name, ''];
        } catch (e) {
          return [name, String((e as { stdout?: string }).stdout || e)];
        }
      }),
    );
    expect(Object.fromEntries(outputs)).toEqual({ 'tsconfig.nodenext.json': '', 'tsconfig.bundler.json': '' });
  });

  it('a bundler (Vite) resolves it through exports and leaves out the modules an entry does not use', async () => {
    writeFileSync(
      join(project, 'entry.js'),
      `import { slerp } from '${PKG.name}';\nexport const half = slerp([1, 0, 0, 0], [0.5, 0, 0, Math.sqrt(3) / 2], 0.5);\n`,
    );
    await viteBuild({
      root: project,
      configFile: false,
      logLevel: 'silent',
      build: { outDir: join(project, 'bundle'), minify: false, lib: { entry: join(project, 'entry.js'), formats: ['es'], fileName: 'entry' } },
    });
    const bundle = readFileSync(join(project, 'bundle', 'entry.js'), 'utf8');
    expect(bundle).toContain('slerp');
    // The presets, Spring and the analysis layer are not reachable from slerp.
    for (const absent of ['perturbed-pendulum', 'createSpringSolver', 'springGradient', 'keyDerivativeJumps', 'unitNormDeviation']) expect(bundle).not.toContain(absent);
    const half = JSON.parse(run(process.execPath, ['--input-type=module', '-e', `import { half } from './bundle/entry.js'; console.log(JSON.stringify(half));`], project)) as Quat;
    expect(maxAbsDiff(half, [Math.sqrt(3) / 2, 0, 0, 0.5])).toBeLessThan(TOL);
  });
});

describe('the sideEffects field of package.json', () => {
  // Vite's resolver applies the nearest package.json's sideEffects to the app's own files too, so
  // `false` would let the site's build drop side-effect imports (custom element registration, CSS).
  // Patterns as Vite reads them: one without "/" matches at any depth, the rest relative to the package.
  const { sideEffects } = JSON.parse(readFileSync(resolve(ROOT, 'package.json'), 'utf8')) as { sideEffects: string[] };
  const hasSideEffects = createFilter(sideEffects.map((p) => (p.includes('/') ? p : `**/${p}`)), null, { resolve: ROOT });

  it('keeps every file of the app (src/, content/, CSS) side-effectful for the site build', () => {
    expect(Array.isArray(sideEffects)).toBe(true);
    const files = readdirSync(resolve(ROOT, 'src'), { recursive: true, encoding: 'utf8' }).filter((f) => /\.(ts|css)$/.test(f));
    expect(files.length).toBeGreaterThan(40);
    for (const f of files) expect(hasSideEffects(resolve(ROOT, 'src', f)), `src/${f}`).toBe(true);
  });

  it('marks every file the package ships (dist/lib) free of side effects, so bundlers drop unused modules', () => {
    for (const f of ['index.js', 'presets/index.js', 'spring/fast.js', 'quat/algebra.js']) {
      expect(hasSideEffects(resolve(ROOT, 'dist/lib', f)), `dist/lib/${f}`).toBe(false);
    }
  });
});
