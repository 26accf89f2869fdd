//! [`Real`]: the scalar a generated body is written over, one trait for a `RealField`
//! type (the scalar methods) and for [`Lanes`](super::lanes::Lanes) of f64 and f32 (the
//! batches, implemented in [`lanes`](super::lanes)). Its angles go through the
//! lane-parallel [`trig`](super::trig), whose [`SinCos`] it requires.

use core::ops::{Add, Mul, Neg, Sub};

use nalgebra::{RealField, Scalar};
use simba::scalar::SupersetOf;

use super::trig::SinCos;

/// The scalar of a generated body: what `fk`, `jacobian` and `inverse_dynamics` need
/// (+, −, ×, negation, constants from f64, and `sin_cos` of their angles by [`SinCos`]). Every
/// `RealField + Copy` type is one, and so are [`Lanes`](super::lanes::Lanes) of f64 and f32.
pub trait Real:
    Scalar + Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self> + SupersetOf<f64>
    + SinCos
{
    /// 0.
    fn zero() -> Self;
    /// 1.
    fn one() -> Self;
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
}
