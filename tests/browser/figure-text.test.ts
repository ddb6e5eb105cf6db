/**
 * Every chapter figure reads cleanly on a phone (issue 12): on each chapter page at 390 CSS px, with every
 * figure mounted (scrolled into view one by one), no text in a figure (its widget's SVG and HTML, in its
 * shadow root or not, and the caption) is smaller than 11 CSS px, and no piece of text overlaps another.
 *
 * Text is measured as it is laid out: an HTML text node by the boxes of its lines (a Range's client rects),
 * an SVG `<text>` by its box (its tspans are part of it), a MathML formula as one box (its sub- and
 * superscripts sit on their base by design). Hidden text (display none, visibility hidden, opacity 0,
 * screen-reader-only) and the text of form controls do not count. Two boxes overlap when they share more
 * than 1.5 px both ways: line boxes of text set solid may touch by a pixel, labels that collide share far more.
 * The sweep runs without WebGL (the 3-D views draw their labels into the canvas, not as text).
 *
 * The overlap check leaves out the explorer's family (the explorer, its velocity chart and views used
 * alone): tests/browser/layout.test.ts holds their labels apart in the explorer. The energy chart used
 * alone (chapters 5 and 7), whose empty-chart note and dashed lines' labels share the plot, is checked here.
 */
import { readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, startSite, type Site } from './harness.ts';

const root = resolve(__dirname, '../..');
/** Widgets whose text overlaps are tested elsewhere (see the header); their text size is tested here. */
const CHART_WIDGETS = ['quat-explorer', 'quat-sphere', 'quat-object', 'quat-timeline'];
const CHAPTERS = readdirSync(resolve(root, 'content'))
  .filter((f) => f.endsWith('.md') && !f.startsWith('_'))
  .map((f) => `chapters/${f.replace(/\.md$/, '.html')}`);

interface FigureReport {
  /** The figure's widget and its place on the page. */
  what: string;
  widget: string;
  mounted: boolean;
  small: string[];
  overlaps: string[];
}

/** Mounts every figure of the page (one at a time, in view) and measures its text. */
async function measureFigures(page: Page): Promise<FigureReport[]> {
  const count = await page.evaluate(() => document.querySelectorAll('figure.widget').length);
  const out: FigureReport[] = [];
  for (let i = 0; i < count; i++) {
    await page.evaluate((k) => document.querySelectorAll('figure.widget')[k].scrollIntoView({ block: 'center' }), i);
    // Mounted: the slot holds the widget itself besides its template; then let it lay out and draw.
    const mounted = await page
      .waitForFunction(
        (k) => {
          const f = document.querySelectorAll('figure.widget')[k];
          const el = f.querySelector(':scope > .widget-slot > :not(template):not(.widget-placeholder)');
          return !!el && (!el.shadowRoot || el.shadowRoot.childElementCount > 0);
        },
        i,
        { timeout: 15_000 },
      )
      .then(
        () => true,
        () => false,
      );
    await page.waitForTimeout(250);
    out.push({ mounted, ...(await page.evaluate(measureFigure, i)) });
  }
  return out;
}

/** In the page: the text boxes of figure k, its too small text and its overlapping pieces. */
function measureFigure(k: number): { what: string; widget: string; small: string[]; overlaps: string[] } {
  const figure = document.querySelectorAll<HTMLElement>('figure.widget')[k];
  const what = `figure ${k + 1} (${figure.dataset.widget ?? '?'}${figure.id ? `#${figure.id}` : ''})`;
  type Box = { x: number; y: number; w: number; h: number; text: string; owner: Element };
  const boxes: Box[] = [];
  const small: string[] = [];
  const visible = (el: Element) =>
    el.checkVisibility({ opacityProperty: true, visibilityProperty: true }) && !el.closest('.sr-only, [aria-hidden="true"] .sr-only');
  const skipped = (el: Element) => !!el.closest('select, option, textarea, input, button, template, .sr-only, .visually-hidden');
  /** Font size on screen: the computed size times the SVG's scale (also of rotated text). */
  const screenPx = (el: Element) => {
    let px = parseFloat(getComputedStyle(el).fontSize);
    const m = el instanceof SVGGraphicsElement ? el.getScreenCTM() : null;
    if (m) px *= Math.hypot(m.a, m.b);
    return px;
  };
  const add = (r: DOMRect, text: string, owner: Element) => {
    if (r.width > 0.5 && r.height > 0.5) boxes.push({ x: r.x, y: r.y, w: r.width, h: r.height, text: text.trim().slice(0, 24), owner });
  };
  const visit = (rootNode: Node) => {
    const walker = document.createTreeWalker(rootNode, NodeFilter.SHOW_ELEMENT | NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      if (n instanceof Element) {
        if (n.shadowRoot) visit(n.shadowRoot);
        continue;
      }
      const text = n.textContent ?? '';
      const el = n.parentElement;
      if (!text.trim() || !el || skipped(el) || !visible(el)) continue;
      const math = el.closest('math');
      const svgText = el.closest('text');
      const px = screenPx(math ?? el);
      if (px < 10.99) small.push(`${el.tagName.toLowerCase()} ${px.toFixed(2)}px «${text.trim().slice(0, 30)}»`);
      if (math) {
        if (!boxes.some((b) => b.owner === math)) add(math.getBoundingClientRect(), math.textContent ?? '', math);
      } else if (svgText) {
        if (!boxes.some((b) => b.owner === svgText)) add(svgText.getBoundingClientRect(), svgText.textContent ?? '', svgText);
      } else {
        const range = document.createRange();
        range.selectNodeContents(n);
        for (const r of range.getClientRects()) add(r, text, el);
      }
    }
  };
  visit(figure);
  const overlaps: string[] = [];
  const T = 1.5;
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i];
      const b = boxes[j];
      if (a.owner === b.owner && !(a.owner instanceof SVGElement)) continue; // lines of one element
      const dx = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
      const dy = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
      if (dx > T && dy > T) overlaps.push(`«${a.text}» × «${b.text}» (${dx.toFixed(0)}×${dy.toFixed(0)} px)`);
    }
  }
  return { what, widget: figure.dataset.widget ?? '', small, overlaps };
}

describe.skipIf(!hasChromium)('chapter figures at 390 CSS px', () => {
  let site: Site;
  let browser: Browser;

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch(['--disable-webgl', '--disable-3d-apis'])]);
    // The dev server bundles the widgets' dependencies on first request: do that before any page is measured.
    const warm = await browser.newPage();
    await warm.goto(site.url);
    await warm.waitForFunction(() => customElements.get('quat-explorer') !== undefined, undefined, { timeout: 60_000 });
    await warm.close();
  }, 90_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  for (const path of CHAPTERS) {
    it(`${path}: no figure text under 11 px, no text over other text`, async () => {
      const page = await browser.newPage({ viewport: { width: 390, height: 844 }, reducedMotion: 'reduce' });
      const errors = collectErrors(page);
      try {
        await page.goto(site.url + path);
        await page.evaluate(() => document.fonts.ready);
        const figures = await measureFigures(page);
        expect({
          unmounted: figures.filter((f) => !f.mounted).map((f) => f.what),
          small: figures.flatMap((f) => f.small.map((s) => `${f.what}: ${s}`)),
          overlaps: figures.filter((f) => !CHART_WIDGETS.includes(f.widget)).flatMap((f) => f.overlaps.map((s) => `${f.what}: ${s}`)),
          errors,
        }).toEqual({ unmounted: [], small: [], overlaps: [], errors: [] });
      } finally {
        await page.close();
      }
    }, 240_000);
  }
});
