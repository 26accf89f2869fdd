//! Closed-form inverse kinematics of the generic chain: every solution, by the geometry
//! of the joint axes ([`DhChain::ik_all`]). It is the runtime twin (the reference) of
//! the solver the `#[robot]` macro generates ([`ClosedFormIk`], [`ClosedFormIkFree`]).
//!
//! The families ([`IkFamily`]) and what each solves (arms with fewer than 6 joints solve
//! the part of the pose they control, the task of their numeric IK):
//!
//! | family | task | solutions |
//! |---|---|---|
//! | planar 2R | the tool point in the plane normal to the axes | ≤ 2 |
//! | planar 3R | that point and the angle about the axes | ≤ 2 |
//! | SCARA (3R + 1P, all along one direction) | x, y, z and the angle about the axes | ≤ 2 |
//! | 6 joints with a spherical wrist | the full pose | ≤ 8 |
//! | 6R with axes 2 ∥ 3 ∥ 4 and 5 ∩ 6 (UR5) | the full pose | ≤ 8 |
//!
//! Method: the axes at q = 0 as lines in the world frame ([`DhChain::ik_family`]), the Paden–Kahan
//! subproblems ([`subproblems`]): the geometric method for parallel axes, kinematic
//! decoupling for the spherical wrist, IK-Geo's decomposition for three parallel axes.
//! Every candidate is then checked with K(q): one that misses the target by more than
//! 100 ε (relative to the arm's size) is polished by up to 4 damped Gauss–Newton steps
//! (near double roots and near the wrist singularity, where the square root loses half
//! the digits) and dropped if it still misses; so every returned solution reproduces the
//! target's task to min(1e4 ε, 1e-5) (2.2e-12 in f64, 1e-5 in f32). Revolute angles are wrapped into (−π, π]; with limits, q, then
//! q + 2π, then q − 2π is taken, the first within the limits, else the solution is
//! dropped. Solutions closer than 10 √ε (2π-aware, per joint) are merged.
//!
//! The `#[robot]` macro generates the same solver as straight-line code for a table in
//! a family (`ClosedFormIk`), and is checked against this one.
//!
//! A 7-joint arm is solved with one joint held by the caller
//! ([`DhChain::ik_all_free`], generated as [`ClosedFormIkFree`] with
//! `#[robot(…, ik_free = "A3")]`): the other six joints are a 6-joint arm whose axes
//! depend on the held angle (see `held.rs`), solved as above; the KUKA iiwa with A1, A2
//! or A3 held has a spherical wrist (the generator solves A1 and A3; A2 sits between the
//! shoulder axes). Not here: general 6R arms (no wrist point, no three
//! parallel axes), and so the Franka Panda (its wrist axes 6 and 7 are 88 mm apart).

mod accept;
mod family;
mod held;
mod nearest;
mod parallel;
mod planar;
pub mod subproblems;
mod wrist;

use core::ops::Deref;

use nalgebra::{Matrix3, Matrix4, RealField, SVector, Vector3};

pub use accept::{atan2_or_zero, Acceptance};
pub use family::{ClosedFormIkError, Geometry, IkFamily, Plan, Shoulder};

use crate::model::chain::DhChain;
use crate::kinematics::Kinematics;
use crate::model::table::JointKind;

/// The largest number of solutions an [`IkSolutions`] holds.
pub const MAX_SOLUTIONS: usize = 16;

/// The raw candidates of a solver, before checking.
pub(crate) type Candidates<T, const N: usize> = heapless::Vec<SVector<T, N>, MAX_SOLUTIONS>;

/// The wrap of an angle into (−π, π]: θ − 2π round(θ / 2π), then + 2π at −π.
#[inline]
#[must_use]
pub fn wrap_angle<T: RealField + Copy>(theta: T) -> T {
    if theta > -T::pi() && theta <= T::pi() {
        return theta;
    }
    let two_pi = T::two_pi();
    let w = theta - two_pi * (theta / two_pi).round();
    if w <= -T::pi() {
        w + two_pi
    } else if w > T::pi() {
        w - two_pi
    } else {
        w
    }
}

/// A fixed-capacity list of joint solutions (at most [`MAX_SOLUTIONS`] = 16, no heap)
/// that derefs to `[SVector<T, N>]`. [`IkSolutions::push`] merges a solution within a
/// tolerance of one already there, by the joint distance [`IkSolutions::distance`].
#[derive(Clone, Debug, PartialEq)]
pub struct IkSolutions<T: RealField + Copy, const N: usize> {
    items: [SVector<T, N>; MAX_SOLUTIONS],
    len: usize,
    kinds: [JointKind; N],
}

impl<T: RealField + Copy, const N: usize> Default for IkSolutions<T, N> {
    fn default() -> Self {
        Self::new([JointKind::Revolute; N])
    }
}

impl<T: RealField + Copy, const N: usize> Deref for IkSolutions<T, N> {
    type Target = [SVector<T, N>];
    fn deref(&self) -> &[SVector<T, N>] {
        &self.items[..self.len]
    }
}

impl<'a, T: RealField + Copy, const N: usize> IntoIterator for &'a IkSolutions<T, N> {
    type Item = &'a SVector<T, N>;
    type IntoIter = core::slice::Iter<'a, SVector<T, N>>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl<T: RealField + Copy, const N: usize> IkSolutions<T, N> {
    /// An empty list for joints of these types (revolute differences are 2π-aware).
    #[must_use]
    pub fn new(kinds: [JointKind; N]) -> Self {
        Self { items: [SVector::zeros(); MAX_SOLUTIONS], len: 0, kinds }
    }

    /// The joint types, revolute or prismatic.
    #[must_use]
    pub fn kinds(&self) -> &[JointKind; N] {
        &self.kinds
    }

    /// The joint distance max_i |Δq_i|, Δq_i = wrap(a_i − b_i) into (−π, π] for a
    /// revolute joint, a_i − b_i for a prismatic one.
    #[must_use]
    pub fn distance(&self, a: &SVector<T, N>, b: &SVector<T, N>) -> T {
        let mut d = T::zero();
        for i in 0..N {
            let x = a[i] - b[i];
            let x = if self.kinds[i] == JointKind::Revolute { wrap_angle(x) } else { x };
            d = d.max(x.abs());
        }
        d
    }

    /// Adds `q` unless a solution within `tolerance` ([`IkSolutions::distance`]) is
    /// there already or the list is full; whether it was added.
    pub fn push(&mut self, q: SVector<T, N>, tolerance: T) -> bool {
        // Joint by joint, stopping at the first that differs (most pairs differ in one).
        let close = |s: &SVector<T, N>| {
            (0..N).all(|i| {
                let x = s[i] - q[i];
                let x = if self.kinds[i] == JointKind::Revolute { wrap_angle(x) } else { x };
                x.abs() <= tolerance
            })
        };
        if self.len >= MAX_SOLUTIONS || self.iter().any(close) {
            return false;
        }
        self.items[self.len] = q;
        self.len += 1;
        true
    }

    /// The solution nearest to `q_ref` by the 2π-aware joint distance (Euclidean norm of
    /// the wrapped differences); `None` for an empty list.
    #[must_use]
    pub fn nearest(&self, q_ref: &SVector<T, N>) -> Option<SVector<T, N>> {
        let dist = |s: &SVector<T, N>| {
            let mut sum = T::zero();
            for i in 0..N {
                let x = s[i] - q_ref[i];
                let x = if self.kinds[i] == JointKind::Revolute { wrap_angle(x) } else { x };
                sum += x * x;
            }
            sum
        };
        let mut best: Option<(T, SVector<T, N>)> = None;
        for s in self.iter() {
            let d = dist(s);
            if best.as_ref().map_or(true, |(b, _)| d < *b) {
                best = Some((d, *s));
            }
        }
        best.map(|(_, s)| s)
    }
}

/// Closed-form IK of a robot in a supported family (DESIGN.md): every solution, and
/// the one nearest to a reference. The `#[robot]` macro implements it for every table
/// in a family ([`IkFamily`]); `ik = "closed_form"` in the attribute makes a table
/// outside them a compile error that says why. [`DhChain`] does not implement it, since
/// its [`DhChain::ik_all`] returns `Result` (a table may be in no family), and has
/// inherent `ik_all` and `ik_nearest` instead.
///
/// A generated `ik_all` returns an empty list for a target that is no rigid transform
/// ([`is_rigid`]). Arms with fewer than 6 joints solve the part of the pose they
/// control (the table of the [module docs](self)).
#[diagnostic::on_unimplemented(
    message = "`{Self}` has no closed-form inverse kinematics: its table is in no closed-form family",
    label = "no `denavit::closed_form::ClosedFormIk<{T}, {N}>` for this robot",
    note = "the families: planar 2R/3R, SCARA, 6 joints with a spherical wrist, 6R with axes 2 ∥ 3 ∥ 4 (UR); `denavit ik FILE` or `DhChain::ik_family` says which condition fails",
    note = "`Kinematics::ik` (numeric) solves any table"
)]
pub trait ClosedFormIk<T: RealField + Copy, const N: usize>: Kinematics<T, N> {
    /// Every solution of `target`, within the joint limits; empty when unreachable.
    fn ik_all(&self, target: &Matrix4<T>) -> IkSolutions<T, N>;

    /// The solution nearest to `q_ref` ([`IkSolutions::nearest_of`]: the free angle of
    /// a singularity with two coaxial joints, as q4 of the wrist at q5 = 0, from `q_ref`;
    /// a free q1, the wrist centre on axis 1, from `q_ref` too).
    fn ik_nearest(&self, target: &Matrix4<T>, q_ref: &SVector<T, N>) -> Option<SVector<T, N>> {
        let all = nearest::with_first_from(self, target, q_ref, None, self.ik_all(target), |t| self.ik_all(t));
        all.nearest_of(self, q_ref, None)
    }
}

/// Closed-form IK of a 7-joint robot with one joint held by the caller: every solution
/// with `q[FREE]` = `q_free` (the redundancy's parameter, e.g. the iiwa's A3). The
/// `#[robot(…, ik_free = "A3")]` macro implements it, checked against the runtime twin
/// [`DhChain::ik_all_free`]; a table whose other six joints have no closed form there is
/// a compile error that says why.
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

    /// The solution nearest to `q_ref` ([`IkSolutions::nearest_of`]) with `q[FREE]` = `q_free`.
    fn ik_nearest_free(&self, target: &Matrix4<T>, q_free: T, q_ref: &SVector<T, N>) -> Option<SVector<T, N>> {
        let (all, held) = (self.ik_all_free(target, q_free), Some(Self::FREE));
        nearest::with_first_from(self, target, q_ref, held, all, |t| self.ik_all_free(t, q_free)).nearest_of(self, q_ref, held)
    }
}

/// Whether `t` is a finite rigid transform within √ε: rotation block orthonormal with
/// determinant 1, last row 0 0 0 1.
#[must_use]
pub fn is_rigid<T: RealField + Copy>(t: &Matrix4<T>) -> bool {
    if !t.iter().all(|x| x.is_finite()) {
        return false;
    }
    let r: Matrix3<T> = t.fixed_view::<3, 3>(0, 0).into_owned();
    let tol = T::default_epsilon().sqrt();
    let last = t.fixed_view::<1, 4>(3, 0);
    (r.tr_mul(&r) - Matrix3::identity()).amax() <= tol
        && (r.determinant() - T::one()).abs() <= tol
        && last[0].abs() + last[1].abs() + last[2].abs() + (last[3] - T::one()).abs() <= tol
}

/// E = T K(0)⁻¹ as (R_E, t_E), for T = (r_t, p_t) and K(0) = `m`.
fn pose_over_home<T: RealField + Copy>(m: &Matrix4<T>, r_t: &Matrix3<T>, p_t: &Vector3<T>) -> (Matrix3<T>, Vector3<T>) {
    let r_m = m.fixed_view::<3, 3>(0, 0).into_owned();
    let p_m: Vector3<T> = m.fixed_view::<3, 1>(0, 3).into_owned();
    let r_e = r_t * r_m.transpose();
    (r_e, p_t - r_e * p_m)
}

/// The acceptance test of a family: the full pose, or the task of a planar arm
/// (position normal to h, plus along h for the SCARA; the rotation about h for 3R and
/// SCARA).
fn acceptance<T: RealField + Copy>(plan: &Plan<T>, scale: T) -> Acceptance<T> {
    match plan {
        Plan::Planar { h, count, prismatic, .. } => Acceptance::planar(h, *count == 3, prismatic.is_some(), scale),
        _ => Acceptance::full_pose(scale),
    }
}

/// The raw candidates of the solver of `plan` for `target` (a rigid transform).
fn candidates<T: RealField + Copy, const N: usize>(g: &Geometry<T, N>, plan: &Plan<T>, target: &Matrix4<T>) -> Candidates<T, N> {
    let eps = T::default_epsilon() * nalgebra::convert(1e3);
    let r_t: Matrix3<T> = target.fixed_view::<3, 3>(0, 0).into_owned();
    let p_t: Vector3<T> = target.fixed_view::<3, 1>(0, 3).into_owned();
    let mut raw = Candidates::new();
    match plan {
        Plan::Planar { h, revolute, count, prismatic } => {
            planar::solve(g, h, &revolute[..*count], *prismatic, &r_t, &p_t, eps, &mut raw);
        }
        Plan::Wrist { w, shoulder } => {
            let (r_e, t_e) = pose_over_home(&g.m, &r_t, &p_t);
            wrist::solve(g, w, shoulder, &r_e, &t_e, eps, &mut raw);
        }
        Plan::Parallel { p56 } => {
            let (r_e, t_e) = pose_over_home(&g.m, &r_t, &p_t);
            parallel::solve(g, p56, &r_e, &t_e, eps, &mut raw);
        }
    }
    raw
}

impl<T: RealField + Copy, const N: usize> DhChain<T, N> {
    /// The closed-form family of the table, or why it has none, e.g.
    /// "axes 4, 5, 6 do not meet: axes 5 and 6 are 0.1 m apart". Axes are compared as
    /// lines at q = 0 with a tolerance of max(1e-10, 100 ε) relative to the arm's size
    /// (Σ |a_i| + |d_i| + stroke + base and tool offsets): a calibrated wrist that misses
    /// by 1e-7 m is not spherical.
    ///
    /// ```
    /// use denavit_runtime::closed_form::IkFamily;
    /// use denavit_runtime::{Convention, DhChain, DhTable, Joint};
    /// let table = DhTable::new("2R", Convention::Standard)
    ///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 0.8, 0.0)])?;
    /// assert_eq!(DhChain::<f64, 2>::from_table(&table)?.ik_family(), Ok(IkFamily::Planar2R));
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
    ///
    /// # Errors
    /// The [`ClosedFormIkError`] naming the condition that fails.
    pub fn ik_family(&self) -> Result<IkFamily, ClosedFormIkError> {
        Geometry::new(self).classify().map(|p| p.family())
    }

    /// Every solution q of K(q) = `target` in closed form (see [`closed_form`](self)):
    /// within the joint limits, duplicates merged, each reproducing the target's task to
    /// min(1e4 ε, 1e-5) relative to the arm's size; empty when unreachable. Degenerate poses give
    /// finite solutions: at the wrist singularity q_4 = 0, with the wrist centre on
    /// axis 1 q_1 = 0, a stretched elbow once.
    ///
    /// ```
    /// use denavit_runtime::{Convention, DhChain, DhTable, Joint, Kinematics};
    /// use denavit_runtime::nalgebra::Vector2;
    /// let table = DhTable::new("2R", Convention::Standard)
    ///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 0.8, 0.0)])?;
    /// let arm = DhChain::<f64, 2>::from_table(&table)?;
    /// let q = Vector2::new(0.3, 1.2);
    /// let all = arm.ik_all(&arm.fk(&q)).unwrap();
    /// // elbow up and elbow down: q_2 = ±1.2
    /// assert_eq!(all.len(), 2);
    /// assert!(all.iter().any(|s| (s - q).norm() < 1e-12));
    /// assert!(all.iter().any(|s| (s[1] + 1.2).abs() < 1e-12));
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
    ///
    /// # Errors
    /// [`ClosedFormIkError`]: the table is in no family, or the target is no finite
    /// rigid transform.
    pub fn ik_all(&self, target: &Matrix4<T>) -> Result<IkSolutions<T, N>, ClosedFormIkError> {
        let g = Geometry::new(self);
        let plan = g.classify()?;
        if !is_rigid(target) {
            return Err(ClosedFormIkError::InvalidTarget);
        }
        let raw = candidates(&g, &plan, target);
        let accept = acceptance(&plan, g.scale);
        let mut out = IkSolutions::new(g.kind);
        for q in raw {
            accept.push(self, target, q, &mut out);
        }
        Ok(out)
    }

    /// The solution of [`DhChain::ik_all`] nearest to `q_ref` (2π-aware joint
    /// distance, the free angle of coaxial joints from `q_ref`:
    /// [`IkSolutions::nearest_of`]); `Ok(None)` when unreachable.
    ///
    /// # Errors
    /// As [`DhChain::ik_all`].
    pub fn ik_nearest(
        &self,
        target: &Matrix4<T>,
        q_ref: &SVector<T, N>,
    ) -> Result<Option<SVector<T, N>>, ClosedFormIkError> {
        let all = self.ik_all(target)?;
        let all = nearest::with_first_from(self, target, q_ref, None, all, |t| self.ik_all(t).unwrap_or_else(|_| IkSolutions::new(self.joints.map(|j| j.kind))));
        Ok(all.nearest_of(self, q_ref, None))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_into_half_open_interval() {
        let pi = core::f64::consts::PI;
        assert_eq!(wrap_angle(-pi), pi);
        assert_eq!(wrap_angle(pi), pi);
        assert!((wrap_angle(3.0 * pi + 0.1) - (-pi + 0.1)).abs() < 1e-12);
        assert!((wrap_angle(-0.2f64) + 0.2).abs() < 1e-15);
    }

    #[test]
    fn solutions_merge_two_pi_aware() {
        let mut s = IkSolutions::<f64, 2>::default();
        assert!(s.push(SVector::from([0.1, 3.0]), 1e-6));
        assert!(!s.push(SVector::from([0.1 + core::f64::consts::TAU, 3.0]), 1e-6));
        assert!(s.push(SVector::from([0.1, -3.0]), 1e-6));
        assert_eq!(s.len(), 2);
        let near = s.nearest(&SVector::from([0.0, -2.95])).unwrap();
        assert_eq!(near[1], -3.0);
    }
}
