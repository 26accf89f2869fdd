//! Generated code against the runtime and against its `sin_cos` floor, per robot: the
//! `Kinematics` + `Dynamics` + `DynamicsDerivatives` impls and the regressor (`regressor`, `base_regressor`) that `#[robot]` emits (`<function>/generated`, and in
//! f32 `<function>/generated_f32`), the same functions of the robot's `DhChain<f64, N>`
//! twin `X::chain()` (`<function>/runtime`), and for fk and jacobian two floors (from
//! `build.rs`): only the distinct `sin_cos` of the generated body, one libm `sin_cos`
//! per angle (`<function>/libm_floor`) or the body's own `trig::sin_cos_all` call
//! (`<function>/sin_cos_all_floor`). One criterion group per robot, as in `peers.rs`, so that
//! `bench-report` puts them in one table. Every benchmark cycles through the robot's
//! 1024 random configurations (`support/cycle.rs`), the floor too. Before timing, the
//! generated code is checked against the runtime at every one of them (f64 to 1e-9, f32
//! to 1e-3, relative to the largest entry; the IK by the pose K(q) its solution reaches,
//! in f64 only).
//!
//!     cargo bench -p denavit-benches --bench generated -- --warm-up-time 1 --measurement-time 3
//!     cargo run -p denavit-bench-report -- --criterion target/criterion --out docs/

// `criterion_group!` emits an undocumented `pub fn`.
#![allow(missing_docs)]

#[path = "support/cycle.rs"]
mod cycle;
#[path = "support/timing.rs"]
mod timing;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use cycle::bench_cycled;
use denavit::nalgebra::{RealField, SMatrix, SVector};
use denavit::{robot, DhChain, DhTable, DynamicsDerivatives, IkOptions, Kinematics};
use timing::Inputs;

#[robot(file = "../robots/scara.toml")]
struct Scara;

#[robot(file = "../robots/puma560.toml")]
struct Puma560;

#[robot(file = "../robots/ur5.toml")]
struct Ur5;

#[robot(file = "../robots/panda.toml")]
struct Panda;

#[robot(file = "../robots/iiwa7.toml")]
struct Iiwa7;

#[robot(file = "../robots/stanford.toml")]
struct Stanford;

include!(concat!(env!("OUT_DIR"), "/floors.rs"));

/// Generated against runtime in f64, relative to the largest entry of the quantity.
const TOL_F64: f64 = 1e-9;
/// Generated in f32 against the runtime in f64, likewise.
const TOL_F32: f64 = 1e-3;

/// max |a − b| / (1 + max |b|) over the entries.
fn apart(a: &[f64], b: &[f64]) -> f64 {
    let scale = 1.0 + b.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    a.iter().zip(b).fold(0.0, |m: f64, (x, y)| m.max((x - y).abs())) / scale
}

/// Each quantity of `robot` at `x`, by name, as f64 entries. For `ik` that is K(q) − the
/// target for the solution q, K by `chain` (0 for every q that reaches the target: a
/// redundant arm has many), empty where the IK did not converge.
fn quantities<T: RealField + Copy + Into<f64>, R: DynamicsDerivatives<T, N>, const N: usize>(
    robot: &R,
    chain: &DhChain<f64, N>,
    x: &Inputs<T, N>,
) -> Vec<(&'static str, Vec<f64>)> {
    let f = |m: &[T]| m.iter().map(|&v| v.into()).collect::<Vec<f64>>();
    let target = x.target.map(Into::into);
    let reached = |q: &SVector<T, N>| (chain.fk(&SVector::from_fn(|i, _| q[i].into())) - target).as_slice().to_vec();
    let ik = robot.ik(&x.target, &x.q0, &IkOptions::default()).map_or_else(|_| Vec::new(), |s| reached(&s.q));
    let (dtau_dq, dtau_dqd) = robot.inverse_dynamics_derivatives(&x.q, &x.qd, &x.qdd);
    let (dqdd_dq, dqdd_dqd, minv) = robot.forward_dynamics_derivatives(&x.q, &x.qd, &x.tau);
    vec![
        ("fk", f(robot.fk(&x.q).as_slice())),
        ("jacobian", f(robot.jacobian(&x.q).as_slice())),
        ("fk_jacobian", [f(robot.fk_jacobian(&x.q).0.as_slice()), f(robot.fk_jacobian(&x.q).1.as_slice())].concat()),
        ("jacobian_dot_qd", f(robot.jacobian_dot_qd(&x.q, &x.qd).as_slice())),
        ("mass_matrix", f(robot.mass_matrix(&x.q).as_slice())),
        ("coriolis", f(robot.coriolis(&x.q, &x.qd).as_slice())),
        ("gravity", f(robot.gravity(&x.q).as_slice())),
        ("inverse_dynamics", f(robot.inverse_dynamics(&x.q, &x.qd, &x.qdd).as_slice())),
        ("bias", f(robot.bias(&x.q, &x.qd).as_slice())),
        ("forward_dynamics", f(robot.forward_dynamics(&x.q, &x.qd, &x.tau).as_slice())),
        ("inverse_dynamics_derivatives", [f(dtau_dq.as_slice()), f(dtau_dqd.as_slice())].concat()),
        ("mass_matrix_inverse", f(robot.mass_matrix_inverse(&x.q).as_slice())),
        ("forward_dynamics_derivatives", [f(dqdd_dq.as_slice()), f(dqdd_dqd.as_slice()), f(minv.as_slice())].concat()),
        ("ik", ik),
    ]
}

/// Panics unless `got` (of `implementation`) matches the runtime's `want` within `tol`;
/// for `ik`, unless what converged reaches the target (on an ill-conditioned start one
/// of two numeric IKs an ulp apart may converge and the other not).
fn check(robot: &str, implementation: &str, got: &[(&str, Vec<f64>)], want: &[(&str, Vec<f64>)], tol: f64, k: usize) {
    for ((function, a), (_, b)) in got.iter().zip(want) {
        let e = match (a.len() == b.len(), *function == "ik") {
            (true, _) => apart(a, b),
            (false, true) => a.iter().chain(b).fold(0.0_f64, |m, x| m.max(x.abs())),
            (false, false) => f64::INFINITY,
        };
        if e.is_nan() || e > tol {
            panic!("{robot} at configuration {k} of the cycle: {function}/{implementation} is {e:e} from the runtime (tolerance {tol:e}), so its timings would mean nothing");
        }
    }
}

/// The generated regressor's inherent methods of one robot (their shapes are the robot's
/// own, so `bench_robot` takes them as closures): Y and Y_b in f64, and Y in f32.
struct Regressors<Y, B, Y32> {
    y: Y,
    y_b: B,
    y32: Y32,
}

/// The generated Y and Y_b against the twin's (`regressor_into`, `base_regressor_into`)
/// at every state of the cycle, f64 to 1e-9 and f32 to 1e-3, then each timed, and the
/// runtime's ([`timing::time_regressor`]).
fn bench_regressors<Y, YB, Y32, const N: usize, const P: usize, const B: usize>(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    chain: &DhChain<f64, N>,
    (xs, xs32): (&[Inputs<f64, N>], &[Inputs<f32, N>]),
    r: &Regressors<Y, YB, Y32>,
) where
    Y: Fn(&Inputs<f64, N>) -> SMatrix<f64, N, P>,
    YB: Fn(&Inputs<f64, N>) -> SMatrix<f64, N, B>,
    Y32: Fn(&Inputs<f32, N>) -> SMatrix<f32, N, P>,
{
    let base = chain.base_parameters();
    let mut y = denavit::nalgebra::DMatrix::<f64>::zeros(N, 10 * N);
    let mut y_b = denavit::nalgebra::DMatrix::<f64>::zeros(N, base.count());
    for (k, (x, x32)) in xs.iter().zip(xs32).enumerate() {
        chain.regressor_into(&x.q, &x.qd, &x.qdd, &mut y.fixed_rows_mut::<N>(0)).expect("10 N columns");
        base.base_regressor_into(chain, (&x.q, &x.qd, &x.qdd), &mut y_b.fixed_rows_mut::<N>(0)).expect("B columns");
        let want = [("regressor", y.as_slice().to_vec()), ("base_regressor", y_b.as_slice().to_vec())];
        let got = [("regressor", (r.y)(x).as_slice().to_vec()), ("base_regressor", (r.y_b)(x).as_slice().to_vec())];
        check(name, "generated", &got, &want, TOL_F64, k);
        let got32 = (r.y32)(x32).as_slice().iter().map(|&v| f64::from(v)).collect();
        check(name, "generated_f32", &[("regressor", got32)], &want[..1], TOL_F32, k);
    }
    bench_cycled(group, BenchmarkId::new("regressor", "generated"), xs, |x| (r.y)(x));
    bench_cycled(group, BenchmarkId::new("base_regressor", "generated"), xs, |x| (r.y_b)(x));
    bench_cycled(group, BenchmarkId::new("regressor", "generated_f32"), xs32, |x| (r.y32)(x));
    timing::time_regressor(group, chain, xs);
}

/// The floors of one robot's fk and jacobian (`build.rs`), in f64.
struct Floors<A, B, C, D> {
    fk_libm: A,
    jacobian_libm: B,
    fk_sin_cos_all: C,
    jacobian_sin_cos_all: D,
}

#[allow(clippy::too_many_arguments)]
fn bench_robot<R, A, B, C, D, Y, YB, Y32, const N: usize, const P: usize, const NB: usize>(
    c: &mut Criterion,
    name: &str,
    robot: &R,
    table: &DhTable,
    chain: &DhChain<f64, N>,
    floors: Floors<A, B, C, D>,
    regressors: &Regressors<Y, YB, Y32>,
) where
    Y: Fn(&Inputs<f64, N>) -> SMatrix<f64, N, P>,
    YB: Fn(&Inputs<f64, N>) -> SMatrix<f64, N, NB>,
    Y32: Fn(&Inputs<f32, N>) -> SMatrix<f32, N, P>,
    R: DynamicsDerivatives<f64, N> + DynamicsDerivatives<f32, N>,
    A: Fn(&SVector<f64, N>) -> f64,
    B: Fn(&SVector<f64, N>) -> f64,
    C: Fn(&SVector<f64, N>) -> f64,
    D: Fn(&SVector<f64, N>) -> f64,
{
    let xs = Inputs::cycle(table, chain);
    let xs32: Vec<Inputs<f32, N>> = xs.iter().map(Inputs::to_f32).collect();
    // The f32 IK (not timed) is not compared: in f32 the solver's convergence and
    // branch follow the rounding on ill-conditioned configurations.
    let without_ik = |v: Vec<(&'static str, Vec<f64>)>| v.into_iter().filter(|(f, _)| *f != "ik").collect::<Vec<_>>();
    for (k, (x, x32)) in xs.iter().zip(&xs32).enumerate() {
        let want = quantities(chain, chain, x);
        check(name, "generated", &quantities(robot, chain, x), &want, TOL_F64, k);
        check(name, "generated_f32", &without_ik(quantities(robot, chain, x32)), &without_ik(want), TOL_F32, k);
    }
    let mut group = c.benchmark_group(name);
    timing::time_all(&mut group, "generated", robot, &xs);
    timing::time_all(&mut group, "runtime", chain, &xs);
    timing::time_derivatives(&mut group, "generated", robot, &xs);
    timing::time_derivatives(&mut group, "runtime", chain, &xs);
    bench_regressors(&mut group, name, chain, (&xs, &xs32), regressors);
    bench_cycled(&mut group, BenchmarkId::new("fk", "libm_floor"), &xs, |x| (floors.fk_libm)(&x.q));
    bench_cycled(&mut group, BenchmarkId::new("jacobian", "libm_floor"), &xs, |x| (floors.jacobian_libm)(&x.q));
    bench_cycled(&mut group, BenchmarkId::new("fk", "sin_cos_all_floor"), &xs, |x| (floors.fk_sin_cos_all)(&x.q));
    bench_cycled(&mut group, BenchmarkId::new("jacobian", "sin_cos_all_floor"), &xs, |x| (floors.jacobian_sin_cos_all)(&x.q));
    let f32_id = |function| BenchmarkId::new(function, "generated_f32");
    bench_cycled(&mut group, f32_id("fk"), &xs32, |x| Kinematics::<f32, N>::fk(robot, &x.q));
    bench_cycled(&mut group, f32_id("jacobian"), &xs32, |x| Kinematics::<f32, N>::jacobian(robot, &x.q));
    bench_cycled(&mut group, f32_id("inverse_dynamics"), &xs32, |x| {
        denavit::Dynamics::<f32, N>::inverse_dynamics(robot, &x.q, &x.qd, &x.qdd)
    });
    bench_cycled(&mut group, f32_id("inverse_dynamics_derivatives"), &xs32, |x| {
        DynamicsDerivatives::<f32, N>::inverse_dynamics_derivatives(robot, &x.q, &x.qd, &x.qdd)
    });
    bench_cycled(&mut group, f32_id("forward_dynamics_derivatives"), &xs32, |x| {
        DynamicsDerivatives::<f32, N>::forward_dynamics_derivatives(robot, &x.q, &x.qd, &x.tau)
    });
    timing::time_batches(&mut group, "generated_f32", robot, &xs32);
    group.finish();
}

/// [`bench_robot`] of the `#[robot]` struct `$robot` as `$name`, with its floors
/// (`build.rs`: libm's fk and jacobian, then `sin_cos_all`'s).
macro_rules! bench {
    ($c:expr, $name:literal, $robot:ident, [$a:ident, $b:ident, $cc:ident, $d:ident]) => {
        let floors = Floors { fk_libm: $a::<f64>, jacobian_libm: $b::<f64>, fk_sin_cos_all: $cc::<f64>, jacobian_sin_cos_all: $d::<f64> };
        let regressors = Regressors {
            y: |x: &Inputs<f64, _>| $robot.regressor(&x.q, &x.qd, &x.qdd),
            y_b: |x: &Inputs<f64, _>| $robot.base_regressor(&x.q, &x.qd, &x.qdd),
            y32: |x: &Inputs<f32, _>| $robot.regressor(&x.q, &x.qd, &x.qdd),
        };
        bench_robot($c, $name, &$robot, &$robot::table(), &$robot::chain(), floors, &regressors)
    };
}

fn robots(c: &mut Criterion) {
    bench!(c, "scara", Scara, [scara_fk_libm_floor, scara_jacobian_libm_floor, scara_fk_sin_cos_all_floor, scara_jacobian_sin_cos_all_floor]);
    bench!(c, "puma560", Puma560, [puma560_fk_libm_floor, puma560_jacobian_libm_floor, puma560_fk_sin_cos_all_floor, puma560_jacobian_sin_cos_all_floor]);
    bench!(c, "ur5", Ur5, [ur5_fk_libm_floor, ur5_jacobian_libm_floor, ur5_fk_sin_cos_all_floor, ur5_jacobian_sin_cos_all_floor]);
    bench!(c, "panda", Panda, [panda_fk_libm_floor, panda_jacobian_libm_floor, panda_fk_sin_cos_all_floor, panda_jacobian_sin_cos_all_floor]);
    bench!(c, "iiwa7", Iiwa7, [iiwa7_fk_libm_floor, iiwa7_jacobian_libm_floor, iiwa7_fk_sin_cos_all_floor, iiwa7_jacobian_sin_cos_all_floor]);
    bench!(c, "stanford", Stanford, [stanford_fk_libm_floor, stanford_jacobian_libm_floor, stanford_fk_sin_cos_all_floor, stanford_jacobian_sin_cos_all_floor]);
}

criterion_group!(benches, robots);
criterion_main!(benches);
