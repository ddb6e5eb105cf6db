/**
 * One site: the explorer (index.html) and every chapter page carry the same header, from one function
 * (siteHeader in src/content/template.ts), whose links all lead to pages that exist, with a skip link
 * to the page's main content.
 */
import { readFileSync } from 'node:fs';
import { posix, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { buildSite } from '../../src/content/site.ts';
import { siteHeader } from '../../src/content/template.ts';

const root = resolve(__dirname, '../..');
const site = buildSite(resolve(root, 'content'));
const index = readFileSync(resolve(root, 'index.html'), 'utf8');

const hrefs = (html: string) => [...html.matchAll(/href="([^"#]+)"/g)].map((m) => m[1]);

describe('the site header', () => {
  it('index.html holds siteHeader("explorer") verbatim, with its skip link target', () => {
    expect(index).toContain(siteHeader('explorer', './'));
    expect(index).toMatch(/<main id="content"/);
  });

  it('every chapter page holds siteHeader with the page marked current, and its skip link target', () => {
    for (const [path, p] of site) {
      const slug = posix.basename(path, '.html');
      const place = slug === 'index' ? 'contents' : slug === 'embedding' ? 'embedding' : slug === 'glossary' ? 'glossary' : 'chapter';
      expect(p.html, path).toContain(siteHeader(place, '../'));
      expect(p.html, path).toMatch(/<main id="content"/);
      expect((p.html.match(/aria-current="page"/g) ?? []).length, path).toBe(place === 'chapter' ? 0 : 1);
    }
  });

  it('links only to pages of the site, from the root and from chapters/', () => {
    const pages = new Set(['index.html', ...site.keys()]);
    for (const h of hrefs(siteHeader('explorer', './'))) expect(pages.has(posix.normalize(h)), h).toBe(true);
    for (const h of hrefs(siteHeader('chapter', '../'))) expect(pages.has(posix.join('chapters', h)), h).toBe(true);
  });
});
