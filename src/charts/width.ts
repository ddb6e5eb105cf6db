/**
 * A chart container's width as the page lays it out, taken from a ResizeObserver. Reading `clientWidth`
 * forces a synchronous layout of the whole page whenever anything was written since the last one: in a
 * widget's set-up that was one layout of the explorer per chart (up to 160 ms under SwiftShader), and in
 * a drag one per chart per frame. The observer reports each size after the browser's own layout, so
 * nothing is laid out twice.
 */
export interface ContainerWidth {
  /** The last width reported (content and padding, as `clientWidth`, rounded), or −1 before the first report. */
  readonly known: number;
  /** The container's left and top padding, read with the width (CSS px). */
  readonly padding: readonly [number, number];
  /** The width now: the known one if above 0, else read from the layout (forces one; hit tests, pages without ResizeObserver). */
  read(): number;
  dispose(): void;
}

/**
 * Watches `target`'s width; `onResize` runs after each report of a new width (the first report comes
 * with the first layout after the call). Without ResizeObserver every `read` measures.
 */
export function watchWidth(target: HTMLElement, onResize: () => void): ContainerWidth {
  let known = -1;
  let padding: [number, number] = [0, 0];
  const pads = (): [number, number, number] => {
    // Style only, no layout: the observer's callback runs with styles and layout up to date.
    const cs = getComputedStyle(target);
    return [parseFloat(cs.paddingLeft) || 0, parseFloat(cs.paddingTop) || 0, parseFloat(cs.paddingRight) || 0];
  };
  const ro =
    typeof ResizeObserver === 'function'
      ? new ResizeObserver((entries) => {
          const box = entries[entries.length - 1]!.contentRect;
          const [l, t, r] = pads();
          const w = Math.round(box.width + l + r);
          padding = [l, t];
          if (w === known) return;
          known = w;
          onResize();
        })
      : undefined;
  ro?.observe(target);
  return {
    get known() {
      return known;
    },
    get padding() {
      return padding;
    },
    read() {
      if (known > 0 && ro) return known;
      const [l, t] = pads();
      padding = [l, t];
      const w = Math.round(target.clientWidth);
      if (ro) known = w;
      return w;
    },
    dispose() {
      ro?.disconnect();
    },
  };
}
