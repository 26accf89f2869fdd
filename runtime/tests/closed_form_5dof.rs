//! Closed-form IK of 5R pan–pitch–roll arms (the SO-100 class, `IkFamily::PanPitchRoll`)
//! in the runtime (`DhChain::ik_all`): completeness and exactness on `robots/so100.toml`
//! and on random tables of the family (either convention, base and tool, offsets
//! everywhere), the pitch–roll task of targets out of the arm's reach, degenerate poses,
//! f32, refused tables, and numeric IK finding nothing outside the closed-form set.

use std::f64::consts::PI;

use denavit_runtime::closed_form::{wrap_angle, Geometry, Plan};
use denavit_runtime::nalgebra::{DMatrix, Matrix3, Matrix4, Rotation3, SVector, Unit, Vector3};
use denavit_runtime::sample::{configuration, Ranges, SplitMix64};
use denavit_runtime::task::pose_error;
use denavit_runtime::{ClosedFormIkError, Convention, DhChain, DhTable, IkFamily, Kinematics, Transform};
use proptest::prelude::*;

#[path = "support/closed_form_common.rs"]
mod closed_form_common;
#[path = "support/family_tables.rs"]
mod family_tables;

use closed_form_common::{fixed, samples};
use family_tables::pan_pitch_roll_table;

fn so100() -> DhTable {
    DhTable::from_path(format!("{}/../robots/so100.toml", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn chain(table: &DhTable) -> DhChain<f64, 5> {
    DhChain::from_table(table).unwrap()
}

/// max_i |wrap(a_i − b_i)|.
fn distance(a: &SVector<f64, 5>, b: &SVector<f64, 5>) -> f64 {
    (0..5).map(|i| wrap_angle(a[i] - b[i]).abs()).fold(0.0, f64::max)
}

/// The largest position (relative to the arm's size `scale`) and rotation error of
/// K(`s`) against `target`: the full pose.
fn full_residual(arm: &DhChain<f64, 5>, target: &Matrix4<f64>, s: &SVector<f64, 5>, scale: f64) -> f64 {
    let e = pose_error(target, &arm.fk(s));
    (e.fixed_rows::<3>(0).norm() / scale).max(e.fixed_rows::<3>(3).norm())
}

/// The pitch–roll task's errors of solution `s` for any rigid `target`:
/// [|w_T − w| / scale, |ω · n|, |ω · a|, ||ω| − β|] with w the foot of the tool point on
/// the roll axis at s, w_T the same point of the target (T K(s)⁻¹ w), ω the rotation error
/// (`pose_error`), n the pitch axes' direction and a the roll axis' at s, β the least
/// angle that brings the target's roll axis into the arm's plane (asin |a_T · n|).
fn pitch_roll_errors(arm: &DhChain<f64, 5>, target: &Matrix4<f64>, s: &SVector<f64, 5>, scale: f64) -> [f64; 4] {
    let frames = arm.frames(s);
    let k = arm.fk(s);
    let (a, o5) = arm.joint_axis(&frames, 4).unwrap();
    let n = arm.joint_axis(&frames, 1).unwrap().0.normalize();
    let a = a.normalize();
    let p: Vector3<f64> = k.fixed_view::<3, 1>(0, 3).into_owned();
    let w = o5 + a * a.dot(&(p - o5));
    let w_t = (target * k.try_inverse().unwrap() * w.push(1.0)).xyz();
    let e = pose_error(target, &k);
    let omega: Vector3<f64> = e.fixed_rows::<3>(3).into_owned();
    let r_t: Matrix3<f64> = target.fixed_view::<3, 3>(0, 0).into_owned();
    let r_s: Matrix3<f64> = k.fixed_view::<3, 3>(0, 0).into_owned();
    let a_t = r_t * r_s.transpose() * a;
    let beta = a_t.dot(&n).abs().min(1.0).asin();
    [(w_t - w).norm() / scale, omega.dot(&n).abs(), omega.dot(&a).abs(), (omega.norm() - beta).abs()]
}

/// The arm's size, as the classifier takes it: Σ |a_i| + |d_i| + base and tool offsets.
fn scale(table: &DhTable) -> f64 {
    let t = |x: &Option<Transform>| x.map_or(0.0, |t| Vector3::from(t.xyz).norm());
    table.joints.iter().map(|j| j.a.abs() + j.d.abs()).sum::<f64>() + t(&table.base) + t(&table.tool)
}

#[derive(Debug, Default)]
struct Stats {
    poses: usize,
    solutions: usize,
    worst_found: f64,
    worst_residual: f64,
}

/// For `samples` random q within the limits (each in [−π, π] without): q (mod 2π) is
/// in ik_all(K(q)) to `found`, every solution reproduces K(q) to 1e-10 (position
/// relative to the arm's size), fits the limits, and there are at most 4.
fn completeness(table: &DhTable, samples: usize, seed: u64, found: f64) -> Stats {
    let arm = chain(table);
    let size = scale(table);
    let mut rng = SplitMix64::new(seed);
    let mut stats = Stats::default();
    for _ in 0..samples {
        let q = SVector::<f64, 5>::from_iterator(configuration(table, &mut rng, Ranges::Limits));
        let target = arm.fk(&q);
        let all = arm.ik_all(&target).unwrap();
        assert!(all.len() <= 4, "{}: {} solutions", table.name, all.len());
        let nearest = all.iter().map(|s| distance(s, &q)).fold(f64::INFINITY, f64::min);
        assert!(nearest <= found, "{}: q = {q:?} not found (nearest {nearest:e}) in {:?}", table.name, &all[..]);
        for s in &all {
            let e = full_residual(&arm, &target, s, size);
            assert!(e <= 1e-10, "{}: {s:?} misses K(q) by {e:e}", table.name);
            for (i, j) in table.joints.iter().enumerate() {
                let inside = j.limits.map_or(s[i] > -PI && s[i] <= PI, |[lo, hi]| s[i] >= lo - 1e-12 && s[i] <= hi + 1e-12);
                assert!(inside, "{}: q{} = {} outside its range", table.name, i + 1, s[i]);
            }
            stats.worst_residual = stats.worst_residual.max(e);
        }
        stats.poses += 1;
        stats.solutions += all.len();
        stats.worst_found = stats.worst_found.max(nearest);
    }
    eprintln!("{}: {stats:?}", table.name);
    stats
}

fn without_limits(mut table: DhTable) -> DhTable {
    for j in &mut table.joints {
        j.limits = None;
    }
    table
}

#[test]
fn so100_is_in_the_family_and_every_solution_is_found() {
    let table = so100();
    assert_eq!(chain(&table).ik_family(), Ok(IkFamily::PanPitchRoll));
    // Its arm's plane holds axis 1: the pans q1 and q1 + π share it.
    assert!(matches!(Geometry::new(&chain(&table)).classify(), Ok(Plan::PanPitchRoll { through_axis_1: true, .. })));
    let s = completeness(&table, samples(), 0x50_100, 1e-9);
    assert!(s.solutions >= s.poses);
}

/// Without limits every pose has both elbows at q's pan and, mostly, both at the pan
/// turned by π (the arm reaching over the base: the plane through axis 1 flipped, the
/// shoulder 30.6 mm on the other side of it).
#[test]
fn so100_without_limits_has_both_pans_and_both_elbows() {
    let table = without_limits(so100());
    let arm = chain(&table);
    let s = completeness(&table, samples(), 0x50_101, 1e-9);
    let mut rng = SplitMix64::new(0x50_101);
    let mut over = 0;
    for _ in 0..s.poses {
        let q = SVector::<f64, 5>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
        let all = arm.ik_all(&arm.fk(&q)).unwrap();
        let at = |pan: f64| all.iter().filter(|x| wrap_angle(x[0] - pan).abs() < 1e-9).count();
        assert_eq!(at(q[0]), 2, "q = {q:?}: {:?}", &all[..]);
        if at(q[0] + PI) == 2 {
            over += 1;
        }
        assert_eq!(at(q[0]) + at(q[0] + PI), all.len(), "q = {q:?}: {:?}", &all[..]);
    }
    eprintln!("so100 without limits: {over} of {} poses also reached over the base", s.poses);
    assert!(over * 10 >= s.poses * 7, "{over} of {}", s.poses);
    assert!(s.solutions == 2 * s.poses + 2 * over);
}

/// The seed of the random tables.
const SEED: u64 = 0x5eed_5d0f;

proptest! {
    #![proptest_config(fixed(64, SEED))]
    /// 64 random tables × 32 random q = 2048 poses: q among the solutions (1e-9), each
    /// solution K(q) to 1e-10 (with a lateral offset the other pan's plane cannot hold
    /// q's roll axis, so it gives no solution of K(q)).
    #[test]
    fn random_pan_pitch_roll_tables(
        v in proptest::collection::vec(-1.0f64..1.0, 32),
        modified: bool,
        through_axis_1: bool,
        seed: u64,
    ) {
        let c = if modified { Convention::Modified } else { Convention::Standard };
        let table = pan_pitch_roll_table(c, &v, through_axis_1);
        let arm = chain(&table);
        prop_assert_eq!(arm.ik_family(), Ok(IkFamily::PanPitchRoll), "{:?}", table);
        let plane = matches!(Geometry::new(&arm).classify(), Ok(Plan::PanPitchRoll { through_axis_1: true, .. }));
        prop_assert_eq!(plane, through_axis_1);
        let size = scale(&table);
        let mut rng = SplitMix64::new(seed);
        for _ in 0..32 {
            let q = SVector::<f64, 5>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
            let target = arm.fk(&q);
            let all = arm.ik_all(&target).unwrap();
            prop_assert!(all.len() <= 4);
            let nearest = all.iter().map(|s| distance(s, &q)).fold(f64::INFINITY, f64::min);
            prop_assert!(nearest <= 1e-9, "q = {:?} not found ({:e}) in {:?}", q, nearest, &all[..]);
            for s in &all {
                let e = full_residual(&arm, &target, s, size);
                prop_assert!(e <= 1e-10, "{:?} misses K(q) by {:e}", s, e);
            }
        }
    }
}

proptest! {
    #![proptest_config(fixed(256, SEED))]
    /// Arbitrary rigid targets, mostly outside the arm's 5-dimensional reach: every
    /// solution reproduces the pitch–roll task (w exactly, no rotation error about the
    /// pitch axes or the roll axis) and its rotation error is the least one, β.
    #[test]
    fn arbitrary_targets_reproduce_the_pitch_roll_task(
        xyz in proptest::array::uniform3(-0.4f64..0.4),
        rpy in proptest::array::uniform3(-3.2f64..3.2),
        v in proptest::collection::vec(-1.0f64..1.0, 32),
        modified: bool,
        through_axis_1: bool,
    ) {
        let target: Matrix4<f64> = denavit_runtime::transform::transform_matrix(&Transform { xyz, rpy });
        let c = if modified { Convention::Modified } else { Convention::Standard };
        for table in [without_limits(so100()), pan_pitch_roll_table(c, &v, through_axis_1)] {
            let arm = chain(&table);
            let size = scale(&table);
            for s in &arm.ik_all(&target).unwrap() {
                let e = pitch_roll_errors(&arm, &target, s, size);
                prop_assert!(e.iter().all(|&x| x <= 1e-10), "{}: {:?} has task errors {:?}", table.name, s, e);
            }
        }
    }
}

/// K(q) turned about w by an angle about the axis the arm cannot turn about (normal to
/// the roll axis in the arm's plane, u = a × n): q is still among the solutions, and each
/// reproduces the task.
#[test]
fn the_unreachable_rotation_is_dropped() {
    let table = without_limits(so100());
    let arm = chain(&table);
    let size = scale(&table);
    let mut rng = SplitMix64::new(7);
    for _ in 0..500 {
        let q = SVector::<f64, 5>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
        let k = arm.fk(&q);
        let frames = arm.frames(&q);
        let (a, o5) = arm.joint_axis(&frames, 4).unwrap();
        let n = arm.joint_axis(&frames, 1).unwrap().0;
        let p: Vector3<f64> = k.fixed_view::<3, 1>(0, 3).into_owned();
        let w = o5 + a * a.dot(&(p - o5));
        let u = Unit::new_normalize(a.cross(&n));
        let beta = rng.uniform(-1.5, 1.5);
        let r = Rotation3::from_axis_angle(&u, beta).into_inner();
        let mut turn = Matrix4::identity();
        turn.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        turn.fixed_view_mut::<3, 1>(0, 3).copy_from(&(w - r * w));
        let target = turn * k;
        let all = arm.ik_all(&target).unwrap();
        let nearest = all.iter().map(|s| distance(s, &q)).fold(f64::INFINITY, f64::min);
        assert!(nearest <= 1e-9, "q = {q:?}, β = {beta}: not found ({nearest:e}) in {:?}", &all[..]);
        for s in &all {
            let e = pitch_roll_errors(&arm, &target, s, size);
            assert!(e.iter().all(|&x| x <= 1e-10), "{s:?}: {e:?}");
        }
    }
}

/// The SO-100 with its tool point (on the roll axis) on axis 1: the position leaves the
/// pan free, the roll axis fixes it (q1 and q1 + π); q is found and every solution
/// reproduces the pose.
#[test]
fn tool_point_on_axis_1_takes_the_pan_from_the_roll_axis() {
    let table = without_limits(so100());
    let arm = chain(&table);
    // At q1 = 0 the arm's plane is x = 0 and axis 1 the line y = −0.0452: bisect q3 for
    // y = −0.0452 of the tool point.
    let y = |q3: f64| arm.fk(&SVector::from([0.0, 0.4, q3, 0.5, 0.0]))[(1, 3)] + 0.0452;
    let grid: Vec<f64> = (0..=200).map(|k| -PI + PI * f64::from(k) / 200.0).collect();
    let pair = grid.windows(2).find(|w| y(w[0]).signum() != y(w[1]).signum()).expect("a sign change of y over q3");
    // Bisection to 1e-15 rad.
    let (mut lo, mut hi) = (pair[0], pair[1]);
    while hi - lo > 1e-15 {
        let mid = 0.5 * (lo + hi);
        (lo, hi) = if y(mid).signum() == y(lo).signum() { (mid, hi) } else { (lo, mid) };
    }
    let q = SVector::<f64, 5>::from([0.7, 0.4, lo, 0.5, 0.3]);
    let target = arm.fk(&q);
    let all = arm.ik_all(&target).unwrap();
    assert!(all.iter().any(|s| distance(s, &q) <= 1e-9), "{q:?} not in {:?}", &all[..]);
    for s in &all {
        assert!(full_residual(&arm, &target, s, scale(&table)) <= 1e-10, "{s:?}");
    }
    let near = arm.ik_nearest(&target, &(q + SVector::repeat(0.01))).unwrap().unwrap();
    assert!(distance(&near, &q) <= 1e-9, "{near:?}");
}

#[test]
fn out_of_reach_is_empty() {
    let arm = chain(&so100());
    assert!(arm.ik_all(&Matrix4::new_translation(&Vector3::new(0.5, 0.0, 0.1))).unwrap().is_empty());
    // Just past the stretched elbow: the wrist-flex axis 1 µm farther from the shoulder
    // (the pan turned by π, which might still reach it from the other side of axis 1,
    // is outside q1's limits).
    let table = so100();
    let arm = chain(&table);
    let stretched = |q3: f64| {
        let f = arm.frames(&SVector::from([0.0, 0.5, q3, 0.0, 0.0]));
        (f[2].fixed_view::<3, 1>(0, 3) - f[0].fixed_view::<3, 1>(0, 3)).norm()
    };
    let q3 = (0..=20_000).map(|k| -PI + PI * f64::from(k) / 20_000.0).fold(-PI, |b: f64, x| if stretched(x) > stretched(b) { x } else { b });
    assert!(q3 > -PI && q3 < 0.0, "{q3}");
    let q = SVector::<f64, 5>::from([0.0, 0.5, q3, 0.3, 0.2]);
    let target = arm.fk(&q);
    assert!(!arm.ik_all(&target).unwrap().is_empty());
    let f = arm.frames(&q);
    let out = (f[2].fixed_view::<3, 1>(0, 3) - f[0].fixed_view::<3, 1>(0, 3)).normalize() * 1e-6;
    let mut far = target;
    far.fixed_view_mut::<3, 1>(0, 3).copy_from(&(target.fixed_view::<3, 1>(0, 3) + out));
    assert!(arm.ik_all(&far).unwrap().is_empty());
}

#[test]
fn tables_outside_the_family_say_why() {
    let mut table = so100();
    table.joints[2].alpha = 0.01;
    let e = chain(&table).ik_family().unwrap_err();
    assert!(matches!(e, ClosedFormIkError::PitchAxes { axes: [2, 4], .. }), "{e}");
    assert_eq!(e.to_string(), "a 5-joint arm needs axes 2, 3, 4 parallel: axes 2 and 4 are 0.01 rad apart");
    let mut table = so100();
    table.joints[3].alpha += 0.01;
    let e = chain(&table).ik_family().unwrap_err();
    assert_eq!(e.to_string(), "a 5-joint arm needs axis 5 normal to axes 2, 3, 4: it is 0.01 rad off");
    let mut table = so100();
    table.joints[0].alpha = 0.0;
    assert_eq!(chain(&table).ik_family(), Err(ClosedFormIkError::ParallelAxes { axes: [1, 2] }));
    let mut table = so100();
    (table.joints[4].kind, table.joints[4].limits) = (denavit_runtime::JointKind::Prismatic, Some([-0.1, 0.1]));
    assert_eq!(
        chain(&table).ik_family(),
        Err(ClosedFormIkError::JointType { joint: 5, expected: denavit_runtime::JointKind::Revolute })
    );
}

#[test]
fn ik_nearest_returns_q() {
    let table = so100();
    let arm = chain(&table);
    let mut rng = SplitMix64::new(12);
    for _ in 0..200 {
        let q = SVector::<f64, 5>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
        let near = arm.ik_nearest(&arm.fk(&q), &(q + SVector::repeat(1e-3))).unwrap().unwrap();
        assert!(distance(&near, &q) <= 1e-9, "{q:?}: {near:?}");
    }
}

/// In f32, 2000 random q within the limits: q is among ik_all(K(q)) to
/// 100 ε_f32 (1 + 1/σ_min(J(q))), every solution reproduces K(q) to 1e-5.
#[test]
fn f32_finds_q_and_reproduces_targets() {
    let table = so100();
    let (arm, arm64) = (DhChain::<f32, 5>::from_table(&table).unwrap(), chain(&table));
    let mut rng = SplitMix64::new(13);
    let (mut worst_found, mut worst_residual) = (0f64, 0f64);
    for _ in 0..2000 {
        let q64 = SVector::<f64, 5>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
        let q = q64.cast::<f32>();
        let target = arm.fk(&q);
        let all = arm.ik_all(&target).unwrap();
        let j = arm64.jacobian(&q64);
        let sigma = DMatrix::from_column_slice(6, 5, j.as_slice()).singular_values().min();
        let allowed = 100.0 * f64::from(f32::EPSILON) * (1.0 + 1.0 / sigma);
        let nearest = all.iter().map(|s| distance(&s.cast(), &q64)).fold(f64::INFINITY, f64::min);
        assert!(nearest <= allowed, "f32: q = {q:?} not within {allowed:e} of any of {:?}", &all[..]);
        worst_found = worst_found.max(nearest / allowed);
        for s in &all {
            let e = pose_error(&target, &arm.fk(s));
            let r = f64::from(e.fixed_rows::<3>(0).norm().max(e.fixed_rows::<3>(3).norm()));
            worst_residual = worst_residual.max(r);
        }
    }
    eprintln!("so100 f32: q within {worst_found:.2} of the tolerance, worst residual {worst_residual:e}");
    assert!(worst_residual <= 1e-5, "{worst_residual:e}");
}

/// Numeric IK (damped least squares on the full pose) from 64 random starts per pose
/// converges only to members of the closed-form set.
#[test]
fn numeric_ik_finds_nothing_outside_the_closed_form_set() {
    use denavit_runtime::{IkMethod, IkOptions};
    let table = without_limits(so100());
    let arm = chain(&table);
    let mut rng = SplitMix64::new(14);
    let options = IkOptions { method: IkMethod::DampedLeastSquares, restarts: 0, tolerance: 1e-12, ..IkOptions::default() };
    let mut converged = 0;
    for _ in 0..8 {
        let q = SVector::<f64, 5>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
        let target = arm.fk(&q);
        let all = arm.ik_all(&target).unwrap();
        for _ in 0..64 {
            let q0 = SVector::<f64, 5>::from_iterator(configuration(&table, &mut rng, Ranges::Limits));
            let Ok(found) = arm.ik(&target, &q0, &options) else { continue };
            converged += 1;
            let d = all.iter().map(|s| distance(s, &found.q)).fold(f64::INFINITY, f64::min);
            assert!(d < 1e-6, "numeric {:?} is not in {:?} ({d:e})", found.q, &all[..]);
        }
    }
    eprintln!("so100: {converged} of 512 numeric runs converged");
    assert!(converged > 0);
}

#[test]
fn the_family_is_named() {
    assert_eq!(
        IkFamily::PanPitchRoll.to_string(),
        "5R pan, three parallel pitch axes and roll (task: x, y, z, the roll axis' pitch in the arm's plane and the roll)"
    );
}
