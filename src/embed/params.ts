/**
 * The iframe embed's URL: `embed.html#widget=explorer&preset=cusp&methods=squad,spring` (or the same
 * after `?`). `widget` names the element (`explorer` or `quat-explorer`); every other parameter is one
 * of that element's attributes, passed on as text for the element to validate. Nothing here is ever
 * evaluated or inserted as HTML; a name that is not known is reported, never applied.
 */

import { embeddableAttributes } from '../widgets/embed-code.ts';

/** Longest parameter value passed on (a key-frame JSON of 200 keys fits many times over). */
export const MAX_VALUE_LENGTH = 100_000;

/** `quat-explorer` → `explorer`: the short id used in embed URLs. */
export function shortId(tag: string): string {
  return tag.replace(/^quat-/, '');
}

export interface EmbedRequest {
  /** The element to create, or null when `widget` is missing or unknown. */
  readonly tag: string | null;
  /** Attributes in URL order, each a known attribute of `tag`. */
  readonly attributes: readonly (readonly [string, string])[];
  /** One message per rejected parameter, naming it. */
  readonly errors: readonly string[];
}

function clip(s: string, n = 40): string {
  return s.length > n ? `${s.slice(0, n)}…` : s;
}

/**
 * Reads an embed URL's parameters: the fragment if it has any, else the query. `widgets` maps tag names
 * to element classes (the registry). Unknown widget → tag null and an error listing the widgets.
 */
export function parseEmbedParams(hash: string, search: string, widgets: Readonly<Record<string, CustomElementConstructor>>): EmbedRequest {
  const text = hash.replace(/^#/, '').trim() !== '' ? hash : search;
  const params = new URLSearchParams(text.replace(/^[?#]/, ''));
  const errors: string[] = [];
  const ids = Object.keys(widgets).map(shortId);
  const raw = params.get('widget');
  let tag: string | null = null;
  if (raw === null || raw.trim() === '') {
    errors.push(`widget: no widget named (add widget=… with one of: ${ids.join(', ')})`);
  } else {
    const t = raw.trim().toLowerCase();
    const full = t.startsWith('quat-') ? t : `quat-${t}`;
    if (Object.hasOwn(widgets, full)) tag = full;
    else errors.push(`widget: unknown widget "${clip(raw)}" (expected one of: ${ids.join(', ')})`);
  }
  const attributes: [string, string][] = [];
  if (tag) {
    const allowed = embeddableAttributes(widgets[tag]);
    const seen = new Set<string>();
    for (const [name, value] of params) {
      if (name === 'widget') continue;
      if (seen.has(name)) {
        errors.push(`${clip(name)}: given more than once; the first value is used`);
        continue;
      }
      seen.add(name);
      if (!allowed.includes(name)) {
        errors.push(`unknown parameter "${clip(name)}" for ${shortId(tag)} (expected: widget, ${allowed.join(', ')})`);
      } else if (value.length > MAX_VALUE_LENGTH) {
        errors.push(`${name}: ${value.length} characters is longer than ${MAX_VALUE_LENGTH}`);
      } else {
        attributes.push([name, value]);
      }
    }
  }
  return { tag, attributes, errors };
}
