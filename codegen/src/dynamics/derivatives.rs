//! The derivatives of the dynamics as DAG nodes, by symbolic differentiation of the
//! Newton–Euler τ of [`rnea`](super::rnea) ([`Dag::diff`], memoised per node and
//! variable, so that the derivatives share τ's subexpressions and each other's):
//!
//! ```text
//! (∂τ/∂q)_ij = ∂τ_i/∂q_j,   (∂τ/∂q̇)_ij = ∂τ_i/∂q̇_j                    (q̈ held fixed)
//! D⁻¹ e_j by the unrolled D = L diag(p) Lᵀ of forward dynamics
//! ∂q̈/∂x = −D⁻¹ ∂τ/∂x |_{q̈ = FD(q, q̇, τ)},  x = q, q̇;   ∂q̈/∂τ = D⁻¹
//! ```
//!
//! The last from differentiating τ(q, q̇, FD(q, q̇, τ)) = τ; the partials at q̈ = FD are
//! those of τ with the variables q̈_i replaced by the nodes of FD ([`Dag::substitute`]).

use super::forward::{solve, Factor};
use super::joint;
use crate::expr::{Dag, Id, Var};

/// The derivatives' nodes, each matrix row-major N×N.
#[derive(Clone, Debug)]
pub struct Derivatives {
    /// ∂τ/∂q: entry (i, j) is ∂τ_i/∂q_j, in terms of q, q̇, q̈.
    pub dtau_dq: Vec<Id>,
    /// ∂τ/∂q̇.
    pub dtau_dqd: Vec<Id>,
    /// D⁻¹, each entry below the diagonal computed once and mirrored.
    pub mass_matrix_inverse: Vec<Id>,
    /// ∂q̈/∂q = −D⁻¹ ∂τ/∂q at q̈ = FD(q, q̇, τ), in terms of q, q̇, τ.
    pub dqdd_dq: Vec<Id>,
    /// ∂q̈/∂q̇ = −D⁻¹ ∂τ/∂q̇ at q̈ = FD(q, q̇, τ).
    pub dqdd_dqd: Vec<Id>,
}

/// ∂τ/∂v_j for v_j = `var(j)`, row-major.
fn jacobian(dag: &mut Dag, tau: &[Id], var: fn(u16) -> Var) -> Vec<Id> {
    let n = tau.len();
    (0..n * n).map(|e| dag.diff(tau[e / n], var(joint(e % n)))).collect()
}

/// D⁻¹ column by column, D⁻¹ e_j, from the factors of D; the entries above the diagonal
/// are those below, mirrored.
fn inverse(dag: &mut Dag, f: &Factor, n: usize) -> Vec<Id> {
    let mut out = vec![dag.constant(0.0); n * n];
    for j in 0..n {
        let column = solve(dag, f, |dag, i| dag.constant(if i == j { 1.0 } else { 0.0 }));
        for i in j..n {
            out[i * n + j] = column[i];
            out[j * n + i] = column[i];
        }
    }
    out
}

/// −D⁻¹ m column by column, for m row-major N×N.
fn minus_solved(dag: &mut Dag, f: &Factor, m: &[Id], n: usize) -> Vec<Id> {
    let mut out = m.to_vec();
    for j in 0..n {
        let column = solve(dag, f, |dag, i| dag.neg(m[i * n + j]));
        for (i, x) in column.into_iter().enumerate() {
            out[i * n + j] = x;
        }
    }
    out
}

/// The derivatives of τ (the nodes of inverse dynamics) and of forward dynamics, whose
/// q̈ nodes `qdd` come from the factors `f` of D.
pub(crate) fn derivatives(dag: &mut Dag, f: &Factor, tau: &[Id], qdd: &[Id]) -> Derivatives {
    let n = tau.len();
    let dtau_dq = jacobian(dag, tau, Var::Q);
    let dtau_dqd = jacobian(dag, tau, Var::Qd);
    let mass_matrix_inverse = inverse(dag, f, n);
    let at_fd = |v: Var| match v {
        Var::Qdd(i) => qdd.get(usize::from(i)).copied(),
        _ => None,
    };
    let at = dag.substitute(&[dtau_dq.as_slice(), &dtau_dqd].concat(), &at_fd);
    let (at_q, at_qd) = at.split_at(n * n);
    let dqdd_dq = minus_solved(dag, f, at_q, n);
    let dqdd_dqd = minus_solved(dag, f, at_qd, n);
    Derivatives { dtau_dq, dtau_dqd, mass_matrix_inverse, dqdd_dq, dqdd_dqd }
}
