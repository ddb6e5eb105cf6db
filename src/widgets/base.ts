/**
 * The base class of every quatlab custom element: the shared element API (attributes `keys`, `preset`,
 * `methods`, `frames`, …; properties `keys` and `curves`; the `change` event; `screenPositionOfKey`),
 * the shadow root with the shared styles, the error box, and starting/pausing with visibility.
 */
import { InputError } from '../lib/quat/errors.ts';
import { normalize } from '../lib/quat/algebra.ts';
import type { Quat } from '../lib/quat/types.ts';
import css from './widgets.css?inline';
import { h } from './dom.ts';
import { createEmbedCodePanel } from './embed-code.ts';
import { createEngine } from './engine.ts';
import { WidgetStore, type StoreEvent } from './store.ts';
import { decodeState, defaultState, type WidgetState } from './url-state.ts';

/** Attributes every widget reads; their values are untrusted text. */
export const COMMON_ATTRIBUTES = ['keys', 'preset', 'methods', 'frames', 'distribute', 'dropped', 'solver', 'ck'] as const;

export { h } from './dom.ts';

/**
 * Sets an element's text only when it differs. Assigning `textContent`, even the same text, replaces
 * the text node, and the page is laid out and repainted again: readouts run on every step of a drag.
 */
export function setText(el: Element, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

/** Sets a form control's value (or an attribute, when `attr` is given) only when it differs (see setText). */
export function setValue(el: HTMLInputElement | HTMLSelectElement, value: string, attr?: string): void {
  if (attr === undefined) {
    if (el.value !== value) el.value = value;
  } else if (el.getAttribute(attr) !== value) el.setAttribute(attr, value);
}

/** A labelled button. */
export function button(label: string, title: string, onClick: () => void): HTMLButtonElement {
  const b = h('button', undefined, label);
  b.type = 'button';
  b.title = title;
  // A worded button is named by its words (what a speech-input user says); the title describes it.
  // A symbol (◀ ▶) is named by the title.
  if (!/[\p{L}\p{N}]/u.test(label)) b.setAttribute('aria-label', title);
  b.addEventListener('click', onClick);
  return b;
}

/** The error box every widget and figure shows its rejected input in (hidden while empty). */
export function createErrorBox(): HTMLDivElement {
  const box = h('div', 'errors');
  box.hidden = true;
  box.setAttribute('role', 'alert');
  return box;
}

/** Lists `errors` in `box` as text (never as HTML); with `onDismiss`, a × button that calls it. */
export function showErrorList(box: HTMLElement, errors: readonly string[], onDismiss?: () => void): void {
  box.replaceChildren();
  box.hidden = errors.length === 0;
  if (errors.length === 0) return;
  box.append(h('p', 'title', errors.length === 1 ? 'Something in the input was not accepted:' : 'Some of the input was not accepted:'));
  const ul = h('ul');
  for (const e of errors) ul.append(h('li', undefined, e));
  box.append(ul);
  if (onDismiss) {
    const close = button('×', 'Dismiss these messages', onDismiss);
    close.className = 'close';
    box.append(close);
  }
}

/**
 * Calls `onChange` as `el` comes within `margin` of the viewport and leaves it (at once with true where
 * there is no IntersectionObserver); the returned function stops watching.
 */
export function watchVisibility(el: Element, margin: string, onChange: (visible: boolean) => void): () => void {
  if (typeof IntersectionObserver !== 'function') {
    onChange(true);
    return () => {};
  }
  const io = new IntersectionObserver((entries) => onChange(entries[entries.length - 1].isIntersecting), { rootMargin: margin });
  io.observe(el);
  return () => io.disconnect();
}

/** Checks an array of `[w, x, y, z]` (the `keys` property) and returns unit quaternions. */
export function parseKeyArray(value: unknown, where = 'keys'): Quat[] {
  if (!Array.isArray(value)) throw new InputError(`${where}: expected an array of [w, x, y, z]`);
  return value.map((q, i) => {
    if (!Array.isArray(q) || q.length !== 4) throw new InputError(`${where}: key ${i} is not [w, x, y, z]`);
    const bad = q.findIndex((c) => typeof c !== 'number' || !Number.isFinite(c));
    if (bad >= 0) throw new InputError(`${where}: key ${i} component ${'wxyz'[bad]} is not a finite number`);
    if (q.every((c) => c === 0)) throw new InputError(`${where}: key ${i} is the zero quaternion, which is no rotation`);
    return normalize(q as unknown as Quat);
  });
}

export abstract class QuatElement extends HTMLElement {
  static get observedAttributes(): string[] {
    return [...COMMON_ATTRIBUTES];
  }

  protected readonly shadow: ShadowRoot;
  protected readonly frame: HTMLDivElement;
  protected readonly errorBox: HTMLDivElement;
  #store: WidgetStore | undefined;
  #ownsStore = false;
  #embedded = false;
  #built = false;
  #running = false;
  #visible = false;
  #unwatch: (() => void) | undefined;
  #unsubscribe: (() => void)[] = [];

  constructor() {
    super();
    this.shadow = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = css;
    this.frame = h('div', 'frame');
    this.errorBox = createErrorBox();
    this.shadow.append(style, this.frame);
  }

  /** The state store; created on first use from the attributes unless one was given with `useStore`. */
  get store(): WidgetStore {
    if (!this.#store) {
      this.#store = new WidgetStore(createEngine(), defaultState());
      this.#ownsStore = true;
      // Spring waits until the widget is first near the viewport, or a script reads `curves`.
      if (!this.#visible) this.#store.holdSolves(true);
      this.applyAttributes();
    }
    return this.#store;
  }

  /** Shares `store` with a composing widget (the explorer); `embedded` hides this element's own frame and error box. */
  useStore(store: WidgetStore, embedded = true): void {
    this.#store = store;
    this.#ownsStore = false;
    this.#embedded = embedded;
    if (embedded) this.setAttribute('embedded', '');
  }

  get embedded(): boolean {
    return this.#embedded;
  }

  /** The key frames as `[w, x, y, z]` arrays (a copy). Setting validates, normalizes and recomputes. */
  get keys(): number[][] {
    return this.store.state.keys.map((q) => [q[0], q[1], q[2], q[3]]);
  }

  set keys(value: number[][]) {
    try {
      this.store.set({ keys: parseKeyArray(value), preset: undefined });
      this.store.clearErrors();
    } catch (e) {
      this.store.reportError(e instanceof Error ? e.message : String(e));
      throw e;
    }
  }

  /** Method → `{ frames, keyIndices, energy }` for the curves shown now (read-only copies). */
  get curves(): Record<string, { frames: number[][]; keyIndices: number[]; energy: number }> {
    // A script asking for the curves wants Spring's too, seen or not (it arrives with a `change` event).
    if (this.#ownsStore) this.store.holdSolves(false);
    return this.store.curvesSnapshot();
  }

  /** Client coordinates of key i's handle, or null when this widget draws no handles (or i is hidden). */
  screenPositionOfKey(_i: number): { x: number; y: number } | null {
    return null;
  }

  connectedCallback(): void {
    const store = this.store;
    if (!this.#built) {
      this.#built = true;
      this.build();
      if (!this.#embedded) {
        this.frame.prepend(this.errorBox);
        // "Embed code" for this widget's current state; `no-embed-code` leaves it out.
        if (!this.hasAttribute('no-embed-code')) this.frame.append(createEmbedCodePanel({ element: this, state: () => this.store.state, stateAttributes: COMMON_ATTRIBUTES }));
      }
    }
    this.listen(store, 'curves', () => {
      this.onCurves();
      this.dispatchEvent(new CustomEvent('change', { bubbles: true, detail: { methods: [...store.curves.keys()] } }));
    });
    this.listen(store, 'error', () => this.renderErrors());
    this.renderErrors();
    this.subscribe(store);
    this.#unwatch = watchVisibility(this, '300px', (v) => this.setVisible(v));
    store.flush();
    this.onCurves();
  }

  disconnectedCallback(): void {
    this.#unwatch?.();
    this.#unwatch = undefined;
    for (const u of this.#unsubscribe) u();
    this.#unsubscribe = [];
    if (this.#running) {
      this.#running = false;
      this.pause();
    }
    this.#visible = false;
    this.destroy();
    this.frame.replaceChildren();
    this.#built = false;
    if (this.#ownsStore) {
      this.#store?.dispose();
      this.#store = undefined;
    }
  }

  /**
   * A changed attribute applies on its own: keys set through the `keys` property stay when a script
   * later sets `methods`, say. A new `preset` brings its keys, and its frame count and c_k unless the
   * element has `frames` or `ck` attributes. Removing an attribute leaves the state as it is.
   */
  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (old === value || value === null || !this.#store || !this.#ownsStore) return;
    this.applyAttributes(name === 'preset' ? ['preset', 'frames', 'ck'] : [name]);
  }

  /** Reads the given common attributes (default: all) onto the current state; rejected values are reported, the rest apply. */
  protected applyAttributes(names: readonly string[] = COMMON_ATTRIBUTES): void {
    const store = this.#store;
    if (!store) return;
    const params = new URLSearchParams();
    for (const a of names) {
      const v = this.getAttribute(a);
      if (v !== null) params.set(a, v);
    }
    const { state, errors } = decodeState(params.toString(), { methods: store.engine.methods, parseJsonKeys: (t) => store.engine.parseKeyText(t, 'keys attribute') }, store.state);
    this.commit(state, errors.map((e) => `attribute ${e}`));
  }

  /** Applies a decoded state and shows its errors (the last good state stays for whatever was rejected). */
  protected commit(state: WidgetState, errors: readonly string[]): void {
    const store = this.store;
    try {
      store.set(state);
      if (errors.length === 0) store.clearErrors();
    } catch (e) {
      store.reportError(e instanceof Error ? e.message : String(e));
    }
    for (const e of errors) store.reportError(e);
  }

  private setVisible(v: boolean): void {
    if (v === this.#visible) return;
    this.#visible = v;
    if (v && this.#ownsStore) this.#store?.holdSolves(false);
    if (v && !this.#running) {
      this.#running = true;
      this.start();
    } else if (!v && this.#running) {
      this.#running = false;
      this.pause();
    }
  }

  /** Subscribes to a store event for the element's connected lifetime. */
  protected listen(store: WidgetStore, type: StoreEvent, fn: () => void): void {
    this.#unsubscribe.push(store.on(type, fn));
  }

  private renderErrors(): void {
    if (this.#embedded) return;
    showErrorList(this.errorBox, this.#store?.errors ?? [], () => this.#store?.clearErrors());
  }

  /** Creates the element's DOM once (no WebGL yet). */
  protected abstract build(): void;
  /** Store events the element wants beyond `curves` and `error`. */
  protected subscribe(_store: WidgetStore): void {}
  /** Redraws for new curves. */
  protected abstract onCurves(): void;
  /** Called when the element comes near the viewport: create or resume views. */
  protected start(): void {}
  /** Called when the element leaves the viewport: suspend views, stop playback. */
  protected pause(): void {}
  /** Called on disconnect: free views, renderers and listeners (the DOM is rebuilt on reconnect). */
  protected destroy(): void {}
}
