//! Closed-form IK of 7-joint arms with one joint held (`DhChain::ik_all_free`):
//! completeness and exactness on the iiwa, random tables with the joint held before the
//! shoulder, between shoulder and elbow and between elbow and wrist, the Panda and other
//! tables without a closed form, bad arguments, f32.

use denavit_runtime::closed_form::wrap_angle;
use denavit_runtime::nalgebra::{Matrix4, SVector};
use denavit_runtime::sample::{configuration, Ranges, SplitMix64};
use denavit_runtime::task::pose_error;
use denavit_runtime::{ClosedFormIkError, Convention, DhChain, DhTable, IkFamily, JointKind, Kinematics};
use proptest::prelude::*;

#[path = "support/family_tables.rs"]
mod family_tables;
use family_tables::held_table;

fn zoo(name: &str) -> DhTable {
    DhTable::from_path(format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// max_i |a_i − b_i|, revolute differences wrapped into (−π, π].
fn distance(kinds: &[JointKind], a: &SVector<f64, 7>, b: &SVector<f64, 7>) -> f64 {
    (0..7)
        .map(|i| if kinds[i] == JointKind::Revolute { wrap_angle(a[i] - b[i]) } else { a[i] - b[i] })
        .fold(0.0, |d, x: f64| d.max(x.abs()))
}

/// For `samples` random q of `table`: with joint `free` held at q_free, q is among the
/// solutions of K(q) to 1e-9 (or, where rounding alone moves q further, to 1e-14 m, rad
/// times its `ik_free_sensitivity`: a pose known to ~50 ε; 4e-15 m measured at the worst
/// of 10 000 iiwa samples), and every solution keeps q_free exactly and reproduces K(q) to
/// 1e-10 (m, rad). Returns (poses, solutions).
fn completeness(table: &DhTable, free: usize, samples: usize, seed: u64, ranges: Ranges) -> (usize, usize) {
    let arm = DhChain::<f64, 7>::from_table(table).unwrap();
    let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
    let mut rng = SplitMix64::new(seed);
    let mut solutions = 0;
    for _ in 0..samples {
        let q = SVector::<f64, 7>::from_iterator(configuration(table, &mut rng, ranges));
        let target = arm.fk(&q);
        let all = arm.ik_all_free(&target, free, q[free]).unwrap();
        let nearest = all.iter().map(|s| distance(&kinds, s, &q)).fold(f64::INFINITY, f64::min);
        let found = 1e-9f64.max(1e-14 * arm.ik_free_sensitivity(&q, free));
        assert!(nearest <= found, "{}: q = {q:?} not found ({nearest:e}) in {:?}", table.name, &all[..]);
        for s in &all {
            assert_eq!(s[free], q[free], "{}: the held joint moved", table.name);
            let e = pose_error(&target, &arm.fk(s));
            let (v, w) = (e.fixed_rows::<3>(0).norm(), e.fixed_rows::<3>(3).norm());
            assert!(v <= 1e-10 && w <= 1e-10, "{}: {s:?} misses K(q) by {v:e} m, {w:e} rad", table.name);
        }
        solutions += all.len();
    }
    (samples, solutions)
}

fn samples() -> usize {
    std::env::var("DENAVIT_IK_SAMPLES").ok().and_then(|s| s.parse().ok()).unwrap_or(2000)
}

#[test]
fn iiwa_with_a1_a2_or_a3_held_finds_every_solution() {
    let table = zoo("iiwa7");
    let arm = DhChain::<f64, 7>::from_table(&table).unwrap();
    for free in 0..3 {
        assert_eq!(arm.ik_family_free(free, 0.4), Ok(IkFamily::SphericalWrist));
        let (poses, solutions) = completeness(&table, free, samples(), 40 + free as u64, Ranges::Limits);
        eprintln!("iiwa, A{} held: {solutions} solutions for {poses} poses", free + 1);
        // shoulder × elbow × wrist flip: up to 8, fewer where the limits cut
        assert!(solutions >= poses && solutions <= 8 * poses);
    }
}

#[test]
fn iiwa_with_a4_to_a7_held_has_no_closed_form() {
    let arm = DhChain::<f64, 7>::from_table(&zoo("iiwa7")).unwrap();
    // A4 held: axes A1, A2, A3 meet at the shoulder, which then keeps |S W| fixed.
    assert!(matches!(arm.ik_family_free(3, 0.4), Err(ClosedFormIkError::ShoulderOnAxis3 { .. })));
    for free in 4..7 {
        assert!(arm.ik_family_free(free, 0.4).is_err(), "A{} held", free + 1);
    }
    assert_eq!(arm.ik_all_free(&Matrix4::identity(), 7, 0.0), Err(ClosedFormIkError::NoSuchJoint { joint: 8 }));
}

#[test]
fn panda_has_no_closed_form_with_any_joint_held() {
    let arm = DhChain::<f64, 7>::from_table(&zoo("panda")).unwrap();
    for free in 0..7 {
        let e = arm.ik_family_free(free, 0.3).unwrap_err();
        assert!(!e.to_string().is_empty());
    }
}

#[test]
fn held_angle_outside_its_limits_gives_nothing() {
    let arm = DhChain::<f64, 7>::from_table(&zoo("iiwa7")).unwrap();
    let q = SVector::<f64, 7>::from([0.3, 0.5, 0.2, -1.0, 0.4, 0.6, 0.1]);
    let target = arm.fk(&q);
    assert!(!arm.ik_all_free(&target, 2, 0.2).unwrap().is_empty());
    // A3's limits are ±170°.
    assert!(arm.ik_all_free(&target, 2, 3.1).unwrap().is_empty());
    let mut bad = target;
    bad[(0, 0)] = f64::NAN;
    assert_eq!(arm.ik_all_free(&bad, 2, 0.2), Err(ClosedFormIkError::InvalidTarget));
    let near = arm.ik_nearest_free(&target, 2, 0.2, &q).unwrap().unwrap();
    assert!((near - q).amax() < 1e-9);
}

#[test]
fn f32_reproduces_targets_with_a3_held() {
    let table = zoo("iiwa7");
    let arm = DhChain::<f32, 7>::from_table(&table).unwrap();
    let mut rng = SplitMix64::new(5);
    let mut found = 0;
    for _ in 0..500 {
        let q = SVector::<f32, 7>::from_iterator(configuration(&table, &mut rng, Ranges::Limits).into_iter().map(|x| x as f32));
        let target = arm.fk(&q);
        let all = arm.ik_all_free(&target, 2, q[2]).unwrap();
        found += usize::from(!all.is_empty());
        for s in &all {
            let e = pose_error(&target, &arm.fk(s));
            assert!(e.amax() <= 1e-4, "{s:?}: {e:?}");
        }
    }
    assert!(found >= 490, "{found} of 500 poses solved in f32");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, failure_persistence: None, ..ProptestConfig::default() })]
    /// Random 7-joint tables with the held joint before the shoulder, between shoulder
    /// and elbow or between elbow and wrist, both conventions, with base and tool.
    #[test]
    fn random_tables_with_a_held_joint(
        v in proptest::collection::vec(-1.0f64..1.0, 32),
        extra in proptest::array::uniform4(-1.0f64..1.0),
        at in prop_oneof![Just(0usize), Just(2), Just(3)],
        modified in any::<bool>(),
    ) {
        let c = if modified { Convention::Modified } else { Convention::Standard };
        let table = held_table(c, &v, at, extra);
        let arm = DhChain::<f64, 7>::from_table(&table).unwrap();
        prop_assert_eq!(arm.ik_family_free(at, extra[0]), Ok(IkFamily::SphericalWrist));
        completeness(&table, at, 8, 7, Ranges::Default);
    }
}
