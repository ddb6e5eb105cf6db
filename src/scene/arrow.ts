/**
 * An arrow (a shaft and a cone) from an origin along a vector, in the coordinates of whatever group it
 * is added to: the views draw a key's prescribed angular velocity ω with it, on the rotating object
 * (ω itself, from the letter's centre) and on the sphere (the key's velocity ½ω·q, projected, from the
 * key). Drawing only: the widget computes where the arrow goes.
 */
import { ConeGeometry, CylinderGeometry, Group, Mesh, MeshPhongMaterial, Vector3 } from 'three';
import type { Vec3 } from '../lib/quat/types.ts';
import { disposeObject, makeLabel } from './parts.ts';

/** One arrow to draw: from `origin` to `origin + vector`, in the parent's coordinates. */
export interface ArrowData {
  readonly origin: Vec3;
  readonly vector: Vec3;
  /** CSS colour (default the key highlight's orange). */
  readonly color?: string;
  /** A short text at the tip, e.g. "ω₃". */
  readonly label?: string;
}

/** A set of arrows in one group: `set` replaces them, `tip(i)` gives the i-th tip, `dispose` frees them. */
export interface ArrowLayer {
  readonly group: Group;
  /** Draws these arrows (a vector shorter than 1e-9 draws nothing); throws RangeError on a non-finite one. */
  set(arrows: readonly ArrowData[]): void;
  /** Tip of arrow i in the parent's coordinates, or null. */
  tip(i: number): Vec3 | null;
  dispose(): void;
}

const UP = new Vector3(0, 1, 0);

/** Creates an arrow layer; `thickness` scales shaft and head to the view (the sphere's radius is 1, the letter's about 1). */
export function createArrowLayer(opts: { thickness?: number; onTop?: boolean } = {}): ArrowLayer {
  const th = opts.thickness ?? 1;
  const group = new Group();
  // Unit-length shaft along +y (scaled per arrow); a head of fixed size.
  const shaft = new CylinderGeometry(0.012 * th, 0.012 * th, 1, 10);
  shaft.translate(0, 0.5, 0);
  const headLength = 0.09 * th;
  const head = new ConeGeometry(0.035 * th, headLength, 14);
  head.translate(0, -headLength / 2, 0);
  const materials = new Map<string, MeshPhongMaterial>();
  const material = (color: string) => {
    let m = materials.get(color);
    if (!m) {
      m = new MeshPhongMaterial({ color, shininess: 50, depthTest: !opts.onTop, transparent: !!opts.onTop });
      materials.set(color, m);
    }
    return m;
  };
  let tips: (Vec3 | null)[] = [];
  const dir = new Vector3();

  function set(arrows: readonly ArrowData[]): void {
    arrows.forEach((a, i) => {
      if (![...a.origin, ...a.vector].every(Number.isFinite)) throw new RangeError(`arrow ${i}: origin and vector must be finite`);
    });
    for (const c of [...group.children]) {
      // Labels own their texture and material; the shared geometries and materials stay.
      c.traverse((o) => {
        if (o.type === 'Sprite') disposeObject(o);
      });
      c.removeFromParent();
    }
    tips = arrows.map((a) => {
      const len = Math.hypot(...a.vector);
      if (len < 1e-9) return null;
      const m = material(a.color ?? '#ffb000');
      const g = new Group();
      // A short arrow gets a smaller head, so it still reads as an arrow and not as a cone.
      const k = Math.min(1, (0.45 * len) / headLength);
      const s = new Mesh(shaft, m);
      s.scale.set(1, Math.max(1e-6, len - k * headLength), 1);
      const hd = new Mesh(head, m);
      hd.scale.setScalar(k);
      hd.position.set(0, len, 0);
      g.add(s, hd);
      if (opts.onTop) g.traverse((o) => (o.renderOrder = 9));
      if (a.label) {
        const l = makeLabel(a.label, { size: 0.13 * th, color: a.color ?? '#a05a00' });
        l.position.set(0, len + 0.12 * th, 0);
        g.add(l);
      }
      dir.set(a.vector[0] / len, a.vector[1] / len, a.vector[2] / len);
      g.quaternion.setFromUnitVectors(UP, dir);
      g.position.set(a.origin[0], a.origin[1], a.origin[2]);
      group.add(g);
      return [a.origin[0] + a.vector[0], a.origin[1] + a.vector[1], a.origin[2] + a.vector[2]] as Vec3;
    });
  }

  return {
    group,
    set,
    tip: (i) => tips[i] ?? null,
    dispose() {
      set([]);
      shaft.dispose();
      head.dispose();
      for (const m of materials.values()) m.dispose();
      materials.clear();
      group.removeFromParent();
    },
  };
}
