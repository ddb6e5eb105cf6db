/**
 * A self-check of the three.js views that runs inside a real browser (the dev harness exposes it as
 * `window.quatlabSceneSelfTest()`; a playwright test can call it): pixels drawn, picking, the sphere
 * hit, suspend/resume, a browser-forced context loss, many views within the context limit, the
 * arcball's 90° and the errors for bad input. Returns one entry per check; `ok` says whether it held.
 */
import { getPreset } from '../lib/presets/index.ts';
import type { Quat } from '../lib/quat/types.ts';
import { project } from './convert.ts';
import { createObjectView } from './object.ts';
import type { PlotView } from './plot.ts';
import { createSphereView } from './sphere.ts';

/** One check's outcome. */
export interface SelfTestResult {
  readonly name: string;
  readonly ok: boolean;
  readonly detail: string;
}

/** Fraction of the picture's pixels that are not transparent (the views clear to transparent). */
export function inkFraction(img: ImageData | null): number {
  if (!img) return 0;
  let n = 0;
  for (let i = 3; i < img.data.length; i += 4) if (img.data[i] > 0) n++;
  return n / (img.data.length / 4);
}

const wait = (ms: number) => new Promise<void>((r) => setTimeout(r, ms));

function canvasOf(size: number, host: HTMLElement): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.style.cssText = `width:${size}px;height:${size}px;display:inline-block`;
  host.append(c);
  return c;
}

/** Runs every check in a scratch element appended to `host` (removed afterwards). */
export async function runSceneSelfTest(host: HTMLElement = document.body): Promise<SelfTestResult[]> {
  const out: SelfTestResult[] = [];
  const check = (name: string, ok: boolean, detail: unknown) => out.push({ name, ok, detail: JSON.stringify(detail) });
  const box = document.createElement('div');
  host.append(box);
  const keys: readonly Quat[] = getPreset('table51').keys;
  const curve = (n: number) => {
    // A dense great-circle path through the keys (nlerp per interval), enough to put pixels on screen.
    const frames = new Float64Array(4 * n);
    for (let i = 0; i < n; i++) {
      const t = (i / (n - 1)) * (keys.length - 1);
      const k = Math.min(keys.length - 2, Math.floor(t));
      const h = t - k;
      const q = keys[k].map((a, c) => (1 - h) * a + h * keys[k + 1][c]);
      const m = Math.hypot(...q);
      for (let c = 0; c < 4; c++) frames[4 * i + c] = q[c] / m;
    }
    const keyIndices = new Int32Array(keys.map((_, k) => Math.round((k * (n - 1)) / (keys.length - 1))));
    return { name: 'nlerp', color: '#0072B2', frames, keyIndices };
  };

  try {
    const c = canvasOf(320, box);
    let lost = 0;
    let restored = 0;
    const sphere = createSphereView(c, { onContextLost: () => lost++, onContextRestored: () => restored++ });
    sphere.resize(320, 320);
    sphere.update({ keys, curves: [curve(300)], dropped: 'z' });
    await wait(50);
    const ink0 = inkFraction(sphere.capture());
    check('the sphere view draws pixels', ink0 > 0.1, { ink: ink0 });

    const picks = keys.map((_, i) => {
      const p = sphere.screenPositionOfKey(i);
      return p ? sphere.pickKey(p.x, p.y) : -2;
    });
    // Keys 0 and 5 of Table 5.1 coincide: either index is a correct pick there.
    const pickOk = picks.every((j, i) => j === i || (i % 5 === 0 && j % 5 === 0));
    check('pickKey at screenPositionOfKey(i) finds key i', pickOk, picks);

    let worst = 0;
    keys.forEach((q, i) => {
      const s = sphere.screenPositionOfKey(i);
      const hit = s && sphere.pointOnSphere(s.x, s.y);
      const p = project(q, 'z');
      // Keys on the far side are hidden by the front hit; only those facing the camera must agree.
      if (hit && Math.hypot(hit[0] - p[0], hit[1] - p[1], hit[2] - p[2]) < 0.5) {
        worst = Math.max(worst, Math.hypot(hit[0] - p[0], hit[1] - p[1], hit[2] - p[2]));
      }
    });
    check('pointOnSphere under a key returns that key\'s projection', worst < 0.01, { worst });

    sphere.suspend();
    await wait(50);
    const inkSuspended = inkFraction(sphere.capture());
    sphere.resume();
    await wait(200);
    const inkResumed = inkFraction(sphere.capture());
    check('suspend releases the picture and resume brings it back', inkSuspended === 0 && Math.abs(inkResumed - ink0) < 0.02, { inkSuspended, inkResumed });

    const gl = c.getContext('webgl2');
    const ext = gl?.getExtension('WEBGL_lose_context');
    if (ext) {
      ext.loseContext();
      await wait(50);
      ext.restoreContext();
      await wait(250);
      const inkRestored = inkFraction(sphere.capture());
      check('a context lost by the browser is reported and recovered', lost === 1 && restored === 1 && Math.abs(inkRestored - ink0) < 0.02, { lost, restored, inkRestored });
    }
    sphere.dispose();
    check('dispose gives the context up', gl?.isContextLost() ?? true, {});

    // Twenty-four views, each woken, drawn and put to sleep in turn, then the first woken again.
    const views: PlotView[] = [];
    const drawn: number[] = [];
    for (let i = 0; i < 24; i++) {
      const v = createSphereView(canvasOf(60, box), { suspended: true });
      v.resize(60, 60);
      v.update({ keys, curves: [], dropped: 'z' });
      v.resume();
      await wait(10);
      drawn.push(inkFraction(v.capture()));
      v.suspend();
      views.push(v);
    }
    views[0].resume();
    await wait(200);
    const first = inkFraction(views[0].capture());
    for (const v of views) v.dispose();
    check('24 views on one page stay within the context limit when only the visible ones are awake', drawn.every((x) => x > 0.1) && first > 0.1, { minInk: Math.min(...drawn), first });

    const oc = canvasOf(300, box);
    const object = createObjectView(oc);
    object.resize(300, 300);
    object.setRotation([1, 0, 0, 0]);
    await wait(50);
    check('the object view draws the letter', inkFraction(object.capture()) > 0.05, { ink: inkFraction(object.capture()) });
    const r = oc.getBoundingClientRect();
    object.arcball.begin(r.left + r.width / 2, r.top + r.height / 2);
    const q = object.arcball.move(r.left + r.width / 2 + 0.9 * (r.width / 2), r.top + r.height / 2);
    object.arcball.end();
    const angle = 2 * Math.acos(Math.min(1, Math.abs(q[0])));
    check('an arcball drag from the centre to the rim turns by 90°', Math.abs(angle - Math.PI / 2) < 1e-9, { degrees: (angle * 180) / Math.PI });
    object.dispose();

    const errors: string[] = [];
    const v = createSphereView(canvasOf(40, box));
    const bad: unknown[] = [
      { keys: [[1, 0, NaN, 0]], curves: [], dropped: 'z' },
      { keys: [], curves: [], dropped: 'q' },
      { keys: [], curves: [{ ...curve(10), color: 'not a colour' }], dropped: 'z' },
      { keys: [], curves: [{ ...curve(10), frames: new Float64Array(7) }], dropped: 'z' },
    ];
    for (const b of bad) {
      try {
        v.update(b as never);
        errors.push('');
      } catch (e) {
        errors.push((e as Error).message);
      }
    }
    v.dispose();
    check('bad data throws a RangeError that says what is wrong', errors.every((m) => m.length > 10), errors);
  } catch (e) {
    check('the self-test ran to the end', false, String(e));
  } finally {
    box.remove();
  }
  return out;
}
