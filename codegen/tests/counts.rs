//! Operation counts of the emitted code for known robots (counted from the final DAG
//! of what is printed), pinned exactly: a regression of one operation fails, and an
//! improvement updates this table in the same commit. `docs/ops.md` lists every robot.

mod common;

use denavit_codegen::{op_counts, OpCounts};
use denavit_runtime::DhTable;

fn of(table: &DhTable, f: &str) -> OpCounts {
    op_counts(table).unwrap().into_iter().find(|(n, _)| *n == f).unwrap().1
}

fn robot(name: &str) -> DhTable {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../robots/{name}.toml"));
    DhTable::from_path(&path).unwrap()
}

/// (robot, function, [add, mul, neg, div, sqrt, sin_cos, atan2]) as reached.
const PINNED: [(&str, &str, [usize; 7]); 67] = [
    // closed-form IK: the straight-line code of every candidate, with the cosines and
    // sines its K(q) check takes
    ("scara", "ik_all", [33, 51, 2, 3, 4, 0, 5]),
    ("puma560", "ik_all", [246, 452, 78, 24, 35, 8, 30]),
    ("ur5", "ik_all", [274, 396, 27, 16, 25, 6, 28]),
    ("scara", "fk", [5, 4, 1, 0, 0, 3, 0]),
    ("scara", "frames", [5, 4, 3, 0, 0, 3, 0]),
    ("scara", "jacobian", [3, 4, 2, 0, 0, 2, 0]),
    ("scara", "fk_jacobian", [5, 4, 3, 0, 0, 3, 0]),
    ("scara", "jacobian_dot_qd", [7, 12, 2, 0, 0, 2, 0]),
    ("scara", "mass_matrix", [2, 2, 0, 0, 0, 1, 0]),
    ("scara", "coriolis", [1, 3, 2, 0, 0, 1, 0]),
    ("scara", "gravity", [0, 0, 0, 0, 0, 0, 0]),
    ("scara", "inverse_dynamics", [16, 20, 0, 0, 0, 1, 0]),
    ("scara", "bias", [6, 12, 0, 0, 0, 1, 0]),
    ("scara", "forward_dynamics", [21, 30, 0, 3, 0, 1, 0]),
    ("puma560", "fk", [23, 48, 4, 0, 0, 6, 0]),
    ("puma560", "frames", [25, 55, 13, 0, 0, 6, 0]),
    ("puma560", "jacobian", [13, 32, 9, 0, 0, 5, 0]),
    ("puma560", "fk_jacobian", [29, 64, 13, 0, 0, 6, 0]),
    ("puma560", "jacobian_dot_qd", [59, 85, 3, 0, 0, 5, 0]),
    ("puma560", "mass_matrix", [82, 105, 0, 0, 0, 4, 0]),
    ("puma560", "coriolis", [244, 300, 4, 0, 0, 4, 0]),
    ("puma560", "gravity", [8, 12, 3, 0, 0, 4, 0]),
    ("puma560", "inverse_dynamics", [142, 194, 0, 0, 0, 5, 0]),
    ("puma560", "bias", [122, 182, 1, 0, 0, 5, 0]),
    ("puma560", "forward_dynamics", [273, 373, 0, 6, 0, 5, 0]),
    ("ur5", "fk", [22, 39, 4, 0, 0, 6, 0]),
    ("ur5", "frames", [24, 50, 12, 0, 0, 6, 0]),
    ("ur5", "jacobian", [15, 34, 12, 0, 0, 5, 0]),
    ("ur5", "fk_jacobian", [33, 58, 14, 0, 0, 6, 0]),
    ("ur5", "jacobian_dot_qd", [80, 100, 0, 0, 0, 5, 0]),
    ("ur5", "mass_matrix", [83, 111, 0, 0, 0, 5, 0]),
    ("ur5", "coriolis", [283, 351, 5, 0, 0, 5, 0]),
    ("ur5", "gravity", [7, 7, 4, 0, 0, 4, 0]),
    ("ur5", "inverse_dynamics", [144, 197, 0, 0, 0, 5, 0]),
    ("ur5", "bias", [125, 185, 0, 0, 0, 5, 0]),
    ("ur5", "forward_dynamics", [278, 382, 0, 6, 0, 5, 0]),
    ("iiwa7", "fk", [37, 77, 1, 0, 0, 7, 0]),
    ("iiwa7", "frames", [35, 71, 11, 0, 0, 7, 0]),
    ("iiwa7", "jacobian", [40, 89, 11, 0, 0, 6, 0]),
    ("iiwa7", "fk_jacobian", [58, 122, 12, 0, 0, 7, 0]),
    ("iiwa7", "jacobian_dot_qd", [122, 188, 0, 0, 0, 6, 0]),
    ("iiwa7", "mass_matrix", [99, 143, 8, 0, 0, 5, 0]),
    ("iiwa7", "coriolis", [492, 643, 5, 0, 0, 5, 0]),
    ("iiwa7", "gravity", [20, 37, 2, 0, 0, 5, 0]),
    ("iiwa7", "inverse_dynamics", [175, 240, 0, 0, 0, 6, 0]),
    ("iiwa7", "bias", [161, 233, 2, 0, 0, 6, 0]),
    ("iiwa7", "forward_dynamics", [364, 502, 0, 7, 0, 6, 0]),
    // the derivatives: ∂τ/∂q by τ differentiated on the DAG, ∂τ/∂q̇ = 2 C by the
    // Christoffel symbols, solves with the LDLᵀ factors
    ("scara", "inverse_dynamics_derivatives", [14, 22, 3, 0, 0, 1, 0]),
    ("scara", "mass_matrix_inverse", [11, 17, 2, 3, 0, 1, 0]),
    ("scara", "forward_dynamics_derivatives", [52, 80, 5, 3, 0, 1, 0]),
    ("puma560", "inverse_dynamics_derivatives", [637, 808, 6, 0, 0, 5, 0]),
    ("puma560", "mass_matrix_inverse", [170, 225, 6, 6, 0, 4, 0]),
    ("puma560", "forward_dynamics_derivatives", [1231, 1515, 16, 6, 0, 5, 0]),
    ("ur5", "inverse_dynamics_derivatives", [677, 834, 6, 0, 0, 5, 0]),
    ("ur5", "mass_matrix_inverse", [172, 231, 5, 6, 0, 5, 0]),
    ("ur5", "forward_dynamics_derivatives", [1307, 1585, 17, 6, 0, 5, 0]),
    ("iiwa7", "inverse_dynamics_derivatives", [1266, 1647, 14, 0, 0, 6, 0]),
    ("iiwa7", "mass_matrix_inverse", [245, 332, 8, 7, 0, 5, 0]),
    ("iiwa7", "forward_dynamics_derivatives", [2088, 2593, 20, 7, 0, 6, 0]),
    // the regressor: τ with π as symbols differentiated by π; Y_b its independent columns
    ("scara", "regressor", [34, 50, 5, 0, 0, 2, 0]),
    ("scara", "base_regressor", [26, 38, 5, 0, 0, 2, 0]),
    ("puma560", "regressor", [537, 807, 38, 0, 0, 5, 0]),
    ("puma560", "base_regressor", [377, 566, 28, 0, 0, 5, 0]),
    ("ur5", "regressor", [520, 798, 25, 0, 0, 5, 0]),
    ("ur5", "base_regressor", [369, 557, 17, 0, 0, 5, 0]),
    ("iiwa7", "regressor", [589, 967, 127, 0, 0, 6, 0]),
    ("iiwa7", "base_regressor", [441, 702, 91, 0, 0, 6, 0]),
];

#[test]
fn counts_are_pinned_exactly() {
    let mut wrong = Vec::new();
    for (name, function, [add, mul, neg, div, sqrt, sin_cos, atan2]) in PINNED {
        let got = of(&robot(name), function);
        let want = OpCounts { add, mul, neg, div, sqrt, sin_cos, atan2 };
        if got != want {
            wrong.push(format!("{name} {function}: {got:?}, pinned {want:?}"));
        }
    }
    assert!(wrong.is_empty(), "counts changed (update PINNED and docs/ops.md):\n{}", wrong.join("\n"));
}

#[test]
fn scara_fk_is_the_lectures_three_sin_cos_four_mul_five_add() {
    let c = of(&common::scara(), "fk");
    assert_eq!((c.sin_cos, c.mul, c.add), (3, 4, 5), "{c:?}");
}

#[test]
fn counts_are_listed_for_each_function_without_division() {
    let c = op_counts(&common::panda()).unwrap();
    let names: Vec<_> = c.iter().map(|(n, _)| *n).collect();
    // No inertial data: kinematics, and the regressor, which needs none.
    assert_eq!(names, ["fk", "frames", "jacobian", "fk_jacobian", "jacobian_dot_qd", "regressor", "base_regressor"]);
    assert!(c.iter().all(|(_, c)| c.div == 0 && c.sqrt == 0));
    assert_eq!(c.iter().map(|(_, c)| c.sin_cos).collect::<Vec<_>>(), [7, 7, 6, 7, 6, 6, 6]);
}

/// `fk_jacobian` is one body: every robot's costs no more `sin_cos` than its `fk`, and
/// fewer operations than `fk` and `jacobian` apart, no fewer than either.
#[test]
fn fk_jacobian_computes_each_sin_cos_once() {
    for name in ["scara", "puma560", "stanford", "ur5", "panda", "iiwa7", "planar2r", "planar3r"] {
        let t = robot(name);
        let [fk, jacobian, both] = ["fk", "jacobian", "fk_jacobian"].map(|f| of(&t, f));
        let ops = |c: OpCounts| c.add + c.mul + c.neg;
        assert_eq!(both.sin_cos, fk.sin_cos, "{name}: {both:?}, fk {fk:?}");
        assert!(ops(both) < ops(fk) + ops(jacobian), "{name}: {both:?}, fk {fk:?}, jacobian {jacobian:?}");
        assert!(ops(both) >= ops(fk).max(ops(jacobian)), "{name}: {both:?}");
    }
}
