import { sampleCurve, slerpFlat, alignHemispheres, type Quat } from './src/lib/index.ts';
import { mulberry32 } from './src/lib/spring/solver.ts';
const r = mulberry32(5);
const k: Quat[] = [];
for (let i = 0; i < 101; i++) { const q = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5]; const n = Math.hypot(...q); k.push(q.map((v) => v / n) as unknown as Quat); }
const keys = alignHemispheres(k);
const w = new Float64Array(4 * keys.length); keys.forEach((q, i) => w.set(q, 4 * i));
const out = new Float64Array(400000);
const fns: Record<string, () => unknown> = {
  slerp: () => { let o = 0; for (let i = 0; i < 100; i++) for (let j = 0; j < 1000; j++, o += 4) slerpFlat(out, o, w, 4 * i, w, 4 * i + 4, j / 1000); return out[5]; },
  cr: () => sampleCurve('catmull-rom', keys, 100000, { distribute: 'uniform' }).frames[5],
  rs: () => sampleCurve('rotation-spline', keys, 100000, { distribute: 'uniform' }).frames[5],
};
const tt: Record<string, number[]> = { slerp: [], cr: [], rs: [] };
for (let rep = 0; rep < 15; rep++) for (const [n, f] of Object.entries(fns)) { const t = performance.now(); f(); tt[n]!.push(performance.now() - t); }
const med = (a: number[]) => a.sort((x, y) => x - y)[a.length >> 1]!;
console.log(Object.fromEntries(Object.entries(tt).map(([n, a]) => [n, med(a).toFixed(1)])), 'ratio cr', (med(tt.slerp!) / med(tt.cr!)).toFixed(3), 'rs', (med(tt.slerp!) / med(tt.rs!)).toFixed(3));
