//! The runtime's entry points for controllers, for every robot in `robots/` and for
//! random tables of both conventions with prismatic joints, a base and a tool:
//! J̇ q̇ against central differences of J along q̇, `fk_jacobian` against `fk` and
//! `jacobian`, and the bias against C q̇ + G.

mod common;

use common::{chain, config};
use denavit::nalgebra::{SVector, Vector6};
use denavit::{Convention, DhChain, DhTable, Dynamics, Joint, Kinematics, SplitMix64, Transform};

/// Central-difference step along q̇ (|q̇_i| ≤ 2 rad/s or m/s).
const H: f64 = 1e-5;

/// Bound on |J̇q̇ − central difference| / (1 + max|J̇q̇|). The central difference
/// (J(q + h q̇) − J(q − h q̇)) / 2h · q̇ errs by h²/6 · |d³J/dt³ q̇| from truncation,
/// with |q̇| ≤ 2 and lever arms of ~1 m some 10 · h² ≈ 1e-9, and by about
/// N ε |J| |q̇| / h ≈ 8 · 2.2e-16 · 2 · 2 / 1e-5 ≈ 7e-10 from rounding J's entries:
/// 1e-8 leaves a margin of ten over both.
const FD_BOUND: f64 = 1e-8;

/// (J(q + h q̇) − J(q − h q̇)) / 2h · q̇, the derivative of J along q̇ times q̇.
fn central_difference<const N: usize>(robot: &DhChain<f64, N>, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> Vector6<f64> {
    (robot.jacobian(&(q + qd * H)) - robot.jacobian(&(q - qd * H))) / (2.0 * H) * qd
}

/// J̇ q̇ of `robot` at `states` random states against [`central_difference`]; the worst
/// relative error.
fn jacobian_dot_qd_is_central_differences<const N: usize>(what: &str, robot: &DhChain<f64, N>, rng: &mut SplitMix64, states: usize) -> f64 {
    let mut worst = 0.0_f64;
    for _ in 0..states {
        let q = config(rng, robot);
        let qd = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-2.0, 2.0));
        let got = robot.jacobian_dot_qd(&q, &qd);
        let want = central_difference(robot, &q, &qd);
        let e = common::rel_error(&got, &want);
        assert!(e <= FD_BOUND, "{what}: J̇q̇ = {got} but central differences give {want} (error {e:e}) at q = {q}, q̇ = {qd}");
        worst = worst.max(e);
    }
    worst
}

fn robot_jacobian_dot_qd<const N: usize>(name: &str) {
    let worst = jacobian_dot_qd_is_central_differences(name, &chain::<N>(name), &mut SplitMix64::new(41), 500);
    println!("| {name} | J̇q̇ vs central differences | {worst:.1e} |");
}

#[test]
fn every_robot_jacobian_dot_qd_is_central_differences_of_j() {
    for_each_robot!(robot_jacobian_dot_qd);
}

/// A random N-joint table: each joint revolute or prismatic, θ, α in [−π, π], d, a in
/// [−0.5, 0.5] m, the given convention, a random base and tool.
fn random_table<const N: usize>(rng: &mut SplitMix64, convention: Convention) -> DhTable {
    let mut x = |lo: f64, hi: f64| rng.uniform(lo, hi);
    let pi = core::f64::consts::PI;
    let joints: Vec<Joint> = (0..N)
        .map(|_| {
            let (prismatic, theta, d, a, alpha) = (x(0.0, 1.0) < 0.4, x(-pi, pi), x(-0.5, 0.5), x(-0.5, 0.5), x(-pi, pi));
            if prismatic { Joint::prismatic(theta, d, a, alpha) } else { Joint::revolute(theta, d, a, alpha) }
        })
        .collect();
    let mut transform = || Transform { xyz: [x(-1.0, 1.0), x(-1.0, 1.0), x(-1.0, 1.0)], rpy: [x(-pi, pi), x(-pi, pi), x(-pi, pi)] };
    let (base, tool) = (transform(), transform());
    let mut table = DhTable::new("random", convention).with_joints(joints).expect("a valid random table");
    (table.base, table.tool) = (Some(base), Some(tool));
    table
}

fn random_tables_jacobian_dot_qd<const N: usize>(seed: u64) {
    let mut rng = SplitMix64::new(seed);
    for convention in [Convention::Standard, Convention::Modified] {
        for t in 0..20 {
            let robot = DhChain::<f64, N>::from_table(&random_table::<N>(&mut rng, convention)).expect("N joints");
            jacobian_dot_qd_is_central_differences(&format!("{N} joints, {convention:?}, table {t}"), &robot, &mut rng, 20);
        }
    }
}

#[test]
fn random_tables_jacobian_dot_qd_is_central_differences_of_j() {
    random_tables_jacobian_dot_qd::<1>(1);
    random_tables_jacobian_dot_qd::<2>(2);
    random_tables_jacobian_dot_qd::<3>(3);
    random_tables_jacobian_dot_qd::<5>(5);
    random_tables_jacobian_dot_qd::<6>(6);
    random_tables_jacobian_dot_qd::<8>(8);
}

/// At rest J̇ q̇ = 0, and it is quadratic in q̇: J̇(s q̇) (s q̇) = s² J̇ q̇.
fn jacobian_dot_qd_is_quadratic_in_qd<const N: usize>(name: &str) {
    let robot = chain::<N>(name);
    let mut rng = SplitMix64::new(43);
    for _ in 0..50 {
        let q = config(&mut rng, &robot);
        let qd = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-2.0, 2.0));
        assert_eq!(robot.jacobian_dot_qd(&q, &SVector::zeros()), Vector6::zeros(), "{name}: at rest");
        let s = rng.uniform(-3.0, 3.0);
        let scaled = robot.jacobian_dot_qd(&q, &(qd * s));
        let e = common::rel_error(&scaled, &(robot.jacobian_dot_qd(&q, &qd) * (s * s)));
        assert!(e < 1e-13, "{name}: J̇q̇ not quadratic in q̇ ({e:e}) at q = {q}");
    }
}

#[test]
fn every_robot_jacobian_dot_qd_is_quadratic_in_qd() {
    for_each_robot!(jacobian_dot_qd_is_quadratic_in_qd);
}

/// `fk_jacobian` of the runtime is `(fk, jacobian)` exactly: the same products of the
/// same frames.
fn fk_jacobian_is_fk_and_jacobian<const N: usize>(name: &str) {
    let robot = chain::<N>(name);
    let mut rng = SplitMix64::new(47);
    for _ in 0..50 {
        let q = config(&mut rng, &robot);
        assert_eq!(robot.fk_jacobian(&q), (robot.fk(&q), robot.jacobian(&q)), "{name} at q = {q}");
    }
}

#[test]
fn every_robot_fk_jacobian_is_fk_and_jacobian() {
    for_each_robot!(fk_jacobian_is_fk_and_jacobian);
}

/// The bias τ(q, q̇, 0) by Newton–Euler against C(q, q̇) q̇ + G(q) by the Christoffel
/// symbols and the gravity pass.
fn bias_is_coriolis_times_qd_plus_gravity<const N: usize>(name: &str) {
    let robot = chain::<N>(name);
    let mut rng = SplitMix64::new(53);
    for _ in 0..50 {
        let q = config(&mut rng, &robot);
        let qd = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-2.0, 2.0));
        let want = robot.coriolis(&q, &qd) * qd + robot.gravity(&q);
        let e = common::rel_error(&robot.bias(&q, &qd), &want);
        assert!(e < 1e-10, "{name}: bias differs from C q̇ + G by {e:e} at q = {q}, q̇ = {qd}");
    }
}

#[test]
fn every_robot_bias_is_coriolis_times_qd_plus_gravity() {
    for_each_robot!(bias_is_coriolis_times_qd_plus_gravity);
}
