/**
 * Issue 15 in the explorer, in Chromium: dragging a key on the timeline gives the keys times and changes
 * the curves; a typed ω draws arrows on the sphere and the letter, and the velocity chart's ring sits at
 * the speed Spring then has at the key; dragging the arrow's tip changes ω; bad times and ω show in the
 * error box and no NaN reaches the curves. The chapter page's comparison table fills with the new methods.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, startSite, waitForExplorer, type Site } from './harness.ts';

interface Fields {
  times?: number[];
  omega?: (number[] | null)[];
  tcb?: (number[] | null)[];
}
type Curves = Record<string, { frames: number[][]; keyIndices: number[]; energy: number }>;

const fields = (page: Page) => page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { store: { state: { fields?: Fields } } }).store.state.fields ?? null);
const curves = (page: Page) => page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { curves: Curves }).curves);
const errorsShown = (page: Page) => page.locator('quat-explorer .errors li').allTextContents();

/** Every number of every curve is finite, energies included. */
function allFinite(c: Curves): boolean {
  return Object.values(c).every((m) => Number.isFinite(m.energy) && m.frames.every((q) => q.every(Number.isFinite)));
}

/** V(q_k) of report eq. 5.1 at frame k: the mean of the chords to the two neighbours. */
function velocityAt(frames: number[][], k: number): number {
  const chord = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]);
  return (chord(frames[k], frames[k - 1]) + chord(frames[k], frames[k + 1])) / 2;
}

/** Selects key k of the explorer. */
const select = (page: Page, k: number) => page.evaluate((i) => (document.querySelector('quat-explorer') as unknown as { store: { select(i: number): void } }).store.select(i), k);

/** Types into the timeline's field of the selected key (label t, ω or TCB) and commits with Enter. */
async function typeField(page: Page, label: string, text: string): Promise<void> {
  const input = page.locator('quat-explorer quat-timeline').getByRole('textbox', { name: label, exact: true });
  await input.fill(text);
  await input.press('Enter');
  await page.waitForTimeout(100);
}

describe.skipIf(!hasChromium)('key times, ω and TCB in the explorer (issue 15)', () => {
  let site: Site;
  let browser: Browser;
  let page: Page;
  let errors: string[];

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch()]);
    page = await browser.newPage({ viewport: { width: 1280, height: 1000 }, reducedMotion: 'reduce' });
    errors = collectErrors(page);
    await page.goto(`${site.url}#preset=cusp&methods=squad,catmull-rom,spring`);
    await waitForExplorer(page);
    await page.locator('quat-explorer quat-timeline').scrollIntoViewIfNeeded();
  });

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('dragging key 3 along the timeline gives every key a time, moves key 3 later, and changes the curves', async () => {
    expect(await fields(page)).toBeNull();
    const before = await curves(page);
    const at = await page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { parts: { timeline: { screenPositionOfKey(i: number): { x: number; y: number } | null } } }).parts.timeline.screenPositionOfKey(2));
    expect(at).not.toBeNull();
    await page.mouse.move(at!.x, at!.y);
    await page.mouse.down();
    for (let s = 1; s <= 6; s++) await page.mouse.move(at!.x + 10 * s, at!.y);
    await page.mouse.up();
    await page.waitForTimeout(300);
    const f = await fields(page);
    // Without times, key k was at its frame index: key 3 (index 2) sat at frame keyIndices[2].
    const was = before.squad.keyIndices[2];
    expect(f?.times).toHaveLength(5);
    expect(f!.times![2]).toBeGreaterThan(was);
    expect(Number.isInteger(f!.times![2])).toBe(true); // on the frame grid (one frame, one unit)
    f!.times!.forEach((t, i) => i > 0 && expect(t).toBeGreaterThan(f!.times![i - 1]));
    const after = await curves(page);
    expect(after['catmull-rom'].frames).not.toEqual(before['catmull-rom'].frames);
    // With times every key of these closed-form methods falls on a frame: the times are on the frame grid.
    expect(after.squad.keyIndices[2]).toBe(f!.times![2]);
    expect(allFinite(after)).toBe(true);
    expect(errors).toEqual([]);
  });

  it('a typed ω draws the arrows, and the ring of the velocity chart matches Spring’s speed at the key to 0.5 % (measured 0.07 %)', async () => {
    await page.locator('quat-explorer quat-timeline').locator('button[title*="Forget the key times"]').click();
    expect(await fields(page)).toBeNull();
    await select(page, 1);
    await typeField(page, 'ω', '0, 0.004, 0.006');
    const f = await fields(page);
    expect(f?.omega?.[1]).toEqual([0, 0.004, 0.006]);
    await page.waitForFunction(() => {
      const c = (document.querySelector('quat-explorer') as unknown as { store: { curves: Map<string, { pending: boolean }> } }).store.curves.get('spring');
      return c && !c.pending;
    });
    const tips = await page.evaluate(() => {
      const ex = document.querySelector('quat-explorer') as unknown as { parts: { sphere: { screenPositionOfOmegaTip(i: number): unknown }; object: { screenPositionOfOmegaTip(): unknown } } };
      return { sphere: ex.parts.sphere.screenPositionOfOmegaTip(1), object: ex.parts.object.screenPositionOfOmegaTip() };
    });
    expect(tips.sphere).not.toBeNull();
    expect(tips.object).not.toBeNull();
    const ring = page.locator('quat-explorer quat-velocity g.constraint');
    await expect(ring.count()).resolves.toBe(1);
    const frame = Number(await ring.getAttribute('data-frame'));
    const v = Number(await ring.getAttribute('data-v'));
    // One frame is one unit of time: the quaternion moves |ω|/2 per frame.
    expect(v).toBeCloseTo(Math.hypot(0, 0.004, 0.006) / 2, 12);
    const c = await curves(page);
    expect(frame).toBe(c.spring.keyIndices[1]);
    const speed = velocityAt(c.spring.frames, frame);
    expect(Math.abs(speed - v) / v).toBeLessThan(0.005);
    expect(allFinite(c)).toBe(true);
  });

  it('dragging the tip of the ω arrow on the sphere, and then on the letter, changes ω', async () => {
    // The ω field just typed in is under the timeline: bring the sphere back into view before grabbing its tip.
    await page.locator('quat-explorer quat-sphere').scrollIntoViewIfNeeded();
    const tip = await page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { parts: { sphere: { screenPositionOfOmegaTip(i: number): { x: number; y: number } | null } } }).parts.sphere.screenPositionOfOmegaTip(1));
    expect(tip).not.toBeNull();
    await page.mouse.move(tip!.x, tip!.y);
    await page.mouse.down();
    for (let s = 1; s <= 5; s++) await page.mouse.move(tip!.x + 6 * s, tip!.y - 4 * s);
    await page.mouse.up();
    await page.waitForTimeout(200);
    const w = (await fields(page))?.omega?.[1];
    expect(w).toBeTruthy();
    expect(w!.every(Number.isFinite)).toBe(true);
    expect(Math.hypot(w![0] - 0, w![1] - 0.004, w![2] - 0.006)).toBeGreaterThan(1e-4);
    // The letter's arrow: its tip moves in the plane facing the camera, so ω changes again.
    await page.locator('quat-explorer quat-object').scrollIntoViewIfNeeded();
    const tip2 = await page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { parts: { object: { screenPositionOfOmegaTip(): { x: number; y: number } | null } } }).parts.object.screenPositionOfOmegaTip());
    expect(tip2).not.toBeNull();
    await page.mouse.move(tip2!.x, tip2!.y);
    await page.mouse.down();
    for (let s = 1; s <= 5; s++) await page.mouse.move(tip2!.x + 8 * s, tip2!.y - 6 * s);
    await page.mouse.up();
    await page.waitForTimeout(200);
    const w2 = (await fields(page))?.omega?.[1];
    expect(w2!.every(Number.isFinite)).toBe(true);
    expect(Math.hypot(w2![0] - w![0], w2![1] - w![1], w2![2] - w![2])).toBeGreaterThan(1e-4);
  });

  it('bad times and ω are shown in the error box and leave the state and the curves finite', async () => {
    await select(page, 1);
    const good = await fields(page);
    await typeField(page, 'ω', '0, nope, 1');
    expect((await errorsShown(page)).join(' ')).toMatch(/key 1\.omega: "nope" is not a finite number/);
    await typeField(page, 'ω', '1, 2');
    expect((await errorsShown(page)).join(' ')).toMatch(/key 1\.omega: expected three numbers, got 2/);
    // A time past the next key's: times must increase strictly.
    await typeField(page, 't', '1e6');
    expect((await errorsShown(page)).join(' ')).toMatch(/key 2\.t is .*not above key 1\.t/);
    expect(await fields(page)).toEqual(good);
    // Half a turn per frame or more cannot be a constraint of a frame step: Spring says so, by key and field.
    await typeField(page, 'ω', '0, 0, 4');
    await page.waitForTimeout(500);
    expect((await errorsShown(page)).join(' ')).toMatch(/Spring: key 1\.omega: \|ω\|·Δt = 4\.000 rad per frame/);
    const c = await curves(page);
    expect(c.spring).toBeUndefined();
    expect(allFinite(c)).toBe(true);
    const svg = await page.locator('quat-explorer quat-velocity svg').first().innerHTML();
    expect(svg).not.toMatch(/NaN/);
  });

  it('typing TCB on a key changes only the Kochanek–Bartels curve, and a malformed TCB is refused', async () => {
    await typeField(page, 'ω', '');
    await page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { store: { set(p: object): void } }).store.set({ methods: ['catmull-rom', 'kochanek-bartels'] }));
    await select(page, 2);
    const before = await curves(page);
    // TCB 0, 0, 0 is Catmull–Rom (splines: "just KochanekBartels without TCB values").
    before['kochanek-bartels'].frames.forEach((q, i) => q.forEach((v, j) => expect(Math.abs(v - before['catmull-rom'].frames[i][j])).toBeLessThan(1e-12)));
    await typeField(page, 'TCB', '0.8, 0, 0');
    const after = await curves(page);
    expect((await fields(page))?.tcb?.[2]).toEqual([0.8, 0, 0]);
    expect(after['catmull-rom'].frames).toEqual(before['catmull-rom'].frames);
    expect(after['kochanek-bartels'].frames).not.toEqual(before['kochanek-bartels'].frames);
    await typeField(page, 'TCB', '0.8, 0, Infinity');
    expect((await errorsShown(page)).join(' ')).toMatch(/key 2\.tcb: "Infinity" is not a finite number/);
    expect(allFinite(await curves(page))).toBe(true);
  });

  it('the chapter page "Beyond the report" fills its comparison table with the new methods, finite numbers only', async () => {
    const p = await browser.newPage({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
    const errs = collectErrors(p);
    await p.goto(`${site.url}chapters/beyond.html`);
    // Figures mount as they come near the viewport.
    await p.locator('figure', { hasText: 'Figure B.5' }).scrollIntoViewIfNeeded();
    const table = p.locator('quat-comparison-table');
    await p.waitForFunction(() => /lower energy on \d+ of 6/.test(document.querySelector('quat-comparison-table')?.shadowRoot?.textContent ?? ''), undefined, { timeout: 60_000 });
    const head = await table.locator('thead th').allTextContents();
    expect(head).toEqual(expect.arrayContaining(['Catmull–Rom E', 'Rotation spline E', 'Spring E']));
    const cells = await table.locator('tbody td').allTextContents();
    expect(cells.length).toBeGreaterThan(30);
    expect(cells.join(' ')).not.toMatch(/NaN|computing/);
    // The energies the page quotes were computed at build time: no directive is left unrendered.
    await expect(p.locator('main').textContent()).resolves.not.toMatch(/\{\{/);
    expect(errs).toEqual([]);
    await p.close();
  });
});
