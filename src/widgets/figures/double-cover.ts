/** `<quat-double-cover>`: q and −q (report prop. 14 and section 3.4): opposite points of the sphere, one rotation of the object. */
import { negate } from '../../lib/quat/algebra.ts';
import { fromAxisAngle, rotate } from '../../lib/quat/rotation.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import { createView3d, svgEl, type View3d } from '../../charts/svg3d.ts';
import { deg, drawFrame, drawLetter, FigureElement, h, parseAxis, parseNumber, quatText, slider } from './base.ts';

export class QuatDoubleCoverElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['axis', 'angle'];
  }

  #axis: Vec3 = [0, 1, 0];
  #angle = 2;
  #circle!: SVGSVGElement;
  #views: View3d[] = [];
  #out!: HTMLDivElement;
  #slider!: ReturnType<typeof slider>;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('axis', parseAxis, e, (v) => (this.#axis = v));
    this.attr('angle', (t, w) => parseNumber(t, w, -10, 10), e, (v) => (this.#angle = v));
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views compact');
    const c0 = h('div', 'fig-view');
    c0.append(h('p', 'fig-view-title', 'The great circle through 1, q and −q'));
    this.#circle = svgEl('svg', { viewBox: '0 0 320 300', class: 'plane', role: 'img', 'aria-label': 'q and −q on the great circle of the quaternion sphere through 1 and the axis' });
    c0.append(this.#circle);
    const c1 = h('div', 'fig-view');
    c1.append(h('p', 'fig-view-title', 'The R rotated by q'));
    const c2 = h('div', 'fig-view');
    c2.append(h('p', 'fig-view-title', 'The R rotated by −q'));
    views.append(c0, c1, c2);
    this.#views = [c1, c2].map((c, i) => createView3d(c, { title: `The letter R rotated by ${i ? '−q' : 'q'}`, width: 300, height: 260, extent: 1.05, onOrbit: () => this.render() }));
    const panel = h('div', 'fig-panel');
    this.#slider = slider({ label: 'rotation angle 2θ', min: 0, max: 4 * Math.PI, step: 0.01, value: this.#angle, format: deg, onInput: (v) => ((this.#angle = v), this.render()) });
    this.#out = h('div', 'readout');
    panel.append(this.#slider.root, this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#slider.set(this.#angle);
  }

  protected render(): void {
    const n = this.#axis;
    const len = Math.hypot(...n);
    const u: Vec3 = [n[0] / len, n[1] / len, n[2] / len];
    const q: Quat = fromAxisAngle(u, this.#angle);
    const mq = negate(q);
    // The plane of 1 and [0, n]: q = cos(θ/2)·1 + sin(θ/2)·[0, n]. Horizontal w, vertical the n part.
    const W = 320;
    const H = 300;
    const R = 112;
    const cx = W / 2;
    const cy = H / 2 + 4;
    const svg = this.#circle;
    svg.replaceChildren();
    svgEl('title', {}, svg).textContent = 'q and −q on the great circle';
    svgEl('circle', { cx, cy, r: R, fill: '#fff', stroke: '#9aa3ae', 'stroke-width': 1.5 }, svg);
    svgEl('line', { x1: cx - R - 16, y1: cy, x2: cx + R + 16, y2: cy, stroke: '#c3c9d2' }, svg);
    svgEl('line', { x1: cx, y1: cy - R - 16, x2: cx, y2: cy + R + 16, stroke: '#c3c9d2' }, svg);
    const tw = svgEl('text', { x: cx + R + 4, y: cy - 6, class: 'label', fill: '#5b6472' }, svg);
    tw.textContent = 'w';
    const tn = svgEl('text', { x: cx + 6, y: cy - R - 6, class: 'label', fill: '#5b6472' }, svg);
    tn.textContent = 'along [0, n]';
    const half = this.#angle / 2;
    // The path q has travelled since θ = 0: half the angle of the object's turn.
    let d = `M${cx + R} ${cy}`;
    for (let i = 1; i <= 90; i++) {
      const a = (half * i) / 90;
      d += `L${(cx + R * Math.cos(a)).toFixed(2)} ${(cy - R * Math.sin(a)).toFixed(2)}`;
    }
    svgEl('path', { d, fill: 'none', stroke: '#0072B2', 'stroke-width': 3, opacity: 0.5 }, svg);
    const pt = (a: number, color: string, label: string, dy: number) => {
      const x = cx + R * Math.cos(a);
      const y = cy - R * Math.sin(a);
      svgEl('circle', { cx: x, cy: y, r: 6, fill: color, stroke: '#fff', 'stroke-width': 1.5 }, svg);
      const t = svgEl('text', { x: x + 9, y: y + dy, class: 'label', fill: color }, svg);
      t.textContent = label;
    };
    svgEl('line', { x1: cx + R * Math.cos(half), y1: cy - R * Math.sin(half), x2: cx - R * Math.cos(half), y2: cy + R * Math.sin(half), stroke: '#5b6472', 'stroke-dasharray': '4 4' }, svg);
    pt(0, '#5b6472', '1', 16);
    pt(half, '#0072B2', 'q', -6);
    pt(half + Math.PI, '#D55E00', '−q', 16);
    for (const [i, v] of this.#views.entries()) {
      const rot = i ? mq : q;
      v.begin();
      v.line([[0, 0, 0], [u[0] * 1.2, u[1] * 1.2, u[2] * 1.2]], { stroke: '#1d232b', width: 1.2, dash: '5 4' });
      drawFrame(v, rot, 0.9, { opacity: 0.9 });
      drawLetter(v, rot);
      v.end();
    }
    const e: Vec3 = [0.3, -0.2, 0.9];
    const a = rotate(q, e);
    const b = rotate(mq, e);
    const dev = Math.max(...a.map((c, i) => Math.abs(c - b[i])));
    this.#out.replaceChildren(
      h('div', undefined, `2θ = ${deg(this.#angle)}: q = [cos θ, sin θ n] = ${quatText(q)}, −q = ${quatText(mq)}`),
      h('div', undefined, `On the sphere q has moved through θ = ${deg(half)} from 1; the object has turned through 2θ.`),
      h('div', 'ok', `q r q* and (−q) r (−q)* agree to ${dev === 0 ? 'the last bit' : dev.toExponential(1)}: the two signs flip twice and cancel.`),
    );
  }
}
