/**
 * The prose directives of issue 11: computed numbers ({{ID}}), proofs (::: proof), predict blocks
 * (::: predict) and glossary symbols (\sym{id}{…}, ::: glossary): rendering, and the build errors for
 * an unknown ID, attribute, target or symbol.
 */
import { describe, expect, it } from 'vitest';
import { parseSetList } from '../../src/content/blocks.ts';
import { computedText, formatValue } from '../../src/content/computed.ts';
import { GLOSSARY, symbolIds } from '../../src/content/glossary.ts';
import { renderBody } from '../../src/content/render.ts';
import { buildSite } from '../../src/content/site.ts';
import { presetResult, stepAtKey, VALUES } from '../../src/content/values.ts';
import { frameSteps, velocity } from '../../src/lib/analysis/velocity.ts';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const widget = '::: widget quat-explorer preset=table51\nFigure 5.1: the explorer.\n:::';

describe('computed numbers {{ID}}', () => {
  it('render the library value in a span carrying data-computed and what it is', () => {
    const { html } = renderBody('The step falls from {{t51-squad-step-before-key4}} to {{t51-squad-step-after-key4}}.');
    const before = stepAtKey(presetResult('table51', 'squad').curve, 4, -1);
    const after = stepAtKey(presetResult('table51', 'squad').curve, 4, 1);
    expect(html).toContain(`<span class="computed" data-computed="t51-squad-step-before-key4" title="Table 5.1, Squad`);
    expect(html).toContain(`>${before.toPrecision(3)}</span> to `);
    expect(html).toContain(`>${after.toPrecision(3)}</span>.`);
  });

  it('work in widget captions, and leave {{…}} inside math and code alone', () => {
    const { html } = renderBody('::: widget quat-explorer preset=cusp\nFigure 7.3: Squad has energy {{cusp-squad-energy}}.\n:::');
    expect(html).toMatch(/<figcaption>Figure 7\.3: Squad has energy <span class="computed" data-computed="cusp-squad-energy"/);
    expect(renderBody('Write `{{cusp-squad-energy}}` here.').html).toContain('<code>{{cusp-squad-energy}}</code>');
    expect(renderBody('$\\{\\{x\\}\\}$').html).not.toContain('data-computed');
  });

  it('fail the build on an unknown ID, naming the line and the ID; and name the page in a site build', () => {
    expect(() => renderBody('one\n\ntwo {{no-such-value}}')).toThrow(/line 3: unknown computed value \{\{no-such-value\}\}/);
    const dir = mkdtempSync(join(tmpdir(), 'quatlab-content-'));
    writeFileSync(join(dir, 'index.md'), '---\ntitle: Contents\norder: 0\nsummary: s\n---\n# Contents\n');
    writeFileSync(join(dir, 'page.md'), '---\nnumber: 3\ntitle: T\norder: 1\nsummary: s\n---\n# 3 T\n\nA {{tpyo}} here.\n');
    expect(() => buildSite(dir)).toThrow(/page\.md: line 9: unknown computed value \{\{tpyo\}\}/);
  });

  it('fail on a non-finite value, naming the ID', () => {
    const table = { bad: { what: 'x', compute: () => Number.NaN }, inf: { what: 'x', compute: () => 1 / 0 } };
    expect(() => computedText('bad', table)).toThrow(/\{\{bad\}\} is NaN, not a finite number/);
    expect(() => computedText('inf', table)).toThrow(/\{\{inf\}\} is Infinity/);
  });

  it('format numbers with fixed significant digits, a true minus and powers of ten for small ones', () => {
    expect(formatValue(0.0070312, 3)).toBe('0.00703');
    expect(formatValue(0.5, 3)).toBe('0.500');
    expect(formatValue(-1.23456, 2)).toBe('\u22121.2');
    expect(formatValue(3.2262e-5, 3)).toBe('3.23×10<sup>\u22125</sup>');
    expect(formatValue(12345.6, 3)).toBe('12346');
    expect(formatValue(42, 3)).toBe('42');
    expect(formatValue('a<b')).toBe('a&lt;b');
  });

  it('every registered value computes to a finite number or a string', () => {
    for (const [id, v] of Object.entries(VALUES)) {
      const out = v.compute();
      if (typeof out === 'number') expect(Number.isFinite(out), id).toBe(true);
      expect(v.what.length, id).toBeGreaterThan(10);
      expect(() => computedText(id), id).not.toThrow();
    }
  });

  it('compute the Table 5.1 steps the velocity graph shows: Squad jumps at key 4 by angle, Slerp does not', () => {
    const squad = presetResult('table51', 'squad').curve;
    const k = squad.keyIndices[4]!;
    // The steps are the chords eq. 5.1 averages: V at frame k is their mean.
    expect(velocity(squad.frames)[k - 1]).toBeCloseTo((frameSteps(squad.frames)[k - 1]! + frameSteps(squad.frames)[k]!) / 2, 14);
    const jump = (c: typeof squad, key: number) => stepAtKey(c, key, -1) / stepAtKey(c, key, 1);
    expect(jump(squad, 4)).toBeGreaterThan(1.2);
    expect(Math.abs(jump(presetResult('table51', 'slerp').curve, 4) - 1)).toBeLessThan(0.01);
    // Spread uniformly, Squad is smooth at key 4 and Slerp jumps at key 3.
    expect(Math.abs(jump(presetResult('table51', 'squad', { distribute: 'uniform' }).curve, 4) - 1)).toBeLessThan(0.01);
    expect(jump(presetResult('table51', 'slerp', { distribute: 'uniform' }).curve, 3)).toBeGreaterThan(1.2);
  });
});

describe('::: proof', () => {
  it('renders a collapsed details block whose summary starts with "Proof", Markdown and math inside', () => {
    const { html } = renderBody('::: proof\nLet $x$ be **real**.\n\n$$\na = b \\tag{6.1}\n$$\n:::\n\nAfter.');
    expect(html).toMatch(/^<div class="prose-run">\n<details class="proof">\n<summary>Proof<\/summary>\n<div class="proof-body">\n<p>Let <math class="katex"/);
    expect(html).toContain('<strong>real</strong>');
    expect(html).toContain('<div class="math-display" id="eq-6.1">');
    expect(html).toMatch(/<\/div>\n<\/details>\n<p>After\.<\/p>/);
  });

  it('takes a title "of …" (with math) into the summary', () => {
    const { html } = renderBody('::: proof of proposition 31 ($K = 0$)\nBody.\n:::');
    expect(html).toMatch(/<summary>Proof of proposition 31 \(<math class="katex"[\s\S]*\)<\/summary>/);
  });

  it('nests: a proof may hold a widget figure', () => {
    const { html, widgets } = renderBody(`::: proof\nText.\n\n${widget}\n\nMore.\n:::\nOut.`);
    expect(widgets.map((w) => w.figureId)).toEqual(['fig-5.1']);
    expect(html).toMatch(/<details class="proof">[\s\S]*<figure[\s\S]*<\/figure>\n<p>More\.<\/p>\n<\/div>\n<\/details>\n<p>Out\.<\/p>/);
  });

  it('fails on an unclosed block and on a title not starting with "of"', () => {
    expect(() => renderBody('::: proof\nno end')).toThrow(/line 1: "::: proof" is never closed/);
    expect(() => renderBody('::: proof that x\nb\n:::')).toThrow(/"::: proof of …"/);
  });
});

describe('::: predict', () => {
  const predict = (attrs: string, after = widget) => `::: predict ${attrs}\nWhich curve will the **R** follow?\n---\nThe $\\Squad$ one.\n:::\n\n${after}`;

  it('renders question, a Show me button with aria-expanded, and the hidden answer region, aimed at the next figure', () => {
    const { html } = renderBody(predict('set="methods=slerp,squad; frames=100"'));
    expect(html).toContain('<div class="predict" role="group" id="predict-1" data-predict="predict-1" data-target="fig-5.1"');
    expect(html).toContain(`data-set="${'{"methods":"slerp,squad","frames":"100"}'.replace(/"/g, '&quot;')}"`);
    expect(html).toContain('<div class="predict-question">\n<p>Which curve will the <strong>R</strong> follow?</p>\n</div>');
    expect(html).toContain('<button type="button" class="predict-button" aria-expanded="false" aria-controls="predict-1-answer">Show me</button>');
    expect(html).toMatch(/<div class="predict-answer" id="predict-1-answer" role="region" aria-label="Answer" hidden>\n<p>The <math class="katex"/);
  });

  it('aims at a figure named by for=, earlier on the page, and works without set', () => {
    const src = `${widget}\n\n::: widget quat-sphere preset=cusp\nFigure 7.3: sphere.\n:::\n\n${predict('for=fig-5.1 set=preset=cusp', 'End.')}`;
    const { html } = renderBody(src);
    expect(html).toContain('data-target="fig-5.1" data-set="{&quot;preset&quot;:&quot;cusp&quot;}"');
    expect(renderBody(predict('')).html).toMatch(/data-target="fig-5\.1" aria-labelledby/);
  });

  it('checks set against the target widget like a ::: widget line', () => {
    expect(() => renderBody(predict('set="methods=slerp,sqaud"'))).toThrow(/line 1: predict set: .*unknown method "sqaud"/);
    expect(() => renderBody(predict('set="colour=red"'))).toThrow(/quat-explorer has no attribute "colour"/);
    const rv = '::: widget quat-rotate-vector angle=1\nA vector.\n:::';
    expect(() => renderBody(predict('set="angle=99"', rv))).toThrow(/angle="99" needs a number in \[-10, 10\]/);
    expect(renderBody(predict('set="angle=2; axis=0,0,1"', rv)).html).toContain('data-set="{&quot;angle&quot;:&quot;2&quot;,&quot;axis&quot;:&quot;0,0,1&quot;}"');
  });

  it('fails without a figure after it, on an unknown for=, a missing ---, question or answer, an unknown attribute', () => {
    expect(() => renderBody(predict('', 'No figure.'))).toThrow(/line 1: predict has no widget figure after it/);
    expect(() => renderBody(predict('for=fig-9.9'))).toThrow(/for=fig-9\.9 names no figure on this page \(known: fig-5\.1\)/);
    expect(() => renderBody(`::: predict\nQ\n:::\n\n${widget}`)).toThrow(/needs a line "---"/);
    expect(() => renderBody(`::: predict\n---\nA\n:::\n\n${widget}`)).toThrow(/no question/);
    expect(() => renderBody(`::: predict\nQ\n---\n:::\n\n${widget}`)).toThrow(/no answer/);
    expect(() => renderBody(predict('colour=red'))).toThrow(/predict has no attribute "colour" \(allowed: set, for\)/);
  });

  it('splits set at ";" only before a name=, so compact keys keep their semicolons', () => {
    expect(parseSetList('keys=1,0,0,0;0,1,0,0; frames=30')).toEqual({ keys: '1,0,0,0;0,1,0,0', frames: '30' });
    expect(() => parseSetList('frames=3; frames=4')).toThrow(/twice/);
    expect(() => parseSetList('nonsense')).toThrow(/cannot read "nonsense"/);
  });

  it('numbers the blocks of a page', () => {
    const { html } = renderBody(`${predict('')}\n\n${predict('')}`);
    expect(html).toContain('id="predict-2"');
  });
});

describe('glossary symbols', () => {
  it('\\sym{id}{tex} typesets the symbol with data-glossary and its meaning, as the plain symbol would', () => {
    const { html } = renderBody('The half angle $\\sym{theta}{\\theta}$.');
    expect(html).toContain(`data-glossary="theta" data-meaning="${GLOSSARY.theta.meaning}"`);
    expect(html).toMatch(/<mi data-glossary="theta"[^>]*>θ<\/mi>/);
    expect(symbolIds('\\sym{theta}{\\theta} + \\sym{ h }{h}')).toEqual(['theta', 'h']);
  });

  it('fails the build on an unknown symbol id and on raw \\html… commands', () => {
    expect(() => renderBody('$\\sym{tehta}{\\theta}$')).toThrow(/unknown glossary symbol "tehta"/);
    expect(() => renderBody('$\\htmlData{x=1}{y}$')).toThrow(/write \\sym\{id\}\{symbol\}/);
    expect(() => renderBody('$\\htmlClass{x}{y}$')).toThrow(/write \\sym/);
  });

  it('::: glossary renders every entry as a row with its symbol, meaning and page link', () => {
    const titles = new Map(Object.values(GLOSSARY).map((e) => [e.page, `Title of ${e.page}`]));
    const { html } = renderBody('::: glossary\n:::', { pageTitles: titles });
    expect(html.match(/<tr id="sym-/g)?.length).toBe(Object.keys(GLOSSARY).length);
    expect(html).toContain('<tr id="sym-theta"><td class="glossary-symbol"><math class="katex"');
    expect(html).toContain('<a href="rotational-modalities.html">Title of rotational-modalities</a>');
    expect(html).not.toContain('data-glossary');
    expect(() => renderBody('::: glossary\n:::', { pageTitles: new Map() })).toThrow(/names page "rotational-modalities", which does not exist/);
  });

  it('every entry has a meaning in plain text and a symbol KaTeX typesets', () => {
    for (const [id, e] of Object.entries(GLOSSARY)) {
      expect(e.meaning, id).not.toMatch(/\$/);
      expect(e.meaning.length, id).toBeGreaterThan(10);
      expect(() => renderBody(`$\\sym{${id}}{${e.tex}}$`), id).not.toThrow();
    }
  });
});
