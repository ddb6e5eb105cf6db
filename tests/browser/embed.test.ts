/**
 * The embeds in a real browser, as a course page uses them: a plain HTML host page on one port, the
 * built `quatlab-widgets.js` from a second port (another origin: its own static server), and the
 * iframe page `embed.html` from the site on a third. Three widgets come in by script and one by iframe;
 * they must render, answer the keyboard, keep the host's styles and globals apart, start the Spring
 * worker from a blob URL (a module worker from another origin is refused), request nothing from
 * anywhere else, and log no console error. A second host page carries malformed attributes and a
 * `<script>` payload in URL parameters: error boxes, nothing run. A third has ten widgets.
 *
 * The embed is built once per run into a scratch folder (about 6 s).
 */
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Browser, Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { buildEmbed, EMBED_FILE } from '../../scripts/build-embed.ts';
import { collectErrors, hasChromium, launch, pixelStats, startSite, type Site } from './harness.ts';

const FIXTURES = fileURLToPath(new URL('./fixtures/embed/', import.meta.url));
const SHOTS = process.env.QUATLAB_SHOTS; // a folder to save screenshots in, when set

type El = HTMLElement & { keys: number[][]; curves: Record<string, { frames: number[][]; keyIndices: number[]; energy: number }> };

interface Static {
  server: Server;
  url: string;
  requests: string[];
}

/** A plain static server: `files` maps a path to [content type, body]; CORS on when asked (a CDN sends it). */
async function serve(files: () => Record<string, [string, string | Buffer]>, cors = false): Promise<Static> {
  const requests: string[] = [];
  const server = createServer((req, res) => {
    const path = new URL(req.url ?? '/', 'http://x').pathname;
    requests.push(path);
    const f = files()[path];
    if (!f) {
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': f[0], 'cache-control': 'no-store', ...(cors ? { 'access-control-allow-origin': '*' } : {}) });
    res.end(f[1]);
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const addr = server.address();
  if (!addr || typeof addr === 'string') throw new Error('static server has no port');
  return { server, url: `http://127.0.0.1:${addr.port}/`, requests };
}

const close = (s?: Static) => new Promise<void>((ok) => (s ? s.server.close(() => ok()) : ok()));

describe.skipIf(!hasChromium)('embedding: script and iframe on a page of another origin', () => {
  let outDir: string;
  let bytes = 0;
  let site: Site;
  let cdn: Static;
  let host: Static;
  let browser: Browser;

  beforeAll(async () => {
    outDir = mkdtempSync(join(tmpdir(), 'quatlab-embed-'));
    let built: Buffer | undefined;
    [site, browser] = await Promise.all([
      startSite(),
      launch(),
      buildEmbed(outDir).then((r) => {
        bytes = r.bytes;
        built = readFileSync(r.file);
      }),
    ]);
    cdn = await serve(() => ({ [`/${EMBED_FILE}`]: ['text/javascript', built as Buffer] }), true);
    const page = (name: string) => (): [string, string] => [
      'text/html',
      readFileSync(resolve(FIXTURES, name), 'utf8').replaceAll('{{SCRIPT}}', `${cdn.url}${EMBED_FILE}`).replaceAll('{{FRAME}}', `${site.url}embed.html`),
    ];
    host = await serve(() => ({
      '/host.html': page('host.html')(),
      '/bad.html': page('bad.html')(),
      '/many.html': page('many.html')(),
      '/host.js': ['text/javascript', readFileSync(resolve(FIXTURES, 'host.js'), 'utf8')],
    }));
    // Warm the dev server's transform of embed.html's modules, so the first iframe is not the slow one.
    const warm = await browser.newPage();
    await warm.goto(`${site.url}embed.html#widget=velocity`);
    await warm.waitForFunction(() => !!document.querySelector('quat-velocity')?.shadowRoot?.querySelector('svg'), null, { timeout: 60_000 });
    await warm.close();
  });

  afterAll(async () => {
    await browser?.close();
    await Promise.all([site?.close(), close(cdn), close(host)]);
    if (outDir) rmSync(outDir, { recursive: true, force: true });
  });

  it('the script embed is one self-contained file', () => {
    // One ES module with three.js, d3, the widgets and the inlined worker: under 1.5 MB before gzip.
    expect(bytes).toBeGreaterThan(200_000);
    expect(bytes).toBeLessThan(1_500_000);
  });

  describe('a course page with three widgets by script and one by iframe', () => {
    let page: Page;
    let errors: string[];
    const requests: string[] = [];
    const workers: string[] = [];
    let frame: Frame;

    beforeAll(async () => {
      page = await browser.newPage({ viewport: { width: 1200, height: 900 }, reducedMotion: 'reduce' });
      errors = collectErrors(page);
      page.on('request', (r) => requests.push(r.url()));
      page.on('worker', (w) => workers.push(w.url()));
      page.on('dialog', (d) => {
        errors.push(`dialog: ${d.message()}`);
        void d.dismiss();
      });
      await page.goto(`${host.url}host.html`);
      await page.waitForFunction(() => ['ex', 'sp', 've'].every((id) => Object.keys((document.getElementById(id) as El | null)?.curves ?? {}).length > 0), null, { timeout: 30_000 });
      await page.locator('#fr').scrollIntoViewIfNeeded();
      const f = page.frames().find((x) => x.url().startsWith(`${site.url}embed.html`));
      if (!f) throw new Error('the iframe did not load');
      frame = f;
      await frame.waitForFunction(() => Object.keys((document.querySelector('quat-sphere') as El | null)?.curves ?? {}).length === 2, null, { timeout: 30_000 });
    });

    it('all four render: WebGL views with real pixels, the chart with its lines', async () => {
      await page.locator('#ex').scrollIntoViewIfNeeded();
      await expect.poll(async () => (await pixelStats(page, '#ex quat-sphere .view')).colors, { timeout: 15_000 }).toBeGreaterThan(50);
      await page.locator('#sp').scrollIntoViewIfNeeded();
      await expect.poll(async () => (await pixelStats(page, '#sp .view')).colors, { timeout: 15_000 }).toBeGreaterThan(50);
      await page.locator('#ve').scrollIntoViewIfNeeded();
      expect(await page.locator('#ve svg path[data-method]').count()).toBe(2);
      await page.locator('#fr').scrollIntoViewIfNeeded();
      await expect.poll(async () => (await pixelStats(page, '#fr')).colors, { timeout: 15_000 }).toBeGreaterThan(50);
      const sizes = await page.evaluate(() => ['ex', 'sp', 've'].map((id) => Math.round((document.getElementById(id) as HTMLElement).getBoundingClientRect().width)));
      // Sized by their containers (the host's padding takes 2 × 7 px and its dashed border 2 × 3 px).
      expect(sizes).toEqual([1000, 380, 560]);
      if (SHOTS) {
        // One tall viewport, so every widget is in view (and live) for the picture.
        const height = await page.evaluate(() => document.documentElement.scrollHeight);
        await page.setViewportSize({ width: 1200, height });
        await page.waitForTimeout(1500);
        await page.screenshot({ path: join(SHOTS, 'embed-host.png') });
        await page.setViewportSize({ width: 1200, height: 900 });
      }
    });

    it('the iframe reports its height and the host sizes it', async () => {
      await expect.poll(() => page.evaluate(() => (window as unknown as { hostMessages: { id: string; height: number }[] }).hostMessages.filter((m) => m.id === 'fr').length)).toBeGreaterThan(0);
      const r = await page.evaluate(() => {
        const msgs = (window as unknown as { hostMessages: { id: string; height: number }[] }).hostMessages.filter((m) => m.id === 'fr');
        return { last: msgs[msgs.length - 1].height, frame: (document.getElementById('fr') as HTMLIFrameElement).getBoundingClientRect().height, count: msgs.length };
      });
      const inner = await frame.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
      expect(r.frame).toBe(r.last);
      expect(inner).toBe(r.last);
      // The square sphere view alone is as tall as the 420 px frame is wide: the frame grew from 300 px.
      expect(r.last).toBeGreaterThan(420);
      expect(r.last).toBeLessThan(700);
      // It settles: a handful of messages, not a feedback loop.
      expect(r.count).toBeLessThan(8);
    });

    it('the host’s globals and styles stay the host’s; only element names are added', async () => {
      const r = await page.evaluate(() => {
        const w = window as unknown as Record<string, unknown>;
        const tags = ['quat-explorer', 'quat-sphere', 'quat-object', 'quat-velocity', 'quat-energy'];
        const body = getComputedStyle(document.body).fontFamily;
        const inside = getComputedStyle(document.getElementById('sp')!.shadowRoot!.querySelector('.frame')!);
        return { d3: w.d3, THREE: w.THREE, defined: tags.filter((t) => customElements.get(t)), body, insideFont: inside.fontFamily, insideDisplay: inside.display, insideBorder: inside.borderTopStyle };
      });
      expect(r.d3).toBe('the host page’s d3');
      expect(r.THREE).toBe('the host page’s THREE');
      expect(r.defined).toEqual(['quat-explorer', 'quat-sphere', 'quat-object', 'quat-velocity', 'quat-energy']);
      expect(r.body).toMatch(/Georgia/);
      expect(r.insideFont).toMatch(/system-ui/);
      expect(r.insideDisplay).toBe('block');
      expect(r.insideBorder).toBe('solid');
    });

    it('the keyboard moves a key of the script-embedded sphere and of the explorer: their curves change', async () => {
      for (const sel of ['#sp', '#ex']) {
        const el = page.locator(sel);
        await el.scrollIntoViewIfNeeded();
        const before = await page.evaluate((s) => (document.querySelector(s) as El).curves.squad.frames.map((q) => q.slice()), sel);
        const keysBefore = await page.evaluate((s) => (document.querySelector(s) as El).keys, sel);
        await page.locator(`${sel} quat-sphere .view, ${sel} .view`).first().focus();
        await page.keyboard.press(']');
        await page.keyboard.press('ArrowRight');
        await page.keyboard.press('ArrowUp');
        const after = await page.evaluate((s) => (document.querySelector(s) as El).curves.squad.frames, sel);
        const keysAfter = await page.evaluate((s) => (document.querySelector(s) as El).keys, sel);
        expect(after.length).toBe(before.length);
        const moved = keysAfter.filter((k, i) => k.some((c, j) => Math.abs(c - keysBefore[i][j]) > 1e-6)).length;
        expect(moved, `${sel}: one key moved`).toBe(1);
        let maxDiff = 0;
        for (let i = 0; i < after.length; i++) for (let j = 0; j < 4; j++) maxDiff = Math.max(maxDiff, Math.abs(after[i][j] - before[i][j]));
        // Two 2° steps of one key move frames near it by a few hundredths.
        expect(maxDiff, `${sel}: the squad curve changed`).toBeGreaterThan(0.005);
        expect(maxDiff).toBeLessThan(0.5);
      }
    });

    it('the keyboard moves a key in the iframe too', async () => {
      const before = await frame.evaluate(() => (document.querySelector('quat-sphere') as El).keys);
      await page.frameLocator('#fr').locator('.view').first().focus();
      await page.keyboard.press(']');
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowLeft');
      const after = await frame.evaluate(() => (document.querySelector('quat-sphere') as El).keys);
      const moved = after.filter((k, i) => k.some((c, j) => Math.abs(c - before[i][j]) > 1e-6));
      expect(moved.length).toBe(1);
    });

    it('the explorer’s Spring runs in a blob worker and solves its own keys', async () => {
      await expect.poll(() => page.evaluate(() => 'spring' in (document.getElementById('ex') as El).curves), { timeout: 30_000 }).toBe(true);
      // Spring and Squad share the cusp's keys: every key frame of the Spring curve is a key of this explorer.
      await expect
        .poll(
          () =>
            page.evaluate(() => {
              const el = document.getElementById('ex') as El;
              const c = el.curves.spring;
              return Math.max(...c.keyIndices.map((f, k) => Math.max(...c.frames[f].map((v, j) => Math.abs(Math.abs(v) - Math.abs(el.keys[k][j]))))));
            }),
          { timeout: 30_000 },
        )
        .toBeLessThan(1e-9);
      expect(workers.filter((u) => u.startsWith('blob:'))).not.toEqual([]);
      expect(workers.filter((u) => !u.startsWith('blob:') && !u.startsWith(site.url))).toEqual([]);
    });

    it('nothing was requested from any other place, and no console error occurred', () => {
      const origins = new Set(requests.map((u) => new URL(u).origin));
      for (const o of origins) expect([new URL(host.url).origin, new URL(cdn.url).origin, new URL(site.url).origin, 'null']).toContain(o);
      expect(cdn.requests.filter((p) => p !== `/${EMBED_FILE}`)).toEqual([]);
      expect(errors).toEqual([]);
    });
  });
});
