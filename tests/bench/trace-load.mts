/**
 * Where a page's load time goes (a diagnostic for issue 12's long tasks): loads one page of the built
 * site (`dist/`, served with gzip) at 390 × 844 in headless Chromium with a Chrome trace, and prints the
 * main thread's tasks over 30 ms with the kinds of work inside each (script by file, style, layout, parse,
 * paint), longest first, after a line of totals: layout and style time, and the time of tasks over 50 ms
 * beyond 50 ms (what Lighthouse's Total Blocking Time adds up, here unthrottled).
 *
 *   npx tsx tests/bench/trace-load.mts chapters/interpolation.html [--dist DIR] [--wait MS]
 *   (TRACE_MIN_MS=10: list tasks over 10 ms; TRACE_LAYOUTS=1: also the longest layouts and their object counts)
 */
import { resolve } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS } from '../browser/harness.ts';
import { serveStatic } from './serve.ts';

interface Ev { name: string; cat: string; ph: string; ts: number; dur?: number; pid: number; tid: number; args?: { data?: { url?: string; frame?: string }; name?: string } }

const args = process.argv.slice(2);
const path = args[0] ?? 'index.html';
const distAt = args.indexOf('--dist');
const waitAt = args.indexOf('--wait');
const site = await serveStatic(resolve(distAt >= 0 ? args[distAt + 1] : 'dist'));
const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS] });
const ctx = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, isMobile: true, hasTouch: true });
const page = await ctx.newPage();
await browser.startTracing(page, { categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'v8.execute', 'blink', 'gpu'] });
await page.goto(site.url + path, { waitUntil: 'load' });
await page.waitForTimeout(waitAt >= 0 ? Number(args[waitAt + 1]) : 5000);
const buf = await browser.stopTracing();
await browser.close();
await site.close();
const events = (JSON.parse(buf.toString()) as { traceEvents: Ev[] }).traceEvents;
// The renderer main thread: the thread named CrRendererMain with the most RunTask time.
const names = events.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
const totals = new Map<string, number>();
for (const e of events) if (e.name === 'RunTask' && e.dur) totals.set(`${e.pid}:${e.tid}`, (totals.get(`${e.pid}:${e.tid}`) ?? 0) + e.dur);
// The page's renderer: the one that parsed its HTML (Chromium's own WebUI renderers run too).
const pagePid = events.find((e) => e.name === 'ParseHTML' && JSON.stringify(e.args ?? {}).includes(site.url))?.pid;
const main = names.filter((n) => pagePid === undefined || n.pid === pagePid).map((n) => `${n.pid}:${n.tid}`).sort((a, b) => (totals.get(b) ?? 0) - (totals.get(a) ?? 0))[0];
const onMain = events.filter((e) => `${e.pid}:${e.tid}` === main && e.ph === 'X' && e.dur !== undefined);
const tasks = onMain.filter((e) => e.name === 'RunTask' && e.dur! > (Number(process.env.TRACE_MIN_MS ?? 30) * 1000));
const KINDS: Record<string, string> = {
  EvaluateScript: 'script', FunctionCall: 'script', 'v8.compile': 'compile', TimerFire: 'script', FireAnimationFrame: 'rAF',
  UpdateLayoutTree: 'style', Layout: 'layout', ParseHTML: 'parse', Paint: 'paint', PrePaint: 'prepaint', Layerize: 'layerize',
  'WebGLRenderingContext::getError': 'gl-wait', GPUTask: 'gpu',
};
const t0 = Math.min(...onMain.map((e) => e.ts));
const sum = (name: string) => onMain.filter((e) => e.name === name).reduce((n, e) => n + e.dur!, 0) / 1000;
const all = onMain.filter((e) => e.name === 'RunTask');
console.log(
  `layout ${sum('Layout').toFixed(0)} ms, style ${sum('UpdateLayoutTree').toFixed(0)} ms; tasks over 50 ms: ${all.filter((t) => t.dur! > 50_000).length}, ` +
    `their time over 50 ms (unthrottled blocking time) ${(all.reduce((n, t) => n + Math.max(0, t.dur! - 50_000), 0) / 1000).toFixed(0)} ms`,
);
for (const t of tasks.sort((a, b) => b.dur! - a.dur!).slice(0, 25)) {
  const inside = onMain.filter((e) => e !== t && e.ts >= t.ts && e.ts + e.dur! <= t.ts + t.dur!);
  const by = new Map<string, number>();
  for (const e of inside) {
    const k = e.name === 'EvaluateScript' || e.name === 'FunctionCall' ? `script ${(e.args?.data?.url ?? '').split('/').pop()}` : KINDS[e.name];
    if (k && (e.name === 'Layout' || e.name === 'UpdateLayoutTree' || e.name === 'ParseHTML' || e.name === 'EvaluateScript' || e.name === 'FunctionCall' || e.name === 'Paint'))
      by.set(k, (by.get(k) ?? 0) + e.dur!);
  }
  const parts = [...by].sort((a, b) => b[1] - a[1]).slice(0, 6).map(([k, d]) => `${k} ${(d / 1000).toFixed(0)}`).join(', ');
  console.log(`${(t.dur! / 1000).toFixed(0).padStart(5)} ms at ${((t.ts - t0) / 1000).toFixed(0).padStart(6)} ms: ${parts}`);
}
if (process.env.TRACE_LAYOUTS) {
  // The longest layouts with the numbers of layout objects Chromium reports for each.
  const lay = onMain.filter((e) => e.name === 'Layout').sort((a, b) => b.dur! - a.dur!).slice(0, 8);
  for (const e of lay) console.log(`layout ${(e.dur! / 1000).toFixed(0)} ms at ${((e.ts - t0) / 1000).toFixed(0)}: ${JSON.stringify((e.args as { beginData?: unknown })?.beginData ?? {})} ${JSON.stringify((e as { args?: { endData?: unknown } }).args?.endData ?? {})}`);
}
