/**
 * A markdown-it plugin that typesets `$…$` and `$$…$$` with KaTeX at build time, as MathML only, which
 * browsers render natively and screen readers read (src/content/mathml.ts says why and what is fixed
 * up), failing loudly on a formula KaTeX cannot parse.
 *
 * A display block that carries `\tag{6.14}` keeps the report's number (set as text after the formula,
 * `<span class="eq-tag">(6.14)</span>`) and gets the anchor id `eq-6.14`, so prose and other pages can
 * link to an equation by its report number.
 */
import katex from 'katex';
import { coreMathml, inlineRows } from './mathml.ts';
import type { MarkdownIt, StateBlock, StateInline } from 'markdown-it';
import { escapeHtml } from './escape.ts';
import { annotateSymbols, symbolProblem } from './glossary.ts';

/** Shorthands used across the chapters; one place so every page spells H_1, H̊ etc. alike. */
export const MACROS: Record<string, string> = {
  '\\Hq': '\\mathbb{H}',
  '\\Hone': '\\mathbb{H}_1',
  '\\Hnz': '\\mathring{\\mathbb{H}}',
  '\\R': '\\mathbb{R}',
  '\\v': '\\mathbf{#1}',
  '\\Slerp': '\\operatorname{Slerp}',
  '\\Squad': '\\operatorname{Squad}',
  '\\Lerp': '\\operatorname{Lerp}',
  '\\LinEuler': '\\operatorname{LinEuler}',
  '\\LinMat': '\\operatorname{LinMat}',
  '\\Bezier': '\\operatorname{Bezier}',
  '\\dexp': '\\operatorname{dexp}',
  /** `\sym{id}{θ}`: a symbol of the glossary (src/content/glossary.ts), shown with its meaning on hover. */
  '\\sym': '\\href{glossary:#1}{#2}',
};

/** KaTeX may trust one thing only: the glossary mark of `\sym`, an \href to `glossary:ID` (made data-glossary below). */
const trustGlossary = (ctx: { command: string; url?: string }): boolean =>
  ctx.command === '\\href' && typeof ctx.url === 'string' && /^glossary:[A-Za-z][\w.-]*$/.test(ctx.url);

export class MathError extends Error {}

const TAG = /\\tag(\*?)\{([^}]+)\}/;
const escapeText = (s: string) => s.replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' })[c] as string);

/** Typeset one formula; throws MathError naming the formula when KaTeX rejects it. */
export function typeset(tex: string, display: boolean): string {
  const symbols = symbolProblem(tex);
  if (symbols) throw new MathError(`${display ? '$$' : '$'}${tex}${display ? '$$' : '$'}: ${symbols}`);
  // A display's \tag is set as text after the formula (MathML Core has no equation labels).
  const tag = display ? TAG.exec(tex) : null;
  const label = tag ? `<span class="eq-tag">${escapeText(tag[1] ? tag[2].trim() : `(${tag[2].trim()})`)}</span>` : '';
  try {
    const html = katex.renderToString(tag ? tex.replace(TAG, '') : tex, {
      displayMode: display,
      output: 'mathml',
      throwOnError: true,
      // Strict (\sym's \href is allowed by trustGlossary alone; symbolProblem refuses a direct \href).
      strict: (code: string) => (code === 'htmlExtension' ? 'ignore' : 'error'),
      macros: { ...MACROS },
      trust: trustGlossary,
    });
    // KaTeX's MathML keeps an \href's target as the attribute href on its <mrow>: that is where \sym's
    // mark survives, and it becomes the data-glossary that the page script's tooltip reads.
    const marked = coreMathml(html, display).replace(/ href="glossary:([^"]*)"/g, ' data-glossary="$1"');
    return annotateSymbols(marked, escapeHtml) + label;
  } catch (e) {
    throw new MathError(`KaTeX cannot typeset ${display ? '$$' : '$'}${tex}${display ? '$$' : '$'}: ${(e as Error).message}`);
  }
}

/** The report number of a display formula (`\tag{6.14}` → "6.14"), if it has one. */
export function equationTag(tex: string): string | null {
  const m = /\\tag\*?\{([^}]+)\}/.exec(tex);
  return m ? m[1].trim() : null;
}

function mathInline(state: StateInline, silent: boolean): boolean {
  const src = state.src;
  const start = state.pos;
  if (src.charCodeAt(start) !== 0x24 /* $ */ || src.charCodeAt(start + 1) === 0x24) return false;
  // An opening $ must be followed by a non-space, so "costs $5 and $6" stays text.
  const next = src.charCodeAt(start + 1);
  if (Number.isNaN(next) || next === 0x20 || next === 0x09) return false;
  let end = start + 1;
  while (end < state.posMax) {
    const c = src.charCodeAt(end);
    if (c === 0x5c /* \ */) {
      end += 2;
      continue;
    }
    if (c === 0x24) break;
    end++;
  }
  if (end >= state.posMax || src.charCodeAt(end - 1) === 0x20) return false;
  // Punctuation right after the formula ("… of $s_i$.") travels with it, so a line never starts with it.
  const tail = /^[.,;:!?)]+/.exec(src.slice(end + 1, state.posMax))?.[0] ?? '';
  if (!silent) {
    const token = state.push('math_inline', 'math', 0);
    token.content = src.slice(start + 1, end);
    token.markup = '$';
    token.meta = { tail };
  }
  state.pos = end + 1 + tail.length;
  return true;
}

/**
 * Inline math with the punctuation that follows it. A formula that is one box (no relation or binary
 * operator at its top level to break after, see src/content/mathml.ts) cannot break inside anyway, so
 * formula and punctuation go in one `white-space: nowrap` span (class `math-nobr`,
 * src/content/prose.css); a longer formula keeps its own break points, and the punctuation simply follows it.
 */
function renderInline(tex: string, tail: string, escape: (s: string) => string): string {
  const html = typeset(tex, false);
  if (!tail) return html;
  return inlineRows(html) <= 1 ? `<span class="math-nobr">${html}${escape(tail)}</span>` : `${html}${escape(tail)}`;
}

function mathBlock(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  let pos = state.bMarks[startLine] + state.tShift[startLine];
  let max = state.eMarks[startLine];
  if (state.sCount[startLine] - state.blkIndent >= 4) return false;
  if (state.src.slice(pos, pos + 2) !== '$$') return false;
  pos += 2;
  let firstLine = state.src.slice(pos, max);
  let lastLine = '';
  let next = startLine;
  let found = false;
  if (firstLine.trim().endsWith('$$')) {
    firstLine = firstLine.trim().slice(0, -2);
    found = true;
  }
  if (silent) return true;
  while (!found) {
    next++;
    if (next >= endLine) break;
    pos = state.bMarks[next] + state.tShift[next];
    max = state.eMarks[next];
    const line = state.src.slice(pos, max);
    if (line.trim().endsWith('$$')) {
      lastLine = line.trim().slice(0, -2);
      found = true;
    }
  }
  if (!found) throw new MathError(`unclosed $$ starting at line ${startLine + 1}`);
  state.line = next + 1;
  const token = state.push('math_block', 'math', 0);
  token.block = true;
  token.content = [
    firstLine,
    next > startLine + 1 ? state.getLines(startLine + 1, next, state.tShift[startLine], true) : '',
    lastLine,
  ]
    .filter((s) => s.trim() !== '')
    .join('\n');
  token.map = [startLine, state.line];
  token.markup = '$$';
  return true;
}

/** Install the `$` and `$$` rules and their KaTeX renderers on a markdown-it instance. */
export function mathPlugin(md: MarkdownIt): void {
  md.inline.ruler.after('escape', 'math_inline', mathInline);
  md.block.ruler.before('fence', 'math_block', mathBlock, { alt: ['paragraph', 'reference', 'blockquote', 'list'] });
  md.renderer.rules.math_inline = (tokens, idx) =>
    renderInline(tokens[idx].content, (tokens[idx].meta as { tail?: string } | null)?.tail ?? '', md.utils.escapeHtml);
  md.renderer.rules.math_block = (tokens, idx) => {
    const tex = tokens[idx].content;
    const tag = equationTag(tex);
    const id = tag ? ` id="eq-${md.utils.escapeHtml(tag)}"` : '';
    return `<div class="math-display"${id}>${typeset(tex, true)}</div>\n`;
  };
}
