//! 7-joint arms with one joint held by the caller (the redundancy's parameter): with
//! joint f at q_f, K(q) = Δ_1 ⋯ Δ_{f−1} F Δ_{f+1} ⋯ Δ_7 K(0) with the constant motion
//! F = Δ_f(q_f). Moving F to the right past the joints after it, F Δ_k(q_k) = Δ'_k(q_k) F
//! with Δ'_k the motion about (along) the axis F moves (h'_k = R_F h_k, c'_k = F c_k), so
//! the other six joints are a 6-joint arm with the axes before f as they are, those
//! after it moved by F, and K'(0) = F K(0): a table of the 6-joint families (the KUKA
//! iiwa with joint 3 held has a spherical wrist; the Franka Panda with any joint held
//! has no wrist point and no three parallel axes, so no closed form here).

use nalgebra::{Matrix4, RealField, SVector, Vector3};

use super::accept::Acceptance;
use super::family::{ClosedFormIkError, Geometry, IkFamily, Plan};
use super::nearest;
use super::rigid::is_rigid;
use super::solutions::IkSolutions;
use super::solver::candidates;
use super::subproblems::rotation;
use crate::kinematics::Kinematics;
use crate::model::chain::DhChain;
use crate::model::table::JointKind;

/// F = Δ_f(q_f) as a 4 × 4 transform: the rotation by q_f about the axis through c_f
/// along h_f, or the translation q_f h_f.
fn motion<T: RealField + Copy>(kind: JointKind, h: &Vector3<T>, c: &Vector3<T>, q: T) -> Matrix4<T> {
    let mut f = Matrix4::identity();
    match kind {
        JointKind::Revolute => {
            let r = rotation(h, q);
            f.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
            f.fixed_view_mut::<3, 1>(0, 3).copy_from(&(c - r * c));
        }
        JointKind::Prismatic => f.fixed_view_mut::<3, 1>(0, 3).copy_from(&(h * q)),
    }
    f
}

impl<T: RealField + Copy> Geometry<T, 7> {
    /// The six other joints of the arm with joint `free` (from 0; 6 for any larger) held at `q_free`:
    /// the axes after it moved by F = Δ_free(q_free), K(0) replaced by F K(0); the size and
    /// tolerance stay the arm's.
    #[must_use]
    pub fn holding(&self, free: usize, q_free: T) -> Geometry<T, 6> {
        let free = free.min(6);
        let f = motion(self.kind[free], &self.h[free], &self.c[free], q_free);
        let r = f.fixed_view::<3, 3>(0, 0).into_owned();
        let moved = |k: usize| if k > free { (r * self.h[k], (f * self.c[k].push(T::one())).xyz()) } else { (self.h[k], self.c[k]) };
        let others = |i: usize| if i < free { i } else { i + 1 };
        let (mut h, mut c) = ([Vector3::z(); 6], [Vector3::zeros(); 6]);
        let mut kind = [JointKind::Revolute; 6];
        for i in 0..6 {
            (h[i], c[i]) = moved(others(i));
            kind[i] = self.kind[others(i)];
        }
        Geometry { h, c, kind, m: f * self.m, scale: self.scale, tol: self.tol }
    }
}

impl<T: RealField + Copy> DhChain<T, 7> {
    /// The closed-form family of the six other joints with joint `free` (from 0) held,
    /// at `q_free` (their relations may depend on it; for the iiwa they do not).
    ///
    /// # Errors
    /// [`ClosedFormIkError::NoSuchJoint`] for `free` ≥ 7; else the reason of the
    /// 6-joint arm, its joints numbered 1 to 6 without the held one.
    pub fn ik_family_free(&self, free: usize, q_free: T) -> Result<IkFamily, ClosedFormIkError> {
        self.plan_free(free, q_free).map(|(_, p)| p.family())
    }

    fn plan_free(&self, free: usize, q_free: T) -> Result<(Geometry<T, 6>, Plan<T>), ClosedFormIkError> {
        if free >= 7 {
            return Err(ClosedFormIkError::NoSuchJoint { joint: free + 1 });
        }
        let g = Geometry::new(self).holding(free, q_free);
        let plan = g.classify()?;
        Ok((g, plan))
    }

    /// Every solution q of K(q) = `target` with q_free = `q_free` at joint `free` (from
    /// 0): the six other joints by the closed form of their family, each solution
    /// reproducing the target to min(1e4 ε, 1e-5) with q_free kept (as the representative
    /// of every revolute angle, [`DhChain::ik_all`]: wrapped into (−π, π] where that fits
    /// the limits, else the turn within them nearest 0); empty
    /// when unreachable or when q_free is outside its limits.
    ///
    /// # Errors
    /// As [`DhChain::ik_family_free`], or [`ClosedFormIkError::InvalidTarget`].
    pub fn ik_all_free(&self, target: &Matrix4<T>, free: usize, q_free: T) -> Result<IkSolutions<T, 7>, ClosedFormIkError> {
        let (g, plan) = self.plan_free(free, q_free)?;
        if !is_rigid(target) {
            return Err(ClosedFormIkError::InvalidTarget);
        }
        let accept = Acceptance::full_pose(g.scale).holding(free);
        let mut out = IkSolutions::new(self.joints.map(|j| j.kind));
        for six in candidates(&g, &plan, target) {
            let q = SVector::<T, 7>::from_fn(|i, _| match i.cmp(&free) {
                core::cmp::Ordering::Less => six[i],
                core::cmp::Ordering::Equal => q_free,
                core::cmp::Ordering::Greater => six[i - 1],
            });
            accept.push(self, target, q, &mut out);
        }
        Ok(out)
    }

    /// 1 / σ_min, σ_min the smallest singular value of J(q) with the column of joint
    /// `free` zeroed: the six other joints move by up to ‖δx‖ / σ_min for a pose error
    /// δx (m, rad), so solutions that reproduce a pose to δx may lie that far apart
    /// (the iiwa with A1 held and A4 near 0 has A3 and A5 nearly coaxial: σ_min ≈ 1e-8).
    /// Infinite at a singularity of the six.
    #[must_use]
    pub fn ik_free_sensitivity(&self, q: &SVector<T, 7>, free: usize) -> T {
        let mut j = self.jacobian(q);
        j.column_mut(free.min(6)).fill(T::zero());
        T::one() / j.svd(false, false).singular_values.min()
    }

    /// The solution of [`DhChain::ik_all_free`] nearest to `q_ref`, each joint's
    /// representative nearest `q_ref` within the limits as [`DhChain::ik_nearest`], the
    /// held joint `q_free` as given where it is within its limits; `Ok(None)` when
    /// there is none.
    ///
    /// # Errors
    /// As [`DhChain::ik_all_free`].
    pub fn ik_nearest_free(
        &self,
        target: &Matrix4<T>,
        free: usize,
        q_free: T,
        q_ref: &SVector<T, 7>,
    ) -> Result<Option<SVector<T, 7>>, ClosedFormIkError> {
        let all = self.ik_all_free(target, free, q_free)?;
        let q_ref = &nearest::holding(q_ref, free, q_free);
        let solve = |t: &Matrix4<T>| self.ik_all_free(t, free, q_free).unwrap_or_else(|_| IkSolutions::new(self.joints.map(|j| j.kind)));
        Ok(nearest::with_first_from(self, target, q_ref, Some(free), all, solve).nearest_of(self, q_ref, Some(free)))
    }
}
