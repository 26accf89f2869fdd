//! J̇ q̇, the time derivative of the geometric Jacobian along q̇ times q̇, from J alone:
//! the bias acceleration of the tool in ẍ = J q̈ + J̇ q̇ (operational-space control,
//! acceleration-level IK).
//!
//! Column i of J is [z_i × (p − o_i); z_i] (revolute) or [z_i; 0] (prismatic), with the
//! axis z_i and the point o_i fixed in the link before joint i, so that they move with
//! its angular velocity ω_{i−1} = Σ_{k<i} J_ω,k q̇_k: ż_i = ω_{i−1} × z_i, and
//! ṗ − ȯ_i = ω_{i−1} × (p − o_i) + Σ_{k≥i} J_v,k q̇_k. With the Jacobi identity,
//! (ω × z) × r + z × (ω × r) = ω × (z × r), the column's derivative is
//!
//!   d/dt J_v,i = ω_{i−1} × J_v,i + J_ω,i × Σ_{k≥i} J_v,k q̇_k,  d/dt J_ω,i = ω_{i−1} × J_ω,i
//!
//! (a prismatic column too, J_ω,i = 0). Summed with the weights q̇_i, and with
//! v_i = J_v,i q̇_i, ω_i = ω_{i−1} + J_ω,i q̇_i (ω_0 = 0, the base fixed):
//!
//!   J̇ q̇ = [Σ_i (ω_{i−1} + ω_i) × v_i; Σ_i ω_{i−1} × ω_i],
//!
//! O(N) on top of J, for either DH convention, any base and tool.

use nalgebra::{RealField, SMatrix, SVector, Vector3, Vector6};

/// J̇ q̇ = [Σ_i (ω_{i−1} + ω_i) × v_i; Σ_i ω_{i−1} × ω_i] of the geometric Jacobian `j`
/// (world frame, [J_v; J_ω], that of [`Kinematics::jacobian`](crate::Kinematics::jacobian))
/// along `qd`: v_i = J_v,i q̇_i and ω_i = Σ_{k≤i} J_ω,k q̇_k, the angular velocity of
/// link i (see [the module](self)).
///
/// ```
/// use denavit_runtime::jacobian_dot::jacobian_dot_qd;
/// use denavit_runtime::nalgebra::{Vector2, Vector3};
/// use denavit_runtime::{Convention, DhChain, DhTable, Joint, Kinematics};
///
/// let table = DhTable::new("2R", Convention::Standard)
///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 0.8, 0.0)])?;
/// let arm = DhChain::<f64, 2>::from_table(&table)?;
/// let (q, qd) = (Vector2::new(0.4, 1.1), Vector2::new(0.7, -1.3));
/// // A planar 2R arm's J̇ q̇ is its centripetal acceleration
/// // −q̇₁² a₁ e(q₁) − (q̇₁ + q̇₂)² a₂ e(q₁ + q₂), e(φ) = (cos φ, sin φ, 0).
/// let e = |phi: f64| Vector3::new(phi.cos(), phi.sin(), 0.0);
/// let want = -(e(0.4) * 0.7f64.powi(2) + e(1.5) * 0.8 * (0.7f64 - 1.3).powi(2));
/// let got = jacobian_dot_qd(&arm.jacobian(&q), &qd);
/// assert!((got.fixed_rows::<3>(0) - want).amax() < 1e-15);
/// assert_eq!(got.fixed_rows::<3>(3).amax(), 0.0); // parallel axes: ω̇ = 0
/// # Ok::<(), denavit_runtime::TableError>(())
/// ```
#[must_use]
pub fn jacobian_dot_qd<T: RealField + Copy, const N: usize>(j: &SMatrix<T, 6, N>, qd: &SVector<T, N>) -> Vector6<T> {
    let (mut linear, mut angular) = (Vector3::zeros(), Vector3::zeros());
    let mut omega: Vector3<T> = Vector3::zeros();
    for (i, &qdi) in qd.iter().enumerate() {
        let v: Vector3<T> = j.fixed_view::<3, 1>(0, i) * qdi;
        let next = omega + j.fixed_view::<3, 1>(3, i) * qdi;
        linear += (omega + next).cross(&v);
        angular += omega.cross(&next);
        omega = next;
    }
    Vector6::new(linear.x, linear.y, linear.z, angular.x, angular.y, angular.z)
}
