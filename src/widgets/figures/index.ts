/** The chapter figures, by widget id (merged into src/widgets/registry.ts). */
import { QuatBezierEndsElement } from './bezier-ends.ts';
import { QuatCalculatorElement } from './calculator.ts';
import { QuatCurvatureElement } from './curvature.ts';
import { QuatDexpElement } from './dexp.ts';
import { QuatHermiteElement } from './hermite.ts';
import { QuatComparisonTableElement } from './comparison-table.ts';
import { QuatKeyWeightElement } from './key-weight.ts';
import { QuatSpringStepsElement } from './spring-steps.ts';
import { QuatConverterElement } from './converter.ts';
import { QuatEulerOrderElement } from './euler-order.ts';
import { QuatEulerTheoremElement } from './euler-theorem.ts';
import { QuatGimbalElement } from './gimbal.ts';
import { QuatLerpSlerpElement } from './lerp-slerp.ts';
import { QuatPlaneCurvesElement } from './plane-curves.ts';
import { QuatDoubleCoverElement } from './double-cover.ts';
import { QuatPowerElement } from './power.ts';
import { QuatRotateVectorElement } from './rotate-vector.ts';
import { QuatComplexPlaneElement } from './complex-plane.ts';
import { QuatSandwichElement } from './sandwich.ts';
import { QuatLongWayElement } from './long-way.ts';
import { QuatWorkedExampleElement } from './worked-example.ts';

export const FIGURE_ELEMENTS: Readonly<Record<string, CustomElementConstructor>> = {
  'quat-calculator': QuatCalculatorElement,
  'quat-rotate-vector': QuatRotateVectorElement,
  'quat-double-cover': QuatDoubleCoverElement,
  'quat-power': QuatPowerElement,
  'quat-euler-theorem': QuatEulerTheoremElement,
  'quat-gimbal': QuatGimbalElement,
  'quat-euler-order': QuatEulerOrderElement,
  'quat-converter': QuatConverterElement,
  'quat-lerp-slerp': QuatLerpSlerpElement,
  'quat-plane-curves': QuatPlaneCurvesElement,
  'quat-spring-steps': QuatSpringStepsElement,
  'quat-key-weight': QuatKeyWeightElement,
  'quat-comparison-table': QuatComparisonTableElement,
  'quat-curvature': QuatCurvatureElement,
  'quat-dexp': QuatDexpElement,
  'quat-bezier-ends': QuatBezierEndsElement,
  'quat-hermite': QuatHermiteElement,
  'quat-complex-plane': QuatComplexPlaneElement,
  'quat-sandwich': QuatSandwichElement,
  'quat-long-way': QuatLongWayElement,
  'quat-worked-example': QuatWorkedExampleElement,
};
