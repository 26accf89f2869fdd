//! The robot zoo (`robots/*.toml`) against poses and torques known independently of
//! this crate: figures published by Corke (Robotics, Vision and Control), Universal
//! Robots, Franka and KUKA, and closed forms worked by hand (the lecture's SCARA, planar
//! arms). Also checks that the loader turned the files' mm/deg into SI.

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, FRAC_PI_4, PI};

use denavit::nalgebra::{Matrix4, SVector};
use denavit::{Convention, DhChain, DhTable, Dynamics, JointKind, Kinematics, TableWarning};

/// The absolute path of a file of the zoo.
macro_rules! robot_file {
    ($file:literal) => {
        concat!(env!("CARGO_MANIFEST_DIR"), "/robots/", $file)
    };
}

/// Every file of the zoo with its number of joints.
const ZOO: [(&str, usize); 9] = [
    (robot_file!("iiwa7.toml"), 7),
    (robot_file!("panda.toml"), 7),
    (robot_file!("planar2r.toml"), 2),
    (robot_file!("planar3r.toml"), 3),
    (robot_file!("puma560.toml"), 6),
    (robot_file!("scara.toml"), 4),
    (robot_file!("so100.toml"), 5),
    (robot_file!("stanford.toml"), 6),
    (robot_file!("ur5.toml"), 6),
];

fn load(path: &str) -> DhTable {
    DhTable::from_path(path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn chain<const N: usize>(table: &DhTable) -> DhChain<f64, N> {
    DhChain::<f64, N>::from_table(table).unwrap_or_else(|e| panic!("{}: {e}", table.name))
}

fn max_abs_diff(a: &Matrix4<f64>, b: &Matrix4<f64>) -> f64 {
    (a - b).abs().max()
}

/// Asserts K(q) of `robot` equals `want` entry by entry within `tol`.
fn assert_pose<const N: usize>(robot: &DhChain<f64, N>, q: [f64; N], want: &Matrix4<f64>, tol: f64) {
    let got = robot.fk(&SVector::from(q));
    let err = max_abs_diff(&got, want);
    assert!(err <= tol, "q = {q:?}: K(q) =\n{got}\nexpected\n{want}\n(max error {err:e})");
}

/// Asserts the translation of K(q) of `robot` equals `want` within `tol`.
fn assert_position<const N: usize>(robot: &DhChain<f64, N>, q: [f64; N], want: [f64; 3], tol: f64) {
    let t = robot.fk(&SVector::from(q));
    let got = [t[(0, 3)], t[(1, 3)], t[(2, 3)]];
    let err = got.iter().zip(want).fold(0.0_f64, |e, (g, w)| e.max((g - w).abs()));
    assert!(err <= tol, "q = {q:?}: position {got:?}, expected {want:?} (max error {err:e})");
}

/// A pose from its rotation (rows) and translation.
fn pose(r: [[f64; 3]; 3], p: [f64; 3]) -> Matrix4<f64> {
    Matrix4::new(
        r[0][0], r[0][1], r[0][2], p[0], //
        r[1][0], r[1][1], r[1][2], p[1], //
        r[2][0], r[2][1], r[2][2], p[2], //
        0.0, 0.0, 0.0, 1.0,
    )
}

/// Rot(z, φ) with translation p.
fn rot_z(phi: f64, p: [f64; 3]) -> Matrix4<f64> {
    let (s, c) = phi.sin_cos();
    pose([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]], p)
}

fn assert_close(got: f64, want: f64, tol: f64, what: &str) {
    assert!((got - want).abs() <= tol, "{what}: {got}, expected {want}");
}

fn assert_close_all(got: &[f64], want: &[f64], tol: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert_close(*g, *w, tol, &format!("{what}[{i}]"));
    }
}

#[test]
fn every_file_of_the_zoo_is_listed_here() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/robots");
    let mut found: Vec<String> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| p.display().to_string())
        .collect();
    found.sort();
    let listed: Vec<String> = ZOO.iter().map(|(p, _)| (*p).to_owned()).collect();
    assert_eq!(found, listed);
}

#[test]
fn every_file_loads_validates_and_has_dynamics_and_a_source() {
    for (path, dof) in ZOO {
        let table = load(path);
        assert_eq!(table.validate(), Ok(()), "{path}");
        assert_eq!(table.dof(), dof, "{path}");
        assert!(table.has_dynamics(), "{path}: inertial parameters for every link");
        assert!(!table.source.is_empty(), "{path}: `source` names where the numbers come from");
        assert!(!table.name.is_empty(), "{path}: name");
    }
}

#[test]
fn only_corkes_classic_models_break_the_triangle_inequality_or_have_massless_inertia() {
    let warnings = |path: &str| {
        let table = load(path);
        table.warnings().collect::<Vec<_>>()
    };
    let tri = |joint| TableWarning::TriangleInequality { joint };
    // PUMA 560 link 1 [0, 0.35, 0] (massless too) and link 3 [0.066, 0.086, 0.0125];
    // Stanford link 5 [0.003, 0.0004, 0]: Corke's published values.
    let massless = TableWarning::MasslessWithInertia { joint: 0 };
    assert_eq!(warnings(robot_file!("puma560.toml")), vec![tri(0), massless, tri(2)]);
    assert_eq!(warnings(robot_file!("stanford.toml")), vec![tri(4)]);
    for path in [
        robot_file!("scara.toml"),
        robot_file!("ur5.toml"),
        robot_file!("panda.toml"),
        robot_file!("iiwa7.toml"),
        robot_file!("planar2r.toml"),
        robot_file!("planar3r.toml"),
        robot_file!("so100.toml"),
    ] {
        assert_eq!(warnings(path), vec![], "{path}");
    }
}

// --- SCARA (lecture II, §4) ---------------------------------------------------------

/// The lecture's closed form K(q) of the KUKA SCARA, in metres:
/// `[c124 −s124 0 a1 c1 + a2 c12; s124 c124 0 a1 s1 + a2 s12; 0 0 1 d1 + q3]`.
fn scara_lecture_k(q: [f64; 4]) -> Matrix4<f64> {
    let (d1, a1, a2) = (0.246, 0.125, 0.225);
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    rot_z(q[0] + q[1] + q[3], [a1 * c1 + a2 * c12, a1 * s1 + a2 * s12, d1 + q[2]])
}

#[test]
fn scara_matches_the_lectures_closed_form() {
    let robot = chain::<4>(&load(robot_file!("scara.toml")));
    for q in [[0.0, 0.0, 0.0, 0.0], [0.3, -0.7, -0.05, 1.1], [-2.9, 2.5, -0.2, -6.0], [FRAC_PI_2, FRAC_PI_2, -0.1, PI]]
    {
        assert_pose(&robot, q, &scara_lecture_k(q), 1e-12);
    }
}

#[test]
fn scara_millimetres_and_degrees_are_loaded_as_si() {
    let table = load(robot_file!("scara.toml"));
    let j = &table.joints;
    assert_close_all(&[j[0].d, j[0].a, j[1].a], &[0.246, 0.125, 0.225], 1e-12, "d1, a1, a2 in m");
    assert_eq!(j[2].kind, JointKind::Prismatic);
    let limits = |i: usize| j[i].limits.unwrap_or_else(|| panic!("joint {}: limits", i + 1));
    assert_close_all(&limits(0), &[(-170f64).to_radians(), 170f64.to_radians()], 1e-12, "q1 limits in rad");
    assert_close_all(&limits(1), &[(-145f64).to_radians(), 145f64.to_radians()], 1e-12, "q2 limits in rad");
    assert_close_all(&limits(2), &[-0.2, 0.0], 1e-12, "q3 (prismatic) limits in m");
    let inertial = |i: usize| j[i].inertial.unwrap_or_else(|| panic!("joint {}: inertial", i + 1));
    assert_close_all(inertial(0).com.as_slice(), &[-0.0625, 0.0, 0.0], 1e-12, "link 1 COM in m");
    assert_close_all(inertial(2).com.as_slice(), &[0.0, 0.0, 0.2], 1e-12, "link 3 COM in m");
    // Mass (kg) and inertia (kg·m²) are never scaled by `units`.
    assert_close(inertial(0).mass, 4.0, 0.0, "link 1 mass");
    let inertia = [0.0054667, 0.0161417, 0.0173417, 0.0, 0.0, 0.0];
    assert_close_all(&inertial(0).inertia_entries(), &inertia, 0.0, "link 1 inertia");
}

#[test]
fn degree_twists_and_the_panda_flange_are_loaded_as_si() {
    let puma = load(robot_file!("puma560.toml"));
    let alphas: Vec<f64> = puma.joints.iter().map(|j| j.alpha).collect();
    assert_close_all(&alphas, &[FRAC_PI_2, 0.0, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, 0.0], 1e-15, "PUMA α in rad");
    let q2 = puma.joints[1].limits.unwrap_or_else(|| panic!("PUMA q2: limits"));
    assert_close_all(&q2, &[(-45f64).to_radians(), 225f64.to_radians()], 1e-12, "PUMA q2 limits in rad");
    let stanford = load(robot_file!("stanford.toml"));
    assert_eq!(stanford.joints[2].kind, JointKind::Prismatic);
    assert_close(stanford.joints[2].theta, -FRAC_PI_2, 1e-15, "Stanford θ3 offset in rad");
    let panda = load(robot_file!("panda.toml"));
    let tool = panda.tool.unwrap_or_else(|| panic!("Panda: the flange is the tool transform"));
    assert_close_all(&tool.xyz, &[0.0, 0.0, 0.107], 0.0, "Panda flange");
    assert_close_all(&tool.rpy, &[0.0; 3], 0.0, "Panda flange");
    assert_eq!(panda.base, None);
}

// --- SO-ARM100 (TheRobotStudio, Simulation/SO100/so100.urdf) -----------------------------

/// K(q) of the SO-100 URDF's chain base → gripper multiplied out from its joints'
/// `origin` (xyz, rpy: R = Rz(yaw) Ry(pitch) Rx(roll)) and `axis`, with its 1.57079 read
/// as π/2, as `robots/so100.toml` says.
fn so100_urdf_k(q: [f64; 5]) -> Matrix4<f64> {
    use denavit::nalgebra::{Rotation3, Translation3, Unit, Vector3};
    let joints: [([f64; 3], [f64; 3], [f64; 3]); 5] = [
        ([0.0, -0.0452, 0.0165], [FRAC_PI_2, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.1025, 0.0306], [-1.8, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.0, 0.11257, 0.028], [FRAC_PI_2, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.0, 0.0052, 0.1349], [-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.0, -0.0601, 0.0], [0.0, FRAC_PI_2, 0.0], [0.0, 1.0, 0.0]),
    ];
    let mut k = Matrix4::identity();
    for ((xyz, [r, p, y], axis), qi) in joints.into_iter().zip(q) {
        let origin = Translation3::from(Vector3::from(xyz)).to_homogeneous() * Rotation3::from_euler_angles(r, p, y).to_homogeneous();
        k = k * origin * Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::from(axis)), qi).to_homogeneous();
    }
    k
}

#[test]
fn so100_is_its_urdf_chain_multiplied_out() {
    let robot = chain::<5>(&load(robot_file!("so100.toml")));
    for q in [[0.0; 5], [0.5, 1.2, -1.0, 0.3, -0.7], [-1.9, 3.4, -3.1, -2.4, 3.0], [FRAC_PI_4, FRAC_PI_2, -FRAC_PI_2, 1.1, PI]] {
        assert_pose(&robot, q, &so100_urdf_k(q), 1e-12);
    }
    // At q = 0 the gripper's origin (on the roll axis) is 0.1466 m in front of the base
    // (−y) and 0.1363 m up.
    assert_position(&robot, [0.0; 5], [0.0, -0.146_630, 0.136_272], 1e-6);
}

// --- PUMA 560 (Corke, mdl_puma560) ----------------------------------------------------

#[test]
fn puma560_at_qz_is_the_l_pose() {
    let robot = chain::<6>(&load(robot_file!("puma560.toml")));
    // qz = 0: upper arm along x0 (a2), elbow offset a3 along x0, shoulder offset d3
    // along −y0, forearm d4 up; every frame aligned with frame 0. Corke (RVC) prints
    // the translation as (0.4521, −0.1500, 0.4318).
    let want = pose([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], [0.4318 + 0.0203, -0.15005, 0.4318]);
    assert_pose(&robot, [0.0; 6], &want, 1e-12);
}

#[test]
fn puma560_at_qn_matches_corkes_printed_pose() {
    let robot = chain::<6>(&load(robot_file!("puma560.toml")));
    // Corke, Robotics, Vision and Control: p560.fkine(qn), qn = [0, π/4, π, 0, π/4, 0],
    // printed to four decimals.
    let want = pose([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]], [0.5963, -0.1501, -0.0144]);
    assert_pose(&robot, [0.0, FRAC_PI_4, PI, 0.0, FRAC_PI_4, 0.0], &want, 1e-4);
}

/// The `#[robot]`-generated PUMA 560, checked against the same published values as the
/// runtime.
#[denavit::robot(file = "robots/puma560.toml")]
struct Puma560;

/// Corke's configurations qz = 0 and qn = [0, π/4, π, 0, π/4, 0].
const QZ: [f64; 6] = [0.0; 6];
const QN: [f64; 6] = [0.0, FRAC_PI_4, PI, 0.0, FRAC_PI_4, 0.0];

/// The motor (armature) inertia G_i² Jm_i of Corke's model, which the toolbox adds to
/// the diagonal of `inertia(q)` and to τ, and the table format leaves out: gear ratios
/// G and motor inertias Jm of `mdl_puma560.m` / robotics-toolbox-python `Puma560.py`.
fn puma560_armature() -> [f64; 6] {
    let g = [-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686];
    let jm = [200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6];
    std::array::from_fn(|i| g[i] * g[i] * jm[i])
}

fn row_major<const N: usize>(m: &denavit::nalgebra::SMatrix<f64, N, N>) -> Vec<f64> {
    m.transpose().iter().copied().collect()
}

/// D, C, G and τ of `robot` against figures published by Corke, printed to four
/// decimals, to within their rounding (half a unit of the fourth decimal; Corke's own
/// tests accept 1.5e-4):
/// - `gravload(qz)` and `gravload(qs)`, qs = [0, 0, −π/2, 0, 0, 0]: Robotics, Vision and
///   Control;
/// - `gravload(qn)`, `inertia(qn)`, `coriolis(qn, [1, 2, 3, 1, 2, 3])` and
///   `rne(qn, 0, 1)`: robotics-toolbox-python, `tests/test_DHRobot.py` (`test_gravload`,
///   `test_inertia`, `test_coriolis`, `test_rne`), whose model differs only by d1 =
///   0.672 m (a shift along joint axis 1, which changes none of them). Its `inertia`
///   and `rne` include the armature G² Jm ([`puma560_armature`]), added here to D and τ.
fn assert_corkes_published_dynamics(robot: &impl Dynamics<f64, 6>, what: &str) {
    let tol = 5e-5;
    let g = |q: [f64; 6]| robot.gravity(&SVector::from(q));
    assert_close_all(g(QZ).as_slice(), &[0.0, 37.4837, 0.2489, 0.0, 0.0, 0.0], tol, &format!("{what} G(qz)"));
    let qs = [0.0, 0.0, -FRAC_PI_2, 0.0, 0.0, 0.0];
    assert_close_all(g(qs).as_slice(), &[0.0, 46.0069, 8.7722, 0.0, 0.0283, 0.0], tol, &format!("{what} G(qs)"));
    assert_close_all(g(QN).as_slice(), &[0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0], tol, &format!("{what} G(qn)"));

    let q = SVector::from(QN);
    let armature = puma560_armature();
    let d = robot.mass_matrix(&q) + denavit::nalgebra::SMatrix::<f64, 6, 6>::from_diagonal(&SVector::from(armature));
    #[rustfmt::skip]
    let inertia_qn = [
        3.6594, -0.4044, 0.1006, -0.0025, 0.0000, -0.0000,
        -0.4044, 4.4137, 0.3509, 0.0000, 0.0024, 0.0000,
        0.1006, 0.3509, 0.9378, 0.0000, 0.0015, 0.0000,
        -0.0025, 0.0000, 0.0000, 0.1925, 0.0000, 0.0000,
        0.0000, 0.0024, 0.0015, 0.0000, 0.1713, 0.0000,
        -0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.1941,
    ];
    assert_close_all(&row_major(&d), &inertia_qn, tol, &format!("{what} D(qn) + diag(G² Jm)"));

    let qd = SVector::from([1.0, 2.0, 3.0, 1.0, 2.0, 3.0]);
    #[rustfmt::skip]
    let coriolis_qn = [
        -0.1735, -2.0494, -0.1178, -0.0002, -0.0045, 0.0001,
        0.6274, 1.1572, 1.9287, -0.0015, -0.0003, -0.0000,
        -0.3608, -0.7734, -0.0018, -0.0009, -0.0064, -0.0000,
        0.0011, 0.0005, -0.0001, 0.0002, 0.0002, -0.0001,
        -0.0002, 0.0028, 0.0046, -0.0002, -0.0000, -0.0000,
        0.0001, 0.0000, 0.0000, 0.0000, 0.0000, 0.0,
    ];
    assert_close_all(&row_major(&robot.coriolis(&q, &qd)), &coriolis_qn, tol, &format!("{what} C(qn, q̇)"));

    let (zero, ones) = (SVector::zeros(), SVector::repeat(1.0));
    let tau = robot.inverse_dynamics(&q, &zero, &ones) + SVector::from(armature);
    let rne = [3.35311, 36.0025, 7.42596, 0.190043, 0.203441, 0.194133];
    assert_close_all(tau.as_slice(), &rne, tol, &format!("{what} τ(qn, 0, 1) + G² Jm"));
}

#[test]
fn puma560_dynamics_match_corkes_published_values() {
    let table = load(robot_file!("puma560.toml"));
    assert_eq!(table.joints[0].inertial.map(|i| i.mass), Some(0.0), "m1 = 0 as published");
    assert_corkes_published_dynamics(&chain::<6>(&table), "runtime");
    assert_corkes_published_dynamics(&Puma560, "generated");
    assert_eq!(Puma560::table(), table);
}

// --- Stanford arm (Corke, mdl_stanford) ----------------------------------------------

#[test]
fn stanford_arm_points_its_boom_up_at_zero_angles() {
    let robot = chain::<6>(&load(robot_file!("stanford.toml")));
    // q = 0 but the boom extended by q3: shoulder at d1 = 0.412 on the base axis,
    // offset d2 = 0.154 along y0, boom and wrist vertical, tool d6 = 0.263 beyond the
    // wrist; θ3 = −90° turns the boom's frames by −90° about z.
    for (q1, q3) in [(0.0, 0.5), (0.0, 1.2), (FRAC_PI_2, 0.5)] {
        let (s, c) = q1.sin_cos();
        let want = rot_z(q1 - FRAC_PI_2, [-0.154 * s, 0.154 * c, 0.412 + q3 + 0.263]);
        assert_pose(&robot, [q1, 0.0, q3, 0.0, 0.0, 0.0], &want, 1e-12);
    }
}

// --- UR5 ------------------------------------------------------------------------------

#[test]
fn ur5_zero_pose_is_the_stretched_arm_of_urs_dh_figure() {
    let robot = chain::<6>(&load(robot_file!("ur5.toml")));
    // q = 0: both arms along x0 (a2 + a3), wrist offsets d4 + d6 along −y0, d1 − d5
    // in z; the flange's z axis points along −y0.
    let want = pose(
        [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]],
        [-0.425 - 0.39225, -(0.10915 + 0.0823), 0.089159 - 0.09465],
    );
    assert_pose(&robot, [0.0; 6], &want, 1e-12);
}

#[test]
fn ur5_upright_pose_stacks_the_arm_vertically() {
    let robot = chain::<6>(&load(robot_file!("ur5.toml")));
    // Shoulder and wrist 1 at −90°: upper arm, forearm and wrist 2 stacked up the base
    // axis, the flange at height d1 + |a2| + |a3| + d5.
    let q = [0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0];
    assert_position(&robot, q, [0.0, -(0.10915 + 0.0823), 0.089159 + 0.425 + 0.39225 + 0.09465], 1e-12);
}

// --- Franka Emika Panda ---------------------------------------------------------------

#[test]
fn panda_zero_pose_puts_the_flange_at_0_088_0_0_926_pointing_down() {
    let table = load(robot_file!("panda.toml"));
    assert_eq!(table.convention, Convention::Modified);
    let robot = chain::<7>(&table);
    // q = 0: d1 + d3 + d5 = 1.033 m straight up; the elbow offsets a4 = 0.0825 and
    // a5 = −0.0825 cancel along x0, a7 = 0.088 remains; the last twist turns the flange
    // down, so its 0.107 m offset goes down: z = 1.033 − 0.107.
    let want = pose([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], [0.088, 0.0, 0.926]);
    assert_pose(&robot, [0.0; 7], &want, 1e-12);
}

#[test]
fn panda_ready_pose_matches_frankas_tcp() {
    let robot = chain::<7>(&load(robot_file!("panda.toml")));
    // Franka's "ready" pose q = [0, −π/4, 0, −3π/4, 0, π/2, π/4]: libfranka reports the
    // Franka Hand's TCP at about (0.307, 0, 0.487) m, the flange pointing down and the
    // TCP 0.1034 m beyond the flange: the flange is 0.1034 m above it.
    let q = [0.0, -FRAC_PI_4, 0.0, -3.0 * FRAC_PI_4, 0.0, FRAC_PI_2, FRAC_PI_4];
    let r = [[FRAC_1_SQRT_2, -FRAC_1_SQRT_2, 0.0], [-FRAC_1_SQRT_2, -FRAC_1_SQRT_2, 0.0], [0.0, 0.0, -1.0]];
    assert_pose(&robot, q, &pose(r, [0.307, 0.0, 0.487 + 0.1034]), 1e-3);
}

// --- KUKA LBR iiwa 7 R800 -------------------------------------------------------------

#[test]
fn iiwa7_zero_pose_is_straight_up() {
    let robot = chain::<7>(&load(robot_file!("iiwa7.toml")));
    // KUKA's dimensions: 340 + 400 + 400 + 126 mm, every frame aligned with the base.
    let want = pose([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], [0.0, 0.0, 1.266]);
    assert_pose(&robot, [0.0; 7], &want, 1e-12);
}

#[test]
fn iiwa7_a2_at_90_degrees_lays_the_arm_along_x() {
    let robot = chain::<7>(&load(robot_file!("iiwa7.toml")));
    // A2 turns about +y (the URDF axis): everything above the shoulder, 0.926 m, swings
    // from +z to +x; the flange frame is Rot(y, 90°).
    let want = pose([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]], [0.926, 0.0, 0.34]);
    assert_pose(&robot, [0.0, FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0], &want, 1e-12);
}

// --- Planar arms ------------------------------------------------------------------------

/// K(q) of a planar arm by hand: Rot(z, Σq) with p = Σ_i a_i (cos, sin)(q_1 + … + q_i).
fn planar_k(a: &[f64], q: &[f64]) -> Matrix4<f64> {
    let (mut phi, mut x, mut y) = (0.0, 0.0, 0.0);
    for (ai, qi) in a.iter().zip(q) {
        phi += qi;
        x += ai * phi.cos();
        y += ai * phi.sin();
    }
    rot_z(phi, [x, y, 0.0])
}

#[test]
fn planar_arms_match_the_hand_formula() {
    let two = chain::<2>(&load(robot_file!("planar2r.toml")));
    let three = chain::<3>(&load(robot_file!("planar3r.toml")));
    for q in [[0.0, 0.0, 0.0], [0.4, -1.1, 0.7], [PI, FRAC_PI_2, -2.0], [-2.5, 3.0, 1.0]] {
        assert_pose(&two, [q[0], q[1]], &planar_k(&[1.0, 0.8], &q[..2]), 1e-12);
        assert_pose(&three, q, &planar_k(&[1.0, 0.8, 0.5], &q), 1e-12);
    }
}

#[test]
fn planar2r_gravity_is_the_vertical_plane_formula() {
    let robot = chain::<2>(&load(robot_file!("planar2r.toml")));
    // Gravity −9.81 along y0, rods with COM mid-link (lc_i = a_i/2):
    // G1 = g (m1 lc1 c1 + m2 (a1 c1 + lc2 c12)), G2 = g m2 lc2 c12.
    let (g, m1, m2, a1, lc1, lc2) = (9.81, 2.0, 1.6, 1.0, 0.5, 0.4);
    for q in [[0.0, 0.0], [0.4, -1.1], [FRAC_PI_2, 0.0], [-2.5, 3.0]] {
        let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
        let want = [g * (m1 * lc1 * c1 + m2 * (a1 * c1 + lc2 * c12)), g * m2 * lc2 * c12];
        let got = robot.gravity(&SVector::from(q));
        assert_close_all(got.as_slice(), &want, 1e-9, &format!("G({q:?})"));
    }
}
