//! [`Real`]: the scalar a generated body is written over, one trait for a `RealField`
//! type (the scalar methods) and for [`Lanes`](super::lanes::Lanes) of f64 and f32 (the
//! batches, implemented in [`lanes`](super::lanes)). Its `sin_cos_each` is where the
//! lane-parallel [`trig`](super::trig) comes in.

use core::ops::{Add, Mul, Neg, Sub};

use nalgebra::{RealField, Scalar};
use simba::scalar::SupersetOf;

use super::trig::scalars::sin_cos_scalars;

/// The scalar of a generated body: what `fk`, `jacobian` and `inverse_dynamics` need
/// (+, −, ×, negation, constants from f64, `sin_cos` of their angles). Every
/// `RealField + Copy` type is one, and so are [`Lanes`](super::lanes::Lanes) of f64 and f32.
pub trait Real:
    Scalar + Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self> + SupersetOf<f64>
{
    /// 0.
    fn zero() -> Self;
    /// 1.
    fn one() -> Self;
    /// `(sin x_i, cos x_i)` of every angle, as [`trig::sin_cos_all`](super::trig::sin_cos_all).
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
        sin_cos_scalars(x)
    }
}
