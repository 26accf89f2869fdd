//! The tables made from the repository's URDFs (robots/urdf/) against Pinocchio's numbers
//! for the same files (`robots/urdf/pinocchio_fixtures.py`, committed with its output):
//! K(q), J, D, G and τ at 20 states per robot, in both DH conventions, to 1e-9 relative.
//!
//! Pinocchio reads `rpy="0 1.57079632679 0"` as written; the loader reads an angle within
//! 1e-9 rad of a multiple of π/2 as that multiple (`urdf::parse`, a warning says so). On
//! the UR5 and the Kinova, whose files write π/2 and π with 11 digits, that is the
//! difference left (about 1e-11, printed with `--nocapture`); the Panda and the 2-DoF
//! arm agree to rounding.

use std::path::Path;

use denavit_runtime::nalgebra::{DMatrix, DVector, SMatrix, SVector};
use denavit_runtime::urdf::{self, UrdfChain};
use denavit_runtime::{with_dof, Convention, DhChain, DhTable, Dynamics, Kinematics};
use serde_json::Value;

fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(a) => a.iter().flat_map(numbers).collect(),
        Value::Number(x) => vec![x.as_f64().unwrap()],
        other => panic!("not a number: {other}"),
    }
}

/// The worst relative difference of each quantity over the fixture's states.
fn check<const N: usize>(table: &DhTable, fixture: &Value) -> [f64; 5] {
    let chain = DhChain::<f64, N>::from_table(table).expect("a chain of the table's joints");
    let mut worst = [0.0f64; 5];
    let states = fixture["states"].as_array().unwrap();
    assert_eq!(states.len(), 20);
    for s in states {
        let v = |key: &str| SVector::<f64, N>::from_column_slice(&numbers(&s[key]));
        let (q, qd, qdd) = (v("q"), v("qd"), v("qdd"));
        let rel = |got: DVector<f64>, want: Vec<f64>| {
            let want = DVector::from_vec(want);
            (got - &want).amax() / want.amax().max(1.0)
        };
        // Row-major nested lists: transpose nalgebra's column-major storage.
        let flat = |m: DMatrix<f64>| DVector::from_iterator(m.len(), m.transpose().iter().copied());
        let k = chain.fk(&q);
        worst[0] = worst[0].max(rel(flat(DMatrix::from_column_slice(4, 4, k.as_slice())), numbers(&s["tip_pose"])));
        let j: SMatrix<f64, 6, N> = chain.jacobian(&q);
        worst[1] = worst[1].max(rel(flat(DMatrix::from_column_slice(6, N, j.as_slice())), numbers(&s["jacobian"])));
        let d = chain.mass_matrix(&q);
        worst[2] = worst[2].max(rel(flat(DMatrix::from_column_slice(N, N, d.as_slice())), numbers(&s["mass_matrix"])));
        worst[3] = worst[3].max(rel(DVector::from_column_slice(chain.gravity(&q).as_slice()), numbers(&s["gravity_torque"])));
        worst[4] = worst[4].max(rel(DVector::from_column_slice(chain.inverse_dynamics(&q, &qd, &qdd).as_slice()), numbers(&s["tau"])));
    }
    worst
}

fn agrees_with_pinocchio(robot: &str) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/urdf");
    let fixture: Value = serde_json::from_str(&std::fs::read_to_string(dir.join(format!("{robot}.pinocchio.json"))).unwrap()).unwrap();
    let (root, tip) = (fixture["root"].as_str().unwrap(), fixture["tip"].as_str().unwrap());
    let file = dir.join(fixture["urdf"].as_str().unwrap());
    for convention in [Convention::Standard, Convention::Modified] {
        let loaded = urdf::read(&file, &UrdfChain { root: Some(root), tip, convention }).unwrap_or_else(|e| panic!("{e}"));
        let table = &loaded.table;
        let names: Vec<&str> = table.joints.iter().map(|j| j.name.as_str()).collect();
        let want: Vec<&str> = fixture["joints"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
        assert_eq!(names, want, "{robot}: the table's rows are the chain's movable joints");
        let worst = with_dof!(table.dof(), check(table, &fixture), panic!("dof"));
        println!("{robot} {convention:?}: K {:.1e} J {:.1e} D {:.1e} G {:.1e} τ {:.1e}", worst[0], worst[1], worst[2], worst[3], worst[4]);
        for (w, what) in worst.iter().zip(["K", "J", "D", "G", "τ"]) {
            assert!(*w < 1e-9, "{robot} {convention:?}: {what} differs from Pinocchio's by {w:e}");
        }
    }
}

#[test]
fn ur5() {
    agrees_with_pinocchio("ur5");
}

#[test]
fn panda() {
    agrees_with_pinocchio("panda");
}

#[test]
fn kinova() {
    agrees_with_pinocchio("kinova");
}

#[test]
fn twodofs() {
    agrees_with_pinocchio("twodofs");
}
