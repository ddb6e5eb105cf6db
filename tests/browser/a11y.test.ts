/**
 * Every page of the site (the explorer, the contents and each chapter) at 1280 and 390 CSS px wide, with
 * its figures mounted by scrolling through it: axe-core finds no violation, and no display equation,
 * table or code block is cut off (each either fits its box or scrolls inside it, shows a scroll bar and
 * takes focus), and none scrolls over empty room when its formula fits; an equation’s number never sits on
 * the equation. Plus the keyboard’s way in: the skip link is the first Tab stop and the sphere is a few
 * Tab stops from the top of the explorer. The sweep
 * runs without WebGL (tests/browser/touch.test.ts and explorer.test.ts drive the 3-D views).
 */
import { readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, startSite, type Site } from './harness.ts';

const root = resolve(__dirname, '../..');
const AXE = readFileSync(resolve(root, 'node_modules/axe-core/axe.min.js'), 'utf8');
const PAGES = [
  'index.html',
  ...readdirSync(resolve(root, 'content'))
    .filter((f) => f.endsWith('.md') && !f.startsWith('_'))
    .map((f) => `chapters/${f.replace(/\.md$/, '.html')}`),
];

/** Scrolls a page from top to bottom in steps a figure's mounting margin (600 px) cannot miss, then back up. */
async function scrollThrough(page: Page): Promise<void> {
  // The height is read again at every step: a run of prose far from view has an estimated height until
  // it is first shown (content-visibility: auto, src/content/prose.css).
  const step = (await page.evaluate(() => innerHeight)) + 500;
  for (let y = 0; y < (await page.evaluate(() => document.documentElement.scrollHeight)); y += step) {
    await page.evaluate((top) => scrollTo(0, top), y);
    await page.waitForTimeout(80);
  }
  await page.evaluate(() => scrollTo(0, 0));
  await page.waitForTimeout(300);
}

interface BoxReport {
  what: string;
  fits: boolean;
  scrolls: boolean;
  focusable: boolean;
  scrollbar: string;
  tagOnFormula: boolean;
  emptyScroll: boolean;
}

/** Every display, prose table and code block: does it fit, and if not, does it scroll visibly and take focus? */
function boxes(page: Page): Promise<BoxReport[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.math-display, .prose-run > table, .prose-run > pre')].map((b) => {
      const cs = getComputedStyle(b);
      // The number (6.14) is text after the MathML formula (src/content/math.ts): it must not sit on it.
      const tr = b.querySelector<HTMLElement>('.eq-tag')?.getBoundingClientRect();
      const fr = b.querySelector('math')?.getBoundingClientRect();
      // How far right the display's formula and number reach, from the box's left inner edge.
      const reach = b.classList.contains('math-display')
        ? Math.max(0, ...[...b.children].map((k) => k.getBoundingClientRect().right)) - b.getBoundingClientRect().left - b.clientLeft + b.scrollLeft
        : 0;
      return {
        what: `${b.tagName.toLowerCase()}${b.id ? `#${b.id}` : ''} «${(b.textContent ?? '').slice(0, 40)}»`,
        fits: b.scrollWidth <= b.clientWidth + 1,
        scrolls: ['auto', 'scroll'].includes(cs.overflowX) && b.classList.contains('scrolls'),
        focusable: b.tabIndex >= 0 && b.hasAttribute('tabindex'),
        scrollbar: cs.scrollbarWidth,
        // The number starts after the formula, or sits on its own line under it.
        tagOnFormula: !!tr && !!fr && tr.width > 0 && tr.left < fr.right - 1 && tr.top < fr.bottom - 1 && tr.bottom > fr.top + 1,
        // A display that scrolls although its formula and number fit (over empty room, e.g. padding).
        emptyScroll: b.scrollWidth > b.clientWidth + 1 && reach > 0 && reach <= b.clientWidth + 1,
      };
    }),
  );
}

describe.skipIf(!hasChromium)('every page, for every reader', () => {
  let site: Site;
  let browser: Browser;

  beforeAll(async () => {
    // Without WebGL the 3-D views show their note instead of a canvas (a canvas has nothing for axe to
    // check); every control, chart, caption and label is the same, and the sweep takes a fraction of the time.
    [site, browser] = await Promise.all([startSite(), launch(['--disable-webgl', '--disable-3d-apis'])]);
  });

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  for (const width of [1280, 390]) {
    describe(`at ${width} px`, () => {
      let page: Page;
      let errors: string[];
      beforeAll(async () => {
        page = await browser.newPage({ viewport: { width, height: 900 }, reducedMotion: 'reduce' });
        errors = collectErrors(page);
      });
      afterAll(() => page?.close());

      for (const path of PAGES) {
        it(`${path}: no axe violation, no equation, table or code block cut off`, async () => {
          await page.goto(site.url + path, { waitUntil: 'domcontentloaded', timeout: 60_000 });
          await page.waitForFunction(() => document.fonts.status === 'loaded', undefined, { timeout: 60_000 });
          await scrollThrough(page);
          await page.addScriptTag({ content: AXE });
          const violations = await page.evaluate(async () => {
            const axe = (window as unknown as { axe: { run(ctx: Document, o: object): Promise<{ violations: { id: string; nodes: { target: unknown[] }[] }[] }> } }).axe;
            const r = await axe.run(document, { resultTypes: ['violations'] });
            return r.violations.map((v) => `${v.id}: ${v.nodes.map((n) => JSON.stringify(n.target)).slice(0, 4).join(' ')}`);
          });
          expect(violations).toEqual([]);
          const cut = (await boxes(page)).filter((b) => !b.fits && !(b.scrolls && b.focusable && b.scrollbar === 'thin'));
          expect(cut.map((b) => b.what)).toEqual([]);
          const all = await boxes(page);
          expect(all.filter((b) => b.tagOnFormula).map((b) => b.what), 'numbers on formulas').toEqual([]);
          expect(all.filter((b) => b.emptyScroll).map((b) => b.what), 'displays scrolling over empty room').toEqual([]);
          expect(errors).toEqual([]);
        }, 300_000);
      }
    });
  }

  it('the first Tab stop is a visible skip link to the content, and the sphere is the seventh Tab stop (after the site’s five links)', async () => {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
    await page.goto(site.url);
    await page.waitForFunction(() => customElements.get('quat-explorer') !== undefined);
    await page.keyboard.press('Tab');
    const skip = await page.evaluate(() => {
      const a = document.activeElement as HTMLAnchorElement;
      const r = a.getBoundingClientRect();
      return { cls: a.className, href: a.getAttribute('href'), visible: r.width > 0 && r.left >= 0 && r.top >= 0 && r.bottom <= innerHeight };
    });
    expect(skip).toEqual({ cls: 'skip', href: '#content', visible: true });
    /** The focused element, looking into shadow roots. */
    const focused = () =>
      page.evaluate(() => {
        let a: Element | null = document.activeElement;
        while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
        const host = (a?.getRootNode() as ShadowRoot | Document | undefined) instanceof ShadowRoot ? (a!.getRootNode() as ShadowRoot).host.tagName.toLowerCase() : 'page';
        return `in ${host} ${a?.getAttribute('role') ?? a?.tagName.toLowerCase()}`;
      });
    const seen = [await focused()];
    for (let k = 0; k < 6; k++) {
      await page.keyboard.press('Tab');
      seen.push(await focused());
    }
    expect(seen).toEqual(['in page a', 'in page a', 'in page a', 'in page a', 'in page a', 'in page a', 'in quat-sphere application']);
    await page.close();
  });
});
