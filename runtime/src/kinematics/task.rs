//! The task of a pose: which of the six components [x, y, z, rx, ry, rz] of the pose
//! error are controlled, and the pose error e itself.
//!
//! A robot with fewer than six joints controls a subset: a SCARA x, y, z and the yaw rz,
//! a planar 2R arm x and y. Restricting to a task is multiplying by the selection
//! matrix S = diag(s_1, …, s_6), s_k ∈ {0, 1}: the task Jacobian is S J, the task error
//! S e, and the task dimension m = Σ s_k.

use core::ops::BitOr;

use nalgebra::{Matrix3, Matrix4, RealField, Rotation3, SMatrix, UnitQuaternion, Vector3, Vector6};

/// A selection of the components [x, y, z, rx, ry, rz] of the pose error, combined with
/// `|`: `Task::X | Task::Y | Task::Z | Task::RZ` for a SCARA.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Task(u8);

impl Task {
    /// Position along the world x axis.
    pub const X: Self = Self(1);
    /// Position along the world y axis.
    pub const Y: Self = Self(1 << 1);
    /// Position along the world z axis.
    pub const Z: Self = Self(1 << 2);
    /// Rotation about the world x axis.
    pub const RX: Self = Self(1 << 3);
    /// Rotation about the world y axis.
    pub const RY: Self = Self(1 << 4);
    /// Rotation about the world z axis (yaw).
    pub const RZ: Self = Self(1 << 5);

    /// All six components: the full pose.
    #[must_use]
    pub const fn full() -> Self {
        Self(0b11_1111)
    }

    /// The position x, y, z only.
    #[must_use]
    pub const fn position() -> Self {
        Self(0b00_0111)
    }

    /// The orientation rx, ry, rz only.
    #[must_use]
    pub const fn orientation() -> Self {
        Self(0b11_1000)
    }

    /// The components marked `true`, in the order [x, y, z, rx, ry, rz].
    #[must_use]
    pub const fn new(selected: [bool; 6]) -> Self {
        let mut bits = 0;
        let mut k = 0;
        while k < 6 {
            if selected[k] {
                bits |= 1 << k;
            }
            k += 1;
        }
        Self(bits)
    }

    /// Whether component `k` (0 = x, …, 5 = rz) is selected; `false` for k ≥ 6.
    #[must_use]
    pub const fn selects(self, k: usize) -> bool {
        k < 6 && self.0 & (1 << k) != 0
    }

    /// Whether any of rx, ry, rz is selected.
    #[must_use]
    pub const fn has_orientation(self) -> bool {
        self.0 & Self::orientation().0 != 0
    }

    /// The task dimension m: the number of selected components.
    #[must_use]
    pub const fn dim(self) -> usize {
        self.0.count_ones() as usize
    }

    /// S v: `v` with the unselected components set to zero.
    #[inline]
    #[must_use]
    pub fn select<T: RealField + Copy>(self, v: &Vector6<T>) -> Vector6<T> {
        Vector6::from_fn(|k, _| if self.selects(k) { v[k] } else { T::zero() })
    }

    /// S J: the Jacobian with the unselected rows set to zero (6×N).
    #[inline]
    #[must_use]
    pub fn select_rows<T: RealField + Copy, const N: usize>(self, j: &SMatrix<T, 6, N>) -> SMatrix<T, 6, N> {
        SMatrix::from_fn(|k, c| if self.selects(k) { j[(k, c)] } else { T::zero() })
    }
}

impl Default for Task {
    /// The full pose.
    fn default() -> Self {
        Self::full()
    }
}

impl BitOr for Task {
    type Output = Self;

    fn bitor(self, rhs: Self) -> Self {
        Self(self.0 | rhs.0)
    }
}

/// The pose error e = [p_target − p; ω] (world frame) of `pose` with respect to
/// `target`, ω the rotation vector (axis · angle, angle in [0, π]) of R_target Rᵀ.
///
/// To first order e(q + δq) = e(q) − J δq, since R(q + δq) ≈ (I + [J_ω δq]×) R(q); so the
/// Newton step solves J δq = e. Only the upper 3×4 block of each matrix is read.
///
/// ```
/// use denavit_runtime::nalgebra::{Matrix4, Vector3};
/// use denavit_runtime::task::pose_error;
///
/// let target = Matrix4::new_rotation(Vector3::new(0.0, 0.0, 0.5)).append_translation(&Vector3::new(1.0, 0.0, 0.0));
/// let e = pose_error(&target, &Matrix4::identity());
/// assert!((e - denavit_runtime::nalgebra::Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.5)).norm() < 1e-15);
/// ```
#[inline]
#[must_use]
pub fn pose_error<T: RealField + Copy>(target: &Matrix4<T>, pose: &Matrix4<T>) -> Vector6<T> {
    let dp: Vector3<T> = target.fixed_view::<3, 1>(0, 3) - pose.fixed_view::<3, 1>(0, 3);
    let r: Matrix3<T> = target.fixed_view::<3, 3>(0, 0) * pose.fixed_view::<3, 3>(0, 0).transpose();
    let w = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)).scaled_axis();
    Vector6::new(dp.x, dp.y, dp.z, w.x, w.y, w.z)
}

/// Whether `target` can be aimed at with `task`: all entries finite and, when the task
/// selects an orientation component, its rotation block orthonormal with determinant +1
/// within √ε.
#[must_use]
pub fn is_valid_target<T: RealField + Copy>(target: &Matrix4<T>, task: Task) -> bool {
    if !target.iter().all(|x| x.is_finite()) {
        return false;
    }
    if !task.has_orientation() {
        return true;
    }
    let r: Matrix3<T> = target.fixed_view::<3, 3>(0, 0).into_owned();
    let tol = T::default_epsilon().sqrt();
    (r.tr_mul(&r) - Matrix3::identity()).amax() <= tol && (r.determinant() - T::one()).abs() <= tol
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_and_constants_agree() {
        assert_eq!(Task::new([true, true, true, false, false, true]), Task::X | Task::Y | Task::Z | Task::RZ);
        assert_eq!(Task::position() | Task::orientation(), Task::full());
        assert_eq!((Task::X | Task::RY).dim(), 2);
        assert!(!Task::full().selects(6));
    }

    #[test]
    fn rotation_vector_at_half_turn_is_not_zero() {
        let target = Matrix4::new_rotation(Vector3::new(0.0, core::f64::consts::PI, 0.0));
        let e = pose_error(&target, &Matrix4::identity());
        assert!((e.fixed_rows::<3>(3).norm() - core::f64::consts::PI).abs() < 1e-12);
    }
}
