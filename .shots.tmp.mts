import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS } from './tests/browser/harness.ts';
const pages = process.argv.slice(2);
const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
for (const slug of pages) for (const width of [1280, 390]) {
  const page = await browser.newPage({ viewport: { width, height: 900 } });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(`http://127.0.0.1:5180/chapters/${slug}.html`, { waitUntil: 'load' });
  await page.waitForTimeout(2000);
  await page.screenshot({ path: `/tmp/shots-i11-prose/${slug}-${width}-top.png` });
  const pr = page.locator('aside.predict').first();
  if (await pr.count()) {
    await pr.scrollIntoViewIfNeeded();
    await pr.screenshot({ path: `/tmp/shots-i11-prose/${slug}-${width}-predict.png` });
    const btn = pr.locator('button').first();
    if (await btn.count()) { await btn.click(); await page.waitForTimeout(1500); await pr.screenshot({ path: `/tmp/shots-i11-prose/${slug}-${width}-predict-open.png` }); }
  }
  const pf = page.locator('details.proof').first();
  if (await pf.count()) { await pf.scrollIntoViewIfNeeded(); await pf.screenshot({ path: `/tmp/shots-i11-prose/${slug}-${width}-proof.png` }); }
  const nComputed = await page.locator('[data-computed]').count();
  const nPredict = await page.locator('[data-predict]').count();
  const nProof = await page.locator('details.proof').count();
  console.log(slug, width, { nComputed, nPredict, nProof }, errors.slice(0, 3).join(' | '));
  await page.close();
}
await browser.close();
