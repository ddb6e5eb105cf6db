/**
 * The report's sphere view (section 5.3, figures 5.1–5.3): key frames and interpolated frames of
 * quaternions lying in one 3-D hyperplane, drawn on the unit 2-sphere of that hyperplane. Frames that
 * leave S³ or the hyperplane (LinEuler, Lerp) land inside the sphere and are drawn paler, each with a
 * short radial line up to the surface, so "dips below the surface" is seen at a glance.
 */
import {
  BufferGeometry,
  Float32BufferAttribute,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Sprite,
  Vector3,
} from 'three';
import type { Quat, Vec3 } from '../lib/quat/types.ts';
import { keptCoords, type Coord } from './convert.ts';
import { disposeObject, makeBackdropBall, makeGraticule, makeLabel } from './parts.ts';
import { createArrowLayer, type ArrowData } from './arrow.ts';
import { createPlot, type CurveData, type PlotView, type PlotViewOptions } from './plot.ts';

/** What the sphere view draws. */
export interface SphereData {
  /**
   * Key frames, [w, x, y, z]. The first is drawn larger. Each key is drawn as ±q, whichever the first
   * curve passes through at its key index (samplers may flip keys to align hemispheres).
   */
  readonly keys: readonly Quat[];
  /** Curves, each in its own colour. */
  readonly curves: readonly CurveData[];
  /** The coordinate left out by the projection (report section 5.3); the others are the axes. */
  readonly dropped: Coord;
  /** Frame index of the playback cursor, drawn on every curve; absent for none. */
  readonly cursorFrame?: number;
}

/** The sphere view's API (see {@link PlotView} for the shared part). */
export interface SphereView extends PlotView {
  /** Redraws everything from `data`. Throws RangeError naming a malformed key or curve. */
  update(data: SphereData): void;
  /** Moves only the playback cursor (cheap; call once per played frame). */
  setCursor(frame: number | undefined): void;
  /**
   * Where the ray through a client point first meets the unit sphere, in the projection's
   * coordinates (the kept coordinates in order, so `liftFromSphere(p, dropped)` gives the quaternion).
   * Misses give null, or with `clampToRim` the sphere point nearest the ray (on the visible rim), so
   * a dragged key follows the pointer off the sphere's edge.
   */
  pointOnSphere(clientX: number, clientY: number, clampToRim?: boolean): Vec3 | null;
  /** Draws arrows (a key's velocity from its prescribed ω), in the projection's coordinates; [] for none. */
  setArrows(arrows: readonly ArrowData[]): void;
  /** Client coordinates of arrow i's tip, or null. */
  screenPositionOfArrowTip(i: number): { x: number; y: number } | null;
  /** Where the ray through a client point meets the plane through `point` with normal `normal` (projection coordinates), or null. */
  pointOnPlane(clientX: number, clientY: number, point: Vec3, normal: Vec3): Vec3 | null;
}

/**
 * The sphere's axes in three.js world space: the first kept coordinate points towards the default
 * camera, the second to the right, the third up (a rotation, so the picture is not mirrored). For the
 * default dropped z that is w towards the viewer, x to the right, y up: the identity faces the camera,
 * and key frames near it (small rotations, as in Table 5.1) are seen face on.
 */
const BASIS = new Matrix4().makeBasis(new Vector3(0, 0, 1), new Vector3(1, 0, 0), new Vector3(0, 1, 0));

/** How far below the surface (in radius units) a frame must be to count as inside. */
const INSIDE = 0.004;

/** Creates the sphere view drawing into `canvas`. */
export function createSphereView(canvas: HTMLCanvasElement, opts: PlotViewOptions = {}): SphereView {
  let dropped: Coord = 'z';
  let d = 3;
  const plot = createPlot(
    canvas,
    {
      radius: 1,
      basis: BASIS,
      place(frames, i, out, j) {
        for (let k = 0, o = 3 * j; k < 4; k++) if (k !== d) out[o++] = frames[4 * i + k];
      },
      surfaceAbove(p, i, out) {
        const x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
        const r = Math.sqrt(x * x + y * y + z * z);
        if (!(r < 1 - INSIDE) || r < 1e-9) return false;
        out.set(p[3 * i] / r, p[3 * i + 1] / r, p[3 * i + 2] / r);
        return true;
      },
    },
    opts,
  );

  const ball = makeBackdropBall(1, { color: '#d5dfeb', specular: '#ffffff', shininess: 25, opacity: 0.5 });
  ball.renderOrder = 6;
  const axisGeometry = new BufferGeometry();
  const L = 1.16;
  axisGeometry.setAttribute('position', new Float32BufferAttribute([-L, 0, 0, L, 0, 0, 0, -L, 0, 0, L, 0, 0, 0, -L, 0, 0, L], 3));
  const axes = new LineSegments(axisGeometry, new LineBasicMaterial({ color: '#5a6270', transparent: true, opacity: 0.55 }));
  axes.renderOrder = 5;
  plot.content.add(ball, axes);
  // The graticule and the labels are built in short tasks before the first frame (renderer.ts `defer`).
  plot.host.defer(() => {
    // Poles on the third kept coordinate (local z, world up): turn the graticule's y axis onto z.
    const graticule = makeGraticule({ radius: 1.001, color: '#6c7a8f', opacity: 0.3 });
    graticule.rotation.x = Math.PI / 2;
    graticule.renderOrder = 5;
    plot.content.add(graticule);
  });
  const arrows = createArrowLayer({ onTop: true });
  plot.content.add(arrows.group);
  let arrowSignature = '[]';

  let labels: Sprite[] = [];
  let labelled = '';
  /** The axis labels of the kept coordinates, each made in a step of its own (stale steps do nothing). */
  function setLabels(): void {
    const names = keptCoords(dropped);
    const key = names.join('');
    if (key === labelled) return;
    labelled = key;
    for (const s of labels) disposeObject(s);
    labels = [];
    names.forEach((name, k) =>
      plot.host.defer(() => {
        if (labelled !== key) return;
        const s = makeLabel(name, { size: 0.16, color: '#2b3340' });
        s.position.set(k === 0 ? 1.3 : 0, k === 1 ? 1.3 : 0, k === 2 ? 1.3 : 0);
        plot.content.add(s);
        labels.push(s);
        plot.invalidate();
      }, `label ${k}`),
    );
  }
  setLabels();

  const hit = new Vector3();
  return {
    ...plot.view,
    update(data) {
      const k = ['w', 'x', 'y', 'z'].indexOf(data?.dropped);
      if (k < 0) throw new RangeError(`sphere view: dropped must be one of w, x, y, z, not ${String(data?.dropped)}`);
      const previous = d;
      d = k;
      // Another coordinate left out: every curve is projected anew.
      if (k !== previous) plot.replace();
      try {
        plot.setData(data);
      } catch (e) {
        d = previous; // keep the last good picture
        if (k !== previous) plot.replace();
        throw e;
      }
      dropped = data.dropped;
      setLabels();
    },
    setCursor: plot.setCursor,
    setArrows(list) {
      // Called with every new curve (usually with none): unchanged arrows need no frame.
      const signature = JSON.stringify(list);
      if (signature === arrowSignature) return;
      arrowSignature = signature;
      arrows.set(list);
      plot.invalidate();
    },
    screenPositionOfArrowTip(i) {
      const t = arrows.tip(i);
      return t ? plot.clientOf(t[0], t[1], t[2]) : null;
    },
    pointOnPlane(clientX, clientY, point, normal) {
      const ray = plot.rayAt(clientX, clientY);
      if (!ray) return null;
      const n = new Vector3(normal[0], normal[1], normal[2]);
      const denom = n.dot(ray.direction);
      if (Math.abs(denom) < 1e-6) return null;
      const t = (n.dot(new Vector3(point[0], point[1], point[2])) - n.dot(ray.origin)) / denom;
      if (!(t > 0)) return null;
      ray.at(t, hit);
      return [hit.x, hit.y, hit.z];
    },
    dispose() {
      arrows.dispose();
      plot.view.dispose();
    },
    pointOnSphere(clientX, clientY, clampToRim = false) {
      const ray = plot.rayAt(clientX, clientY);
      if (!ray) return null;
      // |o + t·dir|² = 1 with |dir| = 1: t² + 2bt + c = 0.
      const b = ray.origin.dot(ray.direction);
      const c = ray.origin.lengthSq() - 1;
      const disc = b * b - c;
      if (disc >= 0) {
        const t = -b - Math.sqrt(disc);
        if (t > 0) {
          ray.at(t, hit);
          return [hit.x, hit.y, hit.z];
        }
      }
      if (!clampToRim) return null;
      ray.at(Math.max(0, -b), hit);
      const n = hit.length();
      return n > 1e-9 ? [hit.x / n, hit.y / n, hit.z / n] : null;
    },
  };
}
