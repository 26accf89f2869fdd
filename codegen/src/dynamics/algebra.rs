//! 3-vectors, 3×3 matrices and spatial inertias over a [`Ring`]: written once, used with
//! numbers (grouping the inertial parameters) and with DAG nodes (the symbolic passes),
//! where the DAG's constant folding drops every product with a zero entry.

use crate::expr::{Dag, Id};

/// The arithmetic the algorithms need.
pub(crate) trait Ring {
    /// An element: a number, or a DAG node.
    type E: Copy;
    /// The constant x.
    fn k(&mut self, x: f64) -> Self::E;
    /// a + b.
    fn add(&mut self, a: Self::E, b: Self::E) -> Self::E;
    /// a − b.
    fn sub(&mut self, a: Self::E, b: Self::E) -> Self::E;
    /// a · b.
    fn mul(&mut self, a: Self::E, b: Self::E) -> Self::E;
    /// −a.
    fn neg(&mut self, a: Self::E) -> Self::E;
}

/// Plain f64 arithmetic.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Numbers;

impl Ring for Numbers {
    type E = f64;
    fn k(&mut self, x: f64) -> f64 {
        x
    }
    fn add(&mut self, a: f64, b: f64) -> f64 {
        a + b
    }
    fn sub(&mut self, a: f64, b: f64) -> f64 {
        a - b
    }
    fn mul(&mut self, a: f64, b: f64) -> f64 {
        a * b
    }
    fn neg(&mut self, a: f64) -> f64 {
        -a
    }
}

impl Ring for Dag {
    type E = Id;
    fn k(&mut self, x: f64) -> Id {
        self.constant(x)
    }
    fn add(&mut self, a: Id, b: Id) -> Id {
        Dag::add(self, a, b)
    }
    fn sub(&mut self, a: Id, b: Id) -> Id {
        Dag::sub(self, a, b)
    }
    fn mul(&mut self, a: Id, b: Id) -> Id {
        Dag::mul(self, a, b)
    }
    fn neg(&mut self, a: Id) -> Id {
        Dag::neg(self, a)
    }
}

/// A 3-vector.
pub(crate) type V3<E> = [E; 3];
/// A 3×3 matrix, row-major.
pub(crate) type M3<E> = [[E; 3]; 3];

/// u + v.
pub(crate) fn plus<R: Ring>(r: &mut R, u: V3<R::E>, v: V3<R::E>) -> V3<R::E> {
    [r.add(u[0], v[0]), r.add(u[1], v[1]), r.add(u[2], v[2])]
}

/// k·v.
pub(crate) fn scale<R: Ring>(r: &mut R, k: R::E, v: V3<R::E>) -> V3<R::E> {
    v.map(|x| r.mul(k, x))
}

/// u · v.
pub(crate) fn dot<R: Ring>(r: &mut R, u: V3<R::E>, v: V3<R::E>) -> R::E {
    let (a, b, c) = (r.mul(u[0], v[0]), r.mul(u[1], v[1]), r.mul(u[2], v[2]));
    let ab = r.add(a, b);
    r.add(ab, c)
}

/// u × v.
pub(crate) fn cross<R: Ring>(r: &mut R, u: V3<R::E>, v: V3<R::E>) -> V3<R::E> {
    let mut e = |i: usize, j: usize| {
        let (a, b) = (r.mul(u[i], v[j]), r.mul(u[j], v[i]));
        r.sub(a, b)
    };
    [e(1, 2), e(2, 0), e(0, 1)]
}

/// M v.
pub(crate) fn mat_vec<R: Ring>(r: &mut R, m: &M3<R::E>, v: V3<R::E>) -> V3<R::E> {
    [dot(r, m[0], v), dot(r, m[1], v), dot(r, m[2], v)]
}

/// Mᵀ.
pub(crate) fn transpose<E: Copy>(m: &M3<E>) -> M3<E> {
    [0, 1, 2].map(|i| [m[0][i], m[1][i], m[2][i]])
}

/// A B.
pub(crate) fn mat_mul<R: Ring>(r: &mut R, a: &M3<R::E>, b: &M3<R::E>) -> M3<R::E> {
    let bt = transpose(b);
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| dot(r, a[i], bt[j])))
}

/// [v]×, the matrix of v × ·.
pub(crate) fn skew<R: Ring>(r: &mut R, v: V3<R::E>) -> M3<R::E> {
    let z = r.k(0.0);
    let n = v.map(|x| r.neg(x));
    [[z, n[2], v[1]], [v[2], z, n[0]], [n[1], v[0], z]]
}

/// A + B.
pub(crate) fn mat_plus<R: Ring>(r: &mut R, a: &M3<R::E>, b: &M3<R::E>) -> M3<R::E> {
    [0, 1, 2].map(|i| plus(r, a[i], b[i]))
}

/// The lecture's pseudo-inertia of a rigid body in a frame, J = ∫ r rᵀ dm =
/// [½ tr(I_O) 1 − I_O, h; hᵀ, m], held by its parameters: mass m, first moment h = m c
/// (c the centre of mass) and rotational inertia I_O = I_c − m [c]×² about the origin.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PseudoInertia<E> {
    /// m.
    pub(crate) m: E,
    /// h = m c.
    pub(crate) h: V3<E>,
    /// I_O, symmetric.
    pub(crate) i: M3<E>,
}

impl<E: Copy> PseudoInertia<E> {
    /// The sum of two pseudo-inertias in the same frame.
    pub(crate) fn plus<R: Ring<E = E>>(&self, r: &mut R, o: &Self) -> Self {
        Self { m: r.add(self.m, o.m), h: plus(r, self.h, o.h), i: mat_plus(r, &self.i, &o.i) }
    }

    /// This pseudo-inertia, given in frame B, in frame A where B has rotation `rot` and origin
    /// `p`: m, h_A = R h + m p, I_A = R I R ᵀ − [R h]×[p]× − [p]×[R h]× − m [p]×²
    /// (symmetric, its upper triangle computed).
    pub(crate) fn moved<R: Ring<E = E>>(&self, r: &mut R, rot: &M3<E>, p: V3<E>) -> Self {
        let rh = mat_vec(r, rot, self.h);
        let mp = scale(r, self.m, p);
        let h = plus(r, rh, mp);
        let ri = mat_mul(r, rot, &self.i);
        let rirt = mat_mul(r, &ri, &transpose(rot));
        let (sp, srh, smp) = (skew(r, p), skew(r, rh), skew(r, mp));
        let a = mat_mul(r, &srh, &sp);
        let b = mat_mul(r, &sp, &srh);
        let c = mat_mul(r, &sp, &smp);
        // I_A is symmetric: each entry above the diagonal is computed once and mirrored
        // (its two halves are different nodes of one value).
        let mut i = rirt;
        for x in 0..3 {
            for y in x..3 {
                let t = r.sub(rirt[x][y], a[x][y]);
                let t = r.sub(t, b[x][y]);
                i[x][y] = r.sub(t, c[x][y]);
                i[y][x] = i[x][y];
            }
        }
        Self { m: self.m, h, i }
    }
}
