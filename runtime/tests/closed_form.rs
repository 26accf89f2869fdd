//! Closed-form IK of the runtime (`DhChain::ik_all`): completeness and exactness on the
//! zoo, degenerate poses, random spherical-wrist tables, unsupported tables, f32.

use denavit_runtime::closed_form::{wrap_angle, IkSolutions};
use denavit_runtime::nalgebra::{DMatrix, Matrix4, RealField, SVector, Vector3};
use denavit_runtime::sample::{configuration, Ranges, SplitMix64};
use denavit_runtime::task::pose_error;
use denavit_runtime::{
    ClosedFormIkError, Convention, DhChain, DhTable, IkFamily, Joint, JointKind, Kinematics, Task, Transform,
};
use proptest::prelude::*;

#[path = "support/closed_form_common.rs"]
mod closed_form_common;
#[path = "support/family_tables.rs"]
mod family_tables;

use closed_form_common::{fixed, samples};
use family_tables::{planar_table, three_parallel_table, wrist_table};

fn zoo(name: &str) -> DhTable {
    let path = format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    DhTable::from_path(&path).unwrap()
}

fn chain<const N: usize>(table: &DhTable) -> DhChain<f64, N> {
    DhChain::from_table(table).unwrap()
}

/// The joint distance of `a` and `b`, revolute differences wrapped into (−π, π].
fn distance<T: RealField + Copy, const N: usize>(kinds: &[JointKind], a: &SVector<T, N>, b: &SVector<T, N>) -> T {
    let mut d = T::zero();
    for i in 0..N {
        let x = a[i] - b[i];
        let x = if kinds[i] == JointKind::Revolute { wrap_angle(x) } else { x };
        d = d.max(x.abs());
    }
    d
}

/// The largest position and rotation error of `q` on `task`.
fn residual<T: RealField + Copy, const N: usize>(
    arm: &DhChain<T, N>,
    target: &Matrix4<T>,
    q: &SVector<T, N>,
    task: Task,
) -> (T, T) {
    let e = task.select(&pose_error(target, &arm.fk(q)));
    (e.fixed_rows::<3>(0).norm(), e.fixed_rows::<3>(3).norm())
}

#[derive(Debug, Default)]
struct Stats {
    poses: usize,
    solutions: usize,
    worst_found: f64,
    worst_residual: f64,
}

/// For `samples` random q within the limits: q (mod 2π) is in ik_all(K(q)) to `found`,
/// every solution reproduces K(q) on `task` to `exact` and lies within the limits.
fn completeness<const N: usize>(
    table: &DhTable,
    task: Task,
    samples: usize,
    seed: u64,
    found: f64,
    exact: f64,
) -> Stats {
    let arm = chain::<N>(table);
    let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
    let mut rng = SplitMix64::new(seed);
    let mut stats = Stats::default();
    for _ in 0..samples {
        let q = SVector::<f64, N>::from_iterator(configuration(table, &mut rng, Ranges::Limits));
        let target = arm.fk(&q);
        let all = arm.ik_all(&target).unwrap();
        let nearest = all.iter().map(|s| distance(&kinds, s, &q)).fold(f64::INFINITY, f64::min);
        assert!(nearest <= found, "{}: q = {q:?} not found (nearest {nearest:e}) in {:?}", table.name, &all[..]);
        for s in &all {
            let (v, w) = residual(&arm, &target, s, task);
            assert!(v <= exact && w <= exact, "{}: {s:?} misses K(q) by {v:e} m, {w:e} rad", table.name);
            for (i, j) in table.joints.iter().enumerate() {
                if j.limits.is_none() && j.kind == JointKind::Revolute {
                    let pi = std::f64::consts::PI;
                    assert!(s[i] > -pi && s[i] <= pi, "{}: q{} = {} outside (−π, π]", table.name, i + 1, s[i]);
                }
                if let Some([lo, hi]) = j.limits {
                    assert!(
                        s[i] >= lo - 1e-12 && s[i] <= hi + 1e-12,
                        "{}: q{} = {} outside limits",
                        table.name,
                        i + 1,
                        s[i]
                    );
                }
            }
            stats.worst_residual = stats.worst_residual.max(v).max(w);
        }
        stats.poses += 1;
        stats.solutions += all.len();
        stats.worst_found = stats.worst_found.max(nearest);
    }
    eprintln!("{}: {stats:?}", table.name);
    stats
}

#[test]
fn planar2r_every_solution() {
    let table = zoo("planar2r");
    assert_eq!(chain::<2>(&table).ik_family(), Ok(IkFamily::Planar2R));
    let s = completeness::<2>(&table, Task::X | Task::Y, samples(), 1, 1e-9, 1e-10);
    // Two elbows for every pose (a stretched elbow is measure zero).
    assert_eq!(s.solutions, 2 * s.poses);
}

#[test]
fn planar3r_every_solution() {
    let table = zoo("planar3r");
    assert_eq!(chain::<3>(&table).ik_family(), Ok(IkFamily::Planar3R));
    let s = completeness::<3>(&table, Task::X | Task::Y | Task::RZ, samples(), 2, 1e-9, 1e-10);
    assert_eq!(s.solutions, 2 * s.poses);
}

#[test]
fn scara_every_solution() {
    let table = zoo("scara");
    assert_eq!(chain::<4>(&table).ik_family(), Ok(IkFamily::Scara));
    let s = completeness::<4>(&table, Task::X | Task::Y | Task::Z | Task::RZ, samples(), 3, 1e-9, 1e-10);
    // Elbow left/right, the second one sometimes outside q2's ±145°.
    assert!(s.solutions >= s.poses && s.solutions <= 2 * s.poses);
}

/// Completeness of a 6-DoF zoo robot of `family`: at most 8 solutions per pose.
fn six_dof_every_solution(name: &str, family: IkFamily, seed: u64) {
    let table = zoo(name);
    assert_eq!(chain::<6>(&table).ik_family(), Ok(family));
    let s = completeness::<6>(&table, Task::full(), samples(), seed, 1e-9, 1e-10);
    assert!(s.solutions <= 8 * s.poses);
}

#[test]
fn puma560_every_solution() {
    six_dof_every_solution("puma560", IkFamily::SphericalWrist, 4);
}

#[test]
fn stanford_every_solution() {
    six_dof_every_solution("stanford", IkFamily::SphericalWrist, 5);
}

#[test]
fn ur5_every_solution() {
    six_dof_every_solution("ur5", IkFamily::ThreeParallel, 6);
}

#[test]
fn ur5_wrist_singularity_and_reach() {
    let arm = chain::<6>(&zoo("ur5"));
    // q5 = 0: axis 6 parallel to axes 2, 3, 4; only θ = q2 + q3 + q4 + q6 counts.
    for q5 in [0.0, 1e-9] {
        let q = SVector::<f64, 6>::from([0.3, -1.0, 1.2, -0.5, q5, 0.4]);
        let target = arm.fk(&q);
        let all = arm.ik_all(&target).unwrap();
        assert!(!all.is_empty() && all.len() <= 8, "{:?}", &all[..]);
        assert_all_reproduce(&arm, &target, &all);
        let found = all.iter().any(|s| {
            (s[0] - q[0]).abs() < 1e-9
                && wrap_angle(s[1] + s[2] + s[3] + s[5] - (q[1] + q[2] + q[3] + q[5])).abs() < 1e-6
        });
        assert!(found, "{:?}", &all[..]);
    }
    assert!(arm.ik_all(&Matrix4::new_translation(&Vector3::new(1.2, 0.0, 0.0))).unwrap().is_empty());
}

fn puma() -> DhChain<f64, 6> {
    chain::<6>(&zoo("puma560"))
}

fn assert_all_reproduce<const N: usize>(arm: &DhChain<f64, N>, target: &Matrix4<f64>, all: &IkSolutions<f64, N>) {
    for s in all {
        assert!(s.iter().all(|x| x.is_finite()));
        let (v, w) = residual(arm, target, s, Task::full());
        assert!(v <= 1e-10 && w <= 1e-10, "{s:?}: {v:e} {w:e}");
    }
}

#[test]
fn wrist_singularity_takes_q4_zero() {
    let arm = puma();
    let q = SVector::<f64, 6>::from([0.3, 0.5, -0.8, 0.7, 0.0, 0.4]);
    let target = arm.fk(&q);
    let all = arm.ik_all(&target).unwrap();
    assert!(!all.is_empty() && all.len() <= 8, "{:?}", &all[..]);
    assert_all_reproduce(&arm, &target, &all);
    // On the branch of q only q4 + q6 is determined: one solution, q4 = 0, q6 = 1.1
    // (the other arm branches are not singular there).
    let mut branch = all.iter().filter(|s| (s.fixed_rows::<3>(0) - q.fixed_rows::<3>(0)).amax() < 1e-9);
    let s = branch.next().unwrap();
    assert!(branch.next().is_none());
    assert!(s[3] == 0.0 && s[4].abs() < 1e-9 && (wrap_angle(s[5] - 1.1)).abs() < 1e-9, "{s:?}");
}

#[test]
fn near_wrist_singularity_stays_exact() {
    let arm = puma();
    let q = SVector::<f64, 6>::from([0.3, 0.5, -0.8, 0.7, 1e-9, 0.4]);
    let target = arm.fk(&q);
    let all = arm.ik_all(&target).unwrap();
    assert!(!all.is_empty() && all.len() <= 8);
    assert_all_reproduce(&arm, &target, &all);
    let branch = all.iter().find(|s| (s.fixed_rows::<3>(0) - q.fixed_rows::<3>(0)).amax() < 1e-9).unwrap();
    assert!(wrap_angle(branch[3] + branch[5] - 1.1).abs() < 1e-6, "{branch:?}");
}

/// The wrist centre o_4 of the PUMA at (q2, q3), relative to the shoulder (frame 1).
fn puma_wrist(arm: &DhChain<f64, 6>, q3: f64) -> Vector3<f64> {
    let f = arm.frames(&SVector::from([0.0, 0.4, q3, 0.0, 0.0, 0.0]));
    f[3].fixed_view::<3, 1>(0, 3) - f[0].fixed_view::<3, 1>(0, 3)
}

/// The stretched elbow: q3 maximising |o_4 − o_1| (golden-section search).
fn stretched_q3(arm: &DhChain<f64, 6>) -> f64 {
    let (mut best, mut at) = (0.0, 0.0);
    for k in 0..=3600 {
        let q3 = -std::f64::consts::PI + k as f64 * std::f64::consts::TAU / 3600.0;
        let r = puma_wrist(arm, q3).norm();
        if r > best {
            (best, at) = (r, q3);
        }
    }
    let (mut lo, mut hi) = (at - 0.01, at + 0.01);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..200 {
        let (m1, m2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if puma_wrist(arm, m1).norm() < puma_wrist(arm, m2).norm() {
            lo = m1;
        } else {
            hi = m2;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn stretched_elbow_is_one_merged_root() {
    let arm = puma();
    let q3 = stretched_q3(&arm);
    let q = SVector::<f64, 6>::from([0.2, 0.4, q3, 0.5, 0.6, 0.7]);
    let target = arm.fk(&q);
    let all = arm.ik_all(&target).unwrap();
    assert_all_reproduce(&arm, &target, &all);
    // One elbow per shoulder: at most 2 × 2 (shoulder, wrist flip), q among them.
    assert!(!all.is_empty() && all.len() <= 4, "{:?}", &all[..]);
    assert!(all.iter().any(|s| (s - q).amax() < 1e-6), "{:?}", &all[..]);
    // Just out of reach: the same orientation, the wrist 1 µm farther from the shoulder.
    let shoulder = arm.frames(&q)[0].fixed_view::<3, 1>(0, 3).into_owned();
    let p: Vector3<f64> = target.fixed_view::<3, 1>(0, 3).into_owned();
    let wrist = arm.frames(&q)[3].fixed_view::<3, 1>(0, 3).into_owned();
    let out = (wrist - shoulder).normalize() * 1e-6;
    let mut far = target;
    far.fixed_view_mut::<3, 1>(0, 3).copy_from(&(p + out));
    assert!(arm.ik_all(&far).unwrap().is_empty());
}

#[test]
fn planar_stretched_and_out_of_reach() {
    let arm = chain::<2>(&zoo("planar2r"));
    let target = arm.fk(&SVector::from([0.4, 0.0]));
    let all = arm.ik_all(&target).unwrap();
    assert_eq!(all.len(), 1);
    assert!((all[0] - SVector::from([0.4, 0.0])).amax() < 1e-7);
    let far = Matrix4::new_translation(&Vector3::new(1.8 + 1e-6, 0.0, 0.0));
    assert!(arm.ik_all(&far).unwrap().is_empty());
    let near = Matrix4::new_translation(&Vector3::new(0.2 - 1e-6, 0.0, 0.0));
    assert!(arm.ik_all(&near).unwrap().is_empty());
}

/// An elbow arm without shoulder offset, so the wrist centre can be on axis 1.
fn elbow_arm() -> DhChain<f64, 6> {
    let r = |d: f64, a: f64, alpha: f64| Joint::revolute(0.0, d, a, alpha.to_radians());
    let table = DhTable::new("elbow", Convention::Standard)
        .with_joints([
            r(0.5, 0.0, 90.0),
            r(0.0, 0.4, 0.0),
            r(0.0, 0.0, 90.0),
            r(0.4, 0.0, -90.0),
            r(0.0, 0.0, 90.0),
            r(0.1, 0.0, 0.0),
        ])
        .unwrap();
    chain::<6>(&table)
}

#[test]
fn wrist_centre_on_axis_1_takes_q1_zero() {
    let arm = elbow_arm();
    assert_eq!(arm.ik_family(), Ok(IkFamily::SphericalWrist));
    // At q1 = 0 the arm moves in the x–z plane: bisect q3 for x(o_4) = 0.
    let x = |q3: f64| arm.frames(&SVector::from([0.0, 0.3, q3, 0.0, 0.0, 0.0]))[3][(0, 3)];
    let (mut lo, mut hi) = (-2.5, -2.0);
    assert!(x(lo).signum() != x(hi).signum());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if x(mid).signum() == x(lo).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let q = SVector::<f64, 6>::from([0.7, 0.3, lo, 0.5, 0.6, 0.7]);
    let target = arm.fk(&q);
    let all = arm.ik_all(&target).unwrap();
    assert!(!all.is_empty());
    assert_all_reproduce(&arm, &target, &all);
    // q1 is free: 0 is taken (moved by at most ~1e-9 by the final Newton polish).
    assert!(all.iter().all(|s| s[0].abs() < 1e-12), "{:?}", &all[..]);
}

#[test]
fn unsupported_tables_say_why() {
    let panda = DhChain::<f64, 7>::from_table(&zoo("panda")).unwrap();
    let e = panda.ik_all(&Matrix4::identity()).unwrap_err();
    assert_eq!(e, ClosedFormIkError::JointCount { dof: 7 });
    assert!(e.to_string().contains("7 joints"));
    // A UR5 whose axes 5 and 6 miss each other.
    let mut ur5 = zoo("ur5");
    ur5.joints[4].a = 0.01;
    let e = chain::<6>(&ur5).ik_family().unwrap_err();
    assert_eq!(e.to_string(), "axes 2, 3, 4 are parallel, but axes 5 and 6 do not meet: 0.01 m apart");
    // Neither family: a PUMA wrist with d5 = 0.09 (4 ∩ 5 and 5 ∩ 6 two points).
    let mut table = zoo("puma560");
    table.joints[4].d = 0.09;
    let e = chain::<6>(&table).ik_family().unwrap_err();
    let ClosedFormIkError::WristPoints { distance } = e else { panic!("{e}") };
    assert!((distance - 0.09).abs() < 1e-12);
    let mut table = zoo("puma560");
    table.joints[4].a = 0.1;
    let e = chain::<6>(&table).ik_family().unwrap_err();
    assert_eq!(e.to_string(), "axes 4, 5, 6 do not meet: axes 5 and 6 are 0.1 m apart");
    // A calibrated wrist that misses by 1e-7 m is near-spherical: solved through its
    // nominal table (closed_form_calibrated.rs).
    table.joints[4].a = 1e-7;
    assert_eq!(chain::<6>(&table).ik_family(), Ok(IkFamily::SphericalWrist));
    assert!(chain::<6>(&table).ik_deviation().unwrap().is_some());
    // A planar arm with a tilted axis.
    let mut table = zoo("planar2r");
    table.joints[0].alpha = 0.01;
    assert!(matches!(chain::<2>(&table).ik_family(), Err(ClosedFormIkError::NotParallel { axes: [1, 2], .. })));
}

#[test]
fn invalid_targets_are_errors_not_panics() {
    let arm = puma();
    let mut nan = Matrix4::identity();
    nan[(0, 3)] = f64::NAN;
    assert_eq!(arm.ik_all(&nan), Err(ClosedFormIkError::InvalidTarget));
    assert_eq!(arm.ik_all(&(Matrix4::identity() * 2.0)), Err(ClosedFormIkError::InvalidTarget));
    assert_eq!(arm.ik_all(&Matrix4::from_element(f64::INFINITY)), Err(ClosedFormIkError::InvalidTarget));
    // Far away: empty, not an error.
    assert!(arm.ik_all(&Matrix4::new_translation(&Vector3::new(10.0, 0.0, 0.0))).unwrap().is_empty());
}

#[test]
fn ik_nearest_picks_the_branch_of_q_ref() {
    let arm = puma();
    let q = SVector::<f64, 6>::from([0.3, 0.5, -0.8, 0.7, 0.6, 0.4]);
    let near = arm.ik_nearest(&arm.fk(&q), &(q + SVector::repeat(0.01))).unwrap().unwrap();
    assert!((near - q).amax() < 1e-9);
}

/// In f32, at 500 random q within the limits: q is among ik_all(K(q)) to
/// 100 ε_f32 (1 + 1/σ_min(S J(q))) (S: the task's rows; an f32 rounding of the target
/// moves q by that much, more near a singularity) and every solution reproduces K(q) to
/// 1e-5, the acceptance's min(1e4 ε, 1e-5). No pose may come back empty.
fn f32_finds_q<const N: usize>(name: &str, task: Task, seed: u64) {
    let table = zoo(name);
    let (arm, arm64) = (DhChain::<f32, N>::from_table(&table).unwrap(), chain::<N>(&table));
    let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
    let mut rng = SplitMix64::new(seed);
    let (mut worst_found, mut worst_residual) = (0f64, 0f32);
    for _ in 0..500 {
        let q64 = SVector::<f64, N>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
        let q = q64.cast::<f32>();
        let target = arm.fk(&q);
        let all = arm.ik_all(&target).unwrap();
        let j = task.select_rows(&arm64.jacobian(&q64));
        let sigma = DMatrix::from_column_slice(6, N, j.as_slice()).singular_values().min();
        let allowed = 100.0 * f64::from(f32::EPSILON) * (1.0 + 1.0 / sigma);
        let nearest = all.iter().map(|s| f64::from(distance(&kinds, s, &q))).fold(f64::INFINITY, f64::min);
        assert!(nearest <= allowed, "{name} f32: q = {q:?} not within {allowed:e} of any of {:?}", &all[..]);
        worst_found = worst_found.max(nearest / allowed);
        for s in &all {
            let (v, w) = residual(&arm, &target, s, task);
            worst_residual = worst_residual.max(v).max(w);
        }
    }
    eprintln!("{name} f32: q within {worst_found:.2} of the tolerance, worst residual {worst_residual:e}");
    assert!(worst_residual <= 1e-5, "{name}: {worst_residual:e}");
}

#[test]
fn f32_finds_q_and_reproduces_targets() {
    f32_finds_q::<6>("puma560", Task::full(), 9);
    f32_finds_q::<6>("stanford", Task::full(), 9);
    f32_finds_q::<6>("ur5", Task::full(), 9);
    f32_finds_q::<4>("scara", Task::position() | Task::RZ, 10);
}

/// In f32 the PUMA's wrist within 1e-4 rad of singular (q5 = 4.2e-5, found by the test
/// above) keeps q's branch: the free angle q4 is taken as 0 only within 1e-6
/// (`subproblems::on_axis`), not within the solver's 1000 ε = 1.2e-4, where the damped
/// polish cannot recover the 2e-5 that q4 = 0 leaves.
#[test]
fn f32_near_wrist_singularity_keeps_every_branch() {
    let table = zoo("puma560");
    let arm = DhChain::<f32, 6>::from_table(&table).unwrap();
    let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
    for q5 in [1e-3, 1e-4, 4.2e-5, 1e-5] {
        let q = SVector::<f32, 6>::from([0.5086, 3.0296, -0.2874, -0.6852, q5, 3.872]);
        let all = arm.ik_all(&arm.fk(&q)).unwrap();
        assert_eq!(all.len(), 4, "q5 = {q5}: {:?}", &all[..]);
        // σ_min(J) ≈ q5 here: q4 and q6 each move by up to 100 ε / q5 (their sum stays).
        let allowed = 100.0 * f32::EPSILON / q5;
        assert!(all.iter().any(|s| distance(&kinds, s, &q) <= allowed), "q5 = {q5}: {q:?} not in {:?}", &all[..]);
    }
}

/// The seed of the random tables. Known limit (not fixed): near a double root (an elbow
/// within ~1e-4 rad of stretched) the closed form recovers q only to ~2e-8 although K(q)
/// matches to 1e-16; 1 table in ~1500 random ones hits that against the 1e-8 of
/// `random_spherical_wrist_tables`.
const SEED: u64 = 0x5eed_1c_f0;

proptest! {
    #![proptest_config(fixed(64, SEED))]
    #[test]
    fn random_spherical_wrist_tables(
        v in proptest::collection::vec(-1.0f64..1.0, 32),
        modified: bool,
        prismatic: bool,
        parallel: bool,
        seed: u64,
    ) {
        let prismatic = prismatic && !parallel;
        let c = if modified { Convention::Modified } else { Convention::Standard };
        let table = wrist_table(c, &v, prismatic, parallel);
        let arm = chain::<6>(&table);
        prop_assert_eq!(arm.ik_family(), Ok(IkFamily::SphericalWrist), "{:?}", table);
        let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
        let mut rng = SplitMix64::new(seed);
        for _ in 0..20 {
            let q = SVector::<f64, 6>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
            let target = arm.fk(&q);
            let all = arm.ik_all(&target).unwrap();
            let nearest = all.iter().map(|s| distance(&kinds, s, &q)).fold(f64::INFINITY, f64::min);
            prop_assert!(nearest <= 1e-8, "q = {:?} not found ({:e}) in {:?}", q, nearest, &all[..]);
            for s in &all {
                let (p, w) = residual(&arm, &target, s, Task::full());
                prop_assert!(p <= 1e-10 && w <= 1e-10);
            }
        }
    }
}

/// Numeric IK (damped least squares) from 64 random starts per pose converges only to
/// members of the closed-form set: the set is complete.
#[test]
fn numeric_ik_finds_nothing_outside_the_closed_form_set() {
    use denavit_runtime::{IkMethod, IkOptions};
    for name in ["puma560", "stanford", "ur5"] {
        let table = zoo(name);
        let arm = chain::<6>(&table);
        let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
        let mut rng = SplitMix64::new(11);
        let options =
            IkOptions { method: IkMethod::DampedLeastSquares, restarts: 0, tolerance: 1e-12, ..IkOptions::default() };
        let (mut converged, mut distinct) = (0, std::collections::BTreeSet::new());
        for pose in 0..8 {
            let q = SVector::<f64, 6>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
            let target = arm.fk(&q);
            let all = arm.ik_all(&target).unwrap();
            for _ in 0..64 {
                let q0 = SVector::<f64, 6>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
                let Ok(found) = arm.ik(&target, &q0, &options) else { continue };
                converged += 1;
                let (k, d) = all
                    .iter()
                    .enumerate()
                    .map(|(k, s)| (k, distance(&kinds, s, &found.q)))
                    .fold((usize::MAX, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
                assert!(d < 1e-6, "{name}: numeric {:?} is not in {:?} ({d:e})", found.q, &all[..]);
                distinct.insert((pose, k));
            }
        }
        eprintln!(
            "{name}: {converged} of 512 numeric runs converged, to {} distinct closed-form solutions",
            distinct.len()
        );
        assert!(converged > 0);
    }
}

proptest! {
    #![proptest_config(fixed(256, SEED))]
    /// Arbitrary rigid targets, reachable or not: never a panic, never a wrong solution.
    #[test]
    fn arbitrary_targets_give_exact_solutions_or_none(
        xyz in proptest::array::uniform3(-1.5f64..1.5),
        rpy in proptest::array::uniform3(-3.2f64..3.2),
    ) {
        let target: Matrix4<f64> = denavit_runtime::transform::transform_matrix(&Transform { xyz, rpy });
        for name in ["puma560", "stanford", "ur5"] {
            let arm = chain::<6>(&zoo(name));
            let all = arm.ik_all(&target).unwrap();
            for s in &all {
                let (v, w) = residual(&arm, &target, s, Task::full());
                prop_assert!(v <= 1e-10 && w <= 1e-10, "{}: {:?} misses by {:e} {:e}", name, s, v, w);
            }
        }
    }
}

proptest! {
    #![proptest_config(fixed(64, SEED))]
    #[test]
    fn random_three_parallel_tables(v in proptest::collection::vec(-1.0f64..1.0, 32), modified: bool, seed: u64) {
        let c = if modified { Convention::Modified } else { Convention::Standard };
        let table = three_parallel_table(c, &v);
        let arm = chain::<6>(&table);
        prop_assert_eq!(arm.ik_family(), Ok(IkFamily::ThreeParallel), "{:?}", table);
        let kinds = [JointKind::Revolute; 6];
        let mut rng = SplitMix64::new(seed);
        for _ in 0..20 {
            let q = SVector::<f64, 6>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
            let target = arm.fk(&q);
            let all = arm.ik_all(&target).unwrap();
            let nearest = all.iter().map(|s| distance(&kinds, s, &q)).fold(f64::INFINITY, f64::min);
            prop_assert!(nearest <= 1e-8, "q = {:?} not found ({:e}) in {:?}", q, nearest, &all[..]);
            for s in &all {
                let (p, w) = residual(&arm, &target, s, Task::full());
                prop_assert!(p <= 1e-10 && w <= 1e-10);
            }
        }
    }
}

fn planar_case<const N: usize>(table: &DhTable, task: Task, seed: u64) -> Result<(), TestCaseError> {
    let arm = chain::<N>(table);
    prop_assert!(arm.ik_family().is_ok(), "{:?}: {:?}", arm.ik_family(), table);
    let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
    let mut rng = SplitMix64::new(seed);
    for _ in 0..20 {
        let q = SVector::<f64, N>::from_iterator(configuration(table, &mut rng, Ranges::Limits));
        let target = arm.fk(&q);
        let all = arm.ik_all(&target).unwrap();
        let nearest = all.iter().map(|s| distance(&kinds, s, &q)).fold(f64::INFINITY, f64::min);
        prop_assert!(nearest <= 1e-8, "q = {:?} not found ({:e}) in {:?}", q, nearest, &all[..]);
        for s in &all {
            let (p, w) = residual(&arm, &target, s, task);
            prop_assert!(p <= 1e-10 && w <= 1e-10);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(fixed(64, SEED))]
    #[test]
    fn random_planar_and_scara_tables(
        v in proptest::collection::vec(-1.0f64..1.0, 26),
        modified: bool,
        prismatic_at in 0usize..4,
        seed: u64,
    ) {
        let c = if modified { Convention::Modified } else { Convention::Standard };
        planar_case::<2>(&planar_table(c, &v, 2, 0), Task::X | Task::Y, seed)?;
        planar_case::<3>(&planar_table(c, &v, 3, 0), Task::X | Task::Y | Task::RZ, seed)?;
        planar_case::<4>(&planar_table(c, &v, 4, prismatic_at), Task::X | Task::Y | Task::Z | Task::RZ, seed)?;
    }
}

/// The wrist centre on axis 3 (d4 = 0, a3 = 0): axes 3–6 meet in one point, no 6-DoF
/// arm; the table is refused with the reason (proptest found that the solver returned
/// nothing for it).
#[test]
fn a_wrist_centre_on_axis_3_is_refused() {
    let mut v = vec![0.0; 32];
    (v[0], v[2], v[8]) = (-0.5057857801992006, -0.6998934122338065, 0.11652059749071572);
    let mut table = wrist_table(Convention::Standard, &v, false, false);
    table.joints[3].d = 0.0;
    let e = chain::<6>(&table).ik_family().unwrap_err();
    assert!(matches!(e, ClosedFormIkError::WristOnAxis3 { .. }), "{e}");
    assert!(e.to_string().starts_with("the wrist centre lies on axis 3"), "{e}");
}
