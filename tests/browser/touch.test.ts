/**
 * The sphere view on a touch screen (Chromium's touch emulation, touches sent through the DevTools
 * protocol, so the browser's own scrolling and touch-action decide what happens) and with a mouse wheel:
 * a vertical swipe over the view scrolls the page, a swipe that starts on a key drags the key instead,
 * and the wheel zooms only once the view has been clicked.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, BrowserContext, CDPSession, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, startSite, waitForExplorer, type Site } from './harness.ts';

type Explorer = HTMLElement & { keys: number[][]; screenPositionOfKey(i: number): { x: number; y: number } | null };
type Pt = { x: number; y: number };

/** One finger from `from` to `to` in `steps` moves, as a phone reports it. */
async function swipe(cdp: CDPSession, from: Pt, to: Pt, steps = 12): Promise<void> {
  const at = (k: number) => [{ x: from.x + ((to.x - from.x) * k) / steps, y: from.y + ((to.y - from.y) * k) / steps, id: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let k = 1; k <= steps; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(k) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

const keyPositions = (page: Page) =>
  page.evaluate(() => {
    const el = document.querySelector('quat-explorer') as Explorer;
    return el.keys.map((_, i) => el.screenPositionOfKey(i));
  });

describe.skipIf(!hasChromium)('the sphere view under touch and wheel', () => {
  let site: Site;
  let browser: Browser;
  let context: BrowserContext;
  let page: Page;
  let cdp: CDPSession;
  let errors: string[];
  /** The canvas's box in client coordinates, with the page scrolled so the view is on screen. */
  let box: { x: number; y: number; width: number; height: number };

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch()]);
    context = await browser.newContext({ viewport: { width: 390, height: 800 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1, reducedMotion: 'reduce' });
    page = await context.newPage();
    errors = collectErrors(page);
    cdp = await context.newCDPSession(page);
    await page.goto(site.url);
    await waitForExplorer(page);
    await page.waitForFunction(() => {
      const el = document.querySelector('quat-explorer') as Explorer;
      return el.keys.every((_, i) => el.screenPositionOfKey(i) !== null);
    }, undefined, { timeout: 20_000 });
    box = (await page.locator('quat-explorer quat-sphere canvas').first().boundingBox())!;
  });

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  /** A point of the canvas at least 40 px from every key handle, in its middle third of height. */
  async function emptySpot(): Promise<Pt> {
    const keys = (await keyPositions(page)) as Pt[];
    for (let fy = 0.55; fy < 0.95; fy += 0.05) {
      for (let fx = 0.1; fx < 0.95; fx += 0.05) {
        const p = { x: box.x + fx * box.width, y: box.y + fy * box.height };
        if (keys.every((k) => Math.hypot(k.x - p.x, k.y - p.y) > 40)) return p;
      }
    }
    throw new Error('no spot of the sphere view is clear of key handles');
  }

  it('a vertical swipe over the sphere view, away from the keys, scrolls the page', async () => {
    const before = await page.evaluate(() => scrollY);
    const p = await emptySpot();
    const keys = await page.evaluate(() => (document.querySelector('quat-explorer') as Explorer).keys);
    await swipe(cdp, p, { x: p.x, y: p.y - 220 });
    await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(before + 100);
    // The swipe did not move a key.
    expect(await page.evaluate(() => (document.querySelector('quat-explorer') as Explorer).keys)).toEqual(keys);
    await page.locator('quat-explorer quat-sphere canvas').first().scrollIntoViewIfNeeded();
    box = (await page.locator('quat-explorer quat-sphere canvas').first().boundingBox())!;
  });

  it('a swipe that starts on a key handle drags the key and leaves the page where it was', async () => {
    const keys = await page.evaluate(() => (document.querySelector('quat-explorer') as Explorer).keys);
    const positions = (await keyPositions(page)) as Pt[];
    // The key nearest the view's centre, so that the drag stays on the sphere.
    const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
    const k = positions.reduce((b, p, i) => (Math.hypot(p.x - c.x, p.y - c.y) < Math.hypot(positions[b].x - c.x, positions[b].y - c.y) ? i : b), 0);
    const before = await page.evaluate(() => scrollY);
    await swipe(cdp, positions[k], { x: positions[k].x + 10, y: positions[k].y + 60 });
    await page.waitForTimeout(300);
    expect(await page.evaluate(() => scrollY)).toBe(before);
    const after = await page.evaluate(() => (document.querySelector('quat-explorer') as Explorer).keys);
    const moved = Math.max(...after[k].map((v, j) => Math.abs(v - keys[k][j])));
    expect(moved).toBeGreaterThan(0.05);
    // Only that key moved.
    after.forEach((q, i) => {
      if (i !== k) expect(q).toEqual(keys[i]);
    });
  });

  it('the mouse wheel over the view scrolls the page until the view is clicked, then zooms the view', async () => {
    const mousePage = await browser.newPage({ viewport: { width: 1280, height: 800 }, reducedMotion: 'reduce' });
    const mouseErrors = collectErrors(mousePage);
    await mousePage.goto(site.url);
    await waitForExplorer(mousePage);
    const canvas = mousePage.locator('quat-explorer quat-sphere canvas').first();
    await expect.poll(() => mousePage.evaluate(() => (document.querySelector('quat-explorer') as Explorer).screenPositionOfKey(0) !== null), { timeout: 20_000 }).toBe(true);
    const b = (await canvas.boundingBox())!;
    await mousePage.mouse.move(b.x + 8, b.y + b.height - 8);
    const y0 = await mousePage.evaluate(() => scrollY);
    await mousePage.mouse.wheel(0, 200);
    await expect.poll(() => mousePage.evaluate(() => scrollY)).toBeGreaterThan(y0 + 50);
    // Once clicked, the view takes the wheel: the page stays and the keys move on screen (the camera zooms).
    const b2 = (await canvas.boundingBox())!;
    await mousePage.mouse.click(b2.x + 8, b2.y + b2.height - 8);
    const y1 = await mousePage.evaluate(() => scrollY);
    const k0 = await mousePage.evaluate(() => (document.querySelector('quat-explorer') as Explorer).screenPositionOfKey(1));
    await mousePage.mouse.wheel(0, -300);
    await mousePage.waitForTimeout(500);
    expect(await mousePage.evaluate(() => scrollY)).toBe(y1);
    const k1 = await mousePage.evaluate(() => (document.querySelector('quat-explorer') as Explorer).screenPositionOfKey(1));
    expect(Math.hypot(k1!.x - k0!.x, k1!.y - k0!.y)).toBeGreaterThan(3);
    expect(mouseErrors).toEqual([]);
    await mousePage.close();
  });

  it('left no console error on the phone', () => {
    expect(errors).toEqual([]);
  });
});
