//! What the loader must refuse or flag, each on a small URDF checked by the reference
//! too: mimic, floating and planar joints on the chain, an unknown tip, a tip not below
//! the root; a chain without inertials gives a kinematics-only table; a movable joint off
//! the chain is held at 0 with a warning and its link's mass lumped (checked by G).

mod common;

use denavit_runtime::nalgebra::SVector;
use denavit_runtime::urdf::{self, UrdfChain};
use denavit_runtime::{Convention, DhChain, DhTable, Dynamics, TableWarning, UrdfWarning};
use denavit_urdf_tests::reference::Reference;

/// base → l1 (revolute j1, axis z) → l2 (`j2_type` j2, axis y, 0.5 m along x) → l3
/// (fixed, 0.3 m along x); `extra` is put inside j2 (a `<mimic>`), `inertials` says
/// whether l1, l2 and l3 have one.
fn arm(j2_type: &str, extra: &str, inertials: bool) -> String {
    let inertial = |m: f64| {
        if inertials {
            format!(r#"<inertial><origin xyz="0.1 0 0"/><mass value="{m}"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#)
        } else {
            String::new()
        }
    };
    format!(
        r#"<robot name="arm">
  <link name="base"/>
  <link name="l1">{}</link>
  <link name="l2">{}</link>
  <link name="l3">{}</link>
  <link name="side"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="{j2_type}"><origin xyz="0.5 0 0"/><parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>{extra}</joint>
  <joint name="j3" type="fixed"><origin xyz="0.3 0 0"/><parent link="l2"/><child link="l3"/></joint>
  <joint name="side_joint" type="fixed"><origin xyz="0 0.2 0"/><parent link="base"/><child link="side"/></joint>
</robot>"#,
        inertial(1.0),
        inertial(2.0),
        inertial(0.5)
    )
}

fn standard<'a>(root: Option<&'a str>, tip: &'a str) -> UrdfChain<'a> {
    UrdfChain { root, tip, convention: Convention::Standard }
}

#[test]
fn the_arm_itself_loads() {
    for convention in [Convention::Standard, Convention::Modified] {
        let loaded = urdf::parse(&arm("revolute", "", true), None, &UrdfChain { root: None, tip: "l3", convention }).expect("loads");
        assert_eq!(loaded.table.dof(), 2);
        assert!(loaded.table.has_dynamics());
    }
}

#[test]
fn joints_the_chain_cannot_have_are_errors() {
    let mimic = arm("revolute", r#"<mimic joint="j1" multiplier="2"/>"#, true);
    for (what, text) in [("mimic", mimic), ("floating", arm("floating", "", true)), ("planar", arm("planar", "", true))] {
        let e = DhTable::from_urdf_str(&text, None, "l3").expect_err(what).to_string();
        assert!(e.contains("j2"), "{what}: the error names the joint: {e}");
    }
}

#[test]
fn links_that_are_not_a_chain_are_errors() {
    let text = arm("revolute", "", true);
    let unknown = DhTable::from_urdf_str(&text, None, "l4").expect_err("unknown tip").to_string();
    assert!(unknown.contains("l4"), "{unknown}");
    // `side` hangs off the root: not below l1.
    let not_below = DhTable::from_urdf_str(&text, Some("l1"), "side").expect_err("tip not below the root").to_string();
    assert!(not_below.contains("side"), "{not_below}");
    assert!(DhTable::from_urdf_str(&text, Some("nowhere"), "l3").is_err());
}

#[test]
fn a_chain_without_inertials_is_kinematics_only() {
    let text = arm("revolute", "", false);
    assert!(!Reference::from_urdf_str(&text, None, "l3").unwrap().has_inertial_data());
    let table = DhTable::from_urdf_str(&text, None, "l3").expect("loads");
    assert_eq!(table.dof(), 2);
    assert!(table.joints.iter().all(|j| j.inertial.is_none()), "{table:?}");
    assert!(!DhChain::<f64, 2>::from_table(&table).unwrap().has_dynamics());
}

/// With the tip at l2, j3's l3 (0.5 kg) hangs off the chain through a fixed joint, and
/// with j2 off the chain (tip l1) l2 and l3 are held at 0: both lumped. G of j1 about z
/// is 0 (gravity along the axis); so G is checked at j2 for the first and by the
/// reference, which sums every link, for both.
#[test]
fn links_off_the_chain_are_lumped() {
    let text = arm("revolute", "", true);
    for tip in ["l2", "l1"] {
        let r = Reference::from_urdf_str(&text, None, tip).unwrap();
        let loaded = urdf::parse(&text, None, &standard(None, tip)).expect("loads");
        let held = loaded.warnings.iter().any(|w| w.warning == TableWarning::Urdf(UrdfWarning::HeldAtZero));
        assert_eq!(held, tip == "l1", "{tip}: the warning of a joint held at 0: {:?}", loaded.warnings);
        assert!(loaded.table.has_dynamics());
        let mass: f64 = loaded.table.joints.iter().map(|j| j.inertial.as_ref().map_or(0.0, |i| i.mass)).sum();
        assert!((mass - 3.5).abs() < 1e-15, "{tip}: total mass {mass}");
        let q = [0.4, -0.7];
        let g = match tip {
            "l2" => DhChain::<f64, 2>::from_table(&loaded.table).unwrap().gravity(&SVector::from(q)).as_slice().to_vec(),
            _ => DhChain::<f64, 1>::from_table(&loaded.table).unwrap().gravity(&SVector::from([q[0]])).as_slice().to_vec(),
        };
        let expected = r.gravity(&q[..r.dof()]);
        for (a, b) in g.iter().zip(expected.iter()) {
            assert!((a - b).abs() < 1e-12, "{tip}: G {g:?}, expected {expected}");
        }
    }
    // j2's torque at q2: the 2 kg link (COM at 0.1 m) and the 0.5 kg one (COM at 0.4 m)
    // about y: τ = −g (2·0.1 + 0.5·0.4) cos q2 (z of the COMs is −x sin q2).
    let r = Reference::from_urdf_str(&text, None, "l2").unwrap();
    let q2: f64 = -0.7;
    assert!((r.gravity(&[0.4, q2])[1] + 9.81 * (2.0 * 0.1 + 0.5 * 0.4) * q2.cos()).abs() < 1e-12);
}
