//! `impl Kinematics for DhChain`: K(q), the frames and the geometric Jacobian of the
//! generic chain, by a loop over its joints, and the joint axes and twists in the world
//! frame that the Jacobian (and [`crate::dynamics`]) are written with.

use nalgebra::{Matrix4, RealField, SMatrix, SVector, Vector3};

use super::interface::Kinematics;
use super::reach::link_reach;
use crate::model::chain::DhChain;
use crate::model::table::{Convention, JointKind};

impl<T: RealField + Copy, const N: usize> DhChain<T, N> {
    /// The axis z_i and origin o_i of joint i (from 0) in the world frame, from the
    /// frames: standard DH puts joint i on z of frame i−1 (frame 0 = base), modified DH
    /// on z of frame i. `None` for i ≥ N.
    ///
    /// ```
    /// use denavit_runtime::{Convention, DhChain, DhTable, Joint, Kinematics};
    /// use denavit_runtime::nalgebra::{SVector, Vector3};
    /// let table = DhTable::new("2R", Convention::Standard)
    ///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 1.0, 0.0)])
    ///     .unwrap();
    /// let chain = DhChain::<f64, 2>::from_table(&table).unwrap();
    /// let frames = chain.frames(&SVector::zeros());
    /// // Joint 2 turns about z of frame 1, at the end of link 1.
    /// assert_eq!(chain.joint_axis(&frames, 1), Some((Vector3::z(), Vector3::x())));
    /// assert_eq!(chain.joint_axis(&frames, 2), None);
    /// ```
    #[inline]
    #[must_use]
    pub fn joint_axis(&self, frames: &[Matrix4<T>; N], i: usize) -> Option<(Vector3<T>, Vector3<T>)> {
        if i >= N {
            return None;
        }
        let f = match (self.convention, i.checked_sub(1)) {
            (Convention::Standard, None) => &self.base,
            (Convention::Standard, Some(before)) => frames.get(before)?,
            (Convention::Modified, _) => frames.get(i)?,
        };
        Some((f.fixed_view::<3, 1>(0, 2).into_owned(), f.fixed_view::<3, 1>(0, 3).into_owned()))
    }

    /// The twist of joint i (from 0) in the world frame, as (ω, v): revolute
    /// (z_i, o_i × z_i), prismatic (0, z_i), with z_i, o_i from [`DhChain::joint_axis`];
    /// `None` for i ≥ N. v is the velocity of the point at the world origin, so
    /// ∂T_k/∂q_i = Δ_i T_k for every frame T_k = base·A_1⋯A_k with k ≥ i, where
    /// Δ_i = U_i Q_i U_i⁻¹ = `[[ω]×, v; 0, 0]` (U_i the frame on joint axis i, Q_i the
    /// derivative operator of the joint).
    #[inline]
    #[must_use]
    pub fn joint_twist(&self, frames: &[Matrix4<T>; N], i: usize) -> Option<(Vector3<T>, Vector3<T>)> {
        let (z, o) = self.joint_axis(frames, i)?;
        Some(match self.joints.get(i)?.kind {
            JointKind::Revolute => (z, o.cross(&z)),
            JointKind::Prismatic => (Vector3::zeros(), z),
        })
    }

    /// The twists of all N joints, joint 1 first: [`DhChain::joint_twist`] for i = 0..N.
    #[inline]
    #[must_use]
    pub fn joint_twists(&self, frames: &[Matrix4<T>; N]) -> [(Vector3<T>, Vector3<T>); N] {
        // Every i < N has a twist; the fallback is never taken.
        core::array::from_fn(|i| self.joint_twist(frames, i).unwrap_or_else(|| (Vector3::zeros(), Vector3::zeros())))
    }
}

impl<T: RealField + Copy, const N: usize> Kinematics<T, N> for DhChain<T, N> {
    fn fk(&self, q: &SVector<T, N>) -> Matrix4<T> {
        let mut t = self.base;
        for (joint, &qi) in self.joints.iter().zip(q.iter()) {
            t *= joint.transform(self.convention, qi);
        }
        t * self.tool
    }

    fn frames(&self, q: &SVector<T, N>) -> [Matrix4<T>; N] {
        let mut t = self.base;
        core::array::from_fn(|i| {
            t *= self.joints[i].transform(self.convention, q[i]);
            t
        })
    }

    fn jacobian(&self, q: &SVector<T, N>) -> SMatrix<T, 6, N> {
        self.fk_jacobian(q).1
    }

    /// K = ⁰T_N · tool and the columns of J from one pass of [`Kinematics::frames`].
    fn fk_jacobian(&self, q: &SVector<T, N>) -> (Matrix4<T>, SMatrix<T, 6, N>) {
        let frames = self.frames(q);
        let tool = frames.last().map_or(self.base, |f| *f) * self.tool;
        let p: Vector3<T> = tool.fixed_view::<3, 1>(0, 3).into_owned();
        let mut j = SMatrix::<T, 6, N>::zeros();
        for (i, joint) in self.joints.iter().enumerate() {
            let Some((z, o)) = self.joint_axis(&frames, i) else { continue };
            let (v, w) = match joint.kind {
                JointKind::Revolute => (z.cross(&(p - o)), z),
                JointKind::Prismatic => (z, Vector3::zeros()),
            };
            j.fixed_view_mut::<3, 1>(0, i).copy_from(&v);
            j.fixed_view_mut::<3, 1>(3, i).copy_from(&w);
        }
        (tool, j)
    }

    fn joint_limits(&self) -> [Option<[T; 2]>; N] {
        self.joints.map(|j| j.limits)
    }

    /// c = the base's translation, R = Σ_i √(a_i² + d_i²) + ‖tool xyz‖ (see
    /// [`DhTable::reach`](crate::DhTable::reach)).
    fn reach(&self) -> Option<(Vector3<T>, T)> {
        let mut links = self.joints.iter().map(|j| link_reach(j.kind, j.d, j.a, j.limits));
        let arm = links.try_fold(T::zero(), |sum, r| Some(sum + r?))?;
        let tool = self.tool.fixed_view::<3, 1>(0, 3).norm();
        Some((self.base.fixed_view::<3, 1>(0, 3).into_owned(), arm + tool))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::table::{DhTable, Joint};

    fn chain(convention: Convention) -> DhChain<f64, 3> {
        let table = DhTable::new("rpr", convention)
            .with_joints([
                Joint::revolute(0.1, 0.3, 0.2, 0.7),
                Joint::prismatic(-0.4, 0.2, 0.1, -1.2),
                Joint::revolute(0.0, 0.1, 0.3, 0.5),
            ])
            .unwrap();
        DhChain::from_table(&table).unwrap()
    }

    #[test]
    fn joint_axes_and_twists_are_none_past_the_last_joint() {
        for convention in [Convention::Standard, Convention::Modified] {
            let c = chain(convention);
            let frames = c.frames(&SVector::from([0.4, 0.3, -0.8]));
            for i in [3, 4, usize::MAX] {
                assert_eq!(c.joint_axis(&frames, i), None, "{convention:?} axis {i}");
                assert_eq!(c.joint_twist(&frames, i), None, "{convention:?} twist {i}");
            }
            // Joint 3's axis: z of frame 2 (standard) or of frame 3 (modified).
            let f = match convention {
                Convention::Standard => frames[1],
                Convention::Modified => frames[2],
            };
            let (z, o): (Vector3<f64>, Vector3<f64>) = (f.fixed_view::<3, 1>(0, 2).into(), f.fixed_view::<3, 1>(0, 3).into());
            assert_eq!(c.joint_axis(&frames, 2), Some((z, o)));
            assert_eq!(c.joint_twist(&frames, 2), Some((z, o.cross(&z))), "revolute: (z, o × z)");
            let (z2, _) = c.joint_axis(&frames, 1).unwrap();
            assert_eq!(c.joint_twist(&frames, 1), Some((Vector3::zeros(), z2)), "prismatic: (0, z)");
            assert_eq!(c.joint_twists(&frames)[2], c.joint_twist(&frames, 2).unwrap());
        }
    }
}
