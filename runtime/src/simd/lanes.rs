//! Lanes of configurations: one value of each of L configurations side by side, so that
//! one straight-line body computes K(q) or τ of L configurations at once (`fk_many`,
//! `inverse_dynamics_many`, see [`crate::simd::batch`]).
//!
//! The generated code writes its bodies once, generic over [`Real`]: the scalar methods
//! run them on `T: RealField + Copy`, the batches on [`F64s`] and [`F32s`], one vector
//! register of the target ([`F64_LANES`]), SIMD vectors of the `wide` crate whose `sin_cos` is the
//! lane-parallel polynomial of [`crate::simd::trig`] on each angle's lanes. Each lane
//! computes what the scalar body computes for its configuration, bit for bit.

use core::ops::{Add, Mul, Neg, Sub};

use simba::scalar::SubsetOf;

pub use super::real::Real;
use super::trig::{f32_lanes, f64_lanes, SinCos};

/// Values side by side, one per configuration, in a SIMD vector of the `wide` crate
/// (SSE2, AVX, NEON or WASM SIMD where the target has them, else plain arrays): +, −
/// and × lane by lane, negation by the sign bit (−0 stays −0, as for a scalar).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Lanes<V>(pub V);

/// [`F64_LANES`] f64 configurations side by side: one vector register of the target.
#[cfg(target_feature = "avx")]
pub type F64s = Lanes<wide::f64x4>;
/// [`F64_LANES`] f64 configurations side by side: one vector register of the target.
#[cfg(not(target_feature = "avx"))]
pub type F64s = Lanes<wide::f64x2>;
/// [`F32_LANES`] f32 configurations side by side: one vector register of the target.
#[cfg(target_feature = "avx")]
pub type F32s = Lanes<wide::f32x8>;
/// [`F32_LANES`] f32 configurations side by side: one vector register of the target.
#[cfg(not(target_feature = "avx"))]
pub type F32s = Lanes<wide::f32x4>;
/// f64 configurations a batch computes at once: 4 with AVX's 256-bit registers, else 2
/// (SSE2, NEON, WASM SIMD: 128 bits). Lanes that span two registers double the body's
/// register pressure, and its spills cost more than the lanes gain.
pub const F64_LANES: usize = if cfg!(target_feature = "avx") { 4 } else { 2 };
/// f32 configurations a batch computes at once: 8 with AVX, else 4, as [`F64_LANES`].
pub const F32_LANES: usize = 2 * F64_LANES;

/// Lanes of `L` values of `U`, in and out.
pub trait Pack<U, const L: usize>: Real {
    /// The lanes `x`, lane l from `x[l]`.
    fn pack(x: [U; L]) -> Self;
    /// The lanes as an array.
    fn unpack(self) -> [U; L];
}

/// `impl $op for Lanes<V>` by V's own.
macro_rules! lane_op {
    ($op:ident, $method:ident) => {
        impl<V: $op<Output = V>> $op for Lanes<V> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: Self) -> Self {
                Self(self.0.$method(rhs.0))
            }
        }
    };
}

lane_op!(Add, add);
lane_op!(Sub, sub);
lane_op!(Mul, mul);

/// `Real`, `SinCos`, `Pack` and `convert::<f64, _>` (the generated constants) for the lanes of a
/// `wide` vector of `$t`.
macro_rules! lanes_of {
    ($v:ty, $t:ty, $l:expr, $sin_cos:path) => {
        impl Neg for Lanes<$v> {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                Self(self.0 ^ <$v>::splat(-0.0))
            }
        }

        impl SubsetOf<Lanes<$v>> for f64 {
            #[inline(always)]
            fn to_superset(&self) -> Lanes<$v> {
                Lanes(<$v>::splat(*self as $t))
            }

            #[inline(always)]
            fn from_superset_unchecked(element: &Lanes<$v>) -> Self {
                f64::from(element.0.to_array()[0])
            }

            #[inline(always)]
            fn is_in_subset(element: &Lanes<$v>) -> bool {
                element.0.to_array().windows(2).all(|w| w[0] == w[1])
            }
        }

        impl Real for Lanes<$v> {
            #[inline(always)]
            fn zero() -> Self {
                Self(<$v>::splat(0.0))
            }

            #[inline(always)]
            fn one() -> Self {
                Self(<$v>::splat(1.0))
            }
        }

        impl Lanes<$v> {
            /// (sin, cos) of the first `count` angles of `x`, angle by angle, the scalar
            /// path's lane-parallel call on its lanes; the others 0.
            #[inline(always)]
            fn sin_cos_first<const K: usize>(x: [Self; K], count: usize) -> ([Self; K], [Self; K]) {
                let (mut s, mut c) = ([Self::zero(); K], [Self::zero(); K]);
                for i in 0..count.min(K) {
                    let (si, ci) = $sin_cos(x[i].0.to_array());
                    (s[i], c[i]) = (Self(<$v>::new(si)), Self(<$v>::new(ci)));
                }
                (s, c)
            }
        }

        impl SinCos for Lanes<$v> {
            #[inline(always)]
            fn sin_cos_each<const K: usize>(x: [Self; K]) -> ([Self; K], [Self; K]) {
                Self::sin_cos_first(x, K)
            }

            #[inline(always)]
            fn sin_cos_each_padded<const K: usize>(x: [Self; K]) -> ([Self; K], [Self; K]) {
                // The repeated last angle once: these vectors run across configurations.
                if K < 2 {
                    return Self::sin_cos_first(x, K);
                }
                let (mut s, mut c) = Self::sin_cos_first(x, K - 1);
                (s[K - 1], c[K - 1]) = (s[K - 2], c[K - 2]);
                (s, c)
            }
        }

        impl Pack<$t, $l> for Lanes<$v> {
            #[inline(always)]
            fn pack(x: [$t; $l]) -> Self {
                Self(<$v>::new(x))
            }

            #[inline(always)]
            fn unpack(self) -> [$t; $l] {
                self.0.to_array()
            }
        }
    };
}

#[cfg(target_feature = "avx")]
lanes_of!(wide::f64x4, f64, F64_LANES, f64_lanes::sin_cos_inlined);
#[cfg(target_feature = "avx")]
lanes_of!(wide::f32x8, f32, F32_LANES, f32_lanes::sin_cos_all);
#[cfg(not(target_feature = "avx"))]
lanes_of!(wide::f64x2, f64, F64_LANES, f64_lanes::sin_cos_inlined);
#[cfg(not(target_feature = "avx"))]
lanes_of!(wide::f32x4, f32, F32_LANES, f32_lanes::sin_cos_all);

#[cfg(test)]
mod tests {
    use super::{F64s, Pack, F64_LANES};
    use crate::trig::{sin_cos_all, sin_cos_padded};

    /// Lanes of angle `i`: a different value in each lane.
    fn angle(i: usize) -> F64s {
        F64s::pack(core::array::from_fn(|l| 0.3 + 1.7 * i as f64 - 2.9 * l as f64))
    }

    /// The padded call on lanes: every angle's lanes as the full call's, the repeated last
    /// angle too (computed once, copied).
    #[test]
    fn padded_lanes_equal_the_full_call() {
        let x: [F64s; 5] = core::array::from_fn(|i| angle(i.min(3)));
        let (s, c) = sin_cos_padded(x);
        let (s_all, c_all) = sin_cos_all(x);
        for i in 0..5 {
            assert_eq!((s[i].unpack(), c[i].unpack()), (s_all[i].unpack(), c_all[i].unpack()), "angle {i}");
        }
        let lane0 = sin_cos_all(core::array::from_fn::<f64, 5, _>(|i| x[i].unpack()[0]));
        assert_eq!(s[4].unpack()[0], lane0.0[4]);
        assert!(F64_LANES >= 2 && s[4].unpack()[1] != s[4].unpack()[0]);
    }

    /// One angle: nothing is repeated, nothing dropped.
    #[test]
    fn padded_single_angle_is_computed() {
        let (s, c) = sin_cos_padded([angle(2)]);
        assert_eq!((s[0].unpack(), c[0].unpack()), (sin_cos_all([angle(2)]).0[0].unpack(), sin_cos_all([angle(2)]).1[0].unpack()));
        assert!(s[0].unpack()[0] != 0.0);
    }
}
