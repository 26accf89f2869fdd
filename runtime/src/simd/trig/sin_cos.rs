//! The entry point of sine and cosine, [`sin_cos_all`], generic over the scalars whose
//! angles it evaluates ([`SinCos`]); the kernels are elsewhere in the room.

/// A scalar whose angles [`sin_cos_all`] evaluates: every `RealField + Copy` type
/// (`scalars.rs`: the lane-parallel polynomial for f64 and f32, else its own `sin_cos`)
/// and [`Lanes`](crate::simd::lanes::Lanes) of f64 and f32 (`lanes.rs`: the polynomial
/// lane by lane). The scalar of a generated body, [`Real`](crate::simd::lanes::Real),
/// is one.
pub trait SinCos: Copy {
    /// `(sin x_i, cos x_i)` of every angle, as [`sin_cos_all`].
    fn sin_cos_each<const K: usize>(x: [Self; K]) -> ([Self; K], [Self; K]);

    /// [`SinCos::sin_cos_each`] of angles whose last repeats the one before it, as
    /// [`sin_cos_padded`].
    #[inline(always)]
    fn sin_cos_each_padded<const K: usize>(x: [Self; K]) -> ([Self; K], [Self; K]) {
        Self::sin_cos_each(x)
    }
}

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
pub fn sin_cos_all<T: SinCos, const K: usize>(x: [T; K]) -> ([T; K], [T; K]) {
    T::sin_cos_each(x)
}

/// [`sin_cos_all`] of angles whose last, `x[K − 1]`, is `x[K − 2]` again: the generated
/// code's padding of an odd count (three or more), because LLVM vectorises one
/// configuration's angles in pairs and leaves an odd count's polynomials scalar. The
/// [`Lanes`](crate::simd::lanes::Lanes) of a batch, whose vectors run across
/// configurations rather than angles, evaluate the repeated angle once.
///
/// ```
/// use denavit_runtime::trig::{sin_cos_all, sin_cos_padded};
/// assert_eq!(sin_cos_padded([0.5_f64, -2.0, -2.0]), sin_cos_all([0.5_f64, -2.0, -2.0]));
/// ```
#[inline]
#[must_use]
pub fn sin_cos_padded<T: SinCos, const K: usize>(x: [T; K]) -> ([T; K], [T; K]) {
    T::sin_cos_each_padded(x)
}
