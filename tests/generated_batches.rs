//! The batches `fk_many`, `jacobian_many` and `inverse_dynamics_many` of every generated
//! robot, in f64 and f32, at lengths around the lane widths (whole chunks of lanes and a
//! scalar remainder): each entry equal, bit for bit, to the scalar method at its
//! configuration, and to the runtime twin (f64 1e-12 / 1e-10, f32 1e-4 / 1e-3
//! relative to the f64 runtime at the f32 state); lengths that differ; angles beyond
//! the fast range of the lane-parallel `sin_cos` in one lane.

mod common;

use common::{config, Worst};
use denavit::nalgebra::{Matrix4, RealField, SMatrix, SVector};
use denavit::{DhChain, Dynamics, Kinematics, SplitMix64};
use denavit::lanes::{F32_LANES, F64_LANES};

generated_robots!();

/// Batch lengths: empty, one, around both lane widths (4 and 8 on SIMD targets), long.
const LENGTHS: [usize; 9] = [0, 1, 3, 4, 5, 8, 9, 17, 37];

/// Random states (q, q̇, q̈) of `runtime` rounded to `S`, as `S`.
fn states<S: RealField + Copy, const N: usize>(rng: &mut SplitMix64, runtime: &DhChain<f64, N>, len: usize) -> [Vec<SVector<S, N>>; 3] {
    let mut out = [Vec::new(), Vec::new(), Vec::new()];
    for _ in 0..len {
        let q = config(rng, runtime);
        let qd = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-2.0, 2.0));
        let qdd = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-2.0, 2.0));
        for (v, x) in out.iter_mut().zip([q, qd, qdd]) {
            v.push(x.cast::<S>());
        }
    }
    out
}

/// `m` in f64 (exact from f32).
fn wide<S: RealField + Copy, const R: usize, const C: usize>(m: &SMatrix<S, R, C>) -> SMatrix<f64, R, C> {
    m.map(|x| x.to_subset_unchecked())
}

/// Every batch of `robot` in `S` at every length of [`LENGTHS`]: equal to the scalar
/// method entry by entry, within `bounds` (kinematics, dynamics) of the runtime.
fn batches_match<S, const N: usize, R>(name: &str, robot: &R, runtime: &DhChain<f64, N>, bounds: [f64; 2], worst: &mut Worst)
where
    S: RealField + Copy,
    R: Dynamics<S, N>,
{
    let mut rng = SplitMix64::new(31);
    let nan = denavit::nalgebra::convert::<f64, S>(f64::NAN);
    for len in LENGTHS {
        let [q, qd, qdd] = states::<S, N>(&mut rng, runtime, len);
        let mut k = vec![Matrix4::repeat(nan); len];
        let mut j = vec![SMatrix::<S, 6, N>::repeat(nan); len];
        let mut tau = vec![SVector::<S, N>::repeat(nan); len];
        robot.fk_many(&q, &mut k);
        robot.jacobian_many(&q, &mut j);
        robot.inverse_dynamics_many(&q, &qd, &qdd, &mut tau);
        for i in 0..len {
            let at = format!("{name}, entry {i} of {len}");
            assert!(k[i] == robot.fk(&q[i]), "fk_many ≠ fk: {at}");
            assert!(j[i] == robot.jacobian(&q[i]), "jacobian_many ≠ jacobian: {at}");
            assert!(tau[i] == robot.inverse_dynamics(&q[i], &qd[i], &qdd[i]), "inverse_dynamics_many ≠ inverse_dynamics: {at}");
            let (q, qd, qdd) = (wide(&q[i]), wide(&qd[i]), wide(&qdd[i]));
            worst.check("fk_many", &wide(&k[i]), &runtime.fk(&q), bounds[0], &at);
            worst.check("jacobian_many", &wide(&j[i]), &runtime.jacobian(&q), bounds[0], &at);
            let tau_runtime = runtime.inverse_dynamics(&q, &qd, &qdd);
            worst.check("inverse_dynamics_many", &wide(&tau[i]), &tau_runtime, bounds[1], &at);
        }
    }
}

fn batches_match_the_scalar_methods<const N: usize, R>(name: &str, robot: &R, runtime: &DhChain<f64, N>)
where
    R: Dynamics<f64, N> + Dynamics<f32, N>,
{
    let mut worst = Worst::new(name);
    batches_match::<f64, N, R>(name, robot, runtime, [1e-12, 1e-10], &mut worst);
    batches_match::<f32, N, R>(&format!("{name} f32"), robot, runtime, [1e-4, 1e-3], &mut worst);
    // The runtime twin's batches (the traits' loops) are its scalar methods too.
    let [q, qd, qdd] = states::<f64, N>(&mut SplitMix64::new(37), runtime, 9);
    let (mut k, mut tau) = (vec![Matrix4::zeros(); 9], vec![SVector::zeros(); 9]);
    runtime.fk_many(&q, &mut k);
    runtime.inverse_dynamics_many(&q, &qd, &qdd, &mut tau);
    for i in 0..9 {
        assert!(k[i] == runtime.fk(&q[i]) && tau[i] == runtime.inverse_dynamics(&q[i], &qd[i], &qdd[i]), "{name}: runtime batch");
    }
    worst.report();
}

#[test]
fn batches_equal_the_scalar_methods_and_the_runtime_for_every_robot() {
    assert!(F64_LANES >= 1 && F32_LANES >= 1);
    for_each_generated!(batches_match_the_scalar_methods);
}

#[test]
fn a_batch_stops_at_the_shortest_slice_and_leaves_the_rest_of_out() {
    let runtime = Puma560::chain();
    let [q, qd, qdd] = states::<f64, 6>(&mut SplitMix64::new(41), &runtime, 11);
    let sentinel = Matrix4::repeat(-7.0);
    let mut k = vec![sentinel; 14];
    Puma560.fk_many(&q, &mut k);
    assert!(k[..11].iter().zip(&q).all(|(k, q)| *k == Puma560.fk(q)));
    assert!(k[11..].iter().all(|k| *k == sentinel), "entries beyond q are left alone");
    let mut j = vec![SMatrix::<f64, 6, 6>::zeros(); 6];
    Puma560.jacobian_many(&q, &mut j);
    assert!(j.iter().zip(&q).all(|(j, q)| *j == Puma560.jacobian(q)), "out shorter than q: out.len() entries");
    let mut tau = vec![SVector::<f64, 6>::repeat(-7.0); 11];
    Puma560.inverse_dynamics_many(&q, &qd[..10], &qdd, &mut tau);
    assert!((0..10).all(|i| tau[i] == Puma560.inverse_dynamics(&q[i], &qd[i], &qdd[i])));
    assert_eq!(tau[10], SVector::<f64, 6>::repeat(-7.0), "qd is one shorter: the last entry is left alone");
}

#[test]
fn an_angle_beyond_the_fast_range_in_one_lane_is_reduced_exactly() {
    let runtime = Puma560::chain();
    let [mut q, ..] = states::<f64, 6>(&mut SplitMix64::new(43), &runtime, 9);
    q[1][0] = 1e7;
    q[2][5] = -3e9;
    let mut k = vec![Matrix4::zeros(); 9];
    Puma560.fk_many(&q, &mut k);
    for (k, q) in k.iter().zip(&q) {
        assert!(*k == Puma560.fk(q));
        assert!((k - runtime.fk(q)).amax() < 1e-8, "{q}");
    }
    let q32: Vec<SVector<f32, 6>> = q.iter().map(|q| q.cast()).collect();
    let mut k32 = vec![Matrix4::zeros(); 9];
    Puma560.fk_many(&q32, &mut k32);
    assert!(k32.iter().zip(&q32).all(|(k, q)| *k == Puma560.fk(q)));
}
