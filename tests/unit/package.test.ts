/**
 * The npm package (issue 14): builds dist/lib into a staging folder, packs it with `npm pack`, installs
 * the tarball into a fresh temporary project in which quatlab is the only installed package, and uses it
 * as a graphics programmer would: a Vite + three.js app under strict TypeScript (type-checked, built and
 * run), a Node ESM script, CommonJS `require` (refused with a message), the README examples (compiled
 * under strict TypeScript and run), and bundles of single entries whose size and contents are measured.
 * vite, three, typescript and @types/three come from this repository's node_modules through symlinks made
 * after the install, so no network is needed beyond what `npm ci` left in the cache.
 */
import { execFile, execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { createFilter, build as viteBuild } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { buildLib, NODE_ENGINES, REQUIRE_MESSAGE, ROOT, type LibBuild } from '../../scripts/build-lib.ts';
import { eulerToQuat, getPreset, maxAbsDiff, rotationDistance, slerp, spring, squad, squadControlPoints, type Quat } from '../../src/lib/index.ts';

const TOL = 1e-12;
const PKG = JSON.parse(readFileSync(resolve(ROOT, 'package.json'), 'utf8')) as { name: string; version: string; dependencies?: object; engines: { node: string } };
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

/** tsc -p in cwd; '' when it compiles, else its output. */
async function tsc(cwd: string, project: string): Promise<string> {
  try {
    await execFileAsync(process.execPath, [TSC, '-p', project], { cwd, env: childEnv(), encoding: 'utf8' });
    return '';
  } catch (e) {
    return String((e as { stdout?: string }).stdout || e);
  }
}

/** The ```ts blocks of a Markdown text. */
function tsBlocks(md: string): string[] {
  return [...md.matchAll(/```ts\n([\s\S]*?)```/g)].map((m) => m[1]!);
}

/** The Library section of the repository README (up to the next level-2 heading). */
function librarySection(): string {
  const readme = readFileSync(resolve(ROOT, 'README.md'), 'utf8');
  const start = readme.indexOf('\n## Library');
  const end = readme.indexOf('\n## ', start + 5);
  return readme.slice(start, end);
}

const TABLE51 = getPreset('table51').keys;
const SPRING_FRAMES = 25;

/** The Node ESM script of the fresh project; prints its results as JSON (doubles round-trip exactly). */
const NODE_CHECK = `
import { slerp, squad, squadControlPoints, spring, quatToMatrix, getPreset, InputError, eulerToQuat } from '${PKG.name}';
import { bandCholesky } from '${PKG.name}/internals';
const keys = getPreset('table51').keys;
const s = squadControlPoints(keys);
const r = spring(keys, ${SPRING_FRAMES});
const errors = {};
for (const [name, f] of Object.entries({
  spring: () => spring([[1, 0, 0, 0]], 5),
  euler: () => eulerToQuat([0, Math.PI / 2], 'XYZ'),
  slerp: () => slerp([1, 0, 0, 0], [NaN, 0, 0, 0], 0.5),
})) {
  try { f(); errors[name] = null; } catch (e) { errors[name] = { isInputError: e instanceof InputError, message: String(e.message) }; }
}
console.log(JSON.stringify({
  slerpHalf: slerp([1, 0, 0, 0], [0.5, 0, 0, Math.sqrt(3) / 2], 0.5),
  squad: [0, 0.25, 0.5, 1].map((h) => squad(keys[1], keys[2], s[1], s[2], h)),
  spring: { frames: Array.from(r.curve.frames), keyIndices: Array.from(r.curve.keyIndices), energy: r.energy, iterations: r.iterations },
  matrix: quatToMatrix([Math.SQRT1_2, Math.SQRT1_2, 0, 0]),
  internals: typeof bandCholesky,
  errors,
}));
`;

/** The Vite + three.js app's entry: strict TypeScript; prints its results (and shows them when there is a page). */
const APP_MAIN = `
import * as THREE from 'three';
import { eulerToQuat, framesToXYZW, fromXYZW, quatToMatrix4, sampleCurve, toThreeEuler, toXYZW, type Curve, type Quat } from '${PKG.name}';

const angles: [number, number, number] = [0.3, -0.7, 1.1];
const q: Quat = eulerToQuat(angles, 'xyz');
const e = toThreeEuler(angles, 'xyz');
const fromThree = new THREE.Quaternion().setFromEuler(new THREE.Euler(e.x, e.y, e.z, e.order));
const m4 = new THREE.Matrix4().makeRotationFromQuaternion(new THREE.Quaternion().fromArray(toXYZW(q)));
const curve: Curve = sampleCurve('squad', [[1, 0, 0, 0], q, [0, 1, 0, 0]], 31);
const values = framesToXYZW(curve.frames);
const track = new THREE.QuaternionKeyframeTrack('.quaternion', Array.from({ length: 31 }, (_, i) => i / 30), values);
const mixerTarget = new THREE.Object3D();
const mixer = new THREE.AnimationMixer(mixerTarget);
mixer.clipAction(new THREE.AnimationClip('turn', -1, [track])).play();
mixer.setTime(0.5);
const result = {
  quat: q,
  three: fromXYZW(fromThree.toArray()),
  matrixDiff: Math.max(...m4.elements.map((v, i) => Math.abs(v - quatToMatrix4(q)[i]!))),
  atHalf: fromXYZW(mixerTarget.quaternion.toArray()),
  frame15: [curve.frames[60]!, curve.frames[61]!, curve.frames[62]!, curve.frames[63]!],
  float32: values instanceof Float32Array,
};
if (typeof document !== 'undefined') document.body.textContent = JSON.stringify(result);
console.log(JSON.stringify(result));
`;

/**
 * Strict TypeScript for the app and the README examples. skipLibCheck spares re-checking @types/three's
 * own declarations (two minutes on this machine); quatlab's declarations are checked in full by the
 * consumer compile below, which has no three.js.
 */
const STRICT = { strict: true, noEmit: true, target: 'ES2022', lib: ['ES2022', 'DOM'], skipLibCheck: true, noUncheckedIndexedAccess: true, types: [] as string[] };

/** Compiled with skipLibCheck off under nodenext and bundler resolution; the @ts-expect-error lines fail if the types were missing or `any`. */
const TS_CONSUMER = `
import { slerp, spring, squad, squadControlPoints, alignVectors, InputError, type Curve, type MethodResult, type Quat } from '${PKG.name}';
import { bandCholesky } from '${PKG.name}/internals';
const q: Quat = slerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5);
const s: Quat[] = squadControlPoints([q, q, q]);
const m: Quat = squad(q, q, s[0]!, s[1]!, 0.5);
const r: MethodResult = spring([q, m], 5);
const c: Curve = r.curve;
const n: number = c.frames[0]! + (r.energy ?? 0) + alignVectors([[1, 0, 0]], [[0, 1, 0]]).rssd;
const e: RangeError = new InputError('x');
// @ts-expect-error the interpolation parameter h is a number
slerp(q, q, 'half');
// @ts-expect-error a quaternion has four components
const bad: Quat = [1, 0, 0];
export { n, bad, e, bandCholesky };
`;

interface NodeCheck {
  slerpHalf: Quat;
  squad: Quat[];
  spring: { frames: number[]; keyIndices: number[]; energy: number; iterations: number };
  matrix: number[][];
  internals: string;
  errors: Record<string, { isInputError: boolean; message: string } | null>;
}

describe(`the npm package ${PKG.name}, packed and installed into a fresh project`, () => {
  let tmp: string;
  let project: string;
  let lib: LibBuild;
  let packed: { filename: string; files: { path: string }[] };
  let installed: string[];

  beforeAll(() => {
    tmp = mkdtempSync(join(tmpdir(), 'quatlab-package-'));
    project = join(tmp, 'project');
    mkdirSync(join(project, 'src'), { recursive: true });
    // A staging copy, so the test neither writes the work tree's dist/ nor races another build of it.
    lib = buildLib(join(tmp, 'stage'));
    packed = (JSON.parse(run('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', tmp, lib.outDir], tmp)) as (typeof packed)[])[0]!;

    writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', version: '1.0.0', private: true, type: 'module' }));
    // --prefer-offline: the npm cache serves what it has (all of it after `npm ci`), the registry the rest.
    run('npm', ['install', '--no-audit', '--no-fund', '--prefer-offline', join(tmp, packed.filename)], project);
    installed = readdirSync(join(project, 'node_modules')).filter((f) => !f.startsWith('.'));
    // The tools of the app, from this repository (installed after quatlab, so npm never sees them).
    for (const dep of ['vite', 'three', 'typescript', '@types/three']) {
      mkdirSync(join(project, 'node_modules', dep, '..'), { recursive: true });
      symlinkSync(resolve(ROOT, 'node_modules', dep), join(project, 'node_modules', dep), 'dir');
    }
  }, 300_000);

  afterAll(() => {
    if (tmp) rmSync(tmp, { recursive: true, force: true });
  });

  it('installs no package besides quatlab: the package has no dependencies', () => {
    expect(installed).toEqual([PKG.name]);
    const pkg = JSON.parse(readFileSync(join(project, 'node_modules', PKG.name, 'package.json'), 'utf8')) as Record<string, unknown>;
    expect(pkg.dependencies).toBeUndefined();
    expect(pkg.peerDependencies).toBeUndefined();
    expect(pkg.engines).toEqual({ node: NODE_ENGINES });
    expect(PKG.engines.node).toBe(NODE_ENGINES);
    // The repository's own package.json lists three and d3 only for the site's build.
    expect(PKG.dependencies).toBeUndefined();
  });

  it('the tarball holds the modules, their declarations, package.json, the package README, LICENSE and require.cjs', () => {
    const paths = packed.files.map((f) => f.path);
    for (const p of ['package.json', 'README.md', 'LICENSE', 'require.cjs', 'index.js', 'index.d.ts', 'internals.js', 'internals.d.ts', 'quat/algebra.js', 'spring/fast.js']) {
      expect(paths).toContain(p);
    }
    for (const p of paths) expect(p).toMatch(/^(package\.json|README\.md|LICENSE|require\.cjs|.+\.(js|d\.ts))$/);
    for (const f of lib.modules) expect(existsSync(resolve(ROOT, 'src/lib', f.replace(/\.js$/, '.ts'))), `source of ${f}`).toBe(true);
    const readme = readFileSync(join(project, 'node_modules', PKG.name, 'README.md'), 'utf8');
    expect(readme).toBe(readFileSync(resolve(ROOT, 'src/lib/README.md'), 'utf8'));
    // The package README, not the development one: install, Node versions, the conventions table.
    expect(readme).toContain('npm install quatlab');
    expect(readme).toContain('Node 20 or later');
    expect(readme).toMatch(/\| Euler order `xyz`.*'ZYX'/);
    expect(readme).not.toContain('npm run bench');
  });

  describe('a Node ESM script', () => {
    let out: NodeCheck;
    beforeAll(() => {
      writeFileSync(join(project, 'check.mjs'), NODE_CHECK);
      out = JSON.parse(run(process.execPath, ['check.mjs'], project)) as NodeCheck;
    });

    it('slerp halfway from 1 to the 120° turn about z is the 60° turn [cos 30°, 0, 0, sin 30°] (eq. 6.13), to 1e-12', () => {
      expect(maxAbsDiff(out.slerpHalf, [Math.sqrt(3) / 2, 0, 0, 0.5])).toBeLessThan(TOL);
    });

    it('squad through Table 5.1 keys 1 and 2 is the key at h = 0 and 1 and eq. 6.14 in between, to 1e-12', () => {
      const s = squadControlPoints(TABLE51);
      const [q1, q2] = [TABLE51[1]!, TABLE51[2]!];
      expect(maxAbsDiff(out.squad[0]!, q1)).toBeLessThan(TOL);
      expect(maxAbsDiff(out.squad[3]!, q2)).toBeLessThan(TOL);
      for (const [i, h] of [[1, 0.25], [2, 0.5]] as const) {
        const expected = slerp(slerp(q1, q2, h), slerp(s[1]!, s[2]!, h), 2 * h * (1 - h));
        expect(maxAbsDiff(out.squad[i]!, expected)).toBeLessThan(TOL);
        expect(maxAbsDiff(out.squad[i]!, squad(q1, q2, s[1]!, s[2]!, h))).toBe(0);
      }
    });

    it('spring over Table 5.1 returns unit frames through the keys, the same curve as the source', () => {
      const f = out.spring.frames;
      expect(f.length).toBe(4 * SPRING_FRAMES);
      for (let i = 0; i < f.length; i += 4) expect(Math.abs(Math.hypot(f[i]!, f[i + 1]!, f[i + 2]!, f[i + 3]!) - 1)).toBeLessThan(TOL);
      const frame = (k: number): Quat => [f[4 * k]!, f[4 * k + 1]!, f[4 * k + 2]!, f[4 * k + 3]!];
      out.spring.keyIndices.forEach((k, j) => expect(rotationDistance(frame(k), TABLE51[j]!), `key ${j}`).toBeLessThan(TOL));
      const source = spring(TABLE51, SPRING_FRAMES);
      expect(out.spring.keyIndices).toEqual(Array.from(source.curve.keyIndices));
      expect(Math.max(...f.map((v, i) => Math.abs(v - source.curve.frames[i]!)))).toBeLessThan(TOL);
    });

    it('quatToMatrix of the 90° turn about x is [[1, 0, 0], [0, 0, −1], [0, 1, 0]], and quatlab/internals resolves', () => {
      const expected = [[1, 0, 0], [0, 0, -1], [0, 1, 0]];
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(Math.abs(out.matrix[r]![c]! - expected[r]![c]!)).toBeLessThan(TOL);
      expect(out.internals).toBe('function');
    });

    it("bad input throws the package's own InputError naming what is wrong, never NaN (the issue's three examples)", () => {
      expect(out.errors.spring).toMatchObject({ isInputError: true, message: expect.stringMatching(/key/i) });
      expect(out.errors.euler).toMatchObject({ isInputError: true, message: expect.stringMatching(/"XYZ" needs 3 angles, got \[0, 1\.57/) });
      expect(out.errors.slerp).toMatchObject({ isInputError: true, message: expect.stringMatching(/slerp: q has a non-finite component: q\[0\] is NaN/) });
    });
  });

  it('its declarations type-check for a consumer under moduleResolution nodenext and bundler, skipLibCheck off', async () => {
    writeFileSync(join(project, 'consumer.ts'), TS_CONSUMER);
    const base = { strict: true, noEmit: true, types: [], lib: ['ES2022'], skipLibCheck: false, noUncheckedIndexedAccess: true };
    const out = await Promise.all(
      Object.entries({ nodenext: { module: 'nodenext', moduleResolution: 'nodenext' }, bundler: { module: 'esnext', moduleResolution: 'bundler' } }).map(async ([k, o]) => {
        writeFileSync(join(project, `tsconfig.${k}.json`), JSON.stringify({ compilerOptions: { ...base, ...o }, files: ['consumer.ts'] }));
        return [k, await tsc(project, `tsconfig.${k}.json`)];
      }),
    );
    expect(Object.fromEntries(out)).toEqual({ nodenext: '', bundler: '' });
  }, 300_000);

  it("CommonJS require('quatlab') (and quatlab/internals) is refused with a message that says to use import", () => {
    for (const spec of [PKG.name, `${PKG.name}/internals`]) {
      const r = spawnSync(process.execPath, ['-e', `require(${JSON.stringify(spec)})`], { cwd: project, env: childEnv(), encoding: 'utf8' });
      expect(r.status).not.toBe(0);
      expect(r.stderr).toContain(REQUIRE_MESSAGE);
    }
    expect(REQUIRE_MESSAGE).toMatch(/use import/);
  });

  describe('a Vite + three.js app under strict TypeScript', () => {
    let output: string;
    beforeAll(async () => {
      writeFileSync(join(project, 'index.html'), '<!doctype html><html><head><title>app</title></head><body><script type="module" src="/src/main.ts"></script></body></html>\n');
      writeFileSync(join(project, 'src/main.ts'), APP_MAIN);
      writeFileSync(join(project, 'tsconfig.app.json'), JSON.stringify({ compilerOptions: { ...STRICT, module: 'esnext', moduleResolution: 'bundler', types: ['three'] }, files: ['src/main.ts'] }));
      await viteBuild({ root: project, configFile: false, logLevel: 'silent', build: { outDir: join(project, 'dist'), emptyOutDir: true, modulePreload: { polyfill: false } } });
      const assets = readdirSync(join(project, 'dist/assets')).filter((f) => f.endsWith('.js'));
      output = run(process.execPath, [join(project, 'dist/assets', assets[0]!)], project);
    }, 300_000);

    it('type-checks (strict, noUncheckedIndexedAccess)', async () => {
      expect(await tsc(project, 'tsconfig.app.json')).toBe('');
    }, 300_000);

    it("builds with Vite, and the built app's numbers agree with three.js: Euler 'xyz' = three 'ZYX', Matrix4, an AnimationClip track", () => {
      const r = JSON.parse(output) as { quat: Quat; three: Quat; matrixDiff: number; atHalf: Quat; frame15: Quat; float32: boolean };
      expect(rotationDistance(r.quat, eulerToQuat([0.3, -0.7, 1.1], 'xyz'))).toBeLessThan(TOL);
      expect(rotationDistance(r.three, r.quat)).toBeLessThan(1e-15);
      expect(r.matrixDiff).toBeLessThan(1e-15);
      // The mixer at t = 0.5 s plays frame 15 of the track (times i/30): Float32 values, so 1e-7.
      expect(r.float32).toBe(true);
      expect(rotationDistance(r.atHalf, r.frame15)).toBeLessThan(1e-7);
    });
  });

  describe('the README examples (package README and the repository README Library section)', () => {
    const blocks = [...tsBlocks(readFileSync(resolve(ROOT, 'src/lib/README.md'), 'utf8')), ...tsBlocks(librarySection())];

    it('there are examples to check', () => {
      expect(blocks.length).toBeGreaterThanOrEqual(3);
    });

    it('every example compiles under strict TypeScript and runs in Node without an error', async () => {
      const files = blocks.map((b, i) => {
        const name = `readme-${i}.ts`;
        // Each block is a module of its own (an export keeps it one even without imports).
        writeFileSync(join(project, name), `${b}\nexport {};\n`);
        return name;
      });
      writeFileSync(
        join(project, 'tsconfig.readme.json'),
        JSON.stringify({ compilerOptions: { ...STRICT, noEmit: false, outDir: 'readme-out', module: 'nodenext', moduleResolution: 'nodenext', types: ['three'] }, files }),
      );
      expect(await tsc(project, 'tsconfig.readme.json')).toBe('');
      for (const f of files) {
        const r = spawnSync(process.execPath, [join(project, 'readme-out', f.replace(/\.ts$/, '.js'))], { cwd: project, env: childEnv(), encoding: 'utf8' });
        expect(r.stderr, f).toBe('');
        expect(r.status, f).toBe(0);
      }
    }, 300_000);
  });

  describe('bundles of a single entry (Vite library build, minified and not)', () => {
    const ENTRIES: Record<string, string> = {
      slerp: `import { slerp } from '${PKG.name}';\nexport const r = slerp([1, 0, 0, 0], [0, 0, 0, 1], 0.5);\n`,
      sampleCurve: `import { sampleCurve } from '${PKG.name}';\nexport const r = sampleCurve('slerp', [[1, 0, 0, 0], [0, 0, 0, 1]], 9);\n`,
      spring: `import { spring } from '${PKG.name}';\nexport const r = spring([[1, 0, 0, 0], [0, 0, 0, 1]], 9);\n`,
    };
    const sizes: Record<string, number> = {};
    const plain: Record<string, string> = {};
    beforeAll(async () => {
      for (const [name, code] of Object.entries(ENTRIES)) {
        writeFileSync(join(project, `entry-${name}.js`), code);
        for (const minify of [true, false]) {
          const outDir = join(project, `bundle-${name}-${minify ? 'min' : 'plain'}`);
          await viteBuild({
            root: project,
            configFile: false,
            logLevel: 'silent',
            build: { outDir, minify, lib: { entry: join(project, `entry-${name}.js`), formats: ['es'], fileName: 'entry' } },
          });
          const text = readFileSync(join(outDir, 'entry.js'), 'utf8');
          if (minify) sizes[name] = Buffer.byteLength(text);
          else plain[name] = text;
        }
      }
      console.log(`minified bundle bytes: ${JSON.stringify(sizes)}`);
    }, 300_000);

    it('slerp alone and sampleCurve alone leave out both Spring solvers, the presets and the analysis layer', () => {
      for (const name of ['slerp', 'sampleCurve']) {
        for (const absent of ['createFastSolver', 'createPaperSolver', 'bandCholesky', 'tangentNewtonSystem', 'springGradient', 'perturbed-pendulum', 'keyDerivativeJumps']) {
          expect(plain[name], `${name} bundles ${absent}`).not.toContain(absent);
        }
      }
      expect(plain.spring).toContain('createFastSolver');
      expect(plain.spring).toContain('createPaperSolver');
    });

    // sampleCurve holds every closed-form method, since issue 15 also the Catmull–Rom, Kochanek–Bartels and
    // rotation splines and sampling at key times (48.9 kB when this bound was set); spring holds all of that too.
    it('slerp alone minifies to under 4 kB, sampleCurve (every closed-form method) under 55 kB, and both to less than spring', () => {
      expect(sizes.slerp).toBeLessThan(4_000);
      expect(sizes.sampleCurve).toBeLessThan(55_000);
      expect(sizes.sampleCurve! + 5_000).toBeLessThan(sizes.spring!);
    });
  });
});

describe('the sideEffects fields', () => {
  // Vite's resolver applies the nearest package.json's sideEffects to the app's own files too, so
  // `false` in the repository's package.json would let the site's build drop side-effect imports
  // (custom element registration, CSS). The published package (dist/lib/package.json) has `false`.
  const { sideEffects } = JSON.parse(readFileSync(resolve(ROOT, 'package.json'), 'utf8')) as { sideEffects: string[] };
  const hasSideEffects = createFilter(sideEffects.map((p) => (p.includes('/') ? p : `**/${p}`)), null, { resolve: ROOT });

  it('keeps every file of the app (src/, content/, CSS) side-effectful for the site build', () => {
    expect(Array.isArray(sideEffects)).toBe(true);
    const files = readdirSync(resolve(ROOT, 'src'), { recursive: true, encoding: 'utf8' }).filter((f) => /\.(ts|css)$/.test(f));
    expect(files.length).toBeGreaterThan(40);
    for (const f of files) expect(hasSideEffects(resolve(ROOT, 'src', f)), `src/${f}`).toBe(true);
  });
});
