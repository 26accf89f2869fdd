//! Numeric IK on every robot in `robots/`: random reachable targets K(q*) are reached
//! to 1e-9 from a start near q*, within the limits; a target 10 m away is an Err.

mod common;

use common::{chain, config, task};
use denavit::nalgebra::{Matrix4, SVector};
use denavit::{IkOptions, Kinematics, SplitMix64};


fn within_limits<const N: usize>(limits: &[Option<[f64; 2]>; N], q: &SVector<f64, N>) -> bool {
    limits.iter().zip(q.iter()).all(|(l, x)| l.map_or(true, |[lo, hi]| lo <= *x && *x <= hi))
}

fn reaches_random_targets<const N: usize>(name: &str) {
    let robot = chain::<N>(name);
    let options = IkOptions::for_task(task(name));
    let mut rng = SplitMix64::new(3);
    for case in 0..40 {
        let q_star = config(&mut rng, &robot);
        let target = robot.fk(&q_star);
        let q0 = (q_star + SVector::<f64, N>::from_fn(|_, _| rng.uniform(-0.1, 0.1)))
            .zip_map(&SVector::from(robot.joint_limits()), |x, l| l.map_or(x, |[lo, hi]| x.clamp(lo, hi)));
        let sol = robot.ik(&target, &q0, &options).unwrap_or_else(|e| panic!("{name} case {case}: {e}"));
        assert!(sol.error < 1e-9, "{name} case {case}: error {}", sol.error);
        assert!(within_limits(&robot.joint_limits(), &sol.q), "{name} case {case}: q outside the limits");
        let reached = robot.fk(&sol.q);
        let selected = task(name).select(&denavit::task::pose_error(&target, &reached));
        assert!(selected.norm() < 1e-9, "{name} case {case}: K(q) misses the target by {}", selected.norm());
    }
}

fn far_targets_are_errors<const N: usize>(name: &str) {
    let robot = chain::<N>(name);
    let mut target = Matrix4::identity();
    target[(0, 3)] = 10.0;
    let q0 = SVector::<f64, N>::from_fn(|i, _| robot.joints[i].limits.map_or(0.1, |[lo, hi]| 0.5 * (lo + hi)));
    let result = robot.ik(&target, &q0, &IkOptions::for_task(task(name)));
    let err = result.expect_err("a target 10 m away must be an Err");
    let best = err.best().expect("the error carries the best configuration reached");
    assert!(best.error > 1.0, "{name}: reported error {} for a 10 m target", best.error);
}

#[test]
fn every_robot_reaches_random_targets() {
    for_each_robot!(reaches_random_targets);
}

#[test]
fn every_robot_fails_on_far_targets() {
    for_each_robot!(far_targets_are_errors);
}
