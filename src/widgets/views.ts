/**
 * Loads the three.js views once for every widget on the page (a separate chunk in the build). The
 * first 3-D widget to come into view starts the download; the others wait for the same promise. And
 * the 3-D widgets' question whether there is WebGL (`afterProbe`, `webglOrNote`).
 */
import { hasWebGL, probeSoon, webglKnown } from '../scene/webgl.ts';

export type Views = typeof import('../scene/views.ts');

/** For pages: the WebGL probe in a task of its own, while the 3-D widgets' code downloads (scene/webgl.ts). */
export { probeSoon };

/**
 * Calls `start` once the WebGL probe has run: at once if it has, else in a task after the probe's own
 * (a widget's set-up starts the probe with `probeSoon`: it creates a context, a wait for the GPU process
 * that made the script embed's first task tens of milliseconds longer, and the widget may come into view
 * before it ran).
 */
export function afterProbe(start: () => void): void {
  if (webglKnown()) return start();
  probeSoon();
  setTimeout(start, 0);
}

/**
 * Whether a 3-D widget can have its view, asked when the view is first wanted (see `afterProbe`).
 * Without WebGL, `box` shows `note` (and `keep`) in the view's place.
 */
export function webglOrNote(box: HTMLElement, note: string, keep: readonly Node[] = []): boolean {
  if (hasWebGL()) return true;
  const div = document.createElement('div');
  div.className = 'no-webgl';
  div.textContent = note;
  box.replaceChildren(div, ...keep);
  return false;
}

let pending: Promise<Views> | undefined;

export function loadViews(): Promise<Views> {
  pending ??= import('../scene/views.ts').catch((e: unknown) => {
    pending = undefined; // a failed download may be retried by the next widget that asks
    throw e;
  });
  return pending;
}

/**
 * Loads the views and hands them to `use`, in a task of its own: the widgets waiting for the same download
 * (an explorer's sphere and letter) would otherwise create their views, contexts and geometry in one long
 * task. A failed download is reported through `report` in one wording.
 */
export function withViews(use: (views: Views) => void, report: (message: string) => void): void {
  loadViews().then(
    (views) => setTimeout(() => use(views), 0),
    (e: unknown) => report(`3-D view: could not load (${e instanceof Error ? e.message : String(e)})`),
  );
}
