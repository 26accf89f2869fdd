//! The `#[robot]`-generated dynamics of every robot in `robots/` and of inline tables
//! with odd cases, against the runtime twin `X::chain()`: D, C, G, τ, the bias C q̇ + G
//! and q̈ at random states, in f64 (1e-10 relative) and in f32 (1e-3 relative to the f64
//! runtime at the same, f32-rounded, state); the lecture's properties on the generated
//! code; and forward dynamics, D⁻¹ and the forward derivatives of a singular D as an Err.
//! Run with `--nocapture` for the table of worst errors.

mod common;

use common::{config, Worst};
use denavit::nalgebra::SVector;
use denavit::{DhChain, Dynamics, DynamicsDerivatives, DynamicsError, SplitMix64};

generated_robots!();

/// Random states per robot.
const SAMPLES: usize = 100;

/// A random state (q, q̇, q̈): q within the limits, q̇ and q̈ in [−2, 2].
type State<const N: usize> = (SVector<f64, N>, SVector<f64, N>, SVector<f64, N>);

fn state<const N: usize>(rng: &mut SplitMix64, runtime: &DhChain<f64, N>) -> State<N> {
    let q = config(rng, runtime);
    let qd = SVector::from_fn(|_, _| rng.uniform(-2.0, 2.0));
    let qdd = SVector::from_fn(|_, _| rng.uniform(-2.0, 2.0));
    (q, qd, qdd)
}

/// The f64 state nearest to `s` in f32, and that f32 state.
fn rounded<const N: usize>(s: &State<N>) -> (State<N>, [SVector<f32, N>; 3]) {
    let s32 = [s.0.cast::<f32>(), s.1.cast::<f32>(), s.2.cast::<f32>()];
    ((s32[0].cast(), s32[1].cast(), s32[2].cast()), s32)
}

fn dynamics_match_the_runtime<const N: usize, R>(name: &str, robot: &R, runtime: &DhChain<f64, N>)
where
    R: Dynamics<f64, N> + Dynamics<f32, N>,
{
    let mut worst = Worst::new(name);
    let mut rng = SplitMix64::new(29);
    for _ in 0..SAMPLES {
        let s = state(&mut rng, runtime);
        let (q, qd, qdd) = s;
        let at = q.transpose();
        // τ of the runtime, so that the expected q̈ of forward dynamics is q̈ itself.
        let tau = runtime.inverse_dynamics(&q, &qd, &qdd);
        let fd = runtime.try_forward_dynamics(&q, &qd, &tau).expect("D is positive definite");
        worst.check("mass_matrix", &Dynamics::<f64, N>::mass_matrix(robot, &q), &runtime.mass_matrix(&q), 1e-10, &at);
        worst.check("coriolis", &Dynamics::<f64, N>::coriolis(robot, &q, &qd), &runtime.coriolis(&q, &qd), 1e-10, &at);
        worst.check("gravity", &Dynamics::<f64, N>::gravity(robot, &q), &runtime.gravity(&q), 1e-10, &at);
        worst.check("inverse_dynamics", &Dynamics::<f64, N>::inverse_dynamics(robot, &q, &qd, &qdd), &tau, 1e-10, &at);
        worst.check("bias", &Dynamics::<f64, N>::bias(robot, &q, &qd), &runtime.bias(&q, &qd), 1e-10, &at);
        let fd64 = Dynamics::<f64, N>::try_forward_dynamics(robot, &q, &qd, &tau).expect("D is positive definite");
        worst.check("forward_dynamics", &fd64, &fd, 1e-10, &at);

        let ((q, qd, qdd), [q32, qd32, qdd32]) = rounded(&s);
        let at = q.transpose();
        let tau = runtime.inverse_dynamics(&q, &qd, &qdd);
        let d32 = Dynamics::<f32, N>::mass_matrix(robot, &q32).cast::<f64>();
        worst.check("mass_matrix f32", &d32, &runtime.mass_matrix(&q), 1e-3, &at);
        let c32 = Dynamics::<f32, N>::coriolis(robot, &q32, &qd32).cast::<f64>();
        worst.check("coriolis f32", &c32, &runtime.coriolis(&q, &qd), 1e-3, &at);
        let g32 = Dynamics::<f32, N>::gravity(robot, &q32).cast::<f64>();
        worst.check("gravity f32", &g32, &runtime.gravity(&q), 1e-3, &at);
        let tau32 = Dynamics::<f32, N>::inverse_dynamics(robot, &q32, &qd32, &qdd32).cast::<f64>();
        worst.check("inverse_dynamics f32", &tau32, &tau, 1e-3, &at);
        let bias32 = Dynamics::<f32, N>::bias(robot, &q32, &qd32).cast::<f64>();
        worst.check("bias f32", &bias32, &runtime.bias(&q, &qd), 1e-3, &at);
        let tau32 = tau.cast::<f32>();
        let fd = runtime.try_forward_dynamics(&q, &qd, &tau32.cast()).expect("D is positive definite");
        let fd32 = Dynamics::<f32, N>::try_forward_dynamics(robot, &q32, &qd32, &tau32)
            .expect("D is positive definite in f32")
            .cast::<f64>();
        worst.check("forward_dynamics f32", &fd32, &fd, 1e-3, &at);
    }
    worst.report();
}

#[test]
fn generated_dynamics_equal_the_runtime_in_f64_and_f32() {
    for_each_generated!(dynamics_match_the_runtime);
}

/// The lecture's properties on the generated code alone (f64): D symmetric positive
/// definite, Ḋ − 2C skew-symmetric (Ḋ by central differences of the generated D along
/// q̇), τ = D q̈ + C q̇ + G, and forward dynamics inverting inverse dynamics.
fn generated_dynamics_have_the_lecture_properties<const N: usize, R: Dynamics<f64, N>>(
    name: &str,
    robot: &R,
    runtime: &DhChain<f64, N>,
) {
    let mut worst = Worst::new(name);
    let mut rng = SplitMix64::new(31);
    for _ in 0..SAMPLES {
        let (q, qd, qdd) = state(&mut rng, runtime);
        let at = q.transpose();
        let d = robot.mass_matrix(&q);
        worst.check("D = Dᵀ", &d, &d.transpose(), 1e-12, &at);
        assert!(d.cholesky().is_some(), "{name}: D not positive definite at {at}");
        let h = 1e-6;
        let d_dot = (robot.mass_matrix(&(q + qd * h)) - robot.mass_matrix(&(q - qd * h))) / (2.0 * h);
        let n = d_dot - robot.coriolis(&q, &qd) * 2.0;
        worst.check("Ḋ − 2C skew", &n, &(-n.transpose()), 1e-6, &at);
        let tau = robot.inverse_dynamics(&q, &qd, &qdd);
        let sum = d * qdd + robot.coriolis(&q, &qd) * qd + robot.gravity(&q);
        worst.check("τ = D q̈ + C q̇ + G", &tau, &sum, 1e-12, &at);
        let tau = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-5.0, 5.0));
        let fd = robot.try_forward_dynamics(&q, &qd, &tau).expect("D is positive definite");
        worst.check("ID(FD(τ)) = τ", &robot.inverse_dynamics(&q, &qd, &fd), &tau, 1e-10, &at);
    }
    worst.report();
}

#[test]
fn generated_dynamics_have_the_lecture_properties_for_every_robot() {
    for_each_generated!(generated_dynamics_have_the_lecture_properties);
}

/// Link 2 is a thin rod on joint axis 2 (centre of mass at frame 2's origin, which lies on
/// z_1 = z_2, and I_zz = 0): q̇_2 moves no mass, so D = diag(D_11, 0) at every q.
#[denavit::robot(
    //        θ   d    a    α
    revolute( q1, 0,   0.4, 0, mass = 1.0, com = [-0.2, 0, 0], inertia = [1e-3, 0.01, 0.01, 0, 0, 0] ),
    revolute( q2, 0.1, 0,   0, mass = 0.5, com = [0, 0, 0],    inertia = [0.01, 0.01, 0, 0, 0, 0] ),
)]
#[derive(Clone, Copy, Debug)]
struct RodOnAxis;

#[test]
fn forward_dynamics_of_a_singular_mass_matrix_is_an_error() {
    let runtime = RodOnAxis::chain();
    let mut rng = SplitMix64::new(37);
    for _ in 0..20 {
        let (q, qd, tau) = state(&mut rng, &runtime);
        let d = RodOnAxis.mass_matrix(&q);
        assert!(d[(1, 1)].abs() < 1e-15 && d[(0, 1)].abs() < 1e-15, "D_22 = {}, D_12 = {}", d[(1, 1)], d[(0, 1)]);
        assert!(d[(0, 0)] > 0.1, "D_11 = {}", d[(0, 0)]);
        let singular = Err(DynamicsError::SingularMassMatrix);
        assert_eq!(RodOnAxis.try_forward_dynamics(&q, &qd, &tau), singular);
        let (q32, qd32, tau32) = (q.cast::<f32>(), qd.cast::<f32>(), tau.cast::<f32>());
        assert_eq!(RodOnAxis.try_forward_dynamics(&q32, &qd32, &tau32), singular.map(|v| v.cast()));
        assert!(RodOnAxis.forward_dynamics(&q, &qd, &tau).iter().all(|x| x.is_nan()));
        assert_eq!(runtime.try_forward_dynamics(&q, &qd, &tau), singular, "the runtime agrees");
    }
}

#[test]
fn a_singular_mass_matrix_has_no_inverse_nor_forward_derivatives() {
    let runtime = RodOnAxis::chain();
    let mut rng = SplitMix64::new(47);
    macro_rules! singular {
        ($e:expr, $($what:tt)*) => {
            assert!(matches!($e, Err(DynamicsError::SingularMassMatrix)), $($what)*)
        };
    }
    for _ in 0..20 {
        let (q, qd, tau) = state(&mut rng, &runtime);
        singular!(RodOnAxis.try_mass_matrix_inverse(&q), "generated D⁻¹");
        singular!(runtime.try_mass_matrix_inverse(&q), "runtime D⁻¹");
        singular!(RodOnAxis.try_forward_dynamics_derivatives(&q, &qd, &tau), "generated ∂q̈");
        singular!(runtime.try_forward_dynamics_derivatives(&q, &qd, &tau), "runtime ∂q̈");
        singular!(RodOnAxis.try_mass_matrix_inverse(&q.cast::<f32>()), "generated D⁻¹ f32");
        assert!(RodOnAxis.mass_matrix_inverse(&q).iter().all(|x| x.is_nan()));
        let (a, b, c) = runtime.forward_dynamics_derivatives(&q, &qd, &tau);
        assert!(a.iter().chain(b.iter()).chain(c.iter()).all(|x| x.is_nan()));
        // ∂τ/∂q and ∂τ/∂q̇ need no inverse: finite, and equal.
        let (g, r) = (RodOnAxis.inverse_dynamics_derivatives(&q, &qd, &tau), runtime.inverse_dynamics_derivatives(&q, &qd, &tau));
        assert!(common::rel_error(&g.0, &r.0) < 1e-12 && common::rel_error(&g.1, &r.1) < 1e-12);
    }
}
