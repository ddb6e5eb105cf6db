/**
 * The MathML Core fixes of src/content/mathml.ts on KaTeX's output, and the math font's coverage: every
 * character of every chapter's formulas is in src/content/fonts/quatlab-math.woff2
 * (scripts/make-math-font.py), so no formula falls back to another face.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { typeset } from '../../src/content/math.ts';
import { coreMathml, inlineRows, mathAlphanumeric } from '../../src/content/mathml.ts';
import { buildSite } from '../../src/content/site.ts';

describe('KaTeX MathML for MathML Core', () => {
  it('maps mathvariant letters to the Unicode mathematical alphanumerics, holes included', () => {
    expect(mathAlphanumeric('v', 'bold')).toBe('𝐯');
    expect(mathAlphanumeric('A', 'bold')).toBe('𝐀');
    expect(mathAlphanumeric('0', 'bold')).toBe('𝟎');
    expect(mathAlphanumeric('R', 'double-struck')).toBe('ℝ'); // U+211D, not U+1D549 (unassigned)
    expect(mathAlphanumeric('H', 'double-struck')).toBe('ℍ');
    expect(mathAlphanumeric('S', 'double-struck')).toBe('𝕊');
    expect(mathAlphanumeric('h', 'italic')).toBe('ℎ');
    expect(mathAlphanumeric('ω', 'bold')).toBe('𝛚');
    expect(mathAlphanumeric('+', 'bold')).toBeNull();
    expect(mathAlphanumeric('x', 'no-such-variant')).toBeNull();
    const html = typeset('\\mathbf{v} \\in \\mathbb{R}^3, \\mathbf{0}', false);
    expect(html).toContain('<mi>𝐯</mi>');
    expect(html).toContain('<mi>ℝ</mi>');
    expect(html).toContain('<mn>𝟎</mn>');
    expect(html).not.toMatch(/mathvariant="(bold|double-struck)"/);
  });

  it('drops the TeX annotation and splits an inline formula after top-level relations and operators', () => {
    const html = typeset('p = a + b', false);
    expect(html).not.toContain('annotation');
    expect(html).not.toContain('semantics');
    expect(html).toContain('<mrow><mi>p</mi><mo>=</mo></mrow><mrow><mi>a</mi><mo>+</mo></mrow><mrow><mi>b</mi></mrow>');
    expect(inlineRows(html)).toBe(3);
    // No break inside brackets' arguments is forced, none after a leading or unary sign.
    expect(inlineRows(typeset('-x', false))).toBe(1);
    expect(inlineRows(typeset('s_i', false))).toBe(1);
    // Displays are not split.
    expect(typeset('a = b', true)).toContain('<mrow><mi>a</mi><mo>=</mo><mi>b</mi></mrow>');
  });

  it('spaces as TeX does: unary signs, function names, \\big brackets, \\, and primes', () => {
    expect(typeset('[-\\theta^2]', false)).toContain('<mo lspace="0em" rspace="0em">−</mo>');
    expect(typeset('a = -1', false)).toContain('<mo lspace="0em" rspace="0em">−</mo>');
    expect(typeset('(a) - b', false)).toContain('<mo>−</mo>'); // after a closing bracket: binary
    expect(typeset('\\cos\\theta', false)).toContain('<mo rspace="0.1667em">\u2061</mo>');
    expect(typeset('\\sin(x)', false)).toContain('<mo>\u2061</mo><mo stretchy="false">(</mo>');
    expect(typeset('\\big(x\\big)', false)).toContain('<mo fence="false" lspace="0em" rspace="0em" stretchy="true"');
    expect(typeset('a\\,b', false)).toContain('<mspace width="0.1667em"></mspace>');
    expect(typeset("r'", false)).toContain('<mrow><mi>r</mi><mo mathvariant="normal" lspace="0em" rspace="0em">′</mo></mrow>');
    expect(typeset("q'_1", false)).toContain('<msub><mrow><mi>q</mi><mo mathvariant="normal" lspace="0em" rspace="0em">′</mo></mrow><mn>1</mn></msub>');
    expect(typeset('\\bar q', false)).toContain('<mo>¯</mo>');
  });

  it('spends one element per formula and per token: no wrapper span, no row around a single token', () => {
    const x = typeset('x', false);
    expect(x).toBe('<math class="katex" xmlns="http://www.w3.org/1998/Math/MathML"><mi>x</mi></math>');
    // a_{12}: KaTeX puts the subscript in a row of one token.
    const s = typeset('a_{12} = b', true);
    expect(s).toContain('<msub><mi>a</mi><mn>12</mn></msub>');
    expect(s).not.toContain('<span');
    // A row around one operator stays (an operator's form and spacing depend on its siblings).
    const row = coreMathml('<span class="katex"><math><mrow><mi>a</mi><mrow><mo>∗</mo></mrow><mrow><mn>2</mn></mrow></mrow></math></span>', true);
    expect(row).toBe('<math class="katex"><mrow><mi>a</mi><mrow><mo>∗</mo></mrow><mn>2</mn></mrow></math>');
    // A row with attributes stays (\sym's mark on more than one token).
    expect(coreMathml('<span class="katex"><math><mrow data-glossary="q"><mi>q</mi></mrow></math></span>', false)).toContain('<mrow data-glossary="q"><mi>q</mi></mrow>');
  });

  it('sets a display number as text after the formula, with or without parentheses', () => {
    expect(typeset('x \\tag{6.14}', true)).toMatch(/<\/math><span class="eq-tag">\(6\.14\)<\/span>$/);
    expect(typeset('x \\tag*{A}', true)).toMatch(/<span class="eq-tag">A<\/span>$/);
    expect(typeset('x \\tag{6.14}', true)).not.toContain('6.14)</mtext>');
  });
});

describe('the math font', () => {
  const coverage = JSON.parse(readFileSync(new URL('../../src/content/fonts/quatlab-math.json', import.meta.url), 'utf8')) as { unicodes: number[] };
  const covered = new Set(coverage.unicodes);

  it('covers every character of every chapter\'s formulas (run scripts/make-math-font.py after new symbols)', () => {
    const missing = new Map<string, string>();
    for (const [path, { html }] of buildSite(new URL('../../content', import.meta.url).pathname)) {
      for (const m of html.matchAll(/<math[\s\S]*?<\/math>/g)) {
        const text = m[0].replace(/<[^>]+>/g, '').replace(/&amp;/g, '&').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"');
        for (const c of text) {
          const cp = c.codePointAt(0) as number;
          // U+2061 (function application) and U+2062 (invisible times) are never drawn.
          if (cp !== 0x2061 && cp !== 0x2062 && !covered.has(cp)) missing.set(c, path);
        }
      }
    }
    expect([...missing].map(([c, file]) => `U+${(c.codePointAt(0) as number).toString(16).toUpperCase()} ${c} (${file})`)).toEqual([]);
  });
});
