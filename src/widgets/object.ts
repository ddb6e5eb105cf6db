/**
 * `<quat-object>`: the letter R turned through the interpolated rotations (report section 5.1), with
 * play, pause, loop, speed, a frame scrubber and optional ghosts at the key frames. Autoplay is off
 * when the reader asks for reduced motion.
 */
import type { Quat } from '../lib/quat/types.ts';
import type { ObjectView } from '../scene/object.ts';
import { afterProbe, probeSoon, webglOrNote, withViews } from './views.ts';
import { DrawGate, followerIntervalMs, solving } from './draw-gate.ts';
import { methodLabel } from '../charts/palette.ts';
import { QuatElement, button, h, setText, setValue } from './base.ts';
import type { WidgetStore } from './store.ts';
import { frameTime, keyTimes, meanKeyInterval } from './omega.ts';
import { withKeyField } from './key-fields.ts';

/** Length of the ω arrow for one radian per mean key interval: the letter's own axes' length. */
const OMEGA_LENGTH = 1.45;

/** Playback rate at speed 1: frames of the curve per second. */
const BASE_FPS = 60;
/** Longest wait, ms from the view's start, of an autoplay for the page to settle (`autoplayWhenSettled`). */
const AUTOPLAY_LATEST_MS = 3000;

export class QuatObjectElement extends QuatElement {
  static override get observedAttributes(): string[] {
    return [...super.observedAttributes, 'autoplay', 'ghosts'];
  }

  #view: ObjectView | undefined;
  /** Between start() and pause()/destroy(): the view is wanted. */
  #active = false;
  #viewBox!: HTMLDivElement;
  #canvas!: HTMLCanvasElement;
  #badge!: HTMLParagraphElement;
  #play!: HTMLButtonElement;
  #loop!: HTMLInputElement;
  #ghosts!: HTMLInputElement;
  #speed!: HTMLSelectElement;
  #scrub!: HTMLInputElement;
  #readout!: HTMLSpanElement;
  #methodSelect!: HTMLSelectElement;
  #playing = false;
  #raf = 0;
  #last = 0;
  #position = 0;
  /** Whether there is WebGL: unknown until the view is first wanted (views.ts `webglOrNote`). */
  #webgl: boolean | undefined;
  #ro: ResizeObserver | undefined;
  #autoplayPending = true;
  /** Stops an autoplay still waiting for the page to settle (`autoplayWhenSettled`). */
  #autoplayCancel: (() => void) | undefined;
  /** Frames drawn by playback since the last reset (the benchmark reads it). */
  framesDrawn = 0;

  protected build(): void {
    if (!this.embedded) this.frame.append(h('p', 'frame-title', 'The rotating object'));
    this.#viewBox = h('div', 'view object-view');
    this.#canvas = h('canvas');
    this.#canvas.setAttribute('role', 'img');
    this.#canvas.setAttribute('aria-label', 'The letter R, rotated by the interpolated rotation of the current frame');
    this.#badge = h('p', 'badge');
    this.#viewBox.append(this.#canvas, this.#badge);
    probeSoon();

    const bar = h('div', 'toolbar');
    this.#play = button('Play', 'Play or pause the animation (Space on the view)', () => this.toggle());
    this.#play.setAttribute('aria-pressed', 'false');
    this.#scrub = h('input');
    this.#scrub.type = 'range';
    this.#scrub.min = '0';
    this.#scrub.step = '1';
    this.#scrub.setAttribute('aria-label', 'Frame');
    this.#scrub.addEventListener('input', () => {
      this.pausePlayback();
      this.#position = Number(this.#scrub.value);
      this.store.setCursor(this.#position);
    });
    this.#readout = h('span', 'readout');
    const loopLabel = h('label', undefined, 'Loop');
    this.#loop = h('input');
    this.#loop.type = 'checkbox';
    this.#loop.checked = true;
    loopLabel.prepend(this.#loop);
    const ghostLabel = h('label', undefined, 'Ghosts');
    this.#ghosts = h('input');
    this.#ghosts.type = 'checkbox';
    this.#ghosts.checked = this.getAttribute('ghosts') !== 'off';
    this.#ghosts.addEventListener('change', () => this.pushGhosts());
    ghostLabel.prepend(this.#ghosts);
    const speedLabel = h('label', undefined, 'Speed');
    this.#speed = h('select');
    for (const s of ['0.25', '0.5', '1', '2', '4']) this.#speed.append(new Option(`${s}×`, s, false, s === '1'));
    speedLabel.append(this.#speed);
    const methodLabelEl = h('label', undefined, 'Curve');
    this.#methodSelect = h('select');
    this.#methodSelect.setAttribute('aria-label', 'Which method’s curve turns the object');
    this.#methodSelect.addEventListener('change', () => this.showFrame());
    methodLabelEl.append(this.#methodSelect);
    bar.append(this.#play, this.#scrub, this.#readout, loopLabel, speedLabel, methodLabelEl, ghostLabel);
    this.frame.append(this.#viewBox, bar);
    // The view is focusable: Space plays or pauses, ← → step one frame (Shift: ten), Home / End jump
    // to the first / last frame. Keys pressed in the toolbar's own controls are theirs.
    this.#viewBox.tabIndex = 0;
    this.#viewBox.setAttribute('role', 'application');
    this.#viewBox.setAttribute('aria-roledescription', 'animation');
    this.#viewBox.setAttribute('aria-label', 'The rotating letter R. Space plays or pauses, arrow keys step through the frames, Home and End jump to the ends.');
    this.#viewBox.addEventListener('keydown', (ev) => this.onKey(ev));
    this.wireOmegaDrag();
  }

  /** The arrow's length per unit of ω: the mean interval between keys (omega.ts), times OMEGA_LENGTH. */
  private omegaScale(): number {
    const s = this.store.state;
    const first = this.store.curves.values().next().value;
    return meanKeyInterval(keyTimes(s, first?.curve.keyIndices.length === s.keys.length ? first.curve.keyIndices : undefined));
  }

  /** The key whose ω the letter shows: the selected one if it has ω, else the first key with one; −1 for none. */
  private omegaKey(): number {
    const omega = this.store.state.fields?.omega;
    if (!omega) return -1;
    return omega[this.store.selected] ? this.store.selected : omega.findIndex((w) => w !== null);
  }

  /** A key's prescribed ω as an arrow from the letter's centre (world frame: ω is spatial): see omegaKey. */
  private pushOmega(): void {
    if (!this.#view) return;
    const k = this.omegaKey();
    const w = k >= 0 ? this.store.state.fields?.omega?.[k] : undefined;
    const tau = this.omegaScale() * OMEGA_LENGTH;
    this.#view.setArrows(w ? [{ origin: [0, 0, 0], vector: [w[0] * tau, w[1] * tau, w[2] * tau], label: `ω${k + 1}`, color: '#d97a00' }] : []);
  }

  /** Client coordinates of the ω arrow's tip (see omegaKey), or null when no key has ω. */
  screenPositionOfOmegaTip(): { x: number; y: number } | null {
    this.store.flush();
    return this.#view?.screenPositionOfArrowTip(0) ?? null;
  }

  /** Dragging the arrow's tip sets the selected key's ω: the tip moves in the plane facing the camera. */
  private wireOmegaDrag(): void {
    const box = this.#viewBox;
    let drag: { pointer: number; key: number } | undefined;
    box.addEventListener('pointerdown', (ev) => {
      const tip = this.screenPositionOfOmegaTip();
      if (!tip || Math.hypot(tip.x - ev.clientX, tip.y - ev.clientY) > 16) return;
      ev.preventDefault();
      drag = { pointer: ev.pointerId, key: this.omegaKey() };
      box.setPointerCapture(ev.pointerId);
    });
    box.addEventListener('pointermove', (ev) => {
      const view = this.#view;
      const s = this.store.state;
      const w = s.fields?.omega?.[drag?.key ?? -1];
      if (!drag || ev.pointerId !== drag.pointer || !view || !w) return;
      const tau = this.omegaScale() * OMEGA_LENGTH;
      const hit = view.pointFacingCamera(ev.clientX, ev.clientY, [w[0] * tau, w[1] * tau, w[2] * tau]);
      if (!hit) return;
      const next: [number, number, number] = [hit[0] / tau, hit[1] / tau, hit[2] / tau];
      const key = drag.key;
      this.store.tryEdit(() => this.store.setFields(withKeyField(s.fields, 'omega', key, next, s.keys.length)));
    });
    const end = (ev: PointerEvent) => {
      if (!drag || ev.pointerId !== drag.pointer) return;
      drag = undefined;
      if (box.hasPointerCapture(ev.pointerId)) box.releasePointerCapture(ev.pointerId);
    };
    box.addEventListener('pointerup', end);
    box.addEventListener('pointercancel', end);
  }

  private onKey(ev: KeyboardEvent): void {
    const store = this.store;
    const step = ev.shiftKey ? 10 : 1;
    const go = (f: number) => {
      this.pausePlayback();
      this.#position = Math.max(0, Math.min(store.state.frames - 1, f));
      store.setCursor(this.#position);
    };
    switch (ev.key) {
      case ' ':
      case 'k':
        this.toggle();
        break;
      case 'ArrowRight':
        go(store.cursor + step);
        break;
      case 'ArrowLeft':
        go(store.cursor - step);
        break;
      case 'Home':
        go(0);
        break;
      case 'End':
        go(store.state.frames - 1);
        break;
      default:
        return;
    }
    ev.preventDefault();
    ev.stopPropagation();
  }

  protected override subscribe(store: WidgetStore): void {
    this.listen(store, 'cursor', () => {
      if (!this.#playing) this.#position = store.cursor;
      this.showFrame();
    });
    this.listen(store, 'state', () => {
      this.pushGhosts();
      this.pushOmega();
    });
    this.listen(store, 'selection', () => this.pushOmega());
  }

  /** Whether the reader asked the system for less motion. */
  private reducedMotion(): boolean {
    return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
  }

  protected override start(): void {
    this.#active = true;
    afterProbe(() => this.startView());
  }

  private startView(): void {
    if (!this.#active) return;
    this.#webgl ??= webglOrNote(this.#viewBox, 'This browser has no WebGL, so the rotating letter R is not shown. The frame scrubber, the charts and the numbers still work.', [this.#badge]);
    if (this.#webgl) {
      if (this.#view) this.#view.resume();
      else {
        withViews(
          (m) => {
            if (!this.#active || this.#view) return;
            this.#view = m.createObjectView(this.#canvas);
            this.#ro = new ResizeObserver(() => this.resizeView());
            this.#ro.observe(this.#viewBox);
            this.resizeView();
            this.pushGhosts();
            this.pushOmega();
            this.showFrame();
            if (this.#playing) this.#view.setMoving(true);
          },
          (message) => this.store.reportError(message),
        );
      }
    }
    this.showFrame();
    const autoplay = this.getAttribute('autoplay') !== 'off';
    if (this.#autoplayPending && autoplay && !this.reducedMotion()) this.autoplayWhenSettled();
    this.#autoplayPending = false;
  }

  /**
   * Autoplay, once the page has settled: when the widget's curves are all final (Spring's included, or
   * failed), at the browser's next idle moment, and at the latest AUTOPLAY_LATEST_MS after the view
   * started. Playback draws a picture every animation frame, and without a GPU each one is drawn by
   * the CPU (about 20 ms of the GPU process's time at 1280 wide, near two cores' worth at 56 pictures a
   * second); started at once, it competed with the page's own set-up for the cores: in the heaviest
   * configuration (200 keys, 5,000 frames, every method) tasks of 50–60 ms of CPU took 500–600 ms.
   * Play or Pause (`playPlayback`, `pausePlayback`: the button, the scrubber, the keys) before then cancel
   * it; the view leaving the screen puts it off until the view is back.
   */
  private autoplayWhenSettled(): void {
    this.#autoplayCancel?.();
    const store = this.store;
    let idle = 0;
    let latest = 0;
    let off: (() => void) | undefined;
    const cancel = () => {
      off?.();
      off = undefined;
      clearTimeout(latest);
      if (idle && typeof cancelIdleCallback === 'function') cancelIdleCallback(idle);
      else clearTimeout(idle);
      if (this.#autoplayCancel === cancel) this.#autoplayCancel = undefined;
    };
    const go = () => {
      cancel();
      if (this.#active && !this.#playing) this.playPlayback();
    };
    const whenIdle = () => {
      off?.();
      off = undefined;
      if (idle) return;
      idle = typeof requestIdleCallback === 'function' ? requestIdleCallback(go, { timeout: 1000 }) : window.setTimeout(go, 200);
    };
    const settled = () => !store.computing && store.changeDetail().pending.length === 0;
    this.#autoplayCancel = cancel;
    latest = window.setTimeout(go, AUTOPLAY_LATEST_MS);
    if (settled()) whenIdle();
    else off = store.on('curves', () => settled() && whenIdle());
  }

  private resizeView(): void {
    const r = this.#viewBox.getBoundingClientRect();
    if (r.width > 0 && r.height > 0) this.#view?.resize(r.width, r.height);
  }

  protected override pause(): void {
    this.#active = false;
    // An autoplay that had not begun yet begins when the view is back.
    const waiting = this.#autoplayCancel !== undefined;
    this.pausePlayback();
    if (waiting) this.#autoplayPending = true;
    this.#view?.suspend();
  }

  protected override destroy(): void {
    this.#active = false;
    this.#gate.dispose();
    this.pausePlayback();
    this.#ro?.disconnect();
    this.#ro = undefined;
    this.#view?.dispose();
    this.#view = undefined;
    this.#autoplayPending = true;
  }

  get playing(): boolean {
    return this.#playing;
  }

  toggle(): void {
    if (this.#playing) this.pausePlayback();
    else this.playPlayback();
  }

  /** Starts playback (an autoplay still waiting to begin is then not needed). */
  playPlayback(): void {
    this.#autoplayCancel?.();
    if (this.#playing) return;
    const n = this.store.state.frames;
    if (this.#position >= n - 1) this.#position = 0;
    this.#playing = true;
    this.#play.textContent = 'Pause';
    this.#play.setAttribute('aria-pressed', 'true');
    this.#last = performance.now();
    this.#view?.setMoving(true);
    const tick = (t: number) => {
      if (!this.#playing) return;
      const dt = Math.min(0.1, (t - this.#last) / 1000);
      this.#last = t;
      const n = this.store.state.frames;
      this.#position += dt * BASE_FPS * Number(this.#speed.value);
      if (this.#position > n - 1) {
        if (this.#loop.checked) this.#position = 0;
        else {
          this.#position = n - 1;
          this.pausePlayback();
        }
      }
      this.store.setCursor(Math.floor(this.#position));
      this.framesDrawn++;
      this.#raf = requestAnimationFrame(tick);
    };
    this.#raf = requestAnimationFrame(tick);
  }

  /** Stops playback, and an autoplay still waiting to begin or not yet asked for (the view not started). */
  pausePlayback(): void {
    this.#autoplayCancel?.();
    this.#autoplayPending = false;
    if (!this.#playing) return;
    this.#playing = false;
    cancelAnimationFrame(this.#raf);
    this.#view?.setMoving(false);
    this.#play.textContent = 'Play';
    this.#play.setAttribute('aria-pressed', 'false');
  }

  /** The method whose curve turns the object: the one picked, else the first shown. */
  private currentMethod(): string | undefined {
    const curves = this.store.curves;
    const v = this.#methodSelect.value;
    if (curves.has(v)) return v;
    return curves.keys().next().value;
  }

  /** The rotation of frame f of the shown curve, normalized (LinEuler and Lerp frames may be off S³). */
  rotationAt(f: number): Quat | undefined {
    const m = this.currentMethod();
    const c = m ? this.store.curves.get(m) : undefined;
    if (!c) return undefined;
    const fr = c.curve.frames;
    const i = Math.max(0, Math.min(fr.length / 4 - 1, f));
    const q = [fr[4 * i], fr[4 * i + 1], fr[4 * i + 2], fr[4 * i + 3]];
    const n = Math.hypot(...q);
    return n > 0 ? (q.map((v) => v / n) as unknown as Quat) : undefined;
  }

  private showFrame(): void {
    const store = this.store;
    const f = store.cursor;
    const n = store.state.frames;
    setValue(this.#scrub, String(n - 1), 'max');
    setValue(this.#scrub, String(f));
    setText(this.#readout, store.state.fields?.times ? `frame ${f} / ${n - 1}, t = ${frameTime(store.state, f).toFixed(2)}` : `frame ${f} / ${n - 1}`);
    const q = this.rotationAt(f);
    if (q) {
      this.#view?.setRotation(q);
      const m = this.currentMethod();
      setText(this.#badge, `${m ? methodLabel(m) : ''} q = [${q.map((v) => v.toFixed(3)).join(', ')}]`);
    }
  }

  private pushGhosts(): void {
    if (!this.#view) return;
    this.#view.setGhosts(this.#ghosts.checked ? this.store.state.keys.slice() : []);
  }

  /** The object view (the explorer's GIF export renders through it). */
  get view(): ObjectView | undefined {
    return this.#view;
  }

  /** New curves are drawn once per frame, together with Spring's answer when it is on its way. */
  readonly #gate = new DrawGate(
    () => this.showFrame(),
    () => solving(this.store),
    { minIntervalMs: followerIntervalMs },
  );

  protected onCurves(): void {
    const methods = [...this.store.curves.keys()];
    const cur = this.#methodSelect.value;
    const same = methods.length === this.#methodSelect.options.length && methods.every((m, i) => this.#methodSelect.options[i].value === m);
    if (!same) {
      this.#methodSelect.replaceChildren(...methods.map((m) => new Option(methodLabel(m), m)));
      if (methods.includes(cur)) this.#methodSelect.value = cur;
    }
    this.#gate.request();
  }
}
