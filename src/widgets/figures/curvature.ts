/**
 * `<quat-curvature>`: a curve on the quaternion sphere with its second derivative at a chosen frame split
 * into the part along the position (γ″_o, what any curve on the sphere needs to stay on it) and the part in
 * the tangent space (γ″_t, the tangential curvature of definition 20, report eqs. 6.25–6.26), plotted
 * along the curve.
 */
import { curvature } from '../../lib/analysis/curvature.ts';
import { computeCurve, type Method } from '../../lib/methods.ts';
import { getPreset } from '../../lib/presets/index.ts';
import { METHODS } from '../../lib/methods.ts';
import type { Vec3 } from '../../lib/quat/types.ts';
import { svgEl, type View3d } from '../../charts/svg3d.ts';
import { methodColor, methodLabel } from '../../charts/palette.ts';
import { FigureElement, fixed, h, slider } from './base.ts';
import { drawSphere, projectQuat, quietestCoordinate, readCurveAttributes, type CurveInput } from './curves.ts';
import { parseMethods } from '../url-state.ts';

export class QuatCurvatureElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['preset', 'keys', 'methods'];
  }

  #input: CurveInput = { keys: getPreset('softcurve').keys.slice(), frames: 550, ck: 1 };
  #method: Method = 'squad';
  #frame = 100;
  #view: View3d | undefined;
  #plot!: SVGSVGElement;
  #slider!: ReturnType<typeof slider>;
  #out!: HTMLDivElement;
  #curve: { frames: Float64Array; keyIndices: Int32Array; kappa: Float64Array } | undefined;

  protected readAttributes(): string[] {
    const e: string[] = [];
    readCurveAttributes(this, this.#input, e);
    this.attr('methods', (t) => parseMethods(t, METHODS) as Method[], e, (m) => (this.#method = m[0]));
    this.#curve = undefined;
    return e;
  }

  protected build(): void {
    const { views, cell, view } = this.singleView({ title: 'A curve on the sphere with its second derivative split in two', extent: 1.2 });
    this.#view = view;
    this.#plot = svgEl('svg', { viewBox: '0 0 560 110', class: 'plane', role: 'img', 'aria-label': 'Tangential curvature along the curve' });
    cell.append(this.#plot);
    const panel = h('div', 'fig-panel');
    this.#slider = slider({ label: 'frame i', min: 1, max: this.#input.frames - 2, step: 1, value: this.#frame, format: (v) => String(v), onInput: (v) => ((this.#frame = v), this.render()) });
    this.#out = h('div', 'readout');
    panel.append(this.#slider.root, this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#slider.input.max = String(this.#input.frames - 2);
  }

  protected render(): void {
    const v = this.#view;
    if (!v) return;
    if (!this.#curve) {
      try {
        const r = computeCurve(this.#method, this.#input.keys, this.#input.frames);
        this.#curve = { frames: r.curve.frames, keyIndices: r.curve.keyIndices, kappa: curvature(r.curve.frames) };
      } catch (e) {
        this.showErrors([(e as Error).message]);
        return;
      }
    }
    const { frames, keyIndices, kappa } = this.#curve;
    const n = frames.length / 4;
    const i = Math.max(1, Math.min(n - 2, this.#frame));
    // Derivatives per unit parameter over the whole curve (parameter step 1/(N−1)).
    const hStep = 1 / (n - 1);
    const q = [0, 1, 2, 3].map((c) => frames[4 * i + c]);
    const d1 = [0, 1, 2, 3].map((c) => (frames[4 * (i + 1) + c] - frames[4 * (i - 1) + c]) / (2 * hStep));
    const d2 = [0, 1, 2, 3].map((c) => (frames[4 * (i + 1) + c] - 2 * q[c] + frames[4 * (i - 1) + c]) / (hStep * hStep));
    const along = d2.reduce((s, x, c) => s + x * q[c], 0);
    const normal = q.map((x) => along * x);
    const tangential = d2.map((x, c) => x - normal[c]);
    const dropped = quietestCoordinate([frames]);
    const P = (p: ArrayLike<number>, o = 0) => projectQuat(p, dropped, o);
    const color = methodColor(this.#method);
    // γ″ drawn 0.9 long (its two parts to the same scale), γ′ 0.35: long enough that the labels, set a
    // little beyond each tip, do not pile up on the point.
    const scale = 0.9 / Math.max(1e-9, Math.hypot(...d2));
    v.begin();
    drawSphere(v, dropped);
    const pts: Vec3[] = [];
    for (let k = 0; k < frames.length; k += 4) pts.push(P(frames, k));
    v.line(pts, { stroke: color, width: 2.5 }, { split: 8 });
    for (const k of keyIndices) v.dot(pts[k], 4, { fill: '#fff', stroke: '#1d232b', width: 1.5 });
    const here = P(q);
    const tip = (d: number[], s: number) => P(q.map((x, c) => x + s * d[c]));
    const s1 = 0.35 / Math.max(1e-9, Math.hypot(...d1));
    v.arrow(here, tip(d1, s1), { stroke: '#1d232b', width: 2 });
    v.label(tip(d1, 1.15 * s1), 'γ′', { fill: '#1d232b' });
    v.arrow(here, tip(normal, scale), { stroke: '#7A7A7A', width: 3 });
    v.label(tip(normal, 1.15 * scale), 'γ″ₒ', { fill: '#5b6472' });
    v.arrow(here, tip(tangential, scale), { stroke: '#D55E00', width: 3 });
    v.label(tip(tangential, 1.15 * scale), 'γ″ₜ', { fill: '#b34d00' });
    v.dot(here, 5, { fill: '#1d232b' });
    v.end();
    // The plot of ‖κ̃‖ (per frame step, eq. 6.25 with l = 1) with the chosen frame marked.
    const svg = this.#plot;
    svg.replaceChildren();
    const kmax = Math.max(...kappa) || 1;
    const x = (k: number) => 40 + (510 * k) / (n - 1);
    const y = (val: number) => 96 - (78 * val) / kmax;
    let d = '';
    kappa.forEach((val, j) => (d += `${j ? 'L' : 'M'}${x(j + 1).toFixed(1)} ${y(val).toFixed(1)}`));
    svgEl('line', { x1: 40, y1: 96, x2: 550, y2: 96, stroke: '#c3c9d2' }, svg);
    svgEl('path', { d, fill: 'none', stroke: color, 'stroke-width': 2 }, svg);
    for (const k of keyIndices) svgEl('line', { x1: x(k), y1: 92, x2: x(k), y2: 100, stroke: '#1d232b' }, svg);
    svgEl('line', { x1: x(i), y1: 12, x2: x(i), y2: 100, stroke: '#1d232b', 'stroke-dasharray': '3 3' }, svg);
    const t = svgEl('text', { x: 40, y: 11, fill: '#5b6472', 'font-size': 11 }, svg);
    t.textContent = `‖κ̃(qᵢ)‖ along ${methodLabel(this.#method)} (6.25), largest ${kmax.toExponential(2)}; ticks: key frames`;
    const nt = Math.hypot(...tangential);
    const no = Math.hypot(...normal);
    this.#out.replaceChildren(
      h('div', undefined, `Frame ${i} of ${n}: ‖γ″ₒ‖ = ${fixed(no, 2)} (along −γ: it equals ‖γ′‖² = ${fixed(d1.reduce((s, c) => s + c * c, 0), 2)} for a curve on the sphere), ‖γ″ₜ‖ = ${fixed(nt, 2)}.`),
      h('div', undefined, `On a great arc γ″ₜ vanishes; the energy (6.23) adds up ‖γ″ₜ‖² over the frames, so it measures only the bending within the sphere.`),
    );
  }
}
