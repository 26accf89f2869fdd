//! The dynamics algorithms of the runtime on the PUMA 560 (`robots/puma560.toml`, Corke's
//! parameters), f64:
//! Euler–Lagrange against Newton–Euler and CRBA, for D, C, G and τ. The `Dynamics` impl of
//! `DhChain` uses the fastest of each. Each benchmark cycles through the 1024 random
//! configurations within the joint limits that `generated.rs` times the PUMA 560 on
//! (`support/cycle.rs`), q̇ and q̈ uniform in [−1, 1).
//!
//! `cargo bench -p denavit-benches --bench dynamics_algorithms`
#![allow(missing_docs)] // `criterion_group!` defines an undocumented `pub fn`

#[path = "support/cycle.rs"]
mod cycle;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use cycle::{bench_cycled, CYCLE, SEED};
use denavit_runtime::nalgebra::SVector;
use denavit_runtime::{crba, lagrange, rnea, DhChain, DhTable};

/// q, q̇ and q̈ of one call.
struct State {
    q: SVector<f64, 6>,
    qd: SVector<f64, 6>,
    qdd: SVector<f64, 6>,
}

fn bench(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.toml");
    let table = DhTable::from_path(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let chain = DhChain::<f64, 6>::from_table(&table).unwrap_or_else(|e| panic!("{path}: {e}"));
    let g = chain.gravity;
    let qs = cycle::configurations::<6>(&table, CYCLE, SEED);
    let qds = cycle::uniform_vectors::<6>(CYCLE, SEED + 1, -1.0, 1.0);
    let qdds = cycle::uniform_vectors::<6>(CYCLE, SEED + 2, -1.0, 1.0);
    let xs: Vec<State> = (0..CYCLE).map(|k| State { q: qs[k], qd: qds[k], qdd: qdds[k] }).collect();

    let id = BenchmarkId::from_parameter;
    let mut group = c.benchmark_group("mass_matrix");
    bench_cycled(&mut group, id("lagrange"), &xs, |x| lagrange::mass_matrix(&chain, &x.q));
    bench_cycled(&mut group, id("rnea_columns"), &xs, |x| rnea::mass_matrix(&chain, &x.q));
    bench_cycled(&mut group, id("crba"), &xs, |x| crba::mass_matrix(&chain, &x.q));
    group.finish();

    let mut group = c.benchmark_group("coriolis");
    bench_cycled(&mut group, id("lagrange_matrix"), &xs, |x| lagrange::coriolis(&chain, &x.q, &x.qd));
    bench_cycled(&mut group, id("lagrange_summed_matrix"), &xs, |x| lagrange::coriolis_summed(&chain, &x.q, &x.qd));
    bench_cycled(&mut group, id("rnea_torques"), &xs, |x| rnea::coriolis_torques(&chain, &x.q, &x.qd));
    group.finish();

    let mut group = c.benchmark_group("gravity");
    bench_cycled(&mut group, id("lagrange"), &xs, |x| lagrange::gravity(&chain, &x.q, &g));
    bench_cycled(&mut group, id("rnea"), &xs, |x| rnea::gravity(&chain, &x.q, &g));
    group.finish();

    let mut group = c.benchmark_group("inverse_dynamics");
    bench_cycled(&mut group, id("lagrange"), &xs, |x| lagrange::inverse_dynamics(&chain, &x.q, &x.qd, &x.qdd, &g));
    bench_cycled(&mut group, id("rnea"), &xs, |x| rnea::inverse_dynamics(&chain, &x.q, &x.qd, &x.qdd, &g));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
