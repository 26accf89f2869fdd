//! The pose vector of the lecture (§4, §5): y = (x, y, z, φ, θ, ψ) = k(q), the tool point
//! and three Euler angles of the tool frame, its analytic Jacobian ∂k/∂q, and Newton's
//! step q_{k+1} = q_k + (∂k/∂q(q_k))⁻¹ (y − k(q_k)) written on it.
//!
//! # The convention: Z-Y-X (roll φ, pitch θ, yaw ψ)
//!
//! The lecture names no convention; this is the one of the table files' `rpy` (URDF,
//! fixed axes x, y, z) and of nalgebra's `Rotation3::from_euler_angles(φ, θ, ψ)`:
//!
//! ```text
//! R = Rz(ψ) Ry(θ) Rx(φ) = [ cψcθ   cψsθsφ − sψcφ   cψsθcφ + sψsφ ]
//!                         [ sψcθ   sψsθsφ + cψcφ   sψsθcφ − cψsφ ]
//!                         [ −sθ    cθsφ            cθcφ          ]
//! ```
//!
//! [`pose_vector`] takes K = [R p; 0 1] to y = (p, φ, θ, ψ) with φ, ψ ∈ (−π, π] and
//! θ ∈ [−π/2, π/2], where the angles are unique but at θ = ±π/2:
//!
//! ```text
//! θ = atan2(−r₃₁, cθ),  cθ = √(r₃₂² + r₃₃²),    φ = atan2(r₃₂, r₃₃),
//! ψ = atan2(sφ r₁₃ − cφ r₁₂, cφ r₂₂ − sφ r₂₃)
//! ```
//!
//! (the last is sψ and cψ for every θ, from the large entries of R, so that
//! [`pose_matrix`] gives R back to rounding even close to θ = ±π/2). [`pose_matrix`] is
//! the inverse, y ↦ K.
//!
//! # The representation singularity θ = ±π/2
//!
//! There cθ = 0 and R depends on ψ − φ (θ = π/2) or ψ + φ (θ = −π/2) alone. Where
//! cθ ≤ ε (the machine epsilon of `T`: θ is ±π/2 to working precision) [`pose_vector`]
//! takes φ = 0 and puts the whole turn about the vertical into ψ = atan2(−r₁₂, r₂₂): a
//! finite y that [`pose_matrix`] maps back to R, never NaN. The Euler rates are then
//! not determined by ω (det T = cθ, below), so [`analytic_jacobian`] is `None` and
//! [`newton_step`] is [`PoseError::EulerSingularity`] there; near it T⁻¹ grows as 1/cθ
//! and so do Newton's steps. (The numeric IK of [`Kinematics::ik`](crate::Kinematics::ik)
//! measures the orientation error by a rotation vector instead and has no such
//! singularity.)
//!
//! # Euler rates and the angular velocity
//!
//! Differentiating R(t) = Rz(ψ) Ry(θ) Rx(φ) gives the angular velocity in the world
//! frame, ω = ψ̇ z + θ̇ Rz(ψ) y + φ̇ Rz(ψ) Ry(θ) x, i.e. ω = T(θ, ψ) [φ̇ θ̇ ψ̇]ᵀ with
//!
//! ```text
//! T(θ, ψ) = [ cψcθ  −sψ  0 ]        T⁻¹ = 1/cθ [ cψ      sψ      0  ]
//!           [ sψcθ   cψ  0 ],                  [ −sψcθ   cψcθ    0  ],   det T = cθ.
//!           [ −sθ    0   1 ]                   [ cψsθ    sψsθ    cθ ]
//! ```
//!
//! (In the world frame, the frame of J_ω, T depends on θ and ψ; the T(φ, θ) of many
//! texts maps the Z-Y-X rates to the angular velocity in the tool frame, Rᵀω.)
//!
//! # The analytic Jacobian
//!
//! ẏ = ∂k/∂q q̇ with ṗ = J_v q̇ and [φ̇ θ̇ ψ̇]ᵀ = T⁻¹ ω = T⁻¹ J_ω q̇, so
//!
//! ```text
//! ∂k/∂q = blockdiag(I₃, T(θ, ψ)⁻¹) J    (6×N, J = [J_v; J_ω] the geometric Jacobian)
//! ```
//!
//! # Newton's step, as in the lecture
//!
//! [`newton_step`] (and [`Kinematics::newton_step`](crate::Kinematics::newton_step)) is
//! q + (∂k/∂q(q))⁻¹ (y − k(q)) for a 6-joint arm, the angle components of y − k(q)
//! wrapped into (−π, π] ([`pose_vector_difference`]). Iterated from a start near a
//! solution it converges quadratically, here on the PUMA 560:
//!
//! ```
//! use denavit_runtime::{DhChain, DhTable, Kinematics};
//! use denavit_runtime::nalgebra::Vector6;
//!
//! let table = DhTable::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.toml"))?;
//! let puma = DhChain::<f64, 6>::from_table(&table)?;
//! let y = puma.pose_vector(&Vector6::new(0.3, -0.6, 0.4, 0.2, 0.8, -0.5));   // the target
//! let mut q = Vector6::new(0.4, -0.5, 0.3, 0.3, 0.7, -0.4);                 // the start
//! for _ in 0..10 {
//!     q = puma.newton_step(&q, &y)?;      // q ← q + (∂k/∂q)⁻¹ (y − k(q))
//! }
//! assert!(denavit_runtime::pose::pose_vector_difference(&y, &puma.pose_vector(&q)).norm() < 1e-12);
//! assert!((puma.fk(&q) - denavit_runtime::pose::pose_matrix(&y)).amax() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use core::fmt;

use nalgebra::{Matrix3, Matrix4, Matrix6, RealField, Rotation3, SMatrix, SVector, Vector6};

use crate::kinematics::singularity;
use crate::kinematics::task::Task;

/// Why [`newton_step`] took no step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum PoseError {
    /// The Euler angles of K(q) are at their singularity θ = ±π/2 (cos θ ≤ ε), where
    /// T(θ, ψ) is not invertible and ∂k/∂q does not exist.
    EulerSingularity,
    /// ∂k/∂q(q) is singular to working precision (σ_6 ≤ 6 ε σ_1): a singular
    /// configuration of the arm.
    Singular,
    /// The step needs a square ∂k/∂q, 6 joints; the arm has `joints`.
    NotSquare {
        /// The number of joints N.
        joints: usize,
    },
    /// q, the target y or K(q) has a NaN or infinite entry.
    NotFinite,
}

impl fmt::Display for PoseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::EulerSingularity => write!(f, "the euler angles are at their singularity θ = ±π/2"),
            Self::Singular => write!(f, "the analytic jacobian ∂k/∂q is singular"),
            Self::NotSquare { joints } => {
                write!(f, "newton's step on the pose vector needs 6 joints; the arm has {joints}")
            }
            Self::NotFinite => write!(f, "the joint vector, the target or K(q) is not finite"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for PoseError {}

/// Whether cos θ is zero to working precision: the representation singularity.
fn is_euler_singular<T: RealField + Copy>(cos_theta: T) -> bool {
    cos_theta.abs() <= T::default_epsilon()
}

/// An angle wrapped into (−π, π]: x − 2πk for the integer k that puts it there; x itself
/// when it is there already (so no rounding is added).
///
/// ```
/// use denavit_runtime::pose::wrap_angle;
/// use std::f64::consts::PI;
/// assert_eq!(wrap_angle(0.5), 0.5);
/// assert_eq!(wrap_angle(-PI), PI);
/// assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
/// ```
#[inline]
#[must_use]
pub fn wrap_angle<T: RealField + Copy>(x: T) -> T {
    let pi = T::pi();
    if x > -pi && x <= pi {
        return x;
    }
    let two_pi = T::two_pi();
    let wrapped = x - two_pi * ((x + pi) / two_pi).floor();
    if wrapped <= -pi {
        wrapped + two_pi
    } else {
        wrapped
    }
}

/// The Z-Y-X Euler angles (φ, θ, ψ) of a rotation R = Rz(ψ) Ry(θ) Rx(φ), φ, ψ ∈ (−π, π],
/// θ ∈ [−π/2, π/2]; φ = 0 at θ = ±π/2 (see [the module docs](self)).
#[must_use]
fn euler_angles<T: RealField + Copy>(r: &Matrix3<T>) -> (T, T, T) {
    let cos_theta = (r[(2, 1)] * r[(2, 1)] + r[(2, 2)] * r[(2, 2)]).sqrt();
    let theta = (-r[(2, 0)]).atan2(cos_theta);
    let phi = if is_euler_singular(cos_theta) { T::zero() } else { wrap_angle(r[(2, 1)].atan2(r[(2, 2)])) };
    let (sp, cp) = phi.sin_cos();
    let psi = wrap_angle((sp * r[(0, 2)] - cp * r[(0, 1)]).atan2(cp * r[(1, 1)] - sp * r[(1, 2)]));
    (phi, theta, psi)
}

/// The lecture's pose vector y = (x, y, z, φ, θ, ψ) of a homogeneous transform
/// K = [R p; 0 1]: p and the Z-Y-X Euler angles of R = Rz(ψ) Ry(θ) Rx(φ), with
/// φ, ψ ∈ (−π, π], θ ∈ [−π/2, π/2], and φ = 0 where cos θ ≤ ε (see [the module
/// docs](self)). R is taken as it is, without a check; finite K gives finite y.
///
/// ```
/// use denavit_runtime::pose::{pose_matrix, pose_vector};
/// use denavit_runtime::nalgebra::Vector6;
///
/// let y = Vector6::new(0.1, -0.2, 0.3, 0.4, -0.5, 2.5);
/// assert!((pose_vector(&pose_matrix(&y)) - y).amax() < 1e-15);
/// // At θ = π/2 only ψ − φ is determined: φ = 0, ψ = 2.5 − 0.4.
/// let up = pose_vector(&pose_matrix(&Vector6::new(0.0, 0.0, 0.0, 0.4, core::f64::consts::FRAC_PI_2, 2.5)));
/// assert_eq!(up[3], 0.0);
/// assert!((up[5] - 2.1).abs() < 1e-15);
/// ```
#[inline]
#[must_use]
pub fn pose_vector<T: RealField + Copy>(k: &Matrix4<T>) -> Vector6<T> {
    let (phi, theta, psi) = euler_angles(&k.fixed_view::<3, 3>(0, 0).into_owned());
    Vector6::new(k[(0, 3)], k[(1, 3)], k[(2, 3)], phi, theta, psi)
}

/// The inverse of [`pose_vector`]: the homogeneous transform K = [R p; 0 1] with
/// p = (x, y, z) and R = Rz(ψ) Ry(θ) Rx(φ), for any angles.
#[inline]
#[must_use]
pub fn pose_matrix<T: RealField + Copy>(y: &Vector6<T>) -> Matrix4<T> {
    let mut k = Rotation3::from_euler_angles(y[3], y[4], y[5]).to_homogeneous();
    k.fixed_view_mut::<3, 1>(0, 3).copy_from(&y.fixed_rows::<3>(0));
    k
}

/// y_a − y_b with the differences of the angles φ, θ, ψ wrapped into (−π, π], so that
/// poses across the ±π seam of φ or ψ are close.
#[inline]
#[must_use]
pub fn pose_vector_difference<T: RealField + Copy>(y_a: &Vector6<T>, y_b: &Vector6<T>) -> Vector6<T> {
    let mut e = y_a - y_b;
    for k in 3..6 {
        e[k] = wrap_angle(e[k]);
    }
    e
}

/// T(θ, ψ), the matrix that maps the Z-Y-X Euler rates to the angular velocity in the
/// world frame, ω = T [φ̇ θ̇ ψ̇]ᵀ: `[cψcθ, −sψ, 0; sψcθ, cψ, 0; −sθ, 0, 1]` (det T = cθ).
///
/// ```
/// use denavit_runtime::pose::euler_rate_matrix;
/// // At θ = ψ = 0 the rates are the rates about x, y, z.
/// assert_eq!(euler_rate_matrix(0.0, 0.0), denavit_runtime::nalgebra::Matrix3::identity());
/// ```
#[inline]
#[must_use]
pub fn euler_rate_matrix<T: RealField + Copy>(theta: T, psi: T) -> Matrix3<T> {
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    let (o, l) = (T::zero(), T::one());
    #[rustfmt::skip]
    let t = Matrix3::new(
        cp * ct, -sp, o,
        sp * ct,  cp, o,
        -st,      o,  l,
    );
    t
}

/// T(θ, ψ)⁻¹ = 1/cθ `[cψ, sψ, 0; −sψcθ, cψcθ, 0; cψsθ, sψsθ, cθ]`, the Euler rates
/// [φ̇ θ̇ ψ̇]ᵀ = T⁻¹ ω of an angular velocity ω (world frame); `None` at the
/// representation singularity, cos θ ≤ ε.
#[inline]
#[must_use]
pub fn inverse_euler_rate_matrix<T: RealField + Copy>(theta: T, psi: T) -> Option<Matrix3<T>> {
    let (st, ct) = theta.sin_cos();
    if is_euler_singular(ct) {
        return None;
    }
    let (sp, cp) = psi.sin_cos();
    let (o, l) = (T::zero(), T::one());
    #[rustfmt::skip]
    let t = Matrix3::new(
        cp / ct,      sp / ct,      o,
        -sp,          cp,           o,
        cp * st / ct, sp * st / ct, l,
    );
    Some(t)
}

/// The analytic Jacobian ∂k/∂q = blockdiag(I₃, T(θ, ψ)⁻¹) J (6×N) of the pose vector
/// y = k(q), from y and the geometric Jacobian J = [J_v; J_ω] at the same q: the rows
/// of J_v as they are, and T⁻¹ J_ω; `None` at the representation singularity
/// cos θ ≤ ε.
///
/// ```
/// use denavit_runtime::{Convention, DhChain, DhTable, Joint, Kinematics};
/// use denavit_runtime::nalgebra::{Matrix3x2, Vector2};
///
/// // A planar 2R arm: φ = θ = 0 and ψ = q1 + q2, so the angle rows are [0 0; 0 0; 1 1].
/// let table = DhTable::new("2R", Convention::Standard)
///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 0.8, 0.0)])?;
/// let arm = DhChain::<f64, 2>::from_table(&table)?;
/// let q = Vector2::new(0.4, 1.1);
/// let j_a = arm.analytic_jacobian(&q).expect("θ = 0");
/// assert_eq!(j_a.fixed_rows::<3>(0), arm.jacobian(&q).fixed_rows::<3>(0));
/// assert!((j_a.fixed_rows::<3>(3) - Matrix3x2::new(0.0, 0.0, 0.0, 0.0, 1.0, 1.0)).amax() < 1e-15);
/// # Ok::<(), denavit_runtime::TableError>(())
/// ```
#[inline]
#[must_use]
pub fn analytic_jacobian<T: RealField + Copy, const N: usize>(
    y: &Vector6<T>,
    j: &SMatrix<T, 6, N>,
) -> Option<SMatrix<T, 6, N>> {
    let t_inv = inverse_euler_rate_matrix(y[4], y[5])?;
    let mut j_a = *j;
    j_a.fixed_rows_mut::<3>(3).copy_from(&(t_inv * j.fixed_rows::<3>(3)));
    Some(j_a)
}

/// The lecture's Newton step on the pose vector,
/// q + (∂k/∂q(q))⁻¹ (y_target − k(q)), from K(q) = `k` and J(q) = `j` at `q`, the
/// angle differences wrapped into (−π, π] ([`pose_vector_difference`]). The target's θ
/// should lie in [−π/2, π/2], as every [`pose_vector`] does.
///
/// # Errors
/// [`PoseError::NotSquare`] for N ≠ 6, [`PoseError::NotFinite`] for a NaN or infinite
/// entry of q, y_target or K, [`PoseError::EulerSingularity`] where θ(q) = ±π/2,
/// [`PoseError::Singular`] where ∂k/∂q is singular.
pub fn newton_step<T: RealField + Copy, const N: usize>(
    q: &SVector<T, N>,
    y_target: &Vector6<T>,
    k: &Matrix4<T>,
    j: &SMatrix<T, 6, N>,
) -> Result<SVector<T, N>, PoseError> {
    if N != 6 {
        return Err(PoseError::NotSquare { joints: N });
    }
    let finite = |x: &T| x.is_finite();
    if !(q.iter().all(finite) && y_target.iter().all(finite) && k.iter().all(finite) && j.iter().all(finite)) {
        return Err(PoseError::NotFinite);
    }
    let y = pose_vector(k);
    let j_a = analytic_jacobian(&y, j).ok_or(PoseError::EulerSingularity)?;
    let sigma = singularity::singular_values(&j_a, Task::full());
    let six: T = nalgebra::convert(6.0);
    let sigma_1 = sigma.max();
    if sigma_1 <= T::zero() || sigma.iter().any(|s| *s <= six * T::default_epsilon() * sigma_1) {
        return Err(PoseError::Singular);
    }
    let e = pose_vector_difference(y_target, &y);
    // N = 6: the analytic Jacobian as the 6×6 matrix it is, and δq back as an N-vector.
    let j_square = Matrix6::from_fn(|r, c| j_a.get((r, c)).copied().unwrap_or_else(T::zero));
    let dq = j_square.lu().solve(&e).filter(|dq| dq.iter().all(finite)).ok_or(PoseError::Singular)?;
    Ok(q + SVector::<T, N>::from_fn(|r, _| dq.get(r).copied().unwrap_or_else(T::zero)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn wrap_angle_lands_in_the_half_open_interval() {
        for x in [-7.0 * PI, -3.0 * PI, -PI, -1.0, 0.0, PI, 3.0 * PI, 5.5] {
            let w = wrap_angle(x);
            assert!(w > -PI && w <= PI, "{x} → {w}");
            let turns = (x - w) / (2.0 * PI);
            assert!((turns - turns.round()).abs() < 1e-12, "{x} → {w}");
        }
        assert_eq!(wrap_angle(-3.0 * PI), PI);
    }

    #[test]
    fn pose_matrix_is_rz_ry_rx() {
        let (phi, theta, psi) = (0.3, -0.7, 2.9);
        let rot = |axis, a| Rotation3::from_axis_angle(&axis, a).into_inner();
        let r = rot(nalgebra::Vector3::z_axis(), psi)
            * rot(nalgebra::Vector3::y_axis(), theta)
            * rot(nalgebra::Vector3::x_axis(), phi);
        let k = pose_matrix(&Vector6::new(1.0, 2.0, 3.0, phi, theta, psi));
        assert!((k.fixed_view::<3, 3>(0, 0) - r).amax() < 1e-15);
        assert_eq!(k.fixed_view::<4, 1>(0, 3), nalgebra::Vector4::new(1.0, 2.0, 3.0, 1.0));
        assert_eq!(k.fixed_view::<1, 3>(3, 0), nalgebra::RowVector3::zeros());
    }

    #[test]
    fn t_times_its_inverse_is_the_identity() {
        let (theta, psi) = (1.2_f64, -2.3);
        let t = euler_rate_matrix(theta, psi);
        let t_inv = inverse_euler_rate_matrix(theta, psi).unwrap();
        assert!((t * t_inv - Matrix3::identity()).amax() < 1e-14);
        assert!((t.determinant() - theta.cos()).abs() < 1e-15);
        assert_eq!(inverse_euler_rate_matrix(PI / 2.0, psi), None);
    }
}
