/**
 * Markdown → static HTML for one chapter page: prose, KaTeX math, headings with ids and ¶ links,
 * widget figures, a per-page table of contents, previous/next links, all inside the site template.
 */
import MarkdownIt, { type MarkdownIt as Markdown, type Token } from 'markdown-it';
import { blocksPlugin, glossaryTable, type PageTitles } from './blocks.ts';
import { computedPlugin } from './computed.ts';
import { directivePlugin, type WidgetUse } from './directive.ts';
import { headingsPlugin, type Heading } from './headings.ts';
import { mathPlugin } from './math.ts';
import { pageShell } from './template.ts';

/** What a page's front matter says about it (see content/README in src/content/pages.ts). */
export interface PageMeta {
  /** File name without `.md`; the page is served at `chapters/<slug>.html`. */
  readonly slug: string;
  /** The report's chapter number or appendix letter ("3", "B"); empty for pages outside the report. */
  readonly number: string;
  /** The report's chapter title, or the page's own. */
  readonly title: string;
  /** Position in the site's reading order. */
  readonly order: number;
  /** One sentence for the contents page. */
  readonly summary: string;
}

export interface NavLink {
  readonly href: string;
  readonly label: string;
}

export interface SiteContext {
  readonly prev?: NavLink;
  readonly next?: NavLink;
  /** HTML that replaces a `::: contents` directive (the contents page's chapter list). */
  readonly contentsHtml?: string;
  /** Slug → display title of every page (the glossary table links the page that introduces a symbol). */
  readonly pageTitles?: PageTitles;
}

export interface RenderedBody {
  readonly html: string;
  readonly headings: readonly Heading[];
  readonly widgets: readonly WidgetUse[];
}

/** The markdown-it instance the site uses: HTML in Markdown off, typographic quotes on. */
export function createMarkdown(): Markdown {
  const md = new MarkdownIt({ html: false, linkify: false, typographer: true });
  // Curly quotes yes, but not the replacements rule: it turns the report's list labels "(c)" into "©".
  md.disable('replacements');
  md.use(mathPlugin).use(directivePlugin).use(blocksPlugin).use(computedPlugin).use(headingsPlugin);
  md.core.ruler.push('lead_in', leadIn);
  md.core.ruler.push('sections', sections);
  return md;
}

/** Source characters (about three phone screens of text) whose runs are laid out at once (see `sections`). */
const EAGER_CHARS = 3000;

/** The class of a run of prose between headings and figures (see `sections`). */
const SECTION_CLASS = 'prose-run';

/**
 * Groups the article's top-level blocks between headings and figures into `<div class="prose-run">`, which
 * prose.css gives `content-visibility: auto`: the browser lays out and paints only the runs near the
 * viewport. A long chapter's MathML took one layout of about half a second at load (and again when the
 * math font arrived); now only its first screen does. Headings and figures stay outside the runs, so the
 * contents column's section tracking and the figures' mounting (src/content/page.ts) see real positions.
 * The runs of the first EAGER_CHARS characters of source are laid out at once (class `prose-run` without
 * `lazy`): a run in the first screen laid out a frame late would move what follows it (layout shift).
 */
function sections(state: { tokens: Token[]; Token: new (type: string, tag: string, nesting: 0 | 1 | -1) => Token }): void {
  const out: Token[] = [];
  let open = false;
  let chars = 0;
  const html = (content: string) => {
    const t = new state.Token('html_block', '', 0);
    t.content = content;
    return t;
  };
  for (const t of state.tokens) {
    if (t.level === 0 && t.nesting >= 0) {
      const outside = t.type === 'heading_open' || t.type === 'widget_open';
      if (outside && open) out.push(html('</div>\n'));
      else if (!outside && !open) out.push(html(`<div class="${SECTION_CLASS}${chars > EAGER_CHARS ? ' lazy' : ''}">\n`));
      open = !outside;
    }
    chars += t.content.length;
    out.push(t);
  }
  if (open) out.push(html('</div>\n'));
  state.tokens = out;
}

/**
 * A bold run that opens a paragraph ("**Definition 17.**", a proof's "**Step 2: …**", also right after
 * "*Proof.*") is a lead-in label, set in the UI face by the class `lead-in` (src/content/prose.css).
 * CSS alone cannot tell it from a bold word after plain text: `:first-child` ignores text nodes.
 */
function leadIn(state: { tokens: Token[] }): void {
  const { tokens } = state;
  for (let i = 1; i < tokens.length; i++) {
    const inline = tokens[i]!;
    if (inline.type !== 'inline' || tokens[i - 1]!.type !== 'paragraph_open' || !inline.children) continue;
    const kids = inline.children;
    let k = 0;
    // Skip an opening "*Proof.*" (emphasis, then optional spaces).
    if (kids[0]?.type === 'em_open' && kids[2]?.type === 'em_close' && /^Proof\b/.test(kids[1]?.content ?? '')) {
      k = 3;
      while (kids[k]?.type === 'text' && kids[k]!.content.trim() === '') k++;
    }
    if (k === 0 && kids[0]?.type === 'text' && kids[0].content === '') k = 1;
    if (kids[k]?.type !== 'strong_open') continue;
    kids[k]!.attrJoin('class', 'lead-in');
    // "**Definition 6** and **proposition 7.**": a second label joined by "and" is part of the lead-in.
    const close = kids.findIndex((t, j) => j > k && t.type === 'strong_close');
    if (close > 0 && kids[close + 1]?.type === 'text' && kids[close + 1]!.content === ' and ' && kids[close + 2]?.type === 'strong_open') {
      kids[close + 2]!.attrJoin('class', 'lead-in');
    }
  }
}

const md = createMarkdown();

/** Render a page's Markdown (front matter already removed) to its article HTML. */
export function renderBody(markdown: string, site: SiteContext = {}): RenderedBody {
  const env: { headings?: Heading[]; widgets?: WidgetUse[] } = {};
  md.renderer.rules.contents_directive = () => site.contentsHtml ?? '';
  md.renderer.rules.glossary_directive = () => glossaryTable(site.pageTitles);
  const html = md.render(markdown, env);
  return { html, headings: env.headings ?? [], widgets: env.widgets ?? [] };
}

/** Inline Markdown (a heading's text with math) rendered without a paragraph. */
export function renderInline(source: string): string {
  return md.renderInline(source);
}

function pageToc(headings: readonly Heading[]): string {
  const items = headings.filter((h) => h.level === 2 || h.level === 3);
  if (items.length < 2) return '';
  const li = items
    .map((h) => `<li class="toc-l${h.level}"><a href="#${md.utils.escapeHtml(h.id)}">${renderInline(h.source)}</a></li>`)
    .join('\n');
  return `<nav class="page-toc" aria-label="On this page"><p class="toc-title">On this page</p><ol>\n${li}\n</ol></nav>`;
}

/** The full HTML document of a page whose body is already rendered. */
export function pageFromBody(body: RenderedBody, meta: PageMeta, site: SiteContext = {}): string {
  const h1 = body.headings.find((h) => h.level === 1);
  const m = /<h1[\s>][\s\S]*?<\/h1>\n?/.exec(body.html);
  return pageShell({
    title: h1 ? h1.text : meta.title,
    description: meta.summary,
    heading: m ? m[0] : '',
    article: m ? body.html.slice(0, m.index) + body.html.slice(m.index + m[0].length) : body.html,
    toc: pageToc(body.headings),
    prev: site.prev,
    next: site.next,
    isContents: meta.slug === 'index',
    isGlossary: meta.slug === 'glossary',
    slug: meta.slug,
  });
}

/** The full HTML document of one page: template, article, per-page contents, previous/next. */
export function renderPage(markdown: string, meta: PageMeta, site: SiteContext = {}): string {
  return pageFromBody(renderBody(markdown, site), meta, site);
}
