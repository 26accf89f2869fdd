//! Each family's solver as DAG nodes, the runtime's `closed_form` geometry on symbols:
//! the target's entries are variables, the axes at q = 0 constants. Every function
//! returns the candidates, each with the conditions under which it exists.

use denavit_runtime::closed_form::Shoulder;
use denavit_runtime::JointKind;

use super::held::Slot;
use super::subproblems::Root;
use super::sym::{Angle, Sym, M3, V3};
use super::{Axes, Candidate};
use crate::expr::{Id, Var};

/// The target's rotation R_T and position p_T as variables; with a joint held before
/// the first, those of F⁻¹ T: R_Fᵀ R_T and F⁻¹ p_T.
fn target(sym: &mut Sym<'_>, axes: &Axes) -> (M3, V3) {
    let r = [0, 1, 2].map(|row| [0, 1, 2].map(|col| sym.dag.var(Var::Target(row * 4 + col))));
    let p = [0, 1, 2].map(|row| sym.dag.var(Var::Target(row * 4 + 3)));
    match axes.held_in(Slot::First) {
        Some(f) => {
            let r_f = f.rotation(sym);
            (sym.mat_mul(&super::sym::transpose(&r_f), &r), f.apply(sym, &p, true))
        }
        None => (r, p),
    }
}

/// m R_F for the held joint at `slot`, else m.
fn held_rotation(sym: &mut Sym<'_>, axes: &Axes, slot: Slot, m: M3) -> M3 {
    match axes.held_in(slot) {
        Some(f) => {
            let r_f = f.rotation(sym);
            sym.mat_mul(&m, &r_f)
        }
        None => m,
    }
}

/// F x for the held joint at `slot` (F⁻¹ x when `inverse`), else x.
fn held_at(sym: &mut Sym<'_>, axes: &Axes, slot: Slot, x: V3, inverse: bool) -> V3 {
    axes.held_in(slot).map_or(x, |f| f.apply(sym, &x, inverse))
}

/// E = T K(0)⁻¹ = (R_E, t_E) with R_E = R_T R_0ᵀ, t_E = p_T − R_E p_0: R_E and the map
/// x ↦ E x = p_T + R_E (x − p_0), so that a point at the tool (x = p_0) costs nothing.
struct Pose {
    r_e: M3,
    p_t: V3,
    p0: [f64; 3],
}

impl Pose {
    fn new(sym: &mut Sym<'_>, axes: &Axes) -> Self {
        let (r_t, p_t) = target(sym, axes);
        let r0t = axes.home_r.map(|row| row.map(|x| sym.k(x)));
        let r0t = super::sym::transpose(&r0t);
        Self { r_e: sym.mat_mul(&r_t, &r0t), p_t, p0: axes.home_p }
    }

    /// E x for a constant point x.
    fn point(&self, sym: &mut Sym<'_>, x: &[f64; 3]) -> V3 {
        let rel = sym.vec(sub3(x, &self.p0));
        let turned = sym.mat_vec(&self.r_e, &rel);
        sym.add(&self.p_t, &turned)
    }

    /// E x for a point x of nodes.
    fn point_of(&self, sym: &mut Sym<'_>, x: &V3) -> V3 {
        let p0 = sym.vec(self.p0);
        let rel = sym.sub(x, &p0);
        let turned = sym.mat_vec(&self.r_e, &rel);
        sym.add(&self.p_t, &turned)
    }
}

fn candidate(q: Vec<Id>, valid: Vec<Id>, cs: Vec<Option<[Id; 2]>>) -> Candidate {
    Candidate { q, valid, cs, turned: None }
}

/// (cos, sin) of a revolute joint's angle.
fn cs(a: &Angle) -> Option<[Id; 2]> {
    Some([a.c, a.s])
}

/// The sign s_i = h_i · h = ±1 of an axis parallel to h.
fn sign(h: &[f64; 3], hi: &[f64; 3]) -> f64 {
    if h.iter().zip(hi).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
        -1.0
    } else {
        1.0
    }
}

/// A unit vector normal to the unit vector h (as the runtime's `normal_to`).
fn normal_to(h: &[f64; 3]) -> [f64; 3] {
    let x = if h[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
    let d: f64 = h.iter().zip(&x).map(|(a, b)| a * b).sum();
    let v = [x[0] - d * h[0], x[1] - d * h[1], x[2] - d * h[2]];
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / n)
}

fn cross3(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn sub3(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Planar 2R/3R and the SCARA: φ about h, then the 2R problem in the plane normal to h
/// (the lecture's geometric method).
pub(crate) fn planar(sym: &mut Sym<'_>, axes: &Axes, h: &[f64; 3], revolute: &[usize], prismatic: Option<usize>) -> Vec<Candidate> {
    let (r_t, p_t) = target(sym, axes);
    let hv = sym.vec(*h);
    let (i1, i2) = (revolute[0], revolute[1]);
    let last = revolute.get(2).copied();
    let x = normal_to(h);
    let r0x = {
        let m = axes.home_r;
        [0, 1, 2].map(|r| m[r][0] * x[0] + m[r][1] * x[1] + m[r][2] * x[2])
    };
    let (r0x, xv) = (sym.vec(r0x), sym.vec(x));
    let rx = sym.mat_vec(&r_t, &xv);
    let phi = sym.sp1(h, &r0x, &rx);
    let (mut point0, mut point) = (sym.vec(axes.home_p), p_t);
    if let Some(l) = last {
        point0 = sym.vec(axes.c[l]);
        let arm = sym.vec(sub3(&axes.home_p, &axes.c[l]));
        let r = sym.rotation(h, &phi);
        let turned = sym.mat_vec(&r, &arm);
        point = sym.sub(&p_t, &turned);
    }
    let mut q_p = None;
    if let Some(k) = prismatic {
        let hk: f64 = h.iter().zip(&axes.h[k]).map(|(a, b)| a * b).sum();
        let along = sym.sub(&point, &point0);
        let num = sym.dot(&hv, &along);
        let inv = sym.k(1.0 / hk);
        let qp = sym.dag.mul(num, inv);
        let hkv = sym.vec(axes.h[k]);
        let shift = sym.scale(&hkv, qp);
        point0 = sym.add(&point0, &shift);
        q_p = Some((k, qp));
    }
    let (c1, c2) = (sym.vec(axes.c[i1]), sym.vec(axes.c[i2]));
    let to_point = sym.sub(&point, &c1);
    let reach = sym.normal_part(&hv, &to_point);
    let reach2 = sym.dot(&reach, &reach);
    let rel0 = sym.sub(&point0, &c2);
    let arm = sym.normal_part(&hv, &rel0);
    let base = sym.vec(sub3(&axes.c[i1], &axes.c[i2]));
    let base = sym.normal_part(&hv, &base);
    let mut out = Vec::new();
    for root in sym.sp3(&axes.h[i2], &arm, &base, reach2) {
        let q2 = root.angle;
        let moved = sym.turn_point(&axes.h[i2], &q2, &point0, &c2);
        let from = sym.sub(&moved, &c1);
        let q1 = sym.sp1(&axes.h[i1], &from, &to_point);
        let n = axes.h.len();
        let mut q = vec![sym.k(0.0); n];
        let mut cos_sin = vec![None; n];
        let (one, zero) = (sym.k(1.0), sym.k(0.0));
        for i in (0..n).filter(|&i| axes.kind[i] == JointKind::Revolute) {
            cos_sin[i] = Some([one, zero]);
        }
        (q[i1], q[i2], cos_sin[i1], cos_sin[i2]) = (q1.theta, q2.theta, cs(&q1), cs(&q2));
        if let Some(l) = last {
            let (s1, s2, sl) = (sign(h, &axes.h[i1]), sign(h, &axes.h[i2]), sign(h, &axes.h[l]));
            let (k1, k2, kl) = (sym.k(s1), sym.k(s2), sym.k(sl));
            let (a, b) = (sym.dag.mul(k1, q1.theta), sym.dag.mul(k2, q2.theta));
            let rest = sym.dag.sub(phi.theta, a);
            let rest = sym.dag.sub(rest, b);
            q[l] = sym.dag.mul(kl, rest);
            cos_sin[l] = Some(sym.signed_sum(sl, &[(1.0, phi), (-s1, q1), (-s2, q2)]));
        }
        if let Some((k, qp)) = q_p {
            q[k] = qp;
        }
        out.push(candidate(q, root.valid, cos_sin));
    }
    out
}

/// The wrist R_4 R_5 R_6 = R_r: q5 by subproblem 4 (the flip), q4 and q6 by
/// subproblem 1; at the wrist singularity q4 = 0.
fn wrist(sym: &mut Sym<'_>, axes: &Axes, r_r: &M3) -> Vec<(Root, Angle, Angle)> {
    let h = &axes.h;
    let h6 = sym.vec(h[5]);
    let t6 = sym.mat_vec(r_r, &h6);
    let v = normal_to_axis(&h[5], &h[4]);
    let vv = sym.vec(v);
    let rv = sym.mat_vec(r_r, &vv);
    let mut out = Vec::new();
    for root in sym.turns_to_angle(&h[3], &h[4], &h[5], &t6) {
        let r5 = sym.rotation(&h[4], &root.angle);
        let r5h6 = sym.mat_vec(&r5, &h6);
        let q4 = sym.sp1(&h[3], &r5h6, &t6);
        let r4 = sym.rotation(&h[3], &q4);
        let r45 = sym.mat_mul(&r4, &r5);
        let back = sym.tr_vec(&r45, &rv);
        let q6 = sym.sp1(&h[5], &vv, &back);
        out.push((root, q4, q6));
    }
    out
}

/// The unit part of `b` normal to the unit `a`.
fn normal_to_axis(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    let d: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let v = [b[0] - d * a[0], b[1] - d * a[1], b[2] - d * a[2]];
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 0.0 {
        v.map(|x| x / n)
    } else {
        [0.0; 3]
    }
}

/// 6 joints with a spherical wrist: kinematic decoupling.
pub(crate) fn spherical_wrist(sym: &mut Sym<'_>, axes: &Axes, w: &[f64; 3], shoulder: &Shoulder<f64>) -> Vec<Candidate> {
    let (h, c) = (&axes.h, &axes.c);
    let pose = Pose::new(sym, axes);
    let r_e = pose.r_e;
    let wv = sym.vec(*w);
    let p_w = pose.point(sym, w);
    let pos_tol = sym.tol(axes.scale * axes.scale);
    // (q1, q2, q3) with their conditions.
    let mut arm: Vec<([Angle; 3], Vec<Id>)> = Vec::new();
    match shoulder {
        Shoulder::Meet(o) => {
            let o = [o.x, o.y, o.z];
            let ov = sym.vec(o);
            let to_w = sym.sub(&p_w, &ov);
            let delta2 = sym.dot(&to_w, &to_w);
            // |F Δ_3 w − o| = |Δ_3 w − F⁻¹ o| for F after the shoulder, |Δ_3 F w − o| for
            // F after the elbow: the elbow's subproblem with these points.
            let (w_f, o_f) = (held_at(sym, axes, Slot::AfterElbow, wv, false), held_at(sym, axes, Slot::AfterShoulder, ov, true));
            let q3s: Vec<(Angle, Vec<Id>)> = if axes.kind[2] == JointKind::Revolute {
                let c3 = sym.vec(c[2]);
                let (p, q) = (sym.sub(&w_f, &c3), sym.sub(&o_f, &c3));
                sym.sp3(&h[2], &p, &q, delta2).into_iter().map(|r| (r.angle, r.valid)).collect()
            } else {
                prismatic_elbow(sym, &h[2], &sub3(w, &o), delta2)
            };
            for (q3, valid3) in q3s {
                let w3 = match axes.kind[2] {
                    JointKind::Revolute => {
                        let c3 = sym.vec(c[2]);
                        sym.turn_point(&h[2], &q3, &w_f, &c3)
                    }
                    JointKind::Prismatic => {
                        let h3 = sym.vec(h[2]);
                        let along = sym.scale(&h3, q3.theta);
                        sym.add(&wv, &along)
                    }
                };
                let w3 = held_at(sym, axes, Slot::AfterShoulder, w3, false);
                let from = sym.sub(&w3, &ov);
                for (q1, q2) in sym.sp2(&h[0], &h[1], &from, &to_w, pos_tol) {
                    let valid = [valid3.clone(), q1.valid].concat();
                    arm.push(([q1.angle, q2, q3], valid));
                }
            }
        }
        Shoulder::Parallel => {
            let (c1, c2, c3) = (sym.vec(c[0]), sym.vec(c[1]), sym.vec(c[2]));
            let from1 = sym.sub(&p_w, &c1);
            let h2 = sym.vec(h[1]);
            let d = h[1].iter().zip(&sub3(w, &c[0])).map(|(a, b)| a * b).sum::<f64>();
            let d = sym.k(d);
            for r1 in sym.sp4(&h[0], &h2, &from1, d) {
                let p1 = sym.unturn_point(&h[0], &r1.angle, &p_w, &c1);
                let to_p1 = sym.sub(&p1, &c2);
                let delta2 = sym.dot(&to_p1, &to_p1);
                let (p, q) = (sym.vec(sub3(w, &c[2])), sym.vec(sub3(&c[1], &c[2])));
                for r3 in sym.sp3(&h[2], &p, &q, delta2) {
                    let w3 = sym.turn_point(&h[2], &r3.angle, &wv, &c3);
                    let from2 = sym.sub(&w3, &c2);
                    let q2 = sym.sp1(&h[1], &from2, &to_p1);
                    arm.push(([r1.angle, q2, r3.angle], [r1.valid.clone(), r3.valid].concat()));
                }
            }
        }
    }
    let mut out = Vec::new();
    for ([q1, q2, q3], valid) in arm {
        let (r1, r2) = (sym.rotation(&h[0], &q1), sym.rotation(&h[1], &q2));
        let mut r123 = sym.mat_mul(&r1, &r2);
        r123 = held_rotation(sym, axes, Slot::AfterShoulder, r123);
        if axes.kind[2] == JointKind::Revolute {
            let r3 = sym.rotation(&h[2], &q3);
            r123 = sym.mat_mul(&r123, &r3);
        }
        r123 = held_rotation(sym, axes, Slot::AfterElbow, r123);
        let r_r = sym.mat_mul(&super::sym::transpose(&r123), &r_e);
        let cs3 = (axes.kind[2] == JointKind::Revolute).then_some([q3.c, q3.s]);
        for (r5, q4, q6) in wrist(sym, axes, &r_r) {
            let q = vec![q1.theta, q2.theta, q3.theta, q4.theta, r5.angle.theta, q6.theta];
            let cos_sin = vec![cs(&q1), cs(&q2), cs3, cs(&q4), cs(&r5.angle), cs(&q6)];
            out.push(candidate(q, [valid.clone(), r5.valid].concat(), cos_sin));
        }
    }
    out
}

/// A prismatic joint 3 along the unit h: |v + q3 h|² = δ² with v = w − o, i.e.
/// q3 = −b ± √(b² − |v|² + δ²), b = h · v.
fn prismatic_elbow(sym: &mut Sym<'_>, h: &[f64; 3], v: &[f64; 3], delta2: Id) -> Vec<(Angle, Vec<Id>)> {
    let b: f64 = h.iter().zip(v).map(|(x, y)| x * y).sum();
    let vv: f64 = v.iter().map(|x| x * x).sum();
    let k = sym.k(b * b - vv);
    let x = sym.dag.add(k, delta2);
    let vk = sym.k(vv);
    let size = sym.dag.add(vk, delta2);
    let (valid, root) = sym.root(x, size);
    let mb = sym.k(-b);
    let zero = sym.k(0.0);
    [sym.dag.add(mb, root), sym.dag.sub(mb, root)]
        .into_iter()
        .map(|q3| (Angle { theta: q3, c: zero, s: zero }, vec![valid]))
        .collect()
}

/// One elbow of three parallel axes 2 ∥ 3 ∥ 4: q3's root, q2, and q4 with its cosine
/// and sine.
struct Elbow {
    r3: Root,
    q2: Angle,
    q4: Id,
    cs4: [Id; 2],
}

/// Axes 2 ∥ 3 ∥ 4 (along h_2) turning c_4 to F c_4 = `f_c4` with R_2 R_3 R_4 = R(h_2, θ):
/// |Δ_3 c_4 − c_2| = |F c_4 − c_2| gives q3 (subproblem 3, the two elbows), q2 follows
/// (subproblem 1) and q4 = s_4 (θ − s_2 q2 − s_3 q3).
fn parallel_elbow(sym: &mut Sym<'_>, axes: &Axes, theta: Angle, f_c4: &V3) -> Vec<Elbow> {
    let (h, c) = (&axes.h, &axes.c);
    let axis = h[1];
    let (c2, c3, c4) = (sym.vec(c[1]), sym.vec(c[2]), sym.vec(c[3]));
    let to_f = sym.sub(f_c4, &c2);
    let delta2 = sym.dot(&to_f, &to_f);
    let (p, q) = (sym.vec(sub3(&c[3], &c[2])), sym.vec(sub3(&c[1], &c[2])));
    let (s2, s3, s4) = (sign(&axis, &h[1]), sign(&axis, &h[2]), sign(&axis, &h[3]));
    let mut out = Vec::new();
    for r3 in sym.sp3(&h[2], &p, &q, delta2) {
        let q3 = r3.angle;
        let moved = sym.turn_point(&h[2], &q3, &c4, &c3);
        let from2 = sym.sub(&moved, &c2);
        let q2 = sym.sp1(&h[1], &from2, &to_f);
        let (k2, k3, k4) = (sym.k(s2), sym.k(s3), sym.k(s4));
        let (a, b) = (sym.dag.mul(k2, q2.theta), sym.dag.mul(k3, q3.theta));
        let rest = sym.dag.sub(theta.theta, a);
        let rest = sym.dag.sub(rest, b);
        let q4 = sym.dag.mul(k4, rest);
        let cs4 = sym.signed_sum(s4, &[(1.0, theta), (-s2, q2), (-s3, q3)]);
        out.push(Elbow { r3, q2, q4, cs4 });
    }
    out
}

/// 6R with axes 2 ∥ 3 ∥ 4 and axes 5, 6 meeting in p_56 (the UR family).
pub(crate) fn three_parallel(sym: &mut Sym<'_>, axes: &Axes, p56: &[f64; 3]) -> Vec<Candidate> {
    let (h, c) = (&axes.h, &axes.c);
    let axis = h[1];
    let pose = Pose::new(sym, axes);
    let r_e = pose.r_e;
    let t = pose.point(sym, p56);
    let cv = c.iter().map(|ci| sym.vec(*ci)).collect::<Vec<_>>();
    let av = sym.vec(axis);
    let from1 = sym.sub(&t, &cv[0]);
    let d1 = sym.k(axis.iter().zip(&sub3(p56, &c[0])).map(|(a, b)| a * b).sum());
    let x = normal_to(&axis);
    let xv = sym.vec(x);
    let h6 = sym.vec(h[5]);
    let mut out = Vec::new();
    for r1 in sym.sp4(&h[0], &av, &from1, d1) {
        let q1 = r1.angle;
        let rot1 = sym.rotation(&h[0], &q1);
        let r1e = sym.mat_mul(&super::sym::transpose(&rot1), &r_e);
        let u = sym.mat_vec(&r1e, &h6);
        for r5 in sym.turns_to_angle(&axis, &h[4], &h[5], &u) {
            let q5 = r5.angle;
            let rot5 = sym.rotation(&h[4], &q5);
            let a1 = sym.tr_vec(&r1e, &av);
            let a5 = sym.tr_vec(&rot5, &av);
            let q6 = sym.sp1(&h[5], &a1, &a5);
            let rot6 = sym.rotation(&h[5], &q6);
            let r56 = sym.mat_mul(&rot5, &rot6);
            let m = sym.mat_mul(&r1e, &super::sym::transpose(&r56));
            let mx = sym.mat_vec(&m, &xv);
            let theta = sym.sp1(&axis, &xv, &mx);
            // F c_4 = Δ_1⁻¹ E (Δ_5 Δ_6)⁻¹ c_4.
            let d5_inv = sym.unturn_point(&h[4], &q5, &cv[3], &cv[4]);
            let d56_inv = sym.unturn_point(&h[5], &q6, &d5_inv, &cv[5]);
            let e_c4 = pose.point_of(sym, &d56_inv);
            let f_c4 = sym.unturn_point(&h[0], &q1, &e_c4, &cv[0]);
            for Elbow { r3, q2, q4, cs4 } in parallel_elbow(sym, axes, theta, &f_c4) {
                let q3 = r3.angle;
                let valid = [r1.valid.clone(), r5.valid.clone(), r3.valid].concat();
                let cos_sin = vec![cs(&q1), cs(&q2), cs(&q3), Some(cs4), cs(&q5), cs(&q6)];
                out.push(candidate(vec![q1.theta, q2.theta, q3.theta, q4, q5.theta, q6.theta], valid, cos_sin));
            }
        }
    }
    out
}

/// 5R pan, pitch axes 2 ∥ 3 ∥ 4, roll axis 5 normal to them (the SO-100 class), as the
/// runtime's `pan_pitch_roll.rs`: q1 from the foot w of the tool point on axis 5 (from the
/// roll axis with w on axis 1), the target turned into the arm's reach about w (T_c, each
/// candidate's own target), the pitch θ and q5 by subproblem 1, the elbow by subproblem 3.
pub(crate) fn pan_pitch_roll(sym: &mut Sym<'_>, axes: &Axes, w: &[f64; 3], through_axis_1: bool, calibrated: bool) -> Vec<Candidate> {
    let (h, c) = (&axes.h, &axes.c);
    let axis = h[1];
    let dot = |x: &[f64; 3], y: &[f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
    let pose = Pose::new(sym, axes);
    let r_e = pose.r_e;
    let w_t = pose.point(sym, w);
    let (h1, h5) = (sym.vec(h[0]), sym.vec(h[4]));
    let a_t = sym.mat_vec(&r_e, &h5);
    let cv = c.iter().map(|ci| sym.vec(*ci)).collect::<Vec<_>>();
    let from1 = sym.sub(&w_t, &cv[0]);
    // w_T on axis 1 (within min(1000 ε, 1e-6) of the arm's size): the roll axis instead;
    // for a calibrated table's nominal, within `eps` of it, the pans of both (the
    // runtime's `pan_pitch_roll::solve`).
    let n1 = sym.normal_part(&h1, &from1);
    let nn = sym.dot(&n1, &n1);
    let beyond = |sym: &mut Sym<'_>, var: Var| {
        let eps = sym.dag.var(var);
        let size = sym.k(axes.scale);
        let e = sym.dag.mul(eps, size);
        let ee = sym.dag.mul(e, e);
        sym.dag.sub(nn, ee)
    };
    let off = beyond(sym, Var::AxisEps);
    let (d_point, d_axis) = (sym.k(dot(&axis, &sub3(w, &c[0]))), sym.k(dot(&axis, &h[4])));
    let groups = if calibrated {
        let near = beyond(sym, Var::Eps);
        let near = sym.dag.neg(near);
        vec![(from1, d_point, Some(off)), (a_t, d_axis, Some(near))]
    } else {
        let x = [0, 1, 2].map(|i| sym.dag.select(off, from1[i], a_t[i]));
        vec![(x, sym.dag.select(off, d_point, d_axis), None)]
    };
    let mut out = Vec::new();
    for (x, d, condition) in groups {
        let pan = Pan { axes, w, through_axis_1, w_t: &w_t, a_t: &a_t, r_e: &r_e, condition };
        out.extend(pans(sym, &pan, &x, d));
    }
    out
}

/// What the pans of one subproblem 4 of [`pan_pitch_roll`] share: w_T, a_T, R_E, and the
/// condition under which its x is the one the pan comes from.
struct Pan<'a> {
    axes: &'a Axes,
    w: &'a [f64; 3],
    through_axis_1: bool,
    w_t: &'a V3,
    a_t: &'a V3,
    r_e: &'a M3,
    condition: Option<Id>,
}

/// The candidates of the pans h_2 · R_1ᵀ x = d: θ, q5 and the elbow of each.
fn pans(sym: &mut Sym<'_>, pan: &Pan<'_>, x: &V3, d: Id) -> Vec<Candidate> {
    let Pan { axes, w, through_axis_1, w_t, a_t, r_e, condition } = *pan;
    let (h, c) = (&axes.h, &axes.c);
    let axis = h[1];
    let dot = |x: &[f64; 3], y: &[f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
    let (av, h5) = (sym.vec(axis), sym.vec(h[4]));
    let cv = c.iter().map(|ci| sym.vec(*ci)).collect::<Vec<_>>();
    let (r_e, w_t, a_t) = (*r_e, *w_t, *a_t);
    let mut out = Vec::new();
    // With the plane beside axis 1, the pan whose plane needs the least rotation to hold
    // a_T: each root's condition, that its (a_T · n)² is at most the other's.
    let mut roots = sym.sp4(&h[0], &av, x, d);
    if let Some(condition) = condition {
        roots.iter_mut().for_each(|r| r.valid.push(condition));
    }
    let pans = roots.map(|r1| {
        let rot1 = sym.rotation(&h[0], &r1.angle);
        let n = sym.mat_vec(&rot1, &av);
        let an = sym.dot(&a_t, &n);
        (r1, rot1, n, sym.dag.mul(an, an))
    });
    let tilts = [pans[0].3, pans[1].3];
    // (q1 with its conditions, θ, q5, a_c) of the first pan, by subproblems.
    let mut first: Option<(Root, Angle, Angle, V3)> = None;
    for (i, (mut r1, rot1, n, tilt)) in pans.into_iter().enumerate() {
        if !through_axis_1 {
            r1.valid.push(sym.dag.sub(tilts[1 - i], tilt));
        }
        // One plane through axis 1: one tilt.
        let tilt = if through_axis_1 { tilts[0] } else { tilt };
        let (r1, theta, q5, a_c) = match &first {
            // Through axis 1 the second pan is the first turned by π: R(h_1, π) reflects
            // R_1ᵀ a_c across h_1 in the plane normal to h, so θ' = 2γ − θ (γ the angle
            // from h_5 to h_1 about h), and R_1' R(h, θ') = R_1 R(h, θ) R(h_5, π), so
            // q5' = q5 + π (the same a_c and C).
            Some((r1, theta, q5, a_c)) if through_axis_1 => {
                let gamma = {
                    let (x, y) = (dot(&h[4], &h[0]), dot(&axis, &cross3(&h[4], &h[0])));
                    2.0 * y.atan2(x)
                };
                let (cg, sg) = (sym.k(gamma.cos()), sym.k(gamma.sin()));
                let (a, b) = (sym.dag.mul(cg, theta.c), sym.dag.mul(sg, theta.s));
                let c = sym.dag.add(a, b);
                let (a, b) = (sym.dag.mul(sg, theta.c), sym.dag.mul(cg, theta.s));
                let s = sym.dag.sub(a, b);
                let g = sym.k(gamma);
                let theta2 = Angle { theta: sym.dag.sub(g, theta.theta), c, s };
                let pi = sym.k(std::f64::consts::PI);
                let half_turn = |sym: &mut Sym<'_>, x: &Angle| Angle { theta: sym.dag.add(x.theta, pi), c: sym.dag.neg(x.c), s: sym.dag.neg(x.s) };
                let q1 = half_turn(sym, &r1.angle);
                (Root { angle: q1, valid: r1.valid.clone() }, theta2, half_turn(sym, q5), *a_c)
            }
            _ => {
                let (a_c, e_h) = corrected_roll_axis(sym, &a_t, &n, &rot1, &h5, &r_e, &av);
                let back = sym.tr_vec(&rot1, &a_c);
                let theta = sym.sp1(&axis, &h5, &back);
                let r_theta = sym.rotation(&axis, &theta);
                let e_h = sym.tr_vec(&rot1, &e_h);
                let e_h = sym.tr_vec(&r_theta, &e_h);
                let q5 = sym.sp1(&h[4], &av, &e_h);
                first = Some((r1.clone(), theta, q5, a_c));
                (r1, theta, q5, a_c)
            }
        };
        let q1 = r1.angle;
        let r_theta = sym.rotation(&axis, &theta);
        // F c_4 = Δ_1⁻¹ w_T − R(h, θ) (w − c_4).
        let p1 = sym.unturn_point(&h[0], &q1, &w_t, &cv[0]);
        let wc4 = sym.vec(sub3(w, &c[3]));
        let turned = sym.mat_vec(&r_theta, &wc4);
        let f_c4 = sym.sub(&p1, &turned);
        for Elbow { r3, q2, q4, cs4 } in parallel_elbow(sym, axes, theta, &f_c4) {
            let q3 = r3.angle;
            let valid = [r1.valid.clone(), r3.valid].concat();
            let cos_sin = vec![cs(&q1), cs(&q2), cs(&q3), Some(cs4), cs(&q5)];
            let mut cand = candidate(vec![q1.theta, q2.theta, q3.theta, q4, q5.theta], valid, cos_sin);
            let turned = [w_t, a_t, a_c];
            cand.turned = Some((core::array::from_fn(|i| turned[i / 3][i % 3]), tilt));
            out.push(cand);
        }
    }
    out
}

/// a_c, the unit part of a_T in the arm's plane (normal to n; R_1 h_5 when a_T ∥ n), and
/// C R_E h with C the least rotation taking a_T to a_c: C x = x + v × x + v × (v × x) /
/// (1 + a_T · a_c), v = a_T × a_c (the runtime's `turned_into_reach`).
fn corrected_roll_axis(sym: &mut Sym<'_>, a_t: &V3, n: &V3, rot1: &M3, h5: &V3, r_e: &M3, h: &V3) -> (V3, V3) {
    let one = sym.k(1.0);
    let a_in = sym.normal_part(n, a_t);
    let len2 = sym.dot(&a_in, &a_in);
    let flat = {
        let eps = sym.dag.var(Var::AxisEps);
        let ee = sym.dag.mul(eps, eps);
        sym.dag.sub(len2, ee)
    };
    let len = sym.dag.sqrt(len2);
    let inv = sym.dag.div(one, len);
    let unit = sym.scale(&a_in, inv);
    let r1h5 = sym.mat_vec(rot1, h5);
    let a_c = [0, 1, 2].map(|i| sym.dag.select(flat, unit[i], r1h5[i]));
    let v = sym.cross(a_t, &a_c);
    let cos = sym.dot(a_t, &a_c);
    let den = sym.dag.add(one, cos);
    let k = sym.dag.div(one, den);
    let x = sym.mat_vec(r_e, h);
    let vx = sym.cross(&v, &x);
    let vvx = sym.cross(&v, &vx);
    let vvx = sym.scale(&vvx, k);
    let moved = sym.add(&x, &vx);
    (a_c, sym.add(&moved, &vvx))
}
