//! Extreme but valid tables: one joint, sixteen joints ([`denavit::table::MAX_JOINTS`]),
//! only prismatic joints, only parallel axes (a planar 6R), and joint angles of ±1e3 rad.
//! Each expands (so it passed the expansion-time self-check) and agrees with its runtime
//! twin `X::chain()`: K, J, D, C, G, τ, q̈ and the derivatives ∂τ/∂q, ∂τ/∂q̇, ∂q̈/∂q, ∂q̈/∂q̇,
//! D⁻¹ at random states and at |q_i| ≈ 1e3 rad.

mod common;

use common::{central, config, five_point, rel_error};
use denavit::nalgebra::SVector;
use denavit::{DhChain, Dynamics, DynamicsDerivatives, Kinematics, SplitMix64};

/// Random states per table.
const SAMPLES: usize = 30;

/// Kinematics of `robot` against the runtime at q: relative error ≤ `tol` (of 1 + |value|).
fn kinematics_agree<const N: usize>(robot: &impl Kinematics<f64, N>, runtime: &DhChain<f64, N>, q: &SVector<f64, N>, tol: f64) {
    let at = q.transpose();
    let e = rel_error(&robot.fk(q), &runtime.fk(q));
    assert!(e <= tol, "fk: {e:e} at {at}");
    let e = rel_error(&robot.jacobian(q), &runtime.jacobian(q));
    assert!(e <= tol, "jacobian: {e:e} at {at}");
    for (i, (a, b)) in robot.frames(q).iter().zip(runtime.frames(q).iter()).enumerate() {
        let e = rel_error(a, b);
        assert!(e <= tol, "frames[{i}]: {e:e} at {at}");
    }
}

/// Kinematics, dynamics and their derivatives of `robot` against the runtime at (q, q̇, q̈).
fn dynamics_agree<const N: usize>(
    robot: &impl DynamicsDerivatives<f64, N>,
    runtime: &DhChain<f64, N>,
    [q, qd, qdd]: [SVector<f64, N>; 3],
    tol: f64,
) {
    kinematics_agree(robot, runtime, &q, tol);
    let at = q.transpose();
    let check = |what: &str, e: f64| assert!(e <= tol, "{what}: {e:e} at {at}");
    check("mass_matrix", rel_error(&robot.mass_matrix(&q), &runtime.mass_matrix(&q)));
    check("coriolis", rel_error(&robot.coriolis(&q, &qd), &runtime.coriolis(&q, &qd)));
    check("gravity", rel_error(&robot.gravity(&q), &runtime.gravity(&q)));
    let tau = runtime.inverse_dynamics(&q, &qd, &qdd);
    check("inverse_dynamics", rel_error(&robot.inverse_dynamics(&q, &qd, &qdd), &tau));
    let fd = robot.try_forward_dynamics(&q, &qd, &tau).unwrap_or_else(|e| panic!("forward_dynamics: {e} at {at}"));
    let fd_rt = runtime.try_forward_dynamics(&q, &qd, &tau).unwrap_or_else(|e| panic!("runtime forward_dynamics: {e} at {at}"));
    check("forward_dynamics", rel_error(&fd, &fd_rt));
    let ((gq, gqd), (rq, rqd)) = (robot.inverse_dynamics_derivatives(&q, &qd, &qdd), runtime.inverse_dynamics_derivatives(&q, &qd, &qdd));
    check("∂τ/∂q", rel_error(&gq, &rq));
    check("∂τ/∂q̇", rel_error(&gqd, &rqd));
    let generated = robot.try_forward_dynamics_derivatives(&q, &qd, &tau).unwrap_or_else(|e| panic!("forward_dynamics_derivatives: {e} at {at}"));
    let rt = runtime.try_forward_dynamics_derivatives(&q, &qd, &tau).unwrap_or_else(|e| panic!("runtime forward_dynamics_derivatives: {e} at {at}"));
    check("∂q̈/∂q", rel_error(&generated.0, &rt.0));
    check("∂q̈/∂q̇", rel_error(&generated.1, &rt.1));
    check("D⁻¹", rel_error(&generated.2, &rt.2));
}

/// Random states: q within the limits (revolute without limits in [−π, π]), q̇, q̈ in
/// [−2, 2]; then the same with every revolute q_i moved by ±1e3 rad (alternating).
fn states<const N: usize>(runtime: &DhChain<f64, N>, seed: u64) -> Vec<[SVector<f64, N>; 3]> {
    let mut rng = SplitMix64::new(seed);
    let mut out: Vec<_> = (0..SAMPLES)
        .map(|_| {
            let q = config(&mut rng, runtime);
            let [qd, qdd] = [0, 1].map(|_| SVector::from_fn(|_, _| rng.uniform(-2.0, 2.0)));
            [q, qd, qdd]
        })
        .collect();
    let far: Vec<_> = out.iter().map(|&[q, qd, qdd]| [far_angles(runtime, q), qd, qdd]).collect();
    out.extend(far);
    out
}

/// q with revolute q_i + 1e3 rad (even i) or − 1e3 rad (odd i).
fn far_angles<const N: usize>(runtime: &DhChain<f64, N>, q: SVector<f64, N>) -> SVector<f64, N> {
    SVector::from_fn(|i, _| match runtime.joints[i].kind {
        denavit::JointKind::Revolute => q[i] + if i % 2 == 0 { 1e3 } else { -1e3 },
        denavit::JointKind::Prismatic => q[i],
    })
}

/// One joint: a pendulum with a base and a tool.
#[denavit::robot(
    base = { xyz = [0, 0, 1], rpy = [pi/2, 0, 0] },
    tool = { xyz = [0, 0, 0.05] },
    revolute( q, 0.1, 0.5, pi/2, mass = 1.5, com = [-0.25, 0, 0], inertia = [1e-3, 0.03, 0.03, 0, 0, 0] ),
)]
struct OneJoint;

/// One prismatic joint: a lift along gravity.
#[denavit::robot(
    prismatic( 0, z, 0, 0, mass = 4.0, com = [0, 0, -0.1], inertia = [0.02, 0.02, 0.01, 0, 0, 0], limits = [0, 1] ),
)]
struct OneSlider;

#[test]
fn one_joint_tables_agree_with_the_runtime() {
    for s in states(&OneJoint::chain(), 61) {
        dynamics_agree(&OneJoint, &OneJoint::chain(), s, 1e-12);
    }
    for s in states(&OneSlider::chain(), 62) {
        dynamics_agree(&OneSlider, &OneSlider::chain(), s, 1e-12);
    }
    // The slider: D = m, G = m g, whatever q.
    let q = SVector::<f64, 1>::from([0.4]);
    assert!((OneSlider.mass_matrix(&q)[(0, 0)] - 4.0).abs() < 1e-15);
    assert!((OneSlider.gravity(&q)[0] - 4.0 * 9.81).abs() < 1e-12);
}

/// Only prismatic joints: a gantry (x, y, z) with a tilted third axis and a turned base.
#[denavit::robot(
    base = { rpy = [0, 0, 30deg] },
    //         θ       d   a    α
    prismatic( 0,      x,  0,   -pi/2, mass = 20,  com = [0, 0.1, -0.2], inertia = [1, 1, 0.5, 0, 0, 0],  limits = [0, 2] ),
    prismatic( -pi/2,  y,  0.1, -pi/2, mass = 8,   com = [0, 0, -0.1],   inertia = [0.2, 0.2, 0.1, 0, 0, 0], limits = [-1, 1] ),
    prismatic( 0,      z,  0,   20deg, mass = 2.5, com = [0.01, 0, 0],   inertia = [0.05, 0.04, 0.02, 0, 0, 0.001], limits = [0, 0.5] ),
)]
struct Gantry;

#[test]
fn an_all_prismatic_table_agrees_with_the_runtime() {
    let runtime = Gantry::chain();
    for s in states(&runtime, 63) {
        dynamics_agree(&Gantry, &runtime, s, 1e-12);
    }
    // Translations only: D is constant and C = 0.
    let (q0, q1) = (SVector::<f64, 3>::from([0.1, -0.2, 0.3]), SVector::<f64, 3>::from([1.5, 0.7, 0.05]));
    assert!((Gantry.mass_matrix(&q0) - Gantry.mass_matrix(&q1)).amax() < 1e-12);
    assert!(Gantry.coriolis(&q1, &SVector::from([0.3, -1.0, 2.0])).amax() < 1e-12);
}

/// Only parallel axes: a planar 6R in a vertical plane (gravity −y), every twist 0.
#[denavit::robot(
    gravity = [0, -9.81, 0],
    //        θ   d  a     α
    revolute( q1, 0, 0.5,  0, mass = 3.0, com = [-0.25, 0, 0],  inertia = [0.001, 0.06, 0.06, 0, 0, 0] ),
    revolute( q2, 0, 0.4,  0, mass = 2.5, com = [-0.2, 0, 0],   inertia = [0.001, 0.035, 0.035, 0, 0, 0] ),
    revolute( q3, 0, 0.35, 0, mass = 2.0, com = [-0.17, 0, 0],  inertia = [0.001, 0.02, 0.02, 0, 0, 0] ),
    revolute( q4, 0, 0.3,  0, mass = 1.5, com = [-0.15, 0, 0],  inertia = [5e-4, 0.012, 0.012, 0, 0, 0] ),
    revolute( q5, 0, 0.2,  0, mass = 1.0, com = [-0.1, 0, 0],   inertia = [3e-4, 0.004, 0.004, 0, 0, 0] ),
    revolute( q6, 0, 0.1,  0, mass = 0.5, com = [-0.05, 0, 0],  inertia = [1e-4, 5e-4, 5e-4, 0, 0, 0] ),
)]
struct Planar6r;

#[test]
fn a_planar_6r_agrees_with_the_runtime() {
    let runtime = Planar6r::chain();
    for s in states(&runtime, 64) {
        dynamics_agree(&Planar6r, &runtime, s, 1e-10);
    }
    // The tool at Σ a_i (cos, sin)(q_1 + … + q_i), also at ±1e3 rad.
    let a = [0.5, 0.4, 0.35, 0.3, 0.2, 0.1];
    for q in [SVector::<f64, 6>::from([0.3, -0.2, 0.5, 0.1, -0.4, 0.2]), SVector::from([1e3, -1e3, 1e3 + 0.5, -1e3, 1e3, -1e3 - 0.2])] {
        let (mut phi, mut x, mut y) = (0.0_f64, 0.0, 0.0);
        for (ai, qi) in a.iter().zip(q.iter()) {
            phi += qi;
            x += ai * phi.cos();
            y += ai * phi.sin();
        }
        let k = Planar6r.fk(&q);
        assert!((k[(0, 3)] - x).abs() < 1e-11 && (k[(1, 3)] - y).abs() < 1e-11, "{k} vs ({x}, {y}) at {}", q.transpose());
    }
}

/// Sixteen joints, the most a table may have: alternating twists and lengths, a
/// prismatic joint at 7, with inertia for every link.
#[denavit::robot(
    //         θ    d     a     α
    revolute(  q1,  0.3,  0,    -pi/2, mass = 2.0, com = [0, 0.1, 0],   inertia = [0.01, 0.005, 0.01, 0, 0, 0] ),
    revolute(  q2,  0,    0.25, 0,     mass = 1.9, com = [-0.12, 0, 0], inertia = [0.002, 0.012, 0.012, 0, 0, 0] ),
    revolute(  q3,  0,    0,    pi/2,  mass = 1.8, com = [0, -0.05, 0], inertia = [0.004, 0.002, 0.004, 0, 0, 0] ),
    revolute(  q4,  0.2,  0,    pi/2,  mass = 1.7, com = [0, 0.05, 0],  inertia = [0.004, 0.002, 0.004, 0, 0, 0] ),
    revolute(  q5,  0,    0.25, 0,     mass = 1.6, com = [-0.12, 0, 0], inertia = [0.002, 0.01, 0.01, 0, 0, 0] ),
    revolute(  q6,  0,    0,    -pi/2, mass = 1.5, com = [0, 0.04, 0],  inertia = [0.003, 0.002, 0.003, 0, 0, 0] ),
    prismatic( 0,   q7,   0,    pi/2,  mass = 1.4, com = [0, 0, -0.1],  inertia = [0.003, 0.003, 0.001, 0, 0, 0], limits = [0, 0.2] ),
    revolute(  q8,  0.1,  0,    -pi/2, mass = 1.3, com = [0, 0.04, 0],  inertia = [0.002, 0.001, 0.002, 0, 0, 0] ),
    revolute(  q9,  0,    0.2,  0,     mass = 1.2, com = [-0.1, 0, 0],  inertia = [0.001, 0.006, 0.006, 0, 0, 0] ),
    revolute(  q10, 0,    0,    pi/2,  mass = 1.1, com = [0, -0.04, 0], inertia = [0.002, 0.001, 0.002, 0, 0, 0] ),
    revolute(  q11, 0.15, 0,    pi/2,  mass = 1.0, com = [0, 0.04, 0],  inertia = [0.002, 0.001, 0.002, 0, 0, 0] ),
    revolute(  q12, 0,    0.2,  0,     mass = 0.9, com = [-0.1, 0, 0],  inertia = [8e-4, 0.004, 0.004, 0, 0, 0] ),
    revolute(  q13, 0,    0,    -pi/2, mass = 0.8, com = [0, 0.03, 0],  inertia = [0.001, 6e-4, 0.001, 0, 0, 0] ),
    revolute(  q14, 0.1,  0,    pi/2,  mass = 0.6, com = [0, 0.03, 0],  inertia = [8e-4, 5e-4, 8e-4, 0, 0, 0] ),
    revolute(  q15, 0,    0.1,  0,     mass = 0.4, com = [-0.05, 0, 0], inertia = [2e-4, 8e-4, 8e-4, 0, 0, 0] ),
    revolute(  q16, 0.05, 0,    0,     mass = 0.2, com = [0, 0, 0.02],  inertia = [1e-4, 1e-4, 5e-5, 0, 0, 0] ),
)]
struct Sixteen;

#[test]
fn sixteen_joints_agree_with_the_runtime() {
    assert_eq!(Sixteen::DOF, denavit::table::MAX_JOINTS);
    let runtime = Sixteen::chain();
    for s in states(&runtime, 65) {
        dynamics_agree(&Sixteen, &runtime, s, 1e-10);
    }
}

/// The runtime's derivatives of the sixteen joints against central differences of its τ and
/// q̈ (1e-6 relative), as `dynamics_derivatives.rs` checks the zoo's.
#[test]
fn sixteen_joints_derivatives_are_the_differences() {
    let runtime = Sixteen::chain();
    for [q, qd, qdd] in states(&runtime, 67).into_iter().step_by(3) {
        let at = q.transpose();
        let check = |what: &str, e: f64| assert!(e <= 1e-6, "{what}: {e:e} at {at}");
        let (dq, dqd) = runtime.inverse_dynamics_derivatives(&q, &qd, &qdd);
        check("∂τ/∂q", rel_error(&dq, &central(&q, |q| runtime.inverse_dynamics(q, &qd, &qdd))));
        check("∂τ/∂q̇", rel_error(&dqd, &central(&qd, |qd| runtime.inverse_dynamics(&q, qd, &qdd))));
        let tau = runtime.inverse_dynamics(&q, &qd, &qdd);
        let (aq, aqd, minv) = runtime.try_forward_dynamics_derivatives(&q, &qd, &tau).unwrap_or_else(|e| panic!("{e} at {at}"));
        check("∂q̈/∂q", rel_error(&aq, &five_point(&q, |q| runtime.forward_dynamics(q, &qd, &tau))));
        check("∂q̈/∂q̇", rel_error(&aqd, &five_point(&qd, |qd| runtime.forward_dynamics(&q, qd, &tau))));
        check("∂q̈/∂τ", rel_error(&minv, &five_point(&tau, |tau| runtime.forward_dynamics(&q, &qd, tau))));
    }
}

/// The regressor of the sixteen joints (160 standard parameters, a prismatic joint at 7):
/// the generated Y against the twin's (1e-12), Y π = τ and Y_b π_b = τ, at the states of
/// `states` (±1e3 rad included), and B the rank (SVD) of their regressors stacked.
#[test]
fn sixteen_joints_regressor_gives_tau() {
    use denavit::nalgebra::DMatrix;
    let runtime = Sixteen::chain();
    let base = runtime.base_parameters();
    assert_eq!(base.count(), Sixteen::BASE_PARAMETERS);
    let pi = SVector::<f64, 160>::from_column_slice(runtime.standard_parameters().as_flattened());
    let pi_b = Sixteen::base_parameters(&pi);
    let mut w = DMatrix::<f64>::zeros(0, 160);
    for (k, [q, qd, qdd]) in states(&runtime, 66).into_iter().enumerate() {
        let y = Sixteen.regressor(&q, &qd, &qdd);
        let mut twin = denavit::nalgebra::SMatrix::<f64, 16, 160>::zeros();
        runtime.regressor_into(&q, &qd, &qdd, &mut twin).expect("160 columns");
        assert!(rel_error(&y, &twin) <= 1e-12, "Y at {}", q.transpose());
        let tau = runtime.inverse_dynamics(&q, &qd, &qdd);
        assert!(rel_error(&(y * pi), &tau) <= 1e-12, "Y π = τ at {}", q.transpose());
        assert!(rel_error(&(Sixteen.base_regressor(&q, &qd, &qdd) * pi_b), &tau) <= 1e-12, "Y_b π_b = τ");
        let rows = 16 * k;
        w = w.insert_rows(rows, 16, 0.0);
        w.rows_mut(rows, 16).copy_from(&y);
    }
    let sigma = w.singular_values();
    assert_eq!(sigma.iter().filter(|&&x| x > 1e-10 * sigma.max()).count(), Sixteen::BASE_PARAMETERS);
}
