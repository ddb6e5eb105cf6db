/**
 * The base class of every quatlab custom element: the shared element API (attributes `keys`, `preset`,
 * `methods`, `frames`, …; properties `keys` and `curves`; the `change` event; `screenPositionOfKey`),
 * the shadow root with the shared styles, the error box, and starting/pausing with visibility.
 */
import { InputError } from '../lib/quat/errors.ts';
import { normalize } from '../lib/quat/algebra.ts';
import type { Quat } from '../lib/quat/types.ts';
import css from './widgets.css?inline';
import { adoptStyles, createErrorBox, h, showErrorList, watchVisibility } from './dom.ts';
import { createEmbedCodePanel } from './embed-code.ts';
import { createEngine } from './engine.ts';
import { WidgetStore, type CurveSnapshot, type StoreEvent } from './store.ts';
import { decodeState, defaultState, type WidgetState } from './url-state.ts';

/**
 * How long a widget stays out of view (beyond the 300 px margin) before its Spring worker is freed: long
 * enough that scrolling past and back keeps it, short enough that a long page holds few threads.
 */
export const WORKER_RELEASE_MS = 5000;

/** Attributes every widget reads; their values are untrusted text. */
export const COMMON_ATTRIBUTES = ['keys', 'preset', 'methods', 'frames', 'distribute', 'dropped', 'solver', 'ck', 'alpha'] as const;

export { button, createErrorBox, h, setText, setValue, showErrorList, watchVisibility } from './dom.ts';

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
  /** What each attribute's current value was rejected for (absent: accepted), so one good attribute never hides another's error. */
  #attributeErrors = new Map<string, string[]>();
  #releaseTimer: ReturnType<typeof setTimeout> | undefined;

  constructor() {
    super();
    this.shadow = this.attachShadow({ mode: 'open' });
    adoptStyles(this.shadow, css);
    this.frame = h('div', 'frame');
    this.errorBox = createErrorBox();
    this.shadow.append(this.frame);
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
      this.reportErrors();
    } catch (e) {
      this.store.reportError(e instanceof Error ? e.message : String(e));
      throw e;
    }
  }

  /**
   * Method → `{ frames, keyIndices, energy, pending }` for the curves of the current state (read-only
   * copies). A Spring curve still being solved has `pending: true`, or is absent until its first iterate.
   */
  get curves(): Record<string, CurveSnapshot> {
    // A script asking for the curves wants Spring's too, seen or not (it arrives with a `change` event).
    if (this.#ownsStore) this.store.holdSolves(false);
    return this.store.curvesSnapshot();
  }

  /**
   * Resolves with `curves` once every method shown has its final curve (at once if it has): for a
   * script that starts listening after the first `change` event, or wants only the finished curves.
   * Like `curves`, it starts a Spring solve that is waiting for the widget to come into view.
   */
  get ready(): Promise<Record<string, CurveSnapshot>> {
    const store = this.store;
    if (this.#ownsStore) store.holdSolves(false);
    return store.whenSettled().then(() => store.curvesSnapshot());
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
      this.settle();
      this.dispatchEvent(new CustomEvent('change', { bubbles: true, detail: store.changeDetail() }));
    });
    this.listen(store, 'error', () => this.renderErrors());
    this.renderErrors();
    this.subscribe(store);
    this.#unwatch = watchVisibility(this, '300px', (v) => this.setVisible(v));
    // The first curves are computed in the tasks after this one, in slices (store.computeSoon: they were
    // 30–50 ms of this task), and the widget is laid out but not painted (visibility: hidden) until the
    // last closed-form curve is in: then its legends and readouts are written, and the views' draws they
    // ask for come in the frame that first shows the widget, so nothing grows after it is seen (a layout
    // shift). A part of a composing widget (`embedded`) leaves that to its parent, which owns the frame
    // around it. What is costly comes later in any case: the charts' first draws at their gates' turns
    // (draw-gate.ts).
    if (!this.#embedded && store.computeSoon()) {
      this.#hidden = true;
      this.frame.style.visibility = 'hidden';
    } else if (!this.#embedded) store.flush();
    if (!store.computing) {
      this.onCurves();
      this.settle();
    }
  }

  /** The frame is hidden until the first curves are in (see connectedCallback). */
  #hidden = false;
  #settled = false;

  /**
   * False until the first curves are all in: until then a widget writes its legends, readouts and figures
   * with every set of curves at once (they set its height, and it is not shown yet), later at its draws.
   */
  protected get settled(): boolean {
    return this.#settled;
  }

  /** After onCurves: once the closed-form curves are all in, the widget is settled and shown. */
  private settle(): void {
    if (this.#settled || this.store.computing) return;
    this.#settled = true;
    this.reveal();
  }

  private reveal(): void {
    this.#hidden = false;
    this.frame.style.visibility = '';
  }

  disconnectedCallback(): void {
    clearTimeout(this.#releaseTimer);
    this.#releaseTimer = undefined;
    this.#unwatch?.();
    this.#unwatch = undefined;
    for (const u of this.#unsubscribe) u();
    this.#unsubscribe = [];
    if (this.#running) {
      this.#running = false;
      this.pause();
    }
    this.#visible = false;
    this.#settled = false;
    this.reveal();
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

  /**
   * Reads the given common attributes (default: all) onto the current state; rejected values are reported,
   * the rest apply. Each error is filed under the attribute it names (every parser's message starts with
   * its parameter's name), so it stays shown until that attribute gets a good value.
   */
  protected applyAttributes(names: readonly string[] = COMMON_ATTRIBUTES): void {
    const store = this.#store;
    if (!store) return;
    const params = new URLSearchParams();
    for (const a of names) {
      const v = this.getAttribute(a);
      if (v !== null) params.set(a, v);
      this.#attributeErrors.delete(a);
    }
    const { state, errors } = decodeState(params.toString(), { methods: store.engine.methods, parseJsonKeys: (t) => store.engine.parseKeyFields(t, 'keys attribute') }, store.state);
    const unfiled: string[] = [];
    for (const e of errors) {
      const name = names.find((a) => e.startsWith(`${a}:`) || e.startsWith(`${a} `));
      if (name === undefined) unfiled.push(`attribute ${e}`);
      else this.#attributeErrors.set(name, [...(this.#attributeErrors.get(name) ?? []), e]);
    }
    this.commit(state, unfiled);
  }

  /** Applies a decoded state and shows its errors (the last good state stays for whatever was rejected). */
  protected commit(state: WidgetState, errors: readonly string[]): void {
    const store = this.store;
    const extra = [...errors];
    try {
      store.set(state);
    } catch (e) {
      extra.unshift(e instanceof Error ? e.message : String(e));
    }
    this.reportErrors(extra);
  }

  /** Shows every attribute's standing error, then `extra`, in place of what the box showed. */
  private reportErrors(extra: readonly string[] = []): void {
    const store = this.store;
    store.clearErrors();
    for (const list of this.#attributeErrors.values()) for (const e of list) store.reportError(`attribute ${e}`);
    for (const e of extra) store.reportError(e);
  }

  private setVisible(v: boolean): void {
    if (v === this.#visible) return;
    this.#visible = v;
    if (v && this.#ownsStore) this.#store?.holdSolves(false);
    clearTimeout(this.#releaseTimer);
    this.#releaseTimer = undefined;
    // Far out of view for a while: free the Spring worker (the curves stay; a new solve starts another).
    if (!v && this.#ownsStore) this.#releaseTimer = setTimeout(() => this.#store?.releaseWorker(), WORKER_RELEASE_MS);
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
