/**
 * Every chapter page in headless Chromium, served by Vite: it loads with no console error and no
 * request to another host, shows its math typeset (no stray `$` in the visible text), every figure
 * is reachable, built widgets mount when scrolled to, and no more than a handful are live at once.
 *
 * Needs /usr/bin/chromium; without it the suite is skipped (say so, rather than pass silently).
 */
import { existsSync } from 'node:fs';
import { createServer as createNetServer } from 'node:net';
import { resolve } from 'node:path';
import { chromium, type Browser, type Page } from 'playwright-core';
import { createServer, type ViteDevServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { loadPages } from '../../src/content/site.ts';
import { WIDGETS } from '../../src/content/widgets.ts';

const root = resolve(__dirname, '../..');
const CHROMIUM = '/usr/bin/chromium';
const hasChromium = existsSync(CHROMIUM);
if (!hasChromium) console.warn(`content-browser: ${CHROMIUM} not found, browser checks of the chapter pages skipped`);

let server: ViteDevServer;
let browser: Browser;
let base = '';

/** A free TCP port on 127.0.0.1 (Vite's own `port: 0` also points its HMR client at port 5173). */
function freePort(): Promise<number> {
  return new Promise((res, rej) => {
    const s = createNetServer();
    s.once('error', rej);
    s.listen(0, '127.0.0.1', () => {
      const port = (s.address() as { port: number }).port;
      s.close(() => res(port));
    });
  });
}

beforeAll(async () => {
  if (!hasChromium) return;
  const port = await freePort();
  server = await createServer({ root, logLevel: 'error', server: { port, host: '127.0.0.1', strictPort: true, hmr: false } });
  await server.listen();
  base = server.resolvedUrls!.local[0].replace(/\/$/, '');
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

const pages = loadPages(resolve(root, 'content'));

/** Opens a page, collecting console errors, page errors and requests that leave the site. */
async function open(slug: string): Promise<{ page: Page; problems: string[] }> {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const problems: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    const url = r.url();
    if (!url.startsWith(base) && !/^(data|blob):/.test(url)) problems.push(`request to another host: ${url}`);
  });
  await page.goto(`${base}/chapters/${slug}.html`, { waitUntil: 'load' });
  return { page, problems };
}

const scrollTo = (page: Page, id: string) => page.evaluate((fid) => document.getElementById(fid)?.scrollIntoView({ block: 'center' }), id);
const liveCount = (page: Page) =>
  page.evaluate(() => document.querySelectorAll('figure.widget .widget-slot > :not(template):not(.widget-placeholder)').length);

describe.skipIf(!hasChromium)('chapter pages in the browser', () => {
  for (const { meta, markdown } of pages) {
    it(`chapters/${meta.slug}.html loads with no error or foreign request, typeset, its first built widget mounting in view`, async () => {
      const { page, problems } = await open(meta.slug);
      const text = await page.evaluate(() => {
        const clone = document.body.cloneNode(true) as HTMLElement;
        clone.querySelectorAll('code, pre, annotation, template, script').forEach((n) => n.remove());
        return clone.textContent ?? '';
      });
      const at = text.indexOf('$');
      expect(at < 0 ? '' : text.slice(Math.max(0, at - 40), at + 40), 'unrendered $').toBe('');
      expect(await page.locator('h1').count()).toBe(1);
      expect(await page.locator('figure.widget').count()).toBe((markdown.match(/^::: widget /gm) ?? []).length);
      // Before any scrolling, only figures near the first screen may be live.
      expect(await liveCount(page)).toBeLessThanOrEqual(2);
      const first = await page.evaluate(() => [...document.querySelectorAll<HTMLElement>('figure.widget')].map((f) => [f.id, f.dataset.widget ?? '']));
      const built = first.find(([, tag]) => WIDGETS[tag]?.implemented);
      if (built) {
        await scrollTo(page, built[0]);
        await page.waitForFunction(([fid, t]) => !!document.getElementById(fid)?.querySelector(`.widget-slot > ${t}`) && !!customElements.get(t), built, {
          timeout: 20_000,
        });
      }
      expect(problems).toEqual([]);
      await page.close();
    });
  }

  for (const { meta, markdown } of pages.filter((p) => /^::: widget /m.test(p.markdown))) {
    it(`every figure of chapters/${meta.slug}.html mounts its widget, which draws and shows no error box`, async () => {
      const { page, problems } = await open(meta.slug);
      const figures = await page.evaluate(() => [...document.querySelectorAll<HTMLElement>('figure.widget')].map((f) => [f.id, f.dataset.widget ?? '']));
      expect(figures.length).toBe((markdown.match(/^::: widget /gm) ?? []).length);
      for (const [fid, tag] of figures) {
        expect(WIDGETS[tag]?.implemented, `${tag} is built`).toBe(true);
        await scrollTo(page, fid);
        await page.waitForFunction(
          ([id, t]) => {
            const el = document.getElementById(id)?.querySelector(`.widget-slot > ${t}`);
            // Drawn: an SVG, canvas, table or form inside its shadow root, or composed widgets (the explorer's parts).
            const root = el?.shadowRoot;
            return !!root && (!!root.querySelector('svg, canvas, table, input, .no-webgl') || [...root.querySelectorAll('*')].some((n) => n.tagName.includes('-')));
          },
          [fid, tag],
          { timeout: 20_000 },
        );
        const state = await page.evaluate(([id, t]) => {
          const el = document.getElementById(id)!.querySelector(`.widget-slot > ${t}`)!;
          const box = el.shadowRoot!.querySelector<HTMLElement>('.errors');
          const text = el.shadowRoot!.textContent ?? '';
          return { error: box && !box.hidden ? box.textContent : null, nan: /\bNaN\b/.test(text), pending: document.getElementById(id)!.classList.contains('pending') };
        }, [fid, tag]);
        expect(state, `${meta.slug} ${fid} (${tag})`).toEqual({ error: null, nan: false, pending: false });
      }
      expect(problems).toEqual([]);
      await page.close();
    });
  }

  it('scrolling through the longest widget page keeps the live WebGL canvases under the browser limit', async () => {
    const { page, problems } = await open('squad-and-spring');
    const ids = await page.evaluate(() => [...document.querySelectorAll('figure.widget')].map((f) => f.id));
    // Every canvas in the page, through nested shadow roots (the explorer composes sphere and object views).
    const canvases = () =>
      page.evaluate(() => {
        const count = (root: Document | ShadowRoot): number =>
          root.querySelectorAll('canvas').length + [...root.querySelectorAll('*')].reduce((n, el) => n + (el.shadowRoot ? count(el.shadowRoot) : 0), 0);
        return count(document);
      });
    let maxLive = 0;
    let maxCanvases = 0;
    for (const id of ids) {
      await scrollTo(page, id);
      await page.waitForTimeout(150);
      maxLive = Math.max(maxLive, await liveCount(page));
      maxCanvases = Math.max(maxCanvases, await canvases());
    }
    expect(ids.length).toBeGreaterThan(6);
    expect(maxLive).toBeGreaterThan(1);
    // page.ts budgets 12 contexts (src/content/widgets.ts `contexts`); the browser's limit is about 16.
    expect(maxCanvases).toBeGreaterThan(0);
    expect(maxCanvases).toBeLessThanOrEqual(12);
    expect(problems).toEqual([]);
    await page.close();
  });
});
