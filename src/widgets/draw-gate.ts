/**
 * When a widget redraws after the curves change. Two rules, both for a key drag with Spring shown:
 *
 * - At most one draw per animation frame, however many `curves` events came in it.
 * - While Spring is solving, wait for its result (up to `maxWaitMs`) instead of drawing the new
 *   closed-form curves next to Spring's stale one and then drawing again when Spring arrives. A warm
 *   solve during a drag answers within a frame or two, so each drag step costs one frame of every view
 *   instead of two; a long solve is still shown live, every `maxWaitMs` at least.
 *
 * Under software WebGL every frame of a 3-D view is drawn by the CPU and read back on the main
 * thread when the page is composited, so a frame saved is tens of milliseconds saved.
 */
export class DrawGate {
  readonly #draw: () => void;
  readonly #waiting: () => boolean;
  readonly #maxWaitMs: number;
  #frame = 0;
  #timer: ReturnType<typeof setTimeout> | undefined;
  /** When the first draw that was held back for the solver was asked for (performance.now()), or −1. */
  #heldSince = -1;
  #requested = false;
  /** The wait is over: the next frame draws whatever there is. */
  #overdue = false;

  /**
   * @param draw       the redraw
   * @param waiting    true while a result is on its way that the next draw should include
   * @param maxWaitMs  longest a draw is held back for it
   */
  constructor(draw: () => void, waiting: () => boolean, maxWaitMs = 40) {
    this.#draw = draw;
    this.#waiting = waiting;
    this.#maxWaitMs = maxWaitMs;
  }

  /** Asks for a draw at the next animation frame (held back while `waiting()`, up to maxWaitMs). */
  request(): void {
    this.#requested = true;
    if (this.#frame) return;
    this.#frame = requestAnimationFrame(() => {
      this.#frame = 0;
      this.#tryDraw();
    });
  }

  /** Draws now if a draw was asked for and has not happened yet (before reading what it would draw). */
  flush(): void {
    if (!this.#requested) return;
    this.#cancel();
    this.#run();
  }

  /** Forgets a pending draw. */
  dispose(): void {
    this.#requested = false;
    this.#heldSince = -1;
    this.#overdue = false;
    this.#cancel();
  }

  #tryDraw(): void {
    if (!this.#requested) return;
    const now = performance.now();
    if (!this.#overdue && this.#waiting()) {
      if (this.#heldSince < 0) this.#heldSince = now;
      const left = this.#maxWaitMs - (now - this.#heldSince);
      if (left > 0) {
        // The solver's answer will ask again; if it is slow, draw what there is when the wait is over.
        if (this.#timer === undefined) {
          this.#timer = setTimeout(() => {
            this.#timer = undefined;
            if (this.#requested && !this.#frame) this.#frame = requestAnimationFrame(() => {
              this.#frame = 0;
              this.#overdue = true;
              this.#tryDraw();
            });
          }, left);
        }
        return;
      }
    }
    this.#cancel();
    this.#run();
  }

  #run(): void {
    this.#requested = false;
    this.#heldSince = -1;
    this.#overdue = false;
    this.#draw();
  }

  #cancel(): void {
    if (this.#frame) cancelAnimationFrame(this.#frame);
    this.#frame = 0;
    if (this.#timer !== undefined) clearTimeout(this.#timer);
    this.#timer = undefined;
  }
}

/** True while an iterative method (Spring) of the store is solving: its curve is about to change. */
export function solving(store: { readonly traces: ReadonlyMap<string, { readonly running: boolean }> }): boolean {
  for (const t of store.traces.values()) if (t.running) return true;
  return false;
}

/**
 * A line of coloured items under a chart ("Slerp: V from 0.01 to 0.02"), one `<span>` with a swatch
 * per item. `set` rewrites only the texts and colours that changed and rebuilds the spans only when
 * their number changes: a drag updates it every frame, and replacing the nodes each time costs a
 * layout and text shaping of the whole line.
 */
export class StatsLine {
  readonly #el: HTMLElement;
  #items: { swatch: HTMLSpanElement; text: Text; color: string }[] = [];

  constructor(el: HTMLElement) {
    this.#el = el;
  }

  set(items: readonly { color: string; text: string }[]): void {
    if (items.length !== this.#items.length) {
      this.#items = items.map(() => {
        const swatch = document.createElement('span');
        swatch.className = 'swatch';
        return { swatch, text: document.createTextNode(''), color: '' };
      });
      this.#el.replaceChildren(
        ...this.#items.map((it) => {
          const s = document.createElement('span');
          s.append(it.swatch, it.text);
          return s;
        }),
      );
    }
    items.forEach((item, i) => {
      const it = this.#items[i];
      if (it.color !== item.color) {
        it.color = item.color;
        it.swatch.style.background = item.color;
      }
      if (it.text.data !== item.text) it.text.data = item.text;
    });
  }

  clear(): void {
    this.#items = [];
    this.#el.replaceChildren();
  }
}
