/**
 * The iframe embed page (embed.html): builds the one widget its URL names, shows what was rejected,
 * and tells the parent page its height. No inline script anywhere, so the page runs under the strict
 * Content-Security-Policy its own <meta> sets (`script-src 'self'`).
 *
 * Height: whenever the content's height changes, the page posts `{ type: 'quatlab:resize', height }`
 * (CSS pixels, an integer) to its parent; a host that listens sets the iframe's height to it.
 */
import { WIDGET_ELEMENTS, defineAll } from '../widgets/registry.ts';
import { parseEmbedParams, shortId } from './params.ts';

defineAll();

const root = document.getElementById('quatlab-embed') ?? document.body;

/** The message an embed posts to its parent when its content height changes. */
export interface ResizeMessage {
  type: 'quatlab:resize';
  height: number;
}

function errorBox(messages: readonly string[]): HTMLElement {
  const box = document.createElement('div');
  box.className = 'embed-errors';
  box.setAttribute('role', 'alert');
  const title = document.createElement('p');
  title.className = 'title';
  title.textContent = messages.length === 1 ? 'This embed’s address has a problem:' : 'This embed’s address has problems:';
  const ul = document.createElement('ul');
  for (const m of messages) {
    const li = document.createElement('li');
    li.textContent = m;
    ul.append(li);
  }
  box.append(title, ul);
  return box;
}

function render(): void {
  const req = parseEmbedParams(location.hash, location.search, WIDGET_ELEMENTS);
  const children: HTMLElement[] = [];
  if (req.errors.length > 0) children.push(errorBox(req.errors));
  if (req.tag) {
    const el = document.createElement(req.tag);
    for (const [name, value] of req.attributes) el.setAttribute(name, value);
    children.push(el);
    document.title = `quatlab ${shortId(req.tag)}`;
  }
  root.replaceChildren(...children);
}

let lastHeight = -1;
function postHeight(): void {
  if (window.parent === window) return;
  const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
  if (height === lastHeight) return;
  lastHeight = height;
  const msg: ResizeMessage = { type: 'quatlab:resize', height };
  // Only a height leaves the frame, so any parent may read it.
  window.parent.postMessage(msg, '*');
}

/**
 * Caps the 3-D views at 70% of the screen's height, what the site's 70vh gives in a full-screen window:
 * the reader's viewport is at most the screen, and an 1100-wide square view would otherwise make a
 * 1,290 px tall frame. (The frame's own height cannot serve, see frame.css.) Set through the CSSOM,
 * which a Content-Security-Policy does not restrict.
 */
function capViews(): void {
  const h = typeof screen !== 'undefined' ? screen.availHeight : 0;
  if (h > 0) document.documentElement.style.setProperty('--quat-embed-view-max', `${Math.round(0.7 * h)}px`);
}

capViews();
render();
addEventListener('hashchange', render);
new ResizeObserver(postHeight).observe(document.documentElement);
postHeight();
