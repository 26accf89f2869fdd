//! The `#[robot(…, ik_free = "…")]`-generated closed-form IK of a 7-joint arm with one
//! joint held (`ClosedFormIkFree::ik_all_free`), the KUKA iiwa with A1 or A3 held,
//! against its runtime twin `DhChain::ik_all_free`: at `DENAVIT_IK_SAMPLES` (default
//! 10 000) random q within the limits, q (mod 2π) is among the generated solutions, the
//! generated set is the runtime's one for one, and every solution keeps q_free and
//! reproduces K(q) to 1e-10 (m, rad); in f32 every solution reproduces it to 1e-4.
//! "Among" and "one for one" within 1e-9, or where the six other joints are nearly
//! singular (A4 near 0 makes A3 and A5 nearly coaxial) within 1e-14 times
//! `ik_free_sensitivity`: what rounding alone allows.

mod common;

use common::{chain, config, residual};
use denavit::closed_form::ClosedFormIkFree;
use denavit::nalgebra::{Matrix4, SVector};
use denavit::{Kinematics, SplitMix64, Task};

/// The iiwa with A3 held: a spherical-wrist arm of the other six, the held joint
/// between shoulder and elbow.
#[denavit::robot(file = "robots/iiwa7.toml", ik_free = "A3")]
struct IiwaA3;

/// The iiwa with A1 held: the held joint before the first of the six.
#[denavit::robot(file = "robots/iiwa7.toml", ik_free = "A1")]
struct IiwaA1;

fn samples() -> usize {
    std::env::var("DENAVIT_IK_SAMPLES").ok().and_then(|s| s.parse().ok()).unwrap_or(10_000)
}


fn completeness<R>(robot: &R)
where
    R: ClosedFormIkFree<f64, 7> + ClosedFormIkFree<f32, 7>,
{
    let free = <R as ClosedFormIkFree<f64, 7>>::FREE;
    let arm = chain::<7>("iiwa7");
    let mut rng = SplitMix64::new(0x1c_2027 + free as u64);
    let (mut solutions, mut worst) = (0, 0.0_f64);
    for _ in 0..samples() {
        let q = config(&mut rng, &arm);
        let target = arm.fk(&q);
        let tol = 1e-9f64.max(1e-14 * arm.ik_free_sensitivity(&q, free));
        let got = ClosedFormIkFree::<f64, 7>::ik_all_free(robot, &target, q[free]);
        assert!(got.iter().any(|s| got.distance(s, &q) <= tol), "A{} held: q = {q:?} not in {:?}", free + 1, &got[..]);
        let want = arm.ik_all_free(&target, free, q[free]).unwrap();
        assert_eq!(got.len(), want.len(), "q = {q:?}: generated {:?}, runtime {:?}", &got[..], &want[..]);
        assert!(want.iter().all(|w| got.iter().any(|g| got.distance(g, w) <= tol)), "q = {q:?}: generated {:?}, runtime {:?}", &got[..], &want[..]);
        for s in &got {
            assert_eq!(s[free], q[free], "the held joint moved");
            let e = residual(&arm, &target, s, Task::full());
            worst = worst.max(e);
            assert!(e <= 1e-10, "{s:?} misses K(q) by {e:e}");
        }
        solutions += got.len();
        let (target32, q_free32) = (target.cast::<f32>(), q[free] as f32);
        for s in &ClosedFormIkFree::<f32, 7>::ik_all_free(robot, &target32, q_free32) {
            let e = residual(&arm, &target, &s.cast::<f64>(), Task::full());
            assert!(e <= 1e-4, "f32: {s:?} misses K(q) by {e:e}");
        }
    }
    println!("iiwa, A{} held: {:.2} solutions per pose, worst residual {worst:.1e}", free + 1, solutions as f64 / samples() as f64);
    assert!(solutions >= samples() && solutions <= 8 * samples());
}

#[test]
fn iiwa_with_a3_held_finds_q_and_equals_the_runtime() {
    assert_eq!(<IiwaA3 as ClosedFormIkFree<f64, 7>>::FREE, 2);
    completeness(&IiwaA3);
}

#[test]
fn iiwa_with_a1_held_finds_q_and_equals_the_runtime() {
    assert_eq!(<IiwaA1 as ClosedFormIkFree<f64, 7>>::FREE, 0);
    completeness(&IiwaA1);
}

#[test]
fn held_angle_out_of_limits_bad_targets_and_nearest() {
    let arm = chain::<7>("iiwa7");
    let q = SVector::<f64, 7>::from([0.3, 0.5, 0.2, -1.0, 0.4, 0.6, 0.1]);
    let target = arm.fk(&q);
    // A3's limits are ±170°.
    assert!(IiwaA3.ik_all_free(&target, 3.1).is_empty());
    assert!(IiwaA3.ik_all_free(&Matrix4::from_element(f64::NAN), 0.2).is_empty());
    let near = IiwaA3.ik_nearest_free(&target, 0.2, &(q + SVector::repeat(0.05))).unwrap();
    assert!((near - q).amax() < 1e-9, "{near:?}");
    // Holding A3 at another angle moves the elbow round the shoulder–wrist line: the
    // same pose, other q.
    let other = IiwaA3.ik_all_free(&target, -0.4);
    assert!(!other.is_empty() && other.iter().all(|s| s[2] == -0.4 && residual(&arm, &target, s, Task::full()) <= 1e-10));
}
