/** The chapter figures, by widget id (merged into src/widgets/registry.ts). */
import { QuatCalculatorElement } from './calculator.ts';
import { QuatDoubleCoverElement } from './double-cover.ts';
import { QuatPowerElement } from './power.ts';
import { QuatRotateVectorElement } from './rotate-vector.ts';

export const FIGURE_ELEMENTS: Readonly<Record<string, CustomElementConstructor>> = {
  'quat-calculator': QuatCalculatorElement,
  'quat-rotate-vector': QuatRotateVectorElement,
  'quat-double-cover': QuatDoubleCoverElement,
  'quat-power': QuatPowerElement,
};
