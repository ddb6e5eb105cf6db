/**
 * Where a page's load time goes (a diagnostic for issue 12's long tasks): loads one page of the built
 * site (`dist/`, served with gzip) at 390 × 844 in headless Chromium with a Chrome trace, and prints the
 * main thread's tasks over 30 ms with the kinds of work inside each (script by file, style, layout, parse,
 * paint), longest first, after a line of totals: layout and style time, and the time of tasks over 50 ms
 * beyond 50 ms (what Lighthouse's Total Blocking Time adds up, here unthrottled).
 *
 *   npx tsx tests/bench/trace-load.mts chapters/interpolation.html [--dist DIR] [--wait MS]
 *   (TRACE_MIN_MS=10: list tasks over 10 ms; TRACE_LAYOUTS=1: also the longest layouts and their object counts;
 *    TRACE_JS=1: under each task, the functions its JavaScript samples were in, by self time (TRACE_JS=total:
 *    inclusive of what they called); TRACE_WARM=N: load the page N times before the traced load; TRACE_EVENTS=1:
 *    the longest trace events inside each task, with their CPU time; TRACE_SORT=cpu: the tasks with the most CPU time
 *    first, each kind of work as wall/CPU ms; TRACE_WIDTH=1280: a desktop viewport
 *    (1280 × 900, no touch) instead of the phone's; a non-minified
 *    build names them: `npx vite build --minify false --outDir DIR`)
 */
import { resolve } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS } from '../browser/harness.ts';
import { serveStatic } from './serve.ts';
import { eventsOn, pageMainThread, type TraceEvent } from './trace.ts';

const args = process.argv.slice(2);
const path = args[0] ?? 'index.html';
const distAt = args.indexOf('--dist');
const waitAt = args.indexOf('--wait');
const site = await serveStatic(resolve(distAt >= 0 ? args[distAt + 1] : 'dist'));
const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS] });
// TRACE_WARM=N: load the page N times first, each in a page of its own (a browser's later pages can differ:
// its GPU process, caches and compiled code are warm).
for (let i = 0; i < Number(process.env.TRACE_WARM ?? 0); i++) {
  const p = await browser.newPage();
  await p.goto(site.url + path, { waitUntil: 'load' });
  await p.waitForTimeout(waitAt >= 0 ? Number(args[waitAt + 1]) : 5000);
  await p.close();
}
const desktop = Number(process.env.TRACE_WIDTH ?? 390) > 600;
const ctx = await browser.newContext(
  desktop
    ? { viewport: { width: Number(process.env.TRACE_WIDTH), height: 900 }, deviceScaleFactor: 1 }
    : { viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, isMobile: true, hasTouch: true },
);
const page = await ctx.newPage();
await browser.startTracing(page, { categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'v8.execute', 'blink', 'gpu', ...(process.env.TRACE_JS ? ['disabled-by-default-v8.cpu_profiler'] : [])] });
await page.goto(site.url + path, { waitUntil: 'load' });
await page.waitForTimeout(waitAt >= 0 ? Number(args[waitAt + 1]) : 5000);
const buf = await browser.stopTracing();
await browser.close();
await site.close();
const events = (JSON.parse(buf.toString()) as { traceEvents: TraceEvent[] }).traceEvents;
const main = pageMainThread(events, site.url) ?? '';
const onMain = eventsOn(events, main);
// TRACE_SORT=cpu: the tasks over TRACE_MIN_MS of CPU time, most CPU first (what a task costs wherever it
// waited), each kind of work inside as wall/CPU; by default the tasks over TRACE_MIN_MS of wall time.
const byCpu = process.env.TRACE_SORT === 'cpu';
const time = (e: TraceEvent) => (byCpu ? (e.tdur ?? e.dur!) : e.dur!);
const tasks = onMain.filter((e) => e.name === 'RunTask' && time(e) > Number(process.env.TRACE_MIN_MS ?? 30) * 1000);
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
// JavaScript samples (TRACE_JS): the profiler's chunks on the main thread, each sample a node and a time.
const samples: { ts: number; fn: string; stack: string[] }[] = [];
if (process.env.TRACE_JS) {
  const [pid, tid] = main.split(':').map(Number);
  const nodes = new Map<number, string>();
  const parentOf = new Map<number, number>();
  const stackOf = (id: number): string[] => {
    const out: string[] = [];
    for (let p: number | undefined = id; p !== undefined; p = parentOf.get(p)) out.push(nodes.get(p) ?? `node ${p}`);
    return [...new Set(out)];
  };
  type P = TraceEvent & { id?: string; args?: { data?: { startTime?: number; cpuProfile?: { nodes?: { id: number; callFrame: { functionName: string; url: string; lineNumber: number } }[]; samples?: number[] }; timeDeltas?: number[] } } };
  // The main thread's profile is the 'Profile' event on its thread; its chunks come from the sampler's thread with the same id.
  const profile = (events as P[]).find((e) => e.name === 'Profile' && e.pid === pid && e.tid === tid);
  let ts = profile?.args?.data?.startTime ?? 0;
  for (const e of events as P[]) {
    if (e.name !== 'ProfileChunk' || e.pid !== pid || e.id !== profile?.id) continue;
    const d = e.args!.data!;
    for (const n of (d.cpuProfile?.nodes ?? []) as { id: number; parent?: number; callFrame: { functionName: string; url?: string; lineNumber?: number } }[]) {
      nodes.set(n.id, `${n.callFrame.functionName || '(anon)'} ${(n.callFrame.url ?? '').split('/').pop()}:${(n.callFrame.lineNumber ?? 0) + 1}`);
      if (n.parent !== undefined) parentOf.set(n.id, n.parent);
    }
    (d.cpuProfile?.samples ?? []).forEach((id, i) => {
      ts += d.timeDeltas?.[i] ?? 0;
      samples.push({ ts, fn: nodes.get(id) ?? `node ${id}`, stack: process.env.TRACE_JS === 'total' ? stackOf(id) : [] });
    });
  }
}
for (const t of tasks.sort((a, b) => time(b) - time(a)).slice(0, 25)) {
  const inside = onMain.filter((e) => e !== t && e.ts >= t.ts && e.ts + e.dur! <= t.ts + t.dur!);
  const by = new Map<string, { wall: number; cpu: number }>();
  for (const e of inside) {
    const k = e.name === 'EvaluateScript' || e.name === 'FunctionCall' ? `script ${(e.args?.data?.url ?? '').split('/').pop()}` : KINDS[e.name];
    if (k && (e.name === 'Layout' || e.name === 'UpdateLayoutTree' || e.name === 'ParseHTML' || e.name === 'EvaluateScript' || e.name === 'FunctionCall' || e.name === 'Paint')) {
      const b = by.get(k) ?? { wall: 0, cpu: 0 };
      b.wall += e.dur!;
      b.cpu += e.tdur ?? e.dur!;
      by.set(k, b);
    }
  }
  const ms = (us: number) => (us / 1000).toFixed(0);
  const parts = [...by]
    .sort((a, b) => (byCpu ? b[1].cpu - a[1].cpu : b[1].wall - a[1].wall))
    .slice(0, 6)
    .map(([k, d]) => `${k} ${ms(d.wall)}${byCpu ? `/${ms(d.cpu)}` : ''}`)
    .join(', ');
  // tdur: the thread's CPU time in the task (wall time minus the time the machine ran something else).
  console.log(`${(t.dur! / 1000).toFixed(0).padStart(5)} ms at ${((t.ts - t0) / 1000).toFixed(0).padStart(6)} ms (CPU ${((t.tdur ?? t.dur!) / 1000).toFixed(0)}): ${parts}`);
  // TRACE_EVENTS=1: the longest events inside (what a task whose CPU time is far below its wall time waited in).
  if (process.env.TRACE_EVENTS) {
    const longest = inside.filter((e) => e.dur! > 5000).sort((a, b) => b.dur! - a.dur!).slice(0, 10);
    console.log(`        events: ${longest.map((e) => `${e.name} ${(e.dur! / 1000).toFixed(0)} (CPU ${((e.tdur ?? e.dur!) / 1000).toFixed(0)})`).join('; ')}`);
  }
  if (samples.length) {
    const fns = new Map<string, number>();
    const mine = samples.filter((s) => s.ts >= t.ts && s.ts <= t.ts + t.dur!);
    // TRACE_JS=total: time inclusive of callees (each function once per sample), else self time.
    for (const s of mine) for (const f of s.stack.length ? s.stack : [s.fn]) fns.set(f, (fns.get(f) ?? 0) + 1);
    const per = mine.length ? t.dur! / 1000 / mine.length : 0;
    console.log(`        ${[...fns].sort((a, b) => b[1] - a[1]).slice(0, process.env.TRACE_JS === 'total' ? 24 : 8).map(([f, n]) => `${f} ${(n * per).toFixed(0)}`).join('; ')}`);
  }
}
if (process.env.TRACE_LAYOUTS) {
  // The longest layouts with the numbers of layout objects Chromium reports for each.
  const lay = onMain.filter((e) => e.name === 'Layout').sort((a, b) => b.dur! - a.dur!).slice(0, 8);
  for (const e of lay) console.log(`layout ${(e.dur! / 1000).toFixed(0)} ms at ${((e.ts - t0) / 1000).toFixed(0)}: ${JSON.stringify((e.args as { beginData?: unknown })?.beginData ?? {})} ${JSON.stringify((e as { args?: { endData?: unknown } }).args?.endData ?? {})}`);
}
