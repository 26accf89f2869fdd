//! Closed-form inverse kinematics as DAG nodes: the family of the table and its axes at
//! q = 0 come from the runtime's `closed_form` (the twin the generated solver is checked
//! against); the solver's steps are built here on symbols (the target's entries), so the
//! axes fold into the arithmetic and the branch structure into straight-line code:
//! every candidate is computed, each with the conditions (square-root arguments ≥ 0)
//! under which it exists. The emitted `ik_all` tests them and hands each candidate to
//! the runtime's `Acceptance` (K(q) reproduces the target, limits, duplicates).

mod check;
mod families;
mod held;
mod reason;
mod subproblems;
mod sym;

use denavit_runtime::closed_form::{nominal_eps, relative_deviation, ClosedFormIkError, Deviation, Geometry, IkFamily, Labelling, Nominal, Plan};
use denavit_runtime::nalgebra::Matrix4;
use denavit_runtime::{with_dof, DhChain, DhTable, JointKind};

use crate::expr::{Dag, Id};
use crate::functions::{Function, Part};
pub use check::{check, check_free};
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
    /// The joint held at q_free, for `ik_all_free`.
    pub(crate) held: Option<held::Held>,
}

impl Axes {
    /// The held joint, if it sits at `slot`.
    pub(crate) fn held_in(&self, slot: held::Slot) -> Option<&held::Held> {
        self.held.as_ref().filter(|f| f.slot == slot)
    }
}

/// One candidate solution: q as nodes and the nodes that must all be ≥ 0.
#[derive(Clone, Debug)]
pub struct Candidate {
    /// q_1 … q_N.
    pub q: Vec<Id>,
    /// Conditions: it exists when every one is ≥ 0.
    pub valid: Vec<Id>,
    /// (cos q_i, sin q_i) of each revolute joint as the solver computed them (`None`
    /// for a prismatic joint); with every one known, K(q) is taken from them.
    pub cs: Vec<Option<[Id; 2]>>,
    /// (w_T, a_T, a_c) of a pan–pitch–roll candidate and sin² of the angle from a_T to
    /// a_c: where it misses the target it must reproduce the target turned about w_T
    /// taking a_T to a_c (the runtime's `closed_form::turned_into_reach`), computed only
    /// then and when that turn is one the acceptance sees (`closed_form::worth_turning`).
    pub turned: Option<([Id; 9], Id)>,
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
    /// The joint held at q_free (from 0), for `ik_all_free` of a 7-joint arm.
    pub free: Option<usize>,
    /// What the configurations of the family are made of (`None` with a held joint).
    pub labelling: Option<Labelling<f64>>,
    /// How far a calibrated table is from its nominal table, whose closed form the
    /// candidates are (each then refined on the real table); `None` in the family.
    pub deviation: Option<Deviation>,
}

impl IkModel {
    /// The subproblems' tolerance (`eps` in the emitted code): 1000 ε, or for a
    /// calibrated table the runtime's `nominal_eps` (in f64).
    #[must_use]
    pub fn nominal_eps(&self) -> Option<f64> {
        self.deviation.map(|d| nominal_eps(&d, self.scale))
    }

    /// A calibrated table's relative deviation from its nominal table (the runtime's
    /// `relative_deviation`, what `Acceptance::calibrated` takes).
    #[must_use]
    pub fn relative_deviation(&self) -> Option<f64> {
        self.deviation.map(|d| relative_deviation(&d, self.scale))
    }
}

impl IkModel {
    /// `ik_all` (`ik_all_free`) as a [`Function`]: the q, the cosines and sines and the
    /// conditions of every candidate.
    #[must_use]
    pub fn function(&self) -> Function {
        let cs = |c: &Candidate| c.cs.iter().flatten().flatten().copied().collect::<Vec<_>>();
        let turned = |c: &Candidate| c.turned.into_iter().flat_map(|(t, sin2)| t.into_iter().chain([sin2]));
        let roots: Vec<Id> = self.candidates.iter().flat_map(|c| c.valid.iter().chain(&c.q).copied().chain(cs(c)).chain(turned(c))).collect();
        let label = format!("every candidate of the {} solver", self.family);
        let name = if self.free.is_some() { "ik_all_free" } else { "ik_all" };
        Function { name, parts: vec![Part { label, roots }], named: Vec::new() }
    }
}

fn axes<const N: usize>(g: &Geometry<f64, N>, held: Option<held::Held>) -> Axes {
    let v = |x: &denavit_runtime::nalgebra::Vector3<f64>| [x.x, x.y, x.z];
    let m: &Matrix4<f64> = &g.m;
    Axes {
        h: g.h.iter().map(v).collect(),
        c: g.c.iter().map(v).collect(),
        kind: g.kind.to_vec(),
        home_r: [0, 1, 2].map(|r| [0, 1, 2].map(|c| m[(r, c)])),
        home_p: [m[(0, 3)], m[(1, 3)], m[(2, 3)]],
        scale: g.scale,
        held,
    }
}

/// The candidates and task of `plan` on `axes` (`calibrated`: a calibrated table's
/// nominal, whose pan–pitch–roll pans near axis 1 come from position and roll axis both).
fn solver(sym: &mut Sym<'_>, axes: &Axes, plan: &Plan<f64>, calibrated: bool) -> (Vec<Candidate>, Task) {
    let v = |x: &denavit_runtime::nalgebra::Vector3<f64>| [x.x, x.y, x.z];
    match plan {
        Plan::Planar { h, revolute, count, prismatic } => {
            let task = Task::Planar { h: v(h), rotation: *count == 3, along_h: prismatic.is_some() };
            (families::planar(sym, axes, &v(h), &revolute[..*count], *prismatic), task)
        }
        Plan::Wrist { w, shoulder } => (families::spherical_wrist(sym, axes, &v(w), shoulder), Task::Full),
        Plan::Parallel { p56 } => (families::three_parallel(sym, axes, &v(p56)), Task::Full),
        Plan::PanPitchRoll { w, through_axis_1 } => (families::pan_pitch_roll(sym, axes, &v(w), *through_axis_1, calibrated), Task::Full),
    }
}

fn model_n<const N: usize>(table: &DhTable) -> Result<IkModel, ClosedFormIkError> {
    let chain = DhChain::<f64, N>::from_table(table).map_err(|_| ClosedFormIkError::JointCount { dof: N })?;
    let Nominal { geometry: g, plan, deviation } = Geometry::new(&chain).nominal()?;
    let axes = axes(&g, None);
    let mut dag = Dag::new();
    crate::kinematics::name_cells(&mut dag, table);
    dag.name_quantity(g.scale, "scale");
    let mut sym = Sym { dag: &mut dag, scale: g.scale };
    let (candidates, task) = solver(&mut sym, &axes, &plan, deviation.is_some());
    let labelling = Some(Labelling::of(&g, &plan));
    Ok(IkModel { dag, family: plan.family(), candidates, task, scale: g.scale, kinds: axes.kind, free: None, labelling, deviation })
}

/// The closed-form solver of `table`, or why its table is in no family.
///
/// # Errors
/// The runtime's [`ClosedFormIkError`] naming the condition that fails.
pub fn model(table: &DhTable) -> Result<IkModel, ClosedFormIkError> {
    with_dof!(table.dof(), model_n(table), Err(ClosedFormIkError::JointCount { dof: table.dof() }))
}

/// The index (from 0) of the joint named `name`, or a message naming the table's joints.
///
/// # Errors
/// "the table has no joint "A9" (its joints: A1, …, A7)".
pub fn joint_named(table: &DhTable, name: &str) -> Result<usize, String> {
    table.joints.iter().position(|j| j.name == name).ok_or_else(|| {
        let names: Vec<&str> = table.joints.iter().map(|j| j.name.as_str()).collect();
        format!("the table has no joint {name:?} (its joints: {})", names.join(", "))
    })
}

/// The closed-form solver of the 7-joint `table` with joint `free` (from 0) held at
/// q_free (`ik_all_free`): the six other joints' family with F = Δ_free(q_free) kept
/// in the product (see `held.rs`), each candidate q with q_free at `free`.
///
/// # Errors
/// [`ClosedFormIkError::JointCount`] for a table of other than 7 joints,
/// [`ClosedFormIkError::NoSuchJoint`], the six other joints' reason, or
/// [`ClosedFormIkError::HeldJointPlacement`].
pub fn model_free(table: &DhTable, free: usize) -> Result<IkModel, ClosedFormIkError> {
    let chain = DhChain::<f64, 7>::from_table(table).map_err(|_| ClosedFormIkError::JointCount { dof: table.dof() })?;
    let g = Geometry::new(&chain);
    let (six, plan, slot) = held::reduced(&g, free)?;
    let mut dag = Dag::new();
    crate::kinematics::name_cells(&mut dag, table);
    dag.name_quantity(six.scale, "scale");
    let mut sym = Sym { dag: &mut dag, scale: six.scale };
    let held = held::Held::new(&mut sym, &g, free, slot);
    let axes = axes(&six, Some(held));
    let (mut candidates, task) = solver(&mut sym, &axes, &plan, false);
    let q_free = sym.dag.var(crate::expr::Var::Free);
    let held_cs = held.cos_sin();
    for c in &mut candidates {
        c.q.insert(free, q_free);
        c.cs.insert(free, held_cs);
    }
    Ok(IkModel { dag, family: plan.family(), candidates, task, scale: six.scale, kinds: g.kind.to_vec(), free: Some(free), labelling: None, deviation: None })
}
