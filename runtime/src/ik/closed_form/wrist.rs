//! 6-DoF arms with a spherical wrist, by kinematic decoupling (IK-Geo's decomposition
//! into subproblems).
//!
//! With E = T K(0)⁻¹ = Δ_1 ⋯ Δ_6 and w the wrist centre at q = 0, Δ_4 Δ_5 Δ_6 fix w, so
//! the wrist centre of the target, p_w = E w, depends on q_1, q_2, q_3 only:
//! - axes 1, 2 meet in o: Δ_1, Δ_2 keep distances to o, so |Δ_3 w − o| = |p_w − o|
//!   gives q_3 ([`sp3`], or a quadratic for a prismatic joint 3: up to 2), then
//!   Δ_1 Δ_2 (Δ_3 w) = p_w gives (q_1, q_2) ([`sp2`], up to 2);
//! - axes 2 ∥ 3: Δ_2, Δ_3 keep the component along h_2, so h_2 · (Δ_1⁻¹ p_w) = h_2 · w
//!   gives q_1 ([`sp4`], up to 2), then |Δ_3 w − c_2| = |Δ_1⁻¹ p_w − c_2| gives q_3
//!   ([`sp3`], up to 2) and q_2 follows ([`sp1`]).
//!
//! Then R_4 R_5 R_6 = R_r = (R_1 R_2 R_3)ᵀ R_E, an Euler-angle problem: R_4 R_5 h_6 =
//! R_r h_6 gives (q_4, q_5) (up to 2: the wrist flip; see `wrist_angles`) and q_6
//! follows ([`sp1`]) — up to 4 × 2 = 8 solutions. At the wrist singularity (R_r h_6 ∥ h_4) only
//! q_4 + q_6 is determined: q_4 = 0 is taken. With the wrist centre on axis 1, q_1 is
//! free: 0 is taken (the subproblems return 0 for a free angle).
use nalgebra::{Matrix3, RealField, SVector, Vector3};

use super::family::{Geometry, Shoulder};
use super::solutions::Candidates;
use super::subproblems::{normal_part, on_axis, rotation, sp1, sp2, sp3, sp4, Roots};
use crate::model::table::JointKind;

/// Every candidate for the pose (R_E, t_E) = T K(0)⁻¹; `w` the wrist centre at q = 0.
pub(crate) fn solve<T: RealField + Copy, const N: usize>(
    g: &Geometry<T, N>,
    w: &Vector3<T>,
    shoulder: &Shoulder<T>,
    r_e: &Matrix3<T>,
    t_e: &Vector3<T>,
    eps: T,
    out: &mut Candidates<T, N>,
) {
    let h = &g.h;
    let p_w = r_e * w + t_e;
    let arm = match shoulder {
        Shoulder::Meet(o) => meeting_shoulder(g, w, o, &p_w, eps),
        Shoulder::Parallel => parallel_shoulder(g, w, &p_w, eps),
    };
    let v = normal_part(&h[5], &h[4]).try_normalize(T::zero()).unwrap_or_else(Vector3::zeros);
    for &[q1, q2, q3] in &arm {
        let mut r123 = rotation(&h[0], q1) * rotation(&h[1], q2);
        if g.kind[2] == JointKind::Revolute {
            r123 *= rotation(&h[2], q3);
        }
        let r_r = r123.transpose() * r_e;
        let target6 = r_r * h[5];
        for &(q4, q5) in &wrist_angles(h, &target6, g.tol, eps) {
            let r45 = rotation(&h[3], q4) * rotation(&h[4], q5);
            let q6 = sp1(&h[5], &v, &(r45.transpose() * r_r * v), eps);
            let mut q = SVector::<T, N>::zeros();
            for (k, x) in [q1, q2, q3, q4, q5, q6].into_iter().enumerate() {
                if let Some(slot) = q.get_mut(k) {
                    *slot = x;
                }
            }
            let _ = out.push(q);
        }
    }
}

/// The arm's angles (q_1, q_2, q_3) that put the wrist centre `w` on `p_w` (up to 4).
type Arm<T> = heapless::Vec<[T; 3], 4>;

/// [`Arm`] for axes 1, 2 meeting in `o`: q_3 from |Δ_3 w − o| = |p_w − o|, then
/// (q_1, q_2) by [`sp2`].
fn meeting_shoulder<T: RealField + Copy, const N: usize>(
    g: &Geometry<T, N>,
    w: &Vector3<T>,
    o: &Vector3<T>,
    p_w: &Vector3<T>,
    eps: T,
) -> Arm<T> {
    let (h, c) = (&g.h, &g.c);
    let delta = (p_w - o).norm();
    let q3s = match g.kind[2] {
        JointKind::Revolute => sp3(&h[2], &(w - c[2]), &(o - c[2]), delta, eps),
        JointKind::Prismatic => prismatic_q3(&h[2], &(w - o), delta, eps),
    };
    let mut arm = Arm::new();
    for &q3 in &q3s {
        let w3 = match g.kind[2] {
            JointKind::Revolute => rotation(&h[2], q3) * (w - c[2]) + c[2],
            JointKind::Prismatic => w + h[2] * q3,
        };
        for &(q1, q2) in &sp2(&h[0], &h[1], &(w3 - o), &(p_w - o), eps) {
            let _ = arm.push([q1, q2, q3]);
        }
    }
    arm
}

/// The q_3 of a prismatic joint 3 with |v + q_3 h_3| = δ (v = w − o):
/// q_3² + 2 b q_3 + (|v|² − δ²) = 0, b = h_3 · v (up to 2).
fn prismatic_q3<T: RealField + Copy>(h3: &Vector3<T>, v: &Vector3<T>, delta: T, eps: T) -> Roots<T> {
    let mut q3s = Roots::new();
    let b = h3.dot(v);
    let x = b * b - (v.norm_squared() - delta * delta);
    let tiny = eps * (v.norm_squared() + delta * delta);
    if x > T::zero() {
        let _ = q3s.push(-b + x.sqrt());
        let _ = q3s.push(-b - x.sqrt());
    } else if x >= -tiny {
        let _ = q3s.push(-b);
    }
    q3s
}

/// [`Arm`] for axes 2 ∥ 3: q_1 by [`sp4`] (h_2 · Δ_1⁻¹ p_w = h_2 · w), q_3 by [`sp3`],
/// then q_2 by [`sp1`].
fn parallel_shoulder<T: RealField + Copy, const N: usize>(
    g: &Geometry<T, N>,
    w: &Vector3<T>,
    p_w: &Vector3<T>,
    eps: T,
) -> Arm<T> {
    let (h, c) = (&g.h, &g.c);
    let mut arm = Arm::new();
    for &q1 in &sp4(&h[0], &h[1], &(p_w - c[0]), h[1].dot(&(w - c[0])), eps) {
        let p1 = rotation(&h[0], q1).transpose() * (p_w - c[0]) + c[0];
        for &q3 in &sp3(&h[2], &(w - c[2]), &(c[1] - c[2]), (p1 - c[1]).norm(), eps) {
            let w3 = rotation(&h[2], q3) * (w - c[2]) + c[2];
            let q2 = sp1(&h[1], &(w3 - c[1]), &(p1 - c[1]), eps);
            let _ = arm.push([q1, q2, q3]);
        }
    }
    arm
}

/// (q_4, q_5) with R_4 R_5 h_6 = `target6` (up to 2): q_5 from [`turns_to_angle`] with
/// axis h_4, then q_4 = [`sp1`]; at the wrist singularity (`target6` ∥ h_4 within
/// [`on_axis`]`(eps)`)
/// q_4 = 0.
fn wrist_angles<T: RealField + Copy>(
    h: &[Vector3<T>],
    target6: &Vector3<T>,
    tol: T,
    eps: T,
) -> heapless::Vec<(T, T), 2> {
    let mut out = heapless::Vec::new();
    let (h4, h5, h6) = (&h[3], &h[4], &h[5]);
    let singular = normal_part(h4, target6).norm() <= on_axis(eps);
    for &q5 in &turns_to_angle(h4, h5, h6, target6, tol, eps) {
        let q4 = if singular { T::zero() } else { sp1(h4, &(rotation(h5, q5) * h6), target6, eps) };
        let _ = out.push((q4, q5));
    }
    out
}

/// The θ with ∠(a, R(k, θ) p) = ∠(a, u) (unit vectors), i.e. a · R(k, θ) p = a · u:
/// the angles for which a rotation about `a` can take R(k, θ) p onto u (up to 2).
///
/// When u ∥ a within [`on_axis`]`(eps)` (the singularity: the rotation about a is free): the one θ
/// with R(k, θ) p = u ([`sp1`]). Else, where the circle of p about k passes through
/// r = ±a (every wrist that can be singular: β = ∠(k, p) = ∠(k, r)), θ = θ⁰ ± Δ with
/// θ⁰ the angle taking p to r and sin(Δ/2) sin β = |r − u| / 2 (half the chord: exact
/// near the singularity, where the cosine form a · R p = a · u loses half the digits);
/// other cases use the cosine form ([`sp4`]).
pub(crate) fn turns_to_angle<T: RealField + Copy>(
    a: &Vector3<T>,
    k: &Vector3<T>,
    p: &Vector3<T>,
    u: &Vector3<T>,
    tol: T,
    eps: T,
) -> Roots<T> {
    let mut out = Roots::new();
    if normal_part(a, u).norm() <= on_axis(eps) {
        let _ = out.push(sp1(k, p, u, eps));
        return out;
    }
    let r = if a.dot(u) >= T::zero() { *a } else { -a };
    let cos_beta = k.dot(p);
    if (r.dot(k) - cos_beta).abs() > tol {
        return sp4(k, p, a, a.dot(u), eps);
    }
    let two = T::one() + T::one();
    let sin_beta = k.cross(p).norm();
    let s = (r - u).norm() / (two * sin_beta);
    let q0 = sp1(k, p, &r, eps);
    let c2 = T::one() - s * s;
    if c2 >= -eps && sin_beta > tol {
        let half = s.atan2(c2.max(T::zero()).sqrt());
        let _ = out.push(q0 + two * half);
        let _ = out.push(q0 - two * half);
    }
    out
}
