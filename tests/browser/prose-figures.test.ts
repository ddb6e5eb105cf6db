/**
 * Issue 11 in a real browser, on the Embedding page (which carries one of each): the predict block's
 * button reveals its answer and changes the figure after it; hovering or focusing a glossary symbol shows
 * its meaning; and the four new figures (complex plane, sandwich, long way round, worked example) print
 * the numbers the library computes, checked here against the same library functions run in Node.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, hasChromium, launch, startSite, type Site } from './harness.ts';
import { mul } from '../../src/lib/quat/algebra.ts';
import type { PaperState } from '../../src/lib/spring/paper.ts';
import { GLOSSARY } from '../../src/content/glossary.ts';
import { complex, longWayNumbers, sandwichNumbers, unitComplex, workedNumbers, WORKED_KEYS } from '../../src/widgets/figures/numbers.ts';
import { workedSpringSolver } from '../../src/widgets/figures/worked-spring.ts';

const deg = (r: number) => `${((r * 180) / Math.PI).toFixed(1)}°`;

describe.skipIf(!hasChromium)('prose directives and the issue-11 figures', () => {
  let site: Site;
  let browser: Browser;
  let page: Page;
  let errors: string[];

  /** The figure's element once mounted (scrolled to) and rendered. */
  async function mounted(tag: string): Promise<void> {
    await page.locator(`figure[data-widget="${tag}"]`).scrollIntoViewIfNeeded();
    await page.waitForFunction((t) => !!document.querySelector(`figure[data-widget="${t}"] ${t}`)?.shadowRoot?.querySelector('.readout')?.textContent, tag, { timeout: 20_000 });
  }
  const readout = (tag: string) => page.evaluate((t) => [...(document.querySelector(t)!.shadowRoot!.querySelectorAll('.readout'))].map((r) => r.textContent).join('\n'), tag);

  beforeAll(async () => {
    [site, browser] = await Promise.all([startSite(), launch()]);
    page = await browser.newPage({ viewport: { width: 1100, height: 900 }, reducedMotion: 'reduce' });
    errors = collectErrors(page);
    await page.goto(`${site.url}chapters/embedding.html`);
  });

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('a predict button reveals its answer, says so with aria-expanded, and negates the key of the next figure', async () => {
    const aside = page.locator('div[data-predict]').first();
    const button = aside.locator('button.predict-button');
    const answer = aside.locator('.predict-answer');
    await aside.scrollIntoViewIfNeeded();
    expect(await button.getAttribute('aria-expanded')).toBe('false');
    expect(await answer.isVisible()).toBe(false);
    expect(await answer.getAttribute('role')).toBe('region');
    expect(await button.getAttribute('aria-controls')).toBe(await answer.getAttribute('id'));
    // The answer's numbers are computed, not typed.
    expect(await answer.locator('[data-computed]').count()).toBe(3);
    await button.focus();
    await page.keyboard.press('Enter');
    expect(await button.getAttribute('aria-expanded')).toBe('true');
    expect(await answer.isVisible()).toBe(true);
    expect(await answer.locator('[data-computed="long-way-slerp-turn"]').textContent()).toBe('340');
    await mounted('quat-long-way');
    expect(await page.locator('figure[data-widget="quat-long-way"] quat-long-way').getAttribute('flip')).toBe('on');
    expect(await page.locator('figure[data-widget="quat-long-way"] template').evaluate((t) => (t as HTMLTemplateElement).content.firstElementChild!.getAttribute('flip'))).toBe('on');
    const want = longWayNumbers((20 * Math.PI) / 180, true, false);
    expect(await readout('quat-long-way')).toContain(`Slerp: the R turns ${deg(want.curves.slerp.turnedFirst)} + ${deg(want.curves.slerp.turnedSecond)}`);
    // Pressed again, it hides the answer; the figure keeps what the reader has now.
    await button.click();
    expect(await answer.isVisible()).toBe(false);
    expect(await button.getAttribute('aria-expanded')).toBe('false');
  });

  it('quat-long-way: the dot products and the angle turned, with the alignment on and off', async () => {
    await mounted('quat-long-way');
    const el = page.locator('quat-long-way');
    const text = await readout('quat-long-way');
    expect(text).toContain('q₀·q₁ = -0.985');
    expect(text).toContain('Slerp: the R turns 340.0° + 340.0° = 680.0°');
    const squad = longWayNumbers((20 * Math.PI) / 180, true, false).curves.squad;
    expect(text).toContain(`Squad: the R turns ${deg(squad.turnedFirst)}`);
    expect(squad.turnedFirst).toBeGreaterThan(Math.PI);
    // Align: the library negates q1 back, both methods turn 20° per interval.
    await el.locator('input[type="checkbox"]').nth(1).check();
    const aligned = await readout('quat-long-way');
    expect(aligned).toContain('Slerp: the R turns 20.0° + 20.0° = 40.0°');
    expect(aligned).toContain('here q₁ was');
    // Flip off, align off: the short way.
    await el.locator('input[type="checkbox"]').nth(1).uncheck();
    await el.locator('input[type="checkbox"]').nth(0).uncheck();
    expect(await readout('quat-long-way')).toContain('q₀·q₁ = 0.985');
    const n = await el.evaluate((e) => (e as unknown as { numbers: { curves: { slerp: { turned: number } } } }).numbers.curves.slerp.turned);
    expect(n).toBeCloseTo((40 * Math.PI) / 180, 10);
  });

  it('hovering a glossary symbol shows its meaning; focusing its formula shows it to the keyboard too', async () => {
    const mark = page.locator('figure[data-widget="quat-sandwich"] figcaption [data-glossary="theta"]').first();
    await mark.scrollIntoViewIfNeeded();
    await mark.hover();
    const tip = page.locator('#glossary-tip');
    await expect.poll(() => tip.isVisible()).toBe(true);
    expect(await tip.getAttribute('role')).toBe('tooltip');
    expect(await tip.textContent()).toBe(`θ: ${GLOSSARY.theta.meaning}`);
    await page.mouse.move(5, 5);
    await expect.poll(() => tip.isVisible()).toBe(false);
    // Keyboard: the formula holding the symbol is focusable and described by the tooltip while focused.
    const formula = page.locator('figure[data-widget="quat-sandwich"] figcaption .katex.has-symbols').first();
    await formula.focus();
    await expect.poll(() => tip.isVisible()).toBe(true);
    expect(await formula.getAttribute('aria-describedby')).toBe('glossary-tip');
    await page.keyboard.press('Escape');
    await expect.poll(() => tip.isVisible()).toBe(false);
    expect(await formula.getAttribute('aria-describedby')).toBeNull();
  });

  it('quat-complex-plane multiplies by z = e^{iφ}: the printed z·p is the library product, lengths kept, composition is the product wz', async () => {
    await mounted('quat-complex-plane');
    const el = page.locator('quat-complex-plane');
    const s = await el.evaluate((e) => (e as unknown as { state: Record<string, number[] | null> }).state);
    const z = unitComplex(0.6);
    expect(s.z).toEqual(z);
    const zp = mul(z, s.p as unknown as [number, number, number, number]);
    expect(s.zp).toEqual(zp);
    expect(Math.hypot(zp[0], zp[1])).toBeCloseTo(Math.hypot(s.p![0], s.p![1]), 12);
    const w = unitComplex(0.9);
    const wzp = mul(w, zp);
    expect(s.wzp).toEqual(wzp);
    const direct = mul(mul(w, z), s.p as unknown as [number, number, number, number]);
    expect(Math.abs(direct[0] - wzp[0]) + Math.abs(direct[1] - wzp[1])).toBeLessThan(1e-12);
    const text = await readout('quat-complex-plane');
    expect(text).toContain(`z·p = ${zp[0].toFixed(3)} + ${zp[1].toFixed(3)}i`);
    expect(text).toContain('turned by 34.4°');
    expect(text).toContain(`turned by ${deg(0.6 + 0.9)} in all`);
    // The slider: φ = −90° turns p a quarter turn clockwise: i·p rotated the other way.
    await el.locator('input[type="range"]').first().evaluate((i: HTMLInputElement) => {
      i.value = String(-Math.PI / 2);
      i.dispatchEvent(new Event('input'));
    });
    const s2 = await el.evaluate((e) => (e as unknown as { state: { zp: number[]; p: number[] } }).state);
    expect(s2.zp[0]).toBeCloseTo(s2.p[1], 2);
    expect(s2.zp[1]).toBeCloseTo(-s2.p[0], 2);
    expect(complex(1, 0)).toEqual([1, 0, 0, 0]);
    expect(await el.evaluate((e) => e.shadowRoot!.querySelectorAll('svg path').length)).toBe(3);
  });

  it('quat-sandwich: q p has scalar part −sin θ (n·p); q p q* has scalar part 0, the length of p, and turns it by 2θ', async () => {
    await mounted('quat-sandwich');
    const el = page.locator('quat-sandwich');
    const want = sandwichNumbers([0, 0, 1], 0.7, [1, 0, 0.5]);
    expect(want.qp[0]).toBeCloseTo(-Math.sin(0.7) * 0.5, 14);
    expect(Math.abs(want.qpq[0])).toBeLessThan(1e-15);
    expect(want.turnSandwich).toBeCloseTo(2 * want.turnPlain, 12);
    expect(want.turnPlain).toBeCloseTo(0.7, 12);
    const got = await el.evaluate((e) => (e as unknown as { numbers: { qp: number[]; qpq: number[] } }).numbers);
    expect(got.qp).toEqual(want.qp);
    expect(got.qpq).toEqual(want.qpq);
    const text = await readout('quat-sandwich');
    expect(text).toContain(`scalar part −sin θ (n·p) = ${want.qp[0].toFixed(3)} (not 0: q p is no vector)`);
    expect(text).toContain(`turned by ${deg(0.7)} about n.`);
    expect(text).toContain(`turned by ${deg(1.4)} about n = 2θ.`);
    // p across the axis: the plain product has no scalar part then, but still turns by θ only.
    const row = el.locator('.numrow').nth(1).locator('input');
    await row.nth(2).fill('0');
    const t2 = await readout('quat-sandwich');
    expect(t2).toContain('(0 only because p ⟂ n)');
    // At θ = 0, q = 1 and q p = p for every p: the scalar part is 0 for that reason, not p ⟂ n.
    await row.nth(2).fill('0.5');
    await el.evaluate((e) => e.setAttribute('theta', '0'));
    const t3 = await readout('quat-sandwich');
    expect(t3).toContain('(0 because sin θ = 0: q is the real number ±1)');
    expect(t3).not.toContain('p ⟂ n');
  });

  it('quat-worked-example: log/exp and Slerp both ways as the library computes them, and Spring stepped iteration by iteration', async () => {
    await mounted('quat-worked-example');
    const el = page.locator('quat-worked-example');
    const want = workedNumbers(WORKED_KEYS, 0.3);
    const text = await readout('quat-worked-example');
    expect(text).toContain(`θ = ${want.angle.toFixed(4)} rad`);
    expect(text).toContain(`q₁(q₁⁻¹q₂)^h (6.4) = [${want.powForm.map((c) => c.toFixed(4)).slice(0, 1)}`);
    expect(want.slerpDiff).toBeLessThan(1e-15);
    // Squad's control point: log(q_i⁻¹ s_i) is minus a quarter of the two neighbour logs.
    for (const t of want.tangent) for (let k = 0; k < 3; k++) expect(t.toS[k]).toBeCloseTo(-(t.toNext[k]! + t.toPrev[k]!) / 4, 12);
    // Three presses of Step: three iterations of the paper solver, the same numbers as in Node.
    const step = el.locator('button', { hasText: /^Step$/ });
    for (let i = 0; i < 3; i++) await step.click();
    const rows = await el.evaluate((e) => (e as unknown as { springRows: { iteration: number; energy: number; gradientNorm: number }[] }).springRows);
    const solver = workedSpringSolver(WORKED_KEYS);
    // The state object is the solver's live one: copy it before each step.
    const ref = [{ ...solver.state }, ...[1, 2, 3].map(() => ({ ...(solver.step(1) as PaperState) }))];
    expect(rows.map((r) => r.iteration)).toEqual([0, 1, 2, 3]);
    // Chromium's and Node's Math.sin/exp may differ in the last bit: relative 1e-12.
    rows.forEach((r, i) => {
      expect(Math.abs(r.energy - ref[i]!.energy) / ref[i]!.energy, `energy ${i}`).toBeLessThan(1e-12);
      expect(Math.abs(r.gradientNorm - ref[i]!.gradientNorm) / ref[i]!.gradientNorm, `gradient ${i}`).toBeLessThan(1e-12);
    });
    // Each iteration lowers F well beyond rounding (not a copy of the start).
    expect(rows[1]!.energy).toBeLessThan(0.9 * rows[0]!.energy);
    expect(rows[3]!.energy).toBeLessThan(rows[0]!.energy);
    const cells = await el.evaluate((e) => [...e.shadowRoot!.querySelectorAll('tbody tr')].map((tr) => [...tr.children].map((td) => td.textContent)));
    expect(cells.at(-1)).toEqual(['3', ref[3]!.energy.toExponential(5), ref[3]!.gradientNorm.toExponential(3), '0.0500']);
    expect(await readout('quat-worked-example')).toContain(`After 3 iterations: F = ${ref[3]!.energy.toExponential(4)}`);
    // Start again: back to iteration 0.
    await el.locator('button', { hasText: 'Start again' }).click();
    expect(await el.evaluate((e) => (e as unknown as { springRows: unknown[] }).springRows.length)).toBe(1);
  });

  it('the glossary page lists every symbol, is linked from every page header, and no console error occurred', async () => {
    await page.goto(`${site.url}chapters/glossary.html`);
    expect(await page.locator('table.glossary tbody tr').count()).toBe(Object.keys(GLOSSARY).length);
    expect(await page.locator('.site-links a[href="../chapters/glossary.html"]').getAttribute('aria-current')).toBe('page');
    await page.goto(`${site.url}chapters/index.html`);
    expect(await page.locator('.contents a[href="glossary.html"]').count()).toBeGreaterThan(0);
    expect(errors).toEqual([]);
  });
});
