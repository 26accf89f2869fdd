//! Lanes of configurations: one value of each of L configurations side by side, so that
//! one straight-line body computes K(q), J(q) or τ of L configurations at once
//! (`fk_many`, `jacobian_many`, `inverse_dynamics_many`, see [`crate::batch`]).
//!
//! The generated code writes those three bodies once, generic over [`Real`]: the scalar
//! methods run them on `T: RealField + Copy`, the batches on [`Lanes`] of f64 or f32,
//! whose arithmetic is lane by lane (LLVM turns it into SIMD instructions) and whose
//! `sin_cos` is the lane-parallel polynomial of [`crate::trig`] over all lanes. Each
//! lane therefore computes exactly what the scalar body computes for its
//! configuration, bit for bit.

use core::ops::{Add, Mul, Neg, Sub};

use nalgebra::{RealField, Scalar};
use simba::scalar::{SubsetOf, SupersetOf};

use crate::trig;

/// The scalar of a generated body: what `fk`, `jacobian` and `inverse_dynamics` need
/// (+, −, ×, negation, constants from f64, `sin_cos` of their angles). Every
/// `RealField + Copy` type is one, and so are [`Lanes`] of f64 and f32.
pub trait Real:
    Scalar + Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self> + SupersetOf<f64>
{
    /// 0.
    fn zero() -> Self;
    /// 1.
    fn one() -> Self;
    /// `(sin x_i, cos x_i)` of every angle, as [`trig::sin_cos_all`].
    fn sin_cos_each<const K: usize>(x: [Self; K]) -> ([Self; K], [Self; K]);
}

impl<T: RealField + Copy> Real for T {
    #[inline(always)]
    fn zero() -> Self {
        nalgebra::zero()
    }

    #[inline(always)]
    fn one() -> Self {
        nalgebra::one()
    }

    #[inline(always)]
    fn sin_cos_each<const K: usize>(x: [Self; K]) -> ([Self; K], [Self; K]) {
        trig::sin_cos_scalars(x)
    }
}

/// L values side by side, one per configuration; +, −, × and negation lane by lane.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Lanes<T, const L: usize>(pub [T; L]);

/// f64 configurations a batch computes at once: 4 on targets with SIMD registers (two
/// SSE2 or NEON registers, one AVX register per value), else 1.
pub const F64_LANES: usize = if SIMD { 4 } else { 1 };
/// f32 configurations a batch computes at once: 8 on targets with SIMD registers, else 1
/// (a Cortex-M4's single-precision FPU has no vector lanes).
pub const F32_LANES: usize = if SIMD { 8 } else { 1 };
const SIMD: bool = cfg!(any(
    target_arch = "x86_64",
    target_arch = "aarch64",
    all(target_arch = "x86", target_feature = "sse2"),
    all(target_arch = "wasm32", target_feature = "simd128")
));

impl<T: Copy, const L: usize> Lanes<T, L> {
    /// Every lane `x`.
    #[inline(always)]
    #[must_use]
    pub fn splat(x: T) -> Self {
        Self([x; L])
    }
}

/// `impl $op for Lanes<T, L>`, lane by lane.
macro_rules! lane_op {
    ($op:ident, $method:ident) => {
        impl<T: Copy + $op<Output = T>, const L: usize> $op for Lanes<T, L> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: Self) -> Self {
                Self(core::array::from_fn(|l| self.0[l].$method(rhs.0[l])))
            }
        }
    };
}

lane_op!(Add, add);
lane_op!(Sub, sub);
lane_op!(Mul, mul);

impl<T: Copy + Neg<Output = T>, const L: usize> Neg for Lanes<T, L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self(self.0.map(|x| -x))
    }
}

/// `Real` and `convert::<f64, _>` (the generated constants) for lanes of a float type.
macro_rules! lanes_of {
    ($t:ty, $sin_cos:path) => {
        impl<const L: usize> SubsetOf<Lanes<$t, L>> for f64 {
            #[inline(always)]
            fn to_superset(&self) -> Lanes<$t, L> {
                Lanes::splat(*self as $t)
            }

            #[inline(always)]
            fn from_superset_unchecked(element: &Lanes<$t, L>) -> Self {
                element.0.first().map_or(0.0, |&x| f64::from(x))
            }

            #[inline(always)]
            fn is_in_subset(element: &Lanes<$t, L>) -> bool {
                element.0.windows(2).all(|w| w[0] == w[1])
            }
        }

        impl<const L: usize> Real for Lanes<$t, L> {
            #[inline(always)]
            fn zero() -> Self {
                Self::splat(0.0)
            }

            #[inline(always)]
            fn one() -> Self {
                Self::splat(1.0)
            }

            #[inline(always)]
            fn sin_cos_each<const K: usize>(x: [Self; K]) -> ([Self; K], [Self; K]) {
                // Angle by angle, the scalar path's lane-parallel call on its L lanes.
                let (mut s, mut c) = ([Self::zero(); K], [Self::zero(); K]);
                for i in 0..K {
                    (s[i].0, c[i].0) = $sin_cos(x[i].0);
                }
                (s, c)
            }
        }
    };
}

lanes_of!(f64, trig::f64_lanes::sin_cos_all);
lanes_of!(f32, trig::f32_lanes::sin_cos_all);
