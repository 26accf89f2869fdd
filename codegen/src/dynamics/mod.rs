//! Symbolic dynamics of a table with inertial parameters: D(q), C(q, q̇), G(q), τ, the
//! bias C q̇ + G and forward dynamics as DAG nodes, derived by recursive algorithms on
//! the DAG so that their size grows with the number of links rather than exploding like
//! the expanded Lagrangian. One function per lecture quantity:
//!
//! - τ and G: `rnea::inverse_dynamics` and `rnea::gravity`, the customized
//!   Newton–Euler pass in link-local joint frames, with the regrouped inertial
//!   parameters of `links` as constants;
//! - D: `crba::mass_matrix`, the composite-rigid-body pass, each entry of the
//!   symmetric D once;
//! - C: `christoffel::christoffel_symbols` by differentiating D on the DAG, and
//!   `christoffel::coriolis`;
//! - q̈: `forward::forward_dynamics`, an unrolled LDLᵀ solve;
//! - ∂τ/∂q, ∂τ/∂q̇, D⁻¹, ∂q̈/∂q, ∂q̈/∂q̇: `derivatives::derivatives`, by differentiating
//!   τ on the DAG (∂τ/∂q̇ = 2 C from the Christoffel symbols where cheaper) and solving
//!   with the factors of forward dynamics;
//! - the regressor Y and base regressor Y_b: [`regressor_model`], τ with the standard
//!   parameters π as symbols, differentiated by them (any table, inertia or not).
//!
//! D, G and the Christoffel symbols are then brought to the canonical polynomial form
//! in c_i, s_i with angle sums contracted ([`Dag::simplify_within`]) where that needs
//! fewer operations, tried only while the polynomials stay small next to the recursive
//! form (the 7-DoF arms keep theirs); τ is kept in its recursive form.

mod algebra;
mod christoffel;
mod crba;
mod derivatives;
mod forward;
mod links;
mod regressor;
mod rnea;

use denavit_runtime::{DhTable, JointKind};

use crate::expr::{Dag, Id, Var};
use crate::settings::Settings;
pub use derivatives::Derivatives;
pub use forward::ForwardDynamics;
pub use regressor::{regressor_model, RegressorModel};
use algebra::{mat_mul, PseudoInertia, M3, V3};
use links::{rot_x, JointFrame};

/// The symbolic dynamics of a table in one DAG; matrices row-major, N×N.
#[derive(Clone, Debug)]
pub struct DynamicsModel {
    /// The expressions.
    pub dag: Dag,
    /// The number of joints N.
    pub dof: usize,
    /// D(q).
    pub mass_matrix: Vec<Id>,
    /// The Christoffel symbols c_ijk at index (i N + j) N + k.
    pub christoffel: Vec<Id>,
    /// C(q, q̇), Christoffel form.
    pub coriolis: Vec<Id>,
    /// G(q).
    pub gravity: Vec<Id>,
    /// τ(q, q̇, q̈) = D q̈ + C q̇ + G.
    pub inverse_dynamics: Vec<Id>,
    /// The bias C q̇ + G = τ(q, q̇, 0), for forward dynamics.
    pub bias: Vec<Id>,
    /// q̈ = D⁻¹ (τ − C q̇ − G).
    pub forward_dynamics: ForwardDynamics,
    /// ∂τ/∂q, ∂τ/∂q̇, D⁻¹, ∂q̈/∂q and ∂q̈/∂q̇.
    pub derivatives: Derivatives,
}

/// The links as rigid bodies in their joint frames, as DAG nodes: what the recursive
/// passes walk.
pub(crate) struct Bodies {
    frames: Vec<JointFrame>,
    /// Link k's regrouped inertia about J_k's origin, in J_k.
    inertias: Vec<PseudoInertia<Id>>,
    /// The rotation R_k and origin p_k of J_k in J_{k−1}.
    poses: Vec<(M3<Id>, V3<Id>)>,
    /// Gravity in frame 0.
    gravity: V3<Id>,
}

impl Bodies {
    /// The bodies with the table's regrouped inertial parameters as constants.
    fn new(dag: &mut Dag, table: &DhTable) -> Self {
        let frames = links::joint_frames(table);
        let inertias = links::grouped_inertias(table, &frames)
            .iter()
            .map(|x| PseudoInertia { m: dag.constant(x.m), h: x.h.map(|v| dag.constant(v)), i: x.i.map(|r| r.map(|v| dag.constant(v))) })
            .collect();
        Self::with_inertias(dag, table, frames, inertias)
    }

    /// The bodies of `frames` with `inertias` (about J_k's origin, in J_k).
    fn with_inertias(dag: &mut Dag, table: &DhTable, frames: Vec<JointFrame>, inertias: Vec<PseudoInertia<Id>>) -> Self {
        let poses = frames.iter().enumerate().map(|(k, f)| pose(dag, k, f)).collect();
        let gravity = links::base_gravity(table).map(|g| dag.constant(g));
        Self { frames, inertias, poses, gravity }
    }

    fn revolute(&self, k: usize) -> bool {
        self.frames[k].kind == JointKind::Revolute
    }
}

fn joint(k: usize) -> u16 {
    u16::try_from(k).unwrap_or(u16::MAX)
}

/// R_k = Rx(α) Rz(θ_k) and p_k = Rx(α) (a, 0, d_k) as nodes, the table's cells named
/// (a is a_{k−1} in both conventions, for k counted from 1).
fn pose(dag: &mut Dag, k: usize, f: &JointFrame) -> (M3<Id>, V3<Id>) {
    let q = dag.var(Var::Q(joint(k)));
    dag.name_cell(f.theta, format!("theta{}", k + 1));
    dag.name_cell(f.d, format!("d{}", k + 1));
    dag.name_cell(f.a, format!("a{k}"));
    let (theta, d) = (dag.constant(f.theta), dag.constant(f.d));
    let (theta, d) = match f.kind {
        JointKind::Revolute => (dag.add(q, theta), d),
        JointKind::Prismatic => (theta, dag.add(q, d)),
    };
    let (s, c) = (dag.sin(theta), dag.cos(theta));
    let (ns, z, one) = (dag.neg(s), dag.constant(0.0), dag.constant(1.0));
    let rz = [[c, ns, z], [s, c, z], [z, z, one]];
    let rx = rot_x(f.alpha).map(|r| r.map(|v| dag.constant(v)));
    let rot = mat_mul(dag, &rx, &rz);
    let (sa, ca) = (dag.constant(-f.alpha.0), dag.constant(f.alpha.1));
    let p = [dag.constant(f.a), dag.mul(sa, d), dag.mul(ca, d)];
    (rot, p)
}

/// The simplified forms of `raw` when they cost less, and whether the polynomials
/// fitted: they are not lowered when they have more than [`Settings::terms_per_add`]
/// monomials per addition of `raw`.
fn simpler(dag: &mut Dag, raw: Vec<Id>) -> (Vec<Id>, bool) {
    let budget = Settings::DEFAULT.terms_per_add * (dag.count(&raw).add + 1);
    match dag.simplify_within(&raw, budget) {
        Some(simple) if dag.cost(&simple) < dag.cost(&raw) => (simple, true),
        fitted => (raw, fitted.is_some()),
    }
}

/// The symbolic dynamics of a table that has inertial parameters for every link
/// (`DhTable::has_dynamics`), else `None`.
#[must_use]
pub fn model(table: &DhTable) -> Option<DynamicsModel> {
    if !table.has_dynamics() {
        return None;
    }
    let n = table.dof();
    let mut dag = Dag::new();
    let bodies = Bodies::new(&mut dag, table);
    let zero = vec![dag.constant(0.0); n];
    let qd: Vec<Id> = (0..n).map(|k| dag.var(Var::Qd(joint(k)))).collect();
    let qdd: Vec<Id> = (0..n).map(|k| dag.var(Var::Qdd(joint(k)))).collect();
    let inverse_dynamics = rnea::inverse_dynamics(&mut dag, &bodies, &qd, &qdd);
    let bias = rnea::inverse_dynamics(&mut dag, &bodies, &qd, &zero);
    let g = rnea::gravity(&mut dag, &bodies);
    let (gravity, _) = simpler(&mut dag, g);
    let d = crba::mass_matrix(&mut dag, &bodies);
    let (mass_matrix, d_fits) = simpler(&mut dag, d);
    let c = christoffel::christoffel_symbols(&mut dag, &mass_matrix, n);
    // Each symbol sums three derivatives of D's entries, with polynomials as large as
    // D's own: when D's did not fit its budget, C's outgrow theirs too.
    let c = if d_fits { simpler(&mut dag, c).0 } else { c };
    let coriolis = christoffel::coriolis(&mut dag, &c, &qd);
    let factor = forward::factor(&mut dag, &mass_matrix, n);
    let forward_dynamics = forward::forward_dynamics(&mut dag, &factor, &bias);
    let derivatives = derivatives::derivatives(&mut dag, &factor, &inverse_dynamics, &c, &qd, &forward_dynamics.qdd);
    Some(DynamicsModel { dag, dof: n, mass_matrix, christoffel: c, coriolis, gravity, inverse_dynamics, bias, forward_dynamics, derivatives })
}
