/** Shared by the curve figures: key frames from `keys`/`preset`, and curves on the quaternion sphere drawn in an SVG view. */
import { getPreset } from '../../lib/presets/index.ts';
import { parseKeyFrameText } from '../../lib/quat/keyframes.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import { circlePoints, type View3d } from '../../charts/svg3d.ts';
import { decodeKeys, parseFrames, parsePresetName } from '../url-state.ts';
import { COORDS, keptCoords } from '../../scene/convert.ts';

export interface CurveInput {
  keys: Quat[];
  frames: number;
  ck: number;
  preset?: string;
}

/** Reads `preset`, `keys` and `frames` (in that order, so explicit keys or frames override the preset's). */
export function readCurveAttributes(el: HTMLElement, input: CurveInput, errors: string[]): void {
  const get = (n: string) => el.getAttribute(n);
  const attempt = (name: string, fn: (t: string) => void) => {
    const t = get(name);
    if (t === null) return;
    try {
      fn(t);
    } catch (e) {
      errors.push(`attribute ${name}: ${(e as Error).message}`);
    }
  };
  attempt('preset', (t) => {
    const p = getPreset(parsePresetName(t));
    Object.assign(input, { keys: p.keys.slice(), frames: p.frames, ck: p.ck, preset: p.name });
  });
  attempt('keys', (t) => {
    input.keys = /^\s*[[{]/.test(t) ? parseKeyFrameText(t, 'keys') : decodeKeys(t);
    input.preset = undefined;
  });
  attempt('frames', (t) => (input.frames = parseFrames(t)));
  if (input.frames < input.keys.length) errors.push(`attribute frames: ${input.frames} frames cannot hold ${input.keys.length} keys`);
}

/** The quaternion coordinate that varies least over the given frames: dropping it keeps the picture closest to the sphere. */
export function quietestCoordinate(frameSets: readonly ArrayLike<number>[]): number {
  const range = [0, 0, 0, 0];
  for (const f of frameSets) for (let i = 0; i < f.length; i++) range[i % 4] = Math.max(range[i % 4], Math.abs(f[i]));
  let best = 3;
  for (let c = 0; c < 4; c++) if (range[c] < range[best] - 1e-12) best = c;
  return best;
}

/** The three kept coordinates of q as a point of the picture. */
export function projectQuat(q: ArrayLike<number>, dropped: number, offset = 0): Vec3 {
  const out: number[] = [];
  for (let c = 0; c < 4; c++) if (c !== dropped) out.push(q[offset + c]);
  return out as unknown as Vec3;
}

export function keptNames(dropped: number): string[] {
  return keptCoords(COORDS[dropped]);
}

/** The unit sphere's outline and equators of the picture, with the kept coordinates' names. */
export function drawSphere(view: View3d, dropped: number): void {
  const names = keptNames(dropped);
  const e: Vec3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (const [a, b] of [[0, 1], [1, 2], [0, 2]]) view.line(circlePoints(e[a], e[b], 1, 96), { stroke: '#c3c9d2', width: 1 }, { closed: true, split: 8 });
  for (let i = 0; i < 3; i++) {
    const p: [number, number, number] = [0, 0, 0];
    p[i] = 1.12;
    view.label(p, names[i], { fill: '#6b7480', size: 12 }, 2, 4);
  }
}

/** A sampled curve (4N floats) as a line, with its key frames as dots. */
export function drawCurve(view: View3d, frames: ArrayLike<number>, keyIndices: ArrayLike<number>, dropped: number, color: string, width = 2.5): void {
  const pts: Vec3[] = [];
  for (let i = 0; i < frames.length; i += 4) pts.push(projectQuat(frames, dropped, i));
  view.line(pts, { stroke: color, width }, { split: 6 });
  for (let k = 0; k < keyIndices.length; k++) view.dot(pts[keyIndices[k]], k === 0 ? 6 : 4.5, { fill: k === 0 ? '#1d232b' : '#fff', stroke: '#1d232b', width: 1.5 });
}
