/** Number formatting shared by the charts' axes and readouts: rounded, never "NaN" on screen. */
import { format } from 'd3';

const fixed3 = format('.3~g');
const sci = format('.2~e');

/** A number rounded for display: three significant digits, scientific notation outside [1e-3, 1e5). */
export function formatNumber(v: number): string {
  if (!Number.isFinite(v)) return '–';
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return sci(v);
  return fixed3(v);
}
