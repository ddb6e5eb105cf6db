/** The one colour palette shared by the charts and the 3-D views: each method keeps its colour everywhere. */

/**
 * Okabe & Ito's colour-blind-safe qualitative palette (2002), without its yellow, which is too light on
 * white paper or a projector. Distinguishable under the common forms of colour vision deficiency.
 */
export const OKABE_ITO = {
  blue: '#0072B2',
  vermillion: '#D55E00',
  green: '#009E73',
  purple: '#CC79A7',
  orange: '#E69F00',
  sky: '#56B4E9',
  black: '#222222',
  grey: '#7A7A7A',
} as const;

/** Fixed colours for the report's methods, so Slerp is blue on the sphere, in the chart and in the legend. */
const METHOD_COLORS: Readonly<Record<string, string>> = {
  slerp: OKABE_ITO.blue,
  squad: OKABE_ITO.vermillion,
  spring: OKABE_ITO.green,
  lineuler: OKABE_ITO.purple,
  linmat: OKABE_ITO.orange,
  lerp: OKABE_ITO.sky,
  nlerp: OKABE_ITO.grey,
  bezier: OKABE_ITO.black,
  hermite: '#8C6D31',
  // Beyond the report (issue 15): dark enough on white, apart in hue or lightness from the eight above.
  'catmull-rom': '#5E3C99',
  'kochanek-bartels': '#C51B7D',
  'rotation-spline': '#01665E',
};

const FALLBACK = [OKABE_ITO.blue, OKABE_ITO.vermillion, OKABE_ITO.green, OKABE_ITO.purple, OKABE_ITO.orange, OKABE_ITO.sky];

/** The colour of a method by name; methods without a fixed colour get a stable one from the palette. */
export function methodColor(method: string): string {
  const fixed = METHOD_COLORS[method];
  if (fixed) return fixed;
  let h = 0;
  for (let i = 0; i < method.length; i++) h = (h * 31 + method.charCodeAt(i)) >>> 0;
  return FALLBACK[h % FALLBACK.length];
}

/** Display names as the report spells them. */
const METHOD_LABELS: Readonly<Record<string, string>> = {
  slerp: 'Slerp',
  squad: 'Squad',
  spring: 'Spring',
  lineuler: 'LinEuler',
  linmat: 'LinMat',
  lerp: 'Lerp',
  nlerp: 'Nlerp',
  bezier: 'Bézier',
  hermite: 'Hermite',
  'catmull-rom': 'Catmull–Rom',
  'kochanek-bartels': 'Kochanek–Bartels',
  'rotation-spline': 'Rotation spline',
};

/** The report's spelling of a method name (`squad` → `Squad`); unknown names pass through. */
export function methodLabel(method: string): string {
  return METHOD_LABELS[method] ?? method;
}
