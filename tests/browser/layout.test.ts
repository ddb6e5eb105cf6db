/**
 * The explorer's figures read cleanly at 1280 and 390 CSS px: after a key is dragged the energy chart still
 * draws every method (Spring's run ends in a dot, a short run is labelled with its value), its iteration
 * ticks are whole numbers and its labels overlap neither each other nor the dots; the velocity readout
 * never covers the legend; the sphere has a legend of every mark and curve and nothing printed over the
 * view; and no text in the explorer is smaller than 11 CSS px.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, startSite, waitForExplorer, type Site } from './harness.ts';

type Explorer = HTMLElement & {
  keys: number[][];
  screenPositionOfKey(i: number): { x: number; y: number } | null;
  parts: { energy: HTMLElement & { svg: SVGSVGElement }; velocity: HTMLElement & { svg: SVGSVGElement }; sphere: HTMLElement };
};
type Rect = { x: number; y: number; w: number; h: number; what: string };

const intersect = (a: Rect, b: Rect) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
function overlapsOf(rects: Rect[]): string[] {
  const out: string[] = [];
  for (let i = 0; i < rects.length; i++) for (let j = i + 1; j < rects.length; j++) if (intersect(rects[i], rects[j])) out.push(`${rects[i].what} × ${rects[j].what}`);
  return out;
}

describe.skipIf(!hasChromium)('the explorer’s labels and charts', () => {
  let site: Site;
  let browser: Browser;

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch()]);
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
        await page.goto(site.url);
        await waitForExplorer(page);
        await page.waitForFunction(() => (document.querySelector('quat-explorer') as Explorer).screenPositionOfKey(2) !== null, undefined, { timeout: 30_000 });
      });
      afterAll(() => page?.close());

      it('after a key is dragged, the energy chart draws every method, Spring’s run ending in a dot, with whole-number ticks and clear labels', async () => {
        const p = (await page.evaluate(() => (document.querySelector('quat-explorer') as Explorer).screenPositionOfKey(2)))!;
        await page.mouse.move(p.x, p.y);
        await page.mouse.down();
        await page.mouse.move(p.x + 20, p.y + 12, { steps: 5 });
        await page.mouse.up();
        // Spring's warm re-solve finishes (its progress line says so).
        await page.waitForFunction(() => {
          const ex = document.querySelector('quat-explorer') as Explorer;
          return /Solved in/.test(ex.shadowRoot?.querySelector('.progress')?.textContent ?? '');
        }, undefined, { timeout: 30_000 });
        await page.waitForTimeout(300);
        const chart = await page.evaluate(() => {
          const svg = (document.querySelector('quat-explorer') as Explorer).parts.energy.svg;
          const box = (el: Element, what: string) => {
            const r = el.getBoundingClientRect();
            return { x: r.x, y: r.y, w: r.width, h: r.height, what };
          };
          return {
            path: svg.querySelector('.lines path[data-method="spring"]')?.getAttribute('d') ?? '',
            dot: svg.querySelectorAll('.lines circle.end[data-method="spring"]').length,
            refs: svg.querySelectorAll('.references line').length,
            ticks: [...svg.querySelectorAll('.axis-x .tick text')].map((t) => t.textContent ?? ''),
            labels: [...svg.querySelectorAll('.references text')].map((t) => box(t, t.textContent ?? '')),
            dots: [...svg.querySelectorAll('.lines circle.end')].map((c) => box(c, `dot ${c.getAttribute('data-method')}`)),
            short: svg.querySelectorAll('.references text.end-label').length,
            points: (svg.querySelector('.lines path[data-method="spring"]')?.getAttribute('d') ?? '').split(/[ML]/).filter(Boolean).length,
          };
        });
        expect(chart.path).toMatch(/^M/);
        expect(chart.dot).toBe(1);
        // Slerp and Squad as dashed levels, each named.
        expect(chart.refs).toBe(2);
        expect(chart.labels.filter((l) => /^(Slerp|Squad) /.test(l.what))).toHaveLength(2);
        // A run of one or two iterations is named with its value beside its dot.
        expect(chart.short).toBe(chart.points <= 2 ? 1 : 0);
        expect(chart.ticks.length).toBeGreaterThanOrEqual(2);
        for (const t of chart.ticks) expect(t).toMatch(/^\d+$/);
        expect(overlapsOf([...chart.labels, ...chart.dots])).toEqual([]);
      });

      it('the velocity readout never covers the legend, wherever the pointer is', async () => {
        const svg = page.locator('quat-explorer quat-velocity svg').first();
        await svg.scrollIntoViewIfNeeded();
        const b = (await svg.boundingBox())!;
        for (const fx of [0.2, 0.5, 0.85]) {
          await page.mouse.move(b.x + 58 + fx * (b.width - 74), b.y + b.height / 2);
          await page.waitForTimeout(120);
          const r = await page.evaluate(() => {
            const s = (document.querySelector('quat-explorer') as Explorer).parts.velocity.svg;
            const box = (el: Element, what: string) => {
              const q = el.getBoundingClientRect();
              return { x: q.x, y: q.y, w: q.width, h: q.height, what };
            };
            return { readout: [...s.querySelectorAll('.readout tspan')].map((t) => box(t, `readout ${t.textContent}`)), legend: [...s.querySelectorAll('.legend text')].map((t) => box(t, `legend ${t.textContent}`)) };
          });
          expect(r.readout.length).toBeGreaterThan(1);
          const hits = r.readout.flatMap((a) => r.legend.filter((l) => intersect(a, l)).map((l) => `${a.what} × ${l.what}`));
          expect(hits).toEqual([]);
        }
        await page.mouse.move(1, 1);
      });

      it('the sphere names its marks and curves in a legend under the view, and prints nothing over the view', async () => {
        const r = await page.evaluate(() => {
          const sphere = (document.querySelector('quat-explorer') as Explorer).parts.sphere;
          const root = sphere.shadowRoot!;
          return {
            legend: [...root.querySelectorAll('.legend li')].map((li) => li.textContent),
            overView: [...root.querySelectorAll('.views > .view:first-child > :not(canvas):not(.cursor-layer)')].map((e) => e.className),
          };
        });
        expect(r.legend).toEqual(['selected key', 'other keys', 'current frame (moves with playback)', 'Slerp', 'Squad', 'Spring']);
        expect(r.overView).toEqual([]);
      });

      it('the method choice comes before the charts it colours (on a phone: right after the 3-D views)', async () => {
        const top = (sel: string) => page.evaluate((q) => document.querySelector('quat-explorer')!.shadowRoot!.querySelector(q)!.getBoundingClientRect().top, sel);
        const [methods, charts, views] = await Promise.all([top('.methods-set'), top('.stage-charts'), top('.stage-views')]);
        if (width < 660) {
          expect(methods).toBeGreaterThan(views);
          expect(methods).toBeLessThan(charts);
        } else expect(methods).toBeLessThan(charts);
      });

      it('no text in the explorer is smaller than 11 CSS px', async () => {
        const small = await page.evaluate(() => {
          const out: string[] = [];
          const visit = (root: Document | ShadowRoot) => {
            for (const el of root.querySelectorAll('*')) {
              if (el.shadowRoot) visit(el.shadowRoot);
              const own = [...el.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && (n.textContent ?? '').trim() !== '');
              if (!own) continue;
              const r = el.getBoundingClientRect();
              if (r.width === 0 || r.height === 0 || (el as HTMLElement).closest?.('.sr-only')) continue;
              let px = parseFloat(getComputedStyle(el).fontSize);
              const m = el instanceof SVGElement ? (el as SVGGraphicsElement).getScreenCTM?.() : null;
              if (m) px *= Math.hypot(m.a, m.b); // the scale, also of rotated text
              if (px < 10.99) out.push(`${el.tagName.toLowerCase()} ${px.toFixed(1)}px «${(el.textContent ?? '').trim().slice(0, 30)}»`);
            }
          };
          visit(document.querySelector('quat-explorer')!.shadowRoot!);
          return out;
        });
        expect(small).toEqual([]);
        expect(errors).toEqual([]);
      });
    });
  }
});
