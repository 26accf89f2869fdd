//! Batches of configurations through the generated bodies: [`many`], what the generated
//! `fk_many`, `jacobian_many` and `inverse_dynamics_many` call.
//!
//! In f64 (f32) the configurations go [`F64_LANES`] ([`F32_LANES`]) at a time through the
//! body on [`F64s`] ([`F32s`]), the remainder one at a time through the scalar body; any other
//! `RealField` type goes one at a time. No heap.

use core::any::TypeId;

use nalgebra::{RealField, SMatrix, SVector};
use simba::scalar::SubsetOf;

use crate::simd::lanes::{F32s, F64s, Pack, F32_LANES, F64_LANES};

/// `out[k] = body(inputs[0][k], …, inputs[M−1][k])` for every k below the shortest
/// length of `out` and the inputs (entries beyond it are left as they are).
///
/// `scalar`, `f64s` and `f32s` are one body on three scalars: `T`, and lanes of f64
/// and f32 configurations. Each lane computes what `scalar` computes, so the results do
/// not depend on where a configuration falls in the batch.
#[inline]
pub fn many<T, const N: usize, const M: usize, const R: usize, const C: usize>(
    inputs: [&[SVector<T, N>]; M],
    out: &mut [SMatrix<T, R, C>],
    scalar: impl Fn([&SVector<T, N>; M]) -> SMatrix<T, R, C>,
    f64s: impl Fn([&SVector<F64s, N>; M]) -> SMatrix<F64s, R, C>,
    f32s: impl Fn([&SVector<F32s, N>; M]) -> SMatrix<F32s, R, C>,
) where
    T: RealField + Copy,
{
    let len = inputs.iter().fold(out.len(), |n, x| n.min(x.len()));
    let out = &mut out[..len];
    let done = in_lanes::<T, f64, F64s, F64_LANES, N, M, R, C>(inputs, out, f64s)
        .or_else(|| in_lanes::<T, f32, F32s, F32_LANES, N, M, R, C>(inputs, out, f32s))
        .unwrap_or(0);
    for (k, out) in out.iter_mut().enumerate().skip(done) {
        *out = scalar(inputs.map(|x| &x[k]));
    }
}

/// When `T` is `U`: the whole chunks of L configurations of `out` by `body` on lanes,
/// and how many configurations that was; else `None`.
#[inline(always)]
fn in_lanes<T, U, V, const L: usize, const N: usize, const M: usize, const R: usize, const C: usize>(
    inputs: [&[SVector<T, N>]; M],
    out: &mut [SMatrix<T, R, C>],
    body: impl Fn([&SVector<V, N>; M]) -> SMatrix<V, R, C>,
) -> Option<usize>
where
    T: RealField + Copy,
    U: nalgebra::Scalar + Copy + SubsetOf<f64>,
    V: Pack<U, L>,
    f64: SubsetOf<U>,
{
    if TypeId::of::<T>() != TypeId::of::<U>() {
        return None;
    }
    // T is U: the conversions through f64 are exact, and vanish when compiled.
    let to_u = |x: T| nalgebra::convert::<f64, U>(x.to_subset_unchecked());
    let whole = out.len() / L * L;
    for (c, chunk) in out.chunks_exact_mut(L).enumerate() {
        // `from_fn` over the inputs, not `inputs.map`: the array's `map` (a `try_map`) stays
        // an out-of-line call here, and it made the SCARA's f64 τ batch as slow as its loop.
        let x: [SVector<V, N>; M] =
            core::array::from_fn(|m| SVector::from_fn(|i, _| V::pack(core::array::from_fn(|l| to_u(inputs[m][c * L + l][i])))));
        let y = body(x.each_ref()).map(V::unpack);
        for (l, out) in chunk.iter_mut().enumerate() {
            *out = y.map(|v| nalgebra::convert::<f64, T>(v[l].to_superset()));
        }
    }
    Some(whole)
}
