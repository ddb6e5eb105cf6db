/**
 * `<quat-sphere>`: the report's sphere view (section 5.3). Keys are dragged on the sphere with mouse,
 * pen or touch, the camera orbits when no key is grabbed, and the keyboard alone can select, move,
 * add, delete and reorder keys. For keys outside any hyperplane the rotation-vector ball is shown, and
 * a key is turned with an arcball on the letter R.
 *
 * Keyboard (the view is focusable; focus shows an orange ring):
 *   [ and ]            select the previous / next key
 *   arrow keys         move the selected key on screen by 6 px (with Shift 30 px, with Alt 1.5 px);
 *                      a key behind the sphere moves by 2° (10°, 0.5°) in longitude and latitude
 *   + or Insert        add a key after the selected one
 *   Delete, Backspace  delete the selected key (two keys always remain)
 *   < and >            move the selected key earlier / later in the sequence
 *   Home               reset the camera
 */
import { mul } from '../lib/quat/algebra.ts';
import { fromAxisAngle } from '../lib/quat/rotation.ts';
import type { Quat } from '../lib/quat/types.ts';
import { findHyperplane, keptCoords, liftFromSphere, project } from '../scene/convert.ts';
import type { BallView } from '../scene/ball.ts';
import type { ObjectView } from '../scene/object.ts';
import type { SphereView } from '../scene/sphere.ts';
import { QuatElement, button, h, setText } from './base.ts';
import { afterProbe, probeSoon, webglOrNote, withViews, type Views } from './views.ts';
import { DrawGate, followerIntervalMs, solving } from './draw-gate.ts';
import type { WidgetStore } from './store.ts';
import { DROPPED, type Dropped } from './url-state.ts';
import { keyTimes, meanKeyInterval, omegaFromSphereTip, sphereArrow } from './omega.ts';
import { withKeyField } from './key-fields.ts';
import type { Vec3 } from '../lib/quat/types.ts';

/** The sphere view or the ball view: the same picking/selection API (scene/plot.ts). */
type KeyView = SphereView | BallView;

type Mode = 'sphere' | 'ball';

const DEG = Math.PI / 180;
/** Screen pixels per arrow-key step at the 2° step (Shift: 5×, Alt: ¼×). */
const STEP_PX = 3;

export class QuatSphereElement extends QuatElement {
  #view: KeyView | undefined;
  #object: ObjectView | undefined;
  /** The three.js views module, once loaded (widgets/views.ts). */
  #scene: Views | undefined;
  /** Between start() and pause()/destroy(): views are wanted. */
  #active = false;
  #viewBox!: HTMLDivElement;
  #canvas!: HTMLCanvasElement;
  #objectBox!: HTMLDivElement;
  /** The playback cursor's dots, over the canvas (scene/plot.ts `cursorOverlay`). */
  #cursorLayer!: HTMLDivElement;
  #objectCanvas!: HTMLCanvasElement;
  #badge!: HTMLParagraphElement;
  #hint!: HTMLParagraphElement;
  #legend!: HTMLUListElement;
  /** The curves the legend lists, as last drawn (it is rebuilt only when they change). */
  #legendKey = '';
  #selectLabel!: HTMLSpanElement;
  #droppedSelect!: HTMLSelectElement;
  #modeSelect!: HTMLSelectElement;
  #cameraButton!: HTMLButtonElement;
  #dropLabel!: HTMLLabelElement;
  #deleteButton!: HTMLButtonElement;
  #mode: Mode = 'sphere';
  #modeChosen = false;
  #drag: { key: number; pointer: number; keep: number; arcball?: boolean; omega?: true } | undefined;
  /** The ω arrows drawn on the sphere: arrow i belongs to key `#arrows[i].key`. */
  #arrows: { key: number; origin: Vec3; sign: 1 | -1; tau: number }[] = [];
  #ro: ResizeObserver | undefined;
  /** Whether there is WebGL: unknown until the view is first wanted (views.ts `webglOrNote`). */
  #webgl: boolean | undefined;
  #listeners: (() => void)[] = [];
  /**
   * New curves are drawn once per frame, together with Spring's answer when it is on its way, while a
   * key or the view is dragged; otherwise (curves streaming in as a page loads, edits made elsewhere)
   * the sphere follows as the charts do, under software WebGL at most 20 pictures a second, each drawn
   * by the CPU that the page's main thread shares.
   */
  readonly #gate = new DrawGate(
    () => this.pushData(),
    () => solving(this.store),
    { minIntervalMs: () => (this.#drag ? 0 : followerIntervalMs()) },
  );

  protected build(): void {
    if (!this.embedded) this.frame.append(h('p', 'frame-title', 'Key frames on the sphere'));
    const views = h('div', 'views');
    this.#viewBox = h('div', 'view');
    this.#viewBox.tabIndex = 0;
    this.#viewBox.setAttribute('role', 'application');
    this.#viewBox.setAttribute('aria-roledescription', 'key-frame editor');
    this.#canvas = h('canvas');
    this.#badge = h('p', 'badge');
    this.#hint = h('p', 'hint');
    this.#cursorLayer = h('div', 'cursor-layer');
    this.#cursorLayer.setAttribute('aria-hidden', 'true');
    this.#viewBox.append(this.#canvas, this.#cursorLayer);
    // What the marks mean, the selected key's value and the hint go under the view, never over the sphere.
    this.#legend = h('ul', 'legend');
    this.#legend.setAttribute('aria-label', 'Legend of the sphere view');
    const notes = h('div', 'view-notes');
    notes.append(this.#legend, this.#badge, this.#hint);
    this.#objectBox = h('div', 'view object-mini');
    this.#objectBox.hidden = true;
    this.#objectCanvas = h('canvas');
    this.#objectBox.append(this.#objectCanvas, h('p', 'hint', 'Drag the R to turn the selected key.'));
    views.append(this.#viewBox, this.#objectBox);

    const bar = h('div', 'toolbar');
    this.#selectLabel = h('span', 'readout');
    this.#selectLabel.setAttribute('aria-live', 'polite');
    const sel = h('span', 'group');
    sel.append(
      button('◀', 'Select the previous key ([)', () => this.store.select(this.store.selected - 1)),
      this.#selectLabel,
      button('▶', 'Select the next key (])', () => this.store.select(this.store.selected + 1)),
    );
    const edit = h('span', 'group');
    this.#deleteButton = button('Delete', 'Delete the selected key (Delete)', () => this.guard(() => this.store.deleteKey(this.store.selected)));
    edit.append(
      button('Add', 'Add a key after the selected one (+)', () => this.guard(() => this.store.addKeyAfter(this.store.selected))),
      this.#deleteButton,
      button('Earlier', 'Move the selected key earlier in the sequence (<)', () => this.guard(() => this.store.moveKey(this.store.selected, -1))),
      button('Later', 'Move the selected key later in the sequence (>)', () => this.guard(() => this.store.moveKey(this.store.selected, 1))),
    );
    const dropLabel = h('label', undefined, 'Coordinate left out');
    this.#dropLabel = dropLabel;
    this.#droppedSelect = h('select');
    this.#droppedSelect.title = 'The sphere shows three of the four coordinates w, x, y, z; this is the one it leaves out';
    for (const c of DROPPED) this.#droppedSelect.append(new Option(c, c));
    this.#droppedSelect.addEventListener('change', () => this.guard(() => this.store.set({ dropped: this.#droppedSelect.value as Dropped })));
    dropLabel.append(this.#droppedSelect);
    const modeLabel = h('label', undefined, 'View');
    this.#modeSelect = h('select');
    this.#modeSelect.title = 'The sphere of a hyperplane, or the ball of rotation vectors (axis·angle)';
    this.#modeSelect.append(new Option('sphere', 'sphere'), new Option('ball (axis·angle)', 'ball'));
    this.#modeSelect.addEventListener('change', () => {
      this.#modeChosen = true;
      this.setMode(this.#modeSelect.value as Mode);
    });
    modeLabel.append(this.#modeSelect);
    const cam = button('Reset view', 'Reset the camera (Home)', () => this.#view?.resetCamera());
    bar.append(sel, edit, dropLabel, modeLabel, cam);
    this.frame.append(views, notes, bar);

    this.#cameraButton = cam;
    probeSoon();
    this.wireInput();
  }

  protected override subscribe(store: WidgetStore): void {
    this.listen(store, 'selection', () => this.onSelection());
    this.listen(store, 'state', () => this.onState());
    this.listen(store, 'cursor', () => this.#view?.setCursor(store.cursor));
    this.onState();
  }

  /** Keeps the mode in step with the keys: a hyperplane → sphere, none → ball (unless the person chose). */
  private onState(): void {
    const s = this.store.state;
    this.#droppedSelect.value = s.dropped;
    if (!this.#modeChosen) {
      const plane = findHyperplane(s.keys, 1e-6);
      const want: Mode = plane ? 'sphere' : 'ball';
      if (plane && plane.dropped !== s.dropped && !this.#drag) {
        // The keys lie in another hyperplane than the one shown: show that one.
        queueMicrotask(() => this.guard(() => this.store.set({ dropped: plane.dropped })));
      }
      if (want !== this.#mode) this.setMode(want);
    }
    this.#deleteButton.disabled = s.keys.length <= 2;
    this.onSelection();
  }

  private onSelection(): void {
    // While a key is dragged, the readouts change with the picture, in the gated draw (pushData): a
    // drag step then changes the page once, not once for the pointer and again for Spring's answer.
    if (this.#drag && !this.#drag.arcball) return;
    this.showSelection();
  }

  /** The selected key's readouts, its highlight and (ball mode) the R turned to it. */
  private showSelection(): void {
    const s = this.store.state;
    const i = this.store.selected;
    setText(this.#selectLabel, `key ${i + 1} of ${s.keys.length}`);
    const q = s.keys[i];
    setText(this.#badge, q ? `key ${i + 1}: [${q.map((v) => v.toFixed(3)).join(', ')}]` : '');
    this.updateHint();
    const label = `Key frames, ${this.#mode} view. Key ${i + 1} of ${s.keys.length} selected. Use [ and ] to select, arrow keys to move, + to add, Delete to remove.`;
    if (this.#viewBox.getAttribute('aria-label') !== label) this.#viewBox.setAttribute('aria-label', label);
    this.#view?.setSelected(i);
    if (this.#view && this.#mode === 'sphere' && s.fields?.omega) this.pushArrows();
    if (this.#object && q) {
      this.#object.setRotation(q);
    }
  }

  private setMode(mode: Mode): void {
    this.#mode = mode;
    this.#modeSelect.value = mode;
    this.#objectBox.hidden = mode !== 'ball';
    this.#dropLabel.hidden = mode === 'ball';
    if (this.#view) {
      this.disposeViews();
      this.createViews();
    }
    this.onSelection();
  }

  protected override start(): void {
    this.#active = true;
    afterProbe(() => this.startViews());
  }

  private startViews(): void {
    if (!this.#active) return;
    if (this.#webgl === undefined) {
      this.#webgl = webglOrNote(this.#viewBox, 'This browser has no WebGL, so the 3-D sphere is not shown. The keys can still be edited from the keyboard and the buttons below, and the charts and numbers still work.');
      if (!this.#webgl) {
        this.#objectBox.replaceChildren();
        this.#modeSelect.disabled = true;
        this.#cameraButton.disabled = true;
      }
    }
    if (!this.#webgl) return;
    if (this.#view) {
      this.#view.resume();
      this.#object?.resume();
      return;
    }
    this.createViews();
  }

  private createViews(): void {
    if (!this.#webgl) return;
    const scene = this.#scene;
    if (!scene) {
      withViews(
        (m) => {
          this.#scene = m;
          if (this.#active && !this.#view) this.createViews();
        },
        (message) => this.store.reportError(message),
      );
      return;
    }
    // A canvas keeps the context of the view it first served, lost once that view is disposed: each
    // new view gets a fresh canvas.
    const canvas = h('canvas');
    this.#canvas.replaceWith(canvas);
    this.#canvas = canvas;
    const mini = h('canvas');
    this.#objectCanvas.replaceWith(mini);
    this.#objectCanvas = mini;
    this.#cursorLayer.replaceChildren();
    const opts = { cursorOverlay: this.#cursorLayer };
    const view: KeyView = this.#mode === 'sphere' ? scene.createSphereView(this.#canvas, opts) : scene.createBallView(this.#canvas, opts);
    this.#view = view;
    if (this.#mode === 'ball') {
      this.#object = scene.createObjectView(this.#objectCanvas);
    }
    this.#ro = new ResizeObserver(() => this.resizeViews());
    this.#ro.observe(this.#viewBox);
    this.#ro.observe(this.#objectBox);
    this.resizeViews();
    this.pushData();
    this.onSelection();
  }

  private resizeViews(): void {
    const r = this.#viewBox.getBoundingClientRect();
    if (r.width > 0 && r.height > 0) this.#view?.resize(r.width, r.height);
    const o = this.#objectBox.getBoundingClientRect();
    if (this.#object && o.width > 0 && o.height > 0) this.#object.resize(o.width, o.height);
  }

  private disposeViews(): void {
    this.#ro?.disconnect();
    this.#ro = undefined;
    this.#view?.dispose();
    this.#view = undefined;
    this.#object?.dispose();
    this.#object = undefined;
  }

  protected override pause(): void {
    this.#active = false;
    this.#view?.suspend();
    this.#object?.suspend();
  }

  protected override destroy(): void {
    this.#active = false;
    this.#gate.dispose();
    this.disposeViews();
    for (const u of this.#listeners) u();
    this.#listeners = [];
  }

  protected onCurves(): void {
    // The hint and the legend under the view set its height: written at once until the first curves are
    // all in (the widget is not shown before, see base.ts), later with the view's draw.
    if (!this.settled) this.updateHint();
    this.#gate.request();
  }

  /** The hint under the view; in the sphere view it says which curves have frames drawn inside it. */
  private updateHint(): void {
    const s = this.store.state;
    const [a, b, c] = keptCoords(s.dropped);
    const hint =
      this.#mode === 'sphere'
        ? `Axes ${a}, ${b}, ${c} (${s.dropped} left out). ${this.insideNote()}Drag a key; drag elsewhere to turn the view; click the view, then the wheel zooms. Keys: [ ] select, arrows move.`
        : 'Rotation vectors (axis·angle) in the ball of radius π. Select a key and drag the R to turn it.';
    setText(this.#hint, hint);
    this.updateLegend();
  }

  /** The legend: the key marks, the current-frame dot and one line per curve in its colour. */
  private updateLegend(): void {
    const curves = [...this.store.curves.values()];
    const key = curves.map((c) => `${c.label}:${c.color}`).join('|');
    if (key === this.#legendKey) return;
    this.#legendKey = key;
    const item = (mark: string, text: string, color?: string) => {
      const li = h('li');
      const m = h('span', `mark ${mark}`);
      m.setAttribute('aria-hidden', 'true');
      if (color) m.style.setProperty('--c', color);
      li.append(m, text);
      return li;
    };
    this.#legend.replaceChildren(
      item('key-selected', 'selected key'),
      item('key', 'other keys'),
      item('cursor', 'current frame (moves with playback)'),
      ...curves.map((c) => item('curve', c.label, c.color)),
    );
  }

  /**
   * Which shown curves have frames inside the sphere (pale dots, as the view counts them: 0.004 of the
   * radius below the surface), and why: off the hyperplane of the view (the dropped coordinate is not
   * 0, as LinEuler's frames, report figure 5.3) or not of unit length (Lerp).
   */
  private insideNote(): string {
    const d = DROPPED.indexOf(this.store.state.dropped);
    const offPlane: string[] = [];
    const offUnit: string[] = [];
    for (const c of this.store.curves.values()) {
      const f = c.curve.frames;
      for (let i = 0; i < f.length; i += 4) {
        let r2 = 0;
        for (let k = 0; k < 4; k++) if (k !== d) r2 += f[i + k] * f[i + k];
        if (r2 < 0.996 * 0.996) {
          (Math.abs(f[i + d]) > 1e-6 ? offPlane : offUnit).push(c.label);
          break;
        }
      }
    }
    const parts: string[] = [];
    if (offPlane.length > 0) parts.push(`${offPlane.join(', ')} leave${offPlane.length === 1 ? 's' : ''} the ${this.store.state.dropped} = 0 hyperplane`);
    if (offUnit.length > 0) parts.push(`${offUnit.join(', ')} ${offUnit.length === 1 ? 'is' : 'are'} not of unit length`);
    return parts.length > 0 ? `Pale dots lie inside the sphere: ${parts.join('; ')}. ` : '';
  }

  /** How many times new curves or keys went to the 3-D view (the browser benchmark reads it). */
  curveDraws = 0;

  /** Pictures of the key view that have reached the page (the browser benchmark reads it; 0 without one). */
  get framesShown(): number {
    return this.#view?.framesShown() ?? 0;
  }

  private pushData(): void {
    if (this.#drag && !this.#drag.arcball) this.showSelection();
    else this.updateHint();
    if (!this.#view) return;
    this.curveDraws++;
    const store = this.store;
    const s = store.state;
    const curves = [...store.curves.values()].map((c) => ({ name: c.method, color: c.color, frames: c.curve.frames, keyIndices: c.curve.keyIndices }));
    if (this.#mode === 'sphere') {
      (this.#view as SphereView).update({ keys: s.keys, dropped: s.dropped, curves, cursorFrame: store.cursor });
      this.pushArrows();
    } else (this.#view as BallView).update({ keys: s.keys, curves, cursorFrame: store.cursor });
    this.#view.setSelected(store.selected);
  }

  /**
   * Each key with a prescribed ω gets an arrow along its velocity ½ω·q (omega.ts), drawn on the side of
   * the sphere where the view draws the key (±q as the first curve passes through it).
   */
  private pushArrows(): void {
    const view = this.#view as SphereView;
    const s = this.store.state;
    const omega = s.fields?.omega;
    const first = this.store.curves.values().next().value;
    const ki = first && first.curve.keyIndices.length === s.keys.length ? first.curve.keyIndices : undefined;
    const tau = meanKeyInterval(keyTimes(s, ki));
    this.#arrows = [];
    const list = [];
    for (let k = 0; omega && k < s.keys.length; k++) {
      const w = omega[k];
      if (!w) continue;
      const q = s.keys[k];
      let sign: 1 | -1 = 1;
      const f = ki ? ki[k] : -1;
      if (first && f >= 0) {
        const fr = first.curve.frames;
        if (q[0] * fr[4 * f] + q[1] * fr[4 * f + 1] + q[2] * fr[4 * f + 2] + q[3] * fr[4 * f + 3] < 0) sign = -1;
      }
      const a = sphereArrow(q, w, tau, s.dropped, sign);
      this.#arrows.push({ key: k, origin: a.origin, sign, tau });
      list.push({ ...a, label: `ω${k + 1}`, color: k === this.store.selected ? '#d97a00' : '#a05a00' });
    }
    view.setArrows(list);
  }

  /** Client coordinates of the tip of key i's ω arrow on the sphere, or null (no ω, ball view, no WebGL). */
  screenPositionOfOmegaTip(i: number): { x: number; y: number } | null {
    this.store.flush();
    this.#gate.flush();
    const a = this.#arrows.findIndex((x) => x.key === i);
    if (a < 0 || this.#mode !== 'sphere' || !this.#view) return null;
    return (this.#view as SphereView).screenPositionOfArrowTip(a);
  }

  /** Index into `#arrows` of the arrow whose tip is within 14 px of the client point, or −1. */
  private pickArrowTip(clientX: number, clientY: number): number {
    if (this.#mode !== 'sphere' || !this.#view) return -1;
    const view = this.#view as SphereView;
    let best = -1;
    let bestD = 14;
    this.#arrows.forEach((_, i) => {
      const p = view.screenPositionOfArrowTip(i);
      const d = p ? Math.hypot(p.x - clientX, p.y - clientY) : Infinity;
      if (d < bestD) {
        best = i;
        bestD = d;
      }
    });
    return best;
  }

  /** Drags key k's ω arrow tip to a client point: the tip moves in the sphere's tangent plane at the key. */
  private dragOmegaTip(k: number, clientX: number, clientY: number): void {
    const a = this.#arrows.find((x) => x.key === k);
    if (!a) return;
    const s = this.store.state;
    const n = Math.hypot(...a.origin) || 1;
    const hit = (this.#view as SphereView).pointOnPlane(clientX, clientY, a.origin, [a.origin[0] / n, a.origin[1] / n, a.origin[2] / n]);
    if (!hit) return;
    const w = omegaFromSphereTip(s.keys[k], hit, a.tau, s.dropped, a.sign, s.fields?.omega?.[k] ?? null);
    this.guard(() => this.store.setFields(withKeyField(s.fields, 'omega', k, w, s.keys.length)));
  }

  override screenPositionOfKey(i: number): { x: number; y: number } | null {
    // Where the key is now, even if its new position has not been computed or drawn yet (a key moved
    // by the keyboard or a script waits for the next frame otherwise).
    this.store.flush();
    this.#gate.flush();
    return this.#view?.screenPositionOfKey(i) ?? null;
  }

  /** Runs a store edit; a rejected one shows in the error box. */
  private guard(fn: () => void): void {
    try {
      fn();
    } catch (e) {
      this.store.reportError(e instanceof Error ? e.message : String(e));
    }
  }

  private on<K extends keyof HTMLElementEventMap>(el: HTMLElement, type: K, fn: (ev: HTMLElementEventMap[K]) => void, opts?: AddEventListenerOptions): void {
    el.addEventListener(type, fn as EventListener, opts);
    this.#listeners.push(() => el.removeEventListener(type, fn as EventListener, opts));
  }

  private wireInput(): void {
    const box = this.#viewBox;
    // Capture phase, so a grabbed key never reaches the camera controls listening on the canvas.
    this.on(
      box,
      'pointerdown',
      (ev) => {
        if (!this.#view || ev.button > 0) return;
        this.#gate.flush();
        const tip = this.pickArrowTip(ev.clientX, ev.clientY);
        if (tip >= 0) {
          ev.stopPropagation();
          ev.preventDefault();
          box.focus({ preventScroll: true });
          const key = this.#arrows[tip].key;
          this.store.select(key);
          this.#drag = { key, pointer: ev.pointerId, keep: 0, omega: true };
          box.setPointerCapture(ev.pointerId);
          this.#view.setDragging(true);
          return;
        }
        const k = this.#view.pickKey(ev.clientX, ev.clientY);
        if (k < 0) return;
        ev.stopPropagation();
        ev.preventDefault();
        box.focus({ preventScroll: true });
        this.store.select(k);
        const q = this.store.state.keys[k];
        const keep = q[DROPPED.indexOf(this.store.state.dropped)];
        this.#drag = { key: k, pointer: ev.pointerId, keep: Math.abs(keep) < 0.999 ? keep : 0 };
        box.setPointerCapture(ev.pointerId);
        box.classList.add('dragging');
        this.#view.setDragging(true);
        this.#view.setMoving(true);
      },
      { capture: true },
    );
    this.on(
      box,
      'pointermove',
      (ev) => {
        const d = this.#drag;
        if (!this.#view) return;
        if (!d) {
          if (ev.buttons === 0) this.#view.setHover(this.#view.pickKey(ev.clientX, ev.clientY));
          return;
        }
        if (ev.pointerId !== d.pointer) return;
        ev.stopPropagation();
        if (this.#mode !== 'sphere') return;
        if (d.omega) return this.dragOmegaTip(d.key, ev.clientX, ev.clientY);
        const p = (this.#view as SphereView).pointOnSphere(ev.clientX, ev.clientY, true);
        if (!p) return;
        this.guard(() => this.store.setKey(d.key, liftFromSphere(p, this.store.state.dropped, d.keep)));
      },
      { capture: true },
    );
    const end = (ev: PointerEvent) => {
      const d = this.#drag;
      if (!d || ev.pointerId !== d.pointer) return;
      this.#drag = undefined;
      if (box.hasPointerCapture(ev.pointerId)) box.releasePointerCapture(ev.pointerId);
      box.classList.remove('dragging');
      this.#view?.setDragging(false);
      this.#view?.setMoving(false);
      this.onState();
    };
    this.on(box, 'pointerup', end, { capture: true });
    this.on(box, 'pointercancel', end, { capture: true });
    this.on(box, 'keydown', (ev) => this.onKey(ev));

    // Touch: the canvas lets the browser scroll the page on a vertical swipe (touch-action pan-y, set by
    // scene/plot.ts), so a page with a sphere can be scrolled past it. A touch that lands on a key, or a
    // second finger (orbit and pinch), is kept from the browser: cancelling touchstart stops the scroll.
    this.on(
      box,
      'touchstart',
      (ev) => {
        if (!this.#view) return;
        const t = ev.touches[0];
        if (ev.touches.length > 1 || (t && this.#view.pickKey(t.clientX, t.clientY) >= 0)) ev.preventDefault();
      },
      { capture: true, passive: false },
    );
    // A mouse wheel over the view scrolls the page until the view is clicked or focused; then it zooms
    // (OrbitControls listens on the canvas, below this capturing listener).
    this.on(box, 'pointerdown', () => box.focus({ preventScroll: true }));
    this.on(
      box,
      'wheel',
      (ev) => {
        if (!box.matches(':focus')) ev.stopPropagation();
      },
      { capture: true },
    );

    // Arcball on the R (ball mode): turns the selected key.
    const ob = this.#objectBox;
    // The R is the selected key's handle: a touch on it turns the key and never scrolls the page.
    ob.style.touchAction = 'none';
    this.on(ob, 'pointerdown', (ev) => {
      if (!this.#object) return;
      ev.preventDefault();
      ob.setPointerCapture(ev.pointerId);
      this.#drag = { key: this.store.selected, pointer: ev.pointerId, keep: 0, arcball: true };
      this.#object.arcball.begin(ev.clientX, ev.clientY);
    });
    this.on(ob, 'pointermove', (ev) => {
      const d = this.#drag;
      if (!d || !d.arcball || ev.pointerId !== d.pointer || !this.#object) return;
      // The arcball gives the turn since the previous move, in world coordinates: apply it after the key.
      const r = this.#object.arcball.move(ev.clientX, ev.clientY);
      this.guard(() => this.store.setKey(d.key, mul(r, this.store.state.keys[d.key])));
    });
    const endBall = (ev: PointerEvent) => {
      const d = this.#drag;
      if (!d || ev.pointerId !== d.pointer) return;
      this.#drag = undefined;
      this.#object?.arcball.end();
      this.onState();
    };
    this.on(ob, 'pointerup', endBall);
    this.on(ob, 'pointercancel', endBall);
  }

  private onKey(ev: KeyboardEvent): void {
    const store = this.store;
    const i = store.selected;
    const step = (ev.shiftKey ? 10 : ev.altKey ? 0.5 : 2) * DEG;
    const move = (dx: number, dy: number) => this.guard(() => store.setKey(i, this.nudge(store.state.keys[i], dx * step, dy * step)));
    let handled = true;
    switch (ev.key) {
      case '[':
        store.select(i - 1);
        break;
      case ']':
        store.select(i + 1);
        break;
      case 'ArrowLeft':
        move(-1, 0);
        break;
      case 'ArrowRight':
        move(1, 0);
        break;
      case 'ArrowUp':
        move(0, 1);
        break;
      case 'ArrowDown':
        move(0, -1);
        break;
      case '+':
      case '=':
      case 'Insert':
        this.guard(() => store.addKeyAfter(i));
        break;
      case 'Delete':
      case 'Backspace':
        this.guard(() => store.deleteKey(i));
        break;
      case '<':
        this.guard(() => store.moveKey(i, -1));
        break;
      case '>':
        this.guard(() => store.moveKey(i, 1));
        break;
      case 'Home':
        this.#view?.resetCamera();
        break;
      default:
        handled = false;
    }
    if (handled) {
      ev.preventDefault();
      ev.stopPropagation();
    }
  }

  /**
   * Moves a key by a small step. On the sphere, where the key faces the camera: along the screen (the
   * key's handle moves by dx, dy steps of STEP_PX pixels and is lifted back onto the sphere), so the
   * arrows mean what they show from any camera angle. For a key on the far side, or without WebGL:
   * longitude (dx) about the third kept axis and latitude (dy) towards it. In the ball: a turn of the
   * rotation itself about the world y axis (dx) and x axis (dy).
   */
  private nudge(q: Quat, dx: number, dy: number): Quat {
    if (this.#mode === 'ball') {
      const r = dx !== 0 ? fromAxisAngle([0, 1, 0], dx) : fromAxisAngle([1, 0, 0], -dy);
      return mul(r, q);
    }
    const viaScreen = this.nudgeOnScreen(q, dx / DEG, dy / DEG);
    if (viaScreen) return viaScreen;
    const dropped = this.store.state.dropped;
    const keepRaw = q[DROPPED.indexOf(dropped)];
    const keep = Math.abs(keepRaw) < 0.999 ? keepRaw : 0;
    let [a, b, c] = project(q, dropped);
    if (dx !== 0) {
      const cs = Math.cos(dx);
      const sn = Math.sin(dx);
      [a, b] = [cs * a - sn * b, sn * a + cs * b];
    }
    if (dy !== 0) {
      const rho = Math.hypot(a, b);
      const lat = Math.atan2(c, rho) + dy;
      const lim = Math.PI / 2 - 1e-3;
      const l = Math.max(-lim, Math.min(lim, lat));
      const r = Math.hypot(a, b, c);
      const ua = rho > 1e-12 ? a / rho : 1;
      const ub = rho > 1e-12 ? b / rho : 0;
      [a, b, c] = [r * Math.cos(l) * ua, r * Math.cos(l) * ub, r * Math.sin(l)];
    }
    return liftFromSphere([a, b, c], dropped, keep);
  }

  /** The screen-relative step of `nudge`, or null when the key is hidden behind the sphere (or no view). */
  private nudgeOnScreen(q: Quat, stepsX: number, stepsY: number): Quat | null {
    const view = this.#view as SphereView | undefined;
    const i = this.store.selected;
    // The handle must be where the key is now: a previous press may not have been drawn yet (curves
    // are computed once per frame), so bring the view up to date first.
    this.store.flush();
    this.#gate.flush();
    const at = view?.screenPositionOfKey(i);
    if (!view || !at) return null;
    const dropped = this.store.state.dropped;
    const here = view.pointOnSphere(at.x, at.y);
    const p = project(q, dropped);
    const r = Math.hypot(...p) || 1;
    // The front hit under the handle is the key itself only if the key faces the camera.
    if (!here || Math.hypot(here[0] - p[0] / r, here[1] - p[1] / r, here[2] - p[2] / r) > 0.02) return null;
    const target = view.pointOnSphere(at.x + stepsX * STEP_PX, at.y - stepsY * STEP_PX, true);
    if (!target) return null;
    const keepRaw = q[DROPPED.indexOf(dropped)];
    return liftFromSphere(target, dropped, Math.abs(keepRaw) < 0.999 ? keepRaw : 0);
  }
}
