//! denavit's peer, per robot: K(q) and J(q) of the `k` crate built from the same table,
//! as `fk/k` and `jacobian/k` in a criterion group per robot. `generated.rs` times the
//! generated code and the runtime `DhChain<f64, N>` in the same groups (`fk/generated`,
//! `fk/runtime`, …), so `bench-report` shows them side by side; run both. Each benchmark
//! cycles through the robot's 1024 random configurations (`support/cycle.rs`), the same
//! as `generated.rs`. Before timing, each robot's k chain is checked against `DhChain`
//! (K and J to 1e-12) at every one of them.
//!
//!     cargo bench -p denavit-benches --bench generated --bench peers -- --warm-up-time 1 --measurement-time 3
//!     cargo run -p denavit-bench-report -- --criterion target/criterion --out docs/

// `criterion_group!` emits an undocumented `pub fn`.
#![allow(missing_docs)]

#[allow(dead_code)] // `uniform_vectors`: k is timed on K(q) and J(q) only
#[path = "support/cycle.rs"]
mod cycle;
#[path = "support/k_chain.rs"]
mod k_chain;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use cycle::{bench_cycled, CYCLE, SEED};
use denavit::{DhChain, DhTable};

/// How closely k must reproduce K(q) and J(q) before it is timed.
const TOL: f64 = 1e-12;

fn table(file: &str) -> DhTable {
    let path = format!("{}/../robots/{file}.toml", env!("CARGO_MANIFEST_DIR"));
    DhTable::from_path(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn bench_robot<const N: usize>(c: &mut Criterion, robot: &str) {
    let table = table(robot);
    let dh = DhChain::<f64, N>::from_table(&table).unwrap_or_else(|e| panic!("{robot}: {e}"));
    let peer = k_chain::k_chain(&table);
    // The configurations of `generated.rs`.
    let qs = cycle::configurations::<N>(&table, CYCLE, SEED);
    for q in &qs {
        if let Err(e) = k_chain::check_agreement(&dh, &peer, q, TOL) {
            panic!("{robot}: the k twin is wrong, so its timings would mean nothing: {e}");
        }
    }
    let qs_k: Vec<Vec<f64>> = qs.iter().map(|q| q.iter().copied().collect()).collect();
    let mut group = c.benchmark_group(robot);
    bench_cycled(&mut group, BenchmarkId::new("fk", "k"), &qs_k, |q| k_chain::k_fk(&peer, q));
    bench_cycled(&mut group, BenchmarkId::new("jacobian", "k"), &qs_k, |q| k_chain::k_jacobian(&peer, q));
    group.finish();
}

fn robots(c: &mut Criterion) {
    bench_robot::<4>(c, "scara");
    bench_robot::<6>(c, "puma560");
    bench_robot::<6>(c, "ur5");
    bench_robot::<7>(c, "panda");
    bench_robot::<7>(c, "iiwa7");
    bench_robot::<6>(c, "stanford");
}

criterion_group!(benches, robots);
criterion_main!(benches);
