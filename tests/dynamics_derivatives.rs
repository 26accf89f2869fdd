//! The derivatives of the dynamics (`DynamicsDerivatives`): the runtime's tangent
//! Newton–Euler passes against central differences of its own τ and q̈ (1e-6 relative,
//! 1000 states per robot of `robots/`), −D⁻¹ ∂τ/∂x and D⁻¹ D = 1; the `#[robot]`-generated
//! bodies against the runtime twin in f64 (∂τ 1e-12 relative; what solves with D, 1e-12 or
//! 1e-14 κ(D) where κ(D) > 100) and in f32 (1e-3 relative to the f64 runtime at the same,
//! f32-rounded, state). Among the tables: a massless link (the PUMA's link 1), prismatic
//! joints (the SCARA, the modified slider, the odd twists, Snake8), eight joints (Snake8);
//! one and sixteen joints, all-prismatic and ±1e3 rad in `extreme_tables.rs`, a singular D
//! (an Err, NaN without `try_`) in `generated_dynamics.rs`. Run with `--nocapture` for the
//! table of worst errors.

mod common;

use common::{central, chain, config, five_point, Worst};
use denavit::nalgebra::{SMatrix, SVector};
use denavit::{DhChain, Dynamics, DynamicsDerivatives, SplitMix64};

generated_robots!();

/// A random state (q, q̇, q̈ or τ): q within the limits, q̇ and q̈ in [−2, 2], τ the
/// inverse dynamics of a q̈ in [−2, 2] (so that forward dynamics is of the same size).
fn state<const N: usize>(rng: &mut SplitMix64, runtime: &DhChain<f64, N>) -> [SVector<f64, N>; 3] {
    let q = config(rng, runtime);
    let [qd, qdd] = [0, 1].map(|_| SVector::from_fn(|_, _| rng.uniform(-2.0, 2.0)));
    [q, qd, qdd]
}

/// The runtime's ∂τ/∂q, ∂τ/∂q̇ at 1000 states against central differences of its τ; at
/// every tenth (each difference of q̈ a factorisation of D, so that the debug build stays
/// quick) ∂q̈/∂q, ∂q̈/∂q̇ and D⁻¹ against differences of its q̈, ∂q̈/∂x = −D⁻¹ ∂τ/∂x at
/// q̈ = FD(τ), and D⁻¹ D = 1.
fn runtime_derivatives_are_the_differences<const N: usize>(name: &str) {
    let robot = chain::<N>(name);
    let mut worst = Worst::new(name);
    let mut rng = SplitMix64::new(41);
    for sample in 0..1000 {
        let [q, qd, qdd] = state(&mut rng, &robot);
        let at = q.transpose();
        let (dq, dqd) = robot.inverse_dynamics_derivatives(&q, &qd, &qdd);
        worst.check("∂τ/∂q", &dq, &central(&q, |q| robot.inverse_dynamics(q, &qd, &qdd)), 1e-6, &at);
        worst.check("∂τ/∂q̇", &dqd, &central(&qd, |qd| robot.inverse_dynamics(&q, qd, &qdd)), 1e-6, &at);
        if sample % 10 != 0 {
            continue;
        }
        let tau = robot.inverse_dynamics(&q, &qd, &qdd);
        let (aq, aqd, minv) = robot.try_forward_dynamics_derivatives(&q, &qd, &tau).expect("D is positive definite");
        let d = robot.mass_matrix(&q);
        worst.check("D⁻¹ D = 1", &(minv * d), &SMatrix::identity(), 1e-10, &at);
        worst.check("D⁻¹", &robot.mass_matrix_inverse(&q), &minv, 0.0, &at);
        let fd = robot.forward_dynamics(&q, &qd, &tau);
        let (dq, dqd) = robot.inverse_dynamics_derivatives(&q, &qd, &fd);
        worst.check("∂q̈/∂q = −D⁻¹ ∂τ/∂q", &aq, &(-minv * dq), 1e-10, &at);
        worst.check("∂q̈/∂q̇ = −D⁻¹ ∂τ/∂q̇", &aqd, &(-minv * dqd), 1e-10, &at);
        worst.check("∂q̈/∂q", &aq, &five_point(&q, |q| robot.forward_dynamics(q, &qd, &tau)), 1e-6, &at);
        worst.check("∂q̈/∂q̇", &aqd, &five_point(&qd, |qd| robot.forward_dynamics(&q, qd, &tau)), 1e-6, &at);
        worst.check("∂q̈/∂τ", &minv, &five_point(&tau, |tau| robot.forward_dynamics(&q, &qd, tau)), 1e-6, &at);
    }
    worst.report();
}

/// One test per robot, so that they run in parallel.
macro_rules! runtime_tests {
    ($($test:ident: $n:literal $name:literal),* $(,)?) => {$(
        #[test]
        fn $test() {
            runtime_derivatives_are_the_differences::<$n>($name);
        }
    )*};
}

runtime_tests! {
    runtime_scara: 4 "scara",
    runtime_puma560: 6 "puma560",
    runtime_stanford: 6 "stanford",
    runtime_ur5: 6 "ur5",
    runtime_panda: 7 "panda",
    runtime_iiwa7: 7 "iiwa7",
    runtime_planar2r: 2 "planar2r",
    runtime_planar3r: 3 "planar3r",
    runtime_so100: 5 "so100",
    runtime_urdf_ur5: 6 "urdf/ur5",
    runtime_urdf_panda: 7 "urdf/panda",
    runtime_urdf_kinova: 6 "urdf/kinova",
    runtime_urdf_twodofs: 2 "urdf/twodofs",
}

/// Random states per generated robot.
const SAMPLES: usize = 200;

fn generated_derivatives_equal_the_runtime<const N: usize, R>(name: &str, robot: &R, runtime: &DhChain<f64, N>)
where
    R: DynamicsDerivatives<f64, N> + DynamicsDerivatives<f32, N>,
{
    let mut worst = Worst::new(name);
    let mut rng = SplitMix64::new(43);
    for _ in 0..SAMPLES {
        let s = state(&mut rng, runtime);
        let [q, qd, qdd] = s;
        let at = q.transpose();
        let tau = runtime.inverse_dynamics(&q, &qd, &qdd);
        let (dq, dqd) = runtime.inverse_dynamics_derivatives(&q, &qd, &qdd);
        let (gq, gqd) = DynamicsDerivatives::<f64, N>::inverse_dynamics_derivatives(robot, &q, &qd, &qdd);
        worst.check("∂τ/∂q", &gq, &dq, 1e-12, &at);
        worst.check("∂τ/∂q̇", &gqd, &dqd, 1e-12, &at);
        let (aq, aqd, minv) = runtime.try_forward_dynamics_derivatives(&q, &qd, &tau).expect("D is positive definite");
        // Two correct solves with D differ by up to κ(D) ε relative: 1e-12, or 1e-14 κ where
        // D is worse conditioned than 100.
        let d = runtime.mass_matrix(&q);
        let sigma = denavit::nalgebra::DMatrix::from_fn(N, N, |r, c| d[(r, c)]).singular_values();
        let solved = (1e-14 * sigma.max() / sigma.min()).max(1e-12_f64);
        let g_minv = DynamicsDerivatives::<f64, N>::try_mass_matrix_inverse(robot, &q).expect("D is positive definite");
        worst.check("D⁻¹ (1e-14 κ)", &g_minv, &minv, solved, &at);
        let (gaq, gaqd, g_minv) =
            DynamicsDerivatives::<f64, N>::try_forward_dynamics_derivatives(robot, &q, &qd, &tau).expect("D is positive definite");
        worst.check("∂q̈/∂q (1e-14 κ)", &gaq, &aq, solved, &at);
        worst.check("∂q̈/∂q̇ (1e-14 κ)", &gaqd, &aqd, solved, &at);
        worst.check("∂q̈/∂τ (1e-14 κ)", &g_minv, &minv, solved, &at);

        // f32 at the f32-rounded state, against the f64 runtime there.
        let [q32, qd32, qdd32] = s.map(|x| x.cast::<f32>());
        let [q, qd, qdd] = [q32, qd32, qdd32].map(|x| x.cast::<f64>());
        let at = q.transpose();
        let (dq, dqd) = runtime.inverse_dynamics_derivatives(&q, &qd, &qdd);
        let (gq, gqd) = DynamicsDerivatives::<f32, N>::inverse_dynamics_derivatives(robot, &q32, &qd32, &qdd32);
        worst.check("∂τ/∂q f32", &gq.cast(), &dq, 1e-3, &at);
        worst.check("∂τ/∂q̇ f32", &gqd.cast(), &dqd, 1e-3, &at);
        let tau32 = runtime.inverse_dynamics(&q, &qd, &qdd).cast::<f32>();
        let (aq, aqd, minv) = runtime.try_forward_dynamics_derivatives(&q, &qd, &tau32.cast()).expect("D is positive definite");
        let (gaq, gaqd, g_minv) = DynamicsDerivatives::<f32, N>::try_forward_dynamics_derivatives(robot, &q32, &qd32, &tau32)
            .expect("D is positive definite in f32");
        worst.check("∂q̈/∂q f32", &gaq.cast(), &aq, 1e-3, &at);
        worst.check("∂q̈/∂q̇ f32", &gaqd.cast(), &aqd, 1e-3, &at);
        worst.check("D⁻¹ f32", &g_minv.cast(), &minv, 1e-3, &at);
    }
    worst.report();
}

/// The robots of the first of the two tests below (the other takes the rest), so that they
/// run in parallel.
const FIRST_HALF: [&str; 8] = ["scara", "puma560", "stanford", "ur5", "panda", "iiwa7", "planar2r", "planar3r"];

fn first_half<const N: usize, R>(name: &str, robot: &R, runtime: &DhChain<f64, N>)
where
    R: DynamicsDerivatives<f64, N> + DynamicsDerivatives<f32, N>,
{
    if FIRST_HALF.contains(&name) {
        generated_derivatives_equal_the_runtime(name, robot, runtime);
    }
}

fn second_half<const N: usize, R>(name: &str, robot: &R, runtime: &DhChain<f64, N>)
where
    R: DynamicsDerivatives<f64, N> + DynamicsDerivatives<f32, N>,
{
    if !FIRST_HALF.contains(&name) {
        generated_derivatives_equal_the_runtime(name, robot, runtime);
    }
}

#[test]
fn generated_derivatives_equal_the_runtime_robots_files() {
    for_each_generated!(first_half);
}

#[test]
fn generated_derivatives_equal_the_runtime_urdf_and_inline_tables() {
    for_each_generated!(second_half);
}
