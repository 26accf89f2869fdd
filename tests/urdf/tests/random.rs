//! The random chains are what they claim: each step's axis lies against the previous
//! movable axis (the root's z for the first) as its relation says, every relation and
//! joint type occurs, and the URDF reads with the stated DoF.

mod common;

use denavit_urdf_tests::random::{chain, Kind, Relation};
use denavit_urdf_tests::reference::{Motion, Reference};
use nalgebra::Vector3;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

/// The distance between two lines (point, unit direction).
fn line_distance(a: &(Vector3<f64>, Vector3<f64>), b: &(Vector3<f64>, Vector3<f64>)) -> f64 {
    let n = a.1.cross(&b.1);
    let d = b.0 - a.0;
    if n.norm() < 1e-9 {
        (d - a.1 * d.dot(&a.1)).norm()
    } else {
        d.dot(&n).abs() / n.norm()
    }
}

/// Checks one relation; the error message says what is off.
fn check_relation(relation: Relation, prev: &(Vector3<f64>, Vector3<f64>), axis: &(Vector3<f64>, Vector3<f64>)) -> Result<(), String> {
    let (cross, dot) = (prev.1.cross(&axis.1).norm(), prev.1.dot(&axis.1));
    let distance = line_distance(prev, axis);
    let ok = match relation {
        Relation::Free => true,
        Relation::Parallel => cross < 1e-12 && dot > 0.0,
        Relation::AntiParallel => cross < 1e-12 && dot < 0.0,
        Relation::Intersecting => distance < 1e-12,
        Relation::Coincident => cross < 1e-12 && dot > 0.0 && distance < 1e-12,
        Relation::CoincidentAnti => cross < 1e-12 && dot < 0.0 && distance < 1e-12,
        Relation::NearParallel => (0.99e-4..1.01e-3).contains(&cross.asin()),
    };
    if ok {
        Ok(())
    } else {
        Err(format!("{relation:?}: |cross| {cross:e}, dot {dot}, distance {distance:e}"))
    }
}

#[test]
fn random_chains_have_their_special_cases() {
    let mut runner = TestRunner::new(Config { cases: 256, failure_persistence: None, ..Config::default() });
    let seen = std::cell::RefCell::new(Vec::<Relation>::new());
    let kinds = std::cell::RefCell::new(Vec::<Kind>::new());
    runner
        .run(&chain(), |spec| {
            let built = spec.build();
            let r = Reference::from_urdf_str(&built.urdf, built.root.as_deref(), &built.tip)
                .map_err(|e| TestCaseError::fail(format!("{e:?}")))?;
            assert_eq!(r.dof(), built.dof);
            assert_eq!(!r.held().is_empty(), built.has_branch, "branches are held");
            let expected: Vec<Motion> =
                spec.steps.iter().map(|s| if s.kind == Kind::Prismatic { Motion::Prismatic } else { Motion::Revolute }).collect();
            assert_eq!(r.motions(), expected);
            let q = vec![0.0; r.dof()];
            let axes = r.chain_axes(&q);
            let mut prev = (Vector3::zeros(), Vector3::z());
            for (step, axis) in spec.steps.iter().zip(&axes) {
                check_relation(step.relation, &prev, axis).map_err(|e| TestCaseError::fail(format!("{e}\n{}", built.urdf)))?;
                prev = *axis;
                seen.borrow_mut().push(step.relation);
                kinds.borrow_mut().push(step.kind);
            }
            Ok(())
        })
        .unwrap();
    let seen = seen.borrow();
    for relation in core::iter::once(Relation::Free).chain(Relation::SPECIAL) {
        assert!(seen.iter().filter(|&&r| r == relation).count() >= 10, "{relation:?} occurs");
    }
    for kind in [Kind::Revolute, Kind::Continuous, Kind::Prismatic] {
        assert!(kinds.borrow().contains(&kind), "{kind:?} occurs");
    }
}
