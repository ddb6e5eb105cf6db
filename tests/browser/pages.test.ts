/**
 * How the site's pages load (issue 12): each page downloads only the code of its widgets. On the dev
 * server every module is its own request, so the requests show the import graph the build splits by:
 * a page of flat SVG figures must not reach three.js, the Spring solver, the curve engine, the
 * explorer or the GIF encoder; the explorer page fetches the GIF encoder only on export. Chapter 6 stays
 * under 12,000 elements, counted as Lighthouse does (shadow roots included, once the first figures have
 * mounted; formulas as MathML only). The lazy loaders and the eager registry (the script embed's) list
 * the same classes.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, startSite, waitForExplorer, type Site } from './harness.ts';

/** Modules a page without 3-D views, Spring or the explorer must never request. */
const HEAVY: readonly [string, RegExp][] = [
  ['three.js', /\/node_modules\/(\.vite\/deps\/three|three\/)/],
  ['the 3-D views', /\/src\/scene\/(views|renderer|plot|object)\.ts/],
  ['the Spring solver', /\/src\/lib\/spring\//],
  ['the Spring worker', /\/src\/worker\//],
  ['the curve engine', /\/src\/widgets\/(engine|store|base)\.ts/],
  ['the explorer', /\/src\/widgets\/explorer\.ts/],
  ['the GIF encoder', /gifenc|\/src\/widgets\/gif\.ts/],
];

function heavyRequests(urls: readonly string[], allowed: readonly string[] = []): string[] {
  return urls.flatMap((u) => HEAVY.filter(([name, re]) => !allowed.includes(name) && re.test(u)).map(([name]) => `${name}: ${u}`));
}

describe.skipIf(!hasChromium)('page loading', () => {
  let site: Site;
  let browser: Browser;

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch()]);
    // Warm the dev server's dependency optimizer, so that no test sees a re-optimize reload.
    const warm = await browser.newPage();
    await warm.goto(site.url);
    await waitForExplorer(warm);
    await warm.close();
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  async function open(path: string, width = 1280): Promise<{ page: Page; urls: string[]; errors: string[] }> {
    const page = await browser.newPage({ viewport: { width, height: 900 }, reducedMotion: 'reduce' });
    const urls: string[] = [];
    page.on('request', (r) => urls.push(r.url()));
    const errors = collectErrors(page);
    await page.goto(site.url + path, { waitUntil: 'load' });
    return { page, urls, errors };
  }

  it('a page with one flat diagram loads its figure and none of three.js, Spring, the engine, the explorer or the GIF encoder', async () => {
    const { page, urls, errors } = await open('chapters/conventions.html');
    const figure = page.locator('figure.widget[data-widget="quat-rotate-vector"]');
    await figure.scrollIntoViewIfNeeded();
    await page.waitForFunction(() => document.querySelector('quat-rotate-vector')?.shadowRoot?.querySelector('svg') != null, undefined, { timeout: 30_000 });
    await page.waitForTimeout(500);
    expect(urls.some((u) => u.includes('/src/widgets/figures/rotate-vector.ts'))).toBe(true);
    expect(heavyRequests(urls)).toEqual([]);
    // Only the widget on the page is defined.
    expect(await page.evaluate(() => ['quat-explorer', 'quat-sphere', 'quat-calculator'].filter((t) => customElements.get(t)))).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a chapter of SVG figures (chapter 3, four figures) never reaches three.js or Spring either, when scrolled through', async () => {
    const { page, urls, errors } = await open('chapters/rotational-modalities.html');
    for (const f of await page.locator('figure.widget').all()) {
      await f.scrollIntoViewIfNeeded();
      await page.waitForTimeout(300);
    }
    await page.waitForFunction(() => ['quat-calculator', 'quat-double-cover', 'quat-power', 'quat-rotate-vector'].every((t) => customElements.get(t)), undefined, { timeout: 30_000 });
    expect(heavyRequests(urls)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the explorer page loads the explorer and three.js but no chapter figure, and the GIF encoder only on export', async () => {
    const { page, urls, errors } = await open('');
    await waitForExplorer(page);
    // three.js arrives once the 3-D views are near the viewport, after the curves.
    await expect.poll(() => urls.some((u) => /\/src\/scene\/views\.ts/.test(u)), { timeout: 30_000 }).toBe(true);
    expect(heavyRequests(urls, ['three.js', 'the 3-D views', 'the Spring solver', 'the Spring worker', 'the curve engine', 'the explorer'])).toEqual([]);
    expect(urls.filter((u) => u.includes('/src/widgets/figures/'))).toEqual([]);
    // The first GIF export fetches the encoder.
    await page.waitForFunction(() => (document.querySelector('quat-explorer') as HTMLElement & { parts: { object: { view: unknown } } }).parts.object.view != null, undefined, { timeout: 30_000 });
    await page.locator('quat-explorer').locator('button[title^="Download an animated GIF"]').click();
    await expect.poll(() => urls.some((u) => /\/src\/widgets\/gif\.ts/.test(u)), { timeout: 20_000 }).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('chapter 6 has fewer than 12,000 elements at load, and its formulas are MathML only', async () => {
    const { page, errors } = await open('chapters/interpolation.html');
    // As Lighthouse's dom-size counts them: every element, those in the widgets' shadow roots too, once
    // the figures near the first screen have mounted (the count has stopped changing for a second).
    const count = () =>
      page.evaluate(() => {
        const all = (root: Document | ShadowRoot): number =>
          [...root.querySelectorAll('*')].reduce((n, e) => n + 1 + (e.shadowRoot ? all(e.shadowRoot) : 0), 0);
        return all(document);
      });
    let elements = await count();
    for (let i = 0, last = -1; i < 16 && elements !== last; i++) {
      await page.waitForTimeout(1000);
      [last, elements] = [elements, await count()];
    }
    const r = await page.evaluate(() => ({
      math: document.getElementsByTagName('math').length,
      katexHtml: document.querySelectorAll('.katex-html').length,
    }));
    expect(elements).toBeLessThan(12_000);
    expect(r.math).toBeGreaterThan(400);
    expect(r.katexHtml).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });

  for (const width of [1280, 390]) {
    it(`a figure scrolled to far down a page stays where it was put while the prose above it is laid out for the first time (${width} wide)`, async () => {
      // The Embedding page's long attribute tables sit in a lazy run just above its complex-plane figure:
      // that run's guessed height (prose.css) grows by 1,300 px at 1280 and 4,000 px at 390 when first shown.
      const { page, errors } = await open('chapters/embedding.html', width);
      await page.evaluate(() => document.fonts.ready);
      const fig = 'figure[data-widget="quat-complex-plane"]';
      const top = () => page.evaluate((sel) => Math.round(document.querySelector(sel)!.getBoundingClientRect().top), fig);
      await page.evaluate((sel) => document.querySelector(sel)!.scrollIntoView({ block: 'center' }), fig);
      const put = await top();
      await page.waitForFunction((sel) => !!document.querySelector(`${sel} quat-complex-plane`)?.shadowRoot?.querySelector('svg'), fig, { timeout: 20_000 });
      await page.waitForTimeout(300);
      // Within a line of text (at 390 the figure moves by 7–8 px as its placeholder gives way to the widget;
      // without the rule it went 4,000 px down and never mounted).
      expect(Math.abs((await top()) - put), `moved from ${put}`).toBeLessThanOrEqual(16);
      expect(errors).toEqual([]);
      await page.close();
    });
  }

  it('the widget loaders and the eager registry list the same widgets with the same classes', async () => {
    const { page } = await open('chapters/conventions.html');
    // A string, so that the test runner does not rewrite the page's dynamic imports.
    const r = (await page.evaluate(`(async () => {
      const loaders = await import('/src/widgets/loaders.ts');
      const registry = await import('/src/widgets/registry.ts');
      const tags = Object.keys(loaders.WIDGET_LOADERS);
      const same = await Promise.all(tags.map(async (t) => (await loaders.WIDGET_LOADERS[t]()) === registry.WIDGET_ELEMENTS[t]));
      return { tags, registry: Object.keys(registry.WIDGET_ELEMENTS), different: tags.filter((_, i) => !same[i]) };
    })()`)) as { tags: string[]; registry: string[]; different: string[] };
    expect([...r.tags].sort()).toEqual([...r.registry].sort());
    expect(r.different).toEqual([]);
    await page.close();
  });
});
