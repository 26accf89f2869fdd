//! The generated functions of a robot as DAG roots: each function's outputs, in the
//! parts (lecture quantities) that its code computes one after the other, and the
//! outputs that are named quantities (`px`, `r11`). Counting and emission both read
//! this list, so the counts are of exactly what is emitted.

use crate::dynamics::{DynamicsModel, RegressorModel};
use crate::expr::{Dag, Id, OpCounts};
use crate::kinematics::KinematicsModel;

/// A lecture quantity of a generated function: its label and outputs.
#[derive(Clone, Debug)]
pub struct Part {
    /// The quantity, in the lecture's names (`K(q): position`).
    pub label: String,
    /// Its outputs.
    pub roots: Vec<Id>,
}

/// One generated function.
#[derive(Clone, Debug)]
pub struct Function {
    /// Its name in DESIGN.md (`fk`, `forward_dynamics`, …).
    pub name: &'static str,
    /// What it computes, part by part.
    pub parts: Vec<Part>,
    /// Outputs that are a named quantity, with the name their `let` gets.
    pub named: Vec<(Id, String)>,
}

impl Function {
    /// Every output, part by part.
    #[must_use]
    pub fn roots(&self) -> Vec<Id> {
        self.parts.iter().flat_map(|p| p.roots.iter().copied()).collect()
    }

    /// The operations of its code.
    #[must_use]
    pub fn count(&self, dag: &Dag) -> OpCounts {
        dag.count(&self.roots())
    }
}

fn part(label: impl Into<String>, roots: &[Id]) -> Part {
    Part { label: label.into(), roots: roots.to_vec() }
}

/// Rotation and position of a homogeneous matrix's top rows, as two parts.
fn pose_parts(name: &str, top: &[Id; 12]) -> [Part; 2] {
    let pick = |position: bool| (0..12).filter(|e| (e % 4 == 3) == position).map(|e| top[e]).collect();
    [Part { label: format!("{name}: rotation"), roots: pick(false) }, Part { label: format!("{name}: position"), roots: pick(true) }]
}

/// `r11` … `r33` and `px`, `py`, `pz` of a pose's top rows, row-major.
fn pose_names(top: &[Id; 12]) -> Vec<(Id, String)> {
    let name = |e: usize| match e % 4 {
        3 => format!("p{}", ["x", "y", "z"][e / 4]),
        c => format!("r{}{}", e / 4 + 1, c + 1),
    };
    top.iter().enumerate().map(|(e, &id)| (id, name(e))).collect()
}

/// `fk` (K(q)), `frames` (⁰T_i), `jacobian` (J, column by column), `fk_jacobian`
/// (K and J in one body) and `jacobian_dot_qd` (J̇ q̇).
#[must_use]
pub fn kinematics(model: &KinematicsModel) -> Vec<Function> {
    let frames = model.frames.iter().enumerate().flat_map(|(i, f)| pose_parts(&format!("⁰T_{}", i + 1), f)).collect();
    let columns: Vec<Part> = model.jacobian.iter().enumerate().map(|(i, c)| part(format!("J: column {}", i + 1), c)).collect();
    vec![
        Function { name: "fk", parts: pose_parts("K(q)", &model.fk).to_vec(), named: pose_names(&model.fk) },
        Function { name: "frames", parts: frames, named: Vec::new() },
        Function { name: "jacobian", parts: columns.clone(), named: Vec::new() },
        Function {
            name: "fk_jacobian",
            parts: [pose_parts("K(q)", &model.fk).to_vec(), columns].concat(),
            named: pose_names(&model.fk),
        },
        Function {
            name: "jacobian_dot_qd",
            parts: vec![part("J̇ q̇ = [Σ_i (ω_{i−1} + ω_i) × J_v,i q̇_i; Σ_i ω_{i−1} × ω_i]", &model.jacobian_dot_qd)],
            named: Vec::new(),
        },
    ]
}

/// The nodes of `ids` that `roots` depend on: the Christoffel symbols that C reads (a
/// symbol −x enters C as −(x q̇_k), so its own node is not computed), the entries of
/// D and the bias that the forward-dynamics solve reads.
fn used(dag: &Dag, ids: &[Id], roots: &[Id]) -> Vec<Id> {
    let live = dag.live(roots);
    ids.iter().copied().filter(|id| live[id.index()]).collect()
}

/// The entries of D that a solve with roots `solve` reads through its own nodes (D_ij − …
/// of a negated D_ij is −(…)), after D's diagonal, which the pivot test reads.
fn d_read(model: &DynamicsModel, solve: &[Id]) -> Vec<Id> {
    let n = model.dof;
    let diagonal = (0..n).map(|j| model.mass_matrix[j * n + j]);
    diagonal.chain(used(&model.dag, &model.mass_matrix, solve)).collect()
}

/// `pivN` of each pivot p_N.
fn pivot_names(model: &DynamicsModel) -> impl Iterator<Item = (Id, String)> + '_ {
    model.forward_dynamics.pivots.iter().enumerate().map(|(j, &p)| (p, format!("piv{}", j + 1)))
}

/// `mass_matrix` (D), `coriolis` (C), `gravity` (G), `inverse_dynamics` (τ), `bias`
/// (C q̇ + G) and `forward_dynamics` (q̈), whose roots include the pivots and D, which its code tests.
#[must_use]
pub fn dynamics(model: &DynamicsModel) -> Vec<Function> {
    let fd = &model.forward_dynamics;
    let function = |name, parts| Function { name, parts, named: Vec::new() };
    let qdd = fd.qdd.iter().enumerate().map(|(i, &x)| (x, format!("qdd{}", i + 1)));
    let solve = [fd.pivots.as_slice(), &fd.qdd].concat();
    vec![
        function("mass_matrix", vec![part("D(q)", &model.mass_matrix)]),
        function("coriolis", vec![part("Christoffel symbols c_ijk", &used(&model.dag, &model.christoffel, &model.coriolis)), part("C(q, q̇): C_ij = Σ_k c_ijk q̇_k", &model.coriolis)]),
        function("gravity", vec![part("G(q)", &model.gravity)]),
        function("inverse_dynamics", vec![part("τ = D q̈ + C q̇ + G, by Newton–Euler", &model.inverse_dynamics)]),
        function("bias", vec![part("b = C q̇ + G = τ(q, q̇, 0), by Newton–Euler", &model.bias)]),
        Function {
            name: "forward_dynamics",
            parts: vec![
                part("D(q)", &d_read(model, &solve)),
                part("C q̇ + G", &used(&model.dag, &model.bias, &solve)),
                part("q̈ = D⁻¹ (τ − C q̇ − G), by D = L diag(p) Lᵀ", &solve),
            ],
            named: pivot_names(model).chain(qdd).collect(),
        },
    ]
}

/// `inverse_dynamics_derivatives` (∂τ/∂q, ∂τ/∂q̇), `mass_matrix_inverse` (D⁻¹) and
/// `forward_dynamics_derivatives` (∂q̈/∂q, ∂q̈/∂q̇, D⁻¹), the last two with the pivots
/// and D's diagonal among their roots, which their code tests.
#[must_use]
pub fn derivatives(model: &DynamicsModel) -> Vec<Function> {
    let (fd, dv) = (&model.forward_dynamics, &model.derivatives);
    let inverse = [fd.pivots.as_slice(), &dv.mass_matrix_inverse].concat();
    let solved = [inverse.as_slice(), &dv.dqdd_dq, &dv.dqdd_dqd].concat();
    let qdd = fd.qdd.iter().enumerate().map(|(i, &x)| (x, format!("qdd{}", i + 1)));
    vec![
        Function {
            name: "inverse_dynamics_derivatives",
            parts: vec![
                part("∂τ/∂q, by differentiating the Newton–Euler τ", &dv.dtau_dq),
                part(if dv.dtau_dqd_by_symbols { "∂τ/∂q̇ = 2 C(q, q̇), by the Christoffel symbols" } else { "∂τ/∂q̇" }, &dv.dtau_dqd),
            ],
            named: Vec::new(),
        },
        Function {
            name: "mass_matrix_inverse",
            parts: vec![part("D(q)", &d_read(model, &inverse)), part("D⁻¹ = Lᵀ⁻¹ diag(p)⁻¹ L⁻¹, by D = L diag(p) Lᵀ", &inverse)],
            named: pivot_names(model).collect(),
        },
        Function {
            name: "forward_dynamics_derivatives",
            parts: vec![
                part("D(q)", &d_read(model, &solved)),
                part("C q̇ + G", &used(&model.dag, &model.bias, &solved)),
                part("q̈ = D⁻¹ (τ − C q̇ − G), by D = L diag(p) Lᵀ", &used(&model.dag, &[fd.pivots.as_slice(), &fd.qdd].concat(), &solved)),
                part("D⁻¹", &inverse),
                part("∂q̈/∂q = −D⁻¹ ∂τ/∂q at q̈", &dv.dqdd_dq),
                part("∂q̈/∂q̇ = −D⁻¹ ∂τ/∂q̇ at q̈", &dv.dqdd_dqd),
            ],
            named: pivot_names(model).chain(qdd).collect(),
        },
    ]
}

/// `regressor` (Y, N × 10 N) and `base_regressor` (Y_b, N × B, the columns of Y that the
/// base parameters keep), each row by row.
#[must_use]
pub fn regressor(model: &RegressorModel) -> Vec<Function> {
    let rows = |ids: &[Id], label: &str| -> Vec<Part> {
        let width = ids.len() / model.dof.max(1);
        ids.chunks(width.max(1)).enumerate().map(|(i, row)| part(format!("{label}: row {}", i + 1), row)).collect()
    };
    vec![
        Function { name: "regressor", parts: rows(&model.regressor, "Y = ∂τ/∂π, by differentiating the Newton–Euler τ"), named: Vec::new() },
        Function { name: "base_regressor", parts: rows(&model.base_regressor(), "Y_b, the independent columns of Y"), named: Vec::new() },
    ]
}
