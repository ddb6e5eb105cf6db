/**
 * The render host's building steps after its creation (src/scene/renderer.ts `defer`): a view handed
 * many at once (twelve curves of 5,000 frames replaced by one edit) runs them in tasks of about 8 ms,
 * not in one long task, and never draws or captures a picture before every step has run. And under
 * software WebGL the first view draws with the context the WebGL probe made (src/scene/webgl.ts).
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, countWebGLContexts, hasChromium, launch, startSite, waitForExplorer, webglContexts, type Site } from './harness.ts';

describe.skipIf(!hasChromium)('render host: steps handed over after the creation', () => {
  let site: Site;
  let browser: Browser;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch()]);
    page = await browser.newPage({ viewport: { width: 800, height: 600 } });
    errors = collectErrors(page);
    // An empty page of the dev server: the modules under test are imported into it.
    await page.goto(`${site.url}tests/browser/fixtures/blank.html`);
  });

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('runs up to about 8 ms of them in the calling task and the rest in later tasks, all before the next picture', async () => {
    // (A string, so that vitest does not rewrite the page's import.)
    await page.evaluate(`import('/src/scene/renderer.ts').then((m) => { window.__renderer = m; })`);
    const r = await page.evaluate(async () => {
      const { createRenderHost } = (window as unknown as { __renderer: typeof import('../../src/scene/renderer.ts') }).__renderer;
      const canvas = document.createElement('canvas');
      canvas.style.cssText = 'width:200px;height:150px';
      document.body.append(canvas);
      const ran: number[] = [];
      /** Steps seen as run by each draw. */
      const atDraw: number[] = [];
      const host = createRenderHost(canvas, {
        draw: () => {
          atDraw.push(ran.length);
          return false;
        },
      });
      while (!host.renderer) await new Promise((ok) => setTimeout(ok, 20));
      await new Promise((ok) => setTimeout(ok, 200)); // the first picture is drawn
      const busy = (ms: number) => {
        const t = performance.now();
        while (performance.now() - t < ms);
      };
      // Ten steps of 3 ms in one task: about three fit in its 8 ms.
      for (let i = 0; i < 10; i++) host.defer(() => (busy(3), ran.push(i)), `step ${i}`);
      const inTask = ran.length;
      // A newer step under a key still waiting takes its place (the latest data is built, once).
      host.defer(() => (busy(3), ran.push(90)), 'step 9');
      host.invalidate();
      const drawsBefore = atDraw.length;
      await new Promise((ok) => setTimeout(ok, 300));
      // A capture runs whatever is left first, too.
      for (let i = 0; i < 5; i++) host.defer(() => (busy(3), ran.push(100 + i)), `late ${i}`);
      const img = host.capture();
      const afterCapture = ran.length;
      host.dispose();
      return { inTask, ran, atDraw: atDraw.slice(drawsBefore), afterCapture, captured: img !== null };
    });
    // (Counted, not timed: on a loaded machine the task's wall time says little.)
    expect(r.inTask).toBeGreaterThanOrEqual(1);
    expect(r.inTask).toBeLessThanOrEqual(4);
    // Every step ran once, in order, the replaced one with its newer body.
    expect(r.ran.slice(0, 10)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 90]);
    // Each picture after the edit was drawn with all ten steps done.
    expect(r.atDraw.length).toBeGreaterThan(0);
    for (const n of r.atDraw) expect(n).toBeGreaterThanOrEqual(10);
    expect(r.captured).toBe(true);
    expect(r.afterCapture).toBe(15);
    expect(errors).toEqual([]);
  });

  it('under software WebGL the explorer makes one context per 3-D view: the first takes the probe\'s', async () => {
    const p = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    const errs = collectErrors(p);
    await countWebGLContexts(p);
    await p.goto(site.url);
    await waitForExplorer(p);
    // Both views have drawn a picture.
    await expect.poll(() => p.locator('quat-explorer canvas').count(), { timeout: 20_000 }).toBeGreaterThanOrEqual(2);
    await expect.poll(async () => (await webglContexts(p)).made, { timeout: 20_000 }).toBeGreaterThanOrEqual(2);
    await p.waitForTimeout(500);
    const gl = await webglContexts(p);
    expect(gl).toEqual({ made: 2, live: 2 });
    expect(errs).toEqual([]);
    await p.close();
  });
});
