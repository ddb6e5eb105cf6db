/**
 * The explorer in a real browser (Chromium with WebGL in software): it loads cleanly, draws, responds
 * to a real pointer drag and to the method picker, keeps its state in the URL, and survives a bad URL.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, pixelStats, startSite, waitForExplorer, type Site } from './harness.ts';

type Keys = number[][];

/** Rotation difference of two key lists: max over keys of min over ±q of the largest component difference. */
function keysDiff(a: Keys, b: Keys): number {
  if (a.length !== b.length) return Infinity;
  let worst = 0;
  a.forEach((q, i) => {
    const plus = Math.max(...q.map((c, j) => Math.abs(c - b[i][j])));
    const minus = Math.max(...q.map((c, j) => Math.abs(c + b[i][j])));
    worst = Math.max(worst, Math.min(plus, minus));
  });
  return worst;
}

const readKeys = (page: Page) => page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { keys: Keys }).keys);
const velocityPath = (page: Page, method: string) => page.locator(`quat-explorer quat-velocity svg path[data-method="${method}"]`).first().getAttribute('d');

describe.skipIf(!hasChromium)('the explorer in Chromium', () => {
  let site: Site;
  let browser: Browser;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch()]);
    page = await browser.newPage({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
    errors = collectErrors(page);
    await page.goto(site.url);
    await waitForExplorer(page);
  });

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('loads with no console error and shows every part', async () => {
    await page.waitForTimeout(300);
    expect(errors).toEqual([]);
    for (const part of ['quat-sphere', 'quat-object', 'quat-velocity', 'quat-energy']) {
      await expect(page.locator(`quat-explorer ${part}`).first().isVisible()).resolves.toBe(true);
    }
    const curves = await page.evaluate(() => Object.keys((document.querySelector('quat-explorer') as unknown as { curves: object }).curves));
    expect(curves).toEqual(expect.arrayContaining(['slerp', 'squad']));
  });

  it('draws a sphere canvas that is not blank (many colours, visible contrast)', async () => {
    // The canvas alone (its legend and hint are under the view, not over it), once three.js has drawn
    // it: a blank or flat-filled canvas has a handful of colours, the shaded sphere with its curves ~200.
    const drawn = async () => {
      const t = await pixelStats(page, 'quat-explorer quat-sphere canvas');
      return t.width > 200 && t.colors > 100 && t.stdev > 8;
    };
    await expect.poll(drawn, { timeout: 20_000 }).toBe(true);
    const o = await pixelStats(page, 'quat-explorer quat-object canvas');
    expect(o.colors).toBeGreaterThan(200);
  });

  it('a real pointer drag from screenPositionOfKey(1) moves key 1, changes curves and redraws the chart', async () => {
    const before = await readKeys(page);
    const curvesBefore = await page.evaluate(() => JSON.stringify((document.querySelector('quat-explorer') as unknown as { curves: object }).curves));
    const pathBefore = await velocityPath(page, 'squad');
    const p = await page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { screenPositionOfKey(i: number): { x: number; y: number } | null }).screenPositionOfKey(1));
    expect(p).not.toBeNull();
    const { x, y } = p as { x: number; y: number };
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 25, y - 20, { steps: 6 });
    await page.mouse.move(x + 45, y - 35, { steps: 6 });
    await page.mouse.up();
    await page.waitForTimeout(200);
    await expect.poll(() => velocityPath(page, 'squad')).not.toBe(pathBefore);
    const after = await readKeys(page);
    expect(keysDiff([before[1]], [after[1]])).toBeGreaterThan(0.02);
    expect(keysDiff([before[0], ...before.slice(2)], [after[0], ...after.slice(2)])).toBe(0);
    const curvesAfter = await page.evaluate(() => JSON.stringify((document.querySelector('quat-explorer') as unknown as { curves: object }).curves));
    expect(curvesAfter).not.toBe(curvesBefore);
    expect(await velocityPath(page, 'squad')).not.toBe(pathBefore);
    // The dragged key's handle followed the pointer.
    const moved = await page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { screenPositionOfKey(i: number): { x: number; y: number } }).screenPositionOfKey(1));
    expect(Math.hypot(moved.x - (x + 45), moved.y - (y - 35))).toBeLessThan(12);
    // A drag may lower the drawing resolution under software WebGL; once it stops, the still picture is sharp again.
    const sharp = () =>
      page.evaluate(() => {
        const c = (document.querySelector('quat-explorer') as unknown as { parts: { sphere: HTMLElement } }).parts.sphere.shadowRoot?.querySelector('.view canvas') as HTMLCanvasElement;
        return c.width / Math.floor(c.clientWidth * Math.min(devicePixelRatio, 1));
      });
    await expect.poll(sharp, { timeout: 5000 }).toBeGreaterThanOrEqual(1);
  });

  it('switching methods adds and removes a line in the velocity chart', async () => {
    expect(await page.locator('quat-explorer quat-velocity svg path[data-method="lineuler"]').count()).toBe(0);
    await page.locator('quat-explorer input[value="lineuler"]').check();
    await page.waitForFunction(() => 'lineuler' in (document.querySelector('quat-explorer') as unknown as { curves: object }).curves);
    await expect.poll(() => page.locator('quat-explorer quat-velocity svg path[data-method="lineuler"]').count()).toBe(1);
    const d = await velocityPath(page, 'lineuler');
    expect(d && d.length).toBeGreaterThan(100);
    await page.locator('quat-explorer input[value="slerp"]').uncheck();
    await expect.poll(() => page.locator('quat-explorer quat-velocity svg path[data-method="slerp"]').count()).toBe(0);
    const methods = await page.evaluate(() => Object.keys((document.querySelector('quat-explorer') as unknown as { curves: object }).curves));
    expect(methods).toContain('lineuler');
    expect(methods).not.toContain('slerp');
  });

  it('a URL copied after a change restores the same keys and methods in a new page', async () => {
    await page.waitForTimeout(300); // the URL is written 150 ms after the last change
    const url = page.url();
    expect(url).toMatch(/#keys=/);
    const keys = await readKeys(page);
    const page2 = await browser.newPage({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
    const errors2 = collectErrors(page2);
    await page2.goto(url);
    await waitForExplorer(page2);
    expect(keysDiff(await readKeys(page2), keys)).toBeLessThan(1e-6);
    const methods = await page2.evaluate(() => Object.keys((document.querySelector('quat-explorer') as unknown as { curves: object }).curves));
    expect(methods).toContain('lineuler');
    expect(methods).not.toContain('slerp');
    expect(errors2).toEqual([]);
    await page2.close();
  });

  it('a malformed URL shows a readable error inside the widget, keeps the URL as typed, and still draws', async () => {
    const page3 = await browser.newPage({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
    const bad = `${site.url}#keys=1,0,0,0;0,1,zz,0&methods=squad,warp&frames=300`;
    await page3.goto(bad);
    await waitForExplorer(page3);
    const box = page3.locator('quat-explorer .errors');
    await expect(box.isVisible()).resolves.toBe(true);
    const text = await box.innerText();
    expect(text).toMatch(/key 1 component y "zz" is not a finite number/);
    expect(text).toMatch(/unknown method "warp"/);
    await page3.waitForTimeout(300);
    expect(decodeURIComponent(page3.url())).toBe(bad);
    // The good parameter applied, the rest is the default state, and the page is drawn.
    const state = await page3.evaluate(() => {
      const el = document.querySelector('quat-explorer') as unknown as { keys: number[][]; curves: Record<string, { frames: unknown[] }> };
      return { keys: el.keys.length, methods: Object.keys(el.curves), frames: el.curves.slerp?.frames.length };
    });
    expect(state.keys).toBe(6);
    expect(state.frames).toBe(300);
    await expect.poll(async () => (await pixelStats(page3, 'quat-explorer quat-sphere canvas')).colors, { timeout: 20_000 }).toBeGreaterThan(100);
    await page3.close();
  });

  it('autoplay begins once every curve is final (Spring included), not while the page is still computing them', async () => {
    const p = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    try {
      // From the first script on: the time of each check, whether playback runs, and whether the
      // explorer's store still has a method without its final curve.
      await p.addInitScript(() => {
        const w = window as unknown as { __autoplay: { t: number; playing: boolean; pending: number }[] };
        w.__autoplay = [];
        const look = () => {
          const el = document.querySelector('quat-explorer') as unknown as { parts?: { object: { playing: boolean } }; store?: { computing: boolean; changeDetail(): { pending: string[] } } } | null;
          if (el?.parts && el.store) {
            const pending = el.store.computing ? 1 : el.store.changeDetail().pending.length;
            w.__autoplay.push({ t: performance.now(), playing: el.parts.object.playing, pending });
          }
          if (!w.__autoplay.some((s) => s.playing)) requestAnimationFrame(look);
        };
        requestAnimationFrame(look);
      });
      await p.goto(`${site.url}#methods=slerp,squad,spring&frames=2000`);
      await p.waitForFunction(() => (window as unknown as { __autoplay: { playing: boolean }[] }).__autoplay.some((s) => s.playing), undefined, { timeout: 15_000 });
      const seen = await p.evaluate(() => (window as unknown as { __autoplay: { t: number; playing: boolean; pending: number }[] }).__autoplay);
      const firstPlaying = seen.findIndex((s) => s.playing);
      // Curves were still on their way at some check, and playback never ran before the last of them.
      expect(seen.some((s) => s.pending > 0)).toBe(true);
      expect(seen.slice(0, firstPlaying).some((s) => s.playing)).toBe(false);
      const lastPending = seen.map((s) => s.pending > 0).lastIndexOf(true);
      expect(lastPending).toBeLessThan(firstPlaying);
      // Pressing Pause stops it for good: no autoplay comes back.
      await p.locator('quat-explorer quat-object button', { hasText: 'Pause' }).click();
      await p.waitForTimeout(500);
      expect(await p.evaluate(() => (document.querySelector('quat-explorer') as unknown as { parts: { object: { playing: boolean } } }).parts.object.playing)).toBe(false);
      // A script's pausePlayback() before the autoplay began cancels it too (the browser bench pauses so).
      await p.reload();
      await p.waitForFunction(() => !!(document.querySelector('quat-explorer') as unknown as { parts?: object } | null)?.parts);
      await p.evaluate(() => (document.querySelector('quat-explorer') as unknown as { parts: { object: { pausePlayback(): void } } }).parts.object.pausePlayback());
      await p.waitForTimeout(4000);
      expect(await p.evaluate(() => (document.querySelector('quat-explorer') as unknown as { parts: { object: { playing: boolean } } }).parts.object.playing)).toBe(false);
    } finally {
      await p.close();
    }
  });

  it('reduced motion stops autoplay; Play advances the frame, and the chart and sphere cursors follow it', async () => {
    expect(await page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { parts: { object: { playing: boolean } } }).parts.object.playing)).toBe(false);
    const cursors = () =>
      page.evaluate(() => {
        const el = document.querySelector('quat-explorer') as unknown as { store: { cursor: number }; parts: { velocity: HTMLElement; sphere: HTMLElement } };
        const line = el.parts.velocity.shadowRoot?.querySelector('.chart-cursor') as HTMLElement | null;
        const dot = el.parts.sphere.shadowRoot?.querySelector('.cursor-dot:not([hidden])') as HTMLElement | null;
        const num = (t: string | undefined) => Number(/translate3d\(([-\d.]+)px/.exec(t ?? '')?.[1] ?? NaN);
        return { frame: el.store.cursor, chartX: num(line?.style.transform), dot: dot?.style.transform ?? '' };
      });
    await page.locator('quat-explorer quat-object input[type="range"]').fill('0');
    const a = await cursors();
    await page.locator('quat-explorer quat-object button', { hasText: 'Play' }).click();
    await expect.poll(async () => (await cursors()).frame, { timeout: 10_000 }).toBeGreaterThan(a.frame + 10);
    await page.locator('quat-explorer quat-object button', { hasText: 'Pause' }).click();
    const b = await cursors();
    expect(await page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { parts: { object: { playing: boolean } } }).parts.object.playing)).toBe(false);
    // The chart's cursor line sits at the frame's x: it moved right with the frame.
    expect(b.chartX).toBeGreaterThan(a.chartX + 5);
    // Each shown curve has a cursor dot on the sphere, moved with the frame.
    expect(b.dot).not.toBe('');
    expect(b.dot).not.toBe(a.dot);
  });

  it('Copy link inside embed.html gives a site-root index.html link that reopens the same view', async () => {
    const page4 = await browser.newPage({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
    const errors4 = collectErrors(page4);
    // Record what the button writes to the clipboard (headless Chromium has no clipboard permission).
    await page4.addInitScript(() => {
      const w = window as unknown as { __copied: string[] };
      w.__copied = [];
      Object.defineProperty(navigator, 'clipboard', { value: { writeText: async (t: string) => void w.__copied.push(t) }, configurable: true });
    });
    await page4.goto(`${site.url}embed.html#widget=explorer&preset=cusp&methods=squad,spring&frames=250&ck=2.5`);
    await waitForExplorer(page4);
    // Change the view by its controls: Slerp on, Spring off, leaving Slerp, Squad: the library default, which index.html's attribute overrides.
    await page4.locator('quat-explorer input[value="slerp"]').check();
    await page4.locator('quat-explorer input[value="spring"]').uncheck();
    await page4.locator('quat-explorer button', { hasText: 'Copy link' }).click();
    await expect.poll(() => page4.evaluate(() => (window as unknown as { __copied: string[] }).__copied.length)).toBe(1);
    const link = await page4.evaluate(() => (window as unknown as { __copied: string[] }).__copied[0]);
    expect(link.startsWith(`${site.url}index.html#`)).toBe(true);
    const view = (p: Page) =>
      p.evaluate(() => {
        const el = document.querySelector('quat-explorer') as unknown as { keys: number[][]; curves: Record<string, { frames: unknown[] }>; store: { state: { ck: number; frames: number; preset?: string } } };
        return { keys: el.keys, methods: Object.keys(el.curves), frames: el.store.state.frames, ck: el.store.state.ck, preset: el.store.state.preset };
      });
    const before = await view(page4);
    expect(before.methods).toEqual(['slerp', 'squad']);
    const page5 = await browser.newPage({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
    const errors5 = collectErrors(page5);
    await page5.goto(link);
    await waitForExplorer(page5);
    await page5.waitForFunction(() => !('spring' in (document.querySelector('quat-explorer') as unknown as { curves: object }).curves));
    const after = await view(page5);
    expect(keysDiff(after.keys, before.keys)).toBeLessThan(1e-6);
    expect(after.methods).toEqual(['slerp', 'squad']);
    expect({ frames: after.frames, ck: after.ck, preset: after.preset }).toEqual({ frames: 250, ck: 2.5, preset: 'cusp' });
    expect(errors4).toEqual([]);
    expect(errors5).toEqual([]);
    await page4.close();
    await page5.close();
  });
});
