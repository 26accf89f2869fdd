//! The IK peer rs-opw-kinematics in OPW parameters derived from our tables
//! (benches/support/opw.rs): its forward kinematics is our K(q), and its solutions are
//! our `ik_all` solutions, on the PUMA 560 (its table's parameters, our joint limits)
//! and on the ABB IRB 2400/10 (the crate's built-in parameters, our table built from
//! them, the joints converted between the two conventions).

#[allow(dead_code)] // `bench_cycled`, `uniform_vectors`: for the benches
#[path = "../support/cycle.rs"]
mod cycle;
#[path = "../support/opw.rs"]
mod opw;

use cycle::SEED;
use denavit::closed_form::wrap_angle;
use denavit::nalgebra::{Matrix4, SVector};
use denavit::{DhChain, DhTable, Kinematics};
use rs_opw_kinematics::kinematic_traits::Kinematics as _;
use rs_opw_kinematics::kinematics_impl::OPWKinematics;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;

/// Configurations per test.
const COUNT: usize = 256;
/// K(q) of the peer against ours, per entry (m and rotation entries).
const FK_TOL: f64 = 1e-12;
/// The peer's own acceptance of a solution (`compare_poses` in its `inverse`): 1e-6 mm
/// in position, 1e-6 in rotation, checked here on our K(q).
const POSITION_TOL: f64 = 1e-9;
const ROTATION_TOL: f64 = 1e-6;
/// Two solutions are the same within this joint distance (rad, 2π-aware): the peer's
/// angular acceptance.
const SAME_TOL: f64 = 1e-6;

fn table(name: &str) -> DhTable {
    let path = format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    DhTable::from_path(&path).unwrap()
}

fn irb2400() -> DhTable {
    opw::puma_layout_table("ABB IRB 2400/10", &Parameters::irb2400_10())
}

/// Whether `t` reproduces `target` to the peer's acceptance.
fn reaches(t: &Matrix4<f64>, target: &Matrix4<f64>) -> bool {
    let d = t - target;
    d.fixed_view::<3, 1>(0, 3).amax() <= POSITION_TOL && d.fixed_view::<3, 3>(0, 0).amax() <= ROTATION_TOL
}

/// max_i |wrap(a_i − b_i)|.
fn distance(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    (0..6).map(|i| wrap_angle(a[i] - b[i]).abs()).fold(0.0, f64::max)
}

/// Whether every one of `a` is within [`SAME_TOL`] of one of `b`, and back.
fn same_sets(a: &[[f64; 6]], b: &[[f64; 6]]) -> bool {
    let covered = |x: &[[f64; 6]], y: &[[f64; 6]]| x.iter().all(|p| y.iter().any(|s| distance(p, s) <= SAME_TOL));
    covered(a, b) && covered(b, a)
}

/// Whether q, or q ± 2π joint by joint, is within the limits of `table`.
fn within_limits(table: &DhTable, q: &[f64; 6]) -> bool {
    let two_pi = 2.0 * std::f64::consts::PI;
    table.joints.iter().zip(q).all(|(j, &x)| {
        j.limits.map_or(true, |[lo, hi]| [x, x + two_pi, x - two_pi].iter().any(|y| (lo..=hi).contains(y)))
    })
}

/// At each configuration of `table`: the peer (`peer`, in the convention `theirs`)
/// reproduces K(q) through `forward`; every solution of its `inverse` reproduces K(q);
/// those within the limits are our `ik_all` solutions. Returns the solutions found
/// (ours, theirs within the limits, theirs).
fn compare(table: &DhTable, peer: &Parameters) -> [usize; 3] {
    let ours_p = opw::opw_parameters(table).unwrap();
    let chain = DhChain::<f64, 6>::from_table(table).unwrap();
    let opw = OPWKinematics::new(*peer);
    let mut found = [0; 3];
    for q in cycle::configurations::<6>(table, COUNT, SEED) {
        let target = chain.fk(&q);
        let q_peer = opw::convert(&ours_p, peer, &q.into());
        let k = opw.forward(&q_peer).to_homogeneous();
        assert!((k - target).amax() <= FK_TOL, "forward at q = {q:?}: {k} against our {target}");
        let theirs: Vec<[f64; 6]> =
            opw.inverse(&chain.fk_isometry(&q)).iter().map(|s| opw::convert(peer, &ours_p, s)).collect();
        for s in &theirs {
            assert!(reaches(&chain.fk(&SVector::from(*s)), &target), "q = {q:?}: the peer's {s:?} misses K(q)");
        }
        let within: Vec<[f64; 6]> = theirs.iter().copied().filter(|s| within_limits(table, s)).collect();
        let ours: Vec<[f64; 6]> = chain.ik_all(&target).unwrap().iter().map(|s| (*s).into()).collect();
        assert!(same_sets(&ours, &within), "q = {q:?}: ik_all {ours:?}, the peer within the limits {within:?}");
        for (n, x) in found.iter_mut().zip([ours.len(), within.len(), theirs.len()]) {
            *n += x;
        }
    }
    found
}

#[test]
fn the_puma_in_its_opw_parameters_has_our_k_and_our_ik_all_solutions_within_the_limits() {
    let table = table("puma560");
    let [ours, within, theirs] = compare(&table, &opw::opw_parameters(&table).unwrap());
    assert_eq!(ours, within);
    // The limits (q_2 ∈ [−45°, 225°], q_5 ∈ ±100°, …) cut some of the peer's solutions.
    assert!(ours < theirs, "{ours} of {theirs}");
}

#[test]
fn the_irb2400_in_the_peers_own_parameters_has_our_k_and_exactly_our_ik_all_solutions() {
    let [ours, within, theirs] = compare(&irb2400(), &Parameters::irb2400_10());
    // No limits: every solution of the peer is one of ours and back.
    assert_eq!([ours, within], [theirs, theirs]);
    assert!(theirs > 4 * COUNT, "{theirs} solutions for {COUNT} poses");
}

#[test]
fn converting_there_and_back_is_the_identity_mod_2pi() {
    let ours = opw::opw_parameters(&irb2400()).unwrap();
    let builtin = Parameters::irb2400_10();
    for q in cycle::configurations::<6>(&irb2400(), COUNT, SEED) {
        let q: [f64; 6] = q.into();
        let back = opw::convert(&builtin, &ours, &opw::convert(&ours, &builtin, &q));
        assert!(distance(&back, &q) < 1e-14, "{q:?} → {back:?}");
    }
}

#[test]
fn tables_outside_the_layout_say_which_condition_fails() {
    let ur5 = opw::opw_parameters(&table("ur5")).unwrap_err();
    assert!(ur5.contains("α_3 is 0°, not -90°"), "{ur5}");
    let scara = opw::opw_parameters(&table("scara")).unwrap_err();
    assert!(scara.contains("not a 6-joint"), "{scara}");
    let stanford = opw::opw_parameters(&table("stanford")).unwrap_err();
    assert!(stanford.contains("α_1 is -90°, not 90°"), "{stanford}");
    let mut slide = table("puma560");
    slide.joints[2].kind = denavit::JointKind::Prismatic;
    let slide = opw::opw_parameters(&slide).unwrap_err();
    assert!(slide.contains("joint 3 is prismatic"), "{slide}");
}
