//! atan2 of many pairs in one call, lane-parallel: what the generated closed-form IK
//! calls for the angles of one level of its solver.
//!
//! Every pair by the same straight-line code, which LLVM vectorises across the pairs:
//! t = min(|y|, |x|) / max(|y|, |x|) ∈ [0, 1]; atan t by fdlibm's reduction (t < 7/16
//! direct, t < 11/16 about ½: atan ½ + atan((2t − 1)/(2 + t)), else about 1:
//! π/4 + atan((t − 1)/(t + 1)), the constants as hi + lo) and its minimax polynomial
//! on |z| ≤ 7/16; then π/2 − · where |y| > |x|, π − · where x < 0 (the sign bit), the
//! sign of y. f32 runs the same in f32 arithmetic only. Pairs with a zero, infinite or
//! NaN component take the scalar `atan2` (its special values, as libm).

use nalgebra::RealField;

/// atan(x) ≈ x − x³ (T0 + x² T1 + …) on |x| ≤ 7/16: fdlibm's `atan` coefficients.
const AT: [f64; 11] = [
    3.333_333_333_333_293e-1,
    -1.999_999_999_987_648_3e-1,
    1.428_571_427_250_346_6e-1,
    -1.111_111_040_546_235_6e-1,
    9.090_887_133_436_507e-2,
    -7.691_876_205_044_83e-2,
    6.661_073_137_387_531e-2,
    -5.833_570_133_790_573_5e-2,
    4.976_877_994_615_932_4e-2,
    -3.653_157_274_421_691_6e-2,
    1.628_582_011_536_578_2e-2,
];
/// atan ½ and atan 1 = π/4 as hi + lo (fdlibm's `atanhi`, `atanlo`).
const HI: [f64; 2] = [4.636_476_090_008_061e-1, 7.853_981_633_974_483e-1];
const LO: [f64; 2] = [2.269_877_745_296_168_7e-17, 3.061_616_997_868_383e-17];
/// π/2 and π as hi + lo.
const PIO2: [f64; 2] = [core::f64::consts::FRAC_PI_2, 6.123_233_995_736_766e-17];
const PI: [f64; 2] = [core::f64::consts::PI, 1.224_646_799_147_353_2e-16];

/// The float operations of one lane, for f64 and f32.
trait Float:
    Copy
    + PartialOrd
    + core::ops::Add<Output = Self>
    + core::ops::Sub<Output = Self>
    + core::ops::Mul<Output = Self>
    + core::ops::Div<Output = Self>
{
    const AT: [Self; 11];
    const HI: [Self; 2];
    const LO: [Self; 2];
    const PIO2: [Self; 2];
    const PI: [Self; 2];
    const ZERO: Self;
    const ONE: Self;
    const TWO: Self;
    const SEVEN_16: Self;
    const ELEVEN_16: Self;
    const INFINITY: Self;
    /// |x| and the sign bit of x (0 or 1).
    fn split(self) -> (Self, u64);
    /// x with the sign bit `sign` (0 or 1) or-ed in.
    fn signed(self, sign: u64) -> Self;
    fn atan2_scalar(y: Self, x: Self) -> Self;
}

/// f32 constants: the f64 ones rounded, lo the rest of hi + lo.
const fn hi_lo_f32(hi: f64, lo: f64) -> [f32; 2] {
    [hi as f32, ((hi - hi as f32 as f64) + lo) as f32]
}

/// What both widths write alike: the small constants, the sign bit at `shift`, the
/// scalar atan2.
macro_rules! alike {
    ($t:ty, $bits:ty, $shift:literal) => {
        const ZERO: $t = 0.0;
        const ONE: $t = 1.0;
        const TWO: $t = 2.0;
        const SEVEN_16: $t = 0.4375;
        const ELEVEN_16: $t = 0.6875;
        const INFINITY: $t = <$t>::INFINITY;
        #[inline(always)]
        fn split(self) -> (Self, u64) {
            let b = self.to_bits();
            (<$t>::from_bits(b & !(1 << $shift)), u64::from(b >> $shift))
        }
        #[inline(always)]
        fn signed(self, sign: u64) -> Self {
            <$t>::from_bits(self.to_bits() | ((sign as $bits) << $shift))
        }
        fn atan2_scalar(y: Self, x: Self) -> Self {
            RealField::atan2(y, x)
        }
    };
}

impl Float for f64 {
    const AT: [Self; 11] = AT;
    const HI: [Self; 2] = HI;
    const LO: [Self; 2] = LO;
    const PIO2: [Self; 2] = PIO2;
    const PI: [Self; 2] = PI;
    alike!(f64, u64, 63);
}

impl Float for f32 {
    const AT: [Self; 11] = {
        let mut a = [0.0; 11];
        let mut i = 0;
        while i < 11 {
            a[i] = AT[i] as f32;
            i += 1;
        }
        a
    };
    const HI: [Self; 2] = [hi_lo_f32(HI[0], LO[0])[0], hi_lo_f32(HI[1], LO[1])[0]];
    const LO: [Self; 2] = [hi_lo_f32(HI[0], LO[0])[1], hi_lo_f32(HI[1], LO[1])[1]];
    const PIO2: [Self; 2] = hi_lo_f32(PIO2[0], PIO2[1]);
    const PI: [Self; 2] = hi_lo_f32(PI[0], PI[1]);
    alike!(f32, u32, 31);
}

/// atan t for 0 ≤ t ≤ 1, branch-free: the reduction of the module docs, then
/// hi − ((z P(z²) − lo) − z) (fdlibm's order, hi = lo = 0 for the direct range).
#[inline(always)]
fn atan_unit<F: Float>(t: F) -> F {
    let (near_half, near_one) = (!(t < F::SEVEN_16) && t < F::ELEVEN_16, !(t < F::ELEVEN_16));
    let num = if near_one { t - F::ONE } else if near_half { F::TWO * t - F::ONE } else { t };
    let den = if near_one { t + F::ONE } else if near_half { F::TWO + t } else { F::ONE };
    let (hi, lo) = if near_one { (F::HI[1], F::LO[1]) } else if near_half { (F::HI[0], F::LO[0]) } else { (F::ZERO, F::ZERO) };
    let z = num / den;
    let (zz, w) = (z * z, z * z * (z * z));
    let a = F::AT;
    let s1 = zz * (a[0] + w * (a[2] + w * (a[4] + w * (a[6] + w * (a[8] + w * a[10])))));
    let s2 = w * (a[1] + w * (a[3] + w * (a[5] + w * (a[7] + w * a[9]))));
    hi - ((z * (s1 + s2) - lo) - z)
}

/// atan2(y, x) of one pair, branch-free, and whether it is right: 0 < max(|y|, |x|) < ∞
/// and neither is NaN.
#[inline(always)]
fn lane<F: Float>(y: F, x: F) -> (F, bool) {
    let ((ay, sy), (ax, sx)) = (y.split(), x.split());
    let swap = ay > ax;
    let (num, den) = if swap { (ax, ay) } else { (ay, ax) };
    let ok = den > F::ZERO && den < F::INFINITY && num <= den;
    let a = atan_unit(num / den);
    let r = if swap { (F::PIO2[0] - a) + F::PIO2[1] } else { a };
    let r = if sx != 0 { (F::PI[0] - r) + F::PI[1] } else { r };
    (r.signed(sy), ok)
}

/// atan2(y_i, x_i) of every pair; the pairs [`lane`] does not take by the scalar `atan2`.
#[inline]
fn all<F: Float, const K: usize>(y: [F; K], x: [F; K]) -> [F; K] {
    let mut out = y;
    let mut ok = [true; K];
    for i in 0..K {
        (out[i], ok[i]) = lane(y[i], x[i]);
    }
    if ok.iter().any(|&o| !o) {
        for i in (0..K).filter(|&i| !ok[i]) {
            out[i] = F::atan2_scalar(y[i], x[i]);
        }
    }
    out
}

/// atan2(y_i, x_i) of every pair, in the order given.
///
/// For f64 and f32 lane-parallel (within 2 ulp of libm, `docs/trig.md`); for another
/// `RealField` type its own `atan2` per pair.
///
/// ```
/// use denavit_runtime::trig::atan2_all;
/// let t = atan2_all([0.5_f64, -2.0, 0.0], [1.0, -0.3, -1.0]);
/// assert!((t[1] - (-2.0_f64).atan2(-0.3)).abs() <= 5e-16 && t[2] == core::f64::consts::PI);
/// ```
#[inline]
#[must_use]
pub fn atan2_all<T: RealField + Copy, const K: usize>(y: [T; K], x: [T; K]) -> [T; K] {
    let any: &dyn core::any::Any = &(y, x);
    if let Some((y, x)) = any.downcast_ref::<([f64; K], [f64; K])>() {
        if let Some(out) = super::scalars::cast_one(all(*y, *x)) {
            return out;
        }
    } else if let Some((y, x)) = any.downcast_ref::<([f32; K], [f32; K])>() {
        if let Some(out) = super::scalars::cast_one(all(*y, *x)) {
            return out;
        }
    }
    let mut out = y;
    for i in 0..K {
        out[i] = y[i].atan2(x[i]);
    }
    out
}

/// `closed_form::atan2_or_zero` of every `[y, x, a, b]`: atan2(y, x), or 0 where a ≤ 0
/// or b ≤ 0 (the closed-form solver's free angle), all in one [`atan2_all`].
#[inline]
#[must_use]
pub fn atan2_or_zero_all<T: RealField + Copy, const K: usize>(args: [[T; 4]; K]) -> [T; K] {
    let free = args.map(|[_, _, a, b]| a <= T::zero() || b <= T::zero());
    let mut y = args.map(|[y, ..]| y);
    let mut x = args.map(|[_, x, ..]| x);
    for i in (0..K).filter(|&i| free[i]) {
        (y[i], x[i]) = (T::zero(), T::one());
    }
    let mut out = atan2_all(y, x);
    for i in (0..K).filter(|&i| free[i]) {
        out[i] = T::zero();
    }
    out
}
