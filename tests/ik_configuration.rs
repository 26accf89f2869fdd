//! Configurations of the closed-form IK (shoulder, elbow, wrist), generated and runtime:
//! for every robot in a family, at `DENAVIT_IK_SAMPLES` (default 10 000) random q within
//! the limits, `configuration(q)` is the same generated and runtime; the solutions of
//! K(q) have pairwise different configurations (each branch is one solution), every
//! configuration of the family occurs over the samples, and
//! `ik_configured(K(q), configuration(q))` is q itself (mod 2π, 1e-9; the runtime's at
//! every tenth q). What the names
//! mean on the PUMA 560 and the UR5 (axis 1 vertical): the elbow up is above the line
//! from the shoulder to the point it places, the shoulder front is the wrist in front
//! of axis 1 as z_1 × z_2 points, and the wrist flips with the sign of q5.

mod common;

use std::collections::HashSet;

use common::{chain, config};
use denavit::closed_form::{ClosedFormIk, Configuration, Elbow, ShoulderSide, Wrist};
use denavit::nalgebra::{SVector, Vector3};
use denavit::{DhChain, Kinematics, SplitMix64};

generated_robots!();

fn samples() -> usize {
    std::env::var("DENAVIT_IK_SAMPLES").ok().and_then(|s| s.parse().ok()).unwrap_or(10_000)
}

/// How many choices each family makes: the configurations seen must number 2^choices.
fn choices(c: &Configuration) -> u32 {
    u32::from(c.shoulder.is_some()) + u32::from(c.elbow.is_some()) + u32::from(c.wrist.is_some())
}

fn labels_of<const N: usize, R: ClosedFormIk<f64, N>>(name: &str, robot: &R, arm: &DhChain<f64, N>) {
    let mut rng = SplitMix64::new(41);
    let mut seen = HashSet::new();
    let mut counted = None;
    for case in 0..samples() {
        let q = config(&mut rng, arm);
        let own = robot.configuration(&q);
        assert_eq!(arm.configuration(&q), Ok(own), "{name} case {case}: runtime and generated disagree at {q:?}");
        let n = *counted.get_or_insert(choices(&own));
        assert_eq!(choices(&own), n, "{name} case {case}");
        seen.insert(own);
        let target = robot.fk(&q);
        let all = robot.ik_all(&target);
        let labels: Vec<_> = all.iter().map(|s| robot.configuration(s)).collect();
        let distinct: HashSet<_> = labels.iter().collect();
        assert_eq!(distinct.len(), labels.len(), "{name} case {case}: two solutions on one branch: {labels:?}");
        let got = robot.ik_configured(&target, &own).unwrap_or_else(|| panic!("{name} case {case}: no solution {own} at {q:?}"));
        assert!(all.distance(&got, &q) < 1e-9, "{name} case {case}: {own} gives {got:?}, not {q:?}");
        if case % 10 == 0 {
            let twin = arm.ik_configured(&target, &own).unwrap().unwrap_or_else(|| panic!("{name} case {case}: none in the runtime"));
            assert!(all.distance(&twin, &q) < 1e-9, "{name} case {case}: the runtime's {twin:?}");
        }
    }
    let n = counted.unwrap_or(0);
    assert!(n > 0, "{name}: the family makes no choice");
    assert_eq!(seen.len(), 1 << n, "{name}: configurations seen {seen:?}");
}

#[test]
fn planar_arms_label_each_branch_once() {
    labels_of::<2, _>("planar2r", &Planar2r, &chain("planar2r"));
    labels_of::<3, _>("planar3r", &Planar3r, &chain("planar3r"));
    labels_of::<4, _>("scara", &Scara, &chain("scara"));
    labels_of::<5, _>("so100", &So100, &chain("so100"));
}

#[test]
fn spherical_wrists_label_each_branch_once() {
    labels_of::<6, _>("puma560", &Puma560, &chain("puma560"));
    labels_of::<6, _>("stanford", &Stanford, &chain("stanford"));
    labels_of::<6, _>("urdf/kinova", &KinovaUrdf, &chain("urdf/kinova"));
}

#[test]
fn three_parallel_arms_label_each_branch_once() {
    labels_of::<6, _>("ur5", &Ur5, &chain("ur5"));
    labels_of::<6, _>("urdf/ur5", &Ur5Urdf, &chain("urdf/ur5"));
}

/// The point of axis i (from 0) at q nearest the tool point, from frame `i − 1` (the
/// standard convention's axis i is z of frame i − 1).
fn axis_point<const N: usize>(arm: &DhChain<f64, N>, q: &SVector<f64, N>, i: usize) -> Vector3<f64> {
    let frames = arm.frames(q);
    let (z, o) = arm.joint_axis(&frames, i).unwrap();
    let p: Vector3<f64> = arm.fk(q).fixed_view::<3, 1>(0, 3).into_owned();
    o + z * z.dot(&(p - o))
}

/// Whether `e` is above the line from `a` to `b` (world z, at e's horizontal position).
fn above(a: &Vector3<f64>, b: &Vector3<f64>, e: &Vector3<f64>) -> bool {
    let (ab, ae) = ((b - a).xy(), (e - a).xy());
    let t = ab.dot(&ae) / ab.norm_squared();
    e.z > a.z + t * (b.z - a.z)
}

/// The names on two arms with axis 1 vertical: elbow up above the line from the
/// shoulder to the point the elbow places, when that point is out from the shoulder on
/// the side of the shoulder's configuration (always on the PUMA, whose shoulder is on
/// axis 1); the PUMA's wrist not flipped at q5 > 0.
#[test]
fn names_mean_what_they_say_on_the_puma_and_the_ur5() {
    let (puma, ur5) = (chain::<6>("puma560"), chain::<6>("ur5"));
    let mut rng = SplitMix64::new(43);
    let mut shoulders = HashSet::new();
    for case in 0..1000 {
        let q = config(&mut rng, &puma);
        let c = puma.configuration(&q).unwrap();
        // Axes 1 and 2 meet at the shoulder (the base origin's height d1 = 0 here:
        // axis 2's point nearest the tool point is off it only along axis 2).
        let shoulder = axis_point(&puma, &q, 1);
        let wrist: Vector3<f64> = puma.frames(&q)[3].fixed_view::<3, 1>(0, 3).into_owned();
        let up = above(&shoulder, &wrist, &axis_point(&puma, &q, 2));
        assert_eq!(c.elbow == Some(Elbow::Up), up, "puma560 case {case}: {c} at {q:?}");
        assert_eq!(c.wrist == Some(Wrist::NoFlip), q[4].sin() > 0.0, "puma560 case {case}: {c} at {q:?}");
        shoulders.insert(c.shoulder);
        let q = config(&mut rng, &ur5);
        let c = ur5.configuration(&q).unwrap();
        let [s, e, w] = [1, 2, 3].map(|i| axis_point(&ur5, &q, i));
        // Reaching out: the point the elbow places (on axis 4) farther to the front
        // (or back) than the shoulder, as the wrist is.
        let frames = ur5.frames(&q);
        let (z1, z2) = (ur5.joint_axis(&frames, 0).unwrap().0, ur5.joint_axis(&frames, 1).unwrap().0);
        let out = (w - s).dot(&z1.cross(&z2)) > 0.0;
        if out == (c.shoulder == Some(ShoulderSide::Front)) {
            assert_eq!(c.elbow == Some(Elbow::Up), above(&s, &w, &e), "ur5 case {case}: {c} at {q:?}");
        }
        shoulders.insert(c.shoulder);
    }
    assert_eq!(shoulders, HashSet::from([Some(ShoulderSide::Front), Some(ShoulderSide::Back)]));
}
