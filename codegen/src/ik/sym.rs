//! Vectors and rotations of DAG nodes: what the symbolic subproblems compute with.
//! Constant vectors (the axes at q = 0) fold into the arithmetic, so an axis along z
//! costs no multiplication.

use crate::expr::{snap, Dag, Id};

/// A 3-vector of nodes.
pub(crate) type V3 = [Id; 3];

/// A 3×3 matrix of nodes, row-major.
pub(crate) type M3 = [[Id; 3]; 3];

/// An angle with its cosine and sine.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Angle {
    pub(crate) theta: Id,
    pub(crate) c: Id,
    pub(crate) s: Id,
}

/// Arithmetic on [`V3`] and [`M3`] in one DAG.
pub(crate) struct Sym<'a> {
    pub(crate) dag: &'a mut Dag,
    /// The arm's size (m), the scale of the tolerance of a free angle.
    pub(crate) scale: f64,
}

impl Sym<'_> {
    /// A constant scalar of the solver (an entry of a rotation, a length or its square),
    /// within 1e-15 of 0 or ±1 made exact ([`snap`]).
    pub(crate) fn k(&mut self, x: f64) -> Id {
        self.dag.constant(snap(x))
    }

    /// A constant vector, its entries within rounding (1e-15) of its length made 0: the
    /// 6e-17 that cos(π/2) leaves in an axis, and in a point as much relative to its
    /// distance, so that a 1-mm arm folds the same zeros as one in metres.
    pub(crate) fn vec(&mut self, v: [f64; 3]) -> V3 {
        let size = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        v.map(|x| self.dag.constant(if x.abs() <= crate::settings::Settings::DEFAULT.snap * size { 0.0 } else { x }))
    }

    pub(crate) fn add(&mut self, a: &V3, b: &V3) -> V3 {
        [0, 1, 2].map(|i| self.dag.add(a[i], b[i]))
    }

    pub(crate) fn sub(&mut self, a: &V3, b: &V3) -> V3 {
        [0, 1, 2].map(|i| self.dag.sub(a[i], b[i]))
    }

    pub(crate) fn scale(&mut self, a: &V3, x: Id) -> V3 {
        [0, 1, 2].map(|i| self.dag.mul(a[i], x))
    }

    /// Σ terms.
    pub(crate) fn sum(&mut self, terms: &[Id]) -> Id {
        let mut acc = self.dag.constant(0.0);
        for &t in terms {
            acc = self.dag.add(acc, t);
        }
        acc
    }

    pub(crate) fn dot(&mut self, a: &V3, b: &V3) -> Id {
        let terms = [0, 1, 2].map(|i| self.dag.mul(a[i], b[i]));
        self.sum(&terms)
    }

    pub(crate) fn cross(&mut self, a: &V3, b: &V3) -> V3 {
        [(1, 2), (2, 0), (0, 1)].map(|(i, j)| {
            let (x, y) = (self.dag.mul(a[i], b[j]), self.dag.mul(a[j], b[i]));
            self.dag.sub(x, y)
        })
    }

    /// p⊥ = p − (k·p) k.
    pub(crate) fn normal_part(&mut self, k: &V3, p: &V3) -> V3 {
        let kp = self.dot(k, p);
        let along = self.scale(k, kp);
        self.sub(p, &along)
    }

    pub(crate) fn mat_vec(&mut self, m: &M3, v: &V3) -> V3 {
        [0, 1, 2].map(|r| self.dot(&m[r], v))
    }

    /// Mᵀ v.
    pub(crate) fn tr_vec(&mut self, m: &M3, v: &V3) -> V3 {
        let t = transpose(m);
        self.mat_vec(&t, v)
    }

    pub(crate) fn mat_mul(&mut self, a: &M3, b: &M3) -> M3 {
        let bt = transpose(b);
        [0, 1, 2].map(|r| [0, 1, 2].map(|c| self.dot(&a[r], &bt[c])))
    }

    /// R(k, θ) = k kᵀ + c (I − k kᵀ) + s [k]× for a constant unit axis k (Rodrigues),
    /// so an axis along z gives the entries 1, ±c, ±s and 0.
    pub(crate) fn rotation(&mut self, k: &[f64; 3], a: &Angle) -> M3 {
        let skew = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
        [0, 1, 2].map(|r| {
            [0, 1, 2].map(|c| {
                let kk = k[r] * k[c];
                let delta = if r == c { 1.0 } else { 0.0 };
                let (fixed, cos, sin) = (self.k(kk), self.k(delta - kk), self.k(skew[r][c]));
                let (x, y) = (self.dag.mul(cos, a.c), self.dag.mul(sin, a.s));
                let turn = self.dag.add(x, y);
                self.dag.add(fixed, turn)
            })
        })
    }

    /// R(k, θ) (p − c) + c: the point p turned about the axis through c along k.
    pub(crate) fn turn_point(&mut self, k: &[f64; 3], a: &Angle, p: &V3, c: &V3) -> V3 {
        let r = self.rotation(k, a);
        let rel = self.sub(p, c);
        let turned = self.mat_vec(&r, &rel);
        self.add(&turned, c)
    }

    /// Rᵀ(k, θ) (p − c) + c: the inverse turn.
    pub(crate) fn unturn_point(&mut self, k: &[f64; 3], a: &Angle, p: &V3, c: &V3) -> V3 {
        let r = self.rotation(k, a);
        let rel = self.sub(p, c);
        let turned = self.tr_vec(&r, &rel);
        self.add(&turned, c)
    }

    /// The angle of `theta` with its cosine and sine as `sin_cos` nodes.
    pub(crate) fn angle(&mut self, theta: Id) -> Angle {
        Angle { theta, c: self.dag.cos(theta), s: self.dag.sin(theta) }
    }

    /// The angle θ = atan2(y, x) (0 when `a` ≤ 0 or `b` ≤ 0) with cos θ = x / r and
    /// sin θ = y / r, r = √(x² + y²) (1 and 0 for the free angle): a square root and a
    /// division instead of a `sin_cos`.
    pub(crate) fn angle_of(&mut self, y: Id, x: Id, a: Id, b: Id) -> Angle {
        let theta = self.dag.atan2(y, x, a, b);
        let (xx, yy) = (self.dag.mul(x, x), self.dag.mul(y, y));
        let r2 = self.dag.add(xx, yy);
        let r = self.dag.sqrt(r2);
        let one = self.k(1.0);
        let inv = self.dag.div(one, r);
        let (c, s) = (self.dag.mul(x, inv), self.dag.mul(y, inv));
        let zero = self.k(0.0);
        let (c, s) = (self.dag.select(b, c, one), self.dag.select(b, s, zero));
        Angle { theta, c: self.dag.select(a, c, one), s: self.dag.select(a, s, zero) }
    }
}

impl Sym<'_> {
    /// (cos, sin) of k (σ_1 θ_1 + σ_2 θ_2 + …) for signs k, σ_i = ±1, by the angle
    /// addition formulas from the cosines and sines of the θ_i.
    pub(crate) fn signed_sum(&mut self, k: f64, terms: &[(f64, Angle)]) -> [Id; 2] {
        let (mut c, mut s) = (self.k(1.0), self.k(0.0));
        for &(sigma, a) in terms {
            let sa = if sigma < 0.0 { self.dag.neg(a.s) } else { a.s };
            let (cc, ss, sc, cs) = (self.dag.mul(c, a.c), self.dag.mul(s, sa), self.dag.mul(s, a.c), self.dag.mul(c, sa));
            (c, s) = (self.dag.sub(cc, ss), self.dag.add(sc, cs));
        }
        [c, if k < 0.0 { self.dag.neg(s) } else { s }]
    }
}

pub(crate) fn transpose(m: &M3) -> M3 {
    [0, 1, 2].map(|r| [0, 1, 2].map(|c| m[c][r]))
}
