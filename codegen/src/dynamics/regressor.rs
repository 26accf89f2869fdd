//! The regressor Y(q, q̇, q̈) of τ = Y π as DAG nodes: the Newton–Euler τ of
//! [`rnea`](super::rnea) with the 10 N standard parameters π as symbols
//! ([`Var::Param`], link k's at 10 k .. 10 k + 10 in Pinocchio's order, in link frame k
//! about its origin, moved into joint frame J_k as
//! [`PseudoInertia::moved`](super::algebra::PseudoInertia::moved) moves numbers), and
//! each column by differentiation, exact because τ is linear in π:
//!
//! ```text
//! Y[i, c] = ∂τ_i/∂π_c        Y_b = the columns of Y that the base parameters keep
//! ```
//!
//! The base parameters are those of the runtime's
//! [`BaseParameters`](denavit_runtime::BaseParameters) (Gautier's numerical QR of
//! stacked regressors), computed here once at expansion. Only the kinematics and gravity
//! enter: a table without inertial parameters has a regressor too.

use denavit_runtime::{with_dof, BaseParameters, DhChain, DhTable};

use super::algebra::{PseudoInertia, M3};
use super::links::{self, link_in_joint_frame};
use super::{joint, rnea, Bodies};
use crate::expr::{Dag, Id, Var};

/// Standard parameters per link.
const LINK: usize = 10;

/// The regressor of a table in one DAG.
#[derive(Clone, Debug)]
pub struct RegressorModel {
    /// The expressions.
    pub dag: Dag,
    /// The number of joints N.
    pub dof: usize,
    /// Y(q, q̇, q̈), row-major N × 10 N.
    pub regressor: Vec<Id>,
    /// The base parameters.
    pub base: BaseParameters,
}

impl RegressorModel {
    /// Y_b(q, q̇, q̈), row-major N × B: the columns of Y that the base parameters keep.
    #[must_use]
    pub fn base_regressor(&self) -> Vec<Id> {
        let (columns, keep) = (LINK * self.dof, self.base.independent());
        (0..self.dof).flat_map(|i| keep.iter().map(move |&c| self.regressor[i * columns + c])).collect()
    }
}

/// Link k's standard parameters as symbols, in link frame k about its origin.
fn symbols(dag: &mut Dag, k: usize) -> PseudoInertia<Id> {
    let p: [Id; LINK] = std::array::from_fn(|c| dag.var(Var::Param(joint(LINK * k + c))));
    let [m, hx, hy, hz, ixx, ixy, iyy, ixz, iyz, izz] = p;
    let i: M3<Id> = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]];
    PseudoInertia { m, h: [hx, hy, hz], i }
}

/// The base parameters of the table's chain (`None` beyond 16 joints, which a valid table
/// never has).
fn base_parameters<const N: usize>(table: &DhTable) -> Option<BaseParameters> {
    DhChain::<f64, N>::from_table(table).ok().map(|c| c.base_parameters())
}

/// The regressor and base regressor of a valid table.
#[must_use]
pub fn regressor_model(table: &DhTable) -> RegressorModel {
    let n = table.dof();
    let mut dag = Dag::new();
    let frames = links::joint_frames(table);
    let inertias = (0..n)
        .map(|k| {
            let (rot, p) = link_in_joint_frame(table, k);
            let (rot, p) = (rot.map(|r| r.map(|x| dag.constant(x))), p.map(|x| dag.constant(x)));
            symbols(&mut dag, k).moved(&mut dag, &rot, p)
        })
        .collect();
    let bodies = Bodies::with_inertias(&mut dag, table, frames, inertias);
    let qd: Vec<Id> = (0..n).map(|k| dag.var(Var::Qd(joint(k)))).collect();
    let qdd: Vec<Id> = (0..n).map(|k| dag.var(Var::Qdd(joint(k)))).collect();
    let tau = rnea::inverse_dynamics(&mut dag, &bodies, &qd, &qdd);
    let columns = LINK * n;
    let regressor = (0..n * columns).map(|e| dag.diff(tau[e / columns], Var::Param(joint(e % columns)))).collect();
    let empty = BaseParameters { standard: columns, combinations: Vec::new() };
    let base = with_dof!(n, base_parameters(table), None).unwrap_or(empty);
    RegressorModel { dag, dof: n, regressor, base }
}
