//! Forward dynamics' solve: x = D⁻¹ b by a Cholesky factorisation whose pivots must be
//! positive beyond rounding ([`pivot_is_positive`], the test the generated code makes
//! too), and [`DynamicsError`] when they are not.

use nalgebra::{Cholesky, Const, RealField, SMatrix, SVector};

/// Why a dynamics computation has no answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum DynamicsError {
    /// The mass matrix D(q) is not (numerically) positive definite, so D q̈ = b has no
    /// unique solution.
    SingularMassMatrix,
}

impl core::fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::SingularMassMatrix => write!(f, "the mass matrix D(q) is not positive definite"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for DynamicsError {}

/// Whether the pivot p_j of D = L diag(p) Lᵀ (p_j = L_jj² of D = L Lᵀ) of an N×N mass
/// matrix is positive beyond rounding: p_j > c ε |D_jj| with c = N + 1 and ε the
/// machine epsilon of `T`. The factors of a symmetric D computed in floating point are
/// those of D + ΔD with |ΔD_jj| ≤ (N + 1) ε D_jj to first order (Higham, *Accuracy and
/// Stability of Numerical Algorithms*, 2nd ed., Thm. 10.3), so a smaller pivot cannot be
/// told from zero; the test is relative to the pivot's own diagonal entry, never to the
/// largest one. NaN fails. The runtime and the generated code both decide with it.
///
/// ```
/// use denavit_runtime::dynamics::pivot_is_positive;
/// // A 1e-6 kg·m² flange whose pivot is half its diagonal entry, in f32: positive.
/// assert!(pivot_is_positive(7, 0.5e-6_f32, 1e-6));
/// // A pivot that is rounding noise of its diagonal entry, or zero: singular.
/// assert!(!pivot_is_positive(7, 1e-7_f32 * 1e-6, 1e-6));
/// assert!(!pivot_is_positive(7, 0.0_f64, 0.0));
/// assert!(!pivot_is_positive(2, f64::NAN, 1.0));
/// ```
#[inline]
#[must_use]
pub fn pivot_is_positive<T: RealField + Copy>(n: usize, pivot: T, d_jj: T) -> bool {
    pivot > T::default_epsilon() * nalgebra::convert::<f64, T>((n + 1) as f64) * d_jj.abs()
}

/// The Cholesky factorisation D = L Lᵀ of a D that passes: every pivot L_jj²
/// [`pivot_is_positive`] against D_jj, and `significant(j)` for every j.
///
/// # Errors
/// [`DynamicsError::SingularMassMatrix`] otherwise.
pub(crate) fn cholesky_checked<T: RealField + Copy, const N: usize>(
    d: &SMatrix<T, N, N>,
    significant: impl Fn(usize) -> bool,
) -> Result<Cholesky<T, Const<N>>, DynamicsError> {
    let chol = d.cholesky().ok_or(DynamicsError::SingularMassMatrix)?;
    let l = chol.l_dirty();
    match (0..N).all(|j| pivot_is_positive(N, l[(j, j)] * l[(j, j)], d[(j, j)]) && significant(j)) {
        true => Ok(chol),
        false => Err(DynamicsError::SingularMassMatrix),
    }
}

/// x = D⁻¹ b by the factorisation of [`cholesky_checked`], `b` computed only for a D
/// that passes.
///
/// # Errors
/// [`DynamicsError::SingularMassMatrix`] when D does not pass.
pub(crate) fn solve_checked<T: RealField + Copy, const N: usize>(
    d: &SMatrix<T, N, N>,
    significant: impl Fn(usize) -> bool,
    b: impl FnOnce() -> SVector<T, N>,
) -> Result<SVector<T, N>, DynamicsError> {
    cholesky_checked(d, significant).map(|chol| chol.solve(&b()))
}
