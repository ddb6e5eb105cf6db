/**
 * The real engine behind the widgets: closed-form curves through the library's one dispatcher
 * (`computeCurve`) on the main thread, Spring in its Web Worker through the typed client, velocity from
 * the analysis layer, key-frame text through the shared parser.
 */
import { velocity } from '../lib/analysis/index.ts';
import { distributeFrames } from '../lib/interp/distribute.ts';
import { comparisonEnergy, computeCurveInSteps, isMethod, METHODS, type MethodOptions, type MethodResult } from '../lib/methods.ts';
import { keyFramesToJson, parseKeyFrameText, parseKeyFrameTextWithFields } from '../lib/quat/keyframes.ts';
import { InputError } from '../lib/quat/errors.ts';
import { createSpringClient, type SpringClient } from '../worker/client.ts';
import type { ComputedCurve, CurveOptions, Engine } from './engine-types.ts';

/**
 * The library's options for the widget's: key times replace the frame distribution (the two together
 * are an error in the library), ω and TCB go to the methods that read them.
 */
function methodOptions(opts: CurveOptions): MethodOptions {
  const f = opts.fields;
  const alpha = opts.alpha ? { alpha: opts.alpha } : {};
  if (!f) return { distribute: opts.distribution, ...alpha };
  return {
    ...(f.times ? { times: f.times } : { distribute: opts.distribution, ...alpha }),
    ...(f.omega ? { omega: f.omega } : {}),
    ...(f.tcb ? { tcb: f.tcb } : {}),
  };
}

/** A closed-form result as the store keeps it: energy is null only for a frame at the origin (raw Lerp through antipodes), shown as missing. */
function computed(r: MethodResult): ComputedCurve {
  return { curve: r.curve, energy: r.energy ?? NaN, iterations: r.iterations, ms: r.ms };
}

/** One engine per store, so each widget has its own worker and its requests never cross another's. */
export function createEngine(): Engine {
  let client: SpringClient | undefined;
  return {
    methods: METHODS,
    iterative: ['spring'],
    compute(method, keys, frames, opts): ComputedCurve {
      return this.computeSteps(method, keys, frames, opts).step(Infinity)!;
    },
    computeSteps(method, keys, frames, opts) {
      if (!isMethod(method) || method === 'spring') throw new InputError(`method: "${method}" is not a closed-form method`);
      const steps = computeCurveInSteps(method, keys, frames, methodOptions(opts));
      return {
        step(count) {
          const r = steps.step(count);
          return r && computed(r);
        },
      };
    },
    async solve(method, keys, frames, opts, onProgress) {
      if (method !== 'spring') throw new InputError(`method: "${method}" is not solved iteratively`);
      client ??= createSpringClient();
      const options = { solver: opts.solver, ck: opts.ck, ...methodOptions(opts), ...(opts.warm && opts.solver === 'fast' ? { warm: opts.warm } : {}) };
      return client.solve(keys, frames, options, onProgress);
    },
    velocity,
    energy(frames) {
      // A paper iterate is off the sphere: measure it as the finished solve will be, on unit frames. A
      // `fast` iterate is unit already (to rounding) and is measured as it is, without a copy: this runs
      // for every live iterate of a drag, 5000 frames each. (Math.hypot is several times slower than sqrt.)
      let unit: Float64Array | undefined;
      for (let i = 0; i < frames.length; i += 4) {
        const a = frames[i], b = frames[i + 1], c = frames[i + 2], d = frames[i + 3];
        const r2 = a * a + b * b + c * c + d * d;
        if (Math.abs(r2 - 1) <= 4e-16 || !(r2 > 0)) continue;
        unit ??= Float64Array.from(frames);
        const r = Math.sqrt(r2);
        for (let k = 0; k < 4; k++) unit[i + k] /= r;
      }
      return comparisonEnergy(unit ?? frames) ?? NaN;
    },
    keyIndices: (keys, frames, distribution) => distributeFrames(keys, frames, distribution),
    parseKeyText: parseKeyFrameText,
    parseKeyFields(text, source) {
      const { keys, ...rest } = parseKeyFrameTextWithFields(text, source);
      return Object.keys(rest).length > 0 ? { keys, fields: rest } : { keys };
    },
    keysToJson: keyFramesToJson,
    dispose() {
      client?.dispose();
      client = undefined;
    },
    release() {
      client?.dispose();
      client = undefined;
    },
  };
}
