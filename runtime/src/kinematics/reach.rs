//! The reach of a DH chain: a ball around the origin of frame 0 that holds the tool
//! point for every q within the joint limits, so that [`Kinematics::ik`] can tell a
//! target beyond it at once (see [`Kinematics::reach`]).
//!
//! Link i moves the origin of frame i from that of frame i−1 by the translation of
//! A_i, (a_i cos θ_i, a_i sin θ_i, d_i) in standard DH and (a_i, −d_i sin α_i,
//! d_i cos α_i) in modified DH: in both of length √(a_i² + d_i²). Rotations keep
//! lengths, so ‖p(q) − o_0‖ ≤ R = Σ_i √(a_i² + d_i²) + ‖tool xyz‖.
//!
//! [`Kinematics::ik`]: crate::Kinematics::ik
//! [`Kinematics::reach`]: crate::Kinematics::reach

use nalgebra::{RealField, Vector3};

use crate::model::table::{DhTable, JointKind};

/// √(a² + d²) of one link, d at its farthest from 0 over the limits of a prismatic
/// joint (d + q, q in [lower, upper]); `None` for a prismatic joint without limits.
#[must_use]
pub fn link_reach<T: RealField + Copy>(kind: JointKind, d: T, a: T, limits: Option<[T; 2]>) -> Option<T> {
    let d = match (kind, limits) {
        (JointKind::Revolute, _) => d.abs(),
        (JointKind::Prismatic, Some([lo, hi])) => (d + lo).abs().max((d + hi).abs()),
        (JointKind::Prismatic, None) => return None,
    };
    Some((a * a + d * d).sqrt())
}

impl DhTable {
    /// The ball (c, R) that holds the tool point for every q within the joint limits:
    /// c the origin of frame 0 in the world frame (the base's `xyz`), R = Σ_i √(a_i² +
    /// d_i²) + ‖tool xyz‖ (m), d_i at its farthest over the limits of a prismatic joint;
    /// `None` when a prismatic joint has no limits.
    ///
    /// ```
    /// use denavit_runtime::{Convention, DhTable, Joint};
    ///
    /// let t = DhTable::new("RP", Convention::Standard)
    ///     .with_joints([Joint::revolute(0.0, 0.4, 0.3, 0.0), Joint::prismatic(0.0, 0.1, 0.0, 0.0).with_limits(-0.3, 0.1)])?;
    /// let (c, r) = t.reach().unwrap();
    /// assert_eq!(c, [0.0; 3]);
    /// assert!((r - (0.5 + 0.2)).abs() < 1e-15);   // √(0.3² + 0.4²) + max(|0.1 − 0.3|, |0.1 + 0.1|)
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
    #[must_use]
    pub fn reach(&self) -> Option<([f64; 3], f64)> {
        let links = self.joints.iter().map(|j| link_reach(j.kind, j.d, j.a, j.limits));
        let arm = links.sum::<Option<f64>>()?;
        let tool = self.tool.map_or(0.0, |t| Vector3::from(t.xyz).norm());
        Some((self.base.map_or([0.0; 3], |b| b.xyz), arm + tool))
    }
}
