/**
 * Builds the npm package's library into dist/lib/: ESM JavaScript and .d.ts declarations of
 * src/lib/index.ts and everything it imports, then checks that the emitted import graph is closed
 * (every relative import names an emitted file) and has no bare import at all, so neither three.js,
 * d3 nor any other package is in it. Run by `npm run build:lib`; the package test calls buildLib.
 */
import { existsSync, readFileSync, rmSync } from 'node:fs';
import { dirname, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import ts from 'typescript';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const LIB_TSCONFIG = resolve(ROOT, 'tsconfig.lib.json');

/** What buildLib emitted, after its checks passed. */
export interface LibBuild {
  outDir: string;
  /** Emitted .js modules reachable from index.js, relative to outDir. */
  modules: string[];
  /** Emitted .d.ts files reachable from index.d.ts, relative to outDir. */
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

  const js = emittedGraph(outDir, 'index.js');
  const dts = emittedGraph(outDir, 'index.d.ts');
  const problems = [
    ...[...js.bare, ...dts.bare].map((b) => `${b.file}: imports the package "${b.specifier}" (the library must import nothing outside itself)`),
    ...[...js.missing, ...dts.missing].map((m) => `${m.file}: imports "${m.specifier}", which was not emitted`),
  ];
  if (problems.length > 0) throw new Error(`library build: ${problems.join('; ')}`);
  return { outDir, modules: js.files, declarations: dts.files };
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href) {
  const t0 = performance.now();
  const out = buildLib();
  const ms = Math.round(performance.now() - t0);
  console.log(
    `${relative(ROOT, out.outDir)}: ${out.modules.length} modules and ${out.declarations.length} declaration files, no package imports (${ms} ms)`,
  );
}
