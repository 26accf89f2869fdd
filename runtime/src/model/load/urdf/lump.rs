//! The inertial parameters of one DH link from the URDF links it carries: each
//! `<inertial>` re-expressed in the DH link frame, then all of them lumped into one body.
//!
//! A part with mass m_j, centre-of-mass frame (R_j, c_j) in the DH frame and tensor I_j
//! about its COM in that frame: m = Σ m_j, c = Σ m_j c_j / m (0 for m = 0), and about c
//! I = Σ (R_j I_j R_jᵀ + m_j (|d_j|² 1 − d_j d_jᵀ)), d_j = c_j − c: each tensor rotated
//! into the DH frame first, then moved by the parallel-axis theorem.

use nalgebra::{Isometry3, Matrix3, Vector3};

use super::xml::UrdfInertial;
use crate::model::inertial::Inertial;

/// The lumped parameters of `parts`: each an inertial and the pose of its link frame in
/// the DH link frame. No parts: a massless link.
pub(super) fn lumped<'a>(parts: impl IntoIterator<Item = (Isometry3<f64>, &'a UrdfInertial)>) -> Inertial<f64> {
    let bodies: Vec<(f64, Vector3<f64>, Matrix3<f64>)> = parts
        .into_iter()
        .map(|(link, inertial)| {
            let frame = link * inertial.origin;
            let r = frame.rotation.to_rotation_matrix().into_inner();
            (inertial.mass, frame.translation.vector, r * inertial.inertia * r.transpose())
        })
        .collect();
    let mass: f64 = bodies.iter().map(|b| b.0).sum();
    let com = if mass > 0.0 { bodies.iter().map(|(m, c, _)| c * *m).sum::<Vector3<f64>>() / mass } else { Vector3::zeros() };
    let inertia = bodies.iter().map(|(m, c, i)| i + parallel_axis(*m, &(c - com))).sum::<Matrix3<f64>>();
    // Symmetric by construction up to rounding; the table's tensor is symmetric exactly.
    let inertia = (inertia + inertia.transpose()) * 0.5;
    Inertial { mass, com, inertia }
}

/// m (|d|² 1 − d dᵀ): the tensor of a point mass m at d about the origin.
fn parallel_axis(m: f64, d: &Vector3<f64>) -> Matrix3<f64> {
    (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    fn body(mass: f64, xyz: [f64; 3], rpy: [f64; 3], diag: [f64; 3]) -> UrdfInertial {
        let origin = Isometry3::from_parts(Translation3::new(xyz[0], xyz[1], xyz[2]), UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]));
        UrdfInertial { origin, mass, inertia: Matrix3::from_diagonal(&Vector3::from(diag)) }
    }

    #[test]
    fn two_point_masses_make_a_dumbbell() {
        // 1 kg at x = ±1: COM at 0, I = diag(0, 2, 2).
        let (a, b) = (body(1.0, [1.0, 0.0, 0.0], [0.0; 3], [0.0; 3]), body(1.0, [-1.0, 0.0, 0.0], [0.0; 3], [0.0; 3]));
        let l = lumped([(Isometry3::identity(), &a), (Isometry3::identity(), &b)]);
        assert_eq!(l.mass, 2.0);
        assert!(l.com.norm() < 1e-15);
        assert!((l.inertia - Matrix3::from_diagonal(&Vector3::new(0.0, 2.0, 2.0))).abs().max() < 1e-15);
    }

    #[test]
    fn the_inertial_rpy_rotates_the_tensor_before_the_shift() {
        // A rod along the COM frame's x (I = diag(0, 1, 1)), the frame turned 90° about z:
        // the rod lies along the link's y, so I = diag(1, 0, 1) about its COM, plus the
        // shift of its COM to (0, 0, 2) for a second, massless part's frame.
        let rod = body(3.0, [0.0, 0.0, 2.0], [0.0, 0.0, core::f64::consts::FRAC_PI_2], [0.0, 1.0, 1.0]);
        let l = lumped([(Isometry3::identity(), &rod)]);
        assert!((l.com - Vector3::new(0.0, 0.0, 2.0)).norm() < 1e-15);
        assert!((l.inertia - Matrix3::from_diagonal(&Vector3::new(1.0, 0.0, 1.0))).abs().max() < 1e-15);
        // Seen from a DH frame 1 m below along z and turned −90° about x, the COM sits
        // at y = … and the tensor turns with it.
        let dh = Isometry3::from_parts(Translation3::new(0.0, 0.0, -1.0), UnitQuaternion::from_euler_angles(-core::f64::consts::FRAC_PI_2, 0.0, 0.0));
        let l = lumped([(dh, &rod)]);
        assert!((l.com - Vector3::new(0.0, 2.0, -1.0)).norm() < 1e-14, "{}", l.com);
        assert!((l.inertia - Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 0.0))).abs().max() < 1e-14, "{}", l.inertia);
    }

    #[test]
    fn no_mass_keeps_no_com() {
        let l = lumped([(Isometry3::identity(), &body(0.0, [5.0, 0.0, 0.0], [0.0; 3], [0.1, 0.1, 0.1]))]);
        assert_eq!((l.mass, l.com), (0.0, Vector3::zeros()));
        assert_eq!(l.inertia, Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.1)));
    }
}
