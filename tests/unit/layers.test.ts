/**
 * The layer rules of DESIGN.md, held by a test: each folder of src/ may import only from the layers
 * above it, `three` and `d3` stay out of src/lib and src/worker, and src/lib uses no Math.random.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = resolve(__dirname, '../..');
const src = join(root, 'src');

/** Layer of a file path relative to src/, e.g. 'lib/quat', 'worker', 'scene'. */
function layerOf(rel: string): string {
  const parts = rel.split('/');
  if (parts[0] === 'lib') {
    if (parts.length === 2) return 'lib'; // src/lib/index.ts, src/lib/methods.ts: the public entry
    return `lib/${parts[1]}`;
  }
  return parts[0];
}

const LIB_ALL = ['lib', 'lib/quat', 'lib/interp', 'lib/spring', 'lib/analysis', 'lib/presets'];

/** Which layers each layer may import (its own included), and which packages. */
const allowed: Record<string, { layers: string[]; packages: RegExp }> = {
  'lib/quat': { layers: ['lib/quat'], packages: /^$/ },
  'lib/presets': { layers: ['lib/presets', 'lib/quat'], packages: /^$/ },
  'lib/interp': { layers: ['lib/interp', 'lib/quat'], packages: /^$/ },
  'lib/spring': { layers: ['lib/spring', 'lib/interp', 'lib/quat'], packages: /^$/ },
  'lib/analysis': { layers: ['lib/analysis', 'lib/interp', 'lib/quat'], packages: /^$/ },
  lib: { layers: LIB_ALL, packages: /^$/ },
  worker: { layers: [...LIB_ALL, 'worker'], packages: /^$/ },
  scene: { layers: [...LIB_ALL, 'scene'], packages: /^three(\/|$)/ },
  charts: { layers: [...LIB_ALL, 'charts'], packages: /^d3(-[a-z]+)?$/ },
  widgets: { layers: [...LIB_ALL, 'worker', 'scene', 'charts', 'widgets'], packages: /^(three(\/|$)|d3(-[a-z]+)?$|gifenc$)/ },
  content: { layers: [...LIB_ALL, 'content', 'widgets'], packages: /^(node:|markdown-it|katex|vite$)/ },
  app: { layers: [...LIB_ALL, 'widgets', 'content', 'app'], packages: /^$/ },
  // The embed entries (script bundle, iframe page): widgets by registry, the worker for the inline Spring worker.
  embed: { layers: [...LIB_ALL, 'worker', 'widgets', 'embed'], packages: /^$/ },
  cli: { layers: [...LIB_ALL, 'cli'], packages: /^node:/ },
};

function walk(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) return walk(p);
    return /\.(ts|js|mjs)$/.test(name) && !name.endsWith('.d.ts') ? [p] : [];
  });
}

const importRe = /(?:import|export)\s[^'";()]*?from\s*['"]([^'"]+)['"]|import\s*\(\s*['"]([^'"]+)['"]\s*\)|import\s+['"]([^'"]+)['"]|new URL\(\s*['"]([^'"]+)['"]/g;

function importsOf(text: string): string[] {
  const out: string[] = [];
  for (const m of text.matchAll(importRe)) out.push(m[1] ?? m[2] ?? m[3] ?? m[4]);
  return out;
}

describe('layers of DESIGN.md', () => {
  const files = walk(src);

  it('finds the source files', () => {
    expect(files.length).toBeGreaterThan(5);
  });

  for (const file of files) {
    const rel = relative(src, file);
    const layer = layerOf(rel);
    const rule = allowed[layer];
    it(`${rel} imports only what its layer (${layer}) may`, () => {
      expect(rule, `no layer rule for ${layer}`).toBeDefined();
      const text = readFileSync(file, 'utf8');
      for (const spec of importsOf(text)) {
        if (spec.startsWith('.')) {
          const target = relative(src, resolve(dirname(file), spec));
          if (target.startsWith('..')) continue; // outside src/ (e.g. an asset); not a layer
          const tl = layerOf(target.replace(/\?.*$/, ''));
          expect(rule.layers, `${rel} imports ${spec} (layer ${tl})`).toContain(tl);
        } else {
          if (/\.css(\?|$)/.test(spec)) continue;
          expect(spec, `${rel} imports package ${spec}`).toMatch(rule.packages);
        }
      }
    });
  }

  it('src/lib uses no Math.random (seeded randomness only)', () => {
    const offenders = files
      .filter((f) => relative(src, f).startsWith('lib/'))
      .filter((f) => /Math\.random\s*\(/.test(readFileSync(f, 'utf8')));
    expect(offenders.map((f) => relative(root, f))).toEqual([]);
  });
});
