/**
 * Browser performance of the explorer (issue 5), measured in headless Chromium with WebGL in software:
 * time to interactive, curve updates per second and main-thread long tasks while a key is dragged with
 * Spring at 550 frames and at 5000 (issue 16: ≥ 30 sphere pictures/s, Spring never more than one curve
 * behind the pointer: its requests counted as delivered or superseded), and playback frame rate with three
 * methods. Prints JSON: `{ "machine", "results": [...] }`.
 *
 *   npm run bench:browser            (about 20 s)
 *   npx tsx tests/bench/explorer.browser.ts --only drag5000   (the calibration and the 5000-frame drag only,
 *                                    for A/B runs of the 3-D views; `--runs N` repeats that drag N times)
 */
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from 'playwright-core';
import { build, preview } from 'vite';
import { launch, startSite } from '../browser/harness.ts';

interface Result {
  name: string;
  [k: string]: number | string;
}

/** Installed before any page script: long tasks and the first `change` of the explorer. */
const INIT = `
  // tsx compiles with keepNames, wrapping inner functions of evaluated callbacks in __name(...).
  window.__name = (f) => f;
  window.__longtasks = [];
  try {
    new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__longtasks.push({ start: e.startTime, ms: e.duration }); })
      .observe({ type: 'longtask', buffered: true });
  } catch {}
  document.addEventListener('change', (e) => {
    if (e.target && e.target.tagName === 'QUAT-EXPLORER' && window.__firstChange === undefined) window.__firstChange = performance.now();
  }, true);
`;

/** Spring requests of a drag: how many the store asked for, got, and saw superseded (latest wins). */
interface SolveCount {
  requested: number;
  delivered: number;
  superseded: number;
  /** Superseded requests since the last delivered one, and the most of them in a row: curves behind the pointer. */
  run: number;
  maxRun: number;
  /** ms from each delivered request to its curve. */
  latency: number[];
  /** Key changes (store `state` events) so far, and the most that came while one delivered curve was solved. */
  states: number;
  maxStatesDuring: number;
}

type W = Window & { __longtasks: { start: number; ms: number }[]; __firstChange?: number; __springUpdates?: number[]; __solves?: SolveCount };

/**
 * In the page: the explorer is upgraded and its 3-D views are up (a key has a place on screen). Before
 * its module has run, the element has no methods yet: that is "not yet", not an error.
 */
function viewsUp(): boolean {
  const el = document.querySelector('quat-explorer') as unknown as { screenPositionOfKey?(i: number): unknown } | null;
  return typeof el?.screenPositionOfKey === 'function' && el.screenPositionOfKey(0) != null;
}

async function measureLoad(page: Page, url: string): Promise<Result> {
  const t0 = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => (window as unknown as W).__firstChange !== undefined, undefined, { timeout: 90_000 });
  const wall = Date.now() - t0;
  const r = await page.evaluate(() => {
    const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming | undefined;
    return { firstChange: (window as unknown as W).__firstChange as number, domContentLoaded: nav?.domContentLoadedEventEnd ?? NaN };
  });
  return { name: 'explorer.interactive', ms: Math.round(r.firstChange), domcontentloaded_ms: Math.round(r.domContentLoaded), wall_ms: wall };
}

/**
 * CPU time (user + system, ms) of the browser and all its descendants (renderer, GPU process,
 * utility processes), from /proc: less dependent on the machine's other load than rates are; `all`
 * of them, and of the processes whose `--type=` is `renderer` (the page's main thread, compositor,
 * raster threads and worker) or `gpu-process` (WebGL in SwiftShader, the display compositor). NaN
 * where /proc is not available.
 */
function browserCpuByProcess(rootPid: number | undefined): { all: number; renderer: number; gpu: number } {
  const none = { all: NaN, renderer: NaN, gpu: NaN };
  if (rootPid === undefined) return none;
  try {
    const stats = new Map<number, { ppid: number; ticks: number; type: string }>();
    for (const d of readdirSync('/proc')) {
      if (!/^\d+$/.test(d)) continue;
      try {
        const t = readFileSync(`/proc/${d}/stat`, 'utf8');
        const f = t.slice(t.lastIndexOf(')') + 2).split(' ');
        const type = /--type=([\w-]+)/.exec(readFileSync(`/proc/${d}/cmdline`, 'utf8'))?.[1] ?? 'browser';
        // Fields after the name: state ppid ... utime (14th field overall) stime (15th).
        stats.set(Number(d), { ppid: Number(f[1]), ticks: Number(f[11]) + Number(f[12]), type });
      } catch {
        // the process ended meanwhile
      }
    }
    const ticks = { all: 0, renderer: 0, gpu: 0 };
    for (const [pid, st] of stats) {
      let p: number | undefined = pid;
      for (let depth = 0; p !== undefined && p > 1 && depth < 8; depth++) {
        if (p === rootPid) {
          ticks.all += st.ticks;
          if (st.type === 'renderer') ticks.renderer += st.ticks;
          if (st.type === 'gpu-process') ticks.gpu += st.ticks;
          break;
        }
        p = stats.get(p)?.ppid;
      }
    }
    // USER_HZ is 100 on Linux
    return { all: ticks.all * 10, renderer: ticks.renderer * 10, gpu: ticks.gpu * 10 };
  } catch {
    return none;
  }
}

let browserPid: number | undefined;

/** The Chromium that playwright started: a child process of this one. */
function chromiumChild(): number | undefined {
  try {
    for (const d of readdirSync('/proc')) {
      if (!/^\d+$/.test(d)) continue;
      try {
        const t = readFileSync(`/proc/${d}/stat`, 'utf8');
        const name = t.slice(t.indexOf('(') + 1, t.lastIndexOf(')'));
        const ppid = Number(t.slice(t.lastIndexOf(')') + 2).split(' ')[1]);
        if (ppid === process.pid && /chrom/i.test(name)) return Number(d);
      } catch {
        // the process ended meanwhile
      }
    }
  } catch {
    // no /proc
  }
  return undefined;
}

async function measureDrag(page: Page, seconds: number, frames = 550): Promise<Result> {
  await page.evaluate(() => {
    const el = document.querySelector('quat-explorer') as unknown as { parts: { object: { pausePlayback(): void } } };
    el.parts.object.pausePlayback();
  });
  await page.waitForTimeout(500);
  const start = await page.evaluate(() => {
    const el = document.querySelector('quat-explorer') as unknown as {
      store: { curves: Map<string, { curve: { frames: unknown } }>; state: { keys: unknown }; on(t: string, f: () => void): () => void };
      screenPositionOfKey(i: number): { x: number; y: number };
      parts: { sphere: { curveDraws: number; framesShown: number } };
    };
    const w = window as unknown as W;
    w.__springUpdates = [];
    // Count the store's Spring requests and what became of each: delivered, or superseded by a newer one.
    const engine = (el.store as unknown as { engine: { solve(...a: unknown[]): Promise<unknown>; __counted?: true } }).engine;
    const counts: SolveCount = { requested: 0, delivered: 0, superseded: 0, run: 0, maxRun: 0, latency: [], states: 0, maxStatesDuring: 0 };
    w.__solves = counts;
    el.store.on('state', () => (window as unknown as W).__solves!.states++);
    if (!engine.__counted) {
      engine.__counted = true;
      const solve = engine.solve;
      engine.solve = function (this: unknown, ...a: unknown[]) {
        const c = (window as unknown as W).__solves!;
        const t = performance.now();
        const states = c.states;
        c.requested++;
        return solve.apply(this, a).then((r) => {
          if (r === null) {
            c.superseded++;
            c.run++;
            c.maxRun = Math.max(c.maxRun, c.run);
          } else {
            c.delivered++;
            c.run = 0;
            c.latency.push(performance.now() - t);
            c.maxStatesDuring = Math.max(c.maxStatesDuring, c.states - states);
          }
          return r;
        });
      };
    }
    // A new curve is new frames: the store also re-emits the previous curve, marked pending, when a
    // solve starts, and that is not an update.
    let last = el.store.curves.get('spring')?.curve.frames;
    el.store.on('curves', () => {
      const c = el.store.curves.get('spring')?.curve.frames;
      if (c !== last) {
        last = c;
        w.__springUpdates?.push(performance.now());
      }
    });
    w.__longtasks.length = 0;
    return { p: el.screenPositionOfKey(2), t: performance.now(), draws: el.parts.sphere.curveDraws, shown: el.parts.sphere.framesShown };
  });
  const { x, y } = start.p;
  const cpu0 = browserCpuByProcess(browserPid);
  await page.mouse.move(x, y);
  await page.mouse.down();
  const t0 = Date.now();
  let moves = 0;
  while (Date.now() - t0 < seconds * 1000) {
    const a = (moves / 40) * Math.PI * 2;
    await page.mouse.move(x + 40 * Math.sin(a), y + 25 * (1 - Math.cos(a)));
    moves++;
  }
  await page.mouse.up();
  const dragMs = Date.now() - t0;
  const cpu1 = browserCpuByProcess(browserPid);
  const cpu = cpu1.all - cpu0.all;
  // The last pictures of the drag reach the page a frame or two after the last pointer step.
  await page.waitForTimeout(150);
  // Until the last request is answered (how far behind the pointer Spring ends).
  const upAt = await page.evaluate(() => performance.now());
  await page.waitForFunction(() => {
    const c = (window as unknown as W).__solves!;
    return c.requested === c.delivered + c.superseded;
  }, undefined, { timeout: 30_000 });
  const solves = await page.evaluate((up) => ({ ...(window as unknown as W).__solves!, settledAfterUpMs: performance.now() - up }), upAt);
  const r = await page.evaluate(([t, draws0, shown0]) => {
    const w = window as unknown as W;
    const ups = (w.__springUpdates ?? []).filter((u) => u >= t);
    const lt = w.__longtasks.filter((e) => e.start >= t);
    const sphere = (document.querySelector('quat-explorer') as unknown as { parts: { sphere: { curveDraws: number; framesShown: number } } }).parts.sphere;
    return { updates: ups.length, draws: sphere.curveDraws - draws0, shown: sphere.framesShown - shown0, longtasks: lt.length, maxLongtask: lt.reduce((m, e) => Math.max(m, e.ms), 0) };
  }, [start.t, start.draws, start.shown] as const);
  // Rates over the drag itself (the pointer steps), not the wait after it.
  const dragS = Math.max(0.001, dragMs / 1000);
  const rate = (n: number) => Math.round((n / dragS) * 10) / 10;
  const lat = [...solves.latency].sort((a, b) => a - b);
  return {
    name: `explorer.drag.spring.${frames}`,
    ms: dragMs,
    // New Spring curves from the worker.
    spring_updates_per_s: rate(r.updates),
    // New curves handed to the sphere view (one WebGL frame each).
    sphere_curve_draws_per_s: rate(r.draws),
    // Pictures of the sphere that reached the page: what the reader sees change.
    sphere_pictures_per_s: rate(r.shown),
    pointer_moves_per_s: rate(moves),
    // Chromium's CPU time (all its processes) per pointer step of the drag.
    browser_cpu_ms_per_step: Math.round(cpu / Math.max(1, moves)),
    // Of which the page's renderer process (main thread, compositor, raster, worker) and the GPU process
    // (WebGL in SwiftShader, the display compositor).
    renderer_cpu_ms_per_step: Math.round((cpu1.renderer - cpu0.renderer) / Math.max(1, moves)),
    gpu_process_cpu_ms_per_step: Math.round((cpu1.gpu - cpu0.gpu) / Math.max(1, moves)),
    longtasks: r.longtasks,
    max_longtask_ms: Math.round(r.maxLongtask),
    // Spring requests (one per new key state), answered ones, and ones superseded before their answer
    // (latest wins); the most superseded in a row is how many curves the worker fell behind the pointer.
    spring_requested: solves.requested,
    spring_delivered: solves.delivered,
    spring_superseded: solves.superseded,
    spring_max_behind: solves.maxRun,
    // Key changes of the drag that came while one delivered curve was being solved (they wait for it).
    key_changes_during_one_solve_max: solves.maxStatesDuring,
    spring_latency_median_ms: Math.round(lat[Math.floor(lat.length / 2)] ?? NaN),
    spring_latency_max_ms: Math.round(lat[lat.length - 1] ?? NaN),
    spring_settled_after_release_ms: Math.round(solves.settledAfterUpMs),
  };
}

async function measurePlayback(page: Page, seconds: number): Promise<Result> {
  const r = await page.evaluate(async (s) => {
    const el = document.querySelector('quat-explorer') as unknown as { parts: { object: { playPlayback(): void; pausePlayback(): void; framesDrawn: number } }; store: { curves: Map<string, unknown> } };
    const obj = el.parts.object;
    const w = window as unknown as W;
    w.__longtasks.length = 0;
    obj.pausePlayback();
    obj.framesDrawn = 0;
    let raf = 0;
    const t0 = performance.now();
    const count = () => {
      raf++;
      if (performance.now() - t0 < s * 1000) requestAnimationFrame(count);
    };
    requestAnimationFrame(count);
    obj.playPlayback();
    await new Promise((res) => setTimeout(res, s * 1000));
    obj.pausePlayback();
    const span = (performance.now() - t0) / 1000;
    return { fps: obj.framesDrawn / span, raf: raf / span, methods: el.store.curves.size, longtasks: w.__longtasks.length, max: w.__longtasks.reduce((m, e) => Math.max(m, e.ms), 0) };
  }, seconds);
  return { name: 'explorer.playback', ms: seconds * 1000, fps: Math.round(r.fps * 10) / 10, raf_per_s: Math.round(r.raf * 10) / 10, methods: r.methods, longtasks: r.longtasks, max_longtask_ms: Math.round(r.max) };
}

/**
 * The same drag without the WebGL views (both suspended): keys set from a requestAnimationFrame loop
 * through the store, as a drag does, so the figure isolates quatlab's pipeline (closed-form curves,
 * Spring in the worker, charts) from SwiftShader's software rendering.
 */
async function measurePipeline(page: Page, seconds: number): Promise<Result> {
  const r = await page.evaluate(async (s) => {
    type Store = { curves: Map<string, { curve: { frames: unknown } }>; state: { keys: number[][] }; setKey(i: number, q: number[]): void; on(t: string, f: () => void): () => void };
    const el = document.querySelector('quat-explorer') as unknown as { store: Store; parts: { sphere: { pause(): void; start(): void }; object: { pause(): void; start(): void; pausePlayback(): void } } };
    el.parts.object.pausePlayback();
    el.parts.sphere.pause();
    el.parts.object.pause();
    await new Promise((res) => setTimeout(res, 300));
    const w = window as unknown as W;
    const store = el.store;
    const k0 = store.state.keys[2];
    let updates = 0;
    let last = store.curves.get('spring')?.curve.frames;
    const off = store.on('curves', () => {
      const c = store.curves.get('spring')?.curve.frames;
      if (c !== last) {
        last = c;
        updates++;
      }
    });
    w.__longtasks.length = 0;
    const t0 = performance.now();
    let sets = 0;
    await new Promise<void>((res) => {
      const step = () => {
        const a = ((performance.now() - t0) / 1000) * Math.PI;
        // Turn key 2 about the w axis of the z = 0 hyperplane by up to 0.15 rad and back.
        const c = Math.cos(0.15 * Math.sin(a));
        const sn = Math.sin(0.15 * Math.sin(a));
        store.setKey(2, [k0[0], c * k0[1] - sn * k0[2], sn * k0[1] + c * k0[2], k0[3]]);
        sets++;
        if (performance.now() - t0 < s * 1000) requestAnimationFrame(step);
        else res();
      };
      requestAnimationFrame(step);
    });
    const span = (performance.now() - t0) / 1000;
    off();
    const lt = w.__longtasks.filter((e) => e.start >= t0);
    el.parts.sphere.start();
    el.parts.object.start();
    return { updates: updates / span, sets: sets / span, longtasks: lt.length, max: lt.reduce((m, e) => Math.max(m, e.ms), 0), span };
  }, seconds);
  return {
    name: 'explorer.drag.spring.550.pipeline',
    ms: Math.round(r.span * 1000),
    spring_updates_per_s: Math.round(r.updates * 10) / 10,
    key_sets_per_s: Math.round(r.sets * 10) / 10,
    longtasks: r.longtasks,
    max_longtask_ms: Math.round(r.max),
  };
}

/**
 * How fast this browser is right now, without quatlab: pointer moves a second that playwright gets
 * through on an empty page with the button down (each waits for a frame: about 60 on an idle
 * machine), and the time of a fixed JavaScript loop. On a shared machine these say how much of it the
 * other figures had.
 */
async function measureCalibration(browser: Awaited<ReturnType<typeof launch>>): Promise<Result> {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.setContent('<div style="height:100vh"></div>');
  await page.mouse.move(100, 100);
  await page.mouse.down();
  const t0 = Date.now();
  let n = 0;
  while (Date.now() - t0 < 2000) await page.mouse.move(100 + (n++ % 60), 100);
  await page.mouse.up();
  const moves = n / ((Date.now() - t0) / 1000);
  const js = await page.evaluate(() => {
    const t = performance.now();
    let s = 0;
    for (let i = 0; i < 2e7; i++) s += Math.sin(i * 1e-3);
    return { ms: performance.now() - t, s };
  });
  await page.close();
  return { name: 'calibration', ms: 2000, blank_page_moves_per_s: Math.round(moves * 10) / 10, js_loop_2e7_sin_ms: Math.round(js.ms) };
}

/**
 * The production build (what a school's web server would serve), built into a temporary folder and
 * served by `vite preview` on localhost: the time to interactive is measured there, as the issue asks.
 */
async function startBuiltSite(): Promise<{ url: string; close(): Promise<void> }> {
  const root = fileURLToPath(new URL('../..', import.meta.url));
  const outDir = mkdtempSync(join(tmpdir(), 'quatlab-bench-'));
  await build({ root, configFile: resolve(root, 'vite.config.ts'), logLevel: 'error', build: { outDir, emptyOutDir: true } });
  const server = await preview({ root, configFile: resolve(root, 'vite.config.ts'), logLevel: 'error', build: { outDir }, preview: { port: 0, host: '127.0.0.1', strictPort: false } });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite preview has no URL');
  return {
    url,
    async close() {
      await server.close();
      rmSync(outDir, { recursive: true, force: true });
    },
  };
}

/** Time to interactive of the built site: the median of `runs` fresh pages (the first warms the disk cache). */
async function measureBuiltLoad(browser: Awaited<ReturnType<typeof launch>>, url: string, runs: number): Promise<Result> {
  const times: number[] = [];
  const dcl: number[] = [];
  for (let i = 0; i <= runs; i++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    await page.addInitScript(INIT);
    const r = await measureLoad(page, `${url}#preset=table51&methods=slerp,squad,spring`);
    await context.close();
    if (i === 0) continue;
    times.push(r.ms as number);
    dcl.push(r.domcontentloaded_ms as number);
  }
  const median = (a: number[]) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
  return { name: 'explorer.interactive.build', ms: median(times), runs, min_ms: Math.min(...times), max_ms: Math.max(...times), domcontentloaded_ms: median(dcl) };
}

/** Issue 16: the key drag at 5000 frames (ten times the report's), Spring on, on a fresh page. */
async function dragAt5000(browser: Awaited<ReturnType<typeof launch>>, siteUrl: string, blank: number): Promise<Result> {
  const big = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  try {
    await big.addInitScript(INIT);
    await big.goto(`${siteUrl}#preset=table51&methods=slerp,squad,spring&frames=5000`);
    await big.waitForFunction(viewsUp, undefined, { timeout: 90_000 });
    await big.evaluate(() => (document.querySelector('quat-explorer') as unknown as { ready: Promise<unknown> }).ready);
    await big.waitForTimeout(1000);
    const drag5000 = await measureDrag(big, 4, 5000);
    drag5000.pictures_per_blank_page_move = Math.round(((drag5000.sphere_pictures_per_s as number) / blank) * 100) / 100;
    drag5000.goal_30_pictures_per_s = (drag5000.sphere_pictures_per_s as number) >= 30 ? 'held' : 'missed';
    drag5000.goal_at_most_one_curve_behind = (drag5000.spring_max_behind as number) <= 1 ? 'held' : 'missed';
    return drag5000;
  } finally {
    await big.close();
  }
}

const argv = process.argv.slice(2);
const onlyAt = argv.indexOf('--only');
const only = onlyAt >= 0 ? argv[onlyAt + 1] : undefined;
if (only !== undefined && only !== 'drag5000') throw new Error(`--only: the one choice is drag5000, not ${only}`);
const runsAt = argv.indexOf('--runs');
const runs = runsAt >= 0 ? Math.max(1, Math.floor(Number(argv[runsAt + 1])) || 1) : 1;

async function main(): Promise<void> {
  const [site, browser] = await Promise.all([startSite(), launch()]);
  const results: Result[] = [];
  browserPid = chromiumChild();
  const load0 = loadavg()[0];
  try {
    results.push(await measureCalibration(browser));
    if (only === 'drag5000') {
      for (let r = 0; r < runs; r++) results.push(await dragAt5000(browser, site.url, results[0].blank_page_moves_per_s as number));
    } else {
      const built = await startBuiltSite();
      try {
        results.push(await measureBuiltLoad(browser, built.url, 5));
      } finally {
        await built.close();
      }
      // Warm the dev server's transform cache, so "interactive" measures the page, not vite's first compile.
      const warm = await browser.newPage();
      await warm.goto(`${site.url}#preset=table51&methods=slerp,squad,spring`);
      // Until the lazily loaded 3-D views are up (their modules are transformed on first request).
      await warm.waitForFunction(viewsUp, undefined, { timeout: 90_000 });
      await warm.close();

      const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
      await page.addInitScript(INIT);
      // The dev server (unbundled modules, transformed on request), for reference.
      results.push({ ...(await measureLoad(page, `${site.url}#preset=table51&methods=slerp,squad,spring`)), name: 'explorer.interactive.devserver' });
      await page.waitForFunction(viewsUp, undefined, { timeout: 90_000 });
      await page.waitForTimeout(1000);
      results.push(await measurePipeline(page, 4));
      await page.waitForTimeout(500);
      const drag = await measureDrag(page, 4);
      // The same figure against this run's baseline: the pointer moves a second of an empty page.
      const blank = results.find((r) => r.name === 'calibration')?.blank_page_moves_per_s as number;
      drag.pictures_per_blank_page_move = Math.round(((drag.sphere_pictures_per_s as number) / blank) * 100) / 100;
      results.push(drag);
      await page.waitForTimeout(500);
      results.push(await measurePlayback(page, 3));
      await page.close();

      // Issue 16: the same drag at 5000 frames (ten times the report's), Spring on.
      results.push(await dragAt5000(browser, site.url, blank));
    }
  } finally {
    await browser.close();
    await site.close();
  }
  // The machine is shared: the load average says how much of it the browser had.
  const machine = { cpus: (await import('node:os')).cpus().length, loadavg_start: Math.round(load0 * 100) / 100, loadavg_end: Math.round(loadavg()[0] * 100) / 100 };
  process.stdout.write(`${JSON.stringify({ machine, results }, null, 2)}\n`);
}

await main();
