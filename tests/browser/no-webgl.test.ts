/** The explorer without WebGL (old phones, locked-down school machines): it says so, and charts, numbers and controls still work. */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, startSite, waitForExplorer, type Site } from './harness.ts';

describe.skipIf(!hasChromium)('the explorer in Chromium with WebGL disabled', () => {
  let site: Site;
  let browser: Browser;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch(['--disable-webgl', '--disable-3d-apis'])]);
    page = await browser.newPage({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
    errors = collectErrors(page);
    await page.goto(`${site.url}#preset=cusp&methods=squad,slerp`);
    await waitForExplorer(page);
  });

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('says there is no WebGL in place of both 3-D views, with no console error', async () => {
    // (Each view asks for WebGL when it is first wanted, as the widget comes into view.)
    await expect.poll(() => page.locator('quat-explorer .no-webgl').count(), { timeout: 10_000 }).toBe(2);
    const notes = await page.locator('quat-explorer .no-webgl').allInnerTexts();
    for (const n of notes) expect(n).toMatch(/no WebGL/);
    expect(await page.locator('quat-explorer canvas').count()).toBe(0);
    expect(errors).toEqual([]);
  });

  it('still draws the velocity chart, and the controls still change it', async () => {
    await expect.poll(() => page.locator('quat-explorer quat-velocity svg path[data-method]').count()).toBe(2);
    await page.locator('quat-explorer input[value="lerp"]').check();
    await expect.poll(() => page.locator('quat-explorer quat-velocity svg path[data-method="lerp"]').count()).toBe(1);
    await page.locator('quat-explorer quat-object input[type="range"]').fill('50');
    await expect(page.locator('quat-explorer quat-object .readout').innerText()).resolves.toBe('frame 50 / 199');
  });
});
