/**
 * `<quat-plane-curves>`: the planar pictures of report 6.2 (figures 6.9, 6.10, 6.12, 6.13) with draggable
 * points: a polyline against smooth cubic pieces, a Bézier piece and its auxiliary points, the continuity
 * classes C⁻¹…C², and the spline as the curve of least bending energy through pegs.
 */
import { svgEl } from '../../charts/svg3d.ts';
import { FigureElement, fixed, h, parseChoice } from './base.ts';
import { add, bending, catmullRom, curvatureAt, mul, naturalSpline, sub, wattBezier, type Cubic, type P } from '../../lib/analysis/plane.ts';

/** SVG path data of cubic Bézier pieces (one M, then a C per piece). */
function pathOf(cubics: readonly Cubic[]): string {
  return cubics.map((c, i) => `${i ? '' : `M${c[0][0].toFixed(1)} ${c[0][1].toFixed(1)}`}C${c[1].map((v) => v.toFixed(1)).join(' ')} ${c[2].map((v) => v.toFixed(1)).join(' ')} ${c[3].map((v) => v.toFixed(1)).join(' ')}`).join('');
}

type Kind = 'polyline' | 'bezier' | 'continuity' | 'spline';
const KINDS: readonly Kind[] = ['polyline', 'bezier', 'continuity', 'spline'];

const W = 560;
const H = 280;

const INITIAL: Record<Kind, P[]> = {
  polyline: [[60, 220], [170, 80], [290, 200], [400, 70], [500, 190]],
  // P1, B1, A2, P2, B2, A3, P3
  bezier: [[70, 220], [150, 60], [260, 60], [300, 170], [340, 250], [460, 230], [500, 100]],
  continuity: [[80, 200], [280, 90], [480, 200]],
  spline: [[50, 200], [140, 120], [230, 210], [330, 90], [420, 180], [510, 110]],
};

export class QuatPlaneCurvesElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['kind'];
  }

  #kind: Kind = 'polyline';
  #pts: P[] = INITIAL.polyline.map((p) => [...p] as P);
  #mode = 3;
  #smooth = true;
  #svg!: SVGSVGElement;
  #plot!: SVGSVGElement;
  #out!: HTMLDivElement;
  #controls!: HTMLDivElement;

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('kind', (t, w) => parseChoice(t, KINDS, w), e, (v) => {
      this.#kind = v;
      this.#pts = INITIAL[v].map((p) => [...p] as P);
    });
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views');
    const cell = h('div', 'fig-view');
    this.#svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, class: 'plane', role: 'group', 'aria-label': 'Planar curve; drag the points, or focus one and use the arrow keys' });
    this.#plot = svgEl('svg', { viewBox: `0 0 ${W} 96`, class: 'plane', role: 'img', 'aria-label': 'Curvature along the curve' });
    cell.append(this.#svg, this.#plot);
    views.append(cell);
    const panel = h('div', 'fig-panel');
    this.#controls = h('div', 'fig-row');
    this.#out = h('div', 'readout');
    panel.append(this.#controls, this.#out);
    this.frame.append(views, panel);
    this.buildControls();
  }

  protected override onAttributes(): void {
    this.buildControls();
  }

  private buildControls(): void {
    const c = this.#controls;
    c.replaceChildren();
    if (this.#kind === 'continuity') {
      const seg = h('div', 'seg');
      seg.setAttribute('role', 'group');
      seg.setAttribute('aria-label', 'Continuity class');
      ['(a) not continuous', '(b) C⁰, a corner', '(c) C¹', '(d) C²'].forEach((t, i) => {
        const b = h('button', undefined, t);
        b.type = 'button';
        b.setAttribute('aria-pressed', String(i === this.#mode));
        b.addEventListener('click', () => {
          this.#mode = i;
          seg.querySelectorAll('button').forEach((x, j) => x.setAttribute('aria-pressed', String(j === i)));
          this.render();
        });
        seg.append(b);
      });
      c.append(seg);
    } else if (this.#kind === 'bezier') {
      const l = h('label');
      const box = h('input');
      box.type = 'checkbox';
      box.checked = this.#smooth;
      box.addEventListener('change', () => ((this.#smooth = box.checked), this.render()));
      l.append(box, 'keep A₂, P₂, B₂ on one line (B₂ − P₂ = P₂ − A₂)');
      c.append(l);
    }
    const reset = h('button', undefined, 'Reset points');
    reset.type = 'button';
    reset.addEventListener('click', () => ((this.#pts = INITIAL[this.#kind].map((p) => [...p] as P)), this.render()));
    c.append(reset);
  }

  /** The curve's cubic pieces and which points are draggable handles (others are derived). */
  private pieces(): { curves: Cubic[][]; colors: string[]; labels: string[]; derived?: number } {
    const p = this.#pts;
    switch (this.#kind) {
      case 'polyline':
        return {
          curves: [p.slice(0, -1).map((a, i) => [a, add(a, mul(sub(p[i + 1], a), 1 / 3)), add(a, mul(sub(p[i + 1], a), 2 / 3)), p[i + 1]] as Cubic), catmullRom(p)],
          colors: ['#56B4E9', '#D55E00'],
          labels: ['polyline: corners at the points', 'cubic pieces: smooth through the same points'],
        };
      case 'bezier': {
        if (this.#smooth) p[4] = add(p[3], sub(p[3], p[2]));
        return {
          curves: [[wattBezier(p[0], p[3], p[1], p[2]), wattBezier(p[3], p[6], p[4], p[5])], [[p[0], p[1], p[2], p[3]], [p[3], p[4], p[5], p[6]]]],
          colors: ['#D55E00', '#0072B2'],
          labels: ['dashed, the three-lerp form lin(lin(P₁, P₂), lin(B₁, A₂), 2h(1−h))', 'solid, the cubic Bézier curve with control polygon P₁ B₁ A₂ P₂ (then P₂ B₂ A₃ P₃)'],
          derived: this.#smooth ? 4 : undefined,
        };
      }
      case 'continuity': {
        const [a, b, c] = p;
        const nat = naturalSpline(p);
        let curves: Cubic[];
        if (this.#mode === 0) {
          const shift: P = [0, 36];
          curves = [nat[0], nat[1].map((q) => add(q, shift)) as Cubic];
        } else if (this.#mode === 1) {
          const ab = sub(b, a);
          const bc = sub(c, b);
          const bend: P = [-ab[1] * 0.25, ab[0] * 0.25];
          const bend2: P = [-bc[1] * 0.25, bc[0] * 0.25];
          curves = [[a, add(add(a, mul(ab, 1 / 3)), bend), add(add(a, mul(ab, 2 / 3)), bend), b], [b, add(add(b, mul(bc, 1 / 3)), bend2), add(add(b, mul(bc, 2 / 3)), bend2), c]];
        } else if (this.#mode === 2) {
          // Same tangent at b from both sides, but the first piece straightens towards b: curvature jumps.
          const tb = mul(sub(c, a), 0.5);
          curves = [[a, add(a, mul(sub(b, a), 1 / 3)), sub(b, mul(tb, 1 / 3)), b], [b, add(b, mul(tb, 1 / 3)), add(c, mul(sub(b, c), 0.05)), c]];
        } else curves = nat;
        return { curves: [curves], colors: ['#0072B2'], labels: [['not continuous: a jump at P₂', 'continuous, with a corner', 'C¹: no corner, the curvature jumps', 'C²: the curvature is continuous too'][this.#mode]] };
      }
      case 'spline': {
        const lin = p.slice(0, -1).map((a, i) => [a, add(a, mul(sub(p[i + 1], a), 1 / 3)), add(a, mul(sub(p[i + 1], a), 2 / 3)), p[i + 1]] as Cubic);
        return { curves: [lin, naturalSpline(p)], colors: ['#56B4E9', '#009E73'], labels: ['piecewise linear', 'spline: the natural cubic spline, least ∫‖γ″‖² dt through the pegs (uniform parameter)'] };
      }
    }
  }

  protected render(): void {
    const svg = this.#svg;
    svg.replaceChildren();
    const { curves, colors, labels, derived } = this.pieces();
    if (this.#kind === 'bezier') {
      const p = this.#pts;
      for (const [i, j] of [[0, 1], [2, 3], [3, 4], [5, 6]]) svgEl('line', { x1: p[i][0], y1: p[i][1], x2: p[j][0], y2: p[j][1], stroke: '#9aa3ae', 'stroke-dasharray': '4 3' }, svg);
    }
    curves.forEach((cs, k) => svgEl('path', { d: pathOf(cs), fill: 'none', stroke: colors[k], 'stroke-width': k === curves.length - 1 ? 3 : 2, 'stroke-dasharray': this.#kind === 'bezier' && k === 0 ? '7 4' : 'none' }, svg));
    const names = this.#kind === 'bezier' ? ['P₁', 'B₁', 'A₂', 'P₂', 'B₂', 'A₃', 'P₃'] : this.#pts.map((_, i) => `P${'₁₂₃₄₅₆₇₈'[i]}`);
    this.#pts.forEach((pt, i) => {
      const isCtl = this.#kind === 'bezier' && ![0, 3, 6].includes(i);
      // A draggable point is a two-way slider: aria-valuenow holds x, aria-valuetext both coordinates. A
      // derived point (set by the others) is a plain labelled picture.
      const at = `${Math.round(pt[0])}, ${Math.round(pt[1])}`;
      const g =
        i === derived
          ? svgEl('g', { class: 'handle', role: 'img', 'aria-label': `${names[i]} at ${at}, set by the other points` }, svg)
          : svgEl('g', { class: 'handle', tabindex: 0, role: 'slider', 'aria-label': `${names[i]}; arrow keys move it`, 'aria-valuenow': Math.round(pt[0]), 'aria-valuemin': 0, 'aria-valuemax': W, 'aria-valuetext': at }, svg);
      svgEl('circle', { cx: pt[0], cy: pt[1], r: isCtl ? 6 : 7.5, fill: i === derived ? '#fff' : isCtl ? '#fff' : '#1d232b', stroke: '#1d232b', 'stroke-width': 2 }, g);
      const t = svgEl('text', { x: pt[0] + 10, y: pt[1] - 10, class: 'label', fill: '#1d232b' }, g);
      t.textContent = names[i];
      if (i !== derived) this.makeDraggable(g, i);
    });
    // Curvature along the last curve, piece after piece.
    const plot = this.#plot;
    plot.replaceChildren();
    const last = curves[curves.length - 1];
    const ks: number[] = [];
    for (const c of last) for (let k = 0; k <= 40; k++) ks.push(curvatureAt(c, k / 40));
    const kmax = Math.max(0.02, ...ks.map(Math.abs));
    const y0 = 56;
    svgEl('line', { x1: 30, y1: y0, x2: W - 10, y2: y0, stroke: '#c3c9d2' }, plot);
    const lbl = svgEl('text', { x: 30, y: 12, fill: '#5b6472', 'font-size': 11 }, plot);
    lbl.textContent = `curvature κ along the ${this.#kind === 'bezier' ? 'cubic Bézier curve' : labels[labels.length - 1].split(':')[0]} (scale ±${fixed(kmax, 3)})`;
    const per = 41;
    last.forEach((_, pi) => {
      let d = '';
      for (let k = 0; k < per; k++) {
        const x = 30 + ((W - 40) * (pi + k / (per - 1))) / last.length;
        const y = y0 - (36 * ks[pi * per + k]) / kmax;
        d += `${k ? 'L' : 'M'}${x.toFixed(1)} ${y.toFixed(1)}`;
      }
      svgEl('path', { d, fill: 'none', stroke: colors[colors.length - 1], 'stroke-width': 2 }, plot);
    });
    const legend = labels.map((l, i) => `${i ? ' · ' : ''}${l}`).join('');
    const energy = bending(last);
    const parts = [h('div', undefined, legend), h('div', undefined, `Bending energy ∫κ² ds of the ${this.#kind === 'bezier' ? 'cubic Bézier curve' : labels[labels.length - 1].split(':')[0]}: ${fixed(energy * 1000, 2)} × 10⁻³${curves.length > 1 && this.#kind !== 'bezier' ? ` (the other curve: ${fixed(bending(curves[0]) * 1000, 2)} × 10⁻³, its corners not counted)` : ''}.`)];
    if (this.#kind === 'bezier') {
      // Turn of the tangent at the joint P₂ for both forms: 0° means the pieces join without a corner.
      const turn = (a: Cubic, b: Cubic) => {
        const u = sub(a[3], a[2]);
        const v = sub(b[1], b[0]);
        return (Math.abs(Math.atan2(u[0] * v[1] - u[1] * v[0], u[0] * v[0] + u[1] * v[1])) * 180) / Math.PI;
      };
      const [w, c] = curves;
      parts.push(h('div', undefined, `Corner at P₂: cubic Bézier ${fixed(turn(c[0], c[1]), 1)}°, three-lerp form ${fixed(turn(w[0], w[1]), 1)}°. The three-lerp form leaves P₁ along (P₂ − P₁) + 2(B₁ − P₁), so its aux points must also account for the chords — as Squad's s_i do (6.15).`));
    }
    this.#out.replaceChildren(...parts);
  }

  private makeDraggable(g: SVGGElement, i: number): void {
    const toLocal = (e: PointerEvent): P => {
      const m = this.#svg.getScreenCTM();
      if (!m) return this.#pts[i];
      const pt = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
      return [Math.max(8, Math.min(W - 8, pt.x)), Math.max(8, Math.min(H - 8, pt.y))];
    };
    // The figure lets a vertical swipe scroll the page (touch-action pan-y); a touch on a point drags it.
    g.addEventListener('touchstart', (e) => e.preventDefault(), { passive: false });
    g.addEventListener('pointerdown', (e) => {
      e.preventDefault();
      // render() rebuilds the handles, so follow the pointer on the window, not on this element.
      const move = (ev: PointerEvent) => {
        if (ev.pointerId !== e.pointerId) return;
        this.#pts[i] = toLocal(ev);
        this.render();
      };
      const up = (ev: PointerEvent) => {
        if (ev.pointerId !== e.pointerId) return;
        window.removeEventListener('pointermove', move);
        window.removeEventListener('pointerup', up);
        window.removeEventListener('pointercancel', up);
        (this.#svg.querySelectorAll('.handle')[i] as SVGGElement | undefined)?.focus();
      };
      window.addEventListener('pointermove', move);
      window.addEventListener('pointerup', up);
      window.addEventListener('pointercancel', up);
    });
    g.addEventListener('keydown', (e) => {
      const d: Record<string, P> = { ArrowLeft: [-6, 0], ArrowRight: [6, 0], ArrowUp: [0, -6], ArrowDown: [0, 6] };
      const m = d[e.key];
      if (!m) return;
      e.preventDefault();
      const p = add(this.#pts[i], m);
      this.#pts[i] = [Math.max(8, Math.min(W - 8, p[0])), Math.max(8, Math.min(H - 8, p[1]))];
      this.render();
      (this.#svg.querySelectorAll('.handle')[i] as SVGGElement | undefined)?.focus();
    });
  }
}
