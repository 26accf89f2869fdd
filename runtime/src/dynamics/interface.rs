//! The [`Dynamics`] trait: D(q) q̈ + C(q, q̇) q̇ + G(q) = τ.

use nalgebra::{RealField, SMatrix, SVector};

use super::forward::{solve_checked, DynamicsError};
use crate::kinematics::Kinematics;

/// Rigid-body dynamics of an N-joint chain: D(q) q̈ + C(q, q̇) q̇ + G(q) = τ, with C in the
/// Christoffel form of the lecture, so that Ḋ − 2C is skew-symmetric.
///
/// A `#[robot]` struct implements it when its table has inertial parameters for every
/// link (`mass`, `com`, `inertia`); a [`DhChain`](crate::DhChain) computes it where
/// [`DhChain::has_dynamics`](crate::DhChain::has_dynamics).
#[diagnostic::on_unimplemented(
    message = "`{Self}` has no dynamics: its DH table lacks inertial parameters",
    label = "no `denavit::Dynamics<{T}, {N}>` for this robot",
    note = "`#[robot]` implements `denavit::Dynamics` when every link of the table has `mass` (kg), `com` (centre of mass in link frame i) and `inertia` ([ixx, iyy, izz, ixy, ixz, iyz] about it, kg·m²)",
    note = "with them in every row (or `[[joint]]` of the file), `D(q)`, `C(q, q̇)`, `G(q)`, `τ` and `q̈` are generated too"
)]
pub trait Dynamics<T: RealField + Copy, const N: usize>: Kinematics<T, N> {
    /// The mass (inertia) matrix D(q), symmetric positive definite, N×N.
    fn mass_matrix(&self, q: &SVector<T, N>) -> SMatrix<T, N, N>;

    /// The Coriolis and centrifugal matrix C(q, q̇), C_ij = Σ_k c_ijk q̇_k with the
    /// Christoffel symbols c_ijk = ½ (∂D_ij/∂q_k + ∂D_ik/∂q_j − ∂D_jk/∂q_i).
    fn coriolis(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> SMatrix<T, N, N>;

    /// The gravity vector G(q) = ∂V/∂q.
    fn gravity(&self, q: &SVector<T, N>) -> SVector<T, N>;

    /// Inverse dynamics τ = D(q) q̈ + C(q, q̇) q̇ + G(q).
    fn inverse_dynamics(&self, q: &SVector<T, N>, qd: &SVector<T, N>, qdd: &SVector<T, N>) -> SVector<T, N>;

    /// τ of each configuration: `out[k] = inverse_dynamics(q[k], qd[k], qdd[k])` for k
    /// below the shortest of the four lengths (entries of `out` beyond it are left as
    /// they are). The generated code computes [`F64_LANES`](crate::simd::lanes::F64_LANES) f64
    /// ([`F32_LANES`](crate::simd::lanes::F32_LANES) f32) configurations at once in SIMD lanes,
    /// one vector register ([`crate::simd::batch`]), each exactly as `inverse_dynamics`; no heap.
    #[inline]
    fn inverse_dynamics_many(&self, q: &[SVector<T, N>], qd: &[SVector<T, N>], qdd: &[SVector<T, N>], out: &mut [SVector<T, N>]) {
        for (((q, qd), qdd), out) in q.iter().zip(qd).zip(qdd).zip(out) {
            *out = self.inverse_dynamics(q, qd, qdd);
        }
    }

    /// The bias b(q, q̇) = C(q, q̇) q̇ + G(q) = τ(q, q̇, 0), the torques at q̈ = 0 (what a
    /// computed-torque controller adds to D(q) q̈_ref). The generated code has it as its
    /// own body, the one its forward dynamics reads.
    #[inline]
    #[must_use]
    fn bias(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> SVector<T, N> {
        self.inverse_dynamics(q, qd, &SVector::zeros())
    }

    /// Forward dynamics q̈ = D(q)⁻¹ (τ − C(q, q̇) q̇ − G(q)), by Cholesky factorisation
    /// D = L Lᵀ, with C q̇ + G = [`Dynamics::bias`]. D counts as singular unless every pivot
    /// p_j = L_jj² passes [`pivot_is_positive`](super::pivot_is_positive), p_j > (N + 1) ε |D_jj|:
    /// each pivot against its own diagonal entry, so a light wrist next to a heavy shoulder is not
    /// mistaken for a singular D, and a D that is singular up to rounding is reported
    /// rather than inverted.
    ///
    /// # Errors
    /// [`DynamicsError::SingularMassMatrix`] when D(q) is not positive definite.
    fn try_forward_dynamics(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<SVector<T, N>, DynamicsError> {
        solve_checked(&self.mass_matrix(q), |_| true, || tau - self.bias(q, qd))
    }

    /// Forward dynamics as [`Dynamics::try_forward_dynamics`]; where D(q) is not
    /// positive definite every entry is NaN (never a panic).
    fn forward_dynamics(&self, q: &SVector<T, N>, qd: &SVector<T, N>, tau: &SVector<T, N>) -> SVector<T, N> {
        self.try_forward_dynamics(q, qd, tau)
            .unwrap_or_else(|_| SVector::repeat(nalgebra::convert(f64::NAN)))
    }
}
