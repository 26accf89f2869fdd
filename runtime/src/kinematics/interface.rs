//! The [`Kinematics`] trait: K(q), the frames, the geometric Jacobian, and what follows
//! from them for any implementor (the pose vector, statics, singularity measures,
//! numeric IK).

use nalgebra::{
    Isometry3, Matrix4, Point3, RealField, Rotation3, SMatrix, SVector, Translation3, UnitQuaternion, Vector3, Vector6,
};

use crate::kinematics::jacobian_dot;
use crate::kinematics::numeric_ik::{self, IkError, IkOptions, IkSolution};
use crate::kinematics::pose::{self, PoseError};
use crate::kinematics::singularity;
use crate::kinematics::task::Task;

/// Forward kinematics of an N-joint serial chain, for any real scalar `T` (f32, f64).
///
/// Implemented by the generic runtime [`DhChain`](crate::DhChain) and by the code the
/// `#[robot]` macro generates. The world frame is the frame of `base`; without a base
/// it is frame 0.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is no robot with {N} joints in `{T}`: it does not implement `denavit::Kinematics<{T}, {N}>`",
    label = "not `denavit::Kinematics<{T}, {N}>`",
    note = "a `#[robot]` struct implements `denavit::Kinematics<T, N>` for its joint count N (`Robot::DOF`) and every `T: RealField + Copy` (f32, f64)",
    note = "a `DhChain<T, N>` built with `DhChain::from_table` implements it too"
)]
pub trait Kinematics<T: RealField + Copy, const N: usize> {
    /// K(q) = base · A_1(q_1) ⋯ A_N(q_N) · tool, the pose of the tool frame (4×4).
    fn fk(&self, q: &SVector<T, N>) -> Matrix4<T>;

    /// The link frames base · A_1 ⋯ A_i for i = 1..N (without the tool).
    fn frames(&self, q: &SVector<T, N>) -> [Matrix4<T>; N];

    /// The geometric Jacobian J(q) = [J_v; J_ω] (6×N) in the world frame: J_v q̇ is the
    /// linear velocity of the tool point, J_ω q̇ the angular velocity of the tool frame.
    /// Column i is [z_i × (p − o_i); z_i] for a revolute joint and [z_i; 0] for a
    /// prismatic one, z_i and o_i the axis and origin of joint i.
    fn jacobian(&self, q: &SVector<T, N>) -> SMatrix<T, 6, N>;

    /// K(q) and J(q) at once, `(fk(q), jacobian(q))`. The runtime computes both from
    /// one set of frames, the generated code in one body, each `sin_cos` once.
    #[inline]
    #[must_use]
    fn fk_jacobian(&self, q: &SVector<T, N>) -> (Matrix4<T>, SMatrix<T, 6, N>) {
        (self.fk(q), self.jacobian(q))
    }

    /// J̇ q̇, the derivative of J along q̇ times q̇: the tool's bias acceleration in
    /// [ẍ_p; ω̇] = J q̈ + J̇ q̇ (operational-space control, acceleration-level IK),
    ///
    ///   J̇ q̇ = [Σ_i (ω_{i−1} + ω_i) × J_v,i q̇_i; Σ_i ω_{i−1} × ω_i],
    ///
    /// ω_i = Σ_{k≤i} J_ω,k q̇_k the angular velocity of link i, from J(q) alone (see
    /// [`jacobian_dot::jacobian_dot_qd`]; it holds for any serial chain whose
    /// joint axis i is fixed in link i − 1, as in either DH convention).
    #[inline]
    #[must_use]
    fn jacobian_dot_qd(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> Vector6<T> {
        jacobian_dot::jacobian_dot_qd(&self.jacobian(q), qd)
    }

    /// K(q) of each configuration: `out[k] = fk(q[k])` for k below the shorter of the two
    /// lengths (entries of `out` beyond it are left as they are). The generated code
    /// computes [`F64_LANES`](crate::simd::lanes::F64_LANES) f64 ([`F32_LANES`](crate::simd::lanes::F32_LANES)
    /// f32) configurations at once in SIMD lanes, one vector register ([`crate::simd::batch`]),
    /// each exactly as `fk`; no heap.
    #[inline]
    fn fk_many(&self, q: &[SVector<T, N>], out: &mut [Matrix4<T>]) {
        for (q, out) in q.iter().zip(out) {
            *out = self.fk(q);
        }
    }

    /// J(q) of each configuration: `out[k] = jacobian(q[k])` for k below the shorter of
    /// the two lengths, one at a time (in the generated code too: lanes of
    /// configurations cost J's light body more than they gain).
    #[inline]
    fn jacobian_many(&self, q: &[SVector<T, N>], out: &mut [SMatrix<T, 6, N>]) {
        for (q, out) in q.iter().zip(out) {
            *out = self.jacobian(q);
        }
    }

    /// The joint limits `[lower, upper]` of each q_i, where the table gives them.
    ///
    /// Generic in `T`, so a call on a concrete robot names it:
    /// `Kinematics::<f64, 4>::joint_limits(&Scara)`; a `#[robot]` struct also has the
    /// constant `Scara::JOINT_LIMITS` in f64.
    fn joint_limits(&self) -> [Option<[T; 2]>; N] {
        [None; N]
    }

    /// A ball (c, R) that holds the tool point for every q within the joint limits,
    /// ‖p(q) − c‖ ≤ R, or `None` where the implementor does not know one (the default)
    /// or there is none (a prismatic joint without limits). For a DH chain c is the
    /// origin of frame 0 and R = Σ_i √(a_i² + d_i²) + ‖tool xyz‖, with d_i at its
    /// farthest from 0 over the limits of a prismatic joint. [`Kinematics::ik`] reports
    /// a target farther than R from c as [`IkError::Unreachable`] without a step.
    fn reach(&self) -> Option<(Vector3<T>, T)> {
        None
    }

    /// K(q) as a rigid transform: the tool pose as nalgebra's [`Isometry3`], translation
    /// p(q) and rotation R(q) as a unit quaternion (normalised from K's rotation block).
    ///
    /// ```
    /// use denavit_runtime::{Convention, DhChain, DhTable, Joint, Kinematics};
    /// use denavit_runtime::nalgebra::{Point3, Vector2};
    ///
    /// let table = DhTable::new("2R", Convention::Standard)
    ///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 0.8, 0.0)])?;
    /// let arm = DhChain::<f64, 2>::from_table(&table)?;
    /// let q = Vector2::new(0.4, 1.1);
    /// let pose = arm.fk_isometry(&q);
    /// assert!((pose.to_homogeneous() - arm.fk(&q)).amax() < 1e-15);
    /// // p = (a1 c1 + a2 c12, a1 s1 + a2 s12, 0), the rotation q1 + q2 about z
    /// let p = Point3::new(0.4f64.cos() + 0.8 * 1.5f64.cos(), 0.4f64.sin() + 0.8 * 1.5f64.sin(), 0.0);
    /// assert!((pose * Point3::origin() - p).norm() < 1e-15);
    /// assert!((pose.rotation.angle() - 1.5).abs() < 1e-15);
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
    #[inline]
    #[must_use]
    fn fk_isometry(&self, q: &SVector<T, N>) -> Isometry3<T> {
        let k = self.fk(q);
        let rotation = UnitQuaternion::from_rotation_matrix(&rotation_block(&k));
        Isometry3::from_parts(Translation3::from(position_column(&k)), rotation)
    }

    /// The tool point p(q), the translation column of K(q) (m, world frame).
    #[inline]
    #[must_use]
    fn tool_position(&self, q: &SVector<T, N>) -> Point3<T> {
        Point3::from(position_column(&self.fk(q)))
    }

    /// The tool frame's rotation R(q), the upper-left 3×3 block of K(q) as it is.
    #[inline]
    #[must_use]
    fn tool_rotation(&self, q: &SVector<T, N>) -> Rotation3<T> {
        rotation_block(&self.fk(q))
    }

    /// The tool frame's orientation R(q) as a unit quaternion, that of
    /// [`Kinematics::fk_isometry`].
    #[inline]
    #[must_use]
    fn tool_orientation(&self, q: &SVector<T, N>) -> UnitQuaternion<T> {
        UnitQuaternion::from_rotation_matrix(&self.tool_rotation(q))
    }

    /// The lecture's pose vector y = k(q) = (x, y, z, φ, θ, ψ) of K(q): the tool point and
    /// the Z-Y-X Euler angles of R(q) = Rz(ψ) Ry(θ) Rx(φ), φ, ψ ∈ (−π, π],
    /// θ ∈ [−π/2, π/2] (see [the `pose` module](crate::kinematics::pose)).
    #[inline]
    #[must_use]
    fn pose_vector(&self, q: &SVector<T, N>) -> Vector6<T> {
        pose::pose_vector(&self.fk(q))
    }

    /// The analytic Jacobian ∂k/∂q = blockdiag(I₃, T(θ, ψ)⁻¹) J(q) (6×N) of the pose
    /// vector, T the matrix of ω = T [φ̇ θ̇ ψ̇]ᵀ; `None` at the representation
    /// singularity θ(q) = ±π/2 (see [`pose::analytic_jacobian`]).
    #[inline]
    #[must_use]
    fn analytic_jacobian(&self, q: &SVector<T, N>) -> Option<SMatrix<T, 6, N>> {
        pose::analytic_jacobian(&self.pose_vector(q), &self.jacobian(q))
    }

    /// The lecture's Newton step q + (∂k/∂q(q))⁻¹ (y_target − k(q)) on the pose vector,
    /// angle differences wrapped into (−π, π] (see [`pose::newton_step`]).
    ///
    /// # Errors
    /// [`PoseError`]: not 6 joints, a non-finite input, θ(q) = ±π/2, or a singular ∂k/∂q.
    fn newton_step(&self, q: &SVector<T, N>, y_target: &Vector6<T>) -> Result<SVector<T, N>, PoseError> {
        pose::newton_step(q, y_target, &self.fk(q), &self.jacobian(q))
    }

    /// Statics by virtual work: the joint torques τ = Jᵀ(q) γ that balance a wrench
    /// γ = [f; m] (force, moment, world frame) applied at the tool point.
    #[inline]
    #[must_use]
    fn static_torques(&self, q: &SVector<T, N>, wrench: &SVector<T, 6>) -> SVector<T, N> {
        self.jacobian(q).tr_mul(wrench)
    }

    /// Numeric inverse kinematics from `q0`: a q within the joint limits with
    /// ‖S e(q)‖ ≤ `options.tolerance`, e = [p_target − p(q); ω(R_target R(q)ᵀ)] and S the
    /// task selection. Newton δq = J⁻¹ e for a square task, damped least squares
    /// δq = Jᵀ(J Jᵀ + λ² I)⁻¹ e otherwise (see [`numeric_ik`](crate::kinematics::numeric_ik)). A
    /// target farther from the base than [`Kinematics::reach`] is [`IkError::Unreachable`]
    /// before any step.
    ///
    /// ```
    /// use denavit_runtime::{DhChain, DhTable, Convention, Joint, Kinematics, IkOptions, Task};
    /// use denavit_runtime::nalgebra::Vector2;
    ///
    /// let table = DhTable::new("2R", Convention::Standard)
    ///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 0.8, 0.0)])?;
    /// let arm = DhChain::<f64, 2>::from_table(&table)?;
    /// let target = arm.fk(&Vector2::new(0.4, 1.1));
    /// let options = IkOptions::for_task(Task::X | Task::Y);
    /// let solution = arm.ik(&target, &Vector2::new(0.3, 1.0), &options).expect("reachable");
    /// assert!(solution.error < 1e-10);
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
    ///
    /// # Errors
    /// [`IkError`]: an invalid target or start, or no solution within the tolerance, the
    /// limits and `options.max_iterations`.
    fn ik(
        &self,
        target: &Matrix4<T>,
        q0: &SVector<T, N>,
        options: &IkOptions<T>,
    ) -> Result<IkSolution<T, N>, IkError<T, N>> {
        numeric_ik::solve_within(self.reach(), |q| self.fk(q), |q| self.jacobian(q), self.joint_limits(), target, q0, options)
    }

    /// The singular values σ_1 ≥ … ≥ σ_N of the task Jacobian S J(q); those past
    /// min(m, N) are zero (see [`singularity::singular_values`]).
    #[must_use]
    fn singular_values(&self, q: &SVector<T, N>, task: Task) -> SVector<T, N> {
        singularity::singular_values(&self.jacobian(q), task)
    }

    /// The manipulability w(q) = σ_1 ⋯ σ_r of J(q), r = min(6, N): √det(J Jᵀ) for
    /// N ≥ 6 (|det J| for N = 6), √det(Jᵀ J) for N < 6; zero at a singularity.
    #[must_use]
    fn manipulability(&self, q: &SVector<T, N>) -> T {
        self.task_manipulability(q, Task::full())
    }

    /// The manipulability of the task Jacobian S J(q): σ_1 ⋯ σ_r, r = min(m, N), e.g.
    /// |det J_xy| = a_1 a_2 |sin q_2| for a planar 2R arm with `Task::X | Task::Y`.
    #[must_use]
    fn task_manipulability(&self, q: &SVector<T, N>, task: Task) -> T {
        singularity::manipulability(&self.jacobian(q), task)
    }

    /// Whether J(q) is singular: its min(6, N)-th singular value is below `tolerance`.
    #[must_use]
    fn is_singular(&self, q: &SVector<T, N>, tolerance: T) -> bool {
        self.is_task_singular(q, Task::full(), tolerance)
    }

    /// Whether the task Jacobian S J(q) is singular: its min(m, N)-th singular value is
    /// below `tolerance`.
    #[must_use]
    fn is_task_singular(&self, q: &SVector<T, N>, task: Task, tolerance: T) -> bool {
        singularity::is_singular(&self.jacobian(q), task, tolerance)
    }
}

/// p, the translation column of a homogeneous transform.
fn position_column<T: RealField + Copy>(k: &Matrix4<T>) -> Vector3<T> {
    k.fixed_view::<3, 1>(0, 3).into_owned()
}

/// R, the rotation block of a homogeneous transform, taken as a rotation without a check.
fn rotation_block<T: RealField + Copy>(k: &Matrix4<T>) -> Rotation3<T> {
    Rotation3::from_matrix_unchecked(k.fixed_view::<3, 3>(0, 0).into_owned())
}
