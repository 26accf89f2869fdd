//! Turns of multi-turn joints in the closed-form IK: `ik_nearest` returns each solution's
//! representative q + 2π k nearest `q_ref` within the joint limits, generated and runtime
//! alike. The UR5 (±2π on every joint), q over the whole range, q_ref = q + 1e-3 noise:
//! `ik_nearest` is q itself to 1e-9 for `DENAVIT_IK_SAMPLES` (default 10 000) poses,
//! where the (−π, π] representative of `ik_all` is a turn away for almost every pose.
//! The UR5's geometry with KUKA-like ±350° and ABB-like −200°..+70° (and −70°..+200°)
//! limits: against a brute force over every turn of every solution for a random q_ref.
//! `IkSolutions::turns` lists every representative within the limits (counted by brute
//! force), and the held joint of `ik_nearest_free` keeps the given turn.

mod common;

use std::f64::consts::{PI, TAU};

use common::{chain, config};
use denavit::closed_form::{ClosedFormIk, IkSolutions};
use denavit::nalgebra::{Matrix4, SVector};
use denavit::{DhChain, Kinematics, SplitMix64};

type Q = SVector<f64, 6>;

/// The UR5 of `robots/ur5.toml`: ±360° on every joint.
#[denavit::robot(file = "robots/ur5.toml")]
struct Ur5;

/// The UR5's geometry with the limits of industrial arms: KUKA-like ±350° (A1, A4, A6),
/// ABB-like −200°..+70° (A3) and its mirror −70°..+200° (A2), −120°..+120° (A5).
#[denavit::robot(
    //         θ    d          a          α
    revolute(  q1,  0.089159m, 0,         90deg,  limits = [-350deg, 350deg] ),
    revolute(  q2,  0,         -0.425m,   0,      limits = [-70deg, 200deg] ),
    revolute(  q3,  0,         -0.39225m, 0,      limits = [-200deg, 70deg] ),
    revolute(  q4,  0.10915m,  0,         90deg,  limits = [-350deg, 350deg] ),
    revolute(  q5,  0.09465m,  0,         -90deg, limits = [-120deg, 120deg] ),
    revolute(  q6,  0.0823m,   0,         0,      limits = [-350deg, 350deg] ),
)]
struct Industrial;

fn samples() -> usize {
    std::env::var("DENAVIT_IK_SAMPLES").ok().and_then(|s| s.parse().ok()).unwrap_or(10_000)
}

/// q + uniform noise in [−`size`, `size`] per joint.
fn noisy(rng: &mut SplitMix64, q: &Q, size: f64) -> Q {
    q.map(|x| x + rng.uniform(-size, size))
}

/// Whether `q` is within `limits`, with a slack of 1e-12.
fn within(limits: &[Option<[f64; 2]>; 6], q: &Q) -> bool {
    (0..6).all(|i| limits[i].map_or(true, |[lo, hi]| q[i] >= lo - 1e-12 && q[i] <= hi + 1e-12))
}

/// The turns of one joint value within its limits, by brute force over |k| ≤ 4.
fn turns_of(x: f64, limits: Option<[f64; 2]>) -> Vec<f64> {
    let [lo, hi] = limits.expect("every joint here has limits");
    (-4..=4).map(|k| x + TAU * f64::from(k)).filter(|&v| v >= lo - 1e-12 && v <= hi + 1e-12).collect()
}

/// The representative nearest `q_ref` of every solution, by brute force: per joint the
/// nearest turn within the limits, then the least ‖q − q_ref‖.
fn brute_nearest(all: &IkSolutions<f64, 6>, limits: &[Option<[f64; 2]>; 6], q_ref: &Q) -> Option<Q> {
    let mut best: Option<(f64, Q)> = None;
    'solutions: for s in all {
        let mut r = *s;
        for i in 0..6 {
            let turns = turns_of(s[i], limits[i]);
            let Some(v) = turns.into_iter().min_by(|a, b| (a - q_ref[i]).abs().total_cmp(&(b - q_ref[i]).abs())) else {
                continue 'solutions;
            };
            r[i] = v;
        }
        let d = (r - q_ref).norm();
        if best.map_or(true, |(b, _)| d < b) {
            best = Some((d, r));
        }
    }
    best.map(|(_, r)| r)
}

/// `nearest` (generated or runtime `ik_nearest`) is q itself for q over the UR5's ±2π,
/// q_ref = q + 1e-3 noise, where `ik_all` stores a turn away for almost every pose.
fn multi_turn_ur5(what: &str, nearest: impl Fn(&Matrix4<f64>, &Q) -> Option<Q>) {
    let arm = chain::<6>("ur5");
    let limits = arm.joint_limits();
    assert!(limits.iter().all(|l| *l == Some([-TAU, TAU])), "{limits:?}");
    let mut rng = SplitMix64::new(0x18_2026);
    let (mut worst, mut turned) = (0.0_f64, 0);
    let start = std::time::Instant::now();
    for _ in 0..samples() {
        let q = config(&mut rng, &arm);
        let q_ref = noisy(&mut rng, &q, 1e-3);
        let target = arm.fk(&q);
        let near = nearest(&target, &q_ref).unwrap_or_else(|| panic!("{what}: q = {q}: no solution"));
        let e = (near - q).amax();
        assert!(e <= 1e-9, "{what}: q = {q}, q_ref = {q_ref}: {near} ({e:e})");
        worst = worst.max(e);
        // What ik_all stores is each angle in (−π, π]: a turn away where |q_i| > π.
        if q.iter().any(|x| x.abs() > PI + 1e-3) {
            let stored = Ur5.ik_all(&target).nearest(&q_ref).unwrap();
            assert!((stored - q).amax() > TAU - 1e-6, "q = {q}: stored {stored}");
            turned += 1;
        }
    }
    // All six within ±π for 1/64 of the poses only.
    assert!(turned as f64 > 0.95 * samples() as f64, "{turned}");
    println!(
        "ur5 ±2π, {what}: {} poses ({turned} with a joint past ±π) in {:.1?}, worst |ik_nearest − q| {worst:.1e}",
        samples(),
        start.elapsed()
    );
}

#[test]
fn multi_turn_ur5_generated_nearest_is_q_itself() {
    multi_turn_ur5("generated", |t, q| Ur5.ik_nearest(t, q));
}

#[test]
fn multi_turn_ur5_runtime_nearest_is_q_itself() {
    let arm = chain::<6>("ur5");
    multi_turn_ur5("runtime", |t, q| arm.ik_nearest(t, q).unwrap());
}

/// For random q within the limits: q_ref = q + 1e-3 noise gives q; a random q_ref in
/// [−8, 8]⁶ gives the brute-force nearest representative, within the limits.
fn industrial_limits<R: ClosedFormIk<f64, 6>>(what: &str, robot: &R, nearest: impl Fn(&Matrix4<f64>, &Q) -> Option<Q>) {
    let arm = Industrial::chain();
    let limits = arm.joint_limits();
    let mut rng = SplitMix64::new(0x18_2027);
    let (mut worst, mut moved) = (0.0_f64, 0);
    let n = samples() / 5;
    for _ in 0..n {
        let q = config(&mut rng, &arm);
        let target = arm.fk(&q);
        let near =
            nearest(&target, &noisy(&mut rng, &q, 1e-3)).unwrap_or_else(|| panic!("{what}: q = {q}: no solution"));
        assert!((near - q).amax() <= 1e-9, "{what}: q = {q}: {near}");
        let q_ref = Q::from_fn(|_, _| rng.uniform(-8.0, 8.0));
        let all = robot.ik_all(&target);
        let want = brute_nearest(&all, &limits, &q_ref).unwrap();
        let got = nearest(&target, &q_ref).unwrap();
        assert!(within(&limits, &got), "{what}: {got} outside the limits");
        let e = (got - want).amax();
        assert!(e <= 1e-9, "{what}: q = {q}, q_ref = {q_ref}: {got}, brute force {want}");
        worst = worst.max(e);
        moved += usize::from(all.iter().all(|s| (s - got).amax() > 1.0));
    }
    // A q_ref in [−8, 8] is more than π from q for most joints: the nearest is a turn
    // away from every stored solution in many cases.
    assert!(moved > n / 4, "{what}: {moved} of {n}");
    println!("industrial limits, {what}: {n} poses, {moved} of them turned from ik_all's, worst {worst:.1e} against the brute force");
}

#[test]
fn kuka_and_abb_limits_give_the_nearest_turn_within_them() {
    industrial_limits("generated", &Industrial, |t, q| Industrial.ik_nearest(t, q));
    let arm = Industrial::chain();
    industrial_limits("runtime", &Industrial, |t, q| arm.ik_nearest(t, q).unwrap());
}

#[test]
fn turns_list_every_representative_within_the_limits() {
    let (ur5, industrial) = (chain::<6>("ur5"), Industrial::chain());
    let mut rng = SplitMix64::new(0x18_2028);
    for (name, arm, solve) in [
        ("ur5", &ur5, (|t: &Matrix4<f64>| Ur5.ik_all(t)) as fn(&Matrix4<f64>) -> IkSolutions<f64, 6>),
        ("industrial", &industrial, |t: &Matrix4<f64>| Industrial.ik_all(t)),
    ] {
        let limits = arm.joint_limits();
        let (mut listed, mut solutions) = (0, 0);
        for _ in 0..500 {
            let q = config(&mut rng, arm);
            let target = arm.fk(&q);
            let all = solve(&target);
            let turns: Vec<Q> = all.turns(&limits).collect();
            let want: usize =
                all.iter().map(|s| (0..6).map(|i| turns_of(s[i], limits[i]).len()).product::<usize>()).sum();
            assert_eq!(turns.len(), want, "{name}: q = {q}");
            assert!(turns.iter().any(|r| (r - q).amax() <= 1e-9), "{name}: q = {q} not listed");
            for r in &turns {
                assert!(within(&limits, r), "{name}: {r} outside the limits");
                // A turn of one of the solutions, and the same pose.
                assert!(all.iter().any(|s| (0..6).all(|i| {
                    let k = (r[i] - s[i]) / TAU;
                    (k - k.round()).abs() < 1e-12
                })));
                assert!((arm.fk(r) - target).amax() < 1e-9);
            }
            listed += turns.len();
            solutions += all.len();
        }
        println!("{name}: {listed} representatives of {solutions} solutions at 500 poses");
        // ±2π: 2⁶ turns per solution; the industrial limits fewer, but more than one.
        assert!(listed > 3 * solutions, "{name}: {listed} of {solutions}");
    }
}

#[test]
fn held_joint_keeps_its_turn() {
    // The iiwa with ±2π limits, A3 held at q's own value (past ±π for half the poses).
    let mut arm: DhChain<f64, 7> = chain("iiwa7");
    for j in &mut arm.joints {
        j.limits = Some([-TAU, TAU]);
    }
    let mut rng = SplitMix64::new(0x18_2029);
    let mut past = 0;
    for _ in 0..500 {
        let q = config(&mut rng, &arm);
        let q_ref = q.map(|x| x + rng.uniform(-1e-3, 1e-3));
        let near =
            arm.ik_nearest_free(&arm.fk(&q), 2, q[2], &q_ref).unwrap().unwrap_or_else(|| panic!("q = {q}: none"));
        assert!((near - q).amax() <= 1e-8, "q = {q}: {near}");
        assert!((near[2] - q[2]).abs() <= 1e-12, "q = {q}: held {}", near[2]);
        past += usize::from(q[2].abs() > PI);
    }
    assert!(past > 100, "{past}");
}
