/**
 * Shared set-up of the browser tests: a vite dev server on a free port and Debian's Chromium driven by
 * playwright-core, with the flags that give WebGL in software (SwiftShader) on a machine without a GPU.
 */
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser, type ConsoleMessage, type Page } from 'playwright-core';
import { createServer, type ViteDevServer } from 'vite';

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** `--use-angle=swiftshader` + `--enable-unsafe-swiftshader` give WebGL 2 without a GPU; `--disable-gpu` keeps Chromium off the missing driver. */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];

export const hasChromium = existsSync(CHROMIUM);

export interface Site {
  server: ViteDevServer;
  url: string;
  close(): Promise<void>;
}

/** Starts the site's vite dev server on a free port. */
export async function startSite(): Promise<Site> {
  const root = fileURLToPath(new URL('../..', import.meta.url));
  const server = await createServer({
    root,
    configFile: resolve(root, 'vite.config.ts'),
    logLevel: 'error',
    server: { port: 0, host: '127.0.0.1', strictPort: false, hmr: false, watch: null },
  });
  await server.listen();
  const addr = server.httpServer?.address();
  if (!addr || typeof addr === 'string') throw new Error('vite dev server has no port');
  return { server, url: `http://127.0.0.1:${addr.port}/`, close: () => server.close() };
}

export async function launch(extraArgs: string[] = []): Promise<Browser> {
  return chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS, ...extraArgs] });
}

/**
 * Console errors and uncaught exceptions of a page. Chromium's own GL driver notes (SwiftShader's
 * "GPU stall due to ReadPixels") are warnings, not errors, and are not collected.
 */
export function collectErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m: ConsoleMessage) => {
    if (m.type() === 'error') errors.push(`console.error: ${m.text()} (${m.location().url})`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  return errors;
}

/** Waits until the explorer on the page has computed curves for its methods. */
export async function waitForExplorer(page: Page, selector = 'quat-explorer'): Promise<void> {
  await page.waitForFunction(
    (sel) => {
      const el = document.querySelector(sel) as (HTMLElement & { curves?: Record<string, unknown> }) | null;
      return !!el && customElements.get('quat-explorer') !== undefined && Object.keys(el.curves ?? {}).length > 0;
    },
    selector,
    { timeout: 20_000 },
  );
}

/**
 * Pixel statistics of an element's area in a real screenshot (what the person sees, whatever the
 * WebGL buffer settings): the number of distinct colours and the standard deviation of luminance.
 */
export async function pixelStats(page: Page, selector: string): Promise<{ colors: number; stdev: number; width: number; height: number }> {
  return pngStats(page, await page.locator(selector).first().screenshot());
}

/** The same statistics of any PNG (e.g. a screenshot inside an iframe), decoded by the page's canvas. */
export async function pngStats(page: Page, png: Buffer): Promise<{ colors: number; stdev: number; width: number; height: number }> {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d') as CanvasRenderingContext2D;
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const colors = new Set<number>();
    let s = 0;
    let s2 = 0;
    const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) {
      colors.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      const y = 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
      s += y;
      s2 += y * y;
    }
    const mean = s / n;
    return { colors: colors.size, stdev: Math.sqrt(Math.max(0, s2 / n - mean * mean)), width: c.width, height: c.height };
  }, png.toString('base64'));
}

/**
 * Counts the WebGL contexts the page creates from now on (an init script: set up before `goto`);
 * {@link webglContexts} reads how many were made and how many are still live (not taken by the browser).
 */
export async function countWebGLContexts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const made: WebGLRenderingContext[] = [];
    (window as unknown as { __gl: () => { made: number; live: number } }).__gl = () => ({ made: made.length, live: made.filter((c) => !c.isContextLost()).length });
    const orig = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, opts?: unknown) {
      const ctx = (orig as (t: string, o?: unknown) => RenderingContext | null).call(this, type, opts);
      if (ctx && (type === 'webgl' || type === 'webgl2') && !made.includes(ctx as WebGLRenderingContext)) made.push(ctx as WebGLRenderingContext);
      return ctx;
    } as typeof orig;
  });
}

/** The WebGL contexts made since {@link countWebGLContexts}, and how many of them are live. */
export function webglContexts(page: Page): Promise<{ made: number; live: number }> {
  return page.evaluate(() => (window as unknown as { __gl: () => { made: number; live: number } }).__gl());
}
