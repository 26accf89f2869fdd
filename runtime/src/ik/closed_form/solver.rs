//! The runtime twin of the generated solver: [`DhChain::ik_family`], [`DhChain::ik_all`]
//! and [`DhChain::ik_nearest`]. The table's family ([`Geometry::classify`]), the raw
//! candidates of its solver (planar, wrist, parallel or pan–pitch–roll), each passed
//! through the family's [`Acceptance`] (a pan–pitch–roll candidate against the target
//! it reproduces, see `pan_pitch_roll.rs`).

use nalgebra::{Matrix3, Matrix4, RealField, SVector, Vector3};

use super::accept::Acceptance;
use super::family::{ClosedFormIkError, Geometry, IkFamily, Plan};
use super::nominal::{Deviation, Nominal};
use super::refine::{nominal_eps, relative_deviation};
use super::rigid::is_rigid;
use super::solutions::{Candidates, IkSolutions};
use super::{nearest, pan_pitch_roll, parallel, planar, tolerance, wrist};
use crate::model::chain::DhChain;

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

/// The raw candidates of the solver of `plan` for `target` (a rigid transform); those of
/// a pan–pitch–roll arm without the targets they reproduce.
pub(super) fn candidates<T: RealField + Copy, const N: usize>(g: &Geometry<T, N>, plan: &Plan<T>, target: &Matrix4<T>) -> Candidates<T, N> {
    candidates_within(g, plan, target, tolerance::subproblem(), false)
}

/// [`candidates`] with the subproblems' tolerance `eps` (`calibrated`: a calibrated table's nominal, see [`pan_pitch_roll::solve`]).
fn candidates_within<T: RealField + Copy, const N: usize>(g: &Geometry<T, N>, plan: &Plan<T>, target: &Matrix4<T>, eps: T, calibrated: bool) -> Candidates<T, N> {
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
        Plan::PanPitchRoll { w, through_axis_1 } => {
            for (q, _, _) in pan_pitch_roll::solve(g, w, *through_axis_1, target, eps, calibrated) {
                let _ = raw.push(q);
            }
        }
    }
    raw
}

impl<T: RealField + Copy, const N: usize> DhChain<T, N> {
    /// The closed-form family of the table, or why it has none, e.g.
    /// "axes 4, 5, 6 do not meet: axes 5 and 6 are 0.1 m apart". Axes are compared as
    /// lines at q = 0 with a tolerance of max(1e-10, 100 ε) relative to the arm's size
    /// (Σ |a_i| + |d_i| + stroke + base and tool offsets); a table within calibration
    /// distance of a family (angles within 5e-3 rad, lengths within 2e-3 of the arm's
    /// size: a calibrated wrist that misses by 1e-7 m) is in that family too, solved
    /// through its nominal table ([`DhChain::ik_deviation`] says how far it is).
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
        Geometry::new(self).nominal().map(|n| n.plan.family())
    }

    /// How far the table is from the nominal table of its family
    /// ([`Geometry::nominal`]): `None` for a table in its family (within max(1e-10,
    /// 100 ε)), the largest angle and distance by which its axes were moved for a
    /// calibrated one. Its `ik_all` refines each candidate of the nominal closed form
    /// by Newton steps on the real table.
    ///
    /// ```
    /// use denavit_runtime::{Convention, DhChain, DhTable, Joint};
    /// let table = DhTable::new("2R", Convention::Standard)
    ///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 1e-3), Joint::revolute(0.0, 0.0, 0.8, 0.0)])?;
    /// let deviation = DhChain::<f64, 2>::from_table(&table)?.ik_deviation().unwrap().unwrap();
    /// assert!((deviation.angle - 1e-3).abs() < 1e-12);
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
    ///
    /// # Errors
    /// As [`DhChain::ik_family`].
    pub fn ik_deviation(&self) -> Result<Option<Deviation>, ClosedFormIkError> {
        Geometry::new(self).nominal().map(|n| n.deviation)
    }

    /// Every solution q of K(q) = `target` in closed form (see [`closed_form`](super)):
    /// within the joint limits, duplicates merged, each reproducing the target's task to
    /// min(1e4 ε, 1e-5) relative to the arm's size; empty when unreachable. Degenerate poses give
    /// finite solutions: at the wrist singularity q_4 = 0, with the wrist centre on
    /// axis 1 q_1 = 0, a stretched elbow once. Each solution is one representative:
    /// every revolute angle in (−π, π] where that is within its limits, else the
    /// angle + 2π k within them nearest 0; [`IkSolutions::turns`] lists every
    /// representative within limits wider than 2π, [`DhChain::ik_nearest`] takes the one
    /// nearest a reference.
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
        let Nominal { geometry: g, plan, deviation } = Geometry::new(self).nominal()?;
        if !is_rigid(target) {
            return Err(ClosedFormIkError::InvalidTarget);
        }
        let accept = acceptance(&plan, g.scale);
        let mut out = IkSolutions::new(g.kind);
        if let Some(deviation) = deviation {
            // A calibrated table: the nominal's candidates, refined on the real table (a
            // pan–pitch–roll arm's against the target itself: see `nominal.rs`).
            let accept = accept.calibrated(relative_deviation(&deviation, g.scale));
            for q in candidates_within(&g, &plan, target, nominal_eps(&deviation, g.scale), true) {
                accept.push_refined(self, target, q, &mut out);
            }
            return Ok(out);
        }
        if let Plan::PanPitchRoll { w, through_axis_1 } = &plan {
            // The target itself where the candidate reproduces it (after the polish: in
            // f32 the pan near axis 1 is only good to ε / distance, and so T_c's plane),
            // else the target turned into the arm's reach, if that turn is one the
            // acceptance sees.
            for (q, [w_t, a_t, a_c], sin2) in pan_pitch_roll::solve(&g, w, *through_axis_1, target, tolerance::subproblem(), false) {
                if !accept.push(self, target, q, &mut out) && pan_pitch_roll::worth_turning(sin2) {
                    accept.push(self, &pan_pitch_roll::turned_into_reach(target, &w_t, &a_t, &a_c), q, &mut out);
                }
            }
            return Ok(out);
        }
        for q in candidates(&g, &plan, target) {
            accept.push(self, target, q, &mut out);
        }
        Ok(out)
    }

    /// The solution of [`DhChain::ik_all`] nearest to `q_ref` (the free angle of coaxial
    /// joints from `q_ref`: [`IkSolutions::nearest_of`]), as its representative nearest
    /// `q_ref` within the joint limits: each revolute angle q_i + 2π k nearest q_ref_i
    /// ([`nearest_turns`](super::nearest_turns); without limits, the nearest of all),
    /// so a joint with limits wider than 2π never jumps a turn; the nearest by the
    /// Euclidean joint distance ‖q − q_ref‖. `Ok(None)` when unreachable.
    ///
    /// ```
    /// use denavit_runtime::{Convention, DhChain, DhTable, Joint, Kinematics};
    /// use denavit_runtime::nalgebra::Vector2;
    /// use std::f64::consts::TAU;
    /// let table = DhTable::new("2R", Convention::Standard).with_joints([
    ///     Joint::revolute(0.0, 0.0, 1.0, 0.0).with_limits(-TAU, TAU),
    ///     Joint::revolute(0.0, 0.0, 0.8, 0.0).with_limits(-TAU, TAU),
    /// ])?;
    /// let arm = DhChain::<f64, 2>::from_table(&table)?;
    /// let q = Vector2::new(5.0, -0.4); // q1 past π: ik_all has 5.0 − 2π
    /// let near = arm.ik_nearest(&arm.fk(&q), &Vector2::new(4.9, -0.3)).unwrap().unwrap();
    /// assert!((near - q).amax() < 1e-9);
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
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
