/**
 * Where a drag's time goes (a diagnostic for issue 16's 5,000-frame drag): loads the built explorer (`dist/`)
 * at 1280 × 900 with Spring at 5,000 frames, drags key 3 for 4 s under a Chrome trace, and prints
 *  - the pointer moves made, and each busy thread's task time (wall and CPU) across Chromium's processes;
 *  - the page's main thread: its top-level tasks' wall and CPU time, and the events directly inside its
 *    tasks by name (`DEPTH=2` or more: also the events inside animation frames, indented).
 *
 *   npm run build && npx tsx tests/bench/trace-drag.mts [--dist DIR]
 *   (HIDE=object,velocity: hide those parts of the explorer (its `parts`) before the drag;
 *    WINDOW=250: also list the main thread's tasks in 250 ms from the drag's middle, and the other threads')
 */
import { resolve } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS } from '../browser/harness.ts';
import { serveStatic } from './serve.ts';
import { eventsOn, isTask, pageMainThread, type TraceEvent } from './trace.ts';

const args = process.argv.slice(2);
const distAt = args.indexOf('--dist');
const site = await serveStatic(resolve(distAt >= 0 ? args[distAt + 1]! : 'dist'));
const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS] });
const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
await page.goto(`${site.url}index.html#preset=table51&methods=slerp,squad,spring&frames=5000`);
await page.waitForTimeout(5000);
const hide = process.env.HIDE;
if (hide) {
  await page.evaluate((h) => {
    const parts = (document.querySelector('quat-explorer') as unknown as { parts: Record<string, HTMLElement> }).parts;
    for (const k of h.split(',')) parts[k]!.style.visibility = 'hidden';
  }, hide);
  await page.waitForTimeout(500);
}
const at = await page.evaluate(() => (document.querySelector('quat-explorer') as unknown as { screenPositionOfKey(i: number): { x: number; y: number } }).screenPositionOfKey(2));
await browser.startTracing(page, { categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'v8.execute', 'blink', 'gpu', 'toplevel', 'cc', 'viz'] });
await page.mouse.move(at.x, at.y);
await page.mouse.down();
const start = Date.now();
let moves = 0;
while (Date.now() - start < 4000) {
  const a = (moves / 40) * Math.PI * 2;
  await page.mouse.move(at.x + 40 * Math.sin(a), at.y + 25 * (1 - Math.cos(a)));
  moves++;
}
await page.mouse.up();
const events: TraceEvent[] = JSON.parse((await browser.stopTracing()).toString()).traceEvents;
await browser.close();
await site.close();

const threadName = new Map<string, string>();
const processName = new Map<number, string>();
for (const e of events) {
  const name = (e.args as { name?: string } | undefined)?.name ?? '?';
  if (e.name === 'thread_name') threadName.set(`${e.pid}:${e.tid}`, name);
  if (e.name === 'process_name') processName.set(e.pid, name);
}
const ms = (us: number | undefined) => (us ?? 0) / 1000;
const fmt = (x: number) => x.toFixed(0).padStart(6);

console.log(`pointer moves: ${moves} in 4 s`);
// Per thread: its outermost tasks only (a task can run inside another's nested loop).
const perThread = new Map<string, { wall: number; cpu: number; end: number }>();
for (const e of [...events].filter((x) => isTask(x) && x.ph === 'X' && x.dur).sort((a, b) => a.ts - b.ts)) {
  const k = `${e.pid}:${e.tid}`;
  const t = perThread.get(k) ?? { wall: 0, cpu: 0, end: 0 };
  if (e.ts >= t.end) {
    t.wall += ms(e.dur);
    t.cpu += ms(e.tdur);
    t.end = e.ts + e.dur!;
  }
  perThread.set(k, t);
}
for (const [k, t] of [...perThread].sort((a, b) => b[1].cpu - a[1].cpu).slice(0, 8)) {
  console.log(`${(processName.get(Number(k.split(':')[0])) ?? '?').padEnd(12)} ${(threadName.get(k) ?? '?').padEnd(26)} tasks: wall ${fmt(t.wall)} ms, CPU ${fmt(t.cpu)} ms`);
}

const main = pageMainThread(events, new URL(site.url).origin);
const onMain = eventsOn(events, main).sort((a, b) => a.ts - b.ts || b.dur! - a.dur!);
const byName = new Map<string, { wall: number; cpu: number; n: number }>();
const depth = Number(process.env.DEPTH ?? 1);
const stack: TraceEvent[] = [];
for (const e of onMain) {
  while (stack.length && stack[stack.length - 1]!.ts + stack[stack.length - 1]!.dur! <= e.ts) stack.pop();
  if (!isTask(e)) {
    // Levels count the enclosing events that are not tasks (a task can hold another: RunTask in
    // ThreadControllerImpl::RunTask).
    const outer = stack.filter((x) => !isTask(x));
    const frame = outer.findIndex((x) => x.name === 'ProxyMain::BeginMainFrame');
    const level = outer.length;
    if (level === 0 || (frame >= 0 && level - frame < depth)) {
      const key = level === 0 ? e.name : `${'  '.repeat(level - frame)}${e.name}`;
      const v = byName.get(key) ?? { wall: 0, cpu: 0, n: 0 };
      v.wall += ms(e.dur);
      v.cpu += ms(e.tdur);
      v.n++;
      byName.set(key, v);
    }
  }
  stack.push(e);
}
console.log(`main thread (${main}), events inside its tasks, by wall time:`);
for (const [k, v] of [...byName].sort((a, b) => b[1].wall - a[1].wall).slice(0, 30)) {
  console.log(`  ${k.padEnd(52)} ×${String(v.n).padStart(5)}  wall ${fmt(v.wall)} ms, CPU ${fmt(v.cpu)} ms`);
}

const window = Number(process.env.WINDOW ?? 0);
if (window > 0) {
  const tasks = onMain.filter((e) => isTask(e));
  const t0 = tasks[Math.floor(tasks.length / 2)]!.ts;
  const within = (e: TraceEvent) => e.ts >= t0 && e.ts < t0 + window * 1000;
  console.log(`main-thread tasks over 1 ms in ${window} ms from the drag's middle (start, wall, CPU, longest events inside):`);
  let end = 0;
  for (const t of tasks.filter(within)) {
    if (t.ts < end || t.dur! < 1000) continue;
    end = t.ts + t.dur!;
    const inside = onMain
      .filter((e) => !isTask(e) && e.ts >= t.ts && e.ts + e.dur! <= end && e.dur! > 300)
      .slice(0, 5)
      .map((e) => `${e.name} ${ms(e.dur).toFixed(1)}`)
      .join(', ');
    console.log(`  ${ms(t.ts - t0).toFixed(1).padStart(7)} ${ms(t.dur).toFixed(1).padStart(6)} ${ms(t.tdur).toFixed(1).padStart(6)}  ${inside}`);
  }
  for (const name of ['VizCompositorThread', 'CrGpuMain', 'DedicatedWorker thread', 'Compositor']) {
    const k = [...threadName].find(([, n]) => n === name)?.[0];
    const list = events.filter((e) => `${e.pid}:${e.tid}` === k && isTask(e) && e.ph === 'X' && within(e) && e.dur! > 1000);
    console.log(`  ${name}: ${list.map((e) => `${ms(e.ts - t0).toFixed(0)}+${ms(e.dur).toFixed(0)}`).join(' ')}`);
  }
}
