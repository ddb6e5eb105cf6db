/**
 * Builds the script embed: `dist/embed/quatlab-widgets.js`, ONE classic script that registers every widget
 * of src/widgets/registry.ts and needs no other file and no other host. Its CSS is already inlined
 * (`widgets.css?inline` into each shadow root); this build also inlines the Spring worker, so a page on
 * another origin can run it (see src/embed/worker.ts), and checks the output: a single file, no
 * `import`/`fetch` of another file, no bare import. Run by `npm run build:embed` (part of `npm run build`);
 * the embed browser test calls `buildEmbed` into a scratch folder.
 */
import { readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build, transformWithEsbuild, type Plugin } from 'vite';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const EMBED_FILE = 'quatlab-widgets.js';

const SPAWN = resolve(ROOT, 'src/worker/spawn.ts');
const EMBED_WORKER = resolve(ROOT, 'src/embed/worker.ts');

/**
 * Resolves src/worker/spawn.ts (the site's same-origin module worker) to src/embed/worker.ts, which
 * exports `spawnSpringWorker` too: a blob worker inlined in the one file, with a main-thread fallback.
 * The site's worker module is then never part of the embed, so no worker URL next to the script ships.
 */
function inlineSpringWorker(): Plugin {
  return {
    name: 'quatlab-embed-inline-worker',
    enforce: 'pre',
    async resolveId(source, importer, options) {
      if (!importer || !source.includes('spawn')) return null;
      const r = await this.resolve(source, importer, { ...options, skipSelf: true });
      return r && r.id.split('?')[0] === SPAWN ? EMBED_WORKER : null;
    },
  };
}

/**
 * three.js announces itself as `window.__THREE__` (and warns when it finds one). The embed must add no
 * global but its element names and may share a page with the host's own three.js, so this build drops
 * that block. The embed test checks that no global appears.
 */
function noThreeGlobal(): Plugin {
  const block = /if \( typeof window !== 'undefined' \) \{\s*if \( window\.__THREE__ \) \{[\s\S]*?window\.__THREE__ = REVISION;\s*\}\s*\}/;
  return {
    name: 'quatlab-embed-no-three-global',
    transform(code, id) {
      if (!/[\\/]three[\\/]build[\\/]three\.core(\.min)?\.js$/.test(id.split('?')[0])) return null;
      if (!block.test(code)) {
        this.warn('build-embed: the window.__THREE__ block of three.js was not found; the embed test will tell if the global is back');
        return null;
      }
      return { code: code.replace(block, '/* window.__THREE__ left out by scripts/build-embed.ts */'), map: null };
    },
  };
}

export interface EmbedBuild {
  /** Absolute path of quatlab-widgets.js. */
  file: string;
  bytes: number;
}

/** Builds the embed into `outDir` (default dist/embed), emptying it first, and checks the result. */
export async function buildEmbed(outDir = resolve(ROOT, 'dist/embed'), opts: { minify?: boolean } = {}): Promise<EmbedBuild> {
  rmSync(outDir, { recursive: true, force: true });
  await build({
    root: ROOT,
    configFile: false,
    logLevel: 'warn',
    base: './',
    publicDir: false,
    plugins: [inlineSpringWorker(), noThreeGlobal()],
    define: { 'process.env.NODE_ENV': JSON.stringify('production') },
    worker: { format: 'es' },
    build: {
      outDir,
      emptyOutDir: true,
      minify: opts.minify ?? true,
      sourcemap: false,
      target: 'es2022',
      // Everything, fonts and images included, goes into the one file.
      assetsInlineLimit: Number.MAX_SAFE_INTEGER,
      copyPublicDir: false,
      // A classic script, not an ES module: a page loads a classic <script src> from any server, while a
      // module script from another origin (or into a sandboxed frame, whose origin is opaque) needs the
      // server to send Access-Control-Allow-Origin. The entry exports nothing, so the IIFE sets no global.
      lib: { entry: resolve(ROOT, 'src/embed/widgets.ts'), formats: ['iife'], name: 'quatlabWidgets', fileName: () => EMBED_FILE },
      rollupOptions: { output: { inlineDynamicImports: true } },
    },
  });
  const files = listFiles(outDir);
  if (files.length !== 1 || files[0] !== EMBED_FILE) {
    throw new Error(`build-embed: expected only ${EMBED_FILE} in ${outDir}, got ${files.join(', ')}`);
  }
  const file = join(outDir, EMBED_FILE);
  let js = readFileSync(file, 'utf8');
  // Vite's library mode keeps an ES bundle's whitespace; one esbuild pass makes it about 40% smaller.
  if (opts.minify ?? true) {
    js = (await transformWithEsbuild(js, file, { minify: true, target: 'es2022', legalComments: 'none' })).code;
    writeFileSync(file, js);
  }
  checkSelfContained(js);
  return { file, bytes: statSync(file).size };
}

function listFiles(dir: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((d) => d.isFile())
    .map((d) => relative(dir, join(d.parentPath, d.name)));
}

/**
 * Throws if the bundle imports another module or builds a URL of a file next to itself (it must need
 * nothing else). That no request leaves for another host is checked in the browser (tests/browser/embed.test.ts).
 */
export function checkSelfContained(js: string): void {
  const problems: string[] = [];
  if (/(^|[;\n}])\s*import\s*[\w{*"'`]/.test(js) || /\bimport\(\s*["'`]/.test(js)) problems.push('an import of another module');
  if (/new URL\(\s*["'`][^"'`]*\.js["'`]\s*,\s*import\.meta\.url/.test(js)) problems.push('a file URL next to the script');
  if (problems.length > 0) throw new Error(`build-embed: ${EMBED_FILE} is not self-contained: ${problems.join('; ')}`);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const t0 = performance.now();
  const r = await buildEmbed();
  console.log(`${relative(ROOT, r.file)}: ${(r.bytes / 1024).toFixed(0)} KiB in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
}
