/**
 * The widgets' element builder and the small DOM helpers every widget and figure shares (a module of its
 * own, with no imports, so that a chapter figure can use them without loading the curve engine, the
 * Spring solver or three.js that the explorer's base class brings: src/widgets/base.ts re-exports them).
 */

/** Creates an element with a class and optional text (always `textContent`, never HTML). */
export function h<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  if (className) el.className = className;
  if (text !== undefined) el.textContent = text;
  return el;
}

/** One constructable stylesheet per CSS text, shared by every shadow root that adopts it. */
const sheets = new Map<string, CSSStyleSheet>();

/**
 * Gives a shadow root the styles `css` as a constructable stylesheet (`adoptedStyleSheets`). A host page
 * whose Content-Security-Policy has `style-src 'self'` blocks `<style>` elements that a script inserts,
 * but not constructed sheets, so the widgets keep their styles there. A browser without constructable
 * stylesheets gets a `<style>` element instead.
 */
export function adoptStyles(root: ShadowRoot, css: string): void {
  if (typeof CSSStyleSheet === 'function' && 'adoptedStyleSheets' in root && 'replaceSync' in CSSStyleSheet.prototype) {
    let sheet = sheets.get(css);
    if (!sheet) {
      sheet = new CSSStyleSheet();
      sheet.replaceSync(css);
      sheets.set(css, sheet);
    }
    if (!root.adoptedStyleSheets.includes(sheet)) root.adoptedStyleSheets = [...root.adoptedStyleSheets, sheet];
    return;
  }
  root.prepend(h('style', undefined, css));
}

/**
 * Sets an element's text only when it differs. Assigning `textContent`, even the same text, replaces
 * the text node, and the page is laid out and repainted again: readouts run on every step of a drag.
 */
export function setText(el: Element, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

/**
 * Sets a form control's value, or any element's attribute when `attr` is given, only when it differs
 * (see setText).
 */
export function setValue(el: HTMLInputElement | HTMLSelectElement, value: string): void;
export function setValue(el: Element, value: string, attr: string): void;
export function setValue(el: Element, value: string, attr?: string): void {
  if (attr === undefined) {
    const control = el as HTMLInputElement | HTMLSelectElement;
    if (control.value !== value) control.value = value;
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
