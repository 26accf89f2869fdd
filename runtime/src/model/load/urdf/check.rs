//! The URDF evaluated directly, against its table: the tip pose as the product of the
//! chain's origin transforms and joint motions, child = origin · Rot(axis, q) (revolute,
//! continuous), origin · Trans(axis q) (prismatic) or origin (fixed), with nothing of
//! the DH code, compared with the table's K(q) at sampled q.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Unit};

use super::tree::Chain;
use super::xml::{JointType, Urdf};
use crate::kinematics::Kinematics;
use crate::model::chain::DhChain;
use crate::model::sample::{joint, SplitMix64};
use crate::model::table::{DhTable, JointKind};
use crate::with_dof;

/// The tip link's pose in the root frame at `q` (one value per movable chain joint),
/// multiplied out from the URDF.
pub(super) fn tip_pose(urdf: &Urdf, chain: &Chain, q: &[f64]) -> Isometry3<f64> {
    let mut values = q.iter();
    chain.path.iter().fold(Isometry3::identity(), |pose, &j| {
        let joint = &urdf.joints[j];
        let axis = Unit::new_normalize(joint.axis);
        let motion = match joint.kind {
            JointType::Revolute | JointType::Continuous => Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&axis, *values.next().unwrap_or(&0.0))),
            JointType::Prismatic => Isometry3::from_parts(Translation3::from(axis.into_inner() * *values.next().unwrap_or(&0.0)), UnitQuaternion::identity()),
            JointType::Fixed | JointType::Floating | JointType::Planar => Isometry3::identity(),
        };
        pose * joint.origin * motion
    })
}

/// The largest difference between the table's K(q) and the URDF's tip pose over
/// `samples` configurations (seeded; within the limits, revolute joints without limits
/// in ±π, prismatic ones in ±1 m), in the entries of the 4×4 matrices, the translation's
/// relative to `scale` (the chain's size), so that 1e-12 means as much for a 1-mm arm
/// as for a 100-m one.
pub(super) fn worst(urdf: &Urdf, chain: &Chain, table: &DhTable, samples: usize, scale: f64) -> f64 {
    with_dof!(table.dof(), worst_of(urdf, chain, table, samples, scale), f64::INFINITY)
}

fn worst_of<const N: usize>(urdf: &Urdf, chain: &Chain, table: &DhTable, samples: usize, scale: f64) -> f64 {
    let Ok(dh) = DhChain::<f64, N>::from_table(table) else { return f64::INFINITY };
    let mut rng = SplitMix64::new(20_261_225);
    (0..samples).fold(0.0, |worst, _| {
        let q = nalgebra::SVector::<f64, N>::from_fn(|i, _| {
            let row = &table.joints[i];
            let limits = row.limits.filter(|[lo, hi]| hi - lo < 1e3);
            match row.kind {
                JointKind::Prismatic => joint(&mut rng, row.kind, limits) * if limits.is_some() { 1.0 } else { scale },
                JointKind::Revolute => joint(&mut rng, row.kind, limits),
            }
        });
        let (k, u) = (dh.fk(&q), tip_pose(urdf, chain, q.as_slice()).to_homogeneous());
        let rotation = (k.fixed_view::<3, 3>(0, 0) - u.fixed_view::<3, 3>(0, 0)).amax();
        let translation = (k.fixed_view::<3, 1>(0, 3) - u.fixed_view::<3, 1>(0, 3)).amax() / scale;
        worst.max(rotation).max(translation)
    })
}
