/**
 * Every chapter page of content/: it renders, its h1 carries the report's chapter number and title,
 * no `$` math is left unrendered, every widget directive is known and valid, and every internal link
 * and anchor resolves (Observable Plot's docs test, applied to quatlab's chapters).
 */
import { existsSync } from 'node:fs';
import { posix, resolve } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { buildSite, displayTitle, type BuiltPage } from '../../src/content/site.ts';
import { pendingWidgets, WIDGETS } from '../../src/content/widgets.ts';

const root = resolve(__dirname, '../..');

/** The pages the report asks for: chapters 1–8, appendices A–C, the derivative page, the contents. */
const EXPECTED = [
  ['1', 'Introduction'],
  ['2', 'Geometric transformations'],
  ['3', 'Two rotational modalities'],
  ['4', 'A comparison of quaternions, Euler angles and matrices'],
  ['5', 'Visualizing interpolation curves'],
  ['6', 'Interpolation of rotation'],
  ['7', 'Squad and Spring'],
  ['8', 'The Big Picture'],
  ['A', 'Conventions'],
  ['B', 'Conversions'],
  ['C', 'Implementation'],
];

let site: Map<string, BuiltPage>;
beforeAll(() => {
  site = buildSite(resolve(root, 'content'));
});

function ids(html: string): Set<string> {
  return new Set([...html.matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]));
}

/** Page HTML with code, KaTeX's TeX annotations and the widget templates' attributes removed. */
function visibleText(html: string): string {
  return html
    .replace(/<annotation[\s\S]*?<\/annotation>/g, '')
    .replace(/<code>[\s\S]*?<\/code>/g, '')
    .replace(/<pre>[\s\S]*?<\/pre>/g, '')
    .replace(/<[^>]+>/g, ' ');
}

describe('chapter pages', () => {
  it('include every chapter and appendix of the report, the derivative page and the contents', () => {
    const titles = [...site.values()].map((p) => [p.page.meta.number, p.page.meta.title]);
    for (const e of EXPECTED) expect(titles).toContainEqual(e);
    expect(site.has('chapters/index.html')).toBe(true);
    expect(site.has('chapters/derivative.html')).toBe(true);
  });

  it('each carry an h1 with the report number and title, and a <title> to match', () => {
    for (const [path, p] of site) {
      const h1s = p.body.headings.filter((h) => h.level === 1);
      expect(h1s, path).toHaveLength(1);
      if (p.page.meta.slug === 'index') continue;
      expect(h1s[0].text, path).toBe(displayTitle(p.page.meta));
      expect(p.html, path).toContain(`<title>${displayTitle(p.page.meta).replace(/&/g, '&amp;')} — quatlab</title>`);
    }
  });

  it('show no unrendered $ math outside code', () => {
    for (const [path, p] of site) {
      const text = visibleText(p.html);
      const at = text.indexOf('$');
      expect(at < 0 ? '' : text.slice(Math.max(0, at - 60), at + 60), path).toBe('');
    }
  });

  it('render math as KaTeX HTML and MathML, with no KaTeX error box', () => {
    for (const [path, p] of site) {
      expect(p.html, path).not.toContain('katex-error');
      const spans = (p.html.match(/class="katex"/g) ?? []).length;
      const maths = (p.html.match(/<math[\s>]/g) ?? []).length;
      expect(maths, path).toBe(spans);
    }
  });

  it('keep report equation numbers as anchors (eq-6.14 lives on the interpolation page)', () => {
    const ch6 = [...site.values()].find((p) => p.page.meta.number === '6')!;
    for (const tag of ['6.1', '6.4', '6.13', '6.14', '6.15', '6.23', '6.26', '6.28']) {
      expect(ids(ch6.html).has(`eq-${tag}`), tag).toBe(true);
    }
  });

  it('name only known widgets with known attributes and valid values', () => {
    // buildSite throws on an invalid directive; here we check that the figures are really there.
    const used = new Set<string>();
    for (const p of site.values()) for (const w of p.body.widgets) used.add(w.id);
    for (const id of used) expect(WIDGETS[id], id).toBeDefined();
    expect(used.has('quat-explorer')).toBe(true);
  });

  it('use every widget the registry lists (a listed widget no page uses is dead weight)', () => {
    const used = new Set<string>();
    for (const p of site.values()) for (const w of p.body.widgets) used.add(w.id);
    expect(Object.keys(WIDGETS).filter((id) => !used.has(id))).toEqual([]);
  });

  it('resolve every internal link and anchor', () => {
    const broken: string[] = [];
    for (const [path, p] of site) {
      for (const m of p.html.matchAll(/\shref="([^"]*)"/g)) {
        const href = m[1].replace(/&amp;/g, '&');
        if (href.startsWith('data:')) continue; // inline (the empty favicon): no request
        if (/^[a-z]+:/.test(href)) {
          if (!href.startsWith('https://')) broken.push(`${path}: non-https external link ${href}`);
          continue;
        }
        if (href.startsWith('/src/')) continue; // assets, rewritten by Vite
        if (href.startsWith('/')) {
          // public/ files (favicon, icons): served at the root, copied by the build, linked relatively in dist
          if (!existsSync(resolve(root, 'public', href.slice(1)))) broken.push(`${path}: ${href} (no public${href})`);
          continue;
        }
        const [file, anchor] = href.split('#');
        const target = file === '' ? path : posix.normalize(posix.join(posix.dirname(path), file));
        const page = site.get(target);
        if (!page) {
          if (!existsSync(resolve(root, target))) broken.push(`${path}: ${href} (no ${target})`);
          continue;
        }
        if (anchor && !ids(page.html).has(decodeURIComponent(anchor))) broken.push(`${path}: ${href} (no #${anchor})`);
      }
    }
    expect(broken).toEqual([]);
  });

  it('load nothing from another host', () => {
    for (const [path, p] of site) expect(p.html, path).not.toMatch(/\s(src|href)="(https?:)?\/\/[^"]*\.(js|css|woff2?|png|svg)"/);
  });

  it('list the widgets still pending (inert figures until their elements exist)', () => {
    const pending = pendingWidgets();
    // Not a failure: the list documents what the pages name but src/widgets does not build yet.
    console.info(`pending widgets (${pending.length}): ${pending.join(', ')}`);
    for (const id of pending) expect(WIDGETS[id].implemented).toBe(false);
  });
});
