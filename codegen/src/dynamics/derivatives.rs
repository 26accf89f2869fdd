//! The derivatives of the dynamics as DAG nodes, by symbolic differentiation of the
//! Newton–Euler τ of [`rnea`](super::rnea) ([`Dag::diff`], memoised per node and
//! variable, so that the derivatives share τ's subexpressions and each other's):
//!
//! ```text
//! (∂τ/∂q)_ij = ∂τ_i/∂q_j                                               (q̈ held fixed)
//! (∂τ/∂q̇)_ij = ∂τ_i/∂q̇_j = 2 C_ij = Σ_k 2 c_ijk q̇_k                  (C of the Christoffel symbols)
//! D⁻¹ e_j by the unrolled D = L diag(p) Lᵀ of forward dynamics
//! ∂q̈/∂x = −D⁻¹ ∂τ/∂x |_{q̈ = FD(q, q̇, τ)},  x = q, q̇;   ∂q̈/∂τ = D⁻¹
//! ```
//!
//! ∂τ/∂q̇ = 2 C since τ_i = Σ_j D_ij q̈_j + Σ_jk c_ijk q̇_j q̇_k + G_i with c_ijk = c_ikj,
//! so ∂τ_i/∂q̇_m = Σ_k (c_imk + c_ikm) q̇_k. The symbols, which `coriolis` shares, cost
//! less than the tangent Newton–Euler passes of the q̇_j: add + mul + neg of the iiwa's
//! ∂τ/∂q̇ 1749 by the passes, 1076 by 2 C; of the PUMA's 833 and 553. The cheaper of the
//! two is taken ([`Dag::cost`] of ∂τ/∂q with it: 2 C shares little with ∂τ/∂q, the
//! passes a little more). The last line from
//! differentiating τ(q, q̇, FD(q, q̇, τ)) = τ; the partials at q̈ = FD are those of τ with
//! the variables q̈_i replaced by the nodes of FD ([`Dag::substitute`]).

use super::christoffel::coriolis;
use super::forward::{solve, Factor};
use super::joint;
use crate::expr::{Dag, Id, Var};

/// The derivatives' nodes, each matrix row-major N×N.
#[derive(Clone, Debug)]
pub struct Derivatives {
    /// ∂τ/∂q: entry (i, j) is ∂τ_i/∂q_j, in terms of q, q̇, q̈.
    pub dtau_dq: Vec<Id>,
    /// ∂τ/∂q̇ = 2 C(q, q̇), or the differentiated τ where that costs less.
    pub dtau_dqd: Vec<Id>,
    /// Whether ∂τ/∂q̇ is 2 C by the Christoffel symbols (else the differentiated τ).
    pub dtau_dqd_by_symbols: bool,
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

/// 2 C = ∂τ/∂q̇ from the Christoffel symbols (at index (i N + j) N + k), row-major, in
/// two forms: Σ_k c_ijk (2 q̇_k) (N multiplications more than C), then Σ_k (2 c_ijk) q̇_k
/// (the 2 folds into the ½ of an unsimplified symbol, not into a polynomial's terms).
/// The order is part of the result: a form built second reuses the nodes of the first
/// where the constructors find them (the iiwa's 2 C costs 1076 add + mul + neg this way
/// round; 1085 when the second form was built first, in a draft of this function).
fn twice_coriolis(dag: &mut Dag, symbols: &[Id], qd: &[Id]) -> [Vec<Id>; 2] {
    let two = dag.constant(2.0);
    let qd2: Vec<Id> = qd.iter().map(|&v| dag.mul(two, v)).collect();
    let scaled = coriolis(dag, symbols, &qd2);
    let doubled: Vec<Id> = symbols.iter().map(|&c| dag.mul(two, c)).collect();
    [scaled, coriolis(dag, &doubled, qd)]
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

/// The derivatives of τ (the nodes of inverse dynamics, whose Christoffel symbols are
/// `symbols` and joint velocities `qd`) and of forward dynamics, whose q̈ nodes `qdd`
/// come from the factors `f` of D.
pub(crate) fn derivatives(dag: &mut Dag, f: &Factor, tau: &[Id], symbols: &[Id], qd: &[Id], qdd: &[Id]) -> Derivatives {
    let n = tau.len();
    let dtau_dq = jacobian(dag, tau, Var::Q);
    let by_passes = jacobian(dag, tau, Var::Qd);
    let [scaled, doubled] = twice_coriolis(dag, symbols, qd);
    let cost = |dag: &Dag, dqd: &[Id]| dag.cost(&[dtau_dq.as_slice(), dqd].concat());
    let by_symbols = if cost(dag, &scaled) < cost(dag, &doubled) { scaled } else { doubled };
    let dtau_dqd_by_symbols = cost(dag, &by_symbols) < cost(dag, &by_passes);
    let dtau_dqd = if dtau_dqd_by_symbols { by_symbols } else { by_passes };
    let mass_matrix_inverse = inverse(dag, f, n);
    let at_fd = |v: Var| match v {
        Var::Qdd(i) => qdd.get(usize::from(i)).copied(),
        _ => None,
    };
    let at = dag.substitute(&[dtau_dq.as_slice(), &dtau_dqd].concat(), &at_fd);
    let (at_q, at_qd) = at.split_at(n * n);
    let dqdd_dq = minus_solved(dag, f, at_q, n);
    let dqdd_dqd = minus_solved(dag, f, at_qd, n);
    Derivatives { dtau_dq, dtau_dqd, dtau_dqd_by_symbols, mass_matrix_inverse, dqdd_dq, dqdd_dqd }
}
