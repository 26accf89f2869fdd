//! The generic runtime `DhChain<f64, N>` on the robots that `generated.rs` does not
//! cover (the planar 2R and 3R arms): fk, jacobian, D, C, G, τ, forward dynamics and IK
//! as `<function>/runtime` in a group per robot, each cycled through the robot's 1024
//! random configurations (`support/cycle.rs`). The runtime of the six benchmarked
//! arms is timed in `generated.rs`, beside their generated code, so that each id has one
//! owner.
//!
//!     cargo bench -p denavit-benches --bench runtime

// `criterion_group!` emits an undocumented `pub fn`.
#![allow(missing_docs)]

#[path = "support/cycle.rs"]
mod cycle;
#[path = "support/timing.rs"]
mod timing;

use criterion::{criterion_group, criterion_main, Criterion};
use denavit::{DhChain, DhTable};

fn bench_robot<const N: usize>(c: &mut Criterion, file: &str) {
    let path = format!("{}/../robots/{file}.toml", env!("CARGO_MANIFEST_DIR"));
    let table = DhTable::from_path(&path).unwrap_or_else(|e| panic!("{e}"));
    let robot = DhChain::<f64, N>::from_table(&table).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut group = c.benchmark_group(file);
    let xs = timing::Inputs::cycle(&table, &robot);
    timing::time_all(&mut group, "runtime", &robot, &xs);
    timing::time_derivatives(&mut group, "runtime", &robot, &xs);
    timing::time_regressor(&mut group, &robot, &xs);
    group.finish();
}

fn robots(c: &mut Criterion) {
    bench_robot::<2>(c, "planar2r");
    bench_robot::<3>(c, "planar3r");
}

criterion_group!(benches, robots);
criterion_main!(benches);
