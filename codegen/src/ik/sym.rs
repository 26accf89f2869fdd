//! Vectors and rotations of DAG nodes: what the symbolic subproblems compute with.
//! Constant vectors (the axes at q = 0) fold into the arithmetic, so an axis along z
//! costs no multiplication.

use crate::expr::{Dag, Id};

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
}

impl Sym<'_> {
    pub(crate) fn k(&mut self, x: f64) -> Id {
        self.dag.constant(x)
    }

    pub(crate) fn vec(&mut self, v: [f64; 3]) -> V3 {
        v.map(|x| self.dag.constant(x))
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

    /// R(k, θ) = c I + s [k]× + (1 − c) k kᵀ for a constant unit axis k (Rodrigues).
    pub(crate) fn rotation(&mut self, k: &[f64; 3], a: &Angle) -> M3 {
        let one = self.k(1.0);
        let vers = self.dag.sub(one, a.c);
        let skew = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
        [0, 1, 2].map(|r| {
            [0, 1, 2].map(|c| {
                let diag = if r == c { a.c } else { self.k(0.0) };
                let ks = self.k(skew[r][c]);
                let sk = self.dag.mul(ks, a.s);
                let kk = self.k(k[r] * k[c]);
                let v = self.dag.mul(kk, vers);
                let x = self.dag.add(diag, sk);
                self.dag.add(x, v)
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
}

pub(crate) fn transpose(m: &M3) -> M3 {
    [0, 1, 2].map(|r| [0, 1, 2].map(|c| m[c][r]))
}
