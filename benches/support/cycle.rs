//! What every benchmark cycles through, and how a function is timed over the cycle.
//!
//! A benchmark of one input times the branch predictor's and the `sin_cos` argument
//! reduction's best case, so each benchmark calls its function on [`CYCLE`] random
//! inputs in turn, as peers measure: configurations q within the joint limits drawn
//! with the runtime's generator (`denavit::sample`, SplitMix64 from [`SEED`]).
//! Criterion's time per iteration is one call, averaged over the cycle.
//! Shared by every bench target and by `benches/tests/` through `#[path]`.

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, BenchmarkId};
use denavit::nalgebra::SVector;
use denavit::sample::{configuration, Ranges, SplitMix64};
use denavit::DhTable;

/// How many inputs each benchmark cycles through (a power of 2, see [`bench_cycled`]).
pub(crate) const CYCLE: usize = 1024;

/// The seed of the configurations.
pub(crate) const SEED: u64 = 20_261_120;

/// `count` configurations of `table`'s N joints, each joint uniform within its limits
/// (revolute in [−π, π] rad, prismatic in [−1, 1] m where it has none), from
/// `SplitMix64::new(seed)`: [`configuration`] with [`Ranges::Limits`], one after
/// another. The cycle of a table is `configurations(table, CYCLE, SEED)`.
///
/// # Panics
/// When the table does not have N joints (a benchmark set up wrongly).
pub(crate) fn configurations<const N: usize>(table: &DhTable, count: usize, seed: u64) -> Vec<SVector<f64, N>> {
    assert_eq!(table.dof(), N, "{}: the benchmark expects {N} joints", table.name);
    let mut rng = SplitMix64::new(seed);
    (0..count).map(|_| SVector::from_iterator(configuration(table, &mut rng, Ranges::Limits))).collect()
}

/// `count` vectors with entries uniform in [lo, hi), from `SplitMix64::new(seed)`.
pub(crate) fn uniform_vectors<const N: usize>(count: usize, seed: u64, lo: f64, hi: f64) -> Vec<SVector<f64, N>> {
    let mut rng = SplitMix64::new(seed);
    (0..count).map(|_| SVector::from_fn(|_, _| rng.uniform(lo, hi))).collect()
}

/// Times `f` as `id` in `group`: each iteration calls `f` once, on the next of `inputs`
/// (wrapping around), so the time per iteration criterion reports is the time per call
/// averaged over the inputs. The index costs an increment and a mask (`inputs.len()`
/// must be a power of 2); the input is passed through `black_box`.
///
/// # Panics
/// When `inputs.len()` is not a power of 2.
pub(crate) fn bench_cycled<I, O>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    id: BenchmarkId,
    inputs: &[I],
    mut f: impl FnMut(&I) -> O,
) {
    assert!(inputs.len().is_power_of_two(), "a cycle of {} inputs", inputs.len());
    let mask = inputs.len() - 1;
    group.bench_function(id, |b| {
        let mut i = 0;
        b.iter(|| {
            let x = std::hint::black_box(&inputs[i]);
            i = (i + 1) & mask;
            f(x)
        })
    });
}

/// Times the batch `f` as `id` in `group`, per configuration: an iteration is one
/// configuration, so criterion's time per iteration compares with [`bench_cycled`]'s
/// time per call. `f(n, out)` computes the first n of the `len` configurations into
/// `out[..n]`; the iterations go through them in batches of `len` (the last shorter).
pub(crate) fn bench_batched<O: Clone>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    id: BenchmarkId,
    len: usize,
    blank: O,
    mut f: impl FnMut(usize, &mut [O]),
) {
    let mut out = vec![blank; len];
    group.bench_function(id, |b| {
        b.iter_custom(|iterations| {
            let start = std::time::Instant::now();
            let mut left = usize::try_from(iterations).unwrap_or(usize::MAX);
            while left > 0 {
                let n = left.min(len);
                f(std::hint::black_box(n), &mut out[..n]);
                std::hint::black_box(&mut out);
                left -= n;
            }
            start.elapsed()
        });
    });
}
