//! How often the closed-form IK of a calibrated table misses a root: for the PUMA 560,
//! the UR5 and the SO-100 of robots/, `TABLES` random calibrated tables each (every θ, α
//! moved by up to a third of `CALIBRATION_ANGLE`, every a, d by up to a third of
//! `CALIBRATION_LENGTH` of the arm's size, as runtime/tests/closed_form_calibrated.rs
//! draws them), `POSES` random q each within the limits: the poses at which q is not
//! among `ik_all(K(q))` (within the merge tolerance, `tolerance::merged`), and the mean time of one
//! `ik_all` (a wall clock, not a benchmark):
//!
//!     cargo run --release -p denavit-runtime --example calibrated_misses [TABLES] [POSES]

use denavit_runtime::closed_form::{tolerance, CALIBRATION_ANGLE, CALIBRATION_LENGTH};
use denavit_runtime::nalgebra::SVector;
use denavit_runtime::sample::{configuration, Ranges, SplitMix64};
use denavit_runtime::{DhChain, DhTable, JointKind, Kinematics};

fn zoo(name: &str) -> DhTable {
    let path = format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    DhTable::from_path(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// `table` with every cell moved by up to a third of the calibration bounds.
fn calibrated(table: &DhTable, rng: &mut SplitMix64) -> DhTable {
    let size: f64 = table.joints.iter().map(|j| j.a.abs() + j.d.abs()).sum();
    let (angle, length) = (CALIBRATION_ANGLE / 3.0, CALIBRATION_LENGTH * size / 3.0);
    let mut out = table.clone();
    for j in &mut out.joints {
        j.theta += angle * rng.uniform(-1.0, 1.0);
        j.alpha += angle * rng.uniform(-1.0, 1.0);
        if j.kind == JointKind::Revolute {
            j.d += length * rng.uniform(-1.0, 1.0);
        }
        j.a += length * rng.uniform(-1.0, 1.0);
    }
    out
}

fn count<const N: usize>(name: &str, tables: usize, poses: usize) {
    let nominal = zoo(name);
    let mut rng = SplitMix64::new(77);
    let (mut missed, mut total, mut seconds) = (0, 0, 0.0);
    for _ in 0..tables {
        let table = calibrated(&nominal, &mut rng);
        let arm = DhChain::<f64, N>::from_table(&table).expect("a calibrated zoo table loads");
        for _ in 0..poses {
            let q = SVector::<f64, N>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
            let target = arm.fk(&q);
            let start = std::time::Instant::now();
            let all = arm.ik_all(&target).expect("a calibrated table is near its family");
            seconds += start.elapsed().as_secs_f64();
            total += 1;
            missed += usize::from(!all.iter().any(|s| all.distance(s, &q) <= tolerance::merged()));
        }
    }
    println!("{name}: q missed at {missed} of {total} poses ({tables} tables); ik_all {:.1} µs a pose", 1e6 * seconds / total as f64);
}

fn main() {
    let arg = |i: usize, default: usize| std::env::args().nth(i).and_then(|a| a.parse().ok()).unwrap_or(default);
    let (tables, poses) = (arg(1, 50), arg(2, 100));
    count::<6>("puma560", tables, poses);
    count::<6>("ur5", tables, poses);
    count::<5>("so100", tables, poses);
}
