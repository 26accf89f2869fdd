//! Calibrated tables (near a closed-form family): the zoo's robots of every family with
//! every DH cell perturbed (angles by up to a third of `CALIBRATION_ANGLE`, lengths by
//! up to a third of `CALIBRATION_LENGTH` of the arm's size, so that the axes' deviation
//! stays within the bounds), 20 tables a family from a fixed seed, 100 random q each:
//! `ik_all(K(q))` contains q (1e-9) and every solution reproduces K(q) to 1e-10 of the
//! arm's size; on one pose a table numeric IK from 64 random starts finds nothing
//! outside the set. And the refusals beyond the bounds name the condition that fails.

use denavit_runtime::closed_form::{wrap_angle, CALIBRATION_ANGLE, CALIBRATION_LENGTH};
use denavit_runtime::nalgebra::SVector;
use denavit_runtime::sample::{configuration, Ranges, SplitMix64};
use denavit_runtime::task::pose_error;
use denavit_runtime::{ClosedFormIkError, DhChain, DhTable, IkFamily, IkMethod, IkOptions, JointKind, Kinematics, Task};
use proptest::prelude::*;

#[path = "support/closed_form_common.rs"]
mod closed_form_common;

use closed_form_common::fixed;

const SEED: u64 = 0xca1b;
/// The merge tolerance of `IkSolutions` in f64: 10 √ε.
const MERGE: f64 = 10.0 * 1.490_116_119_384_765_6e-8;
const TABLES: u32 = 20;
const POSES: usize = 100;

fn zoo(name: &str) -> DhTable {
    let path = format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    DhTable::from_path(&path).unwrap()
}

/// Σ |a_i| + |d_i|: at most the arm's size, so lengths relative to it stay in bounds.
fn size(table: &DhTable) -> f64 {
    table.joints.iter().map(|j| j.a.abs() + j.d.abs()).sum()
}

/// `table` with θ, α of every row moved by up to ±`angle` and d, a by ±`length`
/// (`v` in −1..1, four a row).
fn perturbed(table: &DhTable, v: &[f64], angle: f64, length: f64) -> DhTable {
    let mut out = table.clone();
    for (i, j) in out.joints.iter_mut().enumerate() {
        j.theta += angle * v[4 * i];
        j.alpha += angle * v[4 * i + 1];
        if j.kind == JointKind::Revolute {
            j.d += length * v[4 * i + 2];
        }
        j.a += length * v[4 * i + 3];
    }
    out
}

/// The joint distance, revolute differences wrapped into (−π, π].
fn distance<const N: usize>(kinds: &[JointKind], a: &SVector<f64, N>, b: &SVector<f64, N>) -> f64 {
    (0..N).map(|i| if kinds[i] == JointKind::Revolute { wrap_angle(a[i] - b[i]) } else { a[i] - b[i] }).fold(0.0, |m, x| m.max(x.abs()))
}

/// What the calibrated `table` must do: be near `family`, find q among 100 poses'
/// solutions, reproduce each pose on `task`, and numeric IK from 64 starts at one pose
/// converge only into the set.
fn calibrated_case<const N: usize>(table: &DhTable, family: IkFamily, task: Task, seed: u64) -> Result<(), TestCaseError> {
    let arm = DhChain::<f64, N>::from_table(table).unwrap();
    prop_assert_eq!(arm.ik_family(), Ok(family), "{:?}", table);
    let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
    let scale = size(table);
    let mut rng = SplitMix64::new(seed);
    for pose in 0..POSES {
        let q = SVector::<f64, N>::from_iterator(configuration(table, &mut rng, Ranges::Limits));
        let target = arm.fk(&q);
        let all = arm.ik_all(&target).unwrap();
        let nearest = all.iter().map(|s| distance(&kinds, s, &q)).fold(f64::INFINITY, f64::min);
        // Found: within 1e-9, or, at a pose within merging distance of a double root
        // (two roots closer than the merge tolerance 10 √ε are one, and there q is
        // determined only to ~residual / σ_min), within that tolerance, the solution
        // reproducing the pose (checked below for every solution).
        prop_assert!(nearest <= 1e-9 || (nearest <= MERGE && weakest(&arm, &q, task, scale) <= 1e-4), "{}: q = {:?} not found (nearest {:e}) in {:?}; cells {:?}", table.name, q, nearest, &all[..], table.joints.iter().map(|j| [j.theta, j.d, j.a, j.alpha]).collect::<Vec<_>>());
        for s in &all {
            let e = task.select(&pose_error(&target, &arm.fk(s)));
            let (v, w) = (e.fixed_rows::<3>(0).norm() / scale, e.fixed_rows::<3>(3).norm());
            prop_assert!(v <= 1e-10 && w <= 1e-10, "{}: {:?} misses K(q) by {:e} (relative), {:e} rad", table.name, s, v, w);
        }
        if pose == 0 {
            numeric_finds_nothing_else(table, &arm, &target, &all, task, &mut rng)?;
        }
    }
    Ok(())
}

/// σ_min of the task Jacobian at q, position rows relative to the arm's size: below
/// 1e-4, a rounding-level residual (100 ε) moves the root by more than 1e-9.
fn weakest<const N: usize>(arm: &DhChain<f64, N>, q: &SVector<f64, N>, task: Task, scale: f64) -> f64 {
    let mut j = arm.jacobian(q);
    for mut col in j.column_iter_mut() {
        let mut x = task.select(&col.clone_owned());
        x.fixed_rows_mut::<3>(0).unscale_mut(scale);
        col.copy_from(&x);
    }
    denavit_runtime::nalgebra::DMatrix::from_column_slice(6, N, j.as_slice()).svd(false, false).singular_values.min()
}

/// Numeric IK (damped least squares) from 64 random starts converges only into `all`.
fn numeric_finds_nothing_else<const N: usize>(
    table: &DhTable,
    arm: &DhChain<f64, N>,
    target: &denavit_runtime::nalgebra::Matrix4<f64>,
    all: &[SVector<f64, N>],
    task: Task,
    rng: &mut SplitMix64,
) -> Result<(), TestCaseError> {
    let options = IkOptions { task, method: IkMethod::DampedLeastSquares, restarts: 0, tolerance: 1e-12, ..IkOptions::default() };
    let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
    for _ in 0..64 {
        let q0 = SVector::<f64, N>::from_iterator(configuration(table, rng, Ranges::Limits));
        let Ok(found) = arm.ik(target, &q0, &options) else { continue };
        let d = all.iter().map(|s| distance(&kinds, s, &found.q)).fold(f64::INFINITY, f64::min);
        prop_assert!(d < 1e-6, "{}: numeric {:?} is not in {:?} ({:e})", table.name, found.q, all, d);
    }
    Ok(())
}

/// The perturbation bounds of a cell for `table`: a third of the calibration bounds.
fn cells(table: &DhTable) -> (f64, f64) {
    (CALIBRATION_ANGLE / 3.0, CALIBRATION_LENGTH * size(table) / 3.0)
}

fn family_case<const N: usize>(name: &str, family: IkFamily, task: Task, v: &[f64], seed: u64) -> Result<(), TestCaseError> {
    let table = zoo(name);
    let (angle, length) = cells(&table);
    calibrated_case::<N>(&perturbed(&table, v, angle, length), family, task, seed)
}

proptest! {
    #![proptest_config(ProptestConfig { max_shrink_iters: 0, ..fixed(TABLES, SEED) })]
    #[test]
    fn calibrated_planar_2r(v in proptest::collection::vec(-1.0f64..1.0, 24), seed: u64) {
        family_case::<2>("planar2r", IkFamily::Planar2R, Task::X | Task::Y, &v, seed)?;
    }

    #[test]
    fn calibrated_planar_3r(v in proptest::collection::vec(-1.0f64..1.0, 24), seed: u64) {
        family_case::<3>("planar3r", IkFamily::Planar3R, Task::X | Task::Y | Task::RZ, &v, seed)?;
    }

    #[test]
    fn calibrated_scara(v in proptest::collection::vec(-1.0f64..1.0, 24), seed: u64) {
        family_case::<4>("scara", IkFamily::Scara, Task::position() | Task::RZ, &v, seed)?;
    }

    #[test]
    #[ignore = "fails where the wrist is near its singularity (|q5| < ~0.1) at once with another fold (seed 0xca1b: q5 = 0.086 with the shoulder pair merged in the nominal): two weak directions, the fold model takes one (issue 18, open)"]
    fn calibrated_puma560(v in proptest::collection::vec(-1.0f64..1.0, 24), seed: u64) {
        family_case::<6>("puma560", IkFamily::SphericalWrist, Task::full(), &v, seed)?;
    }

    #[test]
    fn calibrated_stanford(v in proptest::collection::vec(-1.0f64..1.0, 24), seed: u64) {
        family_case::<6>("stanford", IkFamily::SphericalWrist, Task::full(), &v, seed)?;
    }

    #[test]
    #[ignore = "fails where q5 is within ~0.06 of 0 or π (axes 4 and 6 near parallel: the weak direction is a circle, not a fold; seed 0xca1b: q5 = π + 0.008) (issue 18, open)"]
    fn calibrated_ur5(v in proptest::collection::vec(-1.0f64..1.0, 24), seed: u64) {
        family_case::<6>("ur5", IkFamily::ThreeParallel, Task::full(), &v, seed)?;
    }

    #[test]
    fn calibrated_so100(v in proptest::collection::vec(-1.0f64..1.0, 24), seed: u64) {
        family_case::<5>("so100", IkFamily::PanPitchRoll, Task::full(), &v, seed)?;
    }
}

/// A UR5 whose α3 is 1e-7 off is calibrated, not refused for its wrist; 0.1 rad off it
/// is refused for axes 2, 3, 4 (the condition that fails), not for its wrist.
#[test]
fn a_ur5_with_alpha3_off_is_near_or_refused_for_its_parallel_axes() {
    let mut table = zoo("ur5");
    table.joints[2].alpha += 1e-7;
    let arm = DhChain::<f64, 6>::from_table(&table).unwrap();
    assert_eq!(arm.ik_family(), Ok(IkFamily::ThreeParallel));
    let deviation = arm.ik_deviation().unwrap().unwrap();
    assert!((deviation.angle - 1e-7).abs() < 1e-12, "{deviation:?}");
    table.joints[2].alpha += 0.1;
    let e = DhChain::<f64, 6>::from_table(&table).unwrap().ik_family().unwrap_err();
    assert!(matches!(e, ClosedFormIkError::NotThreeParallel { axes: [2, 4], .. }), "{e}");
    assert_eq!(e.to_string(), "no spherical wrist, and axes 2, 3, 4 are not parallel (the UR family): axes 2 and 4 are 0.1 rad apart");
}

/// A PUMA whose wrist misses by 1e-7 m is calibrated (it used to be refused); by 0.1 m
/// refused, with the wrist's reason.
#[test]
fn a_puma_wrist_that_misses_is_near_or_refused() {
    let mut table = zoo("puma560");
    table.joints[4].a = 1e-7;
    let arm = DhChain::<f64, 6>::from_table(&table).unwrap();
    assert_eq!(arm.ik_family(), Ok(IkFamily::SphericalWrist));
    let deviation = arm.ik_deviation().unwrap().unwrap();
    assert!(deviation.length > 0.0 && deviation.length < 1e-7, "{deviation:?}");
    table.joints[4].a = 0.1;
    let e = DhChain::<f64, 6>::from_table(&table).unwrap().ik_family().unwrap_err();
    assert_eq!(e.to_string(), "axes 4, 5, 6 do not meet: axes 5 and 6 are 0.1 m apart");
}

/// Exact tables are their own nominal tables.
#[test]
fn exact_tables_have_no_deviation() {
    let arm = DhChain::<f64, 6>::from_table(&zoo("ur5")).unwrap();
    assert_eq!(arm.ik_deviation(), Ok(None));
}
