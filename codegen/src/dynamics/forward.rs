//! Forward dynamics q̈ = D⁻¹ (τ − C q̇ − G) as DAG nodes: an unrolled LDLᵀ solve of
//! D = L diag(p) Lᵀ,
//!
//! ```text
//! p_j  = D_jj − Σ_{k<j} w_jk L_jk,   w_ij = D_ij − Σ_{k<j} w_ik L_jk,   L_ij = w_ij / p_j
//! L y = τ − b,   z = y / p,   Lᵀ q̈ = z          (b = C q̇ + G, the bias)
//! ```
//!
//! with τ the variables [`Var::Tau`]. The emitted function tests the pivots p_j before
//! it returns q̈ (a singular D is an error, not NaN).

use crate::expr::{Dag, Id, Var};

/// The nodes of q̈ = D⁻¹ (τ − b), and the pivots p_j the emitted code tests.
#[derive(Clone, Debug)]
pub struct ForwardDynamics {
    /// The pivots p_j of D = L diag(p) Lᵀ.
    pub pivots: Vec<Id>,
    /// q̈.
    pub qdd: Vec<Id>,
}

/// D = L diag(p) Lᵀ as nodes: the pivots p_j, their inverses and L's entries below
/// the diagonal, `l[i][j]` for i > j.
#[derive(Clone, Debug)]
pub(crate) struct Factor {
    /// p_j.
    pub(crate) pivots: Vec<Id>,
    /// 1 / p_j.
    inverse: Vec<Id>,
    /// L_ij (i > j; the rest unused).
    l: Vec<Vec<Id>>,
}

/// The unrolled factorisation D = L diag(p) Lᵀ of D row-major N×N.
pub(crate) fn factor(dag: &mut Dag, d: &[Id], n: usize) -> Factor {
    let one = dag.constant(1.0);
    // w_ij − Σ_{k<j} w_ik L_jk from `start`, subtracted term by term.
    let reduce = |dag: &mut Dag, start: Id, w: &[Vec<Id>], l: &[Vec<Id>], i: usize, j: usize| {
        (0..j).fold(start, |acc, k| {
            let t = dag.mul(w[i][k], l[j][k]);
            dag.sub(acc, t)
        })
    };
    let (mut w, mut l) = (vec![vec![one; n]; n], vec![vec![one; n]; n]);
    let (mut pivots, mut inverse) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for j in 0..n {
        let p = reduce(dag, d[j * n + j], &w, &l, j, j);
        let inv = dag.div(one, p);
        pivots.push(p);
        inverse.push(inv);
        for i in j + 1..n {
            w[i][j] = reduce(dag, d[i * n + j], &w, &l, i, j);
            l[i][j] = dag.mul(w[i][j], inv);
        }
    }
    Factor { pivots, inverse, l }
}

/// x = D⁻¹ b from the factors: L y = b, z = y / p, Lᵀ x = z, with b_i = `b(dag, i)`
/// (built as the forward substitution reaches it).
pub(crate) fn solve(dag: &mut Dag, f: &Factor, b: impl Fn(&mut Dag, usize) -> Id) -> Vec<Id> {
    let n = f.pivots.len();
    let mut y: Vec<Id> = Vec::with_capacity(n);
    for i in 0..n {
        let start = b(dag, i);
        let yi = (0..i).fold(start, |acc, k| {
            let t = dag.mul(f.l[i][k], y[k]);
            dag.sub(acc, t)
        });
        y.push(yi);
    }
    let mut x = y.clone();
    for i in (0..n).rev() {
        let start = dag.mul(y[i], f.inverse[i]);
        x[i] = (i + 1..n).fold(start, |acc, k| {
            let t = dag.mul(f.l[k][i], x[k]);
            dag.sub(acc, t)
        });
    }
    x
}

/// q̈ = D⁻¹ (τ − b) for the factors of D and the bias b.
pub(crate) fn forward_dynamics(dag: &mut Dag, f: &Factor, bias: &[Id]) -> ForwardDynamics {
    let rhs = |dag: &mut Dag, i: usize| {
        let tau = dag.var(Var::Tau(u16::try_from(i).unwrap_or(u16::MAX)));
        dag.sub(tau, bias[i])
    };
    ForwardDynamics { pivots: f.pivots.clone(), qdd: solve(dag, f, rhs) }
}
