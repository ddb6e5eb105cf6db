/**
 * `<quat-explorer>`: the page's main widget. It composes the sphere, the rotating object and the two
 * charts over one shared store, and adds the controls: methods (several at once), frame count,
 * distribution, Spring's options with a live progress readout, presets, key-frame import/export, curve
 * export (CSV/JSON), an animated GIF, and — with the `url-state` attribute — the whole state in the
 * page's URL fragment, so a link reproduces the view.
 */
import { PRESETS, getPreset } from '../lib/presets/index.ts';
import { formatNumber } from '../charts/format.ts';
import { methodColor, methodLabel } from '../charts/palette.ts';
import { QuatElement, button, h, setText, setValue } from './base.ts';
import { curvesToCsv, curvesToJson } from './export.ts';
import { QuatEnergyElement } from './energy.ts';
import { QuatObjectElement } from './object.ts';
import { QuatSphereElement } from './sphere.ts';
import { QuatTimelineElement } from './timeline.ts';
import { keyFramesWithFieldsJson } from './key-fields.ts';
import { QuatVelocityElement } from './velocity.ts';
import { DrawGate, followerIntervalMs, solving } from './draw-gate.ts';
import { copyText, explorerFragment, explorerLink } from './embed-code.ts';
import type { WidgetStore } from './store.ts';
import { decodeState, parseAlpha, parseCk, parseFrames, type Distribution, type SpringSolver } from './url-state.ts';

/**
 * Methods offered in the picker, in the report's order, then the splines beyond the report (section 8
 * future work; issue 15), shown only when the engine knows them.
 */
const PICKER = ['lineuler', 'linmat', 'lerp', 'slerp', 'squad', 'bezier', 'spring', 'hermite', 'catmull-rom', 'kochanek-bartels', 'rotation-spline'];

function download(name: string, type: string, data: BlobPart | Blob): void {
  const blob = data instanceof Blob ? data : new Blob([data], { type });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.rel = 'noopener';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export class QuatExplorerElement extends QuatElement {
  static override get observedAttributes(): string[] {
    return [...super.observedAttributes, 'url-state'];
  }

  #sphere!: QuatSphereElement;
  #object!: QuatObjectElement;
  #velocity!: QuatVelocityElement;
  #energy!: QuatEnergyElement;
  #timeline!: QuatTimelineElement;
  #presetSelect!: HTMLSelectElement;
  #presetNote!: HTMLParagraphElement;
  #methodBoxes = new Map<string, HTMLInputElement>();
  #frames!: HTMLInputElement;
  #distribution!: HTMLSelectElement;
  #alpha!: HTMLSelectElement;
  #solver!: HTMLSelectElement;
  #ck!: HTMLInputElement;
  #progress!: HTMLParagraphElement;
  #status!: HTMLParagraphElement;
  #fileInput!: HTMLInputElement;
  #gifButton!: HTMLButtonElement;
  #urlTimer = 0;
  #onHash = () => this.readUrl();

  protected build(): void {
    const store = this.store;
    this.#sphere = new QuatSphereElement();
    this.#object = new QuatObjectElement();
    // Six or more translucent copies crowd the letter (and cost the most per frame): off until ticked.
    this.#object.setAttribute('ghosts', 'off');
    this.#velocity = new QuatVelocityElement();
    this.#energy = new QuatEnergyElement();
    this.#timeline = new QuatTimelineElement();
    for (const el of [this.#sphere, this.#object, this.#velocity, this.#energy, this.#timeline]) el.useStore(store, true);

    const layout = h('div', 'explorer');
    // A named group, not a form landmark: a page may hold several explorers.
    const panel = h('div', 'controls');
    panel.setAttribute('role', 'group');
    panel.setAttribute('aria-label', 'Explorer settings');
    panel.append(this.buildPresetControls(), this.buildMethodControls(), this.buildFrameControls(), this.buildSpringControls(), this.buildFileControls());

    const stage = h('div', 'stage');
    stage.append(h('p', 'try-first', 'Try this first: drag the yellow key on the sphere and watch the letter R and both charts follow; press Play to run through the frames.'));
    const views = h('div', 'stage-views');
    views.append(this.card('Key frames on the sphere', this.#sphere), this.card('The rotating object', this.#object));
    const charts = h('div', 'stage-charts');
    charts.append(this.card('Angular velocity', this.#velocity), this.card('Energy', this.#energy));
    const timeline = this.card('Keys in time', this.#timeline);
    timeline.classList.add('timeline-card');
    stage.append(views, timeline, charts);
    // The views come first in the page (the sphere is a few Tab stops from the top); CSS sets the settings
    // beside them on the left where there is room.
    layout.append(stage, panel);
    this.frame.classList.add('explorer-frame');
    this.frame.append(layout);
  }

  private card(title: string, el: HTMLElement): HTMLElement {
    const s = h('section', 'card');
    // The cards' headings sit one level below the last heading before the explorer in the page.
    s.append(h(cardHeading(this), 'card-title', title), el);
    return s;
  }

  private fieldset(legend: string): HTMLFieldSetElement {
    const f = h('fieldset');
    f.append(h('legend', undefined, legend));
    return f;
  }

  private buildPresetControls(): HTMLElement {
    const f = this.fieldset('Key frames');
    const label = h('label', 'stack', 'Preset');
    this.#presetSelect = h('select');
    this.#presetSelect.append(new Option('(own keys)', ''));
    for (const p of PRESETS) this.#presetSelect.append(new Option(p.title, p.name));
    this.#presetSelect.addEventListener('change', () => {
      const name = this.#presetSelect.value;
      if (!name) return;
      const p = getPreset(name);
      this.edit(() => this.store.set({ keys: p.keys.slice(), preset: p.name, frames: p.frames, ck: p.ck, fields: undefined }));
      this.store.select(0);
    });
    label.append(this.#presetSelect);
    this.#presetNote = h('p', 'note');
    f.append(label, this.#presetNote);
    return f;
  }

  private buildMethodControls(): HTMLElement {
    const f = this.fieldset('Methods');
    f.classList.add('methods-set');
    const list = h('div', 'methods');
    for (const m of PICKER.filter((x) => this.store.engine.methods.includes(x))) {
      const l = h('label', 'method');
      const box = h('input');
      box.type = 'checkbox';
      box.value = m;
      box.addEventListener('change', () => {
        const chosen = PICKER.filter((x) => this.#methodBoxes.get(x)?.checked);
        if (chosen.length === 0) {
          box.checked = true;
          this.store.reportError('methods: keep at least one method');
          return;
        }
        this.edit(() => this.store.set({ methods: chosen }));
      });
      const sw = h('span', 'swatch');
      sw.style.background = methodColor(m);
      l.append(box, sw, methodLabel(m));
      this.#methodBoxes.set(m, box);
      list.append(l);
    }
    f.append(list);
    return f;
  }

  private buildFrameControls(): HTMLElement {
    const f = this.fieldset('Frames');
    const fl = h('label', 'stack', 'Frames N (keys included)');
    this.#frames = h('input');
    this.#frames.type = 'number';
    this.#frames.min = '2';
    this.#frames.max = '5000';
    this.#frames.step = '1';
    this.#frames.addEventListener('change', () => this.edit(() => this.store.set({ frames: parseFrames(this.#frames.value) })));
    fl.append(this.#frames);
    const dl = h('label', 'stack', 'Distribution');
    this.#distribution = h('select');
    this.#distribution.append(new Option('by angle between keys', 'angle'), new Option('equal per interval', 'uniform'));
    this.#distribution.addEventListener('change', () => this.edit(() => this.store.set({ distribution: this.#distribution.value as Distribution })));
    dl.append(this.#distribution);
    const al = h('label', 'stack', 'Catmull–Rom, Kochanek–Bartels knots');
    this.#alpha = h('select');
    this.#alpha.title = 'Knot spacing (rotation angle)^α when the keys carry no times; key times fix the knots';
    this.#alpha.append(new Option('uniform (α = 0)', '0'), new Option('centripetal (α = 0.5)', '0.5'), new Option('chordal (α = 1)', '1'));
    this.#alpha.addEventListener('change', () => this.edit(() => this.store.set({ alpha: parseAlpha(this.#alpha.value) })));
    al.append(this.#alpha);
    f.append(fl, dl, al);
    return f;
  }

  private buildSpringControls(): HTMLElement {
    const f = this.fieldset('Spring');
    const sl = h('label', 'stack', 'Spring’s solver');
    this.#solver = h('select');
    this.#solver.append(new Option('Newton’s method (fast)', 'fast'), new Option('the report’s gradient descent', 'paper'));
    this.#solver.addEventListener('change', () => this.edit(() => this.store.set({ solver: this.#solver.value as SpringSolver })));
    sl.append(this.#solver);
    const cl = h('label', 'stack', 'Key weight cₖ (1: keys weigh as any frame)');
    this.#ck = h('input');
    this.#ck.type = 'number';
    this.#ck.min = '1';
    this.#ck.max = '100';
    this.#ck.step = '0.1';
    this.#ck.addEventListener('change', () => this.edit(() => this.store.set({ ck: parseCk(this.#ck.value) })));
    cl.append(this.#ck);
    this.#progress = h('p', 'progress');
    this.#progress.setAttribute('aria-live', 'polite');
    this.#progress.title = 'F is what the solver minimizes: eq. 6.23 with the key weight cₖ (and, for paper, its penalty on frames off the sphere). The energy chart’s legend gives eq. 6.23 alone.';
    f.append(sl, cl, this.#progress);
    return f;
  }

  private buildFileControls(): HTMLElement {
    const f = this.fieldset('Import and export');
    this.#fileInput = h('input');
    this.#fileInput.type = 'file';
    this.#fileInput.accept = '.json,application/json';
    this.#fileInput.className = 'sr-only';
    this.#fileInput.tabIndex = -1;
    this.#fileInput.setAttribute('aria-label', 'Key-frame JSON file to import');
    this.#fileInput.addEventListener('change', () => void this.importFile());
    const row1 = h('div', 'buttons');
    row1.append(
      button('Import keys…', 'Import key frames from a JSON file', () => this.#fileInput.click()),
      button('Export keys', 'Download the key frames as JSON', () => {
        const { keys, fields } = this.store.state;
        download('keyframes.json', 'application/json', fields ? `${keyFramesWithFieldsJson(keys, fields)}\n` : this.store.engine.keysToJson(keys));
      }),
    );
    const row2 = h('div', 'buttons');
    this.#gifButton = button('GIF', 'Download an animated GIF of the rotating object', () => void this.exportGif());
    row2.append(
      button('Curve CSV', 'Download the curves as CSV', () => this.exportCurves('csv')),
      button('Curve JSON', 'Download the curves as JSON', () => this.exportCurves('json')),
      this.#gifButton,
    );
    const row3 = h('div', 'buttons');
    row3.append(button('Copy link', 'Copy a link that opens the explorer on this view', () => void this.copyLink()));
    this.#status = h('p', 'note');
    this.#status.setAttribute('aria-live', 'polite');
    f.append(this.#fileInput, row1, row2, row3, this.#status);
    return f;
  }

  protected override subscribe(store: WidgetStore): void {
    this.listen(store, 'state', () => {
      this.syncControls();
      this.writeUrlSoon();
    });
    // Spring's readout changes with the curves it describes (drawn through the same kind of gate), so
    // a drag step shows "Done" once instead of "Solving…" in one frame and "Done" in the next.
    this.listen(store, 'progress', () => this.#progressGate.request());
    this.syncControls();
  }

  override connectedCallback(): void {
    super.connectedCallback();
    if (this.hasAttribute('url-state')) {
      this.readUrl();
      addEventListener('hashchange', this.#onHash);
    }
  }

  override disconnectedCallback(): void {
    removeEventListener('hashchange', this.#onHash);
    clearTimeout(this.#urlTimer);
    this.#progressGate.dispose();
    super.disconnectedCallback();
  }

  /** Reads the page URL's fragment (or query) onto the state; rejected parameters are shown and the URL is left as typed. */
  private readUrl(): void {
    const text = location.hash.length > 1 ? location.hash : location.search;
    if (text.length <= 1) return;
    if (text.replace(/^[?#]/, '') === explorerFragment(this.store.state)) return;
    const store = this.store;
    const { state, errors } = decodeState(text, { methods: store.engine.methods, parseJsonKeys: (t) => store.engine.parseKeyFields(t, 'URL keys') }, store.state);
    this.#suppressUrl = true;
    this.commit(state, errors.map((e) => `URL ${e}`));
    this.#suppressUrl = false;
  }

  #suppressUrl = false;

  /** Writes the state into the URL fragment (replaceState: no history entry per drag step). */
  private writeUrlSoon(): void {
    if (!this.hasAttribute('url-state') || this.#suppressUrl) return;
    clearTimeout(this.#urlTimer);
    this.#urlTimer = window.setTimeout(() => {
      const url = `${location.pathname}${location.search}#${explorerFragment(this.store.state)}`;
      history.replaceState(history.state, '', url);
    }, 150);
  }

  /** Runs a change from a control; a rejected value is shown and the controls return to the state. */
  private edit(fn: () => void): void {
    if (!this.store.tryEdit(fn)) this.syncControls();
  }

  /** Brings the controls to the state, touching only what differs (it runs on every step of a drag). */
  private syncControls(): void {
    const s = this.store.state;
    setValue(this.#presetSelect, s.preset ?? '');
    const p = s.preset ? getPreset(s.preset) : undefined;
    setText(this.#presetNote, p ? p.description : `${s.keys.length} key frames, not from a preset. Pick a preset to load its keys.`);
    for (const [m, box] of this.#methodBoxes) {
      const on = s.methods.includes(m);
      if (box.checked !== on) box.checked = on;
    }
    if (this.shadow.activeElement !== this.#frames) setValue(this.#frames, String(s.frames));
    setValue(this.#distribution, s.distribution);
    // Key times replace both the frame distribution and the α knots.
    setValue(this.#alpha, String(s.alpha ?? 0));
    this.#distribution.disabled = this.#alpha.disabled = !!s.fields?.times;
    setValue(this.#solver, s.solver);
    if (this.shadow.activeElement !== this.#ck) setValue(this.#ck, String(s.ck));
    this.#progressGate.request();
  }

  readonly #progressGate = new DrawGate(
    () => this.showProgress(),
    () => solving(this.store),
    { minIntervalMs: followerIntervalMs },
  );

  private showProgress(): void {
    const t = this.store.traces.get('spring');
    if (!this.store.state.methods.includes('spring')) {
      setText(this.#progress, 'Tick Spring above to minimize the curve’s energy in the background.');
      return;
    }
    if (!t || t.iterations.length === 0) {
      setText(this.#progress, t?.running ? 'Solving…' : '');
      return;
    }
    const it = t.iterations[t.iterations.length - 1];
    const e = t.energies[t.energies.length - 1];
    // e is the solver's own F (c_k-weighted; for `paper` with its penalty), the quantity of the chart's line.
    setText(this.#progress, t.running ? `Solving: iteration ${it}, energy F = ${formatNumber(e)}` : `Solved in ${it} iteration${it === 1 ? '' : 's'} (${formatNumber(t.ms)} ms); energy F = ${formatNumber(e)}`);
  }

  private exportCurves(kind: 'csv' | 'json'): void {
    const curves = [...this.store.curves.values()];
    try {
      if (kind === 'csv') download('curves.csv', 'text/csv', curvesToCsv(curves));
      else download('curves.json', 'application/json', curvesToJson(curves));
    } catch (e) {
      this.store.reportError(e instanceof Error ? e.message : String(e));
    }
  }

  private async importFile(): Promise<void> {
    const file = this.#fileInput.files?.[0];
    this.#fileInput.value = '';
    if (!file) return;
    try {
      if (file.size > 2_000_000) throw new Error(`${file.name}: ${Math.round(file.size / 1000)} kB is too large for a key-frame file`);
      const { keys, fields } = this.store.engine.parseKeyFields(await file.text(), file.name);
      const frames = Math.max(this.store.state.frames, keys.length);
      this.edit(() => this.store.set({ keys, preset: undefined, frames, fields }));
      this.#status.textContent = `Imported ${keys.length} key frames from ${file.name}.`;
    } catch (e) {
      this.store.reportError(e instanceof Error ? e.message : String(e));
    }
  }

  private async exportGif(): Promise<void> {
    const view = this.#object.view;
    if (!view) {
      this.store.reportError('GIF: the 3-D view is not available (no WebGL, or not yet on screen)');
      return;
    }
    this.#gifButton.disabled = true;
    this.#status.textContent = 'Rendering the GIF…';
    const wasPlaying = this.#object.playing;
    this.#object.pausePlayback();
    try {
      const n = this.store.state.frames;
      const rotations = [];
      for (let f = 0; f < n; f++) {
        const q = this.#object.rotationAt(f);
        if (q) rotations.push(q);
      }
      // The GIF encoder is downloaded on the first export only (a chunk of its own in the build).
      const { renderGif } = await import('./gif.ts');
      const blob = await renderGif(view, rotations);
      download('quatlab.gif', 'image/gif', blob);
      this.#status.textContent = `GIF ready (${Math.round(blob.size / 1000)} kB).`;
    } catch (e) {
      this.store.reportError(e instanceof Error ? e.message : String(e));
      this.#status.textContent = '';
    } finally {
      this.#gifButton.disabled = false;
      const q = this.#object.rotationAt(this.store.cursor);
      if (q) view.setRotation(q);
      if (wasPlaying) this.#object.playPlayback();
    }
  }

  private async copyLink(): Promise<void> {
    // From the site root, not this page: inside embed.html, a chapter page or a host page the
    // current address would not open the explorer on this view.
    const url = explorerLink(this.store.state);
    // Refused: the link itself, to be copied by hand.
    this.#status.textContent = (await copyText(url)) ? 'Link copied.' : url;
  }

  override screenPositionOfKey(i: number): { x: number; y: number } | null {
    return this.#sphere?.screenPositionOfKey(i) ?? null;
  }

  /** The composed parts, for tests and tutorials. */
  get parts(): { sphere: QuatSphereElement; object: QuatObjectElement; velocity: QuatVelocityElement; energy: QuatEnergyElement; timeline: QuatTimelineElement } {
    return { sphere: this.#sphere, object: this.#object, velocity: this.#velocity, energy: this.#energy, timeline: this.#timeline };
  }

  protected onCurves(): void {}
}

/** The card heading one level below the last page heading before `el` (h2 when none is), at most h6. */
function cardHeading(el: Element): 'h2' | 'h3' | 'h4' | 'h5' | 'h6' {
  let level = 1;
  for (const hd of el.ownerDocument.querySelectorAll('h1, h2, h3, h4, h5, h6')) {
    if (hd.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_FOLLOWING) level = Number(hd.tagName[1]);
    else break;
  }
  return `h${Math.min(6, Math.max(2, level + 1))}` as 'h2' | 'h3' | 'h4' | 'h5' | 'h6';
}
