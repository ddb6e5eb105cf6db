/**
 * The HTML shell every chapter page shares: header with the site name, the explorer and the contents,
 * the article with its per-page contents beside it, previous/next links, and the two assets (prose
 * CSS with KaTeX's CSS and fonts bundled by Vite, and the small widget-mounting script).
 *
 * Asset URLs are root-absolute (`/src/content/…`): Vite serves them in dev and rewrites them to
 * relative, hashed files under `base: './'` in the build, so dist works from any folder.
 */
import { escapeHtml } from './escape.ts';
import type { NavLink } from './render.ts';

export interface ShellParts {
  readonly title: string;
  readonly description: string;
  /** The page's rendered h1, set above the contents column so narrow screens show it first. */
  readonly heading: string;
  /** The rendered body without its h1. */
  readonly article: string;
  readonly toc: string;
  readonly prev?: NavLink;
  readonly next?: NavLink;
  readonly isContents: boolean;
  /** The glossary of symbols, linked from every page's header. */
  readonly isGlossary?: boolean;
  /** The page's file name without `.html` (marks the Embedding page in the header). */
  readonly slug?: string;
}

function navLink(link: NavLink | undefined, rel: 'prev' | 'next'): string {
  if (!link) return '<span></span>';
  const arrow = rel === 'prev' ? '← ' : '';
  const after = rel === 'next' ? ' →' : '';
  const kind = rel === 'prev' ? 'Previous' : 'Next';
  return `<a class="pn-${rel}" rel="${rel}" href="${escapeHtml(link.href)}"><span class="pn-kind">${kind}</span>${arrow}${escapeHtml(link.label)}${after}</a>`;
}

/** Which page of the site is open, for the header's `aria-current`. */
export type SitePlace = 'explorer' | 'contents' | 'embedding' | 'glossary' | 'chapter';

/**
 * The one header of the site, on the explorer (index.html, which holds this same markup: a unit test
 * compares them) and on every chapter page: a skip link, the site's name and its four places.
 * `root` is the way from the page to the site's root folder (`./` or `../`).
 */
export function siteHeader(place: SitePlace, root: string): string {
  const link = (href: string, label: string, here: boolean) => `<a href="${root}${href}"${here ? ' aria-current="page"' : ''}>${label}</a>`;
  return `<a class="skip" href="#content">Skip to the content</a>
<header class="site-header">
<a class="site-name" href="${root}index.html">quatlab</a>
<nav class="site-links" aria-label="Site">
${link('index.html', 'Explorer', place === 'explorer')}
${link('chapters/index.html', 'Chapters', place === 'contents')}
${link('chapters/glossary.html', 'Symbols', place === 'glossary')}
${link('chapters/embedding.html', 'Embedding', place === 'embedding')}
</nav>
</header>`;
}

export function pageShell(p: ShellParts): string {
  const pageTitle = p.isContents ? 'Contents — quatlab' : `${p.title} — quatlab`;
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8" />
<meta name="viewport" content="width=device-width, initial-scale=1" />
<title>${escapeHtml(pageTitle)}</title>
<meta name="description" content="${escapeHtml(p.description)}" />
<link rel="icon" href="/favicon.svg" type="image/svg+xml" />
<link rel="apple-touch-icon" href="/apple-touch-icon.png" />
<link rel="preload" href="/src/content/fonts/quatlab-math.woff2" as="font" type="font/woff2" crossorigin />
<link rel="stylesheet" href="/src/content/prose.css" />
<script type="module" src="/src/content/page.ts"></script>
<noscript><style>.predict-answer[hidden] { display: block; } .predict-button { display: none; }</style></noscript>
</head>
<body class="chapter-page">
${siteHeader(p.isContents ? 'contents' : p.slug === 'embedding' ? 'embedding' : p.isGlossary ? 'glossary' : 'chapter', '../')}
<main id="content" class="layout${p.toc ? '' : ' no-toc'}">
<header class="page-head">
${p.heading}
</header>
${p.toc}
<article class="prose">
${p.article}
</article>
<nav class="prev-next" aria-label="Previous and next chapter">
${navLink(p.prev, 'prev')}
${navLink(p.next, 'next')}
</nav>
</main>
<footer class="site-footer">
<p>quatlab: an explorable of <em>Quaternions, Interpolation and Animation</em> (Dam, Koch &amp; Lillholm, DIKU-TR-98/5, 1998). The prose is written anew; equation, definition and proposition numbers are the report’s.</p>
</footer>
</body>
</html>
`;
}
