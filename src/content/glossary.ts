/**
 * The site's one table of symbols: what each symbol means, and the page that introduces it. It feeds
 * the glossary page (`::: glossary` in content/glossary.md, rendered by src/content/blocks.ts) and the
 * hover/focus meanings in the prose: `\sym{theta}{\theta}` inside `$…$` typesets θ exactly as `\theta`
 * and marks it with `data-glossary="theta"` and its meaning (KaTeX `\htmlData`, the only trusted HTML
 * command). An unknown id fails the build.
 *
 * One symbol, one meaning across the site: when a page needs another meaning for a letter, it gets
 * another entry with another id (and, preferably, another letter). Add new entries at the END.
 */

export interface GlossaryEntry {
  /** The symbol as the pages typeset it (KaTeX, may use the macros of src/content/math.ts). */
  readonly tex: string;
  /** Plain text (no $ math, no Markdown): the glossary page and the hover tooltip. */
  readonly meaning: string;
  /** Slug of the page that introduces the symbol (content/<slug>.md). */
  readonly page: string;
}

export const GLOSSARY: Readonly<Record<string, GlossaryEntry>> = {
  q: {
    tex: 'q = [s, \\v{v}]',
    meaning: 'a quaternion: a scalar part s and a vector part v in R³, written [s, v]; the pages write it [w, (x, y, z)] in code',
    page: 'rotational-modalities',
  },
  qconj: { tex: 'q^*', meaning: 'the conjugate of q = [s, v]: [s, −v]; for a unit quaternion it is also the inverse', page: 'rotational-modalities' },
  qinv: { tex: 'q^{-1}', meaning: 'the inverse of a non-zero quaternion: q* divided by the squared norm of q', page: 'rotational-modalities' },
  H: { tex: '\\Hq', meaning: 'the quaternions, a four-dimensional number system in which multiplication does not commute', page: 'rotational-modalities' },
  H1: { tex: '\\Hone', meaning: 'the unit quaternions (norm 1), the 3-sphere S³ in R⁴: the quaternions that represent rotations', page: 'rotational-modalities' },
  n: { tex: '\\v{n}', meaning: 'a unit vector of R³: the axis of a rotation', page: 'rotational-modalities' },
  theta: {
    tex: '\\theta',
    meaning: 'half the rotation angle: the unit quaternion q = [cos θ, sin θ n] rotates by the full angle 2θ about n',
    page: 'rotational-modalities',
  },
  logq: { tex: '\\log q', meaning: 'the logarithm of a unit quaternion [cos θ, sin θ n]: the pure quaternion [0, θ n]', page: 'rotational-modalities' },
  h: { tex: 'h', meaning: 'the interpolation parameter between two key frames, running from 0 at the first key to 1 at the next', page: 'interpolation' },
  qi: { tex: 'q_i', meaning: 'the i-th key frame (a unit quaternion) of a series of keys q₀, q₁, q₂, …', page: 'interpolation' },
  si: { tex: 's_i', meaning: 'Squad’s inner control point at key qᵢ (report eq. 6.15), computed from qᵢ₋₁, qᵢ and qᵢ₊₁', page: 'interpolation' },
  gamma: { tex: '\\gamma', meaning: 'an interpolation curve on the unit sphere: γ(t) is a unit quaternion for each parameter value t', page: 'interpolation' },
  N: { tex: 'N', meaning: 'the number of frames of a discretized curve, the key frames included', page: 'interpolation' },
  ck: { tex: 'c_k', meaning: 'Spring’s weight on the curvature at the key frames (report 6.3.7); 1 means no extra weight', page: 'interpolation' },
  E: { tex: 'E', meaning: 'the energy of a curve: the summed squared tangential curvature (report eq. 6.23), lower is smoother', page: 'interpolation' },
  V: { tex: 'V(q_i)', meaning: 'the velocity approximation of report eq. 5.1: the mean distance in R⁴ from frame qᵢ to its two neighbours', page: 'visualizing-curves' },
  omega: { tex: '\\omega', meaning: 'an angular velocity: a vector of R³ along the instantaneous axis, its length the turning rate in radians per unit time', page: 'derivative' },
  phi: { tex: '\\phi', meaning: 'a rotation angle: the angle an object turns through; its quaternion carries the half angle θ = φ/2', page: 'geometric-transformations' },
  m: { tex: 'm', meaning: 'the number of key frames (chapter 6); k appears only in c_k, the key weight', page: 'interpolation' },
  t: { tex: 't', meaning: 'the global parameter (time) of an interpolation curve γ(t); within one interval the pages use h instead', page: 'interpolation' },
};

/** Ids of `\sym{id}{…}` in a formula. */
export function symbolIds(tex: string): string[] {
  return [...tex.matchAll(/\\sym\s*\{([^{}]*)\}/g)].map((m) => m[1].trim());
}

/**
 * Why a formula's symbol marks are wrong (an unknown id, or a raw `\htmlData`/`\htmlClass`/… that only
 * `\sym` may produce), or null when they are fine.
 */
export function symbolProblem(tex: string): string | null {
  if (/\\(?:html(?:Data|Class|Id|Style)|href|url)\b/.test(tex)) return 'write \\sym{id}{symbol} instead of KaTeX\u2019s \\html…, \\href and \\url commands';
  const bad = symbolIds(tex).filter((id) => !Object.hasOwn(GLOSSARY, id));
  return bad.length ? `unknown glossary symbol ${bad.map((b) => `"${b}"`).join(', ')} in \\sym (the symbols are listed in src/content/glossary.ts)` : null;
}

/**
 * Adds each marked symbol's meaning to the typeset HTML (`data-meaning`, read by the page script's
 * tooltip); `escape` is the site's attribute escaping.
 */
export function annotateSymbols(html: string, escape: (s: string) => string): string {
  return html.replace(/data-glossary="([^"]*)"/g, (m, id: string) => {
    const e = GLOSSARY[id];
    return e ? `${m} data-meaning="${escape(e.meaning)}"` : m;
  });
}
