// Vite: the explorer (index.html), the iframe embed page (embed.html) and one page per chapter, generated from content/*.md by the
// chapters plugin in dev and in the build; base './' so dist works from any folder.
import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import { chapterInputs, chaptersPlugin } from './src/content/vite-plugin.ts';

const root = __dirname;

export default defineConfig({
  base: './',
  plugins: [chaptersPlugin({ root })],
  server: { port: 5173, host: '127.0.0.1' },
  // The chapter pages are virtual and load the widgets lazily, so name the entries whose imports the
  // dev server should pre-bundle up front (otherwise the first widget triggers a re-optimize and a reload).
  optimizeDeps: { entries: ['index.html', 'src/widgets/registry.ts', 'src/content/page.ts'] },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    rollupOptions: {
      input: { main: resolve(root, 'index.html'), embed: resolve(root, 'embed.html'), ...chapterInputs(root) },
      output: {
        // three.js in a chunk of its own, named so (tests/bench/pages.ts reports the bytes before it); the
        // widgets' code is split per widget by the dynamic imports of src/widgets/loaders.ts.
        manualChunks: (id) => (id.includes('/node_modules/three/') ? 'three' : undefined),
      },
    },
  },
});
