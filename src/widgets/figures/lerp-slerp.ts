/**
 * `<quat-lerp-slerp>`: Lerp against Slerp in the plane of two unit keys (report figures 6.4–6.5). Equal
 * pieces of the chord subtend unequal angles; Slerp (eq. 6.13) cuts the angle itself into equal pieces,
 * reaching the point at angle h·t as sin((1−h)t)/sin t · p0 + sin(ht)/sin t · p1.
 */
import { svgEl } from '../../charts/svg3d.ts';
import { FigureElement, deg, fixed, h, parseNumber, slider, legendRow } from './base.ts';

export class QuatLerpSlerpElement extends FigureElement {
  static get observedAttributes(): string[] {
    return ['angle', 'steps'];
  }

  #angle = 2.2;
  #steps = 4;
  #h = 0.3;
  #svg!: SVGSVGElement;
  #out!: HTMLDivElement;
  #sliders: ReturnType<typeof slider>[] = [];

  protected readAttributes(): string[] {
    const e: string[] = [];
    this.attr('angle', (t, w) => parseNumber(t, w, 0, 3.2), e, (v) => (this.#angle = v));
    this.attr(
      'steps',
      (t, w) => {
        const v = parseNumber(t, w, 2, 32);
        if (!Number.isInteger(v)) throw new Error(`${w}: "${t}" is not a whole number`);
        return v;
      },
      e,
      (v) => (this.#steps = v),
    );
    return e;
  }

  protected build(): void {
    const views = h('div', 'fig-views');
    const cell = h('div', 'fig-view');
    this.#svg = svgEl('svg', { viewBox: '0 0 560 330', class: 'plane', role: 'img', 'aria-label': 'Lerp and Slerp points between two unit vectors' });
    cell.append(this.#svg);
    views.append(cell);
    const panel = h('div', 'fig-panel');
    const legend = legendRow([
      ['#56B4E9', 'Lerp: equal pieces of the chord, pushed out to the circle'],
      ['#0072B2', 'Slerp: equal pieces of the angle'],
      ['#D55E00', 'the Slerp point at h and its two weights (6.13)'],
    ] as const);
    this.#sliders = [
      slider({ label: 'angle t', min: 0.05, max: 3.14, step: 0.01, value: this.#angle, format: deg, onInput: (v) => ((this.#angle = v), this.render()) }),
      slider({ label: 'steps', min: 2, max: 32, step: 1, value: this.#steps, format: (v) => String(v), onInput: (v) => ((this.#steps = v), this.render()) }),
      slider({ label: 'h', min: 0, max: 1, step: 0.005, value: this.#h, onInput: (v) => ((this.#h = v), this.render()) }),
    ];
    this.#out = h('div', 'readout');
    panel.append(legend, ...this.#sliders.map((s) => s.root), this.#out);
    this.frame.append(views, panel);
  }

  protected override onAttributes(): void {
    this.#sliders[0].set(this.#angle);
    this.#sliders[1].set(this.#steps);
  }

  protected render(): void {
    const svg = this.#svg;
    svg.replaceChildren();
    const t = Math.min(this.#angle, 3.14);
    const n = this.#steps;
    const R = 140;
    const cx = 280;
    // Keys symmetric about the vertical: p0 at angle v = π/2 + t/2, p1 at v − t (the arc runs clockwise).
    const v0 = Math.PI / 2 + t / 2;
    const cy = 40 + R;
    const P = (a: number, r = R): [number, number] => [cx + r * Math.cos(a), cy - r * Math.sin(a)];
    const line = (a: [number, number], b: [number, number], attrs: Record<string, string | number>) => svgEl('line', { x1: a[0], y1: a[1], x2: b[0], y2: b[1], ...attrs }, svg);
    const dot = (p: [number, number], r: number, fill: string) => svgEl('circle', { cx: p[0], cy: p[1], r, fill, stroke: '#fff', 'stroke-width': 1.2 }, svg);
    const text = (p: [number, number], s: string, fill = '#1d232b', anchor = 'start') => {
      const el = svgEl('text', { x: p[0], y: p[1], class: 'label', fill, 'text-anchor': anchor }, svg);
      el.textContent = s;
    };
    svgEl('circle', { cx, cy, r: R, fill: 'none', stroke: '#c3c9d2', 'stroke-width': 1 }, svg);
    const p0 = P(v0);
    const p1 = P(v0 - t);
    const o: [number, number] = [cx, cy];
    // The arc between the keys.
    let d = `M${p0[0]} ${p0[1]}`;
    for (let i = 1; i <= 80; i++) {
      const q = P(v0 - (t * i) / 80);
      d += `L${q[0].toFixed(2)} ${q[1].toFixed(2)}`;
    }
    svgEl('path', { d, fill: 'none', stroke: '#1d232b', 'stroke-width': 2 }, svg);
    line(p0, p1, { stroke: '#56B4E9', 'stroke-width': 1.5 });
    const lerpAngles: number[] = [];
    let prev = v0;
    for (let i = 1; i < n; i++) {
      const s = i / n;
      const c: [number, number] = [p0[0] + (p1[0] - p0[0]) * s, p0[1] + (p1[1] - p0[1]) * s];
      const a = Math.atan2(cy - c[1], c[0] - cx);
      lerpAngles.push(prev - a);
      prev = a;
      line(o, P(a), { stroke: '#56B4E9', 'stroke-width': 1, 'stroke-dasharray': '3 3' });
      dot(c, 3.2, '#56B4E9');
      dot(P(a), 4.5, '#56B4E9');
      const sa = v0 - (t * i) / n;
      line(P(sa, R), P(sa, R + 12), { stroke: '#0072B2', 'stroke-width': 3 });
    }
    lerpAngles.push(prev - (v0 - t));
    // The Slerp point at h and its parallelogram: weights along p0 and p1 (eq. 6.13).
    const hh = this.#h;
    const st = Math.sin(t);
    const a0 = Math.sin((1 - hh) * t) / st;
    const a1 = Math.sin(hh * t) / st;
    const e0: [number, number] = [Math.cos(v0), -Math.sin(v0)];
    const e1: [number, number] = [Math.cos(v0 - t), -Math.sin(v0 - t)];
    const leg0: [number, number] = [cx + R * a0 * e0[0], cy + R * a0 * e0[1]];
    const ph: [number, number] = [leg0[0] + R * a1 * e1[0], leg0[1] + R * a1 * e1[1]];
    line(o, p0, { stroke: '#9aa3ae' });
    line(o, p1, { stroke: '#9aa3ae' });
    line(o, leg0, { stroke: '#D55E00', 'stroke-width': 3 });
    line(leg0, ph, { stroke: '#D55E00', 'stroke-width': 3, 'stroke-dasharray': '6 3' });
    line(o, ph, { stroke: '#D55E00', 'stroke-width': 1 });
    dot(ph, 6, '#D55E00');
    dot(p0, 6, '#1d232b');
    dot(p1, 6, '#1d232b');
    dot(o, 3, '#1d232b');
    text([p0[0] - 12, p0[1] - 10], 'p₀', '#1d232b', 'end');
    text([p1[0] + 12, p1[1] - 10], 'p₁');
    text([ph[0] + 8, ph[1] + 18], 'Slerp(p₀, p₁; h)', '#b34d00');
    const spread = Math.max(...lerpAngles) / Math.min(...lerpAngles);
    const norm = Math.hypot(ph[0] - cx, ph[1] - cy) / R;
    this.#out.replaceChildren(
      h('div', undefined, `Lerp's ${n} equal chord pieces subtend ${lerpAngles.map((a) => deg(a)).join(', ')}; Slerp's subtend ${deg(t / n)} each.`),
      h('div', spread > 1.2 ? 'warn' : undefined, `Largest over smallest Lerp angle: ${fixed(spread, 3)} (1 would be uniform speed).`),
      h('div', undefined, `At h = ${fixed(hh, 3)}: weights sin((1−h)t)/sin t = ${fixed(a0)} and sin(ht)/sin t = ${fixed(a1)}; the point has length ${fixed(norm, 6)} and angle ${deg(hh * t)} from p₀.`),
    );
  }
}
