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
import { buildEmbed, checkSelfContained, EMBED_FILE } from '../../scripts/build-embed.ts';
import { parseEmbedParams } from '../../src/embed/params.ts';
import { embedParams, embedSnippets, escapeHtml } from '../../src/widgets/embed-code.ts';
import { decodeState } from '../../src/widgets/url-state.ts';
import { WIDGETS } from '../../src/content/widgets.ts';
import { collectErrors, countWebGLContexts, hasChromium, launch, pixelStats, pngStats, startSite, webglContexts, type Site } from './harness.ts';

const FIXTURES = fileURLToPath(new URL('./fixtures/embed/', import.meta.url));
const SHOTS = process.env.QUATLAB_SHOTS; // a folder to save screenshots in, when set

type El = HTMLElement & { keys: number[][]; curves: Record<string, { frames: number[][]; keyIndices: number[]; energy: number }> };

interface Static {
  server: Server;
  url: string;
  requests: string[];
}

/** A plain static server: `files` maps a path to [content type, body, headers?]; CORS on when asked (a CDN sends it). */
async function serve(files: () => Record<string, [string, string | Buffer, Record<string, string>?]>, cors = false): Promise<Static> {
  const requests: string[] = [];
  const server = createServer((req, res) => {
    const path = new URL(req.url ?? '/', 'http://x').pathname;
    requests.push(path);
    const f = files()[path];
    if (!f) {
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': f[0], 'cache-control': 'no-store', ...(cors ? { 'access-control-allow-origin': '*' } : {}), ...(f[2] ?? {}) });
    res.end(f[1]);
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const addr = server.address();
  if (!addr || typeof addr === 'string') throw new Error('static server has no port');
  return { server, url: `http://127.0.0.1:${addr.port}/`, requests };
}

const close = (s?: Static) => new Promise<void>((ok) => (s ? s.server.close(() => ok()) : ok()));


/** Stand-ins for the registry: classes with the observed attributes of the real widgets. */
/** COMMON_ATTRIBUTES of src/widgets/base.ts (which needs a DOM to import). */
const common = ['keys', 'preset', 'methods', 'frames', 'distribute', 'dropped', 'solver', 'ck'];
const fakeWidgets = (() => {
  const cls = (extra: string[]) => ({ observedAttributes: [...common, ...extra] }) as unknown as CustomElementConstructor;
  return { 'quat-sphere': cls([]), 'quat-explorer': cls(['url-state']) };
})();

describe('embed URLs and snippets (no browser)', () => {
  it('parseEmbedParams reads the fragment, else the query; widget by short or full name', () => {
    expect(parseEmbedParams('#widget=explorer&preset=cusp&methods=squad,spring', '', fakeWidgets)).toEqual({
      tag: 'quat-explorer',
      attributes: [
        ['preset', 'cusp'],
        ['methods', 'squad,spring'],
      ],
      errors: [],
    });
    expect(parseEmbedParams('', '?widget=quat-sphere&frames=80', fakeWidgets)).toEqual({ tag: 'quat-sphere', attributes: [['frames', '80']], errors: [] });
    // The fragment wins when it has anything.
    expect(parseEmbedParams('#widget=sphere', '?widget=explorer', fakeWidgets).tag).toBe('quat-sphere');
  });

  it('parseEmbedParams rejects unknown widgets and parameters by name, internal attributes included', () => {
    const r = parseEmbedParams('#widget=explorer&url-state=&colour=red&preset=a&preset=b', '', fakeWidgets);
    expect(r.tag).toBe('quat-explorer');
    expect(r.attributes).toEqual([['preset', 'a']]);
    expect(r.errors).toEqual([
      'unknown parameter "url-state" for explorer (expected: widget, keys, preset, methods, frames, distribute, dropped, solver, ck)',
      'unknown parameter "colour" for explorer (expected: widget, keys, preset, methods, frames, distribute, dropped, solver, ck)',
      'preset: given more than once; the first value is used',
    ]);
    const bad = parseEmbedParams('#widget=%3Cscript%3Ealert(1)%3C%2Fscript%3E&preset=cusp', '', fakeWidgets);
    expect(bad).toEqual({ tag: null, attributes: [], errors: ['widget: unknown widget "<script>alert(1)</script>" (expected one of: sphere, explorer)'] });
    expect(parseEmbedParams('', '', fakeWidgets).errors).toEqual(['widget: no widget named (add widget=… with one of: sphere, explorer)']);
    // Not an own property of the registry object: no prototype lookups.
    expect(parseEmbedParams('#widget=constructor', '', fakeWidgets).tag).toBeNull();
  });

  it('embedParams writes the state that differs from the defaults, then other observed attributes as set', () => {
    const cls = { observedAttributes: [...common, 'autoplay', 'ghosts', 'url-state'] } as unknown as CustomElementConstructor;
    const { state, errors } = decodeState('preset=cusp&methods=squad,spring&dropped=w', { methods: ['slerp', 'squad', 'spring'] });
    expect(errors).toEqual([]);
    const attrs: Record<string, string> = { autoplay: 'off', 'url-state': '', frames: '999' };
    expect(embedParams(cls, state, common, (n) => attrs[n] ?? null)).toEqual([
      ['preset', 'cusp'],
      ['methods', 'squad,spring'],
      ['dropped', 'w'],
      ['autoplay', 'off'],
    ]);
    // Without a store (a chapter figure), the attributes as set, internal ones left out.
    expect(embedParams(cls, undefined, [], (n) => attrs[n] ?? null)).toEqual([
      ['frames', '999'],
      ['autoplay', 'off'],
    ]);
  });

  it('embedSnippets escapes attribute values and carries title and allow="fullscreen"', () => {
    const s = embedSnippets('quat-sphere', [['keys', '1,0,0,0;0,1,0,0'], ['methods', 'slerp"><script>x</script>']], 'https://example.org/quatlab/');
    expect(s.script).toBe(
      '<script defer src="https://example.org/quatlab/embed/quatlab-widgets.js"></script>\n' +
        '<quat-sphere keys="1,0,0,0;0,1,0,0" methods="slerp&quot;&gt;&lt;script&gt;x&lt;/script&gt;"></quat-sphere>',
    );
    expect(s.url).toBe('https://example.org/quatlab/embed.html#widget=sphere&keys=1,0,0,0;0,1,0,0&methods=slerp%22%3E%3Cscript%3Ex%3C%2Fscript%3E');
    expect(s.iframe).toMatch(/^<iframe src="https:\/\/example\.org\/quatlab\/embed\.html#widget=sphere&amp;keys=1,0,0,0;0,1,0,0&amp;methods=slerp%22%3E%3Cscript%3Ex%3C%2Fscript%3E" title="quatlab: key frames on the quaternion sphere" /);
    expect(s.iframe).toMatch(/ allow="fullscreen"/);
    expect(s.hostResize).toMatch(/quatlab:resize/);
    expect(escapeHtml(`<a href='x'>&</a>`)).toBe('&lt;a href=&#39;x&#39;&gt;&amp;&lt;/a&gt;');
  });

  it('the Embedding page names every built widget and each of its attributes', () => {
    const page = readFileSync(resolve(FIXTURES, '../../../../content/embedding.md'), 'utf8');
    const missing: string[] = [];
    for (const [tag, spec] of Object.entries(WIDGETS)) {
      if (!spec.implemented) continue;
      if (!page.includes(`\`${tag}\``)) missing.push(tag);
      for (const a of Object.keys(spec.attrs)) if (!page.includes(`\`${a}\``)) missing.push(`${tag} ${a}`);
    }
    for (const a of ['autoplay', 'ghosts', 'no-embed-code', 'quatlab:resize', 'allow="fullscreen"']) if (!page.includes(a)) missing.push(a);
    expect(missing).toEqual([]);
  });

  it('checkSelfContained refuses an import of another module or a file next to the script', () => {
    expect(() => checkSelfContained('const a=1;export{a};')).not.toThrow();
    expect(() => checkSelfContained('import{x}from"./chunk.js";')).toThrow(/import of another module/);
    expect(() => checkSelfContained('const w=new Worker(new URL("./w.js",import.meta.url));')).toThrow(/file URL next to the script/);
  });
});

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
    const page = (name: string) => (): [string, string, Record<string, string>?] => [
      'text/html',
      readFileSync(resolve(FIXTURES, name), 'utf8').replaceAll('{{SCRIPT}}', `${cdn.url}${EMBED_FILE}`).replaceAll('{{FRAME}}', `${site.url}embed.html`),
    ];
    host = await serve(() => ({
      '/host.html': page('host.html')(),
      '/bad.html': page('bad.html')(),
      '/many.html': page('many.html')(),
      // Scripts from itself and the CDN only; workers from itself only (so no blob: worker).
      '/strict.html': ['text/html', page('strict.html')()[1], { 'content-security-policy': `script-src 'self' ${new URL(cdn.url).origin}; worker-src 'self'` }],
      '/host.js': ['text/javascript', readFileSync(resolve(FIXTURES, 'host.js'), 'utf8')],
    }));
    // Warm the dev server on embed.html and its lazily loaded 3-D views, so the first iframe is not the
    // slow one. A first visit may race the dev server's dependency optimizer (the lazy chunk fails to
    // load once); the second visit then finds everything optimized.
    const warm = await browser.newPage();
    for (let attempt = 0; attempt < 2; attempt++) {
      await warm.goto(`${site.url}embed.html#widget=sphere`);
      const drawn = await warm
        .waitForFunction(() => !!document.querySelector('quat-sphere')?.shadowRoot?.querySelector('.view canvas'), null, { timeout: 60_000 })
        .then(() => true, () => false);
      const failed = await warm.evaluate(() => /could not load/.test(document.querySelector('quat-sphere')?.shadowRoot?.querySelector('.errors')?.textContent ?? ''));
      if (drawn && !failed) break;
    }
    await warm.close();
  });

  afterAll(async () => {
    await browser?.close();
    await Promise.all([site?.close(), close(cdn), close(host)]);
    if (outDir) rmSync(outDir, { recursive: true, force: true });
  });

  it('the script embed is one self-contained file', () => {
    // One classic script with three.js, d3, the widgets and the inlined worker: under 1.5 MB before gzip.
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
      page = await browser.newPage({ viewport: { width: 1200, height: 900 }, reducedMotion: 'reduce', permissions: ['clipboard-read', 'clipboard-write'] });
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
      // The square sphere view alone is as tall as the 420 px frame is wide: the frame grew from 300 px; the
      // sphere's legend and the selected key's readout sit under the view (764 px when this bound was set).
      expect(r.last).toBeGreaterThan(420);
      expect(r.last).toBeLessThan(900);
      // It settles: a handful of messages, not a feedback loop.
      expect(r.count).toBeLessThan(8);
    });

    it('the host’s globals and styles stay the host’s; only element names are added', async () => {
      const r = await page.evaluate(() => {
        const w = window as unknown as Record<string, unknown>;
        const tags = ['quat-explorer', 'quat-sphere', 'quat-object', 'quat-velocity', 'quat-energy'];
        const body = getComputedStyle(document.body).fontFamily;
        const inside = getComputedStyle(document.getElementById('sp')!.shadowRoot!.querySelector('.frame')!);
        const before = new Set(w.namesBefore as string[]);
        // Names the host page itself adds (its script's, and window[0], its iframe) are not the embed's.
        const host = ['namesBefore', 'd3', 'THREE', 'hostMessages', 'strayMessages'];
        const added = Object.getOwnPropertyNames(window).filter((n) => !before.has(n) && !host.includes(n) && !/^\d+$/.test(n));
        return { added, d3: w.d3, THREE: w.THREE, defined: tags.filter((t) => customElements.get(t)), body, insideFont: inside.fontFamily, insideDisplay: inside.display, insideBorder: inside.borderTopStyle };
      });
      expect(r.added).toEqual([]);
      expect(r.d3).toBe('the host page’s d3');
      expect(r.THREE).toBe('the host page’s THREE');
      expect(r.defined).toEqual(['quat-explorer', 'quat-sphere', 'quat-object', 'quat-velocity', 'quat-energy']);
      expect(r.body).toMatch(/Georgia/);
      expect(r.insideFont).toMatch(/system-ui/);
      expect(r.insideDisplay).toBe('block');
      expect(r.insideBorder).toBe('solid');
    });

    it('a widget follows its container when the host resizes it', async () => {
      await page.locator('#sp').scrollIntoViewIfNeeded();
      const size = () =>
        page.evaluate(() => {
          const canvas = document.getElementById('sp')!.shadowRoot!.querySelector('.view canvas') as HTMLCanvasElement;
          return { css: Math.round(canvas.getBoundingClientRect().width), buffer: canvas.width };
        });
      const before = await size();
      await page.evaluate(() => (document.getElementById('c-sp')!.style.width = '600px'));
      // Polled for up to 5 s: the view redraws at its new size in a task of its own, which a loaded
      // machine (the test suite's own browsers on 2 cores) can put off past the default second.
      const within = { timeout: 5_000 };
      await expect.poll(async () => (await size()).css, within).toBeGreaterThan(before.css + 150);
      // The drawing buffer follows the new size too (not just a stretched picture).
      await expect.poll(async () => (await size()).buffer, within).toBeGreaterThan(before.buffer * 1.3);
      await page.evaluate(() => (document.getElementById('c-sp')!.style.width = '380px'));
      await expect.poll(async () => (await size()).css, within).toBe(before.css);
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


    it('"Embed code" gives both forms for the current state, and each reproduces it', async () => {
      // Edited keys (not a preset) and a method list other than the default Slerp + Squad.
      await page.evaluate(() => {
        const el = document.getElementById('sp') as El;
        el.setAttribute('methods', 'squad,lerp');
        el.keys = [
          [1, 0, 0, 0],
          [0.3, 0.9, 0.3, 0],
          [0.2, 0.5, -0.8, 0.1],
        ];
      });
      const panel = page.locator('#sp details.embed-code');
      await panel.locator('summary').click();
      const [script, iframe] = await panel.locator('textarea').evaluateAll((t) => (t as HTMLTextAreaElement[]).map((x) => x.value));
      expect(script).toMatch(/^<script defer src="[^"]*\/embed\/quatlab-widgets\.js"><\/script>\n<quat-sphere keys="[-0-9.,;]+" methods="squad,lerp" frames="120"><\/quat-sphere>$/);
      expect(iframe).toMatch(/^<iframe src="[^"]*\/embed\.html#widget=sphere&amp;keys=[-0-9.,;]+&amp;methods=squad,lerp&amp;frames=120" title="quatlab: [^"]+" [^>]*allow="fullscreen"/);
      await panel.locator('button[data-copy="script"]').click();
      await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).toBe(script);
      // Paste both into the page (pointing the iframe at the test's site) and compare the keys.
      const keys = await page.evaluate((snippets) => {
        const t = document.createElement('template');
        t.innerHTML = snippets.script.split('\n')[1];
        const el = t.content.firstElementChild as El;
        el.id = 'pasted';
        document.body.append(el);
        return el.keys;
      }, { script });
      const original = await page.evaluate(() => (document.getElementById('sp') as El).keys);
      for (let i = 0; i < original.length; i++) for (let j = 0; j < 4; j++) expect(Math.abs(keys[i][j] - original[i][j])).toBeLessThan(2e-7);
      const src = iframe.match(/src="([^"]+)"/)![1].replaceAll('&amp;', '&');
      const fragment = src.slice(src.indexOf('#'));
      const pasted = await browser.newPage();
      await pasted.goto(`${site.url}embed.html${fragment}`);
      await pasted.waitForFunction(() => Object.keys((document.querySelector('quat-sphere') as El | null)?.curves ?? {}).length === 2, null, { timeout: 30_000 });
      const fromFrame = await pasted.evaluate(() => (document.querySelector('quat-sphere') as El).keys);
      await pasted.close();
      for (let i = 0; i < original.length; i++) for (let j = 0; j < 4; j++) expect(Math.abs(fromFrame[i][j] - original[i][j])).toBeLessThan(2e-7);
      await page.evaluate(() => document.getElementById('pasted')?.remove());
    });

    it('nothing was requested from any other place, and no console error occurred', () => {
      const origins = new Set(requests.map((u) => new URL(u).origin));
      for (const o of origins) expect([new URL(host.url).origin, new URL(cdn.url).origin, new URL(site.url).origin, 'null']).toContain(o);
      expect(cdn.requests.filter((p) => p !== `/${EMBED_FILE}`)).toEqual([]);
      expect(errors).toEqual([]);
    });
  });

  describe('the same embeds with malformed attributes and a <script> payload in URL parameters', () => {
    let page: Page;
    let errors: string[];

    beforeAll(async () => {
      page = await browser.newPage({ viewport: { width: 1000, height: 1400 }, reducedMotion: 'reduce' });
      errors = collectErrors(page);
      page.on('dialog', (d) => {
        errors.push(`dialog: ${d.message()}`);
        void d.dismiss();
      });
      await page.goto(`${host.url}bad.html`);
      await page.waitForFunction(() => Object.keys((document.getElementById('ok') as El | null)?.curves ?? {}).length > 0, null, { timeout: 30_000 });
      for (const id of ['fr-bad', 'fr-nowidget']) {
        await page.frameLocator(`#${id}`).locator('.embed-errors').waitFor({ timeout: 30_000 });
      }
    });

    it('bad attributes show in the widget’s own error box, as text; the other widget works', async () => {
      const a = await page.locator('#bad-attr .errors').innerText();
      expect(a).toMatch(/unknown method "<img src=x onerror="alert\(1\)">"/);
      expect(a).toMatch(/frames: "-3" is not a whole number/);
      const k = await page.locator('#bad-keys .errors').innerText();
      expect(k).toMatch(/keys: key 1 has 1 components, expected 4/);
      const r = await page.evaluate(() => {
        const count = (id: string, sel: string) => document.getElementById(id)!.shadowRoot!.querySelectorAll(sel).length;
        return {
          imgs: count('bad-attr', 'img') + count('bad-keys', 'img'),
          scripts: count('bad-attr', 'script') + count('bad-keys', 'script'),
          // The last good state stays: the default keys and methods where the attribute was rejected.
          badMethods: Object.keys((document.getElementById('bad-attr') as El).curves),
          badKeys: (document.getElementById('bad-keys') as El).keys.length,
          ok: Object.keys((document.getElementById('ok') as El).curves),
          after: document.getElementById('after')!.textContent,
        };
      });
      expect(r).toEqual({ imgs: 0, scripts: 0, badMethods: ['slerp', 'squad'], badKeys: 6, ok: ['slerp'], after: 'The host page keeps working.' });
      expect(await page.locator('#ok svg path[data-method]').count()).toBe(1);
    });

    it('the iframe shows the rejected URL parameters as text, runs no payload and still shows a working widget', async () => {
      const f = page.frameLocator('#fr-bad');
      const pageBox = await f.locator('.embed-errors').innerText();
      expect(pageBox).toMatch(/unknown parameter "colour" for explorer/);
      const widgetBox = await f.locator('quat-explorer .errors').first().innerText();
      expect(widgetBox).toMatch(/preset: unknown preset "<script>parent\.postMessage\('pwned','\*'\)<…"/);
      expect(widgetBox).toMatch(/unknown method "<img src=x onerror=alert\(3\)>"/);
      const none = await page.frameLocator('#fr-nowidget').locator('.embed-errors').innerText();
      expect(none).toMatch(/widget: unknown widget "<script>alert\(4\)<\/script>" \(expected one of: .*explorer/);
      for (const id of ['fr-bad', 'fr-nowidget']) {
        const frame = page.frames().find((x) => x !== page.mainFrame() && x.url().includes(id === 'fr-bad' ? '#widget=explorer' : '?widget='));
        expect(frame, id).toBeDefined();
        const n = await frame!.evaluate(() => {
          let imgs = 0;
          let scripts = 0;
          const walk = (root: Document | ShadowRoot) => {
            imgs += root.querySelectorAll('img').length;
            scripts += root.querySelectorAll('body script').length;
            for (const el of root.querySelectorAll('*')) if (el.shadowRoot) walk(el.shadowRoot);
          };
          walk(document);
          return { imgs, scripts, widget: document.querySelector('quat-explorer') ? Object.keys((document.querySelector('quat-explorer') as El).curves) : null };
        });
        expect(n.imgs + n.scripts, id).toBe(0);
        if (id === 'fr-bad') expect(n.widget).toEqual(['slerp', 'squad']);
      }
      expect(await page.evaluate(() => (window as unknown as { strayMessages?: string[] }).strayMessages)).toBeUndefined();
      // The explorer under the error boxes draws its sphere.
      const view = page.frameLocator('#fr-bad').locator('quat-explorer quat-sphere .view').first();
      await page.locator('#fr-bad').scrollIntoViewIfNeeded();
      await expect.poll(async () => (await pngStats(page, await view.screenshot())).colors, { timeout: 20_000 }).toBeGreaterThan(50);
    });

    it('no dialog opened and no console error occurred', async () => {
      if (SHOTS) {
        const height = await page.evaluate(() => document.documentElement.scrollHeight);
        await page.setViewportSize({ width: 1000, height });
        await page.waitForTimeout(1500);
        await page.locator('#fr-bad').screenshot({ path: join(SHOTS, 'embed-bad-frame.png') });
        await page.screenshot({ path: join(SHOTS, 'embed-bad.png') });
      }
      expect(errors).toEqual([]);
    });
  });

  it('embed.html reaches every registered widget by its short name, each drawing with no error box', async () => {
    const page = await browser.newPage({ viewport: { width: 1000, height: 800 }, reducedMotion: 'reduce' });
    const errors = collectErrors(page);
    await page.goto(`${site.url}embed.html`);
    // With no widget named, the frame lists them all.
    const listed = (await page.locator('.embed-errors').innerText()).match(/one of: ([^)]*)\)/)?.[1].split(', ') ?? [];
    expect(listed).toEqual(expect.arrayContaining(['explorer', 'sphere', 'object', 'velocity', 'energy']));
    const bad: string[] = [];
    for (const id of listed) {
      await page.evaluate((w) => (location.hash = `widget=${w}`), id);
      try {
        await page.waitForFunction(
          (t) => {
            const root = document.querySelector(t)?.shadowRoot;
            return !!root && (!!root.querySelector('svg, canvas, table, input, .no-webgl') || [...root.querySelectorAll('*')].some((n) => n.tagName.includes('-')));
          },
          `quat-${id}`,
          { timeout: 15_000 },
        );
      } catch {
        bad.push(`${id}: did not draw`);
        continue;
      }
      const r = await page.evaluate((t) => {
        const box = document.querySelector(t)!.shadowRoot!.querySelector<HTMLElement>('.errors');
        return { frame: document.querySelector('.embed-errors')?.textContent ?? null, widget: box && !box.hidden ? box.textContent : null, title: document.title };
      }, `quat-${id}`);
      if (r.frame || r.widget) bad.push(`${id}: ${r.frame ?? ''} ${r.widget ?? ''}`);
      if (r.title !== `quatlab ${id}`) bad.push(`${id}: title ${r.title}`);
    }
    await page.close();
    console.log(`embed.html: ${listed.length} widgets reachable`);
    expect(bad).toEqual([]);
    expect(errors).toEqual([]);
  });

  it('under a host CSP without blob: workers, Spring runs on the main thread and still solves', async () => {
    const page = await browser.newPage({ viewport: { width: 1200, height: 900 }, reducedMotion: 'reduce' });
    const errors = collectErrors(page);
    const workers: string[] = [];
    page.on('worker', (w) => workers.push(w.url()));
    await page.goto(`${host.url}strict.html`);
    await expect.poll(() => page.evaluate(() => 'spring' in ((document.getElementById('ex') as El | null)?.curves ?? {})), { timeout: 30_000 }).toBe(true);
    const r = await page.evaluate(() => {
      const el = document.getElementById('ex') as El;
      return { frames: el.curves.spring.frames.length, energy: el.curves.spring.energy, squad: el.curves.squad.energy };
    });
    await page.close();
    expect(workers).toEqual([]);
    expect(r.frames).toBe(200);
    // The same solve as in a worker: below Squad's energy on the cusp (2.5e-5 against 3.2e-5).
    expect(r.energy).toBeLessThan(r.squad);
    // The one console error is the browser's own report of the blocked worker.
    expect(errors.length).toBe(1);
    expect(errors[0]).toMatch(/Creating a worker from 'blob:.*violates the following Content Security Policy directive/);
  });

  describe('ten widgets on one page', () => {
    let page: Page;
    let errors: string[];

    beforeAll(async () => {
      page = await browser.newPage({ viewport: { width: 1100, height: 800 }, reducedMotion: 'reduce' });
      errors = collectErrors(page);
      // Count WebGL contexts as the page creates them; a live one is one the browser has not taken away.
      await countWebGLContexts(page);
      await page.goto(`${host.url}many.html`);
      await page.waitForFunction(() => customElements.get('quat-explorer') !== undefined, null, { timeout: 30_000 });
    });

    it('widgets start when scrolled into view and stay within the WebGL context limit', async () => {
      const gl = () => webglContexts(page);
      await page.waitForTimeout(500);
      const atTop = await gl();
      // Only the first explorer (two 3-D views) and what lies within the 300 px margin below it.
      expect(atTop.made).toBeLessThanOrEqual(4);
      let maxLive = atTop.live;
      const height = await page.evaluate(() => document.documentElement.scrollHeight);
      for (let y = 0; y <= height; y += 400) {
        await page.evaluate((top) => scrollTo(0, top), y);
        await page.waitForTimeout(120);
        maxLive = Math.max(maxLive, (await gl()).live);
      }
      const end = await gl();
      // Chromium keeps 16 contexts per page and drops the oldest beyond; quatlab stays well under.
      expect(maxLive).toBeLessThanOrEqual(8);
      expect(end.made).toBeGreaterThan(8);
      console.log(`ten widgets: ${end.made} WebGL contexts made while scrolling, at most ${maxLive} live at once`);
    });

    it('each widget has its own state, and the Spring solves of the three explorers do not cross', async () => {
      await expect
        .poll(() => page.evaluate(() => ['w0', 'w4', 'w9'].every((id) => 'spring' in (document.getElementById(id) as El).curves)), { timeout: 40_000 })
        .toBe(true);
      const r = await page.evaluate(() =>
        ['w0', 'w4', 'w9'].map((id) => {
          const el = document.getElementById(id) as El;
          const c = el.curves.spring;
          const keyErr = Math.max(...c.keyIndices.map((f, k) => Math.max(...c.frames[f].map((v, j) => Math.abs(Math.abs(v) - Math.abs(el.keys[k][j]))))));
          return { frames: c.frames.length, keys: el.keys.length, keyIndices: c.keyIndices.length, keyErr };
        }),
      );
      // cusp: 5 keys over 200 frames; table51: 6 over the report's 550; pendulum at frames=150.
      expect(r.map((x) => [x.frames, x.keyIndices])).toEqual([
        [200, r[0].keys],
        [550, r[1].keys],
        [150, r[2].keys],
      ]);
      for (const x of r) expect(x.keyErr).toBeLessThan(1e-9);
    });

    it('the last widget answers the keyboard within a frame or two, and no console error occurred', async () => {
      await page.locator('#w8').scrollIntoViewIfNeeded();
      await page.waitForTimeout(300);
      await page.locator('#w8 .view').first().focus();
      await page.keyboard.press(']');
      const before = await page.evaluate(() => (document.getElementById('w8') as El).keys);
      const t0 = Date.now();
      await page.keyboard.press('ArrowRight');
      await page.waitForFunction((b) => (document.getElementById('w8') as El).keys.some((k, i) => k.some((c, j) => c !== b[i][j])), before, { timeout: 5_000 });
      const ms = Date.now() - t0;
      console.log(`ten widgets: a key step on the last one took ${ms} ms round trip`);
      expect(ms).toBeLessThan(1000);
      expect(errors).toEqual([]);
    });
  });
});
