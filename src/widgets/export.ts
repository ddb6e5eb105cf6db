/** Curve exports of the explorer: CSV and JSON text from the store's curves, numbers as plain decimals. */
import type { FlatCurve } from './engine-types.ts';

export interface ExportCurve {
  readonly method: string;
  readonly curve: FlatCurve;
  readonly energy: number;
  readonly iterations: number;
  readonly ms: number;
}

/** A finite number as text, shortest round-trip form; anything else is refused (NaN never reaches a file). */
function num(v: number, where: string): string {
  if (!Number.isFinite(v)) throw new RangeError(`export: ${where} is not a finite number`);
  return String(v);
}

/**
 * CSV with header `method,frame,w,x,y,z,key`: one row per frame of each curve; `key` is the key's
 * index k at frame keyIndices[k], empty elsewhere.
 */
export function curvesToCsv(curves: readonly ExportCurve[]): string {
  const rows = ['method,frame,w,x,y,z,key'];
  for (const c of curves) {
    const f = c.curve.frames;
    const keyAt = new Map<number, number>();
    c.curve.keyIndices.forEach((fi, k) => keyAt.set(fi, k));
    for (let i = 0; i < f.length / 4; i++) {
      const q = [0, 1, 2, 3].map((j) => num(f[4 * i + j], `${c.method} frame ${i}`));
      rows.push(`${c.method},${i},${q.join(',')},${keyAt.get(i) ?? ''}`);
    }
  }
  return `${rows.join('\n')}\n`;
}

/** JSON `{ "curves": [ { method, frames: [[w,x,y,z], …], keyIndices, energy, iterations, ms } ] }`, the CLI's per-curve shape. */
export function curvesToJson(curves: readonly ExportCurve[]): string {
  const out = curves.map((c) => {
    const f = c.curve.frames;
    const frames: number[][] = [];
    for (let i = 0; i < f.length; i += 4) {
      for (let j = 0; j < 4; j++) num(f[i + j], `${c.method} frame ${i / 4}`);
      frames.push([f[i], f[i + 1], f[i + 2], f[i + 3]]);
    }
    return { method: c.method, frames, keyIndices: Array.from(c.curve.keyIndices), energy: c.energy, iterations: c.iterations, ms: Math.round(c.ms * 1000) / 1000 };
  });
  return JSON.stringify({ curves: out });
}
