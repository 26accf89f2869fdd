//! Arms with parallel axes (planar 2R, 3R, the SCARA): the lecture's geometric method,
//! by subproblems on the axes at q = 0 (all along h; s_i = h_i · h = ±1 for an axis
//! flipped by a twist of π).
//!
//! - 3R and SCARA: the angle φ about h that turns K(0)'s rotation into the target's
//!   ([`sp1`] on a vector normal to h, so a target tilted off h is projected) is
//!   Σ s_i q_i over the revolute joints. With R_φ = R(h, φ) and the last revolute joint
//!   l on the line (c_l, h), the point c_l goes to p_l = p − R_φ (p_0 − c_l), p and p_0
//!   the tool point of the target and of K(0). A prismatic joint along h (it commutes
//!   with every Δ_i) gives q_p = h · (p_l − c_l) / (h · h_p).
//! - 2R (p_l = p, c_l = p_0): the point p_l is placed by the first two revolute joints:
//!   |Δ_2 p_l' − c_1| = |p_l − c_1| in the plane normal to h gives q_2 ([`sp3`], the two
//!   elbows; the stretched elbow is the merged double root), q_1 follows ([`sp1`]);
//!   then q_l = s_l (φ − s_1 q_1 − s_2 q_2).
use nalgebra::{Matrix3, RealField, SVector, Vector3};

use super::family::Geometry;
use super::solutions::Candidates;
use super::subproblems::{normal_part, rotation, sp1, sp3};

/// A unit vector normal to the unit vector h.
pub(crate) fn normal_to<T: RealField + Copy>(h: &Vector3<T>) -> Vector3<T> {
    let x = if h.x.abs() < nalgebra::convert(0.9) { Vector3::x() } else { Vector3::y() };
    normal_part(h, &x).try_normalize(T::zero()).unwrap_or_else(Vector3::z)
}

/// Every candidate for the target (r, p).
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve<T: RealField + Copy, const N: usize>(
    g: &Geometry<T, N>,
    h: &Vector3<T>,
    revolute: &[usize],
    prismatic: Option<usize>,
    r: &Matrix3<T>,
    p: &Vector3<T>,
    eps: T,
    out: &mut Candidates<T, N>,
) {
    let (Some(&i1), Some(&i2)) = (revolute.first(), revolute.get(1)) else { return };
    let last = revolute.get(2).copied();
    let r0 = g.m.fixed_view::<3, 3>(0, 0).into_owned();
    let p0: Vector3<T> = g.m.fixed_view::<3, 1>(0, 3).into_owned();
    let sign = |i: usize| if g.h[i].dot(h) < T::zero() { -T::one() } else { T::one() };
    let x = normal_to(h);
    let phi = sp1(h, &(r0 * x), &(r * x), eps);
    // The point the first two revolute joints place, at q = 0 and in the target.
    let (mut point0, mut point) = (p0, *p);
    if let Some(l) = last {
        point0 = g.c[l];
        point = p - rotation(h, phi) * (p0 - g.c[l]);
    }
    let mut q_p = T::zero();
    if let Some(k) = prismatic {
        q_p = h.dot(&(point - point0)) / h.dot(&g.h[k]);
        point0 += g.h[k] * q_p;
    }
    // In the plane normal to h: |R_2 (point0 − c_2) − (c_1 − c_2)| = |point − c_1|.
    let (c1, c2) = (g.c[i1], g.c[i2]);
    let reach = normal_part(h, &(point - c1)).norm();
    let (k1, k2) = (g.h[i1], g.h[i2]);
    let arm = normal_part(h, &(point0 - c2));
    for &q2 in &sp3(&k2, &arm, &normal_part(h, &(c1 - c2)), reach, eps) {
        let moved = rotation(&k2, q2) * (point0 - c2) + c2;
        let q1 = sp1(&k1, &(moved - c1), &(point - c1), eps);
        let mut q = SVector::<T, N>::zeros();
        let mut set = |i: usize, v: T| {
            if let Some(slot) = q.get_mut(i) {
                *slot = v;
            }
        };
        set(i1, q1);
        set(i2, q2);
        if let Some(l) = last {
            set(l, sign(l) * (phi - sign(i1) * q1 - sign(i2) * q2));
        }
        if let Some(k) = prismatic {
            set(k, q_p);
        }
        let _ = out.push(q);
    }
}
