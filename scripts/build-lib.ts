/**
 * Builds the npm package into dist/lib/: ESM JavaScript and .d.ts declarations of src/lib/index.ts (the
 * root export) and src/lib/internals.ts (`quatlab/internals`) and everything they import, then checks
 * that the emitted import graph is closed (every relative import names an emitted file) and has no bare
 * import at all, so neither three.js, d3 nor any other package is in it. dist/lib is the package itself:
 * it gets its own package.json (no dependencies), the package README (src/lib/README.md, not the
 * repository's), the LICENSE and require.cjs, which refuses `require('quatlab')` with a message.
 * `npm run build:lib` builds it; `npm run pack:lib` (this script with --pack) also runs `npm pack` on it
 * into dist/. The package test calls buildLib.
 */
import { execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import ts from 'typescript';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const LIB_TSCONFIG = resolve(ROOT, 'tsconfig.lib.json');
/** The package's own README, shipped as dist/lib/README.md. */
export const PACKAGE_README = resolve(ROOT, 'src/lib/README.md');
/** The Node versions the package supports (its package.json `engines`, the README's statement). */
export const NODE_ENGINES = '>=20';

/** The message `require('quatlab')` throws: the package is ESM only. */
export const REQUIRE_MESSAGE =
  "quatlab is an ES module and cannot be loaded with require(): use import { slerp } from 'quatlab' " +
  "(in CommonJS: const { slerp } = await import('quatlab'))";

/** The entry points: subpath → emitted module (without extension). */
export const ENTRIES = { '.': 'index', './internals': 'internals' } as const;

/** The package.json of dist/lib: the root package.json's identity, no dependencies, ESM exports. */
export function packageJson(): Record<string, unknown> {
  const root = JSON.parse(readFileSync(resolve(ROOT, 'package.json'), 'utf8')) as Record<string, unknown>;
  const exportsField: Record<string, unknown> = {};
  for (const [sub, base] of Object.entries(ENTRIES)) {
    exportsField[sub] = { types: `./${base}.d.ts`, require: './require.cjs', import: `./${base}.js`, default: `./${base}.js` };
  }
  exportsField['./package.json'] = './package.json';
  return {
    name: root.name,
    version: root.version,
    description:
      'Quaternion rotations and interpolation (Slerp, Squad, Spring and more) after Dam, Koch & Lillholm (1998): ' +
      'scalar-first [w, x, y, z], checked input, conversions to three.js, gl-matrix and scipy layouts. No dependencies.',
    keywords: ['quaternion', 'rotation', 'slerp', 'squad', 'interpolation', 'animation', 'euler', 'three.js', 'gl-matrix'],
    license: root.license,
    type: 'module',
    engines: { node: NODE_ENGINES },
    sideEffects: false,
    main: './index.js',
    types: './index.d.ts',
    exports: exportsField,
  };
}

/** Writes package.json, README.md, LICENSE and require.cjs into outDir, next to the emitted modules. */
export function writePackageFiles(outDir: string): void {
  writeFileSync(join(outDir, 'package.json'), `${JSON.stringify(packageJson(), null, 2)}\n`);
  copyFileSync(PACKAGE_README, join(outDir, 'README.md'));
  copyFileSync(resolve(ROOT, 'LICENSE'), join(outDir, 'LICENSE'));
  writeFileSync(
    join(outDir, 'require.cjs'),
    `'use strict';\n// quatlab is published as ES modules only; this file answers require('quatlab').\n` +
      `const e = new Error(${JSON.stringify(REQUIRE_MESSAGE)});\ne.code = 'ERR_REQUIRE_ESM';\nthrow e;\n`,
  );
}

/** What buildLib emitted, after its checks passed. */
export interface LibBuild {
  outDir: string;
  /** Emitted .js modules reachable from index.js or internals.js, relative to outDir. */
  modules: string[];
  /** Emitted .d.ts files reachable from index.d.ts or internals.d.ts, relative to outDir. */
  declarations: string[];
}

/** One import specifier of an emitted file. */
export interface EmittedImport {
  file: string;
  specifier: string;
}

/** './a/b.ts' → './a/b.js' (and .mts → .mjs, .cts → .cjs) for relative specifiers; anything else unchanged. */
export function rewriteTsSpecifier(spec: string): string {
  if (!spec.startsWith('./') && !spec.startsWith('../')) return spec;
  return spec.replace(/\.([mc]?)ts$/, (_, m: string) => `.${m}js`);
}

/**
 * The declaration counterpart of `rewriteRelativeImportExtensions`: TypeScript rewrites `.ts`
 * specifiers only in JavaScript output and leaves them in .d.ts files, which TypeScript before 5.0 and
 * other .d.ts readers reject. This rewrites them on the declaration AST (import/export declarations
 * and `import("…")` types), so both outputs name the same .js files.
 */
function rewriteDeclarationSpecifiers(ctx: ts.TransformationContext): (node: ts.SourceFile | ts.Bundle) => ts.SourceFile | ts.Bundle {
  const f = ctx.factory;
  const literal = (s: ts.Expression | undefined): ts.StringLiteral | undefined => {
    if (!s || !ts.isStringLiteral(s)) return undefined;
    const out = rewriteTsSpecifier(s.text);
    return out === s.text ? undefined : f.createStringLiteral(out);
  };
  const visit = (node: ts.Node): ts.Node => {
    if (ts.isImportDeclaration(node)) {
      const s = literal(node.moduleSpecifier);
      if (s) return f.updateImportDeclaration(node, node.modifiers, node.importClause, s, node.attributes);
    } else if (ts.isExportDeclaration(node)) {
      const s = literal(node.moduleSpecifier);
      if (s) return f.updateExportDeclaration(node, node.modifiers, node.isTypeOnly, node.exportClause, s, node.attributes);
    } else if (ts.isImportTypeNode(node) && ts.isLiteralTypeNode(node.argument)) {
      const s = literal(node.argument.literal as ts.Expression);
      if (s) {
        return f.updateImportTypeNode(node, f.createLiteralTypeNode(s), node.attributes, node.qualifier, node.typeArguments, node.isTypeOf);
      }
    }
    return ts.visitEachChild(node, visit, ctx);
  };
  return (node) => (ts.isSourceFile(node) ? (ts.visitEachChild(node, visit, ctx) as ts.SourceFile) : node);
}

function formatDiagnostics(diags: readonly ts.Diagnostic[]): string {
  return ts.formatDiagnostics(diags, {
    getCanonicalFileName: (f) => f,
    getCurrentDirectory: () => ROOT,
    getNewLine: () => '\n',
  });
}

/** Every module specifier of an emitted .js or .d.ts file (static, re-export, dynamic and type imports), by TypeScript's own scanner. */
export function importsOf(file: string): string[] {
  const info = ts.preProcessFile(readFileSync(file, 'utf8'), true, true);
  return info.importedFiles.map((r) => r.fileName);
}

/**
 * Walks the emitted graph from `entry` (a file in outDir) along relative specifiers. Returns the files
 * reached, the bare (package) imports and the relative imports naming no file.
 */
export function emittedGraph(outDir: string, entry: string): { files: string[]; bare: EmittedImport[]; missing: EmittedImport[] } {
  const seen = new Set<string>();
  const bare: EmittedImport[] = [];
  const missing: EmittedImport[] = [];
  const stack = [resolve(outDir, entry)];
  while (stack.length > 0) {
    const file = stack.pop()!;
    if (seen.has(file)) continue;
    seen.add(file);
    const rel = relative(outDir, file);
    for (const specifier of importsOf(file)) {
      if (!specifier.startsWith('./') && !specifier.startsWith('../')) {
        bare.push({ file: rel, specifier });
        continue;
      }
      // A .d.ts names its sibling declaration by the .js file it describes.
      const target = resolve(dirname(file), specifier);
      const onDisk = file.endsWith('.d.ts') ? target.replace(/\.js$/, '.d.ts') : target;
      if (existsSync(onDisk)) stack.push(onDisk);
      else missing.push({ file: rel, specifier });
    }
  }
  return { files: [...seen].map((f) => relative(outDir, f)).sort(), bare, missing };
}

/**
 * Compiles tsconfig.lib.json into outDir (default dist/lib, emptied first) and checks the result:
 * throws with the compiler's messages on a type error, and names the file and specifier of any bare
 * or unresolved import in the emitted JavaScript or declarations.
 */
export function buildLib(outDir = resolve(ROOT, 'dist/lib')): LibBuild {
  const read = ts.readConfigFile(LIB_TSCONFIG, (p) => ts.sys.readFile(p));
  if (read.error) throw new Error(formatDiagnostics([read.error]));
  const parsed = ts.parseJsonConfigFileContent(read.config, ts.sys, ROOT, { outDir }, LIB_TSCONFIG);
  if (parsed.errors.length > 0) throw new Error(formatDiagnostics(parsed.errors));

  rmSync(outDir, { recursive: true, force: true });
  const program = ts.createProgram({ rootNames: parsed.fileNames, options: parsed.options, projectReferences: parsed.projectReferences });
  const pre = ts.getPreEmitDiagnostics(program);
  if (pre.length > 0) throw new Error(`library build: type errors\n${formatDiagnostics(pre)}`);
  const emitted = program.emit(undefined, undefined, undefined, false, { afterDeclarations: [rewriteDeclarationSpecifiers] });
  if (emitted.emitSkipped || emitted.diagnostics.length > 0) {
    throw new Error(`library build: emit failed\n${formatDiagnostics(emitted.diagnostics)}`);
  }

  const graphs = Object.values(ENTRIES).flatMap((base) => [emittedGraph(outDir, `${base}.js`), emittedGraph(outDir, `${base}.d.ts`)]);
  const problems = graphs.flatMap((g) => [
    ...g.bare.map((b) => `${b.file}: imports the package "${b.specifier}" (the library must import nothing outside itself)`),
    ...g.missing.map((m) => `${m.file}: imports "${m.specifier}", which was not emitted`),
  ]);
  if (problems.length > 0) throw new Error(`library build: ${[...new Set(problems)].join('; ')}`);
  writePackageFiles(outDir);
  const union = (files: string[][]): string[] => [...new Set(files.flat())].sort();
  return {
    outDir,
    modules: union(graphs.filter((_, i) => i % 2 === 0).map((g) => g.files)),
    declarations: union(graphs.filter((_, i) => i % 2 === 1).map((g) => g.files)),
  };
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href) {
  const t0 = performance.now();
  const out = buildLib();
  const ms = Math.round(performance.now() - t0);
  console.log(
    `${relative(ROOT, out.outDir)}: ${out.modules.length} modules and ${out.declarations.length} declaration files, no package imports (${ms} ms)`,
  );
  if (process.argv.includes('--pack')) {
    const dest = resolve(ROOT, 'dist');
    const packed = execFileSync('npm', ['pack', '--pack-destination', dest, out.outDir], { cwd: ROOT, encoding: 'utf8' }).trim().split('\n').pop();
    console.log(`packed ${relative(ROOT, join(dest, packed ?? ''))}`);
  }
}
