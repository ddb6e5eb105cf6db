/**
 * A markdown-it plugin for computed numbers: `{{ID}}` in prose or a widget caption (not inside `$…$`,
 * where the math rule has already taken the text, nor in code) renders
 * `<span class="computed" data-computed="ID" title="what it is">0.00703</span>`, the value of
 * `VALUES[ID]` (src/content/values.ts) computed by the library at build time. An unknown ID or a
 * non-finite value fails the build, naming the line (src/content/site.ts adds the page).
 */
import type { MarkdownIt, StateCore, StateInline, Token } from 'markdown-it';
import { escapeHtml } from './escape.ts';
import { VALUES, type ComputedValue } from './values.ts';

export class ComputedError extends Error {}

/** `{{ID}}`: letters, digits, `-`, `_` and `.`, starting with a letter. */
const ID = /^\{\{([A-Za-z][\w.-]*)\}\}/;

/**
 * A number as the prose shows it: `digits` significant digits, a true minus sign, whole numbers as they
 * are, and very small or large magnitudes as m×10ⁿ (HTML). Strings are escaped. Throws on NaN or ±∞.
 */
export function formatValue(v: number | string, digits = 3): string {
  if (typeof v === 'string') return escapeHtml(v);
  if (!Number.isFinite(v)) throw new ComputedError(`is ${v}, not a finite number`);
  const minus = (s: string) => s.replace(/^-/, '\u2212');
  if (Number.isInteger(v) && Math.abs(v) < 1e6) return minus(String(v));
  const a = Math.abs(v);
  if (a < 1e-3 || a >= 1e6) {
    const [m, e] = v.toExponential(digits - 1).split('e');
    return `${minus(m)}×10<sup>${minus(String(Number(e)))}</sup>`;
  }
  const s = v.toPrecision(digits);
  // toPrecision writes 1234.5 with 3 digits as "1.23e+3": show the rounded whole number instead.
  return minus(/e/.test(s) ? String(Math.round(v)) : s);
}

const memo = new Map<string, string>();

/** The rendered text of value `id` (memoized per build); throws ComputedError for an unknown id or a bad value. */
export function computedText(id: string, table: Readonly<Record<string, ComputedValue>> = VALUES): string {
  const entry = Object.hasOwn(table, id) ? table[id] : undefined;
  if (!entry) throw new ComputedError(`unknown computed value {{${id}}} (the values are listed in src/content/values.ts)`);
  const hit = table === VALUES ? memo.get(id) : undefined;
  if (hit !== undefined) return hit;
  let out: string;
  try {
    out = formatValue(entry.compute(), entry.digits ?? 3);
  } catch (e) {
    throw new ComputedError(`computed value {{${id}}} ${(e as Error).message}`);
  }
  if (table === VALUES) memo.set(id, out);
  return out;
}

function computedRule(state: StateInline, silent: boolean): boolean {
  if (state.src.charCodeAt(state.pos) !== 0x7b /* { */ || state.src.charCodeAt(state.pos + 1) !== 0x7b) return false;
  const m = ID.exec(state.src.slice(state.pos, state.posMax));
  if (!m) return false;
  if (!silent) {
    const t = state.push('computed', 'span', 0);
    t.meta = { id: m[1] };
  }
  state.pos += m[0].length;
  return true;
}

/** Checks every `{{ID}}` of the page once its inline content is parsed, so the error can name the line. */
function checkComputed(state: StateCore): void {
  const walk = (tokens: Token[], line: number | null) => {
    for (const t of tokens) {
      const at = t.map ? t.map[0] + 1 : line;
      if (t.type === 'computed') {
        try {
          computedText((t.meta as { id: string }).id);
        } catch (e) {
          throw new ComputedError(`${at !== null ? `line ${at}: ` : ''}${(e as Error).message}`);
        }
      }
      if (t.children) walk(t.children, at);
    }
  };
  walk(state.tokens, null);
}

export function computedPlugin(md: MarkdownIt): void {
  md.inline.ruler.before('emphasis', 'computed', computedRule);
  md.core.ruler.after('inline', 'computed_check', checkComputed);
  md.renderer.rules.computed = (tokens, idx) => {
    const id = (tokens[idx].meta as { id: string }).id;
    const title = VALUES[id]?.what ?? '';
    return `<span class="computed" data-computed="${escapeHtml(id)}" title="${escapeHtml(title)}">${computedText(id)}</span>`;
  };
}
