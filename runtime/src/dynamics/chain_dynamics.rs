//! `impl Dynamics for DhChain`: each quantity by the fastest of the algorithms in
//! [`lagrange`], [`rnea`] and [`crba`] (measured by the `dynamics_algorithms` bench on a
//! 6-DoF PUMA 560), all of which stay public and are tested against each other.
//!
//! A link without inertial parameters counts as massless, so on a table without any
//! (`DhChain::has_dynamics() == false`) D, C, G and τ are all zero, and
//! [`Dynamics::try_forward_dynamics`] returns [`SingularMassMatrix`](crate::DynamicsError::SingularMassMatrix)
//! (`forward_dynamics` NaN): never a panic.

use nalgebra::{Cholesky, Const, RealField, SMatrix, SVector};

use super::forward::{cholesky_checked, pivot_is_positive, DynamicsError};
use super::interface::{Dynamics, DynamicsDerivatives, ForwardPartials, Partials};
use super::{crba, derivatives, lagrange, rnea};
use crate::model::chain::DhChain;

impl<T: RealField + Copy, const N: usize> Dynamics<T, N> for DhChain<T, N> {
    /// D(q) by the composite-rigid-body algorithm ([`crba::mass_matrix`]).
    fn mass_matrix(&self, q: &SVector<T, N>) -> SMatrix<T, N, N> {
        crba::mass_matrix(self, q)
    }

    /// The Christoffel C(q, q̇) of the lecture, by [`lagrange::coriolis_summed`] (tested
    /// equal to [`lagrange::coriolis`], 3× faster on the PUMA).
    fn coriolis(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> SMatrix<T, N, N> {
        lagrange::coriolis_summed(self, q, qd)
    }

    /// G(q) by one Newton–Euler pass ([`rnea::gravity`]; as fast as [`lagrange::gravity`]
    /// within the noise of the bench).
    fn gravity(&self, q: &SVector<T, N>) -> SVector<T, N> {
        rnea::gravity(self, q, &self.gravity)
    }

    /// τ by one Newton–Euler pass ([`rnea::inverse_dynamics`]).
    fn inverse_dynamics(&self, q: &SVector<T, N>, qd: &SVector<T, N>, qdd: &SVector<T, N>) -> SVector<T, N> {
        rnea::inverse_dynamics(self, q, qd, qdd, &self.gravity)
    }

    /// q̈ = D⁻¹ (τ − C q̇ − G) as the trait's provided method (each pivot against its
    /// own diagonal entry, [`pivot_is_positive`]), and besides each D_jj above
    /// the rounding of its own world-frame sum: D_jj > (N + 1) ε σ_j with σ_j of
    /// [`crba::mass_matrix_and_scales`], so that a joint that moves no mass (D_jj = 0,
    /// computed as a residue of order ε σ_j) makes D singular here too.
    fn try_forward_dynamics(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<SVector<T, N>, DynamicsError> {
        checked_cholesky(self, q).map(|chol| chol.solve(&(tau - self.bias(q, qd))))
    }
}

impl<T: RealField + Copy, const N: usize> DynamicsDerivatives<T, N> for DhChain<T, N> {
    /// (∂τ/∂q, ∂τ/∂q̇) by tangent passes of the Newton–Euler recursion
    /// ([`derivatives::inverse_dynamics_derivatives`]).
    fn inverse_dynamics_derivatives(&self, q: &SVector<T, N>, qd: &SVector<T, N>, qdd: &SVector<T, N>) -> Partials<T, N> {
        derivatives::inverse_dynamics_derivatives(self, q, qd, qdd, &self.gravity)
    }

    /// D⁻¹ from the Cholesky factorisation D = L Lᵀ that [`Dynamics::try_forward_dynamics`]
    /// makes and tests (the same pivot and scale tests).
    fn try_mass_matrix_inverse(&self, q: &SVector<T, N>) -> Result<SMatrix<T, N, N>, DynamicsError> {
        checked_cholesky(self, q).map(|chol| chol.inverse())
    }

    /// −D⁻¹ ∂τ/∂q, −D⁻¹ ∂τ/∂q̇ and D⁻¹ from one tested factorisation of D, ∂τ/∂q and ∂τ/∂q̇
    /// of [`derivatives::inverse_dynamics_derivatives`] at q̈ = D⁻¹ (τ − C q̇ − G).
    fn try_forward_dynamics_derivatives(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<ForwardPartials<T, N>, DynamicsError> {
        let chol = checked_cholesky(self, q)?;
        let qdd = chol.solve(&(tau - self.bias(q, qd)));
        let (dq, dqd) = self.inverse_dynamics_derivatives(q, qd, &qdd);
        Ok((-chol.solve(&dq), -chol.solve(&dqd), chol.inverse()))
    }
}

/// D = L Lᵀ tested as in `try_forward_dynamics`: each pivot against its diagonal entry, and
/// each D_jj above the rounding of its world-frame sum.
fn checked_cholesky<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
) -> Result<Cholesky<T, Const<N>>, DynamicsError> {
    let (d, scales) = crba::mass_matrix_and_scales(chain, q);
    cholesky_checked(&d, |j| pivot_is_positive(N, d[(j, j)], scales[j]))
}
