//! The Paden–Kahan subproblems on DAG nodes, as the runtime's
//! `closed_form::subproblems` solves them numerically, but branch-free: both roots of
//! a square root are always computed, from √max(x, 0), each with the condition
//! `x + tol ≥ 0` under which it exists ([`Root::valid`]). The emitted code tests the
//! conditions; a double root gives two equal candidates, which the acceptance merges.

use super::sym::{Angle, Sym, V3};
use crate::expr::{Id, Var};

/// One root of a subproblem: the angle and the nodes that must be ≥ 0 for it to exist.
#[derive(Clone, Debug)]
pub(crate) struct Root {
    pub(crate) angle: Angle,
    pub(crate) valid: Vec<Id>,
}

impl Sym<'_> {
    /// √max(x, 0) and the condition x + 1000 ε `size` (≥ 0 where the root exists, a
    /// rounding error below 0 of a double root included).
    pub(crate) fn root(&mut self, x: Id, size: Id) -> (Id, Id) {
        let eps = self.dag.var(Var::Eps);
        let slack = self.dag.mul(eps, size);
        let valid = self.dag.add(x, slack);
        let clamped = self.dag.max0(x);
        (valid, self.dag.sqrt(clamped))
    }

    /// The solver's tolerance 1000 ε times `scale`.
    pub(crate) fn tol(&mut self, scale: f64) -> Id {
        let eps = self.dag.var(Var::Eps);
        let k = self.k(scale);
        self.dag.mul(eps, k)
    }

    /// |n|² − e² |v|² for the part n of v normal to an axis, e = min(1000 ε, 1e-6)
    /// ([`Var::AxisEps`]): ≤ 0 when v is on the axis within e.
    fn off_part(&mut self, n: &V3, v: &V3) -> Id {
        let (nn, vv) = (self.dot(n, n), self.dot(v, v));
        let eps = self.dag.var(Var::AxisEps);
        let e2 = self.dag.mul(eps, eps);
        let floor = self.dag.mul(e2, vv);
        self.dag.sub(nn, floor)
    }

    /// [`Sym::off_part`] of v about the unit axis k.
    fn off_axis(&mut self, k: &V3, v: &V3) -> Id {
        let n = self.normal_part(k, v);
        self.off_part(&n, v)
    }

    /// Subproblem 1: θ = atan2(k · (p⊥ × q⊥), p⊥ · q⊥), the angle that turns p about the
    /// unit axis k onto q; 0 when |p⊥| ≤ 1000 ε |p| or |q⊥| ≤ 1000 ε |q| (a vector on the
    /// axis: every θ fits). The normal parts first, so that vectors near the axis keep
    /// their digits.
    pub(crate) fn sp1(&mut self, k: &[f64; 3], p: &V3, q: &V3) -> Angle {
        let kv = self.vec(*k);
        let (pp, qp) = (self.normal_part(&kv, p), self.normal_part(&kv, q));
        let cross = self.cross(&pp, &qp);
        let y = self.dot(&kv, &cross);
        let x = self.dot(&pp, &qp);
        let [a, b] = [(&pp, p), (&qp, q)].map(|(n, v)| self.off_part(n, v));
        self.angle_of(y, x, a, b)
    }

    /// The two roots θ = atan2(B, A) ± atan2(√(ρ² − d²), d) of A cos θ + B sin θ = d,
    /// ρ² = A² + B², existing when ρ² − d² ≥ −1000 ε ρ²: in closed form,
    /// cos θ = (A d ∓ B √x) / ρ², sin θ = (B d ± A √x) / ρ² with x = ρ² − d², so a
    /// constant ρ² costs no `sin_cos` (a varying one: the `sin_cos` of θ). With ρ = 0
    /// (a degenerate table: a link of length 0) every θ fits when d = 0 within
    /// 1000 ε (1 + size)²: θ = 0.
    pub(crate) fn cos_sin_roots(&mut self, a: Id, b: Id, d: Id) -> [Root; 2] {
        let (aa, bb, dd) = (self.dag.mul(a, a), self.dag.mul(b, b), self.dag.mul(d, d));
        let rho2 = self.dag.add(aa, bb);
        // A constant A = ρ cos φ, B = ρ sin φ, ρ² named for the emitted code.
        for (x, name) in [(a, "rho_cos"), (b, "rho_sin"), (rho2, "rho_sq")] {
            if let Some(x) = self.dag.as_const(x) {
                self.dag.name_quantity(x, name);
            }
        }
        if self.dag.as_const(rho2) == Some(0.0) {
            let eps = self.dag.var(Var::Eps);
            let size = self.k((1.0 + self.scale).powi(2));
            self.dag.name_quantity((1.0 + self.scale).powi(2), "one_plus_scale_sq");
            let tol = self.dag.mul(eps, size);
            let tt = self.dag.mul(tol, tol);
            let valid = self.dag.sub(tt, dd);
            let (zero, one) = (self.k(0.0), self.k(1.0));
            let free = Root { angle: Angle { theta: zero, c: one, s: zero }, valid: vec![valid] };
            return [free.clone(), free];
        }
        let x = self.dag.sub(rho2, dd);
        let (valid, sq) = self.root(x, rho2);
        let (ad, bd, asq, bsq) = (self.dag.mul(a, d), self.dag.mul(b, d), self.dag.mul(a, sq), self.dag.mul(b, sq));
        let one = self.k(1.0);
        let constant = self.dag.as_const(rho2).filter(|&r| r > 0.0);
        [1.0, -1.0].map(|sign| {
            let (cn, sn) = if sign > 0.0 {
                (self.dag.sub(ad, bsq), self.dag.add(bd, asq))
            } else {
                (self.dag.add(ad, bsq), self.dag.sub(bd, asq))
            };
            let theta = self.dag.atan2(sn, cn, one, one);
            let angle = match constant {
                Some(r) => {
                    let inv = self.k(1.0 / r);
                    Angle { theta, c: self.dag.mul(cn, inv), s: self.dag.mul(sn, inv) }
                }
                None => self.angle(theta),
            };
            Root { angle, valid: vec![valid] }
        })
    }

    /// Subproblem 4: the θ with h · (R(k, θ) p) = d: (h·p⊥) cos θ + (h·(k × p⊥)) sin θ
    /// = d − (k·p)(k·h).
    pub(crate) fn sp4(&mut self, k: &[f64; 3], p: &V3, h: &V3, d: Id) -> [Root; 2] {
        let kv = self.vec(*k);
        let pp = self.normal_part(&kv, p);
        let kpp = self.cross(&kv, &pp);
        let (a, b) = (self.dot(h, &pp), self.dot(h, &kpp));
        let (kp, kh) = (self.dot(&kv, p), self.dot(&kv, h));
        let along = self.dag.mul(kp, kh);
        let rhs = self.dag.sub(d, along);
        self.cos_sin_roots(a, b, rhs)
    }

    /// Subproblem 3: the θ with |R(k, θ) p − q|² = δ²: (R p)·q⊥ =
    /// (|p⊥|² + |q⊥|² + (k·(p − q))² − δ²) / 2, with `delta2` = δ².
    pub(crate) fn sp3(&mut self, k: &[f64; 3], p: &V3, q: &V3, delta2: Id) -> [Root; 2] {
        let kv = self.vec(*k);
        let (pp, qp) = (self.normal_part(&kv, p), self.normal_part(&kv, q));
        let diff = self.sub(p, q);
        let kd = self.dot(&kv, &diff);
        let (p2, q2, kd2) = (self.dot(&pp, &pp), self.dot(&qp, &qp), self.dag.mul(kd, kd));
        let sum = self.sum(&[p2, q2, kd2]);
        if let Some(x) = self.dag.as_const(sum) {
            self.dag.name_quantity(x, "lengths_sq");
        }
        let num = self.dag.sub(sum, delta2);
        let half = self.k(0.5);
        let d = self.dag.mul(half, num);
        let kpp = self.cross(&kv, &pp);
        let (a, b) = (self.dot(&qp, &pp), self.dot(&qp, &kpp));
        self.cos_sin_roots(a, b, d)
    }

    /// Subproblem 2: the pairs (θ1, θ2) with R(k1, θ1) R(k2, θ2) p = q (constant,
    /// non-parallel unit axes): the middle point c = α k1 + β k2 ± γ (k1 × k2) with
    /// α = (k1·q − κ k2·p) / (1 − κ²), β = (k2·p − κ k1·q) / (1 − κ²),
    /// γ² = (|p|² − α² − β² − 2αβκ) / |k1 × k2|², κ = k1·k2; then θ2 = sp1(k2, p → c),
    /// θ1 = sp1(k1, c → q). Both exist when γ² |k1 × k2|² ≥ −`tol`.
    pub(crate) fn sp2(&mut self, k1: &[f64; 3], k2: &[f64; 3], p: &V3, q: &V3, tol: Id) -> [(Root, Angle); 2] {
        let (v1, v2) = (self.vec(*k1), self.vec(*k2));
        let kappa = k1.iter().zip(k2).map(|(a, b)| a * b).sum::<f64>();
        let n2 = 1.0 - kappa * kappa;
        let (k1q, k2p) = (self.dot(&v1, q), self.dot(&v2, p));
        let kk = self.k(kappa);
        let inv = self.k(1.0 / n2);
        let (kk2p, kk1q) = (self.dag.mul(kk, k2p), self.dag.mul(kk, k1q));
        let an = self.dag.sub(k1q, kk2p);
        let bn = self.dag.sub(k2p, kk1q);
        let (alpha, beta) = (self.dag.mul(an, inv), self.dag.mul(bn, inv));
        let pp = self.dot(p, p);
        let (a2, b2, ab) = (self.dag.mul(alpha, alpha), self.dag.mul(beta, beta), self.dag.mul(alpha, beta));
        let two_kappa = self.k(2.0 * kappa);
        let cross_term = self.dag.mul(two_kappa, ab);
        let known = self.sum(&[a2, b2, cross_term]);
        // γ |k1 × k2| = √(|p|² − α² − β² − 2αβκ), along the unit normal.
        let g2n2 = self.dag.sub(pp, known);
        let valid = self.dag.add(g2n2, tol);
        let clamped = self.dag.max0(g2n2);
        let gamma = self.dag.sqrt(clamped);
        let base = {
            let (a1, b2v) = (self.scale(&v1, alpha), self.scale(&v2, beta));
            self.add(&a1, &b2v)
        };
        let n = [k1[1] * k2[2] - k1[2] * k2[1], k1[2] * k2[0] - k1[0] * k2[2], k1[0] * k2[1] - k1[1] * k2[0]];
        let nn = self.vec(n.map(|x| x / n2.sqrt()));
        let q_off = self.off_axis(&v1, q);
        let p_off = self.off_axis(&v2, p);
        [1.0, -1.0].map(|sign| {
            let g = if sign > 0.0 { gamma } else { self.dag.neg(gamma) };
            let off = self.scale(&nn, g);
            let general = self.add(&base, &off);
            // q on axis 1 (p on axis 2): that circle is a point, c = q (c = p) exactly,
            // without the square root's loss of digits at this double root.
            let c = [0, 1, 2].map(|i| {
                let on2 = self.dag.select(p_off, general[i], p[i]);
                self.dag.select(q_off, on2, q[i])
            });
            let t2 = self.sp1(k2, p, &c);
            let t1 = self.sp1(k1, &c, q);
            (Root { angle: t1, valid: vec![valid] }, t2)
        })
    }
}

/// ∠(a, b) of two unit vectors by the chords: 2 atan2(|a − b|, |a + b|), exact where
/// a ≈ ±b (where the cosine a · b loses half the digits).
fn chord_angle(sym: &mut Sym<'_>, a: &V3, b: &V3) -> Id {
    let (d, s) = (sym.sub(a, b), sym.add(a, b));
    let (dd, ss) = (sym.dot(&d, &d), sym.dot(&s, &s));
    let (dl, sl) = (sym.dag.sqrt(dd), sym.dag.sqrt(ss));
    let one = sym.k(1.0);
    let half = sym.dag.atan2(dl, sl, one, one);
    let two = sym.k(2.0);
    sym.dag.mul(two, half)
}

impl Sym<'_> {
    /// The θ with ∠(a, R(k, θ) p) = ∠(a, u) (constant unit a, k, p; unit u): the angles
    /// for which a rotation about a can take R(k, θ) p onto u (the wrist's middle joint),
    /// as the runtime's `turns_to_angle`. Where the circle of p about k passes through
    /// both a and −a (every common wrist: k ⊥ a, k ⊥ p), θ = θ_a ± ∠(a, u) with θ_a the
    /// turn of p onto a, exact at the wrist singularity u = ±a ([`chord_angle`]); else
    /// the cosine form ([`Sym::sp4`]).
    pub(crate) fn turns_to_angle(&mut self, a: &[f64; 3], k: &[f64; 3], p: &[f64; 3], u: &V3) -> [Root; 2] {
        let dot = |x: &[f64; 3], y: &[f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
        let on_circle = dot(k, p).abs() <= 1e-12 && dot(k, a).abs() <= 1e-12;
        let (av, pv) = (self.vec(*a), self.vec(*p));
        if !on_circle {
            let d = self.dot(&av, u);
            return self.sp4(k, &pv, &av, d);
        }
        // θ_a = atan2(k · (p × a), p · a) (a and p normal to k).
        let cross = [p[1] * a[2] - p[2] * a[1], p[2] * a[0] - p[0] * a[2], p[0] * a[1] - p[1] * a[0]];
        let theta_a = self.k(dot(k, &cross).atan2(dot(p, a)));
        let delta = chord_angle(self, &av, u);
        [1.0, -1.0].map(|sign| {
            let theta = if sign > 0.0 { self.dag.add(theta_a, delta) } else { self.dag.sub(theta_a, delta) };
            Root { angle: self.angle(theta), valid: Vec::new() }
        })
    }
}
