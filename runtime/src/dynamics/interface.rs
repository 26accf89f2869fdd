//! The [`Dynamics`] trait, D(q) q̈ + C(q, q̇) q̇ + G(q) = τ, and [`DynamicsDerivatives`],
//! its derivatives.

use nalgebra::{RealField, SMatrix, SVector};

/// ∂τ/∂q and ∂τ/∂q̇, or ∂q̈/∂q and ∂q̈/∂q̇: two N×N matrices.
pub type Partials<T, const N: usize> = (SMatrix<T, N, N>, SMatrix<T, N, N>);

/// ∂q̈/∂q, ∂q̈/∂q̇ and ∂q̈/∂τ = D⁻¹: three N×N matrices.
pub type ForwardPartials<T, const N: usize> = (SMatrix<T, N, N>, SMatrix<T, N, N>, SMatrix<T, N, N>);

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

/// The derivatives of the dynamics, for linearisation (MPC, iLQR, DDP), sensitivity
/// analysis and gradient-based trajectory optimisation:
///
/// - ∂τ/∂q and ∂τ/∂q̇ of inverse dynamics τ(q, q̇, q̈) (∂τ/∂q̈ is D(q));
/// - D(q)⁻¹;
/// - ∂q̈/∂q, ∂q̈/∂q̇ and ∂q̈/∂τ = D⁻¹ of forward dynamics q̈ = FD(q, q̇, τ), which follow
///   from τ(q, q̇, FD(q, q̇, τ)) = τ: ∂q̈/∂x = −D⁻¹ ∂τ/∂x for x = q, q̇, with ∂τ/∂x taken
///   at q̈ = FD(q, q̇, τ).
///
/// A trait of its own beside [`Dynamics`] rather than more methods on it: they have no
/// default body that [`Dynamics`]' methods could give them (no exact derivative follows
/// from D, C, G and τ as functions), and required methods on [`Dynamics`] would break
/// every implementation outside this crate. `#[robot]` implements both wherever the table
/// has inertial parameters for every link, with straight-line bodies from the symbolic
/// differentiation of its Newton–Euler recursion (∂τ/∂q̇ as 2 C(q, q̇) by the Christoffel
/// symbols where that costs less); [`DhChain`](crate::DhChain) by the tangent
/// Newton–Euler pass of [`derivatives`](super::derivatives), an independent algorithm the
/// generated code is checked against.
///
/// D is singular on the terms of [`Dynamics::try_forward_dynamics`] (the same pivot
/// test), and the `try_` methods return [`DynamicsError::SingularMassMatrix`] where it is;
/// the others return NaN there, never panic.
///
/// ```
/// use denavit_runtime::{DhChain, DhTable, Dynamics, DynamicsDerivatives};
/// use denavit_runtime::nalgebra::{SMatrix, SVector};
///
/// let table = DhTable::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.toml")).unwrap();
/// let puma = DhChain::<f64, 6>::from_table(&table).unwrap();
/// let (q, qd, qdd) = (SVector::<f64, 6>::repeat(0.3), SVector::repeat(-0.2), SVector::repeat(0.5));
/// let (dtau_dq, _dtau_dqd) = puma.inverse_dynamics_derivatives(&q, &qd, &qdd);
/// // Column 2 against a central difference along q_2.
/// let (h, e) = (1e-6, SVector::<f64, 6>::ith(1, 1e-6));
/// let fd = (puma.inverse_dynamics(&(q + e), &qd, &qdd) - puma.inverse_dynamics(&(q - e), &qd, &qdd)) / (2.0 * h);
/// assert!((fd - dtau_dq.column(1)).amax() < 1e-6);
/// // D⁻¹ D = 1.
/// let minv = puma.mass_matrix_inverse(&q);
/// assert!((minv * puma.mass_matrix(&q) - SMatrix::<f64, 6, 6>::identity()).amax() < 1e-10);
/// ```
pub trait DynamicsDerivatives<T: RealField + Copy, const N: usize>: Dynamics<T, N> {
    /// (∂τ/∂q, ∂τ/∂q̇) of inverse dynamics τ = D(q) q̈ + C(q, q̇) q̇ + G(q) at (q, q̇, q̈),
    /// N×N each: entry (i, j) is ∂τ_i/∂q_j, ∂τ_i/∂q̇_j. (∂τ/∂q̈ = D(q), [`Dynamics::mass_matrix`].)
    fn inverse_dynamics_derivatives(&self, q: &SVector<T, N>, qd: &SVector<T, N>, qdd: &SVector<T, N>) -> Partials<T, N>;

    /// D(q)⁻¹, symmetric positive definite, N×N; D is factorised and tested as in
    /// [`Dynamics::try_forward_dynamics`].
    ///
    /// # Errors
    /// [`DynamicsError::SingularMassMatrix`] when D(q) is not positive definite.
    fn try_mass_matrix_inverse(&self, q: &SVector<T, N>) -> Result<SMatrix<T, N, N>, DynamicsError>;

    /// D(q)⁻¹ as [`DynamicsDerivatives::try_mass_matrix_inverse`]; every entry NaN where
    /// D(q) is not positive definite (never a panic).
    fn mass_matrix_inverse(&self, q: &SVector<T, N>) -> SMatrix<T, N, N> {
        self.try_mass_matrix_inverse(q).unwrap_or_else(|_| SMatrix::repeat(nalgebra::convert(f64::NAN)))
    }

    /// (∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ) of forward dynamics q̈ = D(q)⁻¹ (τ − C(q, q̇) q̇ − G(q)) at
    /// (q, q̇, τ), N×N each: ∂q̈/∂q = −D⁻¹ ∂τ/∂q, ∂q̈/∂q̇ = −D⁻¹ ∂τ/∂q̇ with ∂τ/∂q, ∂τ/∂q̇ of
    /// [`DynamicsDerivatives::inverse_dynamics_derivatives`] at q̈ = FD(q, q̇, τ), and
    /// ∂q̈/∂τ = D⁻¹.
    ///
    /// # Errors
    /// [`DynamicsError::SingularMassMatrix`] when D(q) is not positive definite.
    fn try_forward_dynamics_derivatives(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<ForwardPartials<T, N>, DynamicsError>;

    /// [`DynamicsDerivatives::try_forward_dynamics_derivatives`]; every entry of the three
    /// NaN where D(q) is not positive definite (never a panic).
    fn forward_dynamics_derivatives(&self, q: &SVector<T, N>, qd: &SVector<T, N>, tau: &SVector<T, N>) -> ForwardPartials<T, N> {
        self.try_forward_dynamics_derivatives(q, qd, tau).unwrap_or_else(|_| {
            let nan = SMatrix::repeat(nalgebra::convert(f64::NAN));
            (nan, nan, nan)
        })
    }
}
