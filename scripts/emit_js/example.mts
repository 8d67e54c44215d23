// Type-checked by scripts/ci/check_emit_js.sh with `tsc --noEmit --strict`
// against the declarations `rotseq emit js --types` writes (copied beside
// the module as rotseq.d.mts): Arrays and Float64Arrays are accepted, the
// results have their exact types, and what is wrong is refused (each
// expect-error directive below fails the check if its line type-checks, as
// it would were anything typed `any`).
import {
  formulas,
  LOCK_THRESHOLD,
  zyx_vector_intrinsic_angle_rates,
  zyx_vector_intrinsic_angular_velocity,
  zyx_vector_intrinsic_compose,
  zyx_vector_intrinsic_decompose,
  zyx_vector_intrinsic_decompose_checked,
  type AngleRates,
  type CheckedDecomposition,
  type Decomposition,
  type Matrix9,
  type Vec3,
} from "./rotseq.mjs";

const m: Matrix9 = zyx_vector_intrinsic_compose([0.3, -1.2, 2.5]);
const fromTyped: Decomposition = zyx_vector_intrinsic_decompose(Float64Array.from(m));
const [yaw, pitch, roll]: Vec3 = zyx_vector_intrinsic_decompose(m).angles;
const locked: boolean = fromTyped.locked;
const checked: CheckedDecomposition = zyx_vector_intrinsic_decompose_checked(m);
const flag: 0 | 1 | 3 = checked.flag;
const w = zyx_vector_intrinsic_angular_velocity([yaw, pitch, roll], new Float64Array([0.1, 0.2, 0.3]));
const back: AngleRates = zyx_vector_intrinsic_angle_rates([yaw, pitch, roll], w.moving);
const body: Vec3 = w.fixed;
const latex: string = formulas.zyx_vector_intrinsic.angles[0];
const at: number = formulas.zyx_vector_intrinsic.lock_at[0] + LOCK_THRESHOLD;
console.log(locked, flag, back.singular, body, latex, at);

// @ts-expect-error strings are not numbers
zyx_vector_intrinsic_decompose(["1", "0", "0", "0", "1", "0", "0", "0", "1"]);
// @ts-expect-error the angles are numbers, not strings
const s: string = zyx_vector_intrinsic_decompose(m).angles[0];
// @ts-expect-error locked is a boolean
const n: number = zyx_vector_intrinsic_decompose(m).locked;
// @ts-expect-error no such form
console.log(formulas.zyx_sideways, s, n);
// @ts-expect-error angle_rates takes two arguments
zyx_vector_intrinsic_angle_rates([0, 0, 0]);
