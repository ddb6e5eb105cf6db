/** The one element builder of the widgets (a module of its own, so that every widget module can use it). */

/** Creates an element with a class and optional text (always `textContent`, never HTML). */
export function h<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  if (className) el.className = className;
  if (text !== undefined) el.textContent = text;
  return el;
}
