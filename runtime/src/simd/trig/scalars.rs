//! The concrete type behind a generic array of angles: f64 and f32 arrays go to the
//! lane-parallel kernels ([`f64_lanes`], [`f32_lanes`]),
//! any other `RealField` type to its own `sin_cos` per angle (its [`SinCos`]); and the
//! casts that hand a kernel's result back as the caller's generic type.

use core::any::Any;

use nalgebra::RealField;

use super::sin_cos::SinCos;
use super::{f32_lanes, f64_lanes};

impl<T: RealField + Copy> SinCos for T {
    #[inline(always)]
    fn sin_cos_each<const K: usize>(x: [Self; K]) -> ([Self; K], [Self; K]) {
        sin_cos_scalars(x)
    }
}

/// [`sin_cos_all`](super::sin_cos_all) of a `RealField` type.
#[inline]
fn sin_cos_scalars<T: RealField + Copy, const K: usize>(x: [T; K]) -> ([T; K], [T; K]) {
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
pub(super) fn cast_one<T: 'static + Copy, U: 'static + Copy, const K: usize>(out: [U; K]) -> Option<[T; K]> {
    (&out as &dyn Any).downcast_ref::<[T; K]>().copied()
}

/// `out` as `([T; K], [T; K])`, when that is its type (always, where it is called).
#[inline(always)]
fn cast<T: 'static + Copy, U: 'static + Copy, const K: usize>(out: ([U; K], [U; K])) -> Option<([T; K], [T; K])> {
    (&out as &dyn Any).downcast_ref::<([T; K], [T; K])>().copied()
}

/// `T::sin_cos` of each angle.
#[inline]
pub(super) fn scalar<T: RealField + Copy, const K: usize>(x: [T; K]) -> ([T; K], [T; K]) {
    let (mut s, mut c) = (x, x);
    for i in 0..K {
        (s[i], c[i]) = x[i].sin_cos();
    }
    (s, c)
}
