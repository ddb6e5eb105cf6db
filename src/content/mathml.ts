/**
 * KaTeX's MathML made right for MathML Core, the MathML that browsers render natively (Chromium since
 * 109, Firefox, Safari). The chapter pages ship only MathML, no HTML copy of each formula: one
 * formula costs a tenth of the page elements, and screen readers read the same MathML the eye sees.
 *
 * Three things KaTeX writes for MathML 3 that MathML Core does not render, fixed at build time:
 * - `mathvariant` other than `normal` (`\mathbf{v}`, `\mathbb{R}`) is ignored by Chromium, so bold
 *   vectors would come out in italic: the letters become the Unicode mathematical alphanumerics
 *   (𝐯, ℝ) that every math font has, and the attribute goes.
 * - An inline formula is one unbreakable box in MathML Core; a long one would run out of a phone's
 *   column. It is split after its top-level relations and binary operators into rows that the CSS
 *   (`math { display: inline-flex; flex-wrap: wrap }` in prose.css) lets wrap, as TeX breaks lines.
 * - The `<semantics>` wrapper and the TeX `<annotation>` are dropped: two elements per formula that
 *   no one sees and screen readers skip.
 * - `\bar`'s accent U+02C9 (in no math font) becomes the macron U+00AF.
 * - TeX's spacing where MathML Core's operator dictionary differs: a thin space after a function
 *   name before its argument (`\cos\theta`, not before a parenthesis), and none around a sign that
 *   opens a row or follows an opening bracket, a relation or a comma (`[-\theta^2`, `= -1`), and none
 *   around `\big(` (an opening bracket in TeX).
 * - KaTeX's thin and thick spaces (`\,` `\;`) are Unicode space characters in `<mtext>`, whose width
 *   depends on the font (and math fonts lack them): they become `<mspace>` of TeX's 3 mu and 5 mu.
 * - Element count (a long chapter has about 700 formulas): KaTeX's `<span class="katex">` around each
 *   `<math>` goes (the class moves onto `<math>`), and a row of a single token (`<mrow><mi>x</mi></mrow>`)
 *   becomes the token.
 * - A prime is a superscript in KaTeX's MathML, which sets the font's prime (already a raised glyph) at
 *   script size, small and high: `q'` and `q'_1` become the letter followed by its prime.
 */

/** Start of each alphabet of the Mathematical Alphanumeric Symbols block (U+1D400…), per variant. */
const ALPHABETS: Readonly<Record<string, { upper?: number; lower?: number; digit?: number; greekUpper?: number; greekLower?: number }>> = {
  bold: { upper: 0x1d400, lower: 0x1d41a, digit: 0x1d7ce, greekUpper: 0x1d6a8, greekLower: 0x1d6c2 },
  italic: { upper: 0x1d434, lower: 0x1d44e, greekUpper: 0x1d6e2, greekLower: 0x1d6fc },
  'bold-italic': { upper: 0x1d468, lower: 0x1d482, greekUpper: 0x1d71c, greekLower: 0x1d736 },
  script: { upper: 0x1d49c, lower: 0x1d4b6 },
  fraktur: { upper: 0x1d504, lower: 0x1d51e },
  'double-struck': { upper: 0x1d538, lower: 0x1d552, digit: 0x1d7d8 },
  'sans-serif': { upper: 0x1d5a0, lower: 0x1d5ba, digit: 0x1d7e2 },
  monospace: { upper: 0x1d670, lower: 0x1d68a, digit: 0x1d7f6 },
};

/** Letters Unicode had encoded before the block (Letterlike Symbols): the block leaves holes for them. */
const HOLES: Readonly<Record<string, Readonly<Record<string, number>>>> = {
  italic: { h: 0x210e },
  script: { B: 0x212c, E: 0x2130, F: 0x2131, H: 0x210b, I: 0x2110, L: 0x2112, M: 0x2133, R: 0x211b, e: 0x212f, g: 0x210a, o: 0x2134 },
  fraktur: { C: 0x212d, H: 0x210c, I: 0x2111, R: 0x211c, Z: 0x2128 },
  'double-struck': { C: 0x2102, H: 0x210d, N: 0x2115, P: 0x2119, Q: 0x211a, R: 0x211d, Z: 0x2124 },
};

/** The mathematical alphanumeric of `ch` in `variant`, or null when Unicode has none. */
export function mathAlphanumeric(ch: string, variant: string): string | null {
  const a = ALPHABETS[variant];
  if (!a) return null;
  const hole = HOLES[variant]?.[ch];
  if (hole) return String.fromCodePoint(hole);
  const c = ch.codePointAt(0) ?? 0;
  let base: number | undefined;
  let offset = 0;
  if (c >= 0x41 && c <= 0x5a) [base, offset] = [a.upper, c - 0x41];
  else if (c >= 0x61 && c <= 0x7a) [base, offset] = [a.lower, c - 0x61];
  else if (c >= 0x30 && c <= 0x39) [base, offset] = [a.digit, c - 0x30];
  else if (c >= 0x391 && c <= 0x3a9 && c !== 0x3a2) [base, offset] = [a.greekUpper, c - 0x391];
  else if (c >= 0x3b1 && c <= 0x3c9) [base, offset] = [a.greekLower, c - 0x3b1];
  return base === undefined ? null : String.fromCodePoint(base + offset);
}

const ENTITIES: Readonly<Record<string, string>> = { '&amp;': '&', '&lt;': '<', '&gt;': '>', '&quot;': '"', '&#x27;': "'" };
const unescape = (s: string) => s.replace(/&(?:amp|lt|gt|quot|#x27);/g, (e) => ENTITIES[e]);
const escape = (s: string) => s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c] as string);

/** `<mi mathvariant="bold">v</mi>` → `<mi>𝐯</mi>` (and the same for `mn`), where every character maps. */
function mapVariants(mml: string): string {
  return mml.replace(/<(mi|mn) mathvariant="([a-z-]+)">([^<]*)<\/\1>/g, (whole, tag: string, variant: string, text: string) => {
    if (variant === 'normal') return whole;
    const chars = [...unescape(text)];
    const mapped = chars.map((ch) => mathAlphanumeric(ch, variant));
    if (mapped.some((m) => m === null)) return whole;
    // A single mapped letter in <mi> must not be italicized again: MathML Core leaves non-Latin/Greek
    // code points upright, so no mathvariant is needed.
    return `<${tag}>${escape(mapped.join(''))}</${tag}>`;
  });
}

/** Widths of the space characters KaTeX writes for `\,` (U+2009), `\:` (U+205F) and `\;` (U+2005 U+200A), in em. */
const SPACES: Readonly<Record<string, number>> = { '\u2009': 3 / 18, '\u205f': 4 / 18, '\u2005': 0.25, '\u200a': 5 / 18 - 0.25 };

/** Closing brackets: a sign after one is a binary operator, not a unary one. */
const CLOSERS = new Set([')', ']', '}', '|', '‖', '∣', '∥', '⟩', '⌉', '⌋']);

/** Operators after which an inline formula may break (TeX breaks after relations and binary operators). */
const BREAK_AFTER = new Set(['=', '<', '>', '≤', '≥', '≠', '≈', '≡', '≅', '∈', '⊂', '→', '↦', '⇒', '+', '−', '×', '⋅', '∘']);

/** The top-level children of `<mrow>…</mrow>` (the whole string), as source slices, or null. */
function rowChildren(row: string): string[] | null {
  const m = /^<mrow>([\s\S]*)<\/mrow>$/.exec(row);
  if (!m) return null;
  const inner = m[1];
  const children: string[] = [];
  const tagRe = /<(\/?)([a-zA-Z]+)[^>]*?(\/?)>/g;
  let depth = 0;
  let start = 0;
  for (let t = tagRe.exec(inner); t; t = tagRe.exec(inner)) {
    const [, close, , selfClose] = t;
    if (selfClose) {
      if (depth === 0) children.push(inner.slice(t.index, tagRe.lastIndex));
      continue;
    }
    if (!close) {
      if (depth === 0) start = t.index;
      depth++;
    } else {
      depth--;
      if (depth === 0) children.push(inner.slice(start, tagRe.lastIndex));
      if (depth < 0) return null;
    }
  }
  return depth === 0 ? children : null;
}

/** Splits an inline formula's top row into rows that end after a relation or binary operator. */
function splitInline(math: string): string {
  const m = /^(<math[^>]*>)(<mrow>[\s\S]*<\/mrow>)(<\/math>)$/.exec(math);
  if (!m) return math;
  const children = rowChildren(m[2]);
  if (!children) return math;
  const groups: string[][] = [[]];
  children.forEach((c, i) => {
    groups[groups.length - 1].push(c);
    const op = /^<mo(?: [^>]*)?>([^<]*)<\/mo>$/.exec(c);
    // Not after a sign made unary above (lspace 0): TeX does not break between a sign and its operand.
    if (op && !c.includes('lspace="0em"') && BREAK_AFTER.has(unescape(op[1])) && i > 0 && i < children.length - 1) groups.push([]);
  });
  if (groups.length === 1) return math;
  return m[1] + groups.map((g) => `<mrow>${g.join('')}</mrow>`).join('') + m[3];
}

/**
 * KaTeX's `output: 'mathml'` (a `<span class="katex"><math>…</math></span>`) for MathML Core: no
 * semantics/annotation, mathematical alphanumerics for mathvariant, and breakable rows inline.
 */
export function coreMathml(katexHtml: string, display: boolean): string {
  let s = katexHtml.replace(/<semantics>([\s\S]*)<annotation encoding="application\/x-tex">[\s\S]*?<\/annotation><\/semantics>/, '$1');
  s = mapVariants(s);
  // KaTeX's \bar is the modifier letter macron, which math fonts lack; the spacing macron is theirs.
  s = s.replace(/<mo>ˉ<\/mo>/g, '<mo>¯</mo>');
  s = s.replace(/<mtext>([\u2009\u205f\u2005\u200a]+)<\/mtext>/g, (_, sp: string) => {
    const em = [...sp].reduce((w, c) => w + SPACES[c], 0);
    return `<mspace width="${Math.round(em * 1e4) / 1e4}em"></mspace>`;
  });
  s = s.replace(/<mo fence="false" stretchy="true"/g, '<mo fence="false" lspace="0em" rspace="0em" stretchy="true"');
  const PRIME = '<mo mathvariant="normal" lspace="0em" rspace="0em">′</mo>';
  s = s.replaceAll(/<msup>(<mi>[^<]*<\/mi>)<mo mathvariant="normal" lspace="0em" rspace="0em">′<\/mo><\/msup>/g, `<mrow>$1${PRIME}</mrow>`);
  s = s.replaceAll(/<msubsup>(<mi>[^<]*<\/mi>)(<mi>[^<]*<\/mi>|<mn>[^<]*<\/mn>)<mo mathvariant="normal" lspace="0em" rspace="0em">′<\/mo><\/msubsup>/g, `<msub><mrow>$1${PRIME}</mrow>$2</msub>`);
  s = s.replace(/<mo>\u2061<\/mo>(?!<mo)/g, '<mo rspace="0.1667em">\u2061</mo>');
  s = s.replace(/(<mrow>|<math[^>]*>|<mo(?: [^>]*)?>([^<]*)<\/mo>)<mo>([+−±∓])<\/mo>/g, (whole, before: string, prev: string | undefined, sign: string) =>
    prev !== undefined && CLOSERS.has(unescape(prev)) ? whole : `${before}<mo lspace="0em" rspace="0em">${sign}</mo>`,
  );
  // A row of one token is the token (MathML Core lays both out alike); not for <mo>, whose form and
  // spacing depend on its place among its siblings, nor a row with attributes (\sym's mark).
  s = s.replace(/<mrow>(<(mi|mn|mtext)(?: [^>]*)?>[^<]*<\/\2>)<\/mrow>/g, '$1');
  if (!display) s = s.replace(/<math[\s\S]*<\/math>/, (math) => splitInline(math));
  // KaTeX's wrapper <span class="katex"> goes: its class moves onto <math> (one element less per formula).
  return s.replace(/^<span class="katex">(<math)([\s\S]*<\/math>)<\/span>$/, '$1 class="katex"$2');
}

/** How many boxes an inline formula can break into (its top-level rows after coreMathml). */
export function inlineRows(html: string): number {
  const m = /<math[^>]*>([\s\S]*)<\/math>/.exec(html);
  if (!m) return 0;
  return rowChildren(`<mrow>${m[1]}</mrow>`)?.filter((c) => c.startsWith('<mrow')).length ?? 0;
}
