//! The main job, `cargo run --release --example scara`, shows what the project is: the
//! lecture's DH table, the generated K(q) with the lecture's terms (the sines and cosines
//! of q1, q1 + q2 and q1 + q2 + q4, px = a1 c1 + a2 c12, …), both elbow solutions of the
//! closed-form IK, and the generated code agreeing with the runtime. These are the
//! example's own printing functions (`examples/scara/report.rs`), so a change of the
//! emitter that hides the lecture's lines fails here.

#[allow(dead_code)] // the example uses part of it
#[path = "../examples/common/mod.rs"]
mod common;
#[allow(dead_code)] // main.rs uses the rest
#[path = "../examples/scara/report.rs"]
mod report;

use report::Scara;

#[test]
fn the_table_is_the_lectures() {
    let table = report::table(&Scara::table());
    for row in [
        "  1  q1     revolute          q1      246.0      125.0        0.0",
        "  2  q2     revolute          q2        0.0      225.0        0.0",
        "  3  q3     prismatic        0.0         q3        0.0        0.0",
        "  4  q4     revolute          q4        0.0        0.0        0.0",
    ] {
        assert!(table.contains(row), "{row:?} not in\n{table}");
    }
}

#[test]
fn the_generated_fk_is_the_lectures_k_of_q() {
    let fk = report::fk_source();
    // The angles whose sine and cosine K(q) needs, and nothing more: q1, q1 + q2, q1 + q2 + q4.
    for line in ["let q12 = q[0] + q[1];", "let q124 = q12 + q[3];", "sin_cos_padded("] {
        assert!(fk.contains(line), "{line:?} not in\n{fk}");
    }
    // The position and rotation of the lecture's K(q).
    for line in ["let px = a1 * c1 + a2 * c12;", "let py = a1 * s1 + a2 * s12;", "let pz = d1 + q[2];", "let r12 = -s124;"] {
        assert!(fk.contains(line), "{line:?} not in\n{fk}");
    }
    // The constants are the table's cells.
    for cell in ["let a1: T", "let a2: T", "let d1: T"] {
        assert!(fk.contains(cell), "{cell:?} not in\n{fk}");
    }
    assert!(fk.contains("0.125") && fk.contains("0.225") && fk.contains("0.246"), "{fk}");
    // The body is straight-line: no call of another generated function.
    assert!(!fk.contains("Self::"), "{fk}");
}

#[test]
fn both_elbow_solutions_are_shown_each_reproducing_the_target() {
    let ik = report::ik_solutions().unwrap();
    let rows: Vec<&str> = ik.lines().filter(|l| l.starts_with("  left ") || l.starts_with("  right ")).collect();
    assert_eq!(rows.len(), 2, "{ik}");
    for row in rows {
        let error: f64 = row.split_whitespace().last().and_then(|e| e.parse().ok()).unwrap_or(f64::INFINITY);
        assert!(error <= report::TOLERANCE, "{row:?}: |K(q) − target| above {}", report::TOLERANCE);
    }
}

#[test]
fn generated_agrees_with_the_runtime() {
    let comparison = report::comparison().unwrap();
    for name in common::FUNCTIONS {
        assert!(comparison.contains(&format!("  {name:<17} ")), "{name} not in\n{comparison}");
    }
}
