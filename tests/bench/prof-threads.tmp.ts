// temporary: per-thread CPU of chromium during a drag
import { readdirSync, readFileSync } from 'node:fs';
import { launch, startSite, waitForExplorer } from '../browser/harness.ts';

function threads(): Map<string, number> {
  const m = new Map<string, number>();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    let cmd = '';
    try { cmd = readFileSync(`/proc/${d}/cmdline`, 'utf8'); } catch { continue; }
    if (!cmd.includes('chromium')) continue;
    const type = /--type=([a-z-]+)/.exec(cmd)?.[1] ?? 'browser';
    try {
      for (const t of readdirSync(`/proc/${d}/task`)) {
        try {
          const s = readFileSync(`/proc/${d}/task/${t}/stat`, 'utf8');
          const name = s.slice(s.indexOf('(') + 1, s.lastIndexOf(')'));
          const f = s.slice(s.lastIndexOf(')') + 2).split(' ');
          const k = `${type}:${name}`;
          m.set(k, (m.get(k) ?? 0) + (Number(f[11]) + Number(f[12])) * 10);
        } catch {}
      }
    } catch {}
  }
  return m;
}
const [site, browser] = await Promise.all([startSite(), launch()]);
const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
await page.goto(`${site.url}${process.argv[2] ?? '#preset=table51&methods=slerp,squad,spring'}`);
await waitForExplorer(page);
await page.waitForFunction(() => (document.querySelector('quat-explorer') as any).screenPositionOfKey(0) != null);
await page.evaluate(() => (document.querySelector('quat-explorer') as any).parts.object.pausePlayback());
if (process.argv[3]) await page.evaluate(process.argv[3]);
await page.waitForTimeout(1500);
const p = await page.evaluate(() => (document.querySelector('quat-explorer') as any).screenPositionOfKey(2));
const a0 = threads();
await page.mouse.move(p.x, p.y); await page.mouse.down();
const t0 = Date.now(); let moves = 0;
while (Date.now() - t0 < 4000) { const a = (moves / 40) * Math.PI * 2; await page.mouse.move(p.x + 40 * Math.sin(a), p.y + 25 * (1 - Math.cos(a))); moves++; }
await page.mouse.up();
const a1 = threads();
const rows = [...a1].map(([k, v]) => [k, (v - (a0.get(k) ?? 0)) / moves] as const).filter(([, v]) => v > 0.3).sort((x, y) => y[1] - x[1]);
console.log('moves/s', (moves / 4).toFixed(1));
for (const [k, v] of rows) console.log(v.toFixed(1).padStart(6), 'ms/step', k);
await browser.close(); await site.close();
