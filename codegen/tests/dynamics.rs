//! The symbolic dynamics: the DAG evaluated numerically against `DhChain`'s Dynamics
//! (a second algorithm: spatial CRBA/RNEA and the pseudo-inertia Christoffel C), and
//! physical properties checked on the DAG's values alone: D symmetric positive
//! definite, Ḋ − 2C skew (Ḋ by central differences), τ = D q̈ + C q̇ + G.

mod common;

use std::f64::consts::FRAC_PI_2 as H;

use denavit_codegen::check::check_dynamics;
use denavit_codegen::dynamics::{self, DynamicsModel};
use denavit_codegen::expr::{Id, Var};
use denavit_codegen::{generate, op_counts, GenerateError, OpCounts};
use denavit_runtime::nalgebra::DMatrix;
use denavit_runtime::{Convention, DhTable, Joint, Transform};
use proptest::prelude::*;

/// PUMA 560 with Corke's inertial parameters.
fn puma() -> DhTable {
    let mut t = common::puma();
    let m = [0.0, 17.4, 4.8, 0.82, 0.34, 0.09];
    let r = [[0.0, 0.0, 0.0], [-0.3638, 0.006, 0.2275], [-0.0203, -0.0141, 0.070], [0.0, 0.019, 0.0], [0.0; 3], [0.0, 0.0, 0.032]];
    let i = [[0.0, 0.35, 0.0], [0.13, 0.524, 0.539], [0.066, 0.086, 0.0125], [1.8e-3, 1.3e-3, 1.8e-3], [0.3e-3, 0.4e-3, 0.3e-3], [0.15e-3, 0.15e-3, 0.04e-3]];
    for (k, j) in t.joints.iter_mut().enumerate() {
        *j = j.clone().with_inertial(m[k], r[k], [i[k][0], i[k][1], i[k][2], 0.0, 0.0, 0.0]);
    }
    t.gravity = [0.0, 0.0, -9.81];
    t
}

/// A Panda-like modified-DH 7-DoF arm with full inertia tensors.
fn panda() -> DhTable {
    let mut t = common::panda();
    let m = [4.97, 0.65, 3.23, 3.59, 1.23, 1.67, 0.74];
    let r = [[3.9e-3, 2.1e-3, -0.048], [-3.1e-3, -0.029, 0.037], [0.027, 0.039, -0.067], [-0.053, 0.104, 0.027], [-0.012, 0.041, -0.038], [0.060, -0.014, -0.010], [0.010, -4.3e-3, 0.062]];
    for (k, j) in t.joints.iter_mut().enumerate() {
        let s = 0.01 * (k as f64 + 1.0);
        *j = j.clone().with_inertial(m[k], r[k], [0.7 * s + 0.01, 0.6 * s + 0.01, 0.5 * s + 0.01, 1e-4, -2e-4, 3e-4 * s]);
    }
    t
}

/// A SCARA-like table with a prismatic third joint.
fn scara() -> DhTable {
    let mut t = common::scara();
    let m = [5.0, 3.0, 1.0, 0.5];
    let r = [[-0.06, 0.0, 0.0], [-0.1, 0.01, 0.0], [0.0, 0.0, -0.1], [0.0, 0.0, 0.02]];
    for (k, j) in t.joints.iter_mut().enumerate() {
        *j = j.clone().with_inertial(m[k], r[k], [0.02, 0.03, 0.04, 0.001, 0.0, 0.0]);
    }
    t
}

fn values(m: &DynamicsModel, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
    m.dag.values(&|v| match v {
        Var::Q(i) => q[usize::from(i)],
        Var::Qd(i) => qd[usize::from(i)],
        Var::Qdd(i) => qdd[usize::from(i)],
        Var::Tau(_) | Var::Param(_) | Var::Target(_) | Var::Eps | Var::AxisEps | Var::Free => f64::NAN,
    })
}

fn matrix(v: &[f64], ids: &[Id], n: usize) -> DMatrix<f64> {
    DMatrix::from_row_iterator(n, n, ids.iter().map(|id| v[id.index()]))
}

/// Configurations from a small linear congruential generator.
fn configs(n: usize, count: usize, seed: u64) -> Vec<[Vec<f64>; 3]> {
    let mut s = seed;
    let mut next = move || {
        s = s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (s >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
    };
    (0..count).map(|_| [0, 1, 2].map(|_| (0..n).map(|_| next()).collect())).collect()
}

/// D symmetric positive definite, Ḋ − 2C skew, τ = D q̈ + C q̇ + G, all from DAG values.
fn assert_properties(table: &DhTable, m: &DynamicsModel) {
    let n = table.dof();
    for [q, qd, qdd] in configs(n, 20, 7) {
        let v = values(m, &q, &qd, &qdd);
        let d = matrix(&v, &m.mass_matrix, n);
        let c = matrix(&v, &m.coriolis, n);
        let scale = 1.0 + d.norm();
        assert!((&d - d.transpose()).norm() <= 1e-12 * scale, "D not symmetric: {d}");
        assert!(d.clone().cholesky().is_some(), "D not positive definite at {q:?}: {d}");
        let h = 1e-5;
        let shifted = |sign: f64| {
            let qs: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + sign * h * b).collect();
            matrix(&values(m, &qs, &qd, &qdd), &m.mass_matrix, n)
        };
        let d_dot = (shifted(1.0) - shifted(-1.0)) / (2.0 * h);
        let n_mat = &d_dot - 2.0 * &c;
        let skew_err = (&n_mat + n_mat.transpose()).norm();
        assert!(skew_err <= 1e-6 * (1.0 + d_dot.norm() + c.norm()), "Ḋ − 2C not skew ({skew_err}) at {q:?}");
        let tau = DMatrix::from_iterator(n, 1, m.inverse_dynamics.iter().map(|id| v[id.index()]));
        let g = DMatrix::from_iterator(n, 1, m.gravity.iter().map(|id| v[id.index()]));
        let (qdv, qddv) = (DMatrix::from_column_slice(n, 1, &qd), DMatrix::from_column_slice(n, 1, &qdd));
        let lhs = &d * qddv + &c * qdv + g;
        assert!((&tau - &lhs).norm() <= 1e-10 * (1.0 + tau.norm()), "τ ≠ D q̈ + C q̇ + G: {tau} vs {lhs}");
    }
}

fn check_robot(table: &DhTable) {
    let m = dynamics::model(table).expect("table has inertia");
    check_dynamics(table, &m, 1e-10, 64).unwrap();
    assert_properties(table, &m);
}

#[test]
fn puma_dag_equals_runtime_and_satisfies_properties() {
    check_robot(&puma());
}

#[test]
fn panda_dag_equals_runtime_and_satisfies_properties() {
    check_robot(&panda());
}

#[test]
fn scara_with_prismatic_joint_dag_equals_runtime_and_satisfies_properties() {
    check_robot(&scara());
}

#[test]
fn a_parameter_far_below_the_largest_is_kept() {
    // A 1e-13 kg·m² disc as the PUMA's link 6, 1e-13 of link 1's I_yy = 0.35: D_66 is
    // its I_zz, exactly, and the self-check (at 1e-10) sees no difference.
    let mut t = puma();
    t.joints[5] = t.joints[5].clone().with_inertial(1e-9, [0.0; 3], [0.5e-13, 0.5e-13, 1e-13, 0.0, 0.0, 0.0]);
    let m = dynamics::model(&t).unwrap();
    for [q, qd, qdd] in configs(6, 5, 11) {
        assert_eq!(values(&m, &q, &qd, &qdd)[m.mass_matrix[35].index()], 1e-13, "D_66 at {q:?}");
    }
    check_dynamics(&t, &m, 1e-10, 8).unwrap();
}

#[test]
fn no_dynamics_without_inertia_of_every_link() {
    let mut t = puma();
    t.joints[3].inertial = None;
    assert!(dynamics::model(&t).is_none());
    assert!(matches!(op_counts(&t), Err(GenerateError::Table(_))));
    let t = common::puma();
    assert!(dynamics::model(&t).is_none());
    let names: Vec<_> = op_counts(&t).unwrap().into_iter().map(|(n, _)| n).collect();
    // The regressor needs no inertial data.
    assert_eq!(names, ["fk", "frames", "jacobian", "fk_jacobian", "jacobian_dot_qd", "ik_all", "regressor", "base_regressor"]);
}

fn count_of(table: &DhTable, f: &str) -> OpCounts {
    op_counts(table).unwrap().into_iter().find(|(n, _)| *n == f).unwrap().1
}

#[test]
fn puma_counts() {
    let t = puma();
    let names: Vec<_> = op_counts(&t).unwrap().into_iter().map(|(n, _)| n).collect();
    assert_eq!(
        names,
        ["fk", "frames", "jacobian", "fk_jacobian", "jacobian_dot_qd", "mass_matrix", "coriolis", "gravity", "inverse_dynamics", "bias", "forward_dynamics", "inverse_dynamics_derivatives", "mass_matrix_inverse", "forward_dynamics_derivatives", "ik_all", "regressor", "base_regressor"]
    );
    let d = count_of(&t, "mass_matrix");
    assert!(d.mul <= 112 && d.add <= 90, "{d:?}");
    let c = count_of(&t, "coriolis");
    assert!(c.mul <= 312 && c.add <= 255, "{c:?}");
    let g = count_of(&t, "gravity");
    assert!(g.mul <= 12 && g.add <= 8, "{g:?}");
    let tau = count_of(&t, "inverse_dynamics");
    assert!(tau.mul <= 194 && tau.add <= 145, "{tau:?}");
    let fd = count_of(&t, "forward_dynamics");
    assert!(fd.mul <= 381 && fd.div == 6 && fd.sqrt == 0, "{fd:?}");
    // The derivatives share τ's subexpressions: ∂τ/∂q and ∂τ/∂q̇ (2N = 12 directions) cost
    // less than 6 τ; D⁻¹ and the forward derivatives divide only by the pivots.
    let ops = |c: OpCounts| c.add + c.mul + c.neg;
    let dtau = count_of(&t, "inverse_dynamics_derivatives");
    assert!(ops(dtau) < 6 * ops(tau) && dtau.div == 0, "{dtau:?}");
    let minv = count_of(&t, "mass_matrix_inverse");
    assert!(minv.div == 6 && minv.sqrt == 0, "{minv:?}");
    let dfd = count_of(&t, "forward_dynamics_derivatives");
    assert!(ops(dfd) < ops(dtau) + ops(minv) + 2 * ops(fd) && dfd.div == 6, "{dfd:?}");
}

#[test]
fn emitted_dynamics_parse_and_are_documented() {
    for t in [puma(), panda(), scara()] {
        let g = generate(&t, &proc_macro2::Ident::new("Robot", proc_macro2::Span::call_site())).unwrap();
        let file: syn::File = syn::parse2(g.items).unwrap();
        let names: Vec<String> = file
            .items
            .iter()
            .filter_map(|i| match i {
                syn::Item::Impl(imp) => Some(imp),
                _ => None,
            })
            .flat_map(|imp| imp.items.iter())
            .filter_map(|i| match i {
                syn::ImplItem::Fn(f) => Some(f.sig.ident.to_string()),
                _ => None,
            })
            .collect();
        for f in ["mass_matrix", "coriolis", "gravity", "inverse_dynamics", "try_forward_dynamics"] {
            assert!(names.iter().any(|n| n == f), "{f} missing in {names:?}");
            assert!(f == "try_forward_dynamics" || g.doc.contains(&format!("`{f}`")), "{f} not in doc");
        }
        assert!(g.doc.contains("`forward_dynamics`"));
    }
}

#[test]
fn self_check_names_function_and_entry() {
    let t = puma();
    let mut m = dynamics::model(&t).unwrap();
    m.gravity[2] = m.gravity[1];
    match check_dynamics(&t, &m, 1e-9, 4) {
        Err(GenerateError::SelfCheck(s)) => assert!(s.starts_with("gravity[(2, 0)]"), "{s}"),
        other => panic!("{other:?}"),
    }
}

fn random_table() -> impl Strategy<Value = DhTable> {
    let joint = (
        any::<bool>(),
        [-3.0..3.0f64, -0.5..0.5, -0.5..0.5],
        prop_oneof![Just(0.0), Just(H), Just(-H), -3.0..3.0f64],
        0.1..5.0f64,
        [-0.2..0.2f64, -0.2..0.2, -0.2..0.2],
        [0.01..0.1f64, 0.01..0.1, 0.01..0.1],
        [-0.004..0.004f64, -0.004..0.004, -0.004..0.004],
    );
    (
        prop::collection::vec(joint, 1..=6),
        any::<bool>(),
        [-1.0..1.0f64, -1.0..1.0, -1.0..1.0],
        [-10.0..10.0f64, -10.0..10.0, -10.0..10.0],
    )
        .prop_map(|(joints, modified, rpy, gravity)| {
            let conv = if modified { Convention::Modified } else { Convention::Standard };
            let rows = joints.into_iter().map(|(prismatic, [theta, d, a], alpha, m, com, diag, off)| {
                let j = if prismatic { Joint::prismatic(theta, d, a, alpha) } else { Joint::revolute(theta, d, a, alpha) };
                // A diagonal dominant tensor: positive definite and triangle inequalities hold.
                let s = diag[0] + diag[1] + diag[2];
                j.with_inertial(m, com, [s - diag[0], s - diag[1], s - diag[2], off[0], off[1], off[2]])
            });
            let mut t = DhTable::new("random", conv).with_joints(rows).unwrap();
            t.base = Some(Transform { xyz: [0.1, -0.2, 0.3], rpy });
            t.gravity = gravity;
            t
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn random_tables_dag_equals_runtime_and_satisfies_properties(t in random_table()) {
        let m = dynamics::model(&t).unwrap();
        check_dynamics(&t, &m, 1e-10, 16).unwrap();
        assert_properties(&t, &m);
    }
}

#[test]
#[ignore = "prints figures"]
fn print_counts() {
    for t in [puma(), panda(), scara()] {
        let start = std::time::Instant::now();
        let g = generate(&t, &proc_macro2::Ident::new("Robot", proc_macro2::Span::call_site())).unwrap();
        let elapsed = start.elapsed();
        let file: syn::File = syn::parse2(g.items).unwrap();
        let lines = prettyplease::unparse(&file).lines().count();
        eprintln!("{}: generate {elapsed:?}, {lines} lines\n{}", t.name, g.doc);
        if t.name.as_str() == "PUMA 560" {
            std::fs::write("/tmp/puma_gen.rs", prettyplease::unparse(&file)).unwrap();
        }
    }
}

/// The live nodes of `roots` that compute a value another live node computes (equal or
/// opposite at two configurations, to 1e-12 relative), as pairs of printed nodes.
fn built_twice(model: &DynamicsModel, roots: &[Id]) -> Vec<String> {
    let dag = &model.dag;
    let live = dag.live(roots);
    let at = |seed: f64| {
        dag.values(&move |v: Var| match v {
            Var::Q(i) => 0.37 * seed + 0.61 * f64::from(i),
            Var::Qd(i) => 0.23 * seed - 0.41 * f64::from(i),
            Var::Qdd(i) => 0.19 * seed + 0.29 * f64::from(i),
            _ => 0.7 * seed,
        })
    };
    let (v1, v2) = (at(1.0), at(2.3));
    let arithmetic: Vec<usize> = (0..dag.nodes().len())
        .filter(|&i| live[i] && !matches!(dag.nodes()[i], denavit_codegen::expr::Node::Const(_) | denavit_codegen::expr::Node::Var(_) | denavit_codegen::expr::Node::Neg(_)))
        .collect();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-300);
    let mut found = Vec::new();
    for (n, &i) in arithmetic.iter().enumerate() {
        for &j in &arithmetic[n + 1..] {
            let same = close(v1[i], v1[j]) && close(v2[i], v2[j]);
            let opposite = close(v1[i], -v1[j]) && close(v2[i], -v2[j]);
            if same || opposite {
                found.push(format!("{:?} and {:?}", dag.nodes()[i], dag.nodes()[j]));
            }
        }
    }
    found
}

/// Newton–Euler's intermediates and D, C of the PUMA: no value is built twice (a + (b − a)
/// is b, (z s)² + (z c)² is z², k·x and −k·x one node, a·(k b) and b·(k a) one node,
/// the moved inertia's symmetric halves once, k − k·x beside k·x, not k·(1 − x)).
#[test]
fn puma_dynamics_build_no_value_twice() {
    let m = dynamics::model(&robot_file("puma560")).unwrap();
    for (name, roots) in [("inverse_dynamics", &m.inverse_dynamics), ("mass_matrix", &m.mass_matrix), ("coriolis", &m.coriolis)] {
        let twice = built_twice(&m, roots);
        assert!(twice.is_empty(), "{name}: {twice:#?}");
    }
}

/// The PUMA's C takes the sines and cosines of the angle sums its Christoffel symbols
/// contract to (q2 + q3, 2q2 + q3, q2 + 2q3) by angle addition from those of q2 and q3:
/// one `sin_cos` per joint angle it uses (q2 … q5), none more.
#[test]
fn puma_coriolis_takes_no_sin_cos_beyond_the_joints() {
    let c = op_counts(&robot_file("puma560")).unwrap().into_iter().find(|(n, _)| *n == "coriolis").unwrap().1;
    assert_eq!(c.sin_cos, 4, "{c:?}");
}

fn robot_file(name: &str) -> DhTable {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../robots/{name}.toml"));
    DhTable::from_path(&path).unwrap()
}
