//! Numeric IK and singularity measures on the lecture's robots, built in code: SCARA,
//! PUMA 560, UR5, Panda (modified DH, redundant), planar 2R and 3R arms.

use core::f64::consts::PI;

use denavit_runtime::nalgebra::{Matrix4, Matrix6, RealField, SVector, Vector2, Vector3};
use denavit_runtime::{
    Convention, DhChain, DhTable, IkError, IkMethod, IkOptions, IkSolution, Joint, Kinematics, SplitMix64, Task,
};
use proptest::prelude::*;

const DEG: f64 = PI / 180.0;

fn chain<T: RealField + Copy, const N: usize>(
    convention: Convention,
    joints: impl IntoIterator<Item = Joint>,
) -> DhChain<T, N> {
    let table = DhTable::new("test", convention).with_joints(joints).unwrap();
    DhChain::from_table(&table).unwrap()
}

fn scara<T: RealField + Copy>() -> DhChain<T, 4> {
    chain(
        Convention::Standard,
        [
            Joint::revolute(0.0, 0.246, 0.125, 0.0).with_limits(-170.0 * DEG, 170.0 * DEG),
            Joint::revolute(0.0, 0.0, 0.225, 0.0).with_limits(-145.0 * DEG, 145.0 * DEG),
            Joint::prismatic(0.0, 0.0, 0.0, 0.0).with_limits(0.0, 0.2),
            Joint::revolute(0.0, 0.0, 0.0, 0.0).with_limits(-360.0 * DEG, 360.0 * DEG),
        ],
    )
}

fn puma() -> DhChain<f64, 6> {
    let a = [0.0, 0.4318, 0.0203, 0.0, 0.0, 0.0];
    let d = [0.0, 0.0, 0.15005, 0.4318, 0.0, 0.0];
    let alpha = [PI / 2.0, 0.0, -PI / 2.0, PI / 2.0, -PI / 2.0, 0.0];
    chain(Convention::Standard, (0..6).map(|i| Joint::revolute(0.0, d[i], a[i], alpha[i])))
}

fn ur5() -> DhChain<f64, 6> {
    let a = [0.0, -0.425, -0.39225, 0.0, 0.0, 0.0];
    let d = [0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823];
    let alpha = [PI / 2.0, 0.0, 0.0, PI / 2.0, -PI / 2.0, 0.0];
    chain(
        Convention::Standard,
        (0..6).map(|i| Joint::revolute(0.0, d[i], a[i], alpha[i]).with_limits(-2.0 * PI, 2.0 * PI)),
    )
}

/// Franka Panda, Craig's modified DH, flange 0.107 m past frame 7.
fn panda() -> DhChain<f64, 7> {
    let a = [0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088];
    let d = [0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0];
    let alpha = [0.0, -PI / 2.0, PI / 2.0, PI / 2.0, -PI / 2.0, PI / 2.0, PI / 2.0];
    let limits = [
        [-2.8973, 2.8973],
        [-1.7628, 1.7628],
        [-2.8973, 2.8973],
        [-3.0718, -0.0698],
        [-2.8973, 2.8973],
        [-0.0175, 3.7525],
        [-2.8973, 2.8973],
    ];
    let mut table = DhTable::new("panda", Convention::Modified)
        .with_joints((0..7).map(|i| Joint::revolute(0.0, d[i], a[i], alpha[i]).with_limits(limits[i][0], limits[i][1])))
        .unwrap();
    table.tool = Some(denavit_runtime::Transform { xyz: [0.0, 0.0, 0.107], rpy: [0.0; 3] });
    DhChain::from_table(&table).unwrap()
}

fn planar<const N: usize>(lengths: [f64; N]) -> DhChain<f64, N> {
    chain(Convention::Standard, lengths.map(|a| Joint::revolute(0.0, 0.0, a, 0.0)))
}

const PLANAR_2R: [f64; 2] = [1.0, 0.8];

fn scara_task() -> Task {
    Task::X | Task::Y | Task::Z | Task::RZ
}

/// q from u ∈ [−1, 1]^N: spread over 90 % of each joint's range, ±π where unlimited.
fn config<T: RealField + Copy, const N: usize>(kin: &impl Kinematics<T, N>, u: [f64; N]) -> SVector<T, N> {
    let limits = kin.joint_limits();
    SVector::from_fn(|i, _| {
        let (mid, half) = match limits[i] {
            Some([lo, hi]) => ((lo + hi) / nalgebra_convert(2.0), (hi - lo) / nalgebra_convert(2.0)),
            None => (T::zero(), T::pi()),
        };
        mid + half * nalgebra_convert(0.9 * u[i])
    })
}

fn nalgebra_convert<T: RealField + Copy>(x: f64) -> T {
    denavit_runtime::nalgebra::convert(x)
}

fn within_limits<T: RealField + Copy, const N: usize>(kin: &impl Kinematics<T, N>, q: &SVector<T, N>) -> bool {
    kin.joint_limits().iter().zip(q.iter()).all(|(l, &x)| l.map_or(x.is_finite(), |[lo, hi]| lo <= x && x <= hi))
}

/// The selected components of K(q) against the target, checked without `pose_error`:
/// positions coordinate by coordinate; with orientation, the rotation matrices.
fn meets<T: RealField + Copy, const N: usize>(
    kin: &impl Kinematics<T, N>,
    q: &SVector<T, N>,
    target: &Matrix4<T>,
    task: Task,
    tol: T,
) -> bool {
    let pose = kin.fk(q);
    let position = (0..3).filter(|&k| task.selects(k)).all(|k| (pose[(k, 3)] - target[(k, 3)]).abs() <= tol);
    let rotation =
        !task.has_orientation() || (pose.fixed_view::<3, 3>(0, 0) - target.fixed_view::<3, 3>(0, 0)).amax() <= tol;
    position && rotation
}

/// IK from q + spread·v to K(q) reaches 1e-9 within the limits, near-singular targets
/// included. Two restarts, since a start 0.2 rad per joint away can still lie in the
/// basin of a local minimum of ‖S e‖, at a singular q or a joint limit (measured without
/// restarts: about 1 in 1000 cases of the SCARA, UR5 and Panda).
fn reaches<const N: usize>(
    kin: &DhChain<f64, N>,
    task: Task,
    method: IkMethod,
    u: [f64; N],
    v: [f64; N],
    spread: f64,
) -> Result<IkSolution<f64, N>, TestCaseError> {
    let q = config(kin, u);
    let target = kin.fk(&q);
    let q0 = q + SVector::from(v) * spread;
    let options = IkOptions { task, method, max_iterations: 200, restarts: 2, ..IkOptions::default() };
    let solution = kin.ik(&target, &q0, &options).map_err(|e| TestCaseError::fail(format!("{e} from q = {q}")))?;
    prop_assert!(solution.error <= 1e-9);
    prop_assert!(within_limits(kin, &solution.q));
    prop_assert!(meets(kin, &solution.q, &target, task, 2e-9), "{:?}", solution);
    Ok(solution)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn scara_reaches_random_targets_in_x_y_z_yaw(u in prop::array::uniform4(-1.0..1.0), v in prop::array::uniform4(-1.0..1.0)) {
        reaches(&scara(), scara_task(), IkMethod::Auto, u, v, 0.2)?;
    }

    #[test]
    fn puma_reaches_random_poses(u in prop::array::uniform6(-1.0..1.0), v in prop::array::uniform6(-1.0..1.0)) {
        reaches(&puma(), Task::full(), IkMethod::Auto, u, v, 0.2)?;
    }

    #[test]
    fn ur5_reaches_random_poses(u in prop::array::uniform6(-1.0..1.0), v in prop::array::uniform6(-1.0..1.0)) {
        reaches(&ur5(), Task::full(), IkMethod::Auto, u, v, 0.2)?;
    }

    #[test]
    fn panda_reaches_random_poses_by_damped_least_squares(u in prop::array::uniform7(-1.0..1.0), v in prop::array::uniform7(-1.0..1.0)) {
        reaches(&panda(), Task::full(), IkMethod::DampedLeastSquares, u, v, 0.2)?;
    }

    #[test]
    fn planar_2r_reaches_random_points(u in prop::array::uniform2(-1.0..1.0), v in prop::array::uniform2(-1.0..1.0)) {
        reaches(&planar(PLANAR_2R), Task::X | Task::Y, IkMethod::Auto, u, v, 0.2)?;
    }

    #[test]
    fn planar_3r_reaches_random_points_and_heading(u in prop::array::uniform3(-1.0..1.0), v in prop::array::uniform3(-1.0..1.0)) {
        reaches(&planar([1.0, 0.8, 0.5]), Task::X | Task::Y | Task::RZ, IkMethod::Auto, u, v, 0.2)?;
    }

    #[test]
    fn planar_3r_reaches_random_points_redundantly(u in prop::array::uniform3(-1.0..1.0), v in prop::array::uniform3(-1.0..1.0)) {
        reaches(&planar([1.0, 0.8, 0.5]), Task::X | Task::Y, IkMethod::Auto, u, v, 0.5)?;
    }

    /// Whatever the target (reachable, beyond the limits, out of reach) the returned q
    /// is within the limits, and an Ok meets the tolerance.
    #[test]
    fn scara_never_leaves_its_limits(u in prop::array::uniform4(-2.0..2.0), v in prop::array::uniform4(-1.0..1.0)) {
        let kin = scara::<f64>();
        let target = kin.fk(&config(&kin, u));
        let options = IkOptions::for_task(scara_task());
        match kin.ik(&target, &config(&kin, v), &options) {
            Ok(s) => {
                prop_assert!(within_limits(&kin, &s.q));
                prop_assert!(meets(&kin, &s.q, &target, scara_task(), 1e-9));
            }
            Err(e) => prop_assert!(within_limits(&kin, &e.best().unwrap().q), "{e}"),
        }
    }

    /// For a square J, w = |det J| (nalgebra's LU determinant as the reference).
    #[test]
    fn manipulability_of_a_square_jacobian_is_its_determinant(u in prop::array::uniform6(-1.0..1.0)) {
        for kin in [puma(), ur5()] {
            let q = config(&kin, u);
            let det = Matrix6::from(kin.jacobian(&q)).determinant().abs();
            prop_assert!((kin.manipulability(&q) - det).abs() <= 1e-12 + 1e-10 * det);
        }
    }

    /// N < 6: w = √det(Jᵀ J); N > 6: w = √det(J Jᵀ), and the singular values square to
    /// the eigenvalues of J Jᵀ. Compared as w² against the determinant: at a singular
    /// configuration the determinant is 0 to rounding (maybe −1e-18), and its square
    /// root would turn that rounding into 1e-9 (or NaN).
    #[test]
    fn manipulability_of_a_non_square_jacobian_is_the_gram_root(u in prop::array::uniform7(-1.0..1.0)) {
        let scara = scara::<f64>();
        let q4 = config(&scara, [u[0], u[1], u[2], u[3]]);
        let j = scara.jacobian(&q4);
        let w = scara.manipulability(&q4);
        prop_assert!((w * w - (j.transpose() * j).determinant()).abs() <= 1e-12);

        let panda = panda();
        let q7 = config(&panda, u);
        let j = panda.jacobian(&q7);
        let jjt: Matrix6<f64> = j * j.transpose();
        let w = panda.manipulability(&q7);
        prop_assert!((w * w - jjt.determinant()).abs() <= 1e-12);
        let mut eig: [f64; 6] = jjt.symmetric_eigenvalues().into();
        eig.sort_by(|a, b| b.total_cmp(a));
        let s = panda.singular_values(&q7, Task::full());
        for (k, l) in eig.iter().enumerate() {
            prop_assert!((s[k] * s[k] - l).abs() <= 1e-12);
        }
        prop_assert!(s[6].abs() <= 1e-12);
    }

    #[test]
    fn planar_2r_manipulability_is_a1_a2_sin_q2(q1 in -PI..PI, q2 in -PI..PI) {
        let kin = planar(PLANAR_2R);
        let w = kin.task_manipulability(&Vector2::new(q1, q2), Task::X | Task::Y);
        prop_assert!((w - PLANAR_2R[0] * PLANAR_2R[1] * q2.sin().abs()).abs() <= 1e-12);
    }

    /// PUMA with q5 = 0 and UR5 with q5 = 0: wrist singularities, whatever the other joints.
    #[test]
    fn wrist_singularities_have_zero_manipulability(u in prop::array::uniform6(-1.0..1.0)) {
        for kin in [puma(), ur5()] {
            let mut q = config(&kin, u);
            q[4] = 0.0;
            prop_assert!(kin.manipulability(&q) <= 1e-12, "{}", kin.manipulability(&q));
            prop_assert!(kin.is_singular(&q, 1e-9));
        }
    }
}

#[test]
fn stretched_planar_2r_is_singular_in_x_y_only() {
    let kin = planar(PLANAR_2R);
    let q = Vector2::new(0.7, 0.0);
    assert!(kin.task_manipulability(&q, Task::X | Task::Y) <= 1e-12);
    assert!(kin.is_task_singular(&q, Task::X | Task::Y, 1e-9));
    // With the yaw row the 6×2 J keeps rank 2: J_rz = [1, 1] is not parallel to J_xy.
    assert!(!kin.is_singular(&q, 1e-3));
    assert!(!kin.is_task_singular(&Vector2::new(0.7, 0.5), Task::X | Task::Y, 1e-3));
}

#[test]
fn a_generic_puma_configuration_is_not_singular() {
    let kin = puma();
    let q = SVector::from([0.3, -0.5, 0.4, 0.6, 0.8, -0.2]);
    assert!(!kin.is_singular(&q, 1e-3));
    assert!(kin.manipulability(&q) > 1e-3);
}

/// The error after k Newton steps, from ik stopped at k steps.
fn newton_errors<const N: usize>(
    kin: &DhChain<f64, N>,
    target: &Matrix4<f64>,
    q0: &SVector<f64, N>,
    steps: usize,
) -> Vec<f64> {
    (0..=steps)
        .map(|k| {
            let options =
                IkOptions { method: IkMethod::Newton, max_iterations: k, tolerance: 0.0, ..IkOptions::default() };
            match kin.ik(target, q0, &options) {
                Err(IkError::NotConverged { best, .. }) => best.error,
                other => panic!("{other:?}"),
            }
        })
        .collect()
}

#[test]
fn newton_converges_quadratically_on_the_puma() {
    let kin = puma();
    let q = SVector::from([0.3, -0.5, 0.4, 0.6, 0.8, -0.2]);
    let target = kin.fk(&q);
    let q0 = q + SVector::from([1.0, -1.0, 1.0, -1.0, 1.0, -1.0]) * 0.05;
    let e = newton_errors(&kin, &target, &q0, 4);
    // e_{k+1} ≤ C e_k² with a modest C down to the rounding floor (measured: 0.073,
    // 1.5e-3, 7.5e-6, 3.4e-11, …), which a linear rate cannot keep up.
    for k in 0..4 {
        assert!(e[k + 1] <= 5.0 * e[k] * e[k] + 1e-14, "{e:?}");
    }
    assert!(e[4] < 1e-14, "{e:?}");
    let options = IkOptions { method: IkMethod::Newton, ..IkOptions::default() };
    let solution = kin.ik(&target, &q0, &options).unwrap();
    assert!(solution.iterations <= 5, "{solution:?}");
}

#[test]
fn newton_needs_a_square_task() {
    let options = IkOptions { task: Task::position(), method: IkMethod::Newton, ..IkOptions::default() };
    let r = puma().ik(&Matrix4::identity(), &SVector::zeros(), &options);
    assert_eq!(r, Err(IkError::NotSquare { rows: 3 }));
}

#[test]
fn newton_stops_at_a_singular_start_where_auto_does_not() {
    let kin = planar(PLANAR_2R);
    let target = kin.fk(&Vector2::new(0.4, 1.1));
    let start = Vector2::new(0.0, 0.0);
    let newton = IkOptions { task: Task::X | Task::Y, method: IkMethod::Newton, ..IkOptions::default() };
    assert!(matches!(kin.ik(&target, &start, &newton), Err(IkError::Singular { .. })));
    let auto = IkOptions::for_task(Task::X | Task::Y);
    let solution = kin.ik(&target, &start, &auto).unwrap();
    assert!(meets(&kin, &solution.q, &target, auto.task, 1e-9));
}

/// 10 m away from every robot (reach ≤ 2.3 m): an error carrying the best iterate.
#[test]
fn far_targets_are_errors() {
    let far = Matrix4::new_translation(&Vector3::new(10.0, 0.0, 0.0));
    fn check<const N: usize>(kin: &DhChain<f64, N>, task: Task, target: &Matrix4<f64>) {
        for restarts in [0, 2] {
            let r = kin.ik(target, &SVector::zeros(), &IkOptions { restarts, ..IkOptions::for_task(task) });
            match r {
                Err(IkError::Unreachable { best, .. } | IkError::NotConverged { best, .. }) => {
                    assert!(best.error > 7.0, "{best:?}");
                    assert!(within_limits(kin, &best.q));
                }
                other => panic!("{other:?}"),
            }
        }
    }
    check(&scara(), scara_task(), &far);
    check(&puma(), Task::full(), &far);
    check(&ur5(), Task::full(), &far);
    check(&panda(), Task::full(), &far);
    check(&planar(PLANAR_2R), Task::X | Task::Y, &far);
    check(&planar([1.0, 0.8, 0.5]), Task::X | Task::Y | Task::RZ, &far);
}

/// 10 m from a 2R arm that reaches 1 + 0.8 m: `Unreachable` before any step, with the
/// distance, the reach and the start as the best iterate.
#[test]
fn a_far_target_is_unreachable_at_once() {
    let far = Matrix4::new_translation(&Vector3::new(10.0, 0.0, 0.0));
    let kin = planar(PLANAR_2R);
    assert_eq!(kin.reach(), Some((Vector3::zeros(), 1.8)));
    let q0 = Vector2::new(0.3, 0.4);
    let e = kin.ik(&far, &q0, &IkOptions::for_task(Task::X | Task::Y)).unwrap_err();
    let IkError::Unreachable { best, steps, out_of_reach: Some(far_by), .. } = e else { panic!("{e:?}") };
    assert_eq!((steps, far_by.distance, far_by.reach), (0, 10.0, 1.8));
    let p = Vector2::new(0.3f64.cos() + 0.8 * 0.7f64.cos(), 0.3f64.sin() + 0.8 * 0.7f64.sin());
    assert_eq!((best.q, best.iterations), (q0, 0));
    assert!((best.error - (Vector2::new(10.0, 0.0) - p).norm()).abs() < 1e-12, "{best:?}");
    assert_eq!(e.to_string(), "the target is out of reach: 10 m from the base, and the arm reaches 1.8 m at most");
    assert_eq!(e.steps(), Some(0));
}

/// Only the task's position rows count: a 2R arm at x = 1.7 m with y = 5 m free, and a
/// target at 1.79 m in the plane, are solved; at 1.81 m it is out of reach.
#[test]
fn the_reach_test_reads_the_selected_rows_only() {
    let kin = planar(PLANAR_2R);
    let q0 = Vector2::new(0.3, 0.4);
    let at = |x: f64, y: f64| Matrix4::new_translation(&Vector3::new(x, y, 0.0));
    let x_only = IkOptions::for_task(Task::X);
    let solution = kin.ik(&at(1.7, 5.0), &q0, &x_only).unwrap();
    assert!((kin.fk(&solution.q)[(0, 3)] - 1.7).abs() < 1e-10);
    let plane = IkOptions::for_task(Task::X | Task::Y);
    let inside = kin.ik(&at(1.79, 0.0), &q0, &plane).unwrap();
    assert!(meets(&kin, &inside.q, &at(1.79, 0.0), plane.task, 1e-9));
    let outside = kin.ik(&at(1.81, 0.0), &q0, &plane).unwrap_err();
    assert!(matches!(outside, IkError::Unreachable { steps: 0, out_of_reach: Some(_), .. }), "{outside:?}");
    // Orientation only: the position is not a reason.
    let turn = IkOptions::for_task(Task::RZ);
    assert!(kin.ik(&at(10.0, 0.0), &q0, &turn).is_ok());
}

/// The reach of the SCARA: √(0.125² + 0.246²) + 0.225 + the stroke 0.2 m.
#[test]
fn the_reach_of_a_chain_counts_the_prismatic_stroke() {
    let (c, r) = scara::<f64>().reach().unwrap();
    assert_eq!(c, Vector3::zeros());
    assert!((r - ((0.125f64.powi(2) + 0.246f64.powi(2)).sqrt() + 0.225 + 0.2)).abs() < 1e-15, "{r}");
    let unlimited: DhChain<f64, 1> = chain(Convention::Standard, [Joint::prismatic(0.0, 0.0, 0.0, 0.0)]);
    assert_eq!(unlimited.reach(), None);
}

/// A target within the reach ball but off the SCARA's annulus (|q2| ≤ 145°: the tool
/// stays ≥ 0.142 m off axis 1): the solver runs, and the error says how many steps it
/// ran apart from the step of its best iterate.
#[test]
fn not_converged_reports_steps_run_and_the_best_step_apart() {
    let kin = scara::<f64>();
    let target = Matrix4::new_translation(&Vector3::new(0.05, 0.0, 0.2));
    let q0 = SVector::from([0.1, 0.5, 0.1, 0.0]);
    for restarts in [0, 3] {
        let options = IkOptions { max_iterations: 40, restarts, ..IkOptions::for_task(Task::position()) };
        let e = kin.ik(&target, &q0, &options).unwrap_err();
        let (best, steps) = match e {
            IkError::NotConverged { best, steps, .. }
            | IkError::Unreachable { best, steps, out_of_reach: None, .. } => (best, steps),
            other => panic!("{other:?}"),
        };
        assert!(best.iterations <= steps && steps <= 40 * (restarts + 1), "{e:?}");
        // 0.142 m − 0.05 m off axis 1, at least.
        assert!(best.error > 0.09, "{best:?}");
        if let IkError::NotConverged { .. } = e {
            assert_eq!(steps, 40 * (restarts + 1), "every start ran to max_iterations: {e:?}");
        }
        let text = e.to_string();
        assert!(text.contains(&format!("{steps} steps")), "{text}");
        assert!(text.contains(&format!("at step {})", best.iterations)), "{text}");
    }
}

#[test]
fn nan_and_non_rigid_targets_and_nan_starts_are_invalid() {
    let kin = puma();
    let mut target = kin.fk(&SVector::zeros());
    let q0 = SVector::zeros();
    let full = IkOptions::default();
    target[(1, 3)] = f64::NAN;
    assert_eq!(kin.ik(&target, &q0, &full), Err(IkError::InvalidTarget));
    target[(1, 3)] = 0.1;
    target[(0, 0)] = 2.0;
    assert_eq!(kin.ik(&target, &q0, &full), Err(IkError::InvalidTarget));
    // A position task ignores the rotation block.
    assert!(!matches!(kin.ik(&target, &q0, &IkOptions::for_task(Task::position())), Err(IkError::InvalidTarget)));
    let nan_start = SVector::from([0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(kin.ik(&kin.fk(&q0), &nan_start, &full), Err(IkError::InvalidStart));
}

#[test]
fn one_joint_and_odd_options_do_not_panic() {
    let kin = planar([1.0]);
    let target = kin.fk(&SVector::from([0.5]));
    let ok = kin.ik(&target, &SVector::from([0.0]), &IkOptions::for_task(Task::X | Task::Y)).unwrap();
    assert!((ok.q[0] - 0.5).abs() < 1e-9);
    let odd = IkOptions { damping: f64::NAN, tolerance: f64::NAN, max_iterations: 3, ..IkOptions::default() };
    assert!(kin.ik(&target, &SVector::from([0.0]), &odd).is_err());
    let empty = IkOptions::for_task(Task::new([false; 6]));
    assert_eq!(kin.ik(&target, &SVector::from([0.2]), &empty).unwrap().error, 0.0);
}

#[test]
fn f32_scara_reaches_1e_4() {
    let kin = scara::<f32>();
    for (u, v) in [([0.3, -0.5, 0.2, 0.7], [1.0, -1.0, 1.0, 1.0]), ([-0.8, 0.9, -0.6, -0.1], [-1.0, 1.0, 1.0, -1.0])] {
        let q = config(&kin, u);
        let target = kin.fk(&q);
        let q0 = q + SVector::from(v) * 0.2;
        let solution = kin.ik(&target, &q0, &IkOptions::for_task(scara_task())).unwrap();
        assert!(solution.error <= 1e-4, "{solution:?}");
        assert!(meets(&kin, &solution.q, &target, scara_task(), 1e-4));
        assert!(within_limits(&kin, &solution.q));
    }
}

#[test]
fn panda_converges_from_home_to_a_nearby_pose() {
    let kin = panda();
    let home = SVector::from([0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8]);
    let target = kin.fk(&SVector::from([0.4, 0.1, -0.3, -1.8, 0.2, 2.3, 0.5]));
    let solution = kin.ik(&target, &home, &IkOptions::default()).unwrap();
    assert!(meets(&kin, &solution.q, &target, Task::full(), 1e-9));
}

/// The PUMA case that made damped least squares crawl (2.5e-6 after 200 steps): the
/// target is 4e-4 from the elbow singularity, and the watchdog's Gauss–Newton trials
/// reach it from the start alone, by both damped methods.
#[test]
fn a_target_next_to_the_elbow_singularity_is_reached_without_restarts() {
    let kin = puma();
    let u = [0.0, -0.40190542524016565, 0.5777524232517024, 0.30443526137030447, 0.3126303648415643, 0.0];
    let v = [0.7966679441155152, 0.5019414722219352, 0.0, 0.0, 0.0, -0.20501865876322906];
    let q = config(&kin, u);
    assert!(kin.is_singular(&q, 1e-3));
    let target = kin.fk(&q);
    let q0 = q + SVector::from(v) * 0.2;
    for method in [IkMethod::Auto, IkMethod::DampedLeastSquares] {
        let options = IkOptions { method, ..IkOptions::default() };
        let solution = kin.ik(&target, &q0, &options).unwrap_or_else(|e| panic!("{method:?}: {e}"));
        assert!(meets(&kin, &solution.q, &target, Task::full(), 1e-9), "{method:?}: {solution:?}");
    }
}

/// A UR5 case whose iterate runs into q4 = 2π (the limit): turned to q4 − 2π, the same
/// pose, it goes on to the target instead of stopping at the limit.
#[test]
fn a_revolute_joint_at_its_limit_turns_by_two_pi() {
    let kin = ur5();
    let q = SVector::from([0.0, 0.30880335280875604, 3.2665839597996387, 4.556782024354015, 1.899124170660866, 0.0]);
    let q0 = SVector::from([-0.13647, 0.16858, 3.10703, 4.46943, 1.89912, 0.17093]);
    let target = kin.fk(&q);
    let solution = kin.ik(&target, &q0, &IkOptions::default()).unwrap();
    assert!(meets(&kin, &solution.q, &target, Task::full(), 1e-9), "{solution:?}");
    assert!(within_limits(&kin, &solution.q));
}

/// u ∈ [−1, 1)^N from a fixed sequence.
fn uniform<const N: usize>(rng: &mut SplitMix64) -> [f64; N] {
    core::array::from_fn(|_| rng.uniform(-1.0, 1.0))
}

/// From one fixed home, a single start misses some random targets (local minima of
/// ‖S e‖, other branches of the solution), and restarts reach all of them; where the
/// single start converges, restarts change nothing.
fn restarts_reach_what_one_start_misses<const N: usize>(kin: &DhChain<f64, N>, home: [f64; N]) {
    let home = config(kin, home);
    let mut rng = SplitMix64::new(7);
    let mut missed = 0;
    for case in 0..40 {
        let target = kin.fk(&config(kin, uniform(&mut rng)));
        let single = kin.ik(&target, &home, &IkOptions::default());
        let options = IkOptions { restarts: 8, ..IkOptions::default() };
        let solution = kin.ik(&target, &home, &options).unwrap_or_else(|e| panic!("case {case}: {e}"));
        assert!(meets(kin, &solution.q, &target, Task::full(), 1e-9), "case {case}: {solution:?}");
        assert!(within_limits(kin, &solution.q));
        match single {
            Ok(s) => assert_eq!(s, solution, "case {case}"),
            Err(_) => missed += 1,
        }
    }
    assert!(missed > 0);
}

#[test]
fn ur5_restarts_reach_what_one_start_misses() {
    restarts_reach_what_one_start_misses(&ur5(), [0.1, -0.3, 0.4, 0.2, 0.5, -0.1]);
}

#[test]
fn panda_restarts_reach_what_one_start_misses() {
    restarts_reach_what_one_start_misses(&panda(), [0.1, -0.3, 0.4, 0.2, 0.5, -0.1, 0.3]);
}
