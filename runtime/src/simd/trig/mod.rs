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
mod float;
mod scalars;
mod sin_cos;
#[cfg(test)]
mod tests;

pub use atan2::{atan2_all, atan2_or_zero_all};
pub use sin_cos::{sin_cos_all, sin_cos_padded, SinCos};
