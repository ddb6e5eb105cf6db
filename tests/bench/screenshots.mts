/**
 * Screenshots of every page of the built site to look at (issue 12: "screenshots of every page at 1280
 * and 390, looked at"): each page at 1280 × 800 and 390 × 844 is scrolled one screen at a time, waiting
 * for figures to mount and draw, and each screen is saved (`<page>-<width>-<n>.png`, for a close look);
 * contact sheets of eight screens each in reading order (`<page>-<width>-sheet<k>.png`) for a first one. WebGL runs in software.
 *
 *   npm run build && npx tsx tests/bench/screenshots.mts [--dist DIR] [--out DIR] [--only name,…] [--wait MS]
 *
 * The contact sheets need Python with Pillow (`python3 -m pip install pillow`); without it only the
 * single screens are written.
 */
import { spawnSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS } from '../browser/harness.ts';
import { sitePages } from './pages.ts';
import { serveStatic } from './serve.ts';

const args = process.argv.slice(2);
const opt = (name: string) => (args.includes(name) ? args[args.indexOf(name) + 1] : undefined);
const dist = resolve(opt('--dist') ?? 'dist');
const out = resolve(opt('--out') ?? 'tests/bench/out/screens');
const wait = Number(opt('--wait') ?? 1200);
const only = opt('--only')?.split(',');
mkdirSync(out, { recursive: true });
const site = await serveStatic(dist);
const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS] });
const SIZES = [
  { width: 1280, height: 800, mobile: false },
  { width: 390, height: 844, mobile: true },
];
try {
  for (const path of sitePages(dist).filter((p) => !only || only.some((o) => p.includes(o)))) {
    // The explorer is index.html at the top; the contents page is chapters/index.html.
    const name = path === 'index.html' ? 'explorer' : path.replace(/^chapters\//, '').replace(/\.html$/, '');
    for (const size of SIZES) {
      const ctx = await browser.newContext({ viewport: { width: size.width, height: size.height }, deviceScaleFactor: 1, isMobile: size.mobile, hasTouch: size.mobile });
      const page = await ctx.newPage();
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
      await page.goto(site.url + path, { waitUntil: 'load', timeout: 90_000 });
      await page.waitForTimeout(2 * wait);
      const files: string[] = [];
      for (let n = 0, y = 0; ; n++) {
        await page.evaluate((top) => scrollTo(0, top), y);
        await page.waitForTimeout(wait);
        const file = join(out, `${name}-${size.width}-${String(n).padStart(2, '0')}.png`);
        await page.screenshot({ path: file });
        files.push(file);
        const { h, at } = await page.evaluate(() => ({ h: document.documentElement.scrollHeight, at: scrollY }));
        if (at + size.height >= h - 1 || n > 80) break;
        y = at + size.height;
      }
      process.stderr.write(`${name} at ${size.width}: ${files.length} screens${errors.length ? `, errors: ${errors.join(' | ')}` : ''}\n`);
      // Sheets of eight screens (four by two at 1280, eight in a row at 390), each at most 2,400 px wide.
      const py =
        "import sys\nfrom PIL import Image\nims=[Image.open(f) for f in sys.argv[2:]]\ncols=4 if ims[0].width>800 else 8\n" +
        "for k in range(0,len(ims),8):\n part=ims[k:k+8]\n c=min(cols,len(part)); r=(len(part)+c-1)//c; w,h=part[0].size\n" +
        " s=Image.new('RGB',(c*w+(c-1)*8,r*h+(r-1)*8),'#888')\n for i,im in enumerate(part): s.paste(im,((i%c)*(w+8),(i//c)*(h+8)))\n" +
        " f=min(1,2400/s.width); s=s.resize((int(s.width*f),int(s.height*f)))\n s.save(sys.argv[1]+'-sheet%d.png'%(k//8))";
      const r = spawnSync('python3', ['-c', py, join(out, `${name}-${size.width}`), ...files]);
      if (r.status !== 0) process.stderr.write(`  (no contact sheet: ${String(r.stderr).trim().split('\n').pop()})\n`);
      await ctx.close();
    }
  }
} finally {
  await browser.close();
  await site.close();
}
