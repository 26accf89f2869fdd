//! The UR5 from its URDF against the UR5 typed in from UR's DH article, and the URDF
//! conversion itself.
//!
//! - `ur5_urdf/<function>/{from_urdf,hand_table}`: the generated fk, jacobian,
//!   mass_matrix and inverse_dynamics of `#[robot(urdf = "robots/urdf/ur5_robot.urdf",
//!   root = "base_link", tip = "tool0")]` and of `#[robot(file = "robots/ur5.toml")]`,
//!   cycling 1024 configurations of the table within its limits. The kinematics are the
//!   same arm; the dynamics are not the same numbers (the URDF's inertials are
//!   ur_description's, the hand table's UR's centres of mass), so compare their op counts
//!   (`denavit ops`) beside the times.
//! - `urdf_convert/<robot>`: `urdf::parse` of a repository URDF's text into a table.
//!
//!     cargo bench -p denavit-benches --bench urdf -- --warm-up-time 1 --measurement-time 3

// `criterion_group!` emits an undocumented `pub fn`.
#![allow(missing_docs)]

// Only `bench_cycled` of it: the batches are timed in `generated.rs`.
#[allow(dead_code)]
#[path = "support/cycle.rs"]
mod cycle;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use cycle::{bench_cycled, configurations, uniform_vectors, CYCLE, SEED};
use denavit::nalgebra::SVector;
use denavit::urdf::{self, UrdfChain};
use denavit::{robot, Convention, Dynamics, Kinematics};

#[robot(file = "../robots/urdf/ur5.toml")]
struct Ur5FromUrdf;

#[robot(file = "../robots/ur5.toml")]
struct Ur5;

/// Both UR5s, function by function, over the same configurations.
fn ur5(c: &mut Criterion) {
    let q: Vec<SVector<f64, 6>> = configurations(&Ur5::table(), CYCLE, SEED);
    let qd: Vec<SVector<f64, 6>> = uniform_vectors(CYCLE, SEED + 1, -1.0, 1.0);
    let x: Vec<_> = q.iter().zip(&qd).map(|(q, qd)| (*q, *qd)).collect();
    let mut group = c.benchmark_group("ur5_urdf");
    macro_rules! both {
        ($function:literal, |$r:ident, $x:ident| $call:expr) => {
            bench_cycled(&mut group, BenchmarkId::new($function, "from_urdf"), &x, |$x| {
                let $r = &Ur5FromUrdf;
                $call
            });
            bench_cycled(&mut group, BenchmarkId::new($function, "hand_table"), &x, |$x| {
                let $r = &Ur5;
                $call
            });
        };
    }
    both!("fk", |r, x| r.fk(&x.0));
    both!("jacobian", |r, x| r.jacobian(&x.0));
    both!("mass_matrix", |r, x| r.mass_matrix(&x.0));
    both!("inverse_dynamics", |r, x| r.inverse_dynamics(&x.0, &x.1, &x.1));
    group.finish();
}

/// The conversion of each repository URDF's chain.
fn convert(c: &mut Criterion) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/urdf/");
    let mut group = c.benchmark_group("urdf_convert");
    for (file, root, tip) in [("ur5_robot.urdf", "base_link", "tool0"), ("panda.urdf", "panda_link0", "panda_hand_tcp"), ("kinova.urdf", "base", "j2s6s200_end_effector")] {
        let text = std::fs::read_to_string(format!("{dir}{file}")).expect("a repository URDF");
        let chain = UrdfChain { root: Some(root), tip, convention: Convention::Standard };
        assert!(urdf::parse(&text, None, &chain).is_ok(), "{file} converts");
        group.bench_function(file, |b| b.iter(|| urdf::parse(std::hint::black_box(&text), None, &chain)));
    }
    group.finish();
}

criterion_group!(benches, ur5, convert);
criterion_main!(benches);
