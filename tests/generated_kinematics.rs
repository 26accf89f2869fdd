//! The `#[robot]`-generated kinematics of every robot in `robots/` and of inline tables
//! with odd cases, against the runtime twin `X::chain()`: K(q), the frames, J(q),
//! `fk_jacobian` and J̇ q̇ at random states, in f64 (1e-12 relative) and in f32 (1e-4
//! relative to the f64 runtime at the same, f32-rounded, q and q̇); the provided methods (IK, statics) running on
//! the generated code. Run with `--nocapture` for the table of worst errors.

mod common;

use common::{chain, config, Worst};
use denavit::nalgebra::{Matrix4, SVector};
use denavit::{DhChain, IkOptions, Kinematics, SplitMix64, Task};

generated_robots!();

/// Random configurations per robot.
const SAMPLES: usize = 200;

/// Compares the frames base · A_1 ⋯ A_i, i = 1..N, one by one.
fn check_frames<const N: usize>(
    worst: &mut Worst,
    what: &str,
    generated: &[Matrix4<f64>; N],
    runtime: &[Matrix4<f64>; N],
    bound: f64,
    at: &dyn core::fmt::Display,
) {
    for (g, r) in generated.iter().zip(runtime) {
        worst.check(what, g, r, bound, at);
    }
}

fn kinematics_match_the_runtime<const N: usize, R>(name: &str, robot: &R, runtime: &DhChain<f64, N>)
where
    R: Kinematics<f64, N> + Kinematics<f32, N>,
{
    let mut worst = Worst::new(name);
    let mut rng = SplitMix64::new(17);
    let mut velocities = SplitMix64::new(19);
    assert_eq!(Kinematics::<f64, N>::joint_limits(robot), runtime.joint_limits(), "{name}: limits");
    assert_eq!(Kinematics::<f64, N>::reach(robot), runtime.reach(), "{name}: reach");
    for _ in 0..SAMPLES {
        let q = config(&mut rng, runtime);
        let at = q.transpose();
        worst.check("fk", &Kinematics::<f64, N>::fk(robot, &q), &runtime.fk(&q), 1e-12, &at);
        let frames = Kinematics::<f64, N>::frames(robot, &q);
        check_frames(&mut worst, "frames", &frames, &runtime.frames(&q), 1e-12, &at);
        let j = runtime.jacobian(&q);
        worst.check("jacobian", &Kinematics::<f64, N>::jacobian(robot, &q), &j, 1e-12, &at);
        let wrench = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-10.0, 10.0));
        let tau = Kinematics::<f64, N>::static_torques(robot, &q, &wrench);
        worst.check("static_torques", &tau, &(j.transpose() * wrench), 1e-12, &at);
        let (k, jk) = Kinematics::<f64, N>::fk_jacobian(robot, &q);
        worst.check("fk_jacobian: K", &k, &runtime.fk(&q), 1e-12, &at);
        worst.check("fk_jacobian: J", &jk, &j, 1e-12, &at);
        let qd = SVector::<f64, N>::from_fn(|_, _| velocities.uniform(-2.0, 2.0));
        let jdq = Kinematics::<f64, N>::jacobian_dot_qd(robot, &q, &qd);
        worst.check("jacobian_dot_qd", &jdq, &runtime.jacobian_dot_qd(&q, &qd), 1e-12, &at);

        // f32: the generated code at the f32-rounded q against the f64 runtime there.
        let q32 = q.cast::<f32>();
        let q = q32.cast::<f64>();
        let at = q.transpose();
        let fk32 = Kinematics::<f32, N>::fk(robot, &q32).cast::<f64>();
        worst.check("fk f32", &fk32, &runtime.fk(&q), 1e-4, &at);
        let frames32 = Kinematics::<f32, N>::frames(robot, &q32).map(|f| f.cast::<f64>());
        check_frames(&mut worst, "frames f32", &frames32, &runtime.frames(&q), 1e-4, &at);
        let j32 = Kinematics::<f32, N>::jacobian(robot, &q32).cast::<f64>();
        worst.check("jacobian f32", &j32, &runtime.jacobian(&q), 1e-4, &at);
        let (k32, jk32) = Kinematics::<f32, N>::fk_jacobian(robot, &q32);
        worst.check("fk_jacobian: K f32", &k32.cast::<f64>(), &runtime.fk(&q), 1e-4, &at);
        worst.check("fk_jacobian: J f32", &jk32.cast::<f64>(), &runtime.jacobian(&q), 1e-4, &at);
        let qd32 = qd.cast::<f32>();
        let jdq32 = Kinematics::<f32, N>::jacobian_dot_qd(robot, &q32, &qd32).cast::<f64>();
        worst.check("jacobian_dot_qd f32", &jdq32, &runtime.jacobian_dot_qd(&q, &qd32.cast()), 1e-4, &at);
    }
    worst.report();
}

#[test]
fn generated_kinematics_equal_the_runtime_in_f64_and_f32() {
    for_each_generated!(kinematics_match_the_runtime);
}

#[test]
fn runtime_twins_of_file_robots_are_the_loaded_tables() {
    assert_eq!(Scara::chain(), chain::<4>("scara"));
    assert_eq!(Puma560::chain(), chain::<6>("puma560"));
    assert_eq!(Stanford::chain(), chain::<6>("stanford"));
    assert_eq!(Ur5::chain(), chain::<6>("ur5"));
    assert_eq!(Panda::chain(), chain::<7>("panda"));
    assert_eq!(Iiwa7::chain(), chain::<7>("iiwa7"));
    assert_eq!(Planar2r::chain(), chain::<2>("planar2r"));
    assert_eq!(Planar3r::chain(), chain::<3>("planar3r"));
    // The tables from the URDFs are those `denavit urdf` wrote beside them.
    assert_eq!(Ur5Urdf::chain(), chain::<6>("urdf/ur5"));
    assert_eq!(PandaUrdf::chain(), chain::<7>("urdf/panda"));
    assert_eq!(KinovaUrdf::chain(), chain::<6>("urdf/kinova"));
    assert_eq!(TwodofsUrdf::chain(), chain::<2>("urdf/twodofs"));
    assert_eq!((Scara::DOF, Snake8::DOF, Pendulum::DOF), (4, 8, 1));
    assert_eq!(ModifiedSlider::JOINT_NAMES, ["q1", "q2", "q3", "q4"]);
}

/// IK run on the generated code reaches K(q*) (the runtime's) from a start near q*,
/// checked with the runtime's K at the solution.
fn generated_ik_reaches<const N: usize, R: Kinematics<f64, N>>(
    name: &str,
    robot: &R,
    runtime: &DhChain<f64, N>,
    task: Task,
) {
    let options = IkOptions::for_task(task);
    let limits = SVector::from(runtime.joint_limits());
    let mut rng = SplitMix64::new(23);
    for case in 0..40 {
        let q_star = config(&mut rng, runtime);
        let target = runtime.fk(&q_star);
        let q0 = (q_star + SVector::<f64, N>::from_fn(|_, _| rng.uniform(-0.1, 0.1)))
            .zip_map(&limits, |x, l| l.map_or(x, |[lo, hi]| x.clamp(lo, hi)));
        let sol = robot.ik(&target, &q0, &options).unwrap_or_else(|e| panic!("{name} case {case}: {e}"));
        let miss = task.select(&denavit::task::pose_error(&target, &runtime.fk(&sol.q))).norm();
        assert!(sol.error < 1e-9 && miss < 1e-9, "{name} case {case}: error {}, K(q) misses by {miss:e}", sol.error);
    }
}

#[test]
fn ik_on_the_generated_scara_and_puma_reaches_the_target() {
    generated_ik_reaches(
        "scara",
        &Scara,
        &Scara::chain(),
        Task::X | Task::Y | Task::Z | Task::RZ,
    );
    generated_ik_reaches("puma560", &Puma560, &Puma560::chain(), Task::full());
}
