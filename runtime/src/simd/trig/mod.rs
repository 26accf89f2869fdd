//! Sine and cosine of many angles in one call, lane-parallel: what the generated code
//! calls for the angles of one configuration (`docs/trig.md`).
//!
//! [`sin_cos_all`] evaluates, for f64 and f32, every angle x by the same straight-line
//! code, which LLVM vectorises across the angles:
//!
//! - Cody–Waite reduction: n = round(|x| · 2/π), r = |x| − n·π/2 with π/2 split into
//!   parts whose products with n are exact, the remainder kept as a sum hi + lo;
//! - minimax polynomials on |r| ≤ π/4: sin r ≈ r + r³ S(r²), cos r ≈ 1 − r²/2 + r⁴ C(r²);
//! - the quadrant n mod 4 swaps and negates them; sin takes the sign of x.
//!
//! f32 is computed in f32 arithmetic only (no double-precision routine is linked: a
//! single-precision FPU runs it in hardware). Angles beyond the fast range are reduced
//! exactly per lane: in f64 by the scalar libm path, in f32 by an integer Payne–Hanek
//! reduction. NaN and ±∞ give NaN, as libm. Any other `RealField` type gets
//! `T::sin_cos` per angle.
//!
//! [`atan2_all`] does the same for atan2 of many pairs (the generated closed-form IK's
//! angles, a level of its solver at a time): fdlibm's reduction and polynomial on
//! min/max of |y|, |x|, then the octant; f32 in f32.

mod atan2;
#[cfg(test)]
mod atan2_tests;
pub(crate) mod f32_lanes;
pub(crate) mod f64_lanes;
#[cfg(test)]
mod tests;

use core::any::Any;
use core::ops::{Add, BitAnd, BitOr, BitXor, Mul, Not, Shl};

use nalgebra::RealField;

use crate::simd::lanes::Real;

pub use atan2::{atan2_all, atan2_or_zero_all};

/// `(sin x_i, cos x_i)` of every angle, as two arrays in the order of `x`.
///
/// For f64 and f32 a lane-parallel polynomial (within 1 ulp of libm, `docs/trig.md`);
/// for another `RealField` type its own `sin_cos` per angle. The choice is made on the
/// concrete type at compile time. [`Lanes`](crate::simd::lanes::Lanes) of f64 or f32 (the
/// batches' L configurations) take the same polynomial, lane by lane.
///
/// ```
/// use denavit_runtime::trig::sin_cos_all;
/// let (s, c) = sin_cos_all([0.5_f64, -2.0, 1e7]);
/// assert!((s[1] - (-2.0_f64).sin()).abs() <= 2e-16 && (c[2] - 1e7_f64.cos()).abs() <= 2e-16);
/// ```
#[inline]
#[must_use]
pub fn sin_cos_all<T: Real, const K: usize>(x: [T; K]) -> ([T; K], [T; K]) {
    T::sin_cos_each(x)
}

/// [`sin_cos_all`] of a `RealField` type.
#[inline]
pub(crate) fn sin_cos_scalars<T: RealField + Copy, const K: usize>(x: [T; K]) -> ([T; K], [T; K]) {
    let any: &dyn Any = &x;
    if let Some(x) = any.downcast_ref::<[f64; K]>() {
        if let Some(out) = cast(f64_lanes::sin_cos_all(*x)) {
            return out;
        }
    } else if let Some(x) = any.downcast_ref::<[f32; K]>() {
        if let Some(out) = cast(f32_lanes::sin_cos_all(*x)) {
            return out;
        }
    }
    scalar(x)
}

/// `out` as `[T; K]`, when that is its type (always, where it is called).
#[inline(always)]
fn cast_one<T: 'static + Copy, U: 'static + Copy, const K: usize>(out: [U; K]) -> Option<[T; K]> {
    (&out as &dyn Any).downcast_ref::<[T; K]>().copied()
}

/// `out` as `([T; K], [T; K])`, when that is its type (always, where it is called).
#[inline(always)]
fn cast<T: 'static + Copy, U: 'static + Copy, const K: usize>(out: ([U; K], [U; K])) -> Option<([T; K], [T; K])> {
    (&out as &dyn Any).downcast_ref::<([T; K], [T; K])>().copied()
}

/// `T::sin_cos` of each angle.
#[inline]
fn scalar<T: RealField + Copy, const K: usize>(x: [T; K]) -> ([T; K], [T; K]) {
    let (mut s, mut c) = (x, x);
    for i in 0..K {
        (s[i], c[i]) = x[i].sin_cos();
    }
    (s, c)
}

/// The float operations the lanes of both widths share.
trait Lane: Copy + core::ops::Add<Output = Self> + core::ops::Sub<Output = Self> {
    /// `(s, e)` with s = fl(a + b) and s + e = a + b exactly, when |a| ≥ |b| or a + b
    /// is exact (Dekker's Fast2Sum).
    #[inline(always)]
    fn fast_two_sum(self, b: Self) -> (Self, Self) {
        let s = self + b;
        (s, b - (s - self))
    }
}

impl Lane for f64 {}
impl Lane for f32 {}

/// The bits of a float of either width.
trait Bits:
    Copy
    + BitAnd<Output = Self>
    + BitOr<Output = Self>
    + BitXor<Output = Self>
    + Not<Output = Self>
    + Shl<u32, Output = Self>
    + Mul<Output = Self>
    + Add<Output = Self>
{
    const ONE: Self;
    const ALL: Self;
    /// The shift from bit 1 to the sign bit.
    const TO_SIGN: u32;
}

impl Bits for u64 {
    const ONE: Self = 1;
    const ALL: Self = u64::MAX;
    const TO_SIGN: u32 = 62;
}

impl Bits for u32 {
    const ONE: Self = 1;
    const ALL: Self = u32::MAX;
    const TO_SIGN: u32 = 30;
}

/// The bits of (sin x, cos x) from those of the kernels' (s, c) at the remainder of
/// x = ±(n π/2 + r): by n mod 4, (s, c), (c, −s), (−s, −c), (−c, s); sin with `sign`,
/// the sign bit of x.
#[inline(always)]
fn quadrant<B: Bits>(n: B, sign: B, s: B, c: B) -> (B, B) {
    let two = B::ONE + B::ONE;
    let swap = (n & B::ONE) * B::ALL;
    let sin = ((s & !swap) | (c & swap)) ^ ((n & two) << B::TO_SIGN) ^ sign;
    let cos = ((c & !swap) | (s & swap)) ^ ((((n & (two + B::ONE)) + B::ONE) & two) << B::TO_SIGN);
    (sin, cos)
}
