/**
 * A small SVG view of a 3-D scene for the chapter figures that draw a few vectors, rings and letters:
 * orthographic projection under a camera the reader orbits by dragging (or with the arrow keys), items
 * painted back to front. It needs no WebGL context, so a page may hold any number of these figures.
 *
 * World axes: x, y horizontal, z up (right-handed). Each picture is drawn between `begin()` and `end()`.
 */
import type { Vec3 } from '../lib/quat/types.ts';

export const SVG_NS = 'http://www.w3.org/2000/svg';

/** Creates an SVG element with attributes (values set with setAttribute, never parsed as markup). */
export function svgEl<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number> = {}, parent?: Element): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag) as SVGElementTagNameMap[K];
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  parent?.appendChild(el);
  return el;
}

export interface Style {
  readonly stroke?: string;
  readonly fill?: string;
  readonly width?: number;
  readonly dash?: string;
  readonly opacity?: number;
  /** Text size for labels, px of the view box. */
  readonly size?: number;
  readonly className?: string;
}

export interface View3dOptions {
  /** Width and height of the view box. */
  readonly width?: number;
  readonly height?: number;
  /** World radius that fits the smaller side. */
  readonly extent?: number;
  /** Initial camera: azimuth and elevation, radians. */
  readonly yaw?: number;
  readonly pitch?: number;
  /** Accessible name of the picture. */
  readonly title: string;
  /** Called after the reader orbits the camera; redraw there. */
  readonly onOrbit?: () => void;
}

export interface View3d {
  readonly svg: SVGSVGElement;
  /** Screen x, y (view box units) and depth (larger is nearer the viewer) of a world point. */
  project(p: Vec3): [number, number, number];
  begin(): void;
  line(points: readonly Vec3[], style: Style, opts?: { closed?: boolean; split?: number }): void;
  polygon(points: readonly Vec3[], style: Style): void;
  /** A filled region bounded by several closed rings (holes by the even-odd rule). */
  shape(rings: readonly (readonly Vec3[])[], style: Style): void;
  arrow(from: Vec3, to: Vec3, style: Style): void;
  dot(p: Vec3, r: number, style: Style): void;
  label(p: Vec3, text: string, style: Style, dx?: number, dy?: number): void;
  end(): void;
  dispose(): void;
}

interface Item {
  readonly depth: number;
  readonly el: SVGElement;
}

const fmt = (v: number) => (Math.round(v * 100) / 100).toString();

function styleAttrs(s: Style, fillDefault = 'none'): Record<string, string | number> {
  const a: Record<string, string | number> = { fill: s.fill ?? fillDefault };
  if (s.stroke) a.stroke = s.stroke;
  if (s.width !== undefined) a['stroke-width'] = s.width;
  if (s.dash) a['stroke-dasharray'] = s.dash;
  if (s.opacity !== undefined) a.opacity = s.opacity;
  if (s.className) a.class = s.className;
  a['stroke-linecap'] = 'round';
  a['stroke-linejoin'] = 'round';
  return a;
}

/** A 3-D view drawn into a new `<svg>` appended to `host`. */
export function createView3d(host: HTMLElement, opts: View3dOptions): View3d {
  const W = opts.width ?? 420;
  const H = opts.height ?? 320;
  const scale = (Math.min(W, H) / 2 - 14) / (opts.extent ?? 1.3);
  let yaw = opts.yaw ?? 0.55;
  let pitch = opts.pitch ?? 0.38;
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, class: 'view3d', role: 'img', tabindex: 0, 'aria-label': `${opts.title}. Drag or use the arrow keys to turn the view.` });
  svgEl('title', {}, svg).textContent = opts.title;
  const layer = svgEl('g', {}, svg);
  host.appendChild(svg);
  let items: Item[] = [];
  // Camera basis: r (screen right), u (screen up), f (towards the viewer).
  let r: Vec3 = [0, 0, 0];
  let u: Vec3 = [0, 0, 0];
  let f: Vec3 = [0, 0, 0];
  const setCamera = () => {
    const cp = Math.cos(pitch);
    f = [cp * Math.cos(yaw), cp * Math.sin(yaw), Math.sin(pitch)];
    r = [-Math.sin(yaw), Math.cos(yaw), 0];
    u = [f[1] * r[2] - f[2] * r[1], f[2] * r[0] - f[0] * r[2], f[0] * r[1] - f[1] * r[0]];
  };
  setCamera();

  const project = (p: Vec3): [number, number, number] => [
    W / 2 + scale * (p[0] * r[0] + p[1] * r[1] + p[2] * r[2]),
    H / 2 - scale * (p[0] * u[0] + p[1] * u[1] + p[2] * u[2]),
    p[0] * f[0] + p[1] * f[1] + p[2] * f[2],
  ];
  const pathOf = (pts: readonly Vec3[], closed: boolean) => {
    let d = '';
    pts.forEach((p, i) => {
      const [x, y] = project(p);
      d += `${i ? 'L' : 'M'}${fmt(x)} ${fmt(y)}`;
    });
    return closed ? d + 'Z' : d;
  };
  const mean = (pts: readonly Vec3[]) => pts.reduce((s, p) => s + project(p)[2], 0) / Math.max(1, pts.length);

  const orbit = (dyaw: number, dpitch: number) => {
    yaw -= dyaw;
    pitch = Math.max(-1.45, Math.min(1.45, pitch + dpitch));
    setCamera();
    opts.onOrbit?.();
  };
  let drag: { id: number; x: number; y: number } | undefined;
  const down = (e: PointerEvent) => {
    if (e.button !== 0) return;
    drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
    svg.setPointerCapture?.(e.pointerId);
    svg.classList.add('dragging');
  };
  const move = (e: PointerEvent) => {
    if (!drag || e.pointerId !== drag.id) return;
    const k = 3 / Math.max(200, svg.getBoundingClientRect().width);
    orbit((e.clientX - drag.x) * k, (e.clientY - drag.y) * k);
    drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
  };
  const up = (e: PointerEvent) => {
    if (drag && e.pointerId === drag.id) drag = undefined;
    svg.classList.remove('dragging');
  };
  const key = (e: KeyboardEvent) => {
    const step = 0.12;
    const d: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
    const m = d[e.key];
    if (!m) return;
    e.preventDefault();
    orbit(m[0], m[1]);
  };
  svg.addEventListener('pointerdown', down);
  svg.addEventListener('pointermove', move);
  svg.addEventListener('pointerup', up);
  svg.addEventListener('pointercancel', up);
  svg.addEventListener('keydown', key);

  return {
    svg,
    project,
    begin() {
      items = [];
    },
    line(points, style, o = {}) {
      const split = o.split ?? 0;
      if (split > 1 && points.length > split) {
        const pts = o.closed ? [...points, points[0]] : points;
        for (let i = 0; i < pts.length - 1; i += split) {
          const chunk = pts.slice(i, Math.min(pts.length, i + split + 1));
          items.push({ depth: mean(chunk), el: svgEl('path', { d: pathOf(chunk, false), ...styleAttrs(style) }) });
        }
        return;
      }
      items.push({ depth: mean(points), el: svgEl('path', { d: pathOf(points, !!o.closed), ...styleAttrs(style) }) });
    },
    polygon(points, style) {
      items.push({ depth: mean(points), el: svgEl('path', { d: pathOf(points, true), ...styleAttrs(style, style.fill ?? 'none') }) });
    },
    shape(rings, style) {
      const d = rings.map((ring) => pathOf(ring, true)).join('');
      items.push({ depth: mean(rings.flat()), el: svgEl('path', { d, 'fill-rule': 'evenodd', ...styleAttrs(style, style.fill ?? 'none') }) });
    },
    arrow(from, to, style) {
      const [x0, y0, d0] = project(from);
      const [x1, y1, d1] = project(to);
      const g = svgEl('g', styleAttrs(style));
      const len = Math.hypot(x1 - x0, y1 - y0);
      svgEl('path', { d: `M${fmt(x0)} ${fmt(y0)}L${fmt(x1)} ${fmt(y1)}` }, g);
      if (len > 2) {
        const ux = (x1 - x0) / len;
        const uy = (y1 - y0) / len;
        const hl = Math.min(10, len * 0.4);
        const hw = hl * 0.5;
        const bx = x1 - ux * hl;
        const by = y1 - uy * hl;
        svgEl('path', { d: `M${fmt(x1)} ${fmt(y1)}L${fmt(bx - uy * hw)} ${fmt(by + ux * hw)}L${fmt(bx + uy * hw)} ${fmt(by - ux * hw)}Z`, fill: style.stroke ?? 'currentColor', stroke: 'none' }, g);
      }
      items.push({ depth: (d0 + d1) / 2 + 1e-3, el: g });
    },
    dot(p, rad, style) {
      const [x, y, d] = project(p);
      items.push({ depth: d + 2e-3, el: svgEl('circle', { cx: fmt(x), cy: fmt(y), r: rad, ...styleAttrs(style, style.fill ?? style.stroke ?? '#000') }) });
    },
    label(p, text, style, dx = 6, dy = -6) {
      const [x, y] = project(p);
      const t = svgEl('text', { x: fmt(x + dx), y: fmt(y + dy), class: style.className ?? 'label', fill: style.fill ?? style.stroke ?? 'currentColor', 'font-size': style.size ?? 13 });
      t.textContent = text;
      items.push({ depth: 1e9, el: t });
    },
    end() {
      items.sort((a, b) => a.depth - b.depth);
      layer.replaceChildren(...items.map((i) => i.el));
    },
    dispose() {
      svg.removeEventListener('pointerdown', down);
      svg.removeEventListener('pointermove', move);
      svg.removeEventListener('pointerup', up);
      svg.removeEventListener('pointercancel', up);
      svg.removeEventListener('keydown', key);
      svg.remove();
    },
  };
}

/** Points of a circle of radius `radius` about the origin in the plane spanned by unit vectors a, b. */
export function circlePoints(a: Vec3, b: Vec3, radius: number, steps = 64): Vec3[] {
  const out: Vec3[] = [];
  for (let i = 0; i < steps; i++) {
    const t = (2 * Math.PI * i) / steps;
    const c = radius * Math.cos(t);
    const s = radius * Math.sin(t);
    out.push([a[0] * c + b[0] * s, a[1] * c + b[1] * s, a[2] * c + b[2] * s]);
  }
  return out;
}

/** The three world axes as faint lines with labels. */
export function drawAxes(view: View3d, length = 1.15): void {
  const names = ['x', 'y', 'z'];
  for (let i = 0; i < 3; i++) {
    const e: [number, number, number] = [0, 0, 0];
    e[i] = length;
    const n: [number, number, number] = [0, 0, 0];
    n[i] = -length * 0.35;
    view.line([n, e], { stroke: '#9aa3ae', width: 1 });
    view.label(e, names[i], { fill: '#6b7480', size: 12 }, 4, 4);
  }
}
