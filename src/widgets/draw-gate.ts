/**
 * When a widget redraws after the curves change. Rules for a key drag with Spring shown:
 *
 * - At most one draw per animation frame, however many `curves` events came in it.
 * - While Spring is solving, wait for its result (up to `maxWaitMs`) instead of drawing the new
 *   closed-form curves next to Spring's stale one and then drawing again when Spring arrives. A warm
 *   solve during a drag answers within a frame or two, so each drag step costs one frame of every view
 *   instead of two; a long solve is still shown live, every `maxWaitMs` at least.
 *
 * Under software WebGL every frame of a 3-D view is drawn by the CPU and read back on the main
 * thread when the page is composited, so a frame saved is tens of milliseconds saved. There a third,
 * optional rule (`minIntervalMs`, see {@link followerIntervalMs}) spaces the draws of the views that
 * only follow a drag (charts, the R), so that the view being dragged gets the machine.
 *
 * And every gate of the page shares one budget per animation frame ({@link FRAME_BUDGET_MS}): once the
 * frame's script has run that long, a gate whose turn comes draws in a later frame instead. A frame
 * draws its first gate, the others that start within the budget, and one gate that has already waited
 * past it, whatever the budget says: with k gates waiting none waits more than k frames, even behind a
 * view that spends every frame (the playing object), and a frame never holds more than two draws that
 * overran the budget. The first draw of an explorer (two charts, the timeline, two 3-D views) or a heavy
 * edit (the heaviest configuration: twelve curves of 5,000 frames, 200 keys) is then several short
 * frames, not one long task: four waiting gates all drew in one frame before.
 */
import { isSoftwareWebGL, webglKnown } from '../scene/webgl.ts';

/**
 * Script time of one animation frame (ms from the frame's start) after which the next gate's draw waits
 * for the following frame. Lighthouse's mobile figures count each task's time over 50 ms at a 4× slower
 * CPU, so a frame's work should stay near 12 ms; style, layout and paint of what was drawn come on top.
 */
export const FRAME_BUDGET_MS = 8;

/**
 * The animation frame the gates are drawing in (its timestamp), how many have drawn in it, and whether a
 * gate that had waited for the budget has drawn in it.
 */
let frameStamp = Number.NaN;
let drawsInFrame = 0;
let waitedDrawn = false;

/**
 * True if a gate may draw in the frame of timestamp `t`: the first of the frame always may, later ones
 * within the budget, and past it the first gate of the frame that has `waited` for an earlier one.
 */
function frameHasRoom(t: number, waited: boolean): boolean {
  if (t !== frameStamp) {
    frameStamp = t;
    drawsInFrame = 0;
    waitedDrawn = false;
  }
  const room = drawsInFrame === 0 || performance.now() - t < FRAME_BUDGET_MS || (waited && !waitedDrawn);
  if (room && waited) waitedDrawn = true;
  return room;
}

export class DrawGate {
  readonly #draw: () => void;
  readonly #waiting: () => boolean;
  readonly #maxWaitMs: number;
  readonly #minInterval: number | (() => number);
  #frame = 0;
  #timer: ReturnType<typeof setTimeout> | undefined;
  /** When the first draw that was held back for the solver was asked for (performance.now()), or −1. */
  #heldSince = -1;
  #requested = false;
  /** The wait is over: the next frame draws whatever there is. */
  #overdue = false;
  /** When the last draw ran (performance.now()). */
  #lastRun = -Infinity;
  /** This draw already gave its turn to the frame budget: past the budget, it may be its frame's one waited draw. */
  #deferred = false;

  /**
   * @param draw     the redraw
   * @param waiting  true while a result is on its way that the next draw should include
   * @param opts     `maxWaitMs`: longest a draw is held back for that result (default 40);
   *                 `minIntervalMs`: least time between two draws (default 0). A draw asked for after
   *                 a quiet spell runs at the next frame; a stream of them (a drag) is thinned out to
   *                 one per interval, the last always drawn.
   */
  constructor(draw: () => void, waiting: () => boolean, opts: { maxWaitMs?: number; minIntervalMs?: number | (() => number) } = {}) {
    this.#draw = draw;
    this.#waiting = waiting;
    this.#maxWaitMs = opts.maxWaitMs ?? 40;
    this.#minInterval = opts.minIntervalMs ?? 0;
  }

  /** Asks for a draw at the next animation frame (held back while `waiting()`, up to maxWaitMs). */
  request(): void {
    this.#requested = true;
    if (this.#frame) return;
    this.#frame = requestAnimationFrame((t) => {
      this.#frame = 0;
      this.#tryDraw(t);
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

  #tryDraw(frameTime: number): void {
    if (!this.#requested) return;
    const now = performance.now();
    let hold = 0;
    if (!this.#overdue && this.#waiting()) {
      if (this.#heldSince < 0) this.#heldSince = now;
      hold = this.#maxWaitMs - (now - this.#heldSince);
    }
    const interval = typeof this.#minInterval === 'function' ? this.#minInterval() : this.#minInterval;
    const left = hold > 0 ? hold : interval - (now - this.#lastRun);
    if (left > 0) {
      // Held for the solver (its answer asks again; if it is slow, draw what there is when the wait
      // is over), or too soon after the last draw: try again at the first frame after `left` ms.
      const overdueThen = hold > 0;
      if (this.#timer !== undefined) clearTimeout(this.#timer);
      this.#timer = setTimeout(() => {
        this.#timer = undefined;
        if (this.#requested && !this.#frame) {
          this.#frame = requestAnimationFrame((t) => {
            this.#frame = 0;
            if (overdueThen) this.#overdue = true;
            this.#tryDraw(t);
          });
        }
      }, left);
      return;
    }
    if (!frameHasRoom(frameTime, this.#deferred)) {
      // This frame's budget is spent by the gates before (and its one waited draw, if this one has
      // waited too): try the next frame, where having waited gives a turn past the budget (a view that
      // draws every frame, as the playing object does, would otherwise always come first).
      this.#deferred = true;
      this.#frame = requestAnimationFrame((t) => {
        this.#frame = 0;
        this.#tryDraw(t);
      });
      return;
    }
    this.#cancel();
    drawsInFrame++;
    this.#run();
  }

  #run(): void {
    this.#requested = false;
    this.#deferred = false;
    this.#heldSince = -1;
    this.#overdue = false;
    this.#lastRun = performance.now();
    this.#draw();
  }

  #cancel(): void {
    if (this.#frame) cancelAnimationFrame(this.#frame);
    this.#frame = 0;
    if (this.#timer !== undefined) clearTimeout(this.#timer);
    this.#timer = undefined;
  }
}

/**
 * Least time between two draws of a view that only follows an edit made elsewhere (the charts, the R,
 * Spring's readout while a key is dragged on the sphere): under software WebGL 50 ms, at most 20
 * draws a second, so that the sphere under the pointer keeps its frame rate on a machine where every
 * picture is drawn by the CPU; with a GPU 0, every frame. The last state is always drawn. Until the
 * WebGL probe has run, 0: asking would run it here, creating a context in the middle of a frame (19–25 ms
 * of the heaviest explorer's first frame, a task of 114–176 ms with the page's first layout), and no 3-D view
 * exists before it has run (views.ts `afterProbe`); a page of charts alone never needs it.
 */
export function followerIntervalMs(): number {
  return webglKnown() && isSoftwareWebGL() ? 50 : 0;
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
