/** `<quat-power>`: log q as a vector in the tangent space at 1, exp wrapping it onto the great circle, and q^t = exp(t log q) (report 3.3.5). */
import { exp, log, pow } from '../../lib/quat/explog.ts';
import { fromAxisAngle } from '../../lib/quat/rotation.ts';
import type { Quat, Vec3 } from '../../lib/quat/types.ts';
import { createView3d, svgEl, type View3d } from '../../charts/svg3d.ts';
import { deg, drawLetter, FigureElement, fixed, h, parseAxis, parseNumber, quatText, slider } from './base.ts';

export class QuatPowerElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['axis', 'angle', 't'];
  }

  #axis: Vec3 = [0, 0, 1];
  #angle = 2.4;
  #t = 0.5;
  #plane!: SVGSVGElement;
  #view: View3d | undefined;
  #out!: HTMLDivElement;
  #tSlider!: ReturnType<typeof slider>;
  #aSlider!: ReturnType<typeof slider>;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('axis', parseAxis, e, (v) => (this.#axis = v));
    this.attr('angle', (t, w) => parseNumber(t, w, -10, 10), e, (v) => (this.#angle = v));
    this.attr('t', (t, w) => parseNumber(t, w, -3, 3), e, (v) => (this.#t = v));
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views');
    const c0 = h('div', 'fig-view');
    c0.append(h('p', 'fig-view-title', 'The plane of 1 and the axis: the tangent line at 1 and the great circle'));
    this.#plane = svgEl('svg', { viewBox: '0 0 360 300', class: 'plane', role: 'img', 'aria-label': 'log q on the tangent line at 1, qᵗ on the great circle' });
    c0.append(this.#plane);
    const c1 = h('div', 'fig-view');
    c1.append(h('p', 'fig-view-title', 'The R rotated by qᵗ (ghost: q)'));
    views.append(c0, c1);
    this.#view = createView3d(c1, { title: 'The letter R rotated by q to the power t', width: 320, height: 300, extent: 1.05, onOrbit: () => this.render() });
    const panel = h('div', 'fig-panel');
    this.#tSlider = slider({ label: 'exponent t', min: -3, max: 3, step: 0.01, value: this.#t, onInput: (v) => ((this.#t = v), this.render()) });
    this.#aSlider = slider({ label: 'rotation angle 2θ', min: -2 * Math.PI, max: 2 * Math.PI, step: 0.01, value: this.#angle, format: deg, onInput: (v) => ((this.#angle = v), this.render()) });
    this.#out = h('div', 'readout');
    panel.append(this.#tSlider.root, this.#aSlider.root, this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#tSlider.set(this.#t);
    this.#aSlider.set(this.#angle);
  }

  protected render(): void {
    const len = Math.hypot(...this.#axis);
    const n: Vec3 = [this.#axis[0] / len, this.#axis[1] / len, this.#axis[2] / len];
    const q: Quat = fromAxisAngle(n, this.#angle);
    const lq = log(q);
    const qt = pow(q, this.#t);
    const viaExp = exp([0, this.#t * lq[1], this.#t * lq[2], this.#t * lq[3]]);
    // Signed half angle of log q along n (log picks the angle in [0, π] about ±n).
    const s = lq[1] * n[0] + lq[2] * n[1] + lq[3] * n[2];
    const W = 360;
    const R = 100;
    const cx = 150;
    const cy = 150;
    const svg = this.#plane;
    svg.replaceChildren();
    svgEl('circle', { cx, cy, r: R, fill: '#fff', stroke: '#9aa3ae', 'stroke-width': 1.5 }, svg);
    svgEl('line', { x1: 20, y1: cy, x2: W - 10, y2: cy, stroke: '#c3c9d2' }, svg);
    // Tangent line at 1 = (R, 0): vertical through x = cx + R.
    svgEl('line', { x1: cx + R, y1: 10, x2: cx + R, y2: 290, stroke: '#56B4E9', 'stroke-width': 1.5, 'stroke-dasharray': '5 4' }, svg);
    const text = (x: number, y: number, t: string, fill = '#5b6472') => {
      const el = svgEl('text', { x, y, class: 'label', fill }, svg);
      el.textContent = t;
    };
    text(cx + R + 6, 286, 'tangent at 1', '#2a7fb0');
    text(W - 24, cy - 6, 'w');
    const clampY = (y: number) => Math.max(8, Math.min(292, y));
    // log q and t·log q as arrows along the tangent line (scaled with the circle: length θ/2).
    const arrow = (len: number, color: string, width: number) => {
      const y = clampY(cy - R * len);
      svgEl('line', { x1: cx + R, y1: cy, x2: cx + R, y2: y, stroke: color, 'stroke-width': width, 'stroke-linecap': 'round' }, svg);
      svgEl('circle', { cx: cx + R, cy: y, r: 4, fill: color }, svg);
    };
    arrow(s, '#0072B2', 5);
    arrow(this.#t * s, '#D55E00', 2.5);
    text(cx + R + 8, clampY(cy - R * s) + 4, 'log q', '#0072B2');
    text(cx + R + 8, clampY(cy - R * this.#t * s) + 16, 't log q', '#b34d00');
    // exp wraps the tangent line onto the circle: the point at height a goes to angle a.
    let d = `M${cx + R} ${cy}`;
    for (let i = 1; i <= 120; i++) {
      const a = (this.#t * s * i) / 120;
      d += `L${(cx + R * Math.cos(a)).toFixed(2)} ${(cy - R * Math.sin(a)).toFixed(2)}`;
    }
    svgEl('path', { d, fill: 'none', stroke: '#D55E00', 'stroke-width': 3, opacity: 0.55 }, svg);
    const pt = (a: number, color: string, label: string, dx: number, dy: number) => {
      const x = cx + R * Math.cos(a);
      const y = cy - R * Math.sin(a);
      svgEl('circle', { cx: x, cy: y, r: 6, fill: color, stroke: '#fff', 'stroke-width': 1.5 }, svg);
      text(x + dx, y + dy, label, color);
    };
    pt(0, '#5b6472', '1', -16, 18);
    pt(s, '#0072B2', 'q', -22, -8);
    pt(this.#t * s, '#D55E00', 'qᵗ', 8, -8);
    const v = this.#view;
    if (v) {
      v.begin();
      v.line([[-n[0] * 1.2, -n[1] * 1.2, -n[2] * 1.2], [n[0] * 1.2, n[1] * 1.2, n[2] * 1.2]], { stroke: '#1d232b', width: 1.2, dash: '5 4' });
      drawLetter(v, q, { opacity: 0.25 });
      drawLetter(v, qt);
      v.end();
    }
    const dev = Math.max(...qt.map((c, i) => Math.abs(c - viaExp[i])));
    this.#out.replaceChildren(
      h('div', undefined, `q = ${quatText(q)}, log q = ${quatText(lq)} (θ = ${fixed(Math.abs(s))} = ${deg(Math.abs(s))})`),
      h('div', undefined, `qᵗ = ${quatText(qt)}: the object turns ${deg(2 * this.#t * s)} about n (t = ${fixed(this.#t, 2)} of the full ${deg(2 * s)})`),
      h('div', 'ok', `pow(q, t) and exp(t log q) agree to ${dev < 1e-15 ? 'the last bit' : dev.toExponential(1)}.`),
    );
  }
}
