//! The runtime regressor and base parameters: Y π = τ for the table's own π and for
//! random physically valid π′ (τ′ the Newton–Euler τ of the table with π′) on every
//! robot of `robots/` at random states (proptest), Y_b π_b = τ, and the base-parameter
//! counts of the literature.
//!
//! The counts: for n revolute joints of general geometry, Khalil's grouping rules leave 7
//! parameters per link (YY_j, MZ_j, M_j regrouped onto link j − 1) and of link 1, whose
//! axis is fixed, only ZZR_1 when the axis is along gravity (MX_1, MY_1 too when it is
//! not): 7n − 6 and 7n − 4 (W. Khalil, E. Dombre, *Modeling, identification and control
//! of robots*, Hermes Penton 2002, on the base inertial parameters; H. Mayeda, K. Yoshida, K. Osuka, *Base
//! parameters of manipulator dynamic models*, IEEE Trans. Robotics and Automation 6(3),
//! 1990). So a general 6R has 36 (first axis vertical) or 38, a general 7R 43; the PUMA 560
//! (axis 1 vertical; its parallel axes 2, 3 and its wrist group no further parameters,
//! only change their coefficients) 36, the count of the PUMA 560 in Gautier's numerical
//! method (M. Gautier, ICRA 1990 / J. Robotic Systems 8(4), 1991) and of the RX-90 in
//! Khalil & Dombre's example (without friction and rotor inertia).

use denavit_runtime::nalgebra::{DMatrix, DVector, Matrix3, Rotation3, SVector, Vector3};
use denavit_runtime::{with_dof, Convention, DhChain, DhTable, Dynamics, Inertial, Joint, SplitMix64, Transform};
use proptest::prelude::*;

/// The tables of `robots/`.
const ROBOTS: [&str; 9] = ["scara", "puma560", "stanford", "ur5", "panda", "iiwa7", "planar2r", "planar3r", "so100"];

fn table(name: &str) -> DhTable {
    DhTable::from_path(format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// Y of the chain at a state, N × 10 N.
fn y<const N: usize>(c: &DhChain<f64, N>, [q, qd, qdd]: &[SVector<f64, N>; 3]) -> DMatrix<f64> {
    let mut y = DMatrix::zeros(N, 10 * N);
    c.regressor_into(q, qd, qdd, &mut y.fixed_rows_mut::<N>(0)).unwrap();
    y
}

/// A physically valid link from 11 numbers in [0, 1): mass in [0.1, 10] kg, centre of
/// mass within 0.5 m, principal moments a, b in [1e-3, 0.5] and c between |a − b| and
/// a + b (the triangle inequality), rotated about a random axis.
fn link(u: &[f64]) -> Inertial<f64> {
    let mass = 0.1 + 9.9 * u[0];
    let com = Vector3::new(u[1] - 0.5, u[2] - 0.5, u[3] - 0.5);
    let (a, b) = (1e-3 + 0.5 * u[4], 1e-3 + 0.5 * u[5]);
    let c = (a - b).abs() + (a + b - (a - b).abs()) * u[6];
    let r = Rotation3::new(Vector3::new(u[7] - 0.5, u[8] - 0.5, u[9] - 0.5) * (6.0 * u[10])).into_inner();
    Inertial { mass, com, inertia: r * Matrix3::from_diagonal(&Vector3::new(a, b, c)) * r.transpose() }
}

/// Y π = τ and Y π′ = τ′ at the state from `u`.
fn regressor_gives_tau<const N: usize>(t: &DhTable, u: &[f64]) -> Result<(), TestCaseError> {
    let c = DhChain::<f64, N>::from_table(t).unwrap();
    let s: [SVector<f64, N>; 3] =
        core::array::from_fn(|k| SVector::from_fn(|i, _| 4.0 * u[(3 * i + k) % u.len()] - 2.0));
    let rel = |a: &DVector<f64>, b: &SVector<f64, N>| {
        (a - DVector::from_column_slice(b.as_slice())).amax() / (1.0 + b.amax())
    };
    let y = y(&c, &s);
    let pi = DVector::from_column_slice(c.standard_parameters().as_flattened());
    let tau = c.inverse_dynamics(&s[0], &s[1], &s[2]);
    prop_assert!(rel(&(&y * &pi), &tau) <= 1e-12, "{}: Y π = τ", t.name);
    let mut other = c.clone();
    for (k, j) in other.joints.iter_mut().enumerate() {
        j.inertial = Some(link(&core::array::from_fn::<f64, 11, _>(|i| u[(11 * k + i + 5) % u.len()])));
    }
    let pi2 = DVector::from_column_slice(other.standard_parameters().as_flattened());
    let tau2 = other.inverse_dynamics(&s[0], &s[1], &s[2]);
    prop_assert!(rel(&(&y * &pi2), &tau2) <= 1e-12, "{}: Y π′ = τ′", t.name);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn every_robot_regressor_gives_tau(u in proptest::collection::vec(0.0..1.0_f64, 128)) {
        for name in ROBOTS {
            let t = table(name);
            with_dof!(t.dof(), regressor_gives_tau(&t, &u), Ok(()))?;
        }
    }
}

/// B of a table.
fn count<const N: usize>(t: &DhTable) -> usize {
    DhChain::<f64, N>::from_table(t).unwrap().base_parameters().count()
}

fn base_count(t: &DhTable) -> usize {
    with_dof!(t.dof(), count(t), 0)
}

/// A general nR: random lengths, offsets and twists (none a multiple of π/2), all
/// revolute, joint 1 along gravity.
fn general(n: usize, convention: Convention, seed: u64) -> DhTable {
    let mut rng = SplitMix64::new(seed);
    // Modified DH: row 1's a_0, α_0 place joint 1's axis in frame 0, kept along z_0.
    let first = |k: usize, x: f64| if k == 0 && convention == Convention::Modified { 0.0 } else { x };
    let joints = (0..n).map(|k| {
        let (theta, d) = (rng.uniform(-1.0, 1.0), rng.uniform(0.05, 0.4));
        let (a, alpha) = (rng.uniform(0.05, 0.4), rng.uniform(0.3, 1.2));
        Joint::revolute(theta, d, first(k, a), first(k, alpha))
    });
    DhTable::new("general", convention).with_joints(joints).unwrap()
}

#[test]
fn the_puma_560_has_36_base_parameters() {
    assert_eq!(base_count(&table("puma560")), 36);
}

#[test]
fn a_general_6r_has_7n_minus_6_or_7n_minus_4() {
    for convention in [Convention::Standard, Convention::Modified] {
        for seed in [1, 2, 3] {
            let mut t = general(6, convention, seed);
            // Standard DH: joint 1 turns about z_0, the world's z, along gravity.
            assert_eq!(base_count(&t), 7 * 6 - 6, "{convention:?} {seed}");
            // Axis 1 tilted against gravity: MX_1 and MY_1 enter the potential energy.
            t.base = Some(Transform { xyz: [0.0, 0.0, 0.0], rpy: [0.4, -0.3, 0.0] });
            assert_eq!(base_count(&t), 7 * 6 - 4, "{convention:?} {seed} tilted");
        }
    }
    assert_eq!(base_count(&general(7, Convention::Standard, 4)), 7 * 7 - 6);
}

#[test]
fn without_gravity_a_general_6r_keeps_7n_minus_6() {
    // Every parameter but link 1's acts through the kinetic energy too.
    let mut t = general(6, Convention::Standard, 5);
    t.gravity = [0.0; 3];
    assert_eq!(base_count(&t), 7 * 6 - 6);
}

fn base_regressor_gives_tau_n<const N: usize>(t: &DhTable) {
    let c = DhChain::<f64, N>::from_table(t).unwrap();
    let base = c.base_parameters();
    let pi_b = DVector::from_vec(base.project(c.standard_parameters().as_flattened()));
    let mut rng = SplitMix64::new(71);
    for _ in 0..20 {
        let [q, qd, qdd] = [0, 1, 2].map(|_| SVector::<f64, N>::from_fn(|_, _| rng.uniform(-2.0, 2.0)));
        let mut y_b = DMatrix::zeros(N, base.count());
        base.base_regressor_into(&c, (&q, &qd, &qdd), &mut y_b.fixed_rows_mut::<N>(0)).unwrap();
        let tau = c.inverse_dynamics(&q, &qd, &qdd);
        let e = (&y_b * &pi_b - DVector::from_column_slice(tau.as_slice())).amax() / (1.0 + tau.amax());
        assert!(e <= 1e-12, "{}: Y_b π_b = τ, {e:e}", t.name);
    }
}

#[test]
fn every_robot_base_regressor_gives_tau() {
    for name in ROBOTS {
        let t = table(name);
        with_dof!(t.dof(), base_regressor_gives_tau_n(&t), ());
    }
}
