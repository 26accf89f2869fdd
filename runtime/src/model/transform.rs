//! The elementary homogeneous transforms: the link transform A_i of either DH
//! convention, and fixed base/tool transforms from translation and roll-pitch-yaw.

use nalgebra::{Matrix4, RealField};

use crate::model::table::{Convention, Transform};

/// The link transform A_i for joint angle θ and offset d, with the twist given by its
/// sine and cosine (constant per link, so computed once).
///
/// Standard: A_i = Rot(z, θ) Trans(z, d) Trans(x, a) Rot(x, α) =
/// `[cθ, −sθcα, sθsα, a cθ; sθ, cθcα, −cθsα, a sθ; 0, sα, cα, d; 0, 0, 0, 1]`.
///
/// Modified: A_i = Rot(x, α) Trans(x, a) Rot(z, θ) Trans(z, d) =
/// `[cθ, −sθ, 0, a; sθcα, cθcα, −sα, −sα d; sθsα, cθsα, cα, cα d; 0, 0, 0, 1]`.
#[inline]
#[must_use]
pub fn dh_transform<T: RealField + Copy>(
    convention: Convention,
    theta: T,
    d: T,
    a: T,
    (sa, ca): (T, T),
) -> Matrix4<T> {
    let (st, ct) = theta.sin_cos();
    let (o, l) = (T::zero(), T::one());
    match convention {
        #[rustfmt::skip]
        Convention::Standard => Matrix4::new(
            ct, -st * ca,  st * sa, a * ct,
            st,  ct * ca, -ct * sa, a * st,
            o,   sa,       ca,      d,
            o,   o,        o,       l,
        ),
        #[rustfmt::skip]
        Convention::Modified => Matrix4::new(
            ct,      -st,      o,   a,
            st * ca,  ct * ca, -sa, -sa * d,
            st * sa,  ct * sa,  ca,  ca * d,
            o,        o,        o,   l,
        ),
    }
}

/// The homogeneous matrix of a fixed transform: translation xyz, rotation
/// R = Rz(yaw)·Ry(pitch)·Rx(roll).
#[must_use]
pub fn transform_matrix<T: RealField + Copy>(t: &Transform) -> Matrix4<T> {
    let c = |x: f64| nalgebra::convert::<f64, T>(x);
    let [roll, pitch, yaw] = t.rpy;
    let r = nalgebra::Rotation3::from_euler_angles(c(roll), c(pitch), c(yaw));
    let mut m = r.to_homogeneous();
    for (k, x) in t.xyz.iter().enumerate() {
        m[(k, 3)] = c(*x);
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn rot_x(a: f64) -> Matrix4<f64> {
        nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), a).to_homogeneous()
    }
    fn rot_z(a: f64) -> Matrix4<f64> {
        nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), a).to_homogeneous()
    }
    fn trans(x: f64, y: f64, z: f64) -> Matrix4<f64> {
        Matrix4::new_translation(&Vector3::new(x, y, z))
    }

    #[test]
    fn standard_is_the_product_of_four_elementary_transforms() {
        let (th, d, a, al) = (0.3, 0.2, 0.5, -1.1);
        let want = rot_z(th) * trans(0.0, 0.0, d) * trans(a, 0.0, 0.0) * rot_x(al);
        let got = dh_transform(Convention::Standard, th, d, a, al.sin_cos());
        assert!((got - want).abs().max() < 1e-15);
    }

    #[test]
    fn modified_is_the_product_of_four_elementary_transforms() {
        let (th, d, a, al) = (0.3, 0.2, 0.5, -1.1);
        let want = rot_x(al) * trans(a, 0.0, 0.0) * rot_z(th) * trans(0.0, 0.0, d);
        let got = dh_transform(Convention::Modified, th, d, a, al.sin_cos());
        assert!((got - want).abs().max() < 1e-15);
    }

    #[test]
    fn rpy_is_fixed_axes_z_y_x() {
        let t = Transform { xyz: [1.0, 2.0, 3.0], rpy: [0.1, 0.2, 0.3] };
        let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), 0.2).to_homogeneous();
        let want = trans(1.0, 2.0, 3.0) * rot_z(0.3) * ry * rot_x(0.1);
        assert!((transform_matrix::<f64>(&t) - want).abs().max() < 1e-15);
    }
}
