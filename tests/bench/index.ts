/**
 * `npm run bench [-- --json] [-- --quick] [-- --only PREFIX]`: runs every `tests/bench/*.bench.ts` suite.
 * Plain output is a table; `--json` prints one object `{ "results": [...] }` and nothing else on stdout.
 */
import { readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import type { BenchResult, Suite } from './harness.ts';

const args = process.argv.slice(2);
const json = args.includes('--json');
const quick = args.includes('--quick');
const onlyAt = args.indexOf('--only');
const only = onlyAt >= 0 ? args[onlyAt + 1] : undefined;

const here = dirname(fileURLToPath(import.meta.url));
const files = readdirSync(here)
  .filter((f) => f.endsWith('.bench.ts'))
  .filter((f) => !only || f.startsWith(only))
  .sort();

const results: BenchResult[] = [];
for (const f of files) {
  const mod = (await import(pathToFileURL(join(here, f)).href)) as { run: Suite };
  if (!json) process.stderr.write(`running ${f} ...\n`);
  results.push(...(await mod.run({ quick })));
}

if (json) {
  process.stdout.write(JSON.stringify({ results }, null, 2) + '\n');
} else {
  for (const r of results) {
    const extra = Object.entries(r)
      .filter(([k]) => k !== 'name' && k !== 'ms')
      .map(([k, v]) => `${k}=${typeof v === 'number' ? +v.toPrecision(4) : v}`)
      .join('  ');
    console.log(`${r.name.padEnd(44)} ${r.ms.toFixed(3).padStart(10)} ms  ${extra}`);
  }
}
