//! What the generated code and the runtime are timed on, and the timing of every
//! function of `Kinematics` + `Dynamics` as `<function>/<implementation>` in a group,
//! each cycled over the [`cycle::CYCLE`] configurations of the robot (`cycle.rs`).
//! Shared by `benches/generated.rs` and `benches/runtime.rs` through `#[path]`, beside
//! `cycle.rs`.

use std::f64::consts::PI;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, BenchmarkId};
use denavit::nalgebra::{DMatrix, Matrix4, RealField, SMatrix, SVector};
use denavit::{DhChain, DhTable, Dynamics, DynamicsDerivatives, IkOptions, JointKind, Kinematics};

use crate::cycle::{self, bench_batched, bench_cycled, CYCLE, SEED};

/// The arguments of one call of each function.
#[derive(Clone, Debug)]
pub(crate) struct Inputs<T: RealField + Copy, const N: usize> {
    /// q, inside the joint limits.
    pub(crate) q: SVector<T, N>,
    /// q̇.
    pub(crate) qd: SVector<T, N>,
    /// q̈.
    pub(crate) qdd: SVector<T, N>,
    /// τ for forward dynamics.
    pub(crate) tau: SVector<T, N>,
    /// The IK target K(q) …
    pub(crate) target: Matrix4<T>,
    /// … and the IK start, q moved by 4% of each joint's range towards the middle of
    /// the range (so within it).
    pub(crate) q0: SVector<T, N>,
}

impl<const N: usize> Inputs<f64, N> {
    /// The same inputs in f32.
    pub(crate) fn to_f32(&self) -> Inputs<f32, N> {
        Inputs { q: self.q.cast(), qd: self.qd.cast(), qdd: self.qdd.cast(), tau: self.tau.cast(), target: self.target.cast(), q0: self.q0.cast() }
    }

    /// The inputs at each configuration of the cycle of `table` (`chain` its
    /// `DhChain`): q from [`cycle::configurations`], q̇ and q̈ uniform in [−1, 1) and τ
    /// in [−5, 5) (each from its own seed), the target K(q), and q0. A joint's range is
    /// its limits, else [−π, π] rad or [−1, 1] m.
    pub(crate) fn cycle(table: &DhTable, chain: &DhChain<f64, N>) -> Vec<Self> {
        let ranges: Vec<[f64; 2]> = table
            .joints
            .iter()
            .map(|j| {
                j.limits.unwrap_or(match j.kind {
                    JointKind::Revolute => [-PI, PI],
                    JointKind::Prismatic => [-1.0, 1.0],
                })
            })
            .collect();
        let qs = cycle::configurations::<N>(table, CYCLE, SEED);
        let qds = cycle::uniform_vectors::<N>(CYCLE, SEED + 1, -1.0, 1.0);
        let qdds = cycle::uniform_vectors::<N>(CYCLE, SEED + 2, -1.0, 1.0);
        let taus = cycle::uniform_vectors::<N>(CYCLE, SEED + 3, -5.0, 5.0);
        let toward_middle = |q: &SVector<f64, N>| {
            SVector::from_fn(|i, _| {
                let [lo, hi] = ranges[i];
                let step = 0.04 * (hi - lo);
                if q[i] < 0.5 * (lo + hi) {
                    q[i] + step
                } else {
                    q[i] - step
                }
            })
        };
        (0..CYCLE)
            .map(|k| {
                let q = qs[k];
                Self { q, qd: qds[k], qdd: qdds[k], tau: taus[k], target: chain.fk(&q), q0: toward_middle(&q) }
            })
            .collect()
    }
}

/// Times fk, jacobian, fk_jacobian, jacobian_dot_qd, mass_matrix, coriolis, gravity,
/// inverse_dynamics, bias, forward_dynamics and ik (default options, from q0) of `robot` as
/// `<function>/<implementation>` in `group`, each cycled over `xs`, and the batches
/// fk_many, jacobian_many and inverse_dynamics_many over `xs` ([`time_batches`]).
pub(crate) fn time_all<T: RealField + Copy, R: Dynamics<T, N>, const N: usize>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    implementation: &str,
    robot: &R,
    xs: &[Inputs<T, N>],
) {
    let options = IkOptions::default();
    let id = |function: &str| BenchmarkId::new(function, implementation);
    bench_cycled(group, id("fk"), xs, |x| robot.fk(&x.q));
    bench_cycled(group, id("jacobian"), xs, |x| robot.jacobian(&x.q));
    bench_cycled(group, id("fk_jacobian"), xs, |x| robot.fk_jacobian(&x.q));
    bench_cycled(group, id("jacobian_dot_qd"), xs, |x| robot.jacobian_dot_qd(&x.q, &x.qd));
    bench_cycled(group, id("mass_matrix"), xs, |x| robot.mass_matrix(&x.q));
    bench_cycled(group, id("coriolis"), xs, |x| robot.coriolis(&x.q, &x.qd));
    bench_cycled(group, id("gravity"), xs, |x| robot.gravity(&x.q));
    bench_cycled(group, id("inverse_dynamics"), xs, |x| robot.inverse_dynamics(&x.q, &x.qd, &x.qdd));
    bench_cycled(group, id("bias"), xs, |x| robot.bias(&x.q, &x.qd));
    bench_cycled(group, id("forward_dynamics"), xs, |x| robot.forward_dynamics(&x.q, &x.qd, &x.tau));
    bench_cycled(group, id("ik"), xs, |x| robot.ik(&x.target, &x.q0, &options));
    time_batches(group, implementation, robot, xs);
}

/// Times inverse_dynamics_derivatives (at q, q̇, q̈), mass_matrix_inverse and
/// forward_dynamics_derivatives (at q, q̇, τ) of `robot` as `<function>/<implementation>`
/// in `group`, each cycled over `xs`.
pub(crate) fn time_derivatives<T: RealField + Copy, R: DynamicsDerivatives<T, N>, const N: usize>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    implementation: &str,
    robot: &R,
    xs: &[Inputs<T, N>],
) {
    let id = |function: &str| BenchmarkId::new(function, implementation);
    bench_cycled(group, id("inverse_dynamics_derivatives"), xs, |x| robot.inverse_dynamics_derivatives(&x.q, &x.qd, &x.qdd));
    bench_cycled(group, id("mass_matrix_inverse"), xs, |x| robot.mass_matrix_inverse(&x.q));
    bench_cycled(group, id("forward_dynamics_derivatives"), xs, |x| robot.forward_dynamics_derivatives(&x.q, &x.qd, &x.tau));
}

/// Times the runtime's regressor and base regressor, `regressor_into` and the base
/// parameters' `base_regressor_into`, as `<function>/runtime`, each into a matrix made
/// once outside the loop (the base parameters computed once, before).
pub(crate) fn time_regressor<const N: usize>(group: &mut BenchmarkGroup<'_, WallTime>, chain: &DhChain<f64, N>, xs: &[Inputs<f64, N>]) {
    let base = chain.base_parameters();
    let (mut y, mut y_b) = (DMatrix::<f64>::zeros(N, 10 * N), DMatrix::<f64>::zeros(N, base.count()));
    bench_cycled(group, BenchmarkId::new("regressor", "runtime"), xs, |x| chain.regressor_into(&x.q, &x.qd, &x.qdd, &mut y.fixed_rows_mut::<N>(0)));
    bench_cycled(group, BenchmarkId::new("base_regressor", "runtime"), xs, |x| {
        base.base_regressor_into(chain, (&x.q, &x.qd, &x.qdd), &mut y_b.fixed_rows_mut::<N>(0))
    });
}

/// Times fk_many, jacobian_many and inverse_dynamics_many of `robot` over `xs`, per
/// configuration, as `<function>/<implementation>` in `group`, and beside each the loop
/// it replaces, `<function>_loop`: the scalar method per configuration, its result
/// stored into the same `out`.
pub(crate) fn time_batches<T: RealField + Copy, R: Dynamics<T, N>, const N: usize>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    implementation: &str,
    robot: &R,
    xs: &[Inputs<T, N>],
) {
    let id = |function: &str| BenchmarkId::new(function, implementation);
    let column = |f: fn(&Inputs<T, N>) -> SVector<T, N>| xs.iter().map(f).collect::<Vec<_>>();
    let (q, qd, qdd) = (column(|x| x.q), column(|x| x.qd), column(|x| x.qdd));
    bench_batched(group, id("fk_many"), xs.len(), Matrix4::zeros(), |n, out| robot.fk_many(&q[..n], out));
    bench_batched(group, id("jacobian_many"), xs.len(), SMatrix::zeros(), |n, out| robot.jacobian_many(&q[..n], out));
    bench_batched(group, id("inverse_dynamics_many"), xs.len(), SVector::zeros(), |n, out| {
        robot.inverse_dynamics_many(&q[..n], &qd[..n], &qdd[..n], out);
    });
    bench_batched(group, id("fk_loop"), xs.len(), Matrix4::zeros(), |n, out| {
        for (q, out) in q[..n].iter().zip(out) {
            *out = robot.fk(q);
        }
    });
    bench_batched(group, id("jacobian_loop"), xs.len(), SMatrix::zeros(), |n, out| {
        for (q, out) in q[..n].iter().zip(out) {
            *out = robot.jacobian(q);
        }
    });
    bench_batched(group, id("inverse_dynamics_loop"), xs.len(), SVector::zeros(), |n, out| {
        for (k, out) in out[..n].iter_mut().enumerate() {
            *out = robot.inverse_dynamics(&q[k], &qd[k], &qdd[k]);
        }
    });
}
