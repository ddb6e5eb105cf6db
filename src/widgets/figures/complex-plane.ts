/**
 * `<quat-complex-plane>`: complex numbers turning the plane, the step before quaternions (report 3.3.1).
 * A unit complex number z = e^{iφ} = cos φ + i sin φ multiplies every point p of a small figure (the
 * letter R, moved off the origin); z·p is p turned by φ about 0 with its length kept. A second number
 * w = e^{iψ} turns z·p again, and w·(z·p) = (wz)·p: turning twice is one multiplication, by e^{i(φ+ψ)}.
 *
 * The complex number a + bi is computed as the quaternion [a, (b, 0, 0)] (the complex numbers are the
 * quaternions with no j and k part), so every product shown is the library's quaternion product `mul`.
 */
import { mul } from '../../lib/quat/algebra.ts';
import type { Quat } from '../../lib/quat/types.ts';
import { svgEl } from '../../charts/svg3d.ts';
import { letterROutline } from '../../scene/letter-r.ts';
import { deg, FigureElement, fixed, h, parseNumber, slider } from './base.ts';
import { complex, turnedBy, unitComplex } from './numbers.ts';

/** "0.825 + 0.565i" */
function ctext(q: Quat): string {
  const b = q[1];
  return `${fixed(q[0])} ${b < 0 && fixed(b) !== '0.000' ? '−' : '+'} ${fixed(Math.abs(b))}i`;
}

/** The plane's origin in the 560 × 400 view box, and pixels per unit. */
const CX = 280;
const CY = 200;
const SCALE = 95;

/** The figure's points: the letter R's outline, 1.1 tall, moved off the origin so that it visibly turns about it. */
const OFFSET: [number, number] = [1.25, 0.35];
const R = letterROutline(1.1, 8);
const RINGS = [R.outer, R.hole].map((ring) => ring.map(([x, y]) => complex(x + OFFSET[0], y + OFFSET[1])));
/** The point whose numbers are printed: the top of the R's stem. */
const P_INDEX = R.outer.length - 1;

export class QuatComplexPlaneElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['angle', 'second'];
  }

  #phi = 0.6;
  #psi = 0.9;
  #useSecond = false;
  #svg!: SVGSVGElement;
  #out!: HTMLDivElement;
  #phiSlider!: ReturnType<typeof slider>;
  #psiSlider!: ReturnType<typeof slider>;
  #second!: HTMLInputElement;
  #dragging = false;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('angle', (t, w) => parseNumber(t, w, -10, 10), e, (v) => (this.#phi = v));
    this.attr('second', (t, w) => parseNumber(t, w, -10, 10), e, (v) => ((this.#psi = v), (this.#useSecond = true)));
    if (!this.hasAttribute('second')) this.#useSecond = false;
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views');
    const cell = h('div', 'fig-view');
    this.#svg = svgEl('svg', { viewBox: '0 0 560 400', class: 'plane', role: 'img', 'aria-label': 'The complex plane: the letter R and its image under multiplication by z' });
    cell.append(this.#svg);
    views.append(cell);
    // Dragging z round the unit circle sets φ.
    this.#svg.addEventListener('pointerdown', (ev) => {
      if (!(ev.target instanceof SVGElement) || !ev.target.closest('.handle')) return;
      this.#dragging = true;
      this.#svg.setPointerCapture(ev.pointerId);
      ev.preventDefault();
    });
    this.#svg.addEventListener('pointermove', (ev) => {
      if (!this.#dragging) return;
      const r = this.#svg.getBoundingClientRect();
      const x = ((ev.clientX - r.left) / r.width) * 560 - CX;
      const y = CY - ((ev.clientY - r.top) / r.height) * 400;
      if (x === 0 && y === 0) return;
      this.#phi = Math.atan2(y, x);
      this.#phiSlider.set(this.#phi);
      this.render();
    });
    const stop = () => (this.#dragging = false);
    this.#svg.addEventListener('pointerup', stop);
    this.#svg.addEventListener('pointercancel', stop);

    const panel = h('div', 'fig-panel');
    this.#phiSlider = slider({ label: 'angle φ of z', min: -Math.PI, max: Math.PI, step: 0.01, value: this.#phi, format: deg, onInput: (v) => ((this.#phi = v), this.render()) });
    const row = h('label', 'fig-row');
    this.#second = h('input');
    this.#second.type = 'checkbox';
    this.#second.checked = this.#useSecond;
    this.#second.addEventListener('change', () => ((this.#useSecond = this.#second.checked), this.render()));
    row.append(this.#second, 'then multiply by a second number w = e^(iψ)');
    this.#psiSlider = slider({ label: 'angle ψ of w', min: -Math.PI, max: Math.PI, step: 0.01, value: this.#psi, format: deg, onInput: (v) => ((this.#psi = v), (this.#useSecond = true), (this.#second.checked = true), this.render()) });
    this.#out = h('div', 'readout');
    this.#out.setAttribute('aria-live', 'polite');
    panel.append(this.#phiSlider.root, row, this.#psiSlider.root, this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#phiSlider.set(this.#phi);
    this.#psiSlider.set(this.#psi);
    this.#second.checked = this.#useSecond;
  }

  /** The current numbers: z, w and the images of the printed point (for the read-out and the tests). */
  get state(): { z: Quat; w: Quat | null; p: Quat; zp: Quat; wzp: Quat | null; wz: Quat | null } {
    const z = unitComplex(this.#phi);
    const w = this.#useSecond ? unitComplex(this.#psi) : null;
    const p = RINGS[0][P_INDEX];
    const zp = mul(z, p);
    return { z, w, p, zp, wzp: w ? mul(w, zp) : null, wz: w ? mul(w, z) : null };
  }

  protected render(): void {
    const svg = this.#svg;
    if (!svg) return;
    svg.replaceChildren();
    const { z, w, p, zp, wzp, wz } = this.state;
    const S = SCALE;
    const X = (q: Quat) => CX + S * q[0];
    const Y = (q: Quat) => CY - S * q[1];
    const path = (rings: Quat[][]) => rings.map((ring) => `M${ring.map((q) => `${X(q).toFixed(1)} ${Y(q).toFixed(1)}`).join('L')}Z`).join('');
    const text = (x: number, y: number, s: string, fill: string, anchor = 'start') => {
      const t = svgEl('text', { x, y, class: 'label', fill, 'text-anchor': anchor }, svg);
      t.textContent = s;
    };
    // Axes and the unit circle.
    svgEl('line', { x1: 12, y1: CY, x2: 548, y2: CY, stroke: '#9aa3ae' }, svg);
    svgEl('line', { x1: CX, y1: 12, x2: CX, y2: 388, stroke: '#9aa3ae' }, svg);
    text(540, CY - 8, 'Re', '#5b6472', 'end');
    text(CX + 8, 24, 'Im', '#5b6472');
    svgEl('circle', { cx: CX, cy: CY, r: S, fill: 'none', stroke: '#c3c9d2', 'stroke-dasharray': '4 3' }, svg);
    // The figure, its image, and the image of the image.
    svgEl('path', { d: path(RINGS), fill: 'none', stroke: '#5b6472', 'stroke-width': 1.2, 'stroke-dasharray': '4 3', 'fill-rule': 'evenodd' }, svg);
    const turned = RINGS.map((ring) => ring.map((q) => mul(z, q)));
    svgEl('path', { d: path(turned), fill: '#e8743b', 'fill-opacity': w ? 0.35 : 0.85, stroke: '#1d232b', 'stroke-width': 0.8, 'fill-rule': 'evenodd' }, svg);
    if (w) {
      const twice = turned.map((ring) => ring.map((q) => mul(w, q)));
      svgEl('path', { d: path(twice), fill: '#3b6fb6', 'fill-opacity': 0.85, stroke: '#1d232b', 'stroke-width': 0.8, 'fill-rule': 'evenodd' }, svg);
    }
    // The point p and its images, joined to the origin: the angle turned is φ.
    const ray = (q: Quat, stroke: string, dash?: string) => svgEl('line', { x1: CX, y1: CY, x2: X(q), y2: Y(q), stroke, 'stroke-width': 1.4, ...(dash ? { 'stroke-dasharray': dash } : {}) }, svg);
    ray(p, '#5b6472', '3 3');
    ray(zp, '#b34d00');
    svgEl('circle', { cx: X(p), cy: Y(p), r: 4, fill: '#5b6472' }, svg);
    text(X(p) + 7, Y(p) - 6, 'p', '#3d4450');
    svgEl('circle', { cx: X(zp), cy: Y(zp), r: 4.5, fill: '#b34d00' }, svg);
    text(X(zp) + 7, Y(zp) - 6, 'z·p', '#b34d00');
    if (w && wzp) {
      ray(wzp, '#2a5a9e');
      svgEl('circle', { cx: X(wzp), cy: Y(wzp), r: 4.5, fill: '#2a5a9e' }, svg);
      text(X(wzp) + 7, Y(wzp) - 6, 'w·z·p', '#2a5a9e');
      svgEl('circle', { cx: X(w), cy: Y(w), r: 5, fill: '#2a5a9e', stroke: '#fff', 'stroke-width': 1.2 }, svg);
      text(X(w) + 8, Y(w) + 16, 'w', '#2a5a9e');
    }
    // z itself on the unit circle: the handle the reader drags.
    const handle = svgEl('circle', { cx: X(z), cy: Y(z), r: 8, fill: '#D55E00', stroke: '#fff', 'stroke-width': 2, class: 'handle' }, svg);
    handle.setAttribute('aria-hidden', 'true');
    text(X(z) + 10, Y(z) - 8, 'z', '#b34d00');
    svgEl('circle', { cx: X(complex(1, 0)), cy: Y(complex(1, 0)), r: 3, fill: '#1d232b' }, svg);
    text(X(complex(1, 0)) + 5, CY + 16, '1', '#1d232b');

    const len = (q: Quat) => Math.hypot(q[0], q[1]);
    const lines = [
      h('div', undefined, `z = e^(iφ) = cos φ + i sin φ = ${ctext(z)}   (|z| = ${fixed(len(z))})`),
      h('div', undefined, `p = ${ctext(p)} → z·p = ${ctext(zp)}: the same length ${fixed(len(p))} → ${fixed(len(zp))}, turned by ${deg(turnedBy(p, zp))}`),
    ];
    if (w && wzp && wz) {
      const direct = mul(wz, p);
      const diff = Math.max(Math.abs(direct[0] - wzp[0]), Math.abs(direct[1] - wzp[1]));
      lines.push(
        h('div', undefined, `w = ${ctext(w)} → w·(z·p) = ${ctext(wzp)}, turned by ${deg(turnedBy(p, wzp))} in all`),
        h('div', diff < 1e-12 ? 'ok' : 'warn', `wz = ${ctext(wz)} = e^(i·${deg(Math.atan2(wz[1], wz[0]))}), and (wz)·p = ${ctext(direct)}: turning twice is multiplying once (difference ${diff < 1e-16 ? '0' : diff.toExponential(1)}).`),
      );
    }
    this.#out.replaceChildren(...lines);
  }
}
