//! Sine and cosine of one configuration's angles: a scalar `sin_cos` per angle (what the
//! generated code did before, and its floor) against one `denavit::trig::sin_cos_all`
//! call (what it does now), for 6 and 8 angles in [−π, π]; and the PUMA 560's generated
//! `fk` and `fk` in f32 against its scalar `sin_cos` floor (`build.rs`). Every benchmark
//! cycles through 1024 random inputs (fixed seed), the PUMA's within its joint limits.
//! Before timing, `sin_cos_all` is checked against the scalar calls (2.3e-16).
//!
//!     cargo bench -p denavit-benches --bench trig -- --warm-up-time 1 --measurement-time 2

// `criterion_group!` emits an undocumented `pub fn`.
#![allow(missing_docs)]

use std::f64::consts::PI;
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use denavit::trig::sin_cos_all;
use denavit::SplitMix64;

/// How many inputs a benchmark cycles through.
const SETS: usize = 1024;

/// Σ sin + cos of the angles, by one scalar `sin_cos` each.
fn scalar<const K: usize>(x: &[f64; K]) -> f64 {
    x.iter()
        .map(|a| {
            let (s, c) = a.sin_cos();
            s + c
        })
        .sum()
}

/// Σ sin + cos of the angles, by one `sin_cos_all`.
fn gathered<const K: usize>(x: &[f64; K]) -> f64 {
    let (s, c) = sin_cos_all(*x);
    s.iter().zip(&c).map(|(s, c)| s + c).sum()
}

/// `trig/scalar/K` and `trig/sin_cos_all/K` on [`SETS`] random angle sets.
fn angles<const K: usize>(c: &mut Criterion) {
    let mut rng = SplitMix64::new(11);
    let sets: Vec<[f64; K]> = (0..SETS).map(|_| core::array::from_fn(|_| rng.uniform(-PI, PI))).collect();
    for x in &sets {
        let (s, co) = sin_cos_all(*x);
        for (i, a) in x.iter().enumerate() {
            assert!((s[i] - a.sin()).abs() <= 2.3e-16 && (co[i] - a.cos()).abs() <= 2.3e-16, "sin_cos_all({a})");
        }
    }
    let mut group = c.benchmark_group("trig");
    let mut i = 0;
    group.bench_function(BenchmarkId::new("scalar", K), |b| {
        b.iter(|| {
            i = (i + 1) % SETS;
            scalar(black_box(&sets[i]))
        })
    });
    group.bench_function(BenchmarkId::new("sin_cos_all", K), |b| {
        b.iter(|| {
            i = (i + 1) % SETS;
            gathered(black_box(&sets[i]))
        })
    });
    group.finish();
}

/// The PUMA 560's generated `fk` and the floors of `build.rs` (every robot's; the
/// PUMA's `fk` libm floor is used).
mod puma {
    #![allow(dead_code)]

    use super::{black_box, Criterion, SplitMix64, SETS};
    use denavit::nalgebra::SVector;
    use denavit::sample::{configuration, Ranges};
    use denavit::{robot, Kinematics};

    #[robot(file = "../robots/puma560.toml")]
    struct Puma560;

    include!(concat!(env!("OUT_DIR"), "/floors.rs"));

    /// `puma560_fk/{generated, libm_floor, generated_f32}` on [`SETS`] configurations within
    /// the joint limits.
    pub(super) fn puma(c: &mut Criterion) {
        let table = Puma560::table();
        let mut rng = SplitMix64::new(12);
        let qs: Vec<SVector<f64, 6>> =
            (0..SETS).map(|_| SVector::from_column_slice(&configuration(&table, &mut rng, Ranges::Limits))).collect();
        let qs32: Vec<SVector<f32, 6>> = qs.iter().map(|q| q.cast()).collect();
        let mut group = c.benchmark_group("puma560_fk");
        let mut i = 0;
        group.bench_function("generated", |b| {
            b.iter(|| {
                i = (i + 1) % SETS;
                Puma560.fk(black_box(&qs[i]))
            })
        });
        group.bench_function("libm_floor", |b| {
            b.iter(|| {
                i = (i + 1) % SETS;
                puma560_fk_libm_floor(black_box(&qs[i]))
            })
        });
        group.bench_function("generated_f32", |b| {
            b.iter(|| {
                i = (i + 1) % SETS;
                Puma560.fk(black_box(&qs32[i]))
            })
        });
        group.finish();
    }
}

criterion_group!(benches, angles::<6>, angles::<8>, puma::puma);
criterion_main!(benches);
