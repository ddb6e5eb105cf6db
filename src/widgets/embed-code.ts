/**
 * "Embed code" for every widget: the two ways to put a widget with its current state into another
 * page — one `<script>` and one tag, or one `<iframe>` of embed.html with the state in the fragment —
 * as text to copy, plus the small panel that offers them (attached by `QuatElement` to each widget
 * that is not part of another one, and by `FigureElement` to each chapter figure). Attribute values are escaped for HTML; the state comes from
 * `encodeState`, so a pasted snippet reproduces what the reader sees.
 */
import { adoptStyles, h } from './dom.ts';
import { defaultState, encodeState, type WidgetState } from './url-state.ts';

/** Attributes an element observes that are not the embedder's to set (see src/embed/params.ts). */
const INTERNAL_ATTRIBUTES = ['url-state', 'embedded'];

/** Default iframe heights (px) before the embed reports its own; the explorer's panel is tall. */
const IFRAME_HEIGHT: Readonly<Record<string, number>> = { 'quat-explorer': 1000 };
const DEFAULT_IFRAME_HEIGHT = 620;

/** Short human names for the iframe's `title` (screen readers announce it). */
const TITLES: Readonly<Record<string, string>> = {
  'quat-explorer': 'explorer of rotation interpolation',
  'quat-sphere': 'key frames on the quaternion sphere',
  'quat-object': 'the rotating object',
  'quat-velocity': 'angular velocity graph',
  'quat-energy': 'Spring energy',
};

/** False when the document's permissions policy forbids clipboard writes (a cross-origin or sandboxed frame without `allow="clipboard-write"`). */
function clipboardAllowed(): boolean {
  const doc = document as Document & { permissionsPolicy?: { allowsFeature(f: string): boolean }; featurePolicy?: { allowsFeature(f: string): boolean } };
  const policy = doc.permissionsPolicy ?? doc.featurePolicy;
  return !policy || policy.allowsFeature('clipboard-write');
}

/**
 * Copies text to the clipboard. Resolves false where the browser has no clipboard API or refuses it
 * (no permission, not a secure context, a sandboxed frame): the caller then shows the text to copy
 * by hand. Where the permissions policy forbids it, the API is not called at all, since Chromium
 * reports a blocked call as a console error even when the page catches it.
 */
export async function copyText(text: string): Promise<boolean> {
  if (typeof navigator === 'undefined' || !navigator.clipboard?.writeText || !clipboardAllowed()) return false;
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

/** Escapes text for a double-quoted HTML attribute or for element content. */
export function escapeHtml(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;').replace(/'/g, '&#39;');
}

/** The site's root URL, from where this module was loaded (dev: /src/widgets/, builds: /assets/ or /embed/). */
export function siteRoot(): string {
  return new URL(import.meta.env.DEV ? '../../' : '../', import.meta.url).href;
}

/**
 * The explorer's URL parameters for `state`: those of `encodeState`, with `methods` always written,
 * because the page that reads them may choose other methods by attribute (index.html adds Spring), and
 * a parameter left out would take that page's value instead of this view's.
 */
export function explorerFragment(state: WidgetState): string {
  return encodeState(state, { ...defaultState(), methods: [] });
}

/**
 * A link that opens the site's explorer (index.html, whose explorer keeps its state in the fragment)
 * on `state`: the site root, not the current page, so it works from embed.html, a chapter page or
 * another site's page (script embed) alike.
 */
export function explorerLink(state: WidgetState, root: string = siteRoot()): string {
  const base = root.endsWith('/') ? root : `${root}/`;
  return `${base}index.html#${explorerFragment(state)}`;
}

/** The attribute names an embed of `cls` may set: its observed attributes minus the internal ones. */
export function embeddableAttributes(cls: CustomElementConstructor): string[] {
  const observed = (cls as unknown as { observedAttributes?: readonly string[] }).observedAttributes ?? [];
  return observed.filter((a) => !INTERNAL_ATTRIBUTES.includes(a));
}

/**
 * The attributes that reproduce an element's current view: the state's URL parameters (`encodeState`,
 * defaults left out) that the element observes, then every other observed attribute set on it now.
 * `stateAttributes` are the ones the state covers (an unset one equals the default, so it is left out).
 */
export function embedParams(
  cls: CustomElementConstructor,
  state: WidgetState | undefined,
  stateAttributes: readonly string[],
  current: (name: string) => string | null,
): [string, string][] {
  const allowed = embeddableAttributes(cls);
  const out: [string, string][] = [];
  if (state) {
    for (const [k, v] of new URLSearchParams(encodeState(state))) if (allowed.includes(k)) out.push([k, v]);
  }
  for (const a of allowed) {
    if ((state && stateAttributes.includes(a)) || out.some(([k]) => k === a)) continue;
    const v = current(a);
    if (v !== null) out.push([a, v]);
  }
  return out;
}

export interface EmbedSnippets {
  /** `<script defer src="…/embed/quatlab-widgets.js"></script>` (a classic script, run after the page is parsed) and the element with its attributes. */
  readonly script: string;
  /** `<iframe src="…/embed.html#widget=…">` with title and allow="fullscreen", then the host's resize listener. */
  readonly iframe: string;
  /** The few lines a host page adds so iframes take the height the embed reports. */
  readonly hostResize: string;
  /** The iframe's URL alone. */
  readonly url: string;
}

/** URL-encodes a parameter value, keeping `,` and `;` readable as encodeState does. */
function encodeValue(v: string): string {
  return encodeURIComponent(v).replace(/%2C/gi, ',').replace(/%3B/gi, ';');
}

/** Both embed forms of `tag` with `params`, for a site whose root is `root` (ends with `/`). */
export function embedSnippets(tag: string, params: readonly (readonly [string, string])[], root: string): EmbedSnippets {
  const base = root.endsWith('/') ? root : `${root}/`;
  const id = tag.replace(/^quat-/, '');
  const attrs = params.map(([k, v]) => ` ${k}="${escapeHtml(v)}"`).join('');
  const script = `<script defer src="${escapeHtml(`${base}embed/quatlab-widgets.js`)}"></script>\n<${tag}${attrs}></${tag}>`;
  const fragment = [`widget=${id}`, ...params.map(([k, v]) => `${encodeURIComponent(k)}=${encodeValue(v)}`)].join('&');
  const url = `${base}embed.html#${fragment}`;
  const title = `quatlab: ${TITLES[tag] ?? id}`;
  const height = IFRAME_HEIGHT[tag] ?? DEFAULT_IFRAME_HEIGHT;
  const frame = `<iframe src="${escapeHtml(url)}" title="${escapeHtml(title)}" width="100%" height="${height}" style="border: 0; max-width: 100%" allow="fullscreen" loading="lazy"></iframe>`;
  const hostResize = [
    '<script>',
    '  // quatlab iframes report their content height; size each one to it.',
    "  addEventListener('message', (e) => {",
    "    if (!e.data || e.data.type !== 'quatlab:resize' || !Number.isFinite(e.data.height)) return;",
    "    for (const f of document.querySelectorAll('iframe')) {",
    "      if (f.contentWindow === e.source) f.style.height = `${Math.ceil(e.data.height)}px`;",
    '    }',
    '  });',
    '</script>',
  ].join('\n');
  // The listener travels with the iframe, so a pasted frame takes its content's height; a platform that
  // strips scripts keeps the iframe with its default height.
  const iframe = `${frame}\n${hostResize}`;
  return { script, iframe, hostResize, url };
}

const PANEL_CSS = `
.embed-code { border-top: 1px solid var(--q-line, #d9dde3); background: var(--q-panel, #f6f7f9); font-size: 13px; }
.embed-code > summary { cursor: pointer; padding: 6px 10px; color: var(--q-muted, #5b6472); list-style-position: inside; }
.embed-code > summary:hover { color: var(--q-fg, #1d232b); }
.embed-code .body { padding: 0 10px 10px; display: grid; gap: 8px; }
.embed-code .form { display: grid; gap: 4px; }
.embed-code .head { display: flex; align-items: center; justify-content: space-between; gap: 8px; font-weight: 600; color: var(--q-fg, #1d232b); }
.embed-code textarea { width: 100%; min-height: 4.6em; resize: vertical; font: 12px/1.4 ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; padding: 6px; border: 1px solid #c3c9d2; border-radius: 6px; background: #fff; color: inherit; }
.embed-code .note { margin: 0; color: var(--q-muted, #5b6472); }
.embed-code .status { min-height: 1.2em; margin: 0; color: var(--q-muted, #5b6472); }
`;

/** What the panel needs of its widget. */
export interface EmbedSource {
  /** The custom element (its tag name, class and attributes). */
  readonly element: HTMLElement;
  /** The widget's state now, or undefined for a widget without the shared store. */
  state(): WidgetState | undefined;
  /** The attributes that state covers. */
  readonly stateAttributes: readonly string[];
  /** The value to write for another observed attribute (default: the element's attribute as set now). */
  current?(name: string): string | null;
}

/**
 * A collapsed "Embed code" panel: opening it (or pressing its Copy buttons) writes both snippets for
 * the widget's state at that moment. Text only, built with textContent and value, never as HTML.
 */
export function createEmbedCodePanel(source: EmbedSource, root: string = siteRoot()): HTMLDetailsElement {
  const details = h('details', 'embed-code');
  // The panel's styles go to its widget's shadow root as a constructable sheet (see adoptStyles).
  const shadow = source.element.shadowRoot;
  if (shadow) adoptStyles(shadow, PANEL_CSS);
  const summary = h('summary', undefined, 'Embed code');
  summary.title = 'Copy code that puts this widget, as it is now, into another page';
  const body = h('div', 'body');
  const status = h('p', 'status');
  status.setAttribute('aria-live', 'polite');

  const el = source.element;
  const tag = el.tagName.toLowerCase();
  const snippets = () => embedSnippets(tag, embedParams(el.constructor as CustomElementConstructor, source.state(), source.stateAttributes, (n) => (source.current ? source.current(n) : el.getAttribute(n))), root);
  const areas: Record<'script' | 'iframe', HTMLTextAreaElement> = { script: h('textarea'), iframe: h('textarea') };
  const refresh = () => {
    const s = snippets();
    areas.script.value = s.script;
    areas.iframe.value = s.iframe;
  };
  const form = (kind: 'script' | 'iframe', label: string, note: string) => {
    const wrap = h('div', 'form');
    const head = h('div', 'head');
    const l = h('span', undefined, label);
    const copy = h('button', undefined, 'Copy');
    copy.type = 'button';
    copy.title = `Copy the ${label.toLowerCase()} code`;
    copy.dataset.copy = kind;
    copy.addEventListener('click', () => {
      refresh();
      const text = areas[kind].value;
      const done = () => (status.textContent = `${label} code copied.`);
      const fallback = () => {
        areas[kind].focus();
        areas[kind].select();
        // The selection copies with the older command where the clipboard API is not allowed (a sandboxed frame).
        let copied = false;
        try {
          copied = document.execCommand('copy');
        } catch {
          copied = false;
        }
        status.textContent = copied ? `${label} code copied.` : 'Selected: press Ctrl+C (⌘C) to copy.';
      };
      void copyText(text).then((ok) => (ok ? done() : fallback()));
    });
    head.append(l, copy);
    const area = areas[kind];
    area.readOnly = true;
    area.spellcheck = false;
    area.dataset.form = kind;
    area.setAttribute('aria-label', `${label} code`);
    const p = h('p', 'note', note);
    wrap.append(head, area, p);
    return wrap;
  };
  body.append(
    form('script', 'Script', 'One script per page, then one tag per widget. A classic script: it loads from any web server, no special headers needed.'),
    form('iframe', 'Iframe', 'For platforms that allow only iframes. The state sits after #, so it is never sent to a server. The lines after the iframe size it to its content; a platform that strips them keeps the iframe’s own height.'),
    status,
  );
  details.addEventListener('toggle', () => {
    if (details.open) refresh();
  });
  if (!shadow) details.append(h('style', undefined, PANEL_CSS));
  details.append(summary, body);
  return details;
}
