/**
 * Slerp and Squad sampling throughput on 1e6 samples against three.js's `Quaternion.slerpFlat` on the same
 * inputs in the same run, interleaved, process CPU time (`ratio_vs_three` = three.js ms / ours ms; above 1
 * means ours is faster).
 */
import { Quaternion } from 'three';
import { alignHemispheres, sampleCurve, sampleCurveInto, slerpFlat, squadControlPoints, squadFlat, type Quat } from '../../src/lib/internals.ts';
import { cpuClock, rng, timeInterleaved, type BenchResult } from './harness.ts';

/** Aligned random unit keys, consecutive ones 0.1…1.5 rad apart on S³ (seeded). */
function keys(count: number, seed: number): Quat[] {
  const r = rng(seed);
  const out: Quat[] = [];
  for (let i = 0; i < count; i++) {
    const q: [number, number, number, number] = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5];
    const n = Math.hypot(...q);
    out.push([q[0] / n, q[1] / n, q[2] / n, q[3] / n]);
  }
  return alignHemispheres(out);
}

export function run({ quick }: { quick: boolean }): BenchResult[] {
  const samples = quick ? 100_000 : 1_000_000;
  const perInterval = 1000;
  const intervals = samples / perInterval;
  const k = keys(intervals + 1, 20261213);
  const wxyz = new Float64Array(4 * k.length);
  const xyzw = new Float64Array(4 * k.length);
  k.forEach((q, i) => {
    wxyz.set(q, 4 * i);
    xyzw.set([q[1], q[2], q[3], q[0]], 4 * i);
  });
  const s = new Float64Array(4 * k.length);
  squadControlPoints(k).forEach((q, i) => s.set(q, 4 * i));
  const out = new Float64Array(4 * samples);
  const outThree = new Float64Array(4 * samples);
  const outBeyond = new Float64Array(4 * samples);
  // three.js types slerpFlat's arrays as number[]; it only indexes them, so typed arrays work as well.
  const dst = outThree as unknown as number[];
  const src = xyzw as unknown as number[];

  const tcbs = k.map((_, i) => [0.3 * Math.sin(i), 0.2 * Math.cos(i), -0.1] as const);
  const fns = {
    three: () => {
      let o = 0;
      for (let i = 0; i < intervals; i++) {
        for (let j = 0; j < perInterval; j++, o += 4) Quaternion.slerpFlat(dst, o, src, 4 * i, src, 4 * i + 4, j / perInterval);
      }
      return outThree[o - 1];
    },
    slerp: () => {
      let o = 0;
      for (let i = 0; i < intervals; i++) {
        for (let j = 0; j < perInterval; j++, o += 4) slerpFlat(out, o, wxyz, 4 * i, wxyz, 4 * i + 4, j / perInterval);
      }
      return out[o - 1];
    },
    // The same samples in the other order: every call a new pair of keys (one Slerp per object per frame,
    // say), so that no call can reuse the arc of the call before it.
    threeScattered: () => {
      for (let j = 0; j < perInterval; j++) {
        for (let i = 0, o = 4 * j; i < intervals; i++, o += 4 * perInterval) Quaternion.slerpFlat(dst, o, src, 4 * i, src, 4 * i + 4, j / perInterval);
      }
      return outThree[7];
    },
    slerpScattered: () => {
      for (let j = 0; j < perInterval; j++) {
        for (let i = 0, o = 4 * j; i < intervals; i++, o += 4 * perInterval) slerpFlat(out, o, wxyz, 4 * i, wxyz, 4 * i + 4, j / perInterval);
      }
      return out[7];
    },
    squad: () => {
      let o = 0;
      for (let i = 0; i < intervals; i++) {
        for (let j = 0; j < perInterval; j++, o += 4) squadFlat(out, o, wxyz, 4 * i, s, 4 * i, j / perInterval);
      }
      return out[o - 1];
    },
    sampleSlerp: () => sampleCurve('slerp', k, samples, { distribute: 'uniform' }).frames[7],
    // Issue 15's methods, sampling the same 1e6 frames over the same keys into one reused array, as the
    // Slerp kernel writes into its `out` (sampleCurve would allocate, and page in, 32 MB per call).
    'catmull-rom': () => sampleCurveInto(outBeyond, 'catmull-rom', k, samples, { distribute: 'uniform' }).frames[7],
    'kochanek-bartels': () => sampleCurveInto(outBeyond, 'kochanek-bartels', k, samples, { distribute: 'uniform', tcb: tcbs }).frames[7],
    'rotation-spline': () => sampleCurveInto(outBeyond, 'rotation-spline', k, samples, { distribute: 'uniform' }).frames[7],
    sampleSquad: () => sampleCurve('squad', k, samples, { distribute: 'uniform' }).frames[7],
  };
  // This process's CPU time, which other processes on a crowded machine disturb far less than wall time.
  const t = timeInterleaved(fns, quick ? 3 : 7, cpuClock);
  // The issue-15 methods and the Slerp kernel once more, in a run of their own (their goal is a ratio to
  // the Slerp kernel, measured here without the other competitors in between).
  const beyond = ['catmull-rom', 'kochanek-bartels', 'rotation-spline'] as const;
  const tc = timeInterleaved({ slerp: fns.slerp, ...Object.fromEntries(beyond.map((m) => [m, fns[m]])) }, quick ? 3 : 7, cpuClock);
  // The two kernels must agree on the numbers they are timed on (after the w-first / w-last swap).
  fns.three();
  fns.slerp();
  let worst = 0;
  for (let i = 0; i < samples; i++) {
    const a = 4 * i;
    worst = Math.max(worst, Math.abs(out[a]! - outThree[a + 3]!), Math.abs(out[a + 1]! - outThree[a]!));
  }
  const msps = (ms: number) => samples / ms / 1000;
  return [
    { name: 'interp: three.js Quaternion.slerpFlat', ms: t.three!, samples, msamples_per_s: msps(t.three!) },
    { name: 'interp: slerpFlat kernel', ms: t.slerp!, samples, msamples_per_s: msps(t.slerp!), ratio_vs_three: t.three! / t.slerp!, max_diff_vs_three: worst },
    { name: 'interp: three.js Quaternion.slerpFlat, a new pair every call', ms: t.threeScattered!, samples, msamples_per_s: msps(t.threeScattered!) },
    { name: 'interp: slerpFlat kernel, a new pair every call', ms: t.slerpScattered!, samples, msamples_per_s: msps(t.slerpScattered!), ratio_vs_three: t.threeScattered! / t.slerpScattered! },
    { name: 'interp: squadFlat kernel', ms: t.squad!, samples, msamples_per_s: msps(t.squad!), ratio_vs_three: t.three! / t.squad! },
    { name: "interp: sampleCurve('slerp')", ms: t.sampleSlerp!, samples, msamples_per_s: msps(t.sampleSlerp!), ratio_vs_three: t.three! / t.sampleSlerp! },
    { name: "interp: sampleCurve('squad')", ms: t.sampleSquad!, samples, msamples_per_s: msps(t.sampleSquad!), ratio_vs_three: t.three! / t.sampleSquad! },
    // Issue 15 goal: each new method samples 1e6 frames at ≥ 0.5× the throughput of the Slerp kernel.
    ...beyond.map((m) => ({
      name: `interp.${m}`,
      ms: t[m]!,
      samples,
      msamples_per_s: msps(t[m]!),
      ratio_vs_slerp: t.slerp! / t[m]!,
      cpu_ms: tc[m]!,
      ratio_vs_slerp_cpu: tc.slerp! / tc[m]!,
      goal_ratio_vs_slerp: 0.5,
      // Read on the run of their own (tc): in the mixed run the garbage of the allocating competitors
      // (sampleCurve's 32 MB per call) is collected in whichever competitor runs next.
      goal_met: tc.slerp! / tc[m]! >= 0.5,
    })),
  ];
}
