import { startSite, launch, collectErrors } from './harness.ts';
const site = await startSite();
const browser = await launch();
const out = '/tmp/shots-i11-pipeline';
for (const width of [1280, 390]) {
  const page = await browser.newPage({ viewport: { width, height: 900 }, reducedMotion: 'reduce' });
  const errors = collectErrors(page);
  await page.goto(site.url + 'chapters/embedding.html');
  for (const id of ['quat-complex-plane', 'quat-sandwich', 'quat-long-way', 'quat-worked-example']) {
    const fig = page.locator(`figure[data-widget="${id}"]`);
    await fig.scrollIntoViewIfNeeded();
    await page.waitForFunction((t) => !!document.querySelector(`figure[data-widget="${t}"] ${t}`)?.shadowRoot?.querySelector('.readout'), id, { timeout: 20000 });
    await page.waitForTimeout(300);
    await fig.screenshot({ path: `${out}/${id}-${width}.png` });
  }
  await page.goto(site.url + 'chapters/glossary.html');
  await page.screenshot({ path: `${out}/glossary-${width}.png`, fullPage: true });
  console.log(width, errors);
  await page.close();
}
await browser.close();
await site.close();
