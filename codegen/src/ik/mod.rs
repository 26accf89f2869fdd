//! Closed-form inverse kinematics as DAG nodes: the family of the table and its axes at
//! q = 0 come from the runtime's `closed_form` (the twin the generated solver is checked
//! against); the solver's steps are built here on symbols (the target's entries), so the
//! axes fold into the arithmetic and the branch structure into straight-line code:
//! every candidate is computed, each with the conditions (square-root arguments ≥ 0)
//! under which it exists. The emitted `ik_all` tests them and hands each candidate to
//! the runtime's `Acceptance` (K(q) reproduces the target, limits, duplicates).

mod check;
mod families;
mod reason;
mod subproblems;
mod sym;

use denavit_runtime::closed_form::{ClosedFormIkError, Geometry, IkFamily, Plan};
use denavit_runtime::nalgebra::Matrix4;
use denavit_runtime::{with_dof, DhChain, DhTable, JointKind};

use crate::expr::{Dag, Id};
use crate::functions::{Function, Part};
pub use check::check;
pub use reason::explain;
use sym::Sym;

/// The axes at q = 0 (world frame), K(0) and the arm's size, as plain numbers.
#[derive(Clone, Debug)]
pub(crate) struct Axes {
    pub(crate) h: Vec<[f64; 3]>,
    pub(crate) c: Vec<[f64; 3]>,
    pub(crate) kind: Vec<JointKind>,
    pub(crate) home_r: [[f64; 3]; 3],
    pub(crate) home_p: [f64; 3],
    pub(crate) scale: f64,
}

/// One candidate solution: q as nodes and the nodes that must all be ≥ 0.
#[derive(Clone, Debug)]
pub struct Candidate {
    /// q_1 … q_N.
    pub q: Vec<Id>,
    /// Conditions: it exists when every one is ≥ 0.
    pub valid: Vec<Id>,
}

/// How the generated solver accepts a candidate (the runtime's `Acceptance`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Task {
    /// The full pose.
    Full,
    /// A planar arm along `h`: with the rotation about h (3R, SCARA) and the position
    /// along h (SCARA).
    Planar {
        /// The axes' direction.
        h: [f64; 3],
        /// The angle about h is controlled.
        rotation: bool,
        /// The position along h is controlled.
        along_h: bool,
    },
}

/// A table's closed-form solver.
#[derive(Clone, Debug)]
pub struct IkModel {
    /// The DAG of every candidate.
    pub dag: Dag,
    /// The family.
    pub family: IkFamily,
    /// Every candidate, at most 8.
    pub candidates: Vec<Candidate>,
    /// What a candidate must reproduce.
    pub task: Task,
    /// The arm's size (m), the scale of position errors.
    pub scale: f64,
    /// The joint types.
    pub kinds: Vec<JointKind>,
}

impl IkModel {
    /// `ik_all` as a [`Function`]: the q and conditions of every candidate.
    #[must_use]
    pub fn function(&self) -> Function {
        let roots: Vec<Id> = self.candidates.iter().flat_map(|c| c.valid.iter().chain(&c.q).copied()).collect();
        let label = format!("every candidate of the {} solver", self.family);
        Function { name: "ik_all", parts: vec![Part { label, roots }], named: Vec::new() }
    }
}

fn axes<const N: usize>(g: &Geometry<f64, N>) -> Axes {
    let v = |x: &denavit_runtime::nalgebra::Vector3<f64>| [x.x, x.y, x.z];
    let m: &Matrix4<f64> = &g.m;
    Axes {
        h: g.h.iter().map(v).collect(),
        c: g.c.iter().map(v).collect(),
        kind: g.kind.to_vec(),
        home_r: [0, 1, 2].map(|r| [0, 1, 2].map(|c| m[(r, c)])),
        home_p: [m[(0, 3)], m[(1, 3)], m[(2, 3)]],
        scale: g.scale,
    }
}

fn model_n<const N: usize>(table: &DhTable) -> Result<IkModel, ClosedFormIkError> {
    let chain = DhChain::<f64, N>::from_table(table).map_err(|_| ClosedFormIkError::JointCount { dof: N })?;
    let g = Geometry::new(&chain);
    let plan = g.classify()?;
    let axes = axes(&g);
    let mut dag = Dag::new();
    let mut sym = Sym { dag: &mut dag, scale: g.scale };
    let v = |x: &denavit_runtime::nalgebra::Vector3<f64>| [x.x, x.y, x.z];
    let (candidates, task) = match &plan {
        Plan::Planar { h, revolute, count, prismatic } => {
            let task = Task::Planar { h: v(h), rotation: *count == 3, along_h: prismatic.is_some() };
            (families::planar(&mut sym, &axes, &v(h), &revolute[..*count], *prismatic), task)
        }
        Plan::Wrist { w, shoulder } => (families::spherical_wrist(&mut sym, &axes, &v(w), shoulder), Task::Full),
        Plan::Parallel { p56 } => (families::three_parallel(&mut sym, &axes, &v(p56)), Task::Full),
    };
    Ok(IkModel { dag, family: plan.family(), candidates, task, scale: g.scale, kinds: axes.kind })
}

/// The closed-form solver of `table`, or why its table is in no family.
///
/// # Errors
/// The runtime's [`ClosedFormIkError`] naming the condition that fails.
pub fn model(table: &DhTable) -> Result<IkModel, ClosedFormIkError> {
    with_dof!(table.dof(), model_n(table), Err(ClosedFormIkError::JointCount { dof: table.dof() }))
}
