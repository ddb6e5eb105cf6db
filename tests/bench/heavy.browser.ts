/**
 * The heaviest widget configuration the widgets accept (issue 13): one `<quat-explorer>` with the most
 * keys (MAX_KEYS = 200), the most frames (MAX_FRAMES = 5000) and every method, Spring included, from the
 * built script embed on a plain page, in headless Chromium with WebGL in software. Reports the longest
 * main-thread task (PerformanceObserver 'longtask') from navigation until every curve is final, and while
 * the keys are replaced twice more; goal: none over 200 ms. The same tasks' CPU time (a Chrome trace's
 * thread time) is printed next to it: on a shared machine a task's wall time includes the time its
 * thread waited for a core. Prints JSON `{ "machine", "results" }`.
 *
 *   npm run bench:browser    (after explorer.browser.ts; this part about 1 minute, most of it the build)
 */
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer } from 'node:http';
import { cpus, loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { buildEmbed, EMBED_FILE } from '../../scripts/build-embed.ts';
import { METHODS } from '../../src/lib/methods.ts';
import { MAX_FRAMES, MAX_KEYS } from '../../src/widgets/url-state.ts';
import { launch } from '../browser/harness.ts';
import { eventsOn, isTask, pageMainThread, type TraceEvent } from './trace.ts';

/** 200 distinct keys on a slow spiral through S³ (deterministic; consecutive keys about 0.3 rad apart). */
function keys(n: number, phase = 0): number[][] {
  return Array.from({ length: n }, (_, i) => {
    const a = 0.3 * i + phase, b = 0.11 * i;
    const q = [Math.cos(a), Math.sin(a) * Math.cos(b), Math.sin(a) * Math.sin(b), 0.3 * Math.sin(0.05 * i)];
    const r = Math.hypot(...q);
    return q.map((c) => c / r);
  });
}

const INIT = `
  window.__name = (f) => f;
  window.__longtasks = [];
  new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__longtasks.push({ start: e.startTime, ms: e.duration }); })
    .observe({ type: 'longtask', buffered: true });
`;

type W = Window & { __longtasks: { start: number; ms: number }[] };
type El = HTMLElement & { keys: number[][]; ready: Promise<Record<string, { frames: number[][] }>> };

async function main(): Promise<void> {
  const load0 = loadavg()[0];
  const out = mkdtempSync(join(tmpdir(), 'quatlab-heavy-'));
  const built = await buildEmbed(out);
  const js = readFileSync(built.file);
  const attr = encodeURIComponent(keys(MAX_KEYS).map((q) => q.map((c) => c.toFixed(7)).join(',')).join(';'));
  const html =
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>heavy</title><link rel="icon" href="data:,">` +
    `<script src="${EMBED_FILE}"></script></head><body>` +
    `<quat-explorer id="ex" keys="${decodeURIComponent(attr)}" frames="${MAX_FRAMES}" methods="${METHODS.join(',')}" solver="fast"></quat-explorer></body></html>`;
  const server = createServer((req, res) => {
    const path = new URL(req.url ?? '/', 'http://x').pathname;
    if (path === `/${EMBED_FILE}`) res.writeHead(200, { 'content-type': 'text/javascript' }).end(js);
    else if (path === '/heavy.html') res.writeHead(200, { 'content-type': 'text/html' }).end(html);
    else res.writeHead(404).end();
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const port = (server.address() as { port: number }).port;
  const browser = await launch();
  const results: Record<string, number | string>[] = [];
  try {
    for (let run = 0; run < 3; run++) {
      const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
      await page.addInitScript(INIT);
      await browser.startTracing(page, { categories: ['toplevel', 'devtools.timeline', 'blink.user_timing'] });
      const t0 = Date.now();
      await page.goto(`http://127.0.0.1:${port}/heavy.html`);
      const r = await page.evaluate(async (next) => {
        const w = window as unknown as W;
        const el = document.getElementById('ex') as El;
        const first = await el.ready;
        const loadTasks = w.__longtasks.slice();
        performance.mark('quatlab-edits');
        const t = performance.now();
        const edits: number[] = [];
        for (const k of next) {
          const s = performance.now();
          el.keys = k;
          await el.ready;
          edits.push(performance.now() - s);
        }
        const editTasks = w.__longtasks.filter((e) => e.start >= t);
        const max = (a: { ms: number }[]) => a.reduce((m, e) => Math.max(m, e.ms), 0);
        return {
          methods: Object.keys(first).length,
          frames: first.spring?.frames.length ?? 0,
          loadLongest: max(loadTasks),
          loadCount: loadTasks.length,
          editLongest: max(editTasks),
          editCount: editTasks.length,
          editMs: edits,
        };
      }, [keys(MAX_KEYS, 0.2), keys(MAX_KEYS, 0.4)]);
      const wall = Date.now() - t0;
      // The same tasks in the thread's CPU time: on a shared machine a task's wall time also holds the
      // time the main thread waited for a core (the GPU process draws in software on the same cores).
      const events = (JSON.parse((await browser.stopTracing()).toString()) as { traceEvents: TraceEvent[] }).traceEvents;
      const main = eventsOn(events, pageMainThread(events, `127.0.0.1:${port}`));
      const mark = events.find((e) => e.name === 'quatlab-edits')?.ts ?? Infinity;
      const cpu = (from: number, to: number) =>
        main.filter((e) => isTask(e) && e.ts >= from && e.ts < to).reduce((m, e) => Math.max(m, (e.tdur ?? e.dur!) / 1000), 0);
      await page.close();
      results.push({
        name: 'widget.heaviest',
        run,
        keys: MAX_KEYS,
        frames: r.frames,
        methods: r.methods,
        wall_ms_to_final_and_two_edits: wall,
        load_longest_task_ms: Math.round(r.loadLongest),
        load_long_tasks: r.loadCount,
        load_longest_task_cpu_ms: Math.round(cpu(-Infinity, mark)),
        edit_longest_task_ms: Math.round(r.editLongest),
        edit_long_tasks: r.editCount,
        edit_longest_task_cpu_ms: Math.round(cpu(mark, Infinity)),
        edit_to_final_ms: r.editMs.map((x) => Math.round(x)).join(','),
        goal_no_task_over_200ms: Math.max(r.loadLongest, r.editLongest) <= 200 ? 'held' : 'missed',
      });
    }
  } finally {
    await browser.close();
    server.close();
    rmSync(out, { recursive: true, force: true });
  }
  const machine = { cpus: cpus().length, loadavg_start: Math.round(load0 * 100) / 100, loadavg_end: Math.round(loadavg()[0] * 100) / 100 };
  process.stdout.write(`${JSON.stringify({ machine, results }, null, 2)}\n`);
}

await main();
