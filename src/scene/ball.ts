/**
 * The rotation-vector ball, for key frames outside any hyperplane: each rotation drawn at its axis ·
 * angle (length ≤ π), so the whole rotation group fills a ball of radius π whose antipodal surface
 * points are the same half-turn. Curves crossing a half-turn jump across the ball; the line is broken there.
 */
import { BufferGeometry, Float32BufferAttribute, LineBasicMaterial, LineSegments, Matrix4 } from 'three';
import { toRotationVector } from '../lib/quat/rotation.ts';
import type { Quat } from '../lib/quat/types.ts';
import { makeBackdropBall, makeGraticule, makeLabel } from './parts.ts';
import { createPlot, type CurveData, type PlotView, type PlotViewOptions } from './plot.ts';

/** What the ball view draws. */
export interface BallData {
  readonly keys: readonly Quat[];
  readonly curves: readonly CurveData[];
  readonly cursorFrame?: number;
}

/** The ball view's API (see {@link PlotView} for the shared part). */
export interface BallView extends PlotView {
  /** Redraws everything from `data`. Throws RangeError naming a malformed key or curve. */
  update(data: BallData): void;
  /** Moves only the playback cursor. */
  setCursor(frame: number | undefined): void;
}

const AXIS_COLORS = ['#d1495b', '#3a9d5d', '#2f6fb5'];

/** Creates the rotation-vector ball view drawing into `canvas`; x, y, z are three.js's own axes. */
export function createBallView(canvas: HTMLCanvasElement, opts: PlotViewOptions = {}): BallView {
  const R = Math.PI;
  const plot = createPlot(
    canvas,
    {
      radius: R,
      basis: new Matrix4(),
      place(frames, i, out, j) {
        const q: Quat = [frames[4 * i], frames[4 * i + 1], frames[4 * i + 2], frames[4 * i + 3]];
        const r = toRotationVector(q);
        out[3 * j] = r[0];
        out[3 * j + 1] = r[1];
        out[3 * j + 2] = r[2];
      },
      // Consecutive frames of a smooth curve are close; a jump of more than π is the chart's seam.
      breakBetween(p, i, j) {
        const dx = p[3 * j] - p[3 * i], dy = p[3 * j + 1] - p[3 * i + 1], dz = p[3 * j + 2] - p[3 * i + 2];
        return dx * dx + dy * dy + dz * dz > R * R;
      },
    },
    opts,
  );

  const shell = makeBackdropBall(R, { color: '#dfe6ef', opacity: 0.18 });
  shell.renderOrder = 6;
  plot.content.add(shell);
  // The graticule and the labels are built in short tasks before the first frame (renderer.ts `defer`).
  plot.host.defer(() => {
    const graticule = makeGraticule({ radius: R, color: '#6c7a8f', opacity: 0.28 });
    graticule.renderOrder = 5;
    plot.content.add(graticule);
  });
  const L = R * 1.08;
  ['x', 'y', 'z'].forEach((name, k) => {
    const e = [0, 0, 0];
    e[k] = 1;
    const g = new BufferGeometry();
    g.setAttribute('position', new Float32BufferAttribute([-L * e[0], -L * e[1], -L * e[2], L * e[0], L * e[1], L * e[2]], 3));
    const axis = new LineSegments(g, new LineBasicMaterial({ color: AXIS_COLORS[k], transparent: true, opacity: 0.7 }));
    axis.renderOrder = 5;
    plot.content.add(axis);
    plot.host.defer(() => {
      const label = makeLabel(name, { size: 0.16 * R, color: AXIS_COLORS[k] });
      label.position.set(1.2 * R * e[0], 1.2 * R * e[1], 1.2 * R * e[2]);
      plot.content.add(label);
    });
  });

  return {
    ...plot.view,
    update(data) {
      plot.setData(data);
    },
    setCursor: plot.setCursor,
  };
}
