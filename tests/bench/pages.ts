/**
 * Page weight and Lighthouse (issue 12): builds the site (`npm run build`), serves `dist/` with gzip
 * (tests/bench/serve.ts) and runs Lighthouse 12 on Debian's Chromium, mobile (Lighthouse's default:
 * a mid-range phone, simulated slow 4G and a 4× slower CPU), desktop, and mobile with the CPU slowdown
 * calibrated to this machine (`mobile-calibrated`, below), for the explorer, chapter 6,
 * chapter 7 and a page with one flat diagram (chapter 2's conventions). Per page and form factor it
 * writes the three scores, LCP, TBT, CLS, the DOM size, the longest main-thread task and the bytes
 * transferred (all, and JavaScript, gzipped as served; `js_before_three_bytes` leaves out the three.js
 * chunk) to tests/bench/out/pages.json and prints the same JSON.
 *
 *   npm run bench:pages                      (about 10 minutes on a 2-core machine, half of it the long-task pass)
 *   npm run bench:pages -- --no-build        (measure the dist/ already built)
 *   npm run bench:pages -- --runs 3          (medians of three Lighthouse runs per page)
 *   npm run bench:pages -- --only chapter6   (one page; --form mobile: one form factor, or desktop, mobile-calibrated)
 *   npm run bench:pages -- --no-build --dist /tmp/old-dist   (another build, e.g. of an older commit)
 *   npm run bench:pages -- --tasks-only      (only the long-task pass below, on every page)
 *   npm run bench:pages -- --no-tasks        (only Lighthouse)
 *
 * The long-task pass (issue 12: no main-thread task over 200 ms at load or when a figure scrolls into
 * view) opens every HTML page of the build (the explorer, every chapter, the embed page) at 390 × 844
 * CSS px in the same Chromium (SwiftShader, no CPU throttling unless `--cpu N`), lets it load for 3 s,
 * then scrolls it down one screen at a time, 900 ms a step, so that every figure mounts, and collects
 * the page's long tasks (PerformanceObserver `longtask`, every task over 50 ms). Per page it writes the
 * longest task, the count over 50 ms and each task over 200 ms with the scroll position it came at, to
 * `long_tasks` in the same JSON; `tasks_over_200ms` sums them over the pages.
 *
 * `loadavg_1min` is the machine's load average at the start, after Lighthouse and at the end.
 *
 * Lighthouse's 4× CPU slowdown assumes a host of benchmarkIndex about 1,500 (a high-end desktop); on a
 * slower host Lighthouse warns that the score suffers and its throttling documentation asks for a
 * calibrated multiplier. `mobile-calibrated` takes it from the host's measured benchmarkIndex by the
 * table of Lighthouse's calculator (`calibratedCpuMultiplier`); each result lists `benchmark_index`,
 * `cpu_multiplier` and Lighthouse's `warnings`. Both mobile forms are written: compare pages within a form.
 *
 * Lighthouse's simulated throttling scales the tasks it observes, so a machine busy with other work
 * reports more blocking time than an idle one: compare figures from one run, and read `max_task_ms`
 * with that in mind.
 */
import { spawnSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as chromeLauncher from 'chrome-launcher';
import lighthouse, { desktopConfig, type Result as LhResult } from 'lighthouse';
import { chromium } from 'playwright-core';
import { readdirSync } from 'node:fs';
import { CHROMIUM, CHROMIUM_ARGS } from '../browser/harness.ts';
import { median } from './harness.ts';
import { serveStatic } from './serve.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const OUT = join(ROOT, 'tests/bench/out/pages.json');

/** The pages measured: name → path under dist/. */
export const PAGES: Readonly<Record<string, string>> = {
  explorer: 'index.html',
  chapter6: 'chapters/interpolation.html',
  chapter7: 'chapters/squad-and-spring.html',
  flat: 'chapters/conventions.html',
};

const CATEGORIES = ['performance', 'accessibility', 'best-practices'] as const;

/** The build's three.js chunk (vite.config.ts names it `three`). */
const isThreeChunk = (url: string) => /\/assets\/three-[\w-]+\.js$/.test(new URL(url).pathname);

export interface PageFigures {
  page: string;
  form: Form;
  performance: number;
  accessibility: number;
  best_practices: number;
  lcp_ms: number;
  tbt_ms: number;
  cls: number;
  dom_elements: number;
  max_task_ms: number;
  transfer_bytes: number;
  js_bytes: number;
  js_before_three_bytes: number;
  js_requests: number;
  /** Audits of the accessibility and best-practices categories that did not pass (id: title). */
  failing: string[];
  /** Lighthouse's estimate of the host CPU's power (`environment.benchmarkIndex`; its mid-tier-mobile target under 4× is about 1,533 / 4). */
  benchmark_index: number;
  /** The CPU slowdown Lighthouse simulated. */
  cpu_multiplier: number;
  /** Lighthouse's run warnings (e.g. that the host CPU is slower than it expects). */
  warnings: string[];
}

/**
 * The forms measured: Lighthouse's mobile default (4× CPU slowdown), desktop, and mobile with the CPU
 * slowdown calibrated to this machine as Lighthouse's throttling documentation asks for a host whose
 * benchmarkIndex is out of the expected range (docs/throttling.md, "Calibrating the CPU slowdown").
 */
type Form = 'mobile' | 'desktop' | 'mobile-calibrated';
const FORMS: readonly Form[] = ['mobile', 'desktop', 'mobile-calibrated'];

/**
 * The CPU slowdown that makes a host of Lighthouse benchmarkIndex `bi` emulate Lighthouse's mid-tier
 * mobile target, by the breakpoints of the calibration table Lighthouse's throttling documentation
 * links (its CPU-throttling calculator): 4× at 1,533 (a typical high-end desktop), 3× at 1,300, 2× at
 * 800, 1× at 150, linear between them; a host slower than the target itself is not slowed down (1×).
 */
export function calibratedCpuMultiplier(bi: number): number {
  if (!Number.isFinite(bi) || bi <= 150) return 1;
  if (bi < 800) return 1 + (bi - 150) / 650;
  if (bi < 1300) return 2 + (bi - 800) / 500;
  return 3 + (bi - 1300) / 233;
}

interface NetworkItem {
  url: string;
  transferSize?: number;
  resourceType?: string;
  mimeType?: string;
}

function figures(page: string, form: Form, lhr: LhResult): PageFigures {
  const audit = (id: string) => lhr.audits[id];
  const num = (id: string) => {
    const v = audit(id)?.numericValue;
    if (typeof v !== 'number' || !Number.isFinite(v)) throw new Error(`${page} (${form}): Lighthouse gave no value for ${id}`);
    return v;
  };
  const score = (id: (typeof CATEGORIES)[number]) => {
    const s = lhr.categories[id]?.score;
    if (typeof s !== 'number') throw new Error(`${page} (${form}): Lighthouse gave no ${id} score`);
    return Math.round(s * 100);
  };
  const items = ((audit('network-requests')?.details as { items?: NetworkItem[] } | undefined)?.items ?? []).filter((r) => /^https?:/.test(r.url));
  const isJs = (r: NetworkItem) => r.resourceType === 'Script' || /javascript/.test(r.mimeType ?? '') || /\.m?js$/.test(new URL(r.url).pathname);
  const js = items.filter(isJs);
  const bytes = (rs: NetworkItem[]) => rs.reduce((s, r) => s + (r.transferSize ?? 0), 0);
  const tasks = (audit('long-tasks')?.details as { items?: { duration: number }[] } | undefined)?.items ?? [];
  const failing: string[] = [];
  for (const cat of ['accessibility', 'best-practices'] as const) {
    for (const ref of lhr.categories[cat]?.auditRefs ?? []) {
      const a = audit(ref.id);
      if (ref.weight > 0 && a && a.score !== null && a.score < 1) failing.push(`${ref.id}: ${a.title}`);
    }
  }
  return {
    page,
    form,
    performance: score('performance'),
    accessibility: score('accessibility'),
    best_practices: score('best-practices'),
    lcp_ms: Math.round(num('largest-contentful-paint')),
    tbt_ms: Math.round(num('total-blocking-time')),
    cls: Math.round(num('cumulative-layout-shift') * 1000) / 1000,
    dom_elements: Math.round(num('dom-size')),
    max_task_ms: Math.round(tasks.reduce((m, t) => Math.max(m, t.duration), 0)),
    transfer_bytes: bytes(items),
    js_bytes: bytes(js),
    js_before_three_bytes: bytes(js.filter((r) => !isThreeChunk(r.url))),
    js_requests: js.length,
    failing,
    benchmark_index: Math.round(lhr.environment.benchmarkIndex),
    cpu_multiplier: Math.round(lhr.configSettings.throttling.cpuSlowdownMultiplier * 100) / 100,
    warnings: lhr.runWarnings.map(String),
  };
}

/** The long tasks of one page at 390 px wide (see the header). */
export interface PageTasks {
  /** The page's path under dist/. */
  path: string;
  /** The longest main-thread task, ms. */
  max_task_ms: number;
  /** How many tasks took over 50 ms. */
  over_50ms: number;
  /** Every task over 200 ms: its length, when it started (ms after navigation) and the scroll position then. */
  over_200ms: { ms: number; at_ms: number; scroll_y: number }[];
  /** The page's height, CSS px (how far the pass scrolled). */
  height: number;
}

/** Every HTML page of the built site, as paths under `dir` (top level and chapters/). */
export function sitePages(dir: string): string[] {
  const html = (sub: string) => readdirSync(join(dir, sub)).filter((f) => f.endsWith('.html')).sort().map((f) => (sub ? `${sub}/${f}` : f));
  return [...html(''), ...html('chapters')];
}

/** The long-task pass over `paths` (see the header), in a browser of its own. */
async function longTasks(siteUrl: string, paths: readonly string[], cpu: number): Promise<PageTasks[]> {
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS] });
  const out: PageTasks[] = [];
  try {
    for (const path of paths) {
      process.stderr.write(`long tasks at 390 px: ${path} ...\n`);
      const ctx = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, isMobile: true, hasTouch: true });
      const page = await ctx.newPage();
      await page.addInitScript(() => {
        const w = window as unknown as { __longTasks: [number, number, number][] };
        w.__longTasks = [];
        new PerformanceObserver((list) => {
          for (const e of list.getEntries()) w.__longTasks.push([e.duration, e.startTime, scrollY]);
        }).observe({ type: 'longtask', buffered: true });
      });
      if (cpu > 1) await (await ctx.newCDPSession(page)).send('Emulation.setCPUThrottlingRate', { rate: cpu });
      await page.goto(siteUrl + path, { waitUntil: 'load', timeout: 90_000 });
      await page.waitForTimeout(3000);
      // Read again at every step: runs of prose far from view have estimated heights until first shown.
      const pageHeight = () => page.evaluate(() => document.documentElement.scrollHeight);
      for (let y = 0; y < (await pageHeight()) - 844; ) {
        y = Math.min((await pageHeight()) - 844, y + 844);
        await page.evaluate((top) => scrollTo(0, top), y);
        await page.waitForTimeout(900);
      }
      await page.waitForTimeout(1500);
      const height = await pageHeight();
      const tasks = await page.evaluate(() => (window as unknown as { __longTasks: [number, number, number][] }).__longTasks);
      out.push({
        path,
        max_task_ms: Math.round(tasks.reduce((m, [d]) => Math.max(m, d), 0)),
        over_50ms: tasks.length,
        over_200ms: tasks.filter(([d]) => d > 200).map(([d, t, y]) => ({ ms: Math.round(d), at_ms: Math.round(t), scroll_y: Math.round(y) })),
        height,
      });
      await ctx.close();
    }
  } finally {
    await browser.close();
  }
  return out;
}

/** Medians of the numeric figures of several runs of one page (the failing audits of the first). */
function medianFigures(runs: PageFigures[]): PageFigures {
  const out = { ...runs[0] } as unknown as Record<string, unknown>;
  for (const [k, v] of Object.entries(runs[0])) if (typeof v === 'number') out[k] = median(runs.map((r) => r[k as keyof PageFigures] as number));
  return out as unknown as PageFigures;
}

/**
 * One Lighthouse run. A machine crowded by other work can make Chromium miss Lighthouse's fixed 30 s
 * protocol timeout; such a run is tried again, up to three times in all.
 */
async function audit(port: number, url: string, form: Form, cpuMultiplier?: number): Promise<LhResult> {
  for (let attempt = 1; ; attempt++) {
    // Lighthouse deep-merges a partial `throttling` of the flags into the mobile preset (as its CLI's --throttling.cpuSlowdownMultiplier).
    const throttling = cpuMultiplier === undefined ? {} : { throttling: { cpuSlowdownMultiplier: cpuMultiplier } as NonNullable<Parameters<typeof lighthouse>[1]>['throttling'] };
    const res = await lighthouse(
      url,
      { port, output: 'json', logLevel: 'error', onlyCategories: [...CATEGORIES], maxWaitForLoad: 90_000, ...throttling },
      form === 'desktop' ? desktopConfig : undefined,
    );
    if (!res) throw new Error(`lighthouse returned nothing for ${url}`);
    const err = res.lhr.runtimeError;
    if (!err) return res.lhr;
    if (err.code !== 'PROTOCOL_TIMEOUT' || attempt === 3) throw new Error(`lighthouse ${url}: ${err.code} ${err.message}`);
    process.stderr.write(`  ${err.code}, trying again\n`);
  }
}

async function main(): Promise<void> {
  const args = process.argv.slice(2);
  const runsAt = args.indexOf('--runs');
  const runs = runsAt >= 0 ? Math.max(1, Number(args[runsAt + 1]) || 1) : 1;
  const onlyAt = args.indexOf('--only');
  const only = onlyAt >= 0 ? args[onlyAt + 1].split(',') : Object.keys(PAGES);
  for (const p of only) if (!(p in PAGES)) throw new Error(`--only: no page ${p} (pages: ${Object.keys(PAGES).join(', ')})`);

  if (!args.includes('--no-build')) {
    process.stderr.write('npm run build ...\n');
    const b = spawnSync('npm', ['run', 'build'], { cwd: ROOT, stdio: ['ignore', 2, 2] });
    if (b.status !== 0) throw new Error(`npm run build failed (exit ${b.status})`);
  }
  const distAt = args.indexOf('--dist');
  const site = await serveStatic(distAt >= 0 ? resolve(args[distAt + 1]) : resolve(ROOT, 'dist'));
  const results: PageFigures[] = [];
  const failed: string[] = [];
  const load0 = loadavg()[0];
  const lighthouseToo = !args.includes('--tasks-only');
  const chrome = lighthouseToo ? await chromeLauncher.launch({ chromePath: CHROMIUM, chromeFlags: [...CHROMIUM_ARGS, '--headless=new'], logLevel: 'silent' }) : undefined;
  let tasks: PageTasks[] = [];
  let loadAfterLighthouse = 0;
  let chromeKilled = false;
  try {
    const formAt = args.indexOf('--form');
    const forms = formAt >= 0 ? [args[formAt + 1] as Form] : FORMS;
    for (const f of forms) if (!FORMS.includes(f)) throw new Error(`--form: no form ${f} (forms: ${FORMS.join(', ')})`);
    // The calibrated runs use the median benchmarkIndex of the runs so far (a mobile run first, if none yet).
    const indexes: number[] = [];
    for (const form of chrome ? forms : []) {
      if (form === 'mobile-calibrated' && !indexes.length) {
        process.stderr.write('lighthouse mobile (for the benchmarkIndex) ...\n');
        indexes.push((await audit(chrome!.port, site.url + PAGES.flat, 'mobile')).environment.benchmarkIndex);
      }
      const multiplier = form === 'mobile-calibrated' ? calibratedCpuMultiplier(median(indexes)) : undefined;
      for (const page of only) {
        const all: PageFigures[] = [];
        for (let r = 0; r < runs; r++) {
          process.stderr.write(`lighthouse ${form} ${page} (${r + 1}/${runs})${multiplier === undefined ? '' : ` at ${multiplier.toFixed(2)}× CPU`} ...\n`);
          try {
            const fig = figures(page, form, await audit(chrome!.port, site.url + PAGES[page], form, multiplier));
            if (form !== 'mobile-calibrated') indexes.push(fig.benchmark_index);
            all.push(fig);
          } catch (e) {
            // One page's failure (a crowded machine) does not cost the figures of the others.
            process.stderr.write(`  ${e instanceof Error ? e.message : String(e)}\n`);
          }
        }
        if (all.length) results.push(medianFigures(all));
        else failed.push(`${page} (${form})`);
      }
    }
    chrome?.kill();
    chromeKilled = true;
    loadAfterLighthouse = loadavg()[0];
    if (!args.includes('--no-tasks')) {
      const cpuAt = args.indexOf('--cpu');
      const dir = distAt >= 0 ? resolve(args[distAt + 1]) : resolve(ROOT, 'dist');
      tasks = await longTasks(site.url, onlyAt >= 0 ? only.map((p) => PAGES[p]) : sitePages(dir), cpuAt >= 0 ? Number(args[cpuAt + 1]) || 1 : 1);
    }
  } finally {
    if (!chromeKilled) chrome?.kill();
    await site.close();
  }
  const r2 = (x: number) => Math.round(x * 100) / 100;
  const out = {
    lighthouse: '12.2.3',
    chromium: CHROMIUM,
    runs,
    loadavg_1min: [r2(load0), r2(loadAfterLighthouse), r2(loadavg()[0])],
    results,
    failed,
    long_tasks: tasks,
    tasks_over_200ms: tasks.reduce((n, t) => n + t.over_200ms.length, 0),
  };
  mkdirSync(join(ROOT, 'tests/bench/out'), { recursive: true });
  const text = JSON.stringify(out, null, 2) + '\n';
  writeFileSync(OUT, text);
  process.stdout.write(text);
  if (failed.length) throw new Error(`no figures for ${failed.join(', ')}`);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main().catch((e: unknown) => {
    process.stderr.write(`bench:pages: ${e instanceof Error ? e.message : String(e)}\n`);
    process.exit(1);
  });
}
