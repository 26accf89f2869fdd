//! The reference evaluator against Pinocchio's numbers for the URDFs of `robots/urdf/`
//! (`<robot>.pinocchio.json`): two implementations that share nothing but the URDF.

mod common;

use common::{jacobian_errors, pose_errors, Fixture, Scales, Worst, ROBOTS};

/// The agreement required, relative to the chain's scales.
const TOLERANCE: f64 = 1e-9;

#[test]
fn every_urdf_has_an_entry_and_a_fixture() {
    let named: Vec<&str> = ROBOTS.iter().map(|r| r.file).collect();
    for file in common::urdf_files() {
        assert!(named.contains(&file.as_str()), "robots/urdf/{file} has no entry in tests/urdf/tests/common ROBOTS");
    }
    for robot in &ROBOTS {
        let fixture = Fixture::of(robot).unwrap_or_else(|| panic!("{}: no fixture", robot.name));
        assert_eq!((fixture.urdf.as_str(), fixture.root.as_str(), fixture.tip.as_str()), (robot.file, robot.root, robot.tip));
        assert_eq!(fixture.joints, robot.joints, "{}: the chain's joints", robot.name);
        assert_eq!(fixture.states.len(), 20, "{}: states", robot.name);
    }
}

#[test]
fn the_reference_agrees_with_pinocchio() {
    for robot in &ROBOTS {
        let fixture = Fixture::of(robot).expect("a fixture");
        let r = robot.reference();
        let s = Scales::of(&r);
        let mut worst = Worst::default();
        for (k, st) in fixture.states.iter().enumerate() {
            let what = || format!("state {k}");
            let (ep, er) = pose_errors(&r.fk(&st.q), &st.tip_pose);
            worst.see("K position / L", ep / s.length, what);
            worst.see("K rotation", er, what);
            let (ev, ew) = jacobian_errors(&r.jacobian(&st.q), &st.jacobian);
            worst.see("J_v / L", ev / s.length, what);
            worst.see("J_ω", ew, what);
            worst.see("D / D scale", (r.mass_matrix(&st.q) - &st.mass_matrix).amax() / s.inertia, what);
            worst.see("G / G scale", (r.gravity(&st.q) - &st.gravity_torque).amax() / s.gravity, what);
            let tau = r.inverse_dynamics(&st.q, &st.qd, &st.qdd);
            worst.see("τ / τ scale", (&tau - &st.tau).amax() / s.torque(), what);
            let nle = r.inverse_dynamics(&st.q, &st.qd, &vec![0.0; st.q.len()]);
            worst.see("nle / τ scale", (nle - &st.nle).amax() / s.torque(), what);
        }
        worst.print(&format!("reference vs Pinocchio, {} ({} states)", robot.name, fixture.states.len()));
        for name in ["K position / L", "K rotation", "J_v / L", "J_ω", "D / D scale", "G / G scale", "τ / τ scale", "nle / τ scale"] {
            assert!(worst.get(name) < TOLERANCE, "{}: {name} {:e}", robot.name, worst.get(name));
        }
    }
}
