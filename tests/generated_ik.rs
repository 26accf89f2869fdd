//! The `#[robot]`-generated closed-form IK (`ClosedFormIk::ik_all`) of every robot in
//! `robots/` that is in a family, against its runtime twin `DhChain::ik_all`: at
//! `DENAVIT_IK_SAMPLES` (default 10 000) random q within the limits per robot, q (mod 2π)
//! is among the generated solutions to 1e-9, the generated set is the runtime's one for
//! one (1e-9), and every solution reproduces K(q) on the robot's task to 1e-10; in f32
//! q is among the solutions to 100 ε_f32 (1 + 1/σ_min(S J(q))) (S: the task's rows) and every solution
//! reproduces K(q) to 1e-5 (2.5e-5 for one pan–pitch–roll arm, see [`F32_ENTRY_TOL`]).
//! Degenerate poses: the wrist singularity (q5 = 0 and 1e-9), the stretched elbow, the
//! wrist centre on axis 1, the SO-100's tool point on axis 1, just out of reach. Targets out
//! of a 5-DoF arm's reach: generated equal to runtime.

mod common;

use common::{chain, config, residual, task};
use denavit::closed_form::{wrap_angle, ClosedFormIk, IkSolutions};
use denavit::nalgebra::{DMatrix, Matrix4, SVector, Vector3};
use denavit::{DhChain, JointKind, Kinematics, SplitMix64, Task};

generated_robots!();

/// In f32 every solution reproduces K(q) on the robot's task to this (the acceptance's
/// min(1e4 ε, 1e-5)), …
const F32_RESIDUAL_TOL: f64 = 1e-5;

/// … or, where the closed form's candidates are only good to ~1e-5 in f32, to what the
/// acceptance's first test lets through: K(q) equal to the target entry by entry within
/// 100 ε (1.2e-5), a rotation error of up to 3 · 1.2e-5 / √2 = 2.5e-5. The pan–pitch–roll
/// arm with its plane 40 mm beside axis 1 has such candidates: near the cylinder of
/// radius 40 mm about axis 1, where the pan's two roots meet, the pan from the position
/// is good to ~2e-5 rad in f32 (the worst rotation error seen is 1.5e-5).
const F32_ENTRY_TOL: f64 = 2.5e-5;

/// … and the solution nearest q is within 100 ε_f32 (1 + 1/σ_min(S J(q))) of q, S the task's rows (max over
/// joints, rad or m): an f32 rounding of the target moves q by up to that much, more
/// where J is near singular.
fn f32_joint_tolerance<const N: usize>(arm: &DhChain<f64, N>, q: &SVector<f64, N>, task: Task) -> f64 {
    let j = task.select_rows(&arm.jacobian(q));
    let sigma = DMatrix::from_column_slice(6, N, j.as_slice()).singular_values().min();
    100.0 * f64::from(f32::EPSILON) * (1.0 + 1.0 / sigma)
}

fn samples() -> usize {
    std::env::var("DENAVIT_IK_SAMPLES").ok().and_then(|s| s.parse().ok()).unwrap_or(10_000)
}

/// The generated and the runtime set are the same within `tol`, and finite.
fn assert_same<const N: usize>(what: &str, got: &IkSolutions<f64, N>, want: &IkSolutions<f64, N>, tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: generated {:?}, runtime {:?}", &got[..], &want[..]);
    for w in want {
        assert!(got.iter().any(|g| got.distance(g, w) <= tol), "{what}: runtime's {w:?} not in {:?}", &got[..]);
    }
    assert!(got.iter().flatten().all(|x| x.is_finite()));
}

fn completeness<const N: usize, R>(name: &str, robot: &R)
where
    R: ClosedFormIk<f64, N> + ClosedFormIk<f32, N>,
{
    completeness_of(name, robot, &chain::<N>(name), task(name), F32_RESIDUAL_TOL);
}

/// [`completeness`] of `robot` against its runtime twin `arm` on `task`, each f32
/// solution reproducing K(q) to `f32_residual`.
fn completeness_of<const N: usize, R>(name: &str, robot: &R, arm: &DhChain<f64, N>, task: Task, f32_residual: f64)
where
    R: ClosedFormIk<f64, N> + ClosedFormIk<f32, N>,
{
    let mut rng = SplitMix64::new(0x1c_2026);
    let (mut solutions, mut worst, mut worst32) = (0, 0.0_f64, (0.0_f64, 0.0_f64));
    for _ in 0..samples() {
        let q = config(&mut rng, arm);
        let target = arm.fk(&q);
        let got = ClosedFormIk::<f64, N>::ik_all(robot, &target);
        assert!(got.iter().any(|s| got.distance(s, &q) <= 1e-9), "{name}: q = {q:?} not in {:?}", &got[..]);
        assert_same(name, &got, &arm.ik_all(&target).unwrap(), 1e-9);
        for s in &got {
            let e = residual(arm, &target, s, task);
            worst = worst.max(e);
            assert!(e <= 1e-10, "{name}: {s:?} misses K(q) by {e:e}");
        }
        solutions += got.len();
        let target32: Matrix4<f32> = target.cast();
        let got32 = ClosedFormIk::<f32, N>::ik_all(robot, &target32);
        let q32 = q.cast::<f32>();
        let nearest = got32.iter().map(|s| got32.distance(s, &q32)).fold(f32::INFINITY, f32::min);
        let allowed = f32_joint_tolerance(arm, &q, task);
        worst32.0 = worst32.0.max(f64::from(nearest) / allowed);
        assert!(f64::from(nearest) <= allowed, "{name} f32: q = {q:?} not within {allowed:e} of any of {:?}", &got32[..]);
        for s in &got32 {
            let e = residual(arm, &target, &s.cast::<f64>(), task);
            worst32.1 = worst32.1.max(e);
            assert!(e <= f32_residual, "{name} f32: {s:?} misses K(q) by {e:e}");
        }
    }
    println!(
        "{name}: {:.2} solutions per pose, worst residual {worst:.1e}; f32: q within {:.2} of the tolerance, worst residual {:.1e}",
        solutions as f64 / samples() as f64,
        worst32.0,
        worst32.1
    );
}

#[test]
fn every_family_finds_q_and_equals_the_runtime() {
    completeness::<2, _>("planar2r", &Planar2r);
    completeness::<3, _>("planar3r", &Planar3r);
    completeness::<5, _>("so100", &So100);
    completeness_of::<5, _>("pan-pitch-roll beside axis 1", &Offset5, &Offset5::chain(), Task::full(), F32_ENTRY_TOL);
    completeness::<4, _>("scara", &Scara);
    completeness::<6, _>("puma560", &Puma560);
    completeness::<6, _>("stanford", &Stanford);
    completeness::<6, _>("ur5", &Ur5);
    completeness::<6, _>("urdf/ur5", &Ur5Urdf);
    completeness::<6, _>("urdf/kinova", &KinovaUrdf);
    completeness::<2, _>("urdf/twodofs", &TwodofsUrdf);
}

/// A pan–pitch–roll arm in Craig's convention: axis 1 at 80° to the pitch axes, the arm's
/// plane 40 mm beside axis 1, axis 4 flipped (α3 = π), the roll axis 20 mm off axis 4, the
/// tool point off the roll axis, a turned base.
#[denavit::robot(
    convention = modified,
    base = { xyz = [0.05, -0.02, 0.1], rpy = [0.1, -0.2, 0.3] },
    tool = { xyz = [10mm, 20mm, 60mm], rpy = [0.3, 0, -0.5] },
    //        θ   d      a      α
    revolute( q1, 120mm, 0,     0 ),
    revolute( q2, 40mm,  30mm,  80deg ),
    revolute( q3, 0,     200mm, 0 ),
    revolute( q4, 0,     180mm, pi ),
    revolute( q5, 50mm,  20mm,  -90deg ),
)]
struct Offset5;

/// The generated set at `q`, not empty (K(q) is reachable), equal to the runtime's
/// within `tol`, every solution reproducing K(q) to 1e-10.
fn both<const N: usize, R: ClosedFormIk<f64, N>>(robot: &R, arm: &DhChain<f64, N>, q: [f64; N], tol: f64) -> IkSolutions<f64, N> {
    let target = arm.fk(&SVector::from(q));
    let got = robot.ik_all(&target);
    assert!(!got.is_empty(), "no solution of the reachable K(q) at q = {q:?}");
    assert_same("degenerate pose", &got, &arm.ik_all(&target).unwrap(), tol);
    for s in &got {
        assert!(residual(arm, &target, s, Task::full()) <= 1e-10, "{s:?}");
    }
    got
}

#[test]
fn wrist_singularity_takes_q4_zero() {
    let arm = chain::<6>("puma560");
    let q = [0.3, 0.5, -0.8, 0.7, 0.0, 0.4];
    let got = both(&Puma560, &arm, q, 1e-9);
    let s = got.iter().find(|s| (s[0] - 0.3).abs() < 1e-9 && (s[2] + 0.8).abs() < 1e-9).unwrap();
    assert!(s[3] == 0.0 && s[4].abs() < 1e-9 && wrap_angle(s[5] - 1.1).abs() < 1e-9, "{s:?}");
    // ik_nearest takes the free angle from q_ref: q4 = 0.7, q6 = 0.4 again, generated and
    // runtime alike, the pose exact.
    let (q_ref, target) = (SVector::from(q), arm.fk(&SVector::from(q)));
    for near in [Puma560.ik_nearest(&target, &q_ref).unwrap(), arm.ik_nearest(&target, &q_ref).unwrap().unwrap()] {
        assert!((near - q_ref).amax() < 1e-9 && residual(&arm, &target, &near, Task::full()) <= 1e-10, "{near:?}");
    }
    // A q_ref off the solutions' line q4 + q6 = 1.1 (q4 = 2, q6 = −0.5): the point of the
    // line nearest to it, q4 = 1.8, q6 = −0.7.
    let mut far = q_ref;
    (far[3], far[5]) = (2.0, -0.5);
    let near = Puma560.ik_nearest(&target, &far).unwrap();
    assert!((near[3] - 1.8).abs() < 1e-9 && wrap_angle(near[3] + near[5] - 1.1).abs() < 1e-9, "{near:?}");
    // q4 and q6 alone are determined to ε / sin q5 ≈ 2e-7 there: compared to 1e-6.
    let near = both(&Puma560, &arm, [0.3, 0.5, -0.8, 0.7, 1e-9, 0.4], 1e-6);
    let s = near.iter().find(|s| (s[0] - 0.3).abs() < 1e-9 && (s[2] + 0.8).abs() < 1e-9).unwrap();
    assert!(wrap_angle(s[3] + s[5] - 1.1).abs() < 1e-6, "{s:?}");
    let ur5 = chain::<6>("ur5");
    both(&Ur5, &ur5, [0.3, -0.9, 1.2, 0.4, 0.0, 0.5], 1e-9);
    both(&Ur5, &ur5, [0.3, -0.9, 1.2, 0.4, 1e-9, 0.5], 1e-6);
}

#[test]
fn stretched_elbow_once_and_just_out_of_reach() {
    let arm = chain::<2>("planar2r");
    let got = both(&Planar2r, &arm, [0.4, 0.0], 1e-7);
    assert_eq!(got.len(), 1);
    let far = Matrix4::new_translation(&Vector3::new(1.8 + 1e-6, 0.0, 0.0));
    assert!(Planar2r.ik_all(&far).is_empty());
    // The PUMA with its elbow stretched: the shoulder–wrist distance is largest there.
    let puma = chain::<6>("puma560");
    let reach = |q3: f64| {
        let f = puma.frames(&SVector::from([0.0, 0.4, q3, 0.0, 0.0, 0.0]));
        (f[3].fixed_view::<3, 1>(0, 3) - f[0].fixed_view::<3, 1>(0, 3)).norm()
    };
    let q3 = (0..=36_000).map(|k| -3.0 + 6.0 * f64::from(k) / 36_000.0).fold(0.0, |b: f64, x| if reach(x) > reach(b) { x } else { b });
    // At the double root q3 is determined to √ε ≈ 1e-8.
    let got = both(&Puma560, &puma, [0.2, 0.4, q3, 0.5, 0.6, 0.7], 1e-7);
    assert!(!got.is_empty() && got.len() <= 8);
    let q = SVector::from([0.2, 0.4, q3, 0.5, 0.6, 0.7]);
    let target = puma.fk(&q);
    let frames = puma.frames(&q);
    let out = (frames[3].fixed_view::<3, 1>(0, 3) - frames[0].fixed_view::<3, 1>(0, 3)).normalize() * 1e-5;
    let mut far = target;
    far.fixed_view_mut::<3, 1>(0, 3).copy_from(&(target.fixed_view::<3, 1>(0, 3) + out));
    assert!(Puma560.ik_all(&far).is_empty() && puma.ik_all(&far).unwrap().is_empty());
}

/// A root of `f` in [lo, hi] (f(lo) and f(hi) of opposite signs), by 200 bisections: the
/// end on lo's side.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid).signum() == f(lo).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// An elbow arm without shoulder offset, so the wrist centre can be on axis 1.
#[denavit::robot(
    revolute(q1, 0.5m, 0, 90deg),
    revolute(q2, 0, 0.4m, 0),
    revolute(q3, 0, 0, 90deg),
    revolute(q4, 0.4m, 0, -90deg),
    revolute(q5, 0, 0, 90deg),
    revolute(q6, 0.1m, 0, 0),
)]
struct Elbow;

#[test]
fn wrist_centre_on_axis_1_takes_q1_zero() {
    let arm = Elbow::chain();
    // At q1 = 0 the arm moves in the x–z plane: bisect q3 for x(o_4) = 0.
    let lo = bisect(|q3| arm.frames(&SVector::from([0.0, 0.3, q3, 0.0, 0.0, 0.0]))[3][(0, 3)], -2.5, -2.0);
    let got = both(&Elbow, &arm, [0.7, 0.3, lo, 0.5, 0.6, 0.7], 1e-9);
    assert!(!got.is_empty());
    assert!(got.iter().all(|s| s[0].abs() < 1e-12), "{:?}", &got[..]);
    // ik_nearest takes q1 from q_ref: the configuration itself, generated and runtime.
    let q = SVector::from([0.7, 0.3, lo, 0.5, 0.6, 0.7]);
    let target = arm.fk(&q);
    for near in [Elbow.ik_nearest(&target, &q).unwrap(), arm.ik_nearest(&target, &q).unwrap().unwrap()] {
        assert!((near - q).amax() < 1e-9 && residual(&arm, &target, &near, Task::full()) <= 1e-10, "{near:?}");
    }
}

#[test]
fn invalid_targets_give_nothing_and_nearest_keeps_the_branch() {
    let mut bad = Matrix4::<f64>::identity();
    bad[(0, 0)] = 2.0;
    assert!(Puma560.ik_all(&bad).is_empty());
    assert!(Puma560.ik_all(&Matrix4::from_element(f64::NAN)).is_empty());
    let arm = chain::<6>("puma560");
    let q = SVector::from([0.3, 0.5, -0.8, 0.7, 0.6, 0.4]);
    let near = Puma560.ik_nearest(&arm.fk(&q), &(q + SVector::repeat(0.05))).unwrap();
    assert!((near - q).amax() < 1e-9);
    let kinds = Puma560.ik_all(&arm.fk(&q));
    assert!(kinds.iter().all(|s| s.iter().all(|x| x.abs() <= std::f64::consts::PI)));
    let _ = JointKind::Revolute;
}

/// Targets out of a 5-DoF arm's reach (any rotation at points around it): the generated
/// pan–pitch–roll solver turns them into the reach as the runtime twin does (the same
/// solutions, 1e-9; `ik_nearest` too), in f32 finite solutions.
#[test]
fn pan_pitch_roll_targets_out_of_reach_equal_the_runtime() {
    fn case<const N: usize, R: ClosedFormIk<f64, N> + ClosedFormIk<f32, N>>(name: &str, robot: &R, arm: &DhChain<f64, N>) {
        let mut rng = SplitMix64::new(0x5d0f);
        let mut found = 0;
        for _ in 0..2000 {
            let q = config(&mut rng, arm);
            let k = arm.fk(&q);
            let xyz = k.fixed_view::<3, 1>(0, 3) + Vector3::from_fn(|_, _| rng.uniform(-0.05, 0.05));
            let rpy = Vector3::from_fn(|_, _| rng.uniform(-3.1, 3.1));
            let target = Matrix4::new_translation(&xyz) * denavit::nalgebra::Rotation3::from_euler_angles(rpy.x, rpy.y, rpy.z).to_homogeneous();
            let got = ClosedFormIk::<f64, N>::ik_all(robot, &target);
            assert_same(name, &got, &arm.ik_all(&target).unwrap(), 1e-9);
            found += got.len();
            let q_ref = config(&mut rng, arm);
            let (near, twin) = (ClosedFormIk::<f64, N>::ik_nearest(robot, &target, &q_ref), arm.ik_nearest(&target, &q_ref).unwrap());
            assert_eq!(near.is_some(), twin.is_some(), "{name}");
            if let (Some(a), Some(b)) = (near, twin) {
                assert!(got.distance(&a, &b) <= 1e-9, "{name}: {a:?} {b:?}");
            }
            let got32 = ClosedFormIk::<f32, N>::ik_all(robot, &target.cast());
            assert!(got32.iter().flatten().all(|x| x.is_finite()));
        }
        println!("{name}: {:.2} solutions per target out of reach", found as f64 / 2000.0);
        assert!(found > 0);
    }
    case::<5, _>("so100", &So100, &So100::chain());
    case::<5, _>("pan-pitch-roll beside axis 1", &Offset5, &Offset5::chain());
}

/// The SO-100's tool point (on its roll axis) on axis 1: the pan comes from the roll
/// axis, generated and runtime alike, and reproduces the pose.
#[test]
fn so100_tool_point_on_axis_1() {
    let arm = So100::chain();
    // At q1 = 0 axis 1 is the line x = 0, y = −0.0452 and the arm's plane x = 0.
    let y = |q3: f64| arm.fk(&SVector::from([0.0, 0.4, q3, 0.5, 0.0]))[(1, 3)] + 0.0452;
    let grid: Vec<f64> = (0..=200).map(|k| -std::f64::consts::PI * (1.0 - f64::from(k) / 200.0)).collect();
    let pair = grid.windows(2).find(|w| y(w[0]).signum() != y(w[1]).signum()).unwrap();
    let lo = bisect(y, pair[0], pair[1]);
    let got = both(&So100, &arm, [0.7, 0.4, lo, 0.5, 0.3], 1e-9);
    assert!(got.iter().any(|s| got.distance(s, &SVector::from([0.7, 0.4, lo, 0.5, 0.3])) <= 1e-9), "{:?}", &got[..]);
}
