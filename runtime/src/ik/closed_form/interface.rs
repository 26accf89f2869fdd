//! The traits the `#[robot]` macro implements for a table in a closed-form family:
//! [`ClosedFormIk`] (every solution, and the nearest) and [`ClosedFormIkFree`] (a 7-joint
//! arm with one joint held).

use nalgebra::{Matrix4, RealField, SVector};

use super::configuration::{Configuration, Labelling};
use super::nearest;
use super::solutions::IkSolutions;
use crate::kinematics::Kinematics;

/// Closed-form IK of a robot in a supported family (DESIGN.md): every solution, and
/// the one nearest to a reference. The `#[robot]` macro implements it for every table
/// in a family ([`IkFamily`]); `ik = "closed_form"` in the attribute makes a table
/// outside them a compile error that says why. [`DhChain`] does not implement it, since
/// its [`DhChain::ik_all`] returns `Result` (a table may be in no family), and has
/// inherent `ik_all` and `ik_nearest` instead.
///
/// A generated `ik_all` returns an empty list for a target that is no rigid transform
/// ([`is_rigid`]). Arms with fewer than 6 joints solve the part of the pose they
/// control (the table of the [module docs](super)).
///
/// [`IkFamily`]: super::IkFamily
/// [`is_rigid`]: super::is_rigid
/// [`DhChain`]: crate::DhChain
/// [`DhChain::ik_all`]: crate::DhChain::ik_all
#[diagnostic::on_unimplemented(
    message = "`{Self}` has no closed-form inverse kinematics: its table is in no closed-form family",
    label = "no `denavit::closed_form::ClosedFormIk<{T}, {N}>` for this robot",
    note = "the families: planar 2R/3R, SCARA, 5R pan–pitch–roll (SO-100), 6 joints with a spherical wrist, 6R with axes 2 ∥ 3 ∥ 4 (UR); `denavit ik FILE` or `DhChain::ik_family` says which condition fails",
    note = "`Kinematics::ik` (numeric) solves any table"
)]
pub trait ClosedFormIk<T: RealField + Copy, const N: usize>: Kinematics<T, N> {
    /// Every solution of `target`, within the joint limits; empty when unreachable.
    /// Each solution is listed once, as one representative: each revolute angle in
    /// (−π, π] where that is within its limits, else the angle + 2π k within them
    /// nearest 0 (q − 2π for 1 rad on an ABB-like −200°..+70° joint). A joint whose
    /// limits span more than 2π reaches the pose with other representatives too:
    /// [`IkSolutions::turns`] lists them all, and [`ClosedFormIk::ik_nearest`] takes the
    /// one nearest a reference.
    fn ik_all(&self, target: &Matrix4<T>) -> IkSolutions<T, N>;

    /// The solution nearest to `q_ref` ([`IkSolutions::nearest_of`]: the free angle of
    /// a singularity with two coaxial joints, as q4 of the wrist at q5 = 0, from `q_ref`;
    /// a free q1, the wrist centre on axis 1, from `q_ref` too), as its representative
    /// nearest `q_ref` within the joint limits: each revolute angle q_i + 2π k nearest
    /// q_ref_i ([`nearest_turns`]), so a UR arm (±2π) at q6 = 5.0 stays at 5.0, not a
    /// turn away at −1.28. Without limits a revolute joint turns freely (a continuous
    /// joint: the angle nearest q_ref_i). The nearest is then the least Euclidean joint
    /// distance ‖q − q_ref‖.
    ///
    /// [`nearest_turns`]: super::nearest_turns
    fn ik_nearest(&self, target: &Matrix4<T>, q_ref: &SVector<T, N>) -> Option<SVector<T, N>> {
        let all = nearest::with_first_from(self, target, q_ref, None, self.ik_all(target), |t| self.ik_all(t));
        all.nearest_of(self, q_ref, None)
    }

    /// What the [`Configuration`] of this robot's family is made of (generated as
    /// literals, from the runtime's [`Labelling::of`]).
    fn labelling(&self) -> Labelling<T>;

    /// The [`Configuration`] of q (shoulder, elbow, wrist), defined geometrically from
    /// K(q) and J(q) ([`Labelling::signs`]): the branch of `ik_all` that solves K(q)
    /// with q.
    fn configuration(&self, q: &SVector<T, N>) -> Configuration {
        let (k, j) = self.fk_jacobian(q);
        Labelling::configuration(&self.labelling().signs(&k, &j))
    }

    /// The solution of `ik_all` on the branch `config` (a `None` in it is any:
    /// `Configuration { elbow: Some(Elbow::Up), ..Default::default() }` takes the first
    /// solution with the elbow up), or `None` when that branch does not reach the target
    /// within the limits ([`Labelling::pick`]), as `ik_all`'s representative
    /// ([`nearest_turns`] turns it to the one nearest a reference). Each of `ik_all`'s
    /// solutions `s` carries its configuration as `self.configuration(s)`; this costs
    /// K and J of each.
    ///
    /// [`nearest_turns`]: super::nearest_turns
    fn ik_configured(&self, target: &Matrix4<T>, config: &Configuration) -> Option<SVector<T, N>> {
        self.labelling().pick(self, &self.ik_all(target), config)
    }
}

/// Closed-form IK of a 7-joint robot with one joint held by the caller: every solution
/// with `q[FREE]` = `q_free` (the redundancy's parameter, e.g. the iiwa's A3). The
/// `#[robot(…, ik_free = "A3")]` macro implements it, checked against the runtime twin
/// [`DhChain::ik_all_free`]; a table whose other six joints have no closed form there is
/// a compile error that says why.
///
/// [`DhChain::ik_all_free`]: crate::DhChain::ik_all_free
#[diagnostic::on_unimplemented(
    message = "`{Self}` has no closed-form inverse kinematics with a held joint",
    label = "no `denavit::closed_form::ClosedFormIkFree<{T}, {N}>` for this robot",
    note = "`#[robot(file = …, ik_free = \"A3\")]` generates it for a 7-joint table; `DhChain::ik_all_free` is the runtime's"
)]
pub trait ClosedFormIkFree<T: RealField + Copy, const N: usize>: Kinematics<T, N> {
    /// The held joint, from 0.
    const FREE: usize;

    /// Every solution of `target` with `q[FREE]` = `q_free`, within the joint limits;
    /// empty when unreachable, when `q_free` is outside its limits or when `target` is
    /// no rigid transform.
    fn ik_all_free(&self, target: &Matrix4<T>, q_free: T) -> IkSolutions<T, N>;

    /// The solution nearest to `q_ref` ([`IkSolutions::nearest_of`], each joint's
    /// representative nearest `q_ref` within the limits as [`ClosedFormIk::ik_nearest`])
    /// with `q[FREE]` = `q_free`: `q_free` as given where it is within its limits (else
    /// its representative within them nearest `q_free`).
    fn ik_nearest_free(&self, target: &Matrix4<T>, q_free: T, q_ref: &SVector<T, N>) -> Option<SVector<T, N>> {
        let (all, held) = (self.ik_all_free(target, q_free), Some(Self::FREE));
        let q_ref = nearest::holding(q_ref, Self::FREE, q_free);
        nearest::with_first_from(self, target, &q_ref, held, all, |t| self.ik_all_free(t, q_free)).nearest_of(self, &q_ref, held)
    }
}
