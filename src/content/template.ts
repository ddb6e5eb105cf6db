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
}

function navLink(link: NavLink | undefined, rel: 'prev' | 'next'): string {
  if (!link) return '<span></span>';
  const arrow = rel === 'prev' ? '← ' : '';
  const after = rel === 'next' ? ' →' : '';
  const kind = rel === 'prev' ? 'Previous' : 'Next';
  return `<a class="pn-${rel}" rel="${rel}" href="${escapeHtml(link.href)}"><span class="pn-kind">${kind}</span>${arrow}${escapeHtml(link.label)}${after}</a>`;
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
<a class="skip" href="#content">Skip to the text</a>
<header class="site-header">
<a class="site-name" href="../index.html">quatlab</a>
<nav class="site-links" aria-label="Site">
<a href="../index.html">Explorer</a>
<a href="index.html"${p.isContents ? ' aria-current="page"' : ''}>Contents</a>
<a href="glossary.html"${p.isGlossary ? ' aria-current="page"' : ''}>Symbols</a>
</nav>
</header>
<main id="content" class="layout${p.toc ? '' : ' no-toc'}">
<header class="page-head">
${p.heading}
</header>
${p.toc}
<article class="prose">
${p.article}
</article>
<nav class="prev-next" aria-label="Chapters">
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
