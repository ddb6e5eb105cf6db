/** The one element builder of the widgets (a module of its own, so that every widget module can use it). */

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
