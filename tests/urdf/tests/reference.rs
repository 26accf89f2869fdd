//! The reference evaluator checked on its own, without any DH code: closed forms of a
//! pendulum, a slider and a planar 2R arm, then on random chains its Jacobian against
//! finite differences of its pose and against its velocity pass, its D against the
//! kinetic energy, its τ against the energy balance dT/dt = q̇ᵀ(τ − G), and G against
//! the gradient of the potential energy.

mod common;

use common::{jacobian_errors, log_so3, Rng, Scales, Worst};
use denavit_urdf_tests::random::chain;
use denavit_urdf_tests::reference::Reference;
use nalgebra::{DMatrix, DVector};
use proptest::test_runner::{Config, TestCaseError, TestRunner};

const G: f64 = 9.81;

/// A pendulum about y, its COM at 0.7 m along x; the inertial's yaw of π/2 turns the
/// URDF's ixx = 0.3 into the link's Iyy.
const PENDULUM: &str = r#"<robot name="pendulum">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <origin xyz="0.7 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="2"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.2"/>
    </inertial>
  </link>
  <link name="end"/>
  <joint name="pivot" type="continuous">
    <parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="end_joint" type="fixed">
    <origin xyz="1.2 0 0"/><parent link="arm"/><child link="end"/>
  </joint>
</robot>"#;

#[test]
fn pendulum_matches_its_closed_form() {
    let r = Reference::from_urdf_str(PENDULUM, None, "end").unwrap();
    assert_eq!(r.dof(), 1);
    let (m, l, iyy) = (2.0, 0.7, 0.3);
    for &(q, qd, qdd) in &[(0.0f64, 0.0, 0.0), (0.4, -1.3, 2.1), (-2.0, 0.5, -0.7), (3.0, 2.0, 1.0)] {
        // z of the COM is −l sin q, so V = −m g l sin q and G = −m g l cos q.
        let expected = (iyy + m * l * l) * qdd - m * G * l * q.cos();
        let tau = r.inverse_dynamics(&[q], &[qd], &[qdd])[0];
        assert!((tau - expected).abs() < 1e-13, "τ({q}, {qd}, {qdd}) = {tau}, expected {expected}");
        let k = r.fk(&[q]);
        let p = [k[(0, 3)], k[(1, 3)], k[(2, 3)]];
        let expected_p = [1.2 * q.cos(), 0.0, -1.2 * q.sin()];
        for (a, b) in p.iter().zip(expected_p) {
            assert!((a - b).abs() < 1e-15, "tip {p:?}, expected {expected_p:?}");
        }
        let j = r.jacobian(&[q]);
        let expected_j = [-1.2 * q.sin(), 0.0, -1.2 * q.cos(), 0.0, 1.0, 0.0];
        for (a, b) in j.iter().zip(expected_j) {
            assert!((a - b).abs() < 1e-15, "J {j}, expected {expected_j:?}");
        }
    }
}

/// A vertical slider with the axis written unnormalised (`0 0 2`): q is metres.
const SLIDER: &str = r#"<robot name="slider">
  <link name="base"/>
  <link name="carriage">
    <inertial>
      <origin xyz="0.1 -0.2 0.3" rpy="0.3 0.2 0.1"/>
      <mass value="3"/>
      <inertia ixx="0.1" ixy="0.01" ixz="0" iyy="0.2" iyz="0" izz="0.3"/>
    </inertial>
  </link>
  <joint name="lift" type="prismatic">
    <origin xyz="0 0 0.5"/><parent link="base"/><child link="carriage"/><axis xyz="0 0 2"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>"#;

#[test]
fn slider_matches_its_closed_form() {
    let r = Reference::from_urdf_str(SLIDER, None, "carriage").unwrap();
    assert_eq!(r.dof(), 1);
    for &(q, qd, qdd) in &[(0.0f64, 0.0, 0.0), (0.3, 1.0, -2.0), (-0.8, -0.5, 4.0)] {
        let tau = r.inverse_dynamics(&[q], &[qd], &[qdd])[0];
        assert!((tau - 3.0 * (qdd + G)).abs() < 1e-13, "τ = {tau}");
        assert!((r.fk(&[q])[(2, 3)] - (0.5 + q)).abs() < 1e-15);
    }
}

/// A planar 2R arm in the x–z plane (axes y), links 1.0 and 0.8 m, COMs at 0.4 and 0.3 m.
const PLANAR: &str = r#"<robot name="planar">
  <link name="base"/>
  <link name="upper">
    <inertial><origin xyz="0.4 0 0"/><mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.25" iyz="0" izz="0.25"/></inertial>
  </link>
  <link name="fore">
    <inertial><origin xyz="0.3 0 0"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="hand"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><origin xyz="1 0 0"/><parent link="upper"/><child link="fore"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="wrist" type="fixed"><origin xyz="0.8 0 0"/><parent link="fore"/><child link="hand"/></joint>
</robot>"#;

#[test]
fn planar_2r_matches_the_textbook() {
    let r = Reference::from_urdf_str(PLANAR, None, "hand").unwrap();
    assert_eq!(r.dof(), 2);
    let (m1, m2, l1, c1, c2, i1, i2) = (3.0, 2.0, 1.0, 0.4, 0.3, 0.25, 0.1);
    let mut rng = Rng::new(7);
    for _ in 0..20 {
        let q = rng.vector(2, 3.0);
        let qd = rng.vector(2, 2.0);
        let qdd = rng.vector(2, 2.0);
        let cos2 = q[1].cos();
        let d11 = m1 * c1 * c1 + i1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2 * cos2) + i2;
        let d12 = m2 * (c2 * c2 + l1 * c2 * cos2) + i2;
        let d22 = m2 * c2 * c2 + i2;
        let h = m2 * l1 * c2 * q[1].sin();
        let c = [-h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]];
        let g2 = -m2 * G * c2 * (q[0] + q[1]).cos();
        let g = [-(m1 * c1 + m2 * l1) * G * q[0].cos() + g2, g2];
        let expected = [d11 * qdd[0] + d12 * qdd[1] + c[0] + g[0], d12 * qdd[0] + d22 * qdd[1] + c[1] + g[1]];
        let tau = r.inverse_dynamics(&q, &qd, &qdd);
        for k in 0..2 {
            assert!((tau[k] - expected[k]).abs() < 1e-12, "τ = {tau}, expected {expected:?}");
        }
    }
}

/// Column k of J from central differences of K: (p(q + h e_k) − p(q − h e_k)) / 2h and
/// log(R(q + h e_k) R(q − h e_k)ᵀ) / 2h.
fn finite_difference_jacobian(r: &Reference, q: &[f64], h: f64) -> DMatrix<f64> {
    let mut j = DMatrix::zeros(6, q.len());
    for k in 0..q.len() {
        let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
        plus[k] += h;
        minus[k] -= h;
        let (a, b) = (r.fk(&plus), r.fk(&minus));
        let dp = (a.fixed_view::<3, 1>(0, 3) - b.fixed_view::<3, 1>(0, 3)) / (2.0 * h);
        let rel = a.fixed_view::<3, 3>(0, 0) * b.fixed_view::<3, 3>(0, 0).transpose();
        let w = log_so3(&rel) / (2.0 * h);
        j.fixed_view_mut::<3, 1>(0, k).copy_from(&dp);
        j.fixed_view_mut::<3, 1>(3, k).copy_from(&w);
    }
    j
}

/// D from the kinetic energy alone: D_ij = T(e_i + e_j) − T(e_i) − T(e_j) (T = ½ q̇ᵀ D q̇).
fn energy_mass_matrix(r: &Reference, q: &[f64]) -> DMatrix<f64> {
    let n = q.len();
    let unit = |k: usize| (0..n).map(|i| if i == k { 1.0 } else { 0.0 }).collect::<Vec<_>>();
    let t: Vec<f64> = (0..n).map(|k| r.kinetic_energy(q, &unit(k))).collect();
    DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            2.0 * t[i]
        } else {
            let both: Vec<f64> = unit(i).iter().zip(unit(j)).map(|(a, b)| a + b).collect();
            r.kinetic_energy(q, &both) - t[i] - t[j]
        }
    })
}

/// dT/dt at t = 0 along q(t) = q + q̇ t + ½ q̈ t², by a central difference.
fn energy_rate(r: &Reference, q: &[f64], qd: &[f64], qdd: &[f64], h: f64) -> f64 {
    let at = |t: f64| {
        let qt: Vec<f64> = (0..q.len()).map(|i| q[i] + qd[i] * t + 0.5 * qdd[i] * t * t).collect();
        let qdt: Vec<f64> = (0..q.len()).map(|i| qd[i] + qdd[i] * t).collect();
        r.kinetic_energy(&qt, &qdt)
    };
    (at(h) - at(-h)) / (2.0 * h)
}

/// ∂V/∂q by central differences.
fn potential_gradient(r: &Reference, q: &[f64], h: f64) -> DVector<f64> {
    DVector::from_fn(q.len(), |k, _| {
        let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
        plus[k] += h;
        minus[k] -= h;
        (r.potential_energy(&plus) - r.potential_energy(&minus)) / (2.0 * h)
    })
}

/// Every check of one chain at one q; the relative errors go into `worst`.
/// Returns whether D was checked to be definite.
fn check_at(r: &Reference, rng: &mut Rng, worst: &mut Worst, what: &dyn Fn() -> String) -> bool {
    let n = r.dof();
    let s = Scales::of(r);
    let q = rng.q(&r.motions());
    let (qd, qdd) = (rng.vector(n, 1.0), rng.vector(n, 1.0));
    let j = r.jacobian(&q);
    let (ev, ew) = jacobian_errors(&j, &finite_difference_jacobian(r, &q, 1e-6));
    worst.see("J vs finite differences", (ev / s.length).max(ew), what);
    let twist = r.tip_twist(&q, &qd);
    worst.see("J q̇ vs velocity pass", (&j * DVector::from_vec(qd.clone()) - twist).amax() / s.length, what);
    if !r.has_inertial_data() {
        assert_eq!(r.mass_matrix(&q).amax(), 0.0);
        return false;
    }
    let d = r.mass_matrix(&q);
    worst.see("D − Dᵀ", (&d - d.transpose()).amax() / s.inertia, what);
    worst.see("D vs kinetic energy", (&d - energy_mass_matrix(r, &q)).amax() / s.inertia, what);
    let eig = d.clone().symmetric_eigen().eigenvalues;
    worst.see("−min eig D (PSD)", -eig.min() / s.inertia, what);
    let g = r.gravity(&q);
    worst.see("G vs ∇V", (&g - potential_gradient(r, &q, 1e-6)).amax() / s.gravity, what);
    let tau = r.inverse_dynamics(&q, &qd, &qdd);
    let qd_v = DVector::from_vec(qd.clone());
    let power = qd_v.dot(&(&tau - &g));
    worst.see("dT/dt vs q̇ᵀ(τ − G)", (energy_rate(r, &q, &qd, &qdd, 1e-5) - power).abs() / s.torque(), what);
    let bias = r.inverse_dynamics(&q, &qd, &vec![0.0; n]);
    worst.see("τ − bias vs D q̈", (&tau - bias - &d * DVector::from_vec(qdd)).amax() / s.torque(), what);
    // Every link massive and the tip moving for every q̇ ≠ 0: T > 0, so D is definite.
    let definite = r.every_link_has_inertial() && j.clone().svd(false, false).singular_values.min() > 1e-6;
    if definite {
        assert!(d.clone().cholesky().is_some(), "D not positive definite for {}: {d}", what());
    }
    definite
}

/// The figures a case must stay below.
const LIMITS: [(&str, f64); 8] = [
    ("J vs finite differences", 1e-7),
    ("J q̇ vs velocity pass", 1e-13),
    ("D − Dᵀ", 1e-13),
    ("D vs kinetic energy", 1e-13),
    ("−min eig D (PSD)", 1e-13),
    ("G vs ∇V", 1e-8),
    ("dT/dt vs q̇ᵀ(τ − G)", 1e-8),
    ("τ − bias vs D q̈", 1e-13),
];

#[test]
fn random_chains_are_self_consistent() {
    let cases = 192;
    let mut runner = TestRunner::new(Config { cases, failure_persistence: None, ..Config::default() });
    let worst = std::cell::RefCell::new(Worst::default());
    let seen = std::cell::Cell::new(0u32);
    let definite = std::cell::Cell::new(0u32);
    runner
        .run(&chain(), |spec| {
            let built = spec.build();
            let r = Reference::from_urdf_str(&built.urdf, built.root.as_deref(), &built.tip)
                .map_err(|e| TestCaseError::fail(format!("{e:?}\n{}", built.urdf)))?;
            if r.dof() != built.dof {
                return Err(TestCaseError::fail(format!("dof {} ≠ {}", r.dof(), built.dof)));
            }
            let mut rng = Rng::new(built.urdf.len() as u64);
            let mut local = Worst::default();
            let what = || format!("case {}, {} dof", seen.get(), built.dof);
            for _ in 0..4 {
                definite.set(definite.get() + u32::from(check_at(&r, &mut rng, &mut local, &what)));
            }
            for (name, limit) in LIMITS {
                let e = local.get(name);
                if e > limit || e.is_nan() {
                    return Err(TestCaseError::fail(format!("{name}: {e:e} > {limit:e}\n{}", built.urdf)));
                }
            }
            worst.borrow_mut().merge(local);
            seen.set(seen.get() + 1);
            Ok(())
        })
        .unwrap();
    assert!(seen.get() >= cases, "every case ran");
    worst.borrow().print("reference self-check, worst relative errors over random chains");
    eprintln!("  D positive definite (Cholesky) at {} of {} configurations", definite.get(), 4 * seen.get());
    assert!(definite.get() > 0, "some D was checked to be definite");
}
