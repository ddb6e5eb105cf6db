/**
 * A Vite plugin that turns `content/*.md` into the pages `chapters/<slug>.html`: served from memory by
 * the dev server (re-rendered on every request, full reload when a Markdown file changes) and emitted
 * as virtual HTML entries by `vite build`, so Vite bundles each page's CSS, KaTeX fonts and script.
 */
import { resolve } from 'node:path';
import type { Plugin, ViteDevServer } from 'vite';
import { buildSite, loadPages, pagePath } from './site.ts';

export interface ChaptersOptions {
  /** Project root (where `content/` and `chapters/` live). */
  readonly root: string;
}

/** Rollup inputs for every chapter page: name → absolute (virtual) HTML path. */
export function chapterInputs(root: string): Record<string, string> {
  const out: Record<string, string> = {};
  for (const p of loadPages(resolve(root, 'content'))) {
    out[`chapters/${p.meta.slug}`] = resolve(root, pagePath(p.meta.slug));
  }
  return out;
}

export function chaptersPlugin(opts: ChaptersOptions): Plugin {
  const contentDir = resolve(opts.root, 'content');
  const chaptersDir = resolve(opts.root, 'chapters');
  // The whole site is rendered at once (the contents page needs every chapter's headings) and kept
  // until a Markdown file changes.
  let cache: ReturnType<typeof buildSite> | undefined;
  const render = (path: string): string | undefined => (cache ??= buildSite(contentDir)).get(path)?.html;

  return {
    name: 'quatlab:chapters',
    resolveId(id) {
      if (id.startsWith(chaptersDir + '/') && id.endsWith('.html')) return id;
      return null;
    },
    load(id) {
      if (!id.startsWith(chaptersDir + '/') || !id.endsWith('.html')) return null;
      const html = render(pagePath(id.slice(chaptersDir.length + 1, -'.html'.length)));
      if (html === undefined) this.error(`no content page for ${id}`);
      return html;
    },
    configureServer(server: ViteDevServer) {
      server.watcher.add(contentDir);
      const invalidate = (file: string) => {
        if (!file.startsWith(contentDir) || !file.endsWith('.md')) return;
        cache = undefined;
        server.ws.send({ type: 'full-reload' });
      };
      for (const event of ['change', 'add', 'unlink'] as const) server.watcher.on(event, invalidate);
      server.middlewares.use(async (req, res, next) => {
        const url = (req.url ?? '').split(/[?#]/)[0];
        const m = /^\/chapters\/(?:([a-z0-9-]+)\.html)?$/.exec(url);
        if (!m) return next();
        try {
          const html = render(pagePath(m[1] ?? 'index'));
          if (html === undefined) return next();
          const out = await server.transformIndexHtml(req.url ?? url, html);
          res.setHeader('Content-Type', 'text/html; charset=utf-8');
          res.end(out);
        } catch (e) {
          next(e);
        }
      });
    },
  };
}
