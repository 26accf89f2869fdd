//! 6R arms with three parallel axes 2 ∥ 3 ∥ 4 (along h) and axes 5, 6 meeting in a
//! point p_56 (the UR family), by subproblems as IK-Geo decomposes them.
//!
//! With E = T K(0)⁻¹ = Δ_1 ⋯ Δ_6: Δ_5, Δ_6 fix p_56, and Δ_2 Δ_3 Δ_4 keep the
//! component along h, so
//! - h · (Δ_1⁻¹ E p_56) = h · p_56 gives q_1 ([`sp4`], up to 2: shoulder left/right);
//! - R_2 R_3 R_4 = R(h, θ) with θ = Σ s_i q_i (s_i = h_i · h = ±1), so
//!   h · (R_5 h_6) = h · (R_1ᵀ R_E h_6) gives q_5 (up to 2: the wrist flip; by the
//!   chord near the wrist singularity, as for the spherical wrist);
//! - h · (R_5 R_6 x) = h · (R_1ᵀ R_E x) for every x: R_6 (R_E ᵀ R_1 h) = R_5ᵀ h gives
//!   q_6 ([`sp1`]; free at the wrist singularity R_5ᵀ h ∥ h_6: 0 is taken);
//! - θ from R(h, θ) = R_1ᵀ R_E R_6ᵀ R_5ᵀ ([`sp1`]);
//! - F = Δ_1⁻¹ E (Δ_5 Δ_6)⁻¹ = Δ_2 Δ_3 Δ_4 moves c_4 (on axis 4) as Δ_2 Δ_3 does: a 2R
//!   problem, |Δ_3 c_4 − c_2| = |F c_4 − c_2| gives q_3 ([`sp3`], up to 2: the elbow),
//!   q_2 follows ([`sp1`]), and q_4 = s_4 (θ − s_2 q_2 − s_3 q_3).
//!
//! Up to 2 × 2 × 2 = 8 solutions.
use nalgebra::{Matrix3, RealField, SVector, Vector3};

use super::family::Geometry;
use super::planar::normal_to;
use super::solutions::Candidates;
use super::subproblems::{rotation, sp1, sp3, sp4};
use super::wrist::turns_to_angle;

/// (q_2, q_3, q_4) of axes 2 ∥ 3 ∥ 4 (along h_2) turning c_4 to F c_4 = `f_c4` with
/// R_2 R_3 R_4 = R(h_2, θ): |Δ_3 c_4 − c_2| = |F c_4 − c_2| gives q_3 ([`sp3`], the
/// elbows), q_2 follows ([`sp1`]), q_4 = s_4 (θ − s_2 q_2 − s_3 q_3). Up to 2.
pub(crate) fn elbow<T: RealField + Copy, const N: usize>(g: &Geometry<T, N>, theta: T, f_c4: &Vector3<T>, eps: T) -> heapless::Vec<[T; 3], 2> {
    let (h, c) = (&g.h, &g.c);
    let sign = |i: usize| if h[i].dot(&h[1]) < T::zero() { -T::one() } else { T::one() };
    let mut out = heapless::Vec::new();
    for &q3 in &sp3(&h[2], &(c[3] - c[2]), &(c[1] - c[2]), (f_c4 - c[1]).norm(), eps) {
        let moved = rotation(&h[2], q3) * (c[3] - c[2]) + c[2];
        let q2 = sp1(&h[1], &(moved - c[1]), &(f_c4 - c[1]), eps);
        let _ = out.push([q2, q3, sign(3) * (theta - sign(1) * q2 - sign(2) * q3)]);
    }
    out
}

/// Every candidate for the pose (R_E, t_E) = T K(0)⁻¹.
pub(crate) fn solve<T: RealField + Copy, const N: usize>(
    g: &Geometry<T, N>,
    p56: &Vector3<T>,
    r_e: &Matrix3<T>,
    t_e: &Vector3<T>,
    eps: T,
    out: &mut Candidates<T, N>,
) {
    let (h, c) = (&g.h, &g.c);
    let axis = h[1];
    let t = r_e * p56 + t_e;
    let x = normal_to(&axis);
    for &q1 in &sp4(&h[0], &axis, &(t - c[0]), axis.dot(&(p56 - c[0])), eps) {
        let r1 = rotation(&h[0], q1);
        let r1e = r1.transpose() * r_e;
        for &q5 in &turns_to_angle(&axis, &h[4], &h[5], &(r1e * h[5]), g.tol, eps) {
            let r5 = rotation(&h[4], q5);
            let q6 = sp1(&h[5], &(r1e.transpose() * axis), &(r5.transpose() * axis), eps);
            let r56 = r5 * rotation(&h[5], q6);
            let theta = sp1(&axis, &x, &(r1e * r56.transpose() * x), eps);
            // F c_4 = Δ_1⁻¹ E (Δ_5 Δ_6)⁻¹ c_4, Δ_k(x) = R_k (x − c_k) + c_k.
            let d5_inv = r5.transpose() * (c[3] - c[4]) + c[4];
            let d56_inv = rotation(&h[5], q6).transpose() * (d5_inv - c[5]) + c[5];
            let e_c4 = r_e * d56_inv + t_e;
            let f_c4 = r1.transpose() * (e_c4 - c[0]) + c[0];
            for [q2, q3, q4] in elbow(g, theta, &f_c4, eps) {
                let mut q = SVector::<T, N>::zeros();
                for (k, v) in [q1, q2, q3, q4, q5, q6].into_iter().enumerate() {
                    if let Some(slot) = q.get_mut(k) {
                        *slot = v;
                    }
                }
                let _ = out.push(q);
            }
        }
    }
}
