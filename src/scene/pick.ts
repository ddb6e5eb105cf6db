/** Picking on screen, as pure math: which of a few projected handles a pointer is over. */

/** A handle's projected centre in client coordinates; `front` when nothing of the scene hides it. */
export interface ScreenHandle {
  readonly x: number;
  readonly y: number;
  readonly front: boolean;
}

/**
 * Index of the handle nearest to (x, y) within `radius` pixels, or −1. Handles in front win over
 * handles behind (on the far side of the sphere) whenever both are within reach, so a key seen through
 * the translucent sphere never steals the pointer from one drawn on top of it. Handles with a
 * non-finite position are skipped.
 */
export function nearestScreenPoint(handles: readonly ScreenHandle[], x: number, y: number, radius: number): number {
  let best = -1;
  let bestFront = false;
  let bestD = Infinity;
  const r2 = radius * radius;
  handles.forEach((h, i) => {
    const d = (h.x - x) ** 2 + (h.y - y) ** 2;
    if (!(d <= r2)) return;
    const better = best < 0 || (h.front && !bestFront) || (h.front === bestFront && d < bestD);
    if (better) {
      best = i;
      bestFront = h.front;
      bestD = d;
    }
  });
  return best;
}
