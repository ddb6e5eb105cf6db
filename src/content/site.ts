/**
 * The chapter site as a whole: reads `content/*.md` with their front matter, orders them, and renders
 * every page with previous/next links and the contents page's chapter list.
 *
 * Front matter is a leading block of `key: value` lines between `---` lines:
 * `number` (report chapter or appendix letter, may be empty), `title`, `order`, `summary`.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { escapeHtml } from './escape.ts';
import { pageFromBody, renderBody, renderInline, type PageMeta, type RenderedBody } from './render.ts';

export interface SourcePage {
  readonly meta: PageMeta;
  /** Markdown after the front matter. */
  readonly markdown: string;
  /** Line of the Markdown's first line in the file (1-based), for error messages. */
  readonly firstLine: number;
  readonly file: string;
}

export class ContentError extends Error {}

/** Split a file into its front matter fields and its Markdown. */
export function parseFrontMatter(text: string, file: string): { fields: Record<string, string>; markdown: string; firstLine: number } {
  const lines = text.split('\n');
  if (lines[0].trim() !== '---') throw new ContentError(`${file}: must start with a front matter block (---)`);
  const end = lines.indexOf('---', 1);
  if (end < 0) throw new ContentError(`${file}: front matter is not closed with ---`);
  const fields: Record<string, string> = {};
  for (let i = 1; i < end; i++) {
    const m = /^([a-z]+):\s*(.*)$/.exec(lines[i]);
    if (!m) throw new ContentError(`${file}:${i + 1}: front matter line is not "key: value"`);
    fields[m[1]] = m[2].trim();
  }
  return { fields, markdown: lines.slice(end + 1).join('\n'), firstLine: end + 2 };
}

/** Read every page of a content directory, in reading order. */
export function loadPages(dir: string): SourcePage[] {
  const pages = readdirSync(dir)
    .filter((f) => f.endsWith('.md') && !f.startsWith('_'))
    .map((f) => {
      const file = join(dir, f);
      const { fields, markdown, firstLine } = parseFrontMatter(readFileSync(file, 'utf8'), f);
      for (const k of ['title', 'order', 'summary']) {
        if (!fields[k]) throw new ContentError(`${f}: front matter needs "${k}"`);
      }
      // The summary also fills <meta name="description">, where math cannot be typeset.
      if (fields.summary.includes('$')) throw new ContentError(`${f}: the summary must be plain text, without $ math`);
      const order = Number(fields.order);
      if (!Number.isFinite(order)) throw new ContentError(`${f}: order "${fields.order}" is not a number`);
      const meta: PageMeta = {
        slug: basename(f, '.md'),
        number: fields.number ?? '',
        title: fields.title,
        order,
        summary: fields.summary,
      };
      return { meta, markdown, firstLine, file };
    });
  pages.sort((a, b) => a.meta.order - b.meta.order);
  return pages;
}

/** "3 Two rotational modalities", "Appendix B Conversions", or the bare title. */
export function displayTitle(meta: PageMeta): string {
  if (!meta.number) return meta.title;
  return /^[A-Z]$/.test(meta.number) ? `Appendix ${meta.number} ${meta.title}` : `${meta.number} ${meta.title}`;
}

/** Output path of a page, relative to the site root. */
export function pagePath(slug: string): string {
  return `chapters/${slug}.html`;
}

function withLine(page: SourcePage, e: unknown): ContentError {
  const msg = (e as Error).message.replace(/line (\d+)/, (_, n: string) => `line ${Number(n) + page.firstLine - 1}`);
  return new ContentError(`${page.file}: ${msg}`);
}

function contentsList(pages: readonly SourcePage[], bodies: ReadonlyMap<string, RenderedBody>): string {
  const items = pages
    .filter((p) => p.meta.slug !== 'index')
    .map((p) => {
      const href = `${p.meta.slug}.html`;
      const sections = (bodies.get(p.meta.slug)?.headings ?? [])
        .filter((h) => h.level === 2)
        .map((h) => `<li><a href="${href}#${escapeHtml(h.id)}">${renderInline(h.source)}</a></li>`)
        .join('');
      return (
        `<li class="contents-chapter"><a class="contents-title" href="${href}">${escapeHtml(displayTitle(p.meta))}</a>` +
        `<p class="contents-summary">${renderInline(p.meta.summary)}</p>` +
        (sections ? `<ol class="contents-sections">${sections}</ol>` : '') +
        `</li>`
      );
    })
    .join('\n');
  return `<nav class="contents" aria-label="Chapters"><ol class="contents-list">\n${items}\n</ol></nav>\n`;
}

export interface BuiltPage {
  readonly page: SourcePage;
  readonly body: RenderedBody;
  readonly html: string;
}

/** Render every page of the content directory; keys are output paths (`chapters/<slug>.html`). */
export function buildSite(dir: string): Map<string, BuiltPage> {
  const pages = loadPages(dir);
  const bodies = new Map<string, RenderedBody>();
  const pageTitles = new Map(pages.map((p) => [p.meta.slug, displayTitle(p.meta)]));
  for (const p of pages) {
    try {
      bodies.set(p.meta.slug, renderBody(p.markdown, { pageTitles }));
    } catch (e) {
      throw withLine(p, e);
    }
  }
  const contentsHtml = contentsList(pages, bodies);
  const chapters = pages.filter((p) => p.meta.slug !== 'index');
  const out = new Map<string, BuiltPage>();
  for (const p of pages) {
    const i = chapters.indexOf(p);
    const link = (q: SourcePage | undefined) => (q ? { href: `${q.meta.slug}.html`, label: displayTitle(q.meta) } : undefined);
    const prev = p.meta.slug === 'index' ? undefined : i === 0 ? { href: 'index.html', label: 'Contents' } : link(chapters[i - 1]);
    const next = p.meta.slug === 'index' ? link(chapters[0]) : link(chapters[i + 1]);
    const site = { prev, next, contentsHtml, pageTitles };
    let body = bodies.get(p.meta.slug)!;
    // Only a page with a `::: contents` directive needs a second pass, now that the list exists.
    if (/^:::\s*contents\b/m.test(p.markdown)) {
      try {
        body = renderBody(p.markdown, site);
      } catch (e) {
        throw withLine(p, e);
      }
    }
    out.set(pagePath(p.meta.slug), { page: p, body, html: pageFromBody(body, p.meta, site) });
  }
  return out;
}
