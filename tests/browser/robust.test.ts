/**
 * Widgets and embeds under hostile input and strict hosts (issue 13, items 3, 6 and 7), in Chromium.
 *
 * The script embed is built once into a scratch folder and served by tiny Node static servers on
 * 127.0.0.1 that send NO Access-Control-Allow-Origin header: the host pages come from one port, the
 * script from another (another origin), and one host page carries a strict Content-Security-Policy
 * (`style-src 'self'`: no inserted <style> element may apply). A sandboxed iframe (`sandbox="allow-scripts"`,
 * an opaque origin) loads the script too. The iframe embed (embed.html) is checked on the dev site.
 */
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Browser, Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { buildEmbed, EMBED_FILE } from '../../scripts/build-embed.ts';
import { embedSnippets } from '../../src/widgets/embed-code.ts';
import { collectErrors, hasChromium, launch, startSite, type Site } from './harness.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));

type Snapshot = Record<string, { frames: number[][]; keyIndices: number[]; energy: number; pending: boolean }>;
type El = HTMLElement & { keys: number[][]; curves: Snapshot; ready: Promise<Snapshot> };

interface Static {
  server: Server;
  url: string;
  origin: string;
}

/** A static server without any CORS header: `files` maps a path to [content type, body, extra headers]. */
async function serve(files: () => Record<string, [string, string | Buffer, Record<string, string>?]>): Promise<Static> {
  const server = createServer((req, res) => {
    const path = new URL(req.url ?? '/', 'http://x').pathname;
    const f = files()[path];
    if (!f) {
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': f[0], 'cache-control': 'no-store', ...(f[2] ?? {}) });
    res.end(f[1]);
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const addr = server.address();
  if (!addr || typeof addr === 'string') throw new Error('static server has no port');
  return { server, url: `http://127.0.0.1:${addr.port}/`, origin: `http://127.0.0.1:${addr.port}` };
}

const close = (s?: Static) => new Promise<void>((ok) => (s ? s.server.close(() => ok()) : ok()));

const page = (title: string, body: string, script: string) =>
  `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>${title}</title><link rel="icon" href="data:,">` +
  `<script src="${script}"></script></head><body>${body}</body></html>`;

describe.skipIf(!hasChromium)('strict hosts, hostile attributes and the widgets’ curves (issue 13)', () => {
  let outDir: string;
  let cdn: Static;
  let host: Static;
  let site: Site;
  let browser: Browser;
  const violations: string[] = [];

  beforeAll(async () => {
    outDir = mkdtempSync(join(tmpdir(), 'quatlab-robust-'));
    let js: Buffer | undefined;
    [browser, site] = await Promise.all([launch(), startSite(), buildEmbed(outDir).then((r) => void (js = readFileSync(r.file)))]);
    const scriptUrl = () => `${cdn.url}${EMBED_FILE}`;
    // The script's own server, without CORS; it also serves the page framed in the sandbox (same server, but the sandbox makes its origin opaque).
    cdn = await serve(() => ({
      [`/${EMBED_FILE}`]: ['text/javascript', js as Buffer],
      '/sandboxed.html': ['text/html', page('sandboxed', '<quat-sphere id="s" preset="cusp" methods="slerp,squad" frames="80"></quat-sphere>', EMBED_FILE)],
      // embed.html as written, with its module script pointed at a tiny module of this server: a module needs CORS in a sandbox.
      '/embed.html': ['text/html', readFileSync(resolve(ROOT, 'embed.html'), 'utf8').replace(/<script type="module" src="[^"]+"><\/script>/, '<script type="module" src="./frame-stub.js"></script>')],
      '/src/embed/frame.css': ['text/css', readFileSync(resolve(ROOT, 'src/embed/frame.css'), 'utf8')],
      '/frame-stub.js': ['text/javascript', "document.getElementById('quatlab-embed').replaceChildren(Object.assign(document.createElement('p'), { id: 'ran', textContent: 'script ran' }));"],
    }));
    const strictCsp = `default-src 'self'; script-src ${cdn.origin}; style-src 'self'; worker-src blob:; img-src 'self' data: blob:`;
    host = await serve(() => ({
      '/strict.html': [
        'text/html',
        page('strict', '<quat-sphere id="sp" preset="cusp" methods="slerp,squad,spring" frames="120"></quat-sphere><quat-energy id="en" preset="cusp" methods="squad,spring"></quat-energy>', scriptUrl()),
        { 'content-security-policy': strictCsp },
      ],
      '/sandbox.html': ['text/html', `<!doctype html><html><head><meta charset="utf-8"><title>host</title><link rel="icon" href="data:,"></head><body><iframe id="f" sandbox="allow-scripts" src="${cdn.url}sandboxed.html" width="900" height="900"></iframe><iframe id="e" sandbox="allow-scripts" src="${cdn.url}embed.html#widget=sphere" width="600" height="300"></iframe><iframe id="u" src="${cdn.url}embed.html#widget=sphere" width="600" height="300"></iframe></body></html>`],
      '/widgets.html': [
        'text/html',
        page(
          'widgets',
          '<quat-object id="ob" preset="cusp" methods="slerp"></quat-object>' +
            '<quat-hermite id="he" keys="bogus" w0="ten"></quat-hermite>' +
            '<quat-explorer id="ex" preset="cusp" methods="squad,spring"></quat-explorer>' +
            '<quat-sphere id="tiny" keys="1e-320,0,0,1e-320;1,0,0,0;0,1e-320,0,0" methods="slerp,squad,spring" frames="60"></quat-sphere>' +
            '<quat-sphere id="tinyjson" keys=\'[{"angle":1,"axis":[1e-320,0,0]},{"angle":2,"axis":[0,1e-320,0]}]\' methods="slerp,spring" frames="40"></quat-sphere>',
          scriptUrl(),
        ),
      ],
      '/many.html': [
        'text/html',
        page('many', Array.from({ length: 8 }, (_, i) => `<div style="height: 1400px"><quat-velocity id="w${i}" preset="cusp" methods="squad,spring" frames="${100 + i}"></quat-velocity></div>`).join(''), scriptUrl()),
      ],
    }));
  });

  afterAll(async () => {
    await browser?.close();
    await Promise.all([close(cdn), close(host), site?.close()]);
    if (outDir) rmSync(outDir, { recursive: true, force: true });
  });

  async function open(path: string, viewport = { width: 1100, height: 800 }): Promise<{ p: Page; errors: string[] }> {
    const p = await browser.newPage({ viewport, reducedMotion: 'reduce' });
    const errors = collectErrors(p);
    await p.addInitScript(() => {
      document.addEventListener('securitypolicyviolation', (e) => {
        ((window as unknown as { violations: string[] }).violations ||= []).push(`${e.violatedDirective} ${e.blockedURI}`);
      });
    });
    await p.goto(`${host.url}${path}`);
    return { p, errors };
  }

  it('a host with style-src \'self\' and no CORS header: the classic script runs, the widgets keep their styles (constructable sheets), Spring solves in a blob worker', async () => {
    const { p, errors } = await open('strict.html');
    const curves = await p.evaluate(() => (document.getElementById('sp') as El).ready);
    expect(curves.spring!.pending).toBe(false);
    expect(curves.spring!.frames).toHaveLength(120);
    const styled = await p.evaluate(() => {
      const root = document.getElementById('sp')!.shadowRoot!;
      const view = root.querySelector('.view') as HTMLElement;
      const cs = getComputedStyle(view);
      return { aspect: cs.aspectRatio, position: cs.position, sheets: root.adoptedStyleSheets.length, styleElements: root.querySelectorAll('style').length, violations: (window as unknown as { violations?: string[] }).violations ?? [] };
    });
    violations.push(...styled.violations);
    await p.close();
    expect(styled.aspect).toBe('1 / 1');
    expect(styled.position).toBe('relative');
    expect(styled.sheets).toBeGreaterThanOrEqual(1);
    expect(styled.styleElements).toBe(0);
    expect(styled.violations.filter((v) => v.startsWith('style-src'))).toEqual([]);
    expect(errors).toEqual([]);
  });

  it('a sandboxed iframe (allow-scripts only) from a server without CORS: the script embed works, and copying shows no console error', async () => {
    const { p, errors } = await open('sandbox.html', { width: 1000, height: 1000 });
    const frameOf = async (id: string): Promise<Frame> => {
      const handle = await p.waitForSelector(`#${id}`);
      const f = await handle.contentFrame();
      if (!f) throw new Error(`no frame ${id}`);
      return f;
    };
    const f = await frameOf('f');
    await f.waitForFunction(() => Object.keys((document.getElementById('s') as El | null)?.curves ?? {}).length === 2, null, { timeout: 60_000 });
    const origin: string = await f.evaluate(() => self.origin);
    expect(origin).toBe('null');
    await f.locator('#s details.embed-code summary').click();
    const iframeCode = await f.locator('#s textarea[data-form="iframe"]').inputValue();
    await f.locator('#s button[data-copy="script"]').click();
    await expect.poll(() => f.locator('#s .embed-code .status').textContent()).toMatch(/copied|Selected/);
    // The copied iframe code carries the host's resize listener.
    expect(iframeCode).toMatch(/<\/iframe>\n<script>[\s\S]*quatlab:resize[\s\S]*<\/script>$/);
    // The iframe embed page in the same sandbox: its module script needs CORS, so its message stays and says what to send.
    const e = await frameOf('e');
    const u = await frameOf('u');
    await expect.poll(() => u.evaluate(() => document.getElementById('ran')?.textContent ?? '')).toBe('script ran');
    await p.waitForTimeout(500);
    const wait = await e.evaluate(() => ({ text: document.getElementById('quatlab-embed-wait')?.textContent ?? '', visible: (document.getElementById('quatlab-embed-wait')?.getBoundingClientRect().height ?? 0) > 0 }));
    await p.close();
    expect(wait.visible).toBe(true);
    expect(wait.text).toMatch(/Access-Control-Allow-Origin/);
    expect(wait.text).toMatch(/allow-same-origin/);
    // The one console error is the browser's report of the sandboxed module blocked by CORS (the control frame loaded it).
    expect(errors.filter((m) => !/frame-stub\.js|CORS|Access-Control-Allow-Origin|net::ERR_FAILED/.test(m))).toEqual([]);
  });

  it('errors are kept per attribute: a good ck does not clear frames="ten"; keys="bogus" w0="ten" on a figure shows both', async () => {
    const { p, errors } = await open('widgets.html');
    await p.waitForFunction(() => Object.keys((document.getElementById('ob') as El | null)?.curves ?? {}).length === 1);
    const box = (id: string) => p.evaluate((i) => document.getElementById(i)!.shadowRoot!.querySelector('.errors')?.textContent ?? '', id);
    expect(await box('he')).toMatch(/keys/);
    expect(await box('he')).toMatch(/w0/);
    await p.evaluate(() => document.getElementById('ob')!.setAttribute('frames', 'ten'));
    await expect.poll(() => box('ob')).toMatch(/frames/);
    await p.evaluate(() => document.getElementById('ob')!.setAttribute('ck', '2'));
    await p.waitForTimeout(100);
    expect(await box('ob')).toMatch(/frames/);
    await p.evaluate(() => document.getElementById('ob')!.setAttribute('frames', '90'));
    await expect.poll(() => box('ob')).toBe('');
    await p.close();
    expect(errors).toEqual([]);
  });

  it('tiny key components (1e-320) by attribute and by key-frame JSON give finite unit curves and no error', async () => {
    const { p, errors } = await open('widgets.html');
    for (const id of ['tiny', 'tinyjson']) {
      const c = await p.evaluate((i) => (document.getElementById(i) as El).ready, id);
      for (const [m, curve] of Object.entries(c)) {
        for (const q of curve.frames) {
          expect(q.every(Number.isFinite), `${id} ${m}`).toBe(true);
          expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-9);
        }
      }
      expect(await p.evaluate((i) => document.getElementById(i)!.shadowRoot!.querySelector('.errors')?.textContent ?? '', id)).toBe('');
    }
    await p.close();
    expect(errors).toEqual([]);
  });

  it('curves never hold a curve for other keys: the first change after new keys marks Spring pending; ready replays for a late listener', async () => {
    const { p, errors } = await open('widgets.html');
    await p.evaluate(() => (document.getElementById('ex') as El).ready);
    const r = await p.evaluate(async () => {
      const el = document.getElementById('ex') as El;
      const seen: { detail: { methods: string[]; final: string[]; pending: string[] }; counts: Record<string, number>; pending: Record<string, boolean> }[] = [];
      el.addEventListener('change', (e) => {
        const c = el.curves;
        seen.push({
          detail: (e as CustomEvent).detail,
          counts: Object.fromEntries(Object.entries(c).map(([m, v]) => [m, v.keyIndices.length])),
          pending: Object.fromEntries(Object.entries(c).map(([m, v]) => [m, v.pending])),
        });
      });
      el.keys = [[1, 0, 0, 0], [0.8, 0.6, 0, 0], [0.6, 0, 0.8, 0]];
      const done = await el.ready;
      return { seen, done: Object.fromEntries(Object.entries(done).map(([m, v]) => [m, { n: v.keyIndices.length, pending: v.pending }])) };
    });
    await p.close();
    expect(r.seen.length).toBeGreaterThan(0);
    for (const s of r.seen) for (const n of Object.values(s.counts)) expect(n).toBe(3);
    const first = r.seen[0]!;
    expect(first.detail.final).toContain('squad');
    expect(first.detail.pending).toContain('spring');
    expect(first.detail.final).not.toContain('spring');
    if ('spring' in first.pending) expect(first.pending.spring).toBe(true);
    const last = r.seen[r.seen.length - 1]!;
    expect(last.detail.final).toEqual(['squad', 'spring']);
    expect(last.detail.pending).toEqual([]);
    expect(r.done).toEqual({ squad: { n: 3, pending: false }, spring: { n: 3, pending: false } });
    expect(errors).toEqual([]);
  });

  it('Spring workers are released when a widget stays far out of view or leaves the page', async () => {
    const p = await browser.newPage({ viewport: { width: 900, height: 700 }, reducedMotion: 'reduce' });
    const errors = collectErrors(p);
    let alive = 0;
    let most = 0;
    p.on('worker', (w) => {
      alive++;
      most = Math.max(most, alive);
      w.on('close', () => alive--);
    });
    await p.goto(`${host.url}many.html`);
    for (let i = 0; i < 8; i++) {
      await p.locator(`#w${i}`).scrollIntoViewIfNeeded();
      await p.evaluate((id) => (document.getElementById(id) as El).ready, `w${i}`);
    }
    // Every widget solved once; back at the top, all but the first are far out of view.
    await p.evaluate(() => scrollTo(0, 0));
    await expect.poll(() => alive, { timeout: 20_000, interval: 500 }).toBeLessThanOrEqual(2);
    await p.evaluate(() => document.getElementById('w0')!.remove());
    await expect.poll(() => alive, { timeout: 10_000, interval: 250 }).toBe(0);
    await p.close();
    expect(most).toBeLessThanOrEqual(8);
    expect(errors).toEqual([]);
  }, 120_000);

  it('the iframe embed caps its 3-D view to the screen: an 1100-wide sphere frame is not 1,290 px tall; tiny keys in the fragment stay finite', async () => {
    const p = await browser.newPage({ viewport: { width: 1100, height: 720 }, reducedMotion: 'reduce' });
    const errors = collectErrors(p);
    await p.goto(`${site.url}embed.html#widget=sphere&preset=cusp&keys=1e-320,0,0,1e-320;1,0,0,0;0,0,1,0`);
    const c = await p.waitForFunction(() => {
      const el = document.querySelector('quat-sphere') as El | null;
      return el && Object.keys(el.curves).length === 2 ? el.curves : null;
    }, null, { timeout: 60_000 }).then((h) => h.jsonValue() as Promise<Snapshot>);
    for (const curve of Object.values(c)) for (const q of curve.frames) expect(q.every(Number.isFinite)).toBe(true);
    const size = await p.evaluate(() => ({
      doc: document.documentElement.getBoundingClientRect().height,
      view: (document.querySelector('quat-sphere')!.shadowRoot!.querySelector('.view') as HTMLElement).getBoundingClientRect().height,
      screen: screen.availHeight,
    }));
    await p.close();
    expect(size.view).toBeLessThanOrEqual(Math.round(0.7 * size.screen) + 1);
    expect(size.doc).toBeLessThan(1100);
    expect(errors).toEqual([]);
  });

  it('the copied iframe code carries the resize listener (no browser needed)', () => {
    const s = embedSnippets('quat-sphere', [['preset', 'cusp']], 'https://example.org/q/');
    expect(s.iframe.startsWith('<iframe src="https://example.org/q/embed.html#widget=sphere&amp;preset=cusp"')).toBe(true);
    expect(s.iframe.endsWith(s.hostResize)).toBe(true);
    expect(s.script.startsWith('<script defer src="https://example.org/q/embed/quatlab-widgets.js"></script>')).toBe(true);
  });
});
