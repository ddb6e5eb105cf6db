/**
 * The one script of a chapter page: mounts each widget figure when it approaches the viewport and
 * unmounts the farthest off-screen ones when too many are live, so a long page opens fast and never
 * holds more WebGL contexts than a browser allows (about 16; each widget may use one or two).
 *
 * The prose, math and captions are static HTML and readable without this script. Each figure keeps
 * its element in a `<template>` (rendered by src/content/directive.ts); mounting clones it. The page's
 * CSS arrives by a `<link>` in the template, not through this script, so it applies before any script.
 */
import { startGlossary, startPredicts } from './interactive.ts';
// Each figure's widget is loaded on its own as the figure approaches the viewport (src/widgets/loaders.ts):
// a page downloads the code of the widgets it shows, not the whole set.
import { defineWidget } from '../widgets/loaders.ts';
import { probeSoon } from '../widgets/views.ts';

/** Start a figure this far before it scrolls into view (Distill's habit). */
const ROOT_MARGIN = '600px 0px';
/**
 * At most this many WebGL contexts in live figures (each figure's `data-contexts`, from src/content/widgets.ts;
 * SVG figures count 0), leaving room under the browser's limit of about 16 for the explorer link and slack.
 */
const MAX_CONTEXTS = 12;
/** How many figures may start at once when the browser has no IntersectionObserver. */
const MAX_EAGER = 4;

const contextsOf = (figure: HTMLElement) => Number(figure.dataset.contexts ?? 0) || 0;
const liveContexts = () => [...live].reduce((n, f) => n + contextsOf(f), 0);

const live = new Set<HTMLElement>();
/** The key frames each live figure held just after it mounted, to tell a reader's edits from none. */
const keysAtMount = new WeakMap<HTMLElement, string>();

function keysOf(el: Element | null | undefined): readonly (readonly number[])[] | undefined {
  return (el as (Element & { keys?: readonly (readonly number[])[] }) | null | undefined)?.keys;
}

function slotOf(figure: HTMLElement): HTMLElement | null {
  return figure.querySelector<HTMLElement>(':scope > .widget-slot');
}

function setNote(figure: HTMLElement, text: string | null): void {
  const note = figure.querySelector<HTMLElement>('.widget-placeholder');
  if (!note) return;
  note.hidden = text === null;
  if (text !== null) note.textContent = text;
}

/** Distance of a figure from the viewport in pixels (0 when visible). */
function distance(el: HTMLElement): number {
  const r = el.getBoundingClientRect();
  if (r.bottom < 0) return -r.bottom;
  if (r.top > innerHeight) return r.top - innerHeight;
  return 0;
}

function unmount(figure: HTMLElement): void {
  const slot = slotOf(figure);
  const template = slot?.querySelector('template');
  const el = slot?.querySelector<HTMLElement>(':scope > :not(template):not(.widget-placeholder)');
  if (!slot || !template || !el) return;
  // Keep the reader's edits: the key frames the widget holds now go back into the template.
  const keys = keysOf(el);
  const saved = template.content.firstElementChild;
  // Only real edits: a figure that comes back unedited keeps its preset (and its name in the picker).
  const edited = Array.isArray(keys) && JSON.stringify(keys) !== keysAtMount.get(figure);
  if (saved && edited && keys && keys.length >= 2) {
    saved.setAttribute('keys', JSON.stringify({ keys: keys.map(([w, x, y, z]) => ({ w, x, y, z })) }));
    saved.removeAttribute('preset');
  }
  // The paused slot keeps the widget's height, so the text around it does not move (an explorer is
  // far taller than the placeholder, and a jump above the viewport would shift what the reader sees).
  slot.style.minHeight = `${slot.getBoundingClientRect().height}px`;
  el.remove();
  live.delete(figure);
  setNote(figure, 'Interactive figure paused off screen; it resumes when scrolled back.');
}

async function mount(figure: HTMLElement): Promise<void> {
  if (live.has(figure)) return;
  const slot = slotOf(figure);
  const template = slot?.querySelector('template');
  const tag = figure.dataset.widget ?? '';
  if (!slot || !template) return;
  let ok: boolean;
  try {
    ok = await defineWidget(tag);
  } catch (e) {
    setNote(figure, `This interactive figure could not be loaded (${e instanceof Error ? e.message : String(e)}); the caption describes what it shows.`);
    return;
  }
  if (!ok || !customElements.get(tag)) {
    figure.classList.add('pending');
    setNote(figure, `This interactive figure (${tag}) is not built yet; the caption describes what it will show.`);
    return;
  }
  if (live.has(figure)) return;
  slot.append(template.content.cloneNode(true));
  live.add(figure);
  setNote(figure, null);
  // Once the widget has laid itself out, it sets the height again (see unmount), and its key frames
  // are the unedited ones.
  requestAnimationFrame(() =>
    requestAnimationFrame(() => {
      slot.style.minHeight = '';
      const keys = keysOf(slot.querySelector(':scope > :not(template):not(.widget-placeholder)'));
      if (Array.isArray(keys)) keysAtMount.set(figure, JSON.stringify(keys));
    }),
  );
  // Over budget: free the farthest off-screen figures that hold contexts.
  while (liveContexts() > MAX_CONTEXTS) {
    const farthest = [...live].filter((f) => f !== figure && contextsOf(f) > 0).sort((a, b) => distance(b) - distance(a))[0];
    if (!farthest || distance(farthest) === 0) break;
    unmount(farthest);
  }
}

/** Figures waiting to mount, nearest the viewport first when their turn comes. */
const queue = new Set<HTMLElement>();
let draining = false;

/** Resolves in a fresh task, once the browser has had a chance to paint and to handle input. */
function yieldToMain(): Promise<void> {
  const s = (globalThis as { scheduler?: { yield?: () => Promise<void> } }).scheduler;
  return s?.yield ? s.yield() : new Promise((done) => setTimeout(done, 0));
}

/**
 * Mounts the queued figures one per task: several figures entering the margin together (a page opening
 * on three of them, a fast scroll) would otherwise build all their widgets in one long task.
 */
async function drain(): Promise<void> {
  if (draining) return;
  draining = true;
  try {
    while (queue.size) {
      await yieldToMain();
      // The reader may have scrolled past every waiting figure meanwhile (they leave the queue then).
      const next = [...queue].sort((a, b) => distance(a) - distance(b))[0];
      if (!next) break;
      queue.delete(next);
      await mount(next);
    }
  } finally {
    draining = false;
  }
}

function enqueue(figure: HTMLElement): void {
  if (live.has(figure)) return;
  queue.add(figure);
  // The code downloads at once, in parallel with the figures ahead in the queue (mount() waits for it);
  // a 3-D figure's WebGL probe runs meanwhile, in a task of its own.
  defineWidget(figure.dataset.widget ?? '').catch(() => undefined);
  if (contextsOf(figure) > 0) probeSoon();
  void drain();
}

function start(): void {
  const figures = [...document.querySelectorAll<HTMLElement>('figure.widget')];
  if (!figures.length) return;
  if (!('IntersectionObserver' in window)) {
    figures.slice(0, MAX_EAGER).forEach(enqueue);
    return;
  }
  const io = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        if (e.isIntersecting) enqueue(e.target as HTMLElement);
        else queue.delete(e.target as HTMLElement); // scrolled past before its turn
      }
    },
    { rootMargin: ROOT_MARGIN },
  );
  figures.forEach((f) => io.observe(f));
}

/** The boxes that may be wider than the column: displays, prose tables and code blocks. */
const BOXES = '.math-display, .prose-run > table, .prose-run > pre';

/**
 * A display, table or code block still wider than its box scrolls sideways inside it: it gets the class
 * `scrolls` (prose.css shows edge shadows and a scroll bar there) and a tab stop with a name, so a keyboard
 * can scroll it too (axe `scrollable-region-focusable`). Boxes that fit get neither, so Tab does not stop
 * at every equation.
 */
function markScrollers(boxes: readonly HTMLElement[]): void {
  const wide = boxes.map((b) => b.scrollWidth > b.clientWidth + 1);
  boxes.forEach((b, i) => {
    b.classList.toggle('scrolls', wide[i]);
    const table = b.tagName === 'TABLE'; // keeps its table role and its own name
    if (wide[i]) {
      b.tabIndex = 0;
      if (table) return;
      b.setAttribute('role', 'group');
      const what = b.tagName === 'PRE' ? 'Code' : `Equation${b.id ? ` (${b.id.slice(3)})` : ''}`;
      b.setAttribute('aria-label', `${what}, wider than the page: scroll sideways to see all of it`);
    } else {
      b.removeAttribute('tabindex');
      if (table) return;
      b.removeAttribute('role');
      b.removeAttribute('aria-label');
    }
  });
}

let markPass = 0;

/**
 * The lazy runs of prose the browser lays out now (src/content/prose.css: `content-visibility: auto`), from
 * `contentvisibilityautostatechange`; null where the browser has no such event, and every run counts.
 */
const rendered: Set<Element> | null = 'oncontentvisibilityautostatechange' in HTMLElement.prototype ? new Set() : null;
let fontsIn = false;

/** Whether marking a run's boxes costs no layout the page would not do anyway: it is shown, or not lazy. */
const laidOut = (run: Element | null) => !run || !run.classList.contains('lazy') || !rendered || rendered.has(run);

/**
 * Marks the boxes of every run the browser lays out now, one run of prose (`.prose-run`,
 * src/content/render.ts) per task, nearest the viewport first. A lazy run far from view is left alone: the
 * browser skips its layout until it comes near, and measuring a box in it would force that layout (all of
 * chapter 6's lazy runs together took 480 ms at load). It is marked when it is shown ({@link watchRuns}).
 * A newer pass (a resize) stops an older one.
 */
async function markAllScrollers(): Promise<void> {
  const pass = ++markPass;
  const runs = new Map<Element | null, HTMLElement[]>();
  for (const b of document.querySelectorAll<HTMLElement>(BOXES)) {
    const run = b.closest('.prose-run');
    if (!laidOut(run)) continue;
    const list = runs.get(run);
    if (list) list.push(b);
    else runs.set(run, [b]);
  }
  const order = [...runs.keys()].sort((a, b) => (a ? distance(a as HTMLElement) : -1) - (b ? distance(b as HTMLElement) : -1));
  for (const run of order) {
    markScrollers(runs.get(run)!);
    await yieldToMain();
    if (pass !== markPass) return;
  }
}

/**
 * Follows the lazy runs as the browser starts and stops laying them out: a run shown gets the class `shown`
 * (prose.css: from then on its height is real and it may anchor the scrolling) and, once the fonts are in,
 * its boxes are marked in a task of their own (the layout is the one the browser does to show it). The
 * event does not bubble: it is heard in the capture phase.
 */
function watchRuns(): void {
  if (!rendered) return;
  document.addEventListener(
    'contentvisibilityautostatechange',
    (e) => {
      const run = e.target as HTMLElement;
      if (!run.classList?.contains('prose-run')) return;
      if ((e as Event & { skipped?: boolean }).skipped) {
        rendered.delete(run);
        return;
      }
      rendered.add(run);
      run.classList.add('shown');
      if (!fontsIn) return; // the pass once the fonts are in marks it
      void yieldToMain().then(() => {
        if (rendered.has(run)) markScrollers([...run.querySelectorAll<HTMLElement>(BOXES)].filter((b) => b.closest('.prose-run') === run));
      });
    },
    { capture: true },
  );
}

/** Marks the scrolling boxes once the fonts are in (they change the formulas' widths) and again on resize. */
function startScrollers(): void {
  watchRuns();
  void (document.fonts?.ready ?? Promise.resolve()).then(() => {
    fontsIn = true;
    return markAllScrollers();
  });
  let pending = false;
  addEventListener('resize', () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => ((pending = false), void markAllScrollers()));
  });
}

/**
 * The contents column follows the reading: the link of the last section heading above the top third of
 * the window gets `aria-current="location"`, and the column scrolls itself (never the page) to keep it shown.
 */
function followSections(): void {
  const toc = document.querySelector<HTMLElement>('.page-toc');
  if (!toc) return;
  const links = new Map<string, HTMLAnchorElement>();
  for (const a of toc.querySelectorAll<HTMLAnchorElement>('a[href^="#"]')) links.set(decodeURIComponent(a.hash.slice(1)), a);
  const heads = [...links.keys()].map((id) => document.getElementById(id)).filter((e): e is HTMLElement => e !== null);
  let current: HTMLAnchorElement | undefined;
  let pending = false;
  const update = () => {
    pending = false;
    const line = innerHeight / 3;
    let at: HTMLElement | undefined;
    for (const el of heads) {
      if (el.getBoundingClientRect().top <= line) at = el;
      else break;
    }
    const link = at ? links.get(at.id) : undefined;
    if (link === current) return;
    current?.removeAttribute('aria-current');
    current = link;
    if (!link) return;
    link.setAttribute('aria-current', 'location');
    if (toc.scrollHeight > toc.clientHeight) {
      const top = link.getBoundingClientRect().top - toc.getBoundingClientRect().top + toc.scrollTop;
      if (top < toc.scrollTop || top + link.offsetHeight > toc.scrollTop + toc.clientHeight) toc.scrollTop = top - toc.clientHeight / 3;
    }
  };
  addEventListener(
    'scroll',
    () => {
      if (pending) return;
      pending = true;
      requestAnimationFrame(update);
    },
    { passive: true },
  );
  update();
}

function boot(): void {
  start();
  startScrollers();
  followSections();
  startPredicts();
  startGlossary();
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', boot);
else boot();
