//! The URDF loader case by case: the DH rows of each geometric case (skew, intersecting,
//! parallel, anti-parallel, coincident, prismatic), q as the URDF's joint positions,
//! lumping, every kind of bad file at its line and column, and the warnings.

use std::f64::consts::{FRAC_PI_2, PI};
use std::path::Path;

use denavit_runtime::nalgebra::{SVector, Vector2};
use denavit_runtime::urdf::{self, parse_checked, UrdfChain};
use denavit_runtime::{Convention, DhChain, DhTable, Dynamics, JointKind, Kinematics, LoadErrorKind, TableWarning, UrdfWarning};

/// A URDF of links `l0 … ln` and the given joints, each `(name, type, origin, axis)`
/// from `l{i}` to `l{i+1}`; `extra` is put inside `<robot>` after them.
fn robot(joints: &[(&str, &str, &str, &str)], extra: &str) -> String {
    let links: String = (0..=joints.len()).map(|i| format!("  <link name=\"l{i}\"/>\n")).collect();
    let joints: String = joints
        .iter()
        .enumerate()
        .map(|(i, (name, kind, origin, axis))| {
            format!(
                "  <joint name=\"{name}\" type=\"{kind}\">\n    <parent link=\"l{i}\"/>\n    <child link=\"l{}\"/>\n    <origin {origin}/>\n    <axis xyz=\"{axis}\"/>\n  </joint>\n",
                i + 1
            )
        })
        .collect();
    format!("<robot name=\"test\">\n{links}{joints}{extra}</robot>\n")
}

fn chain(tip: &str, convention: Convention) -> UrdfChain<'_> {
    UrdfChain { root: None, tip, convention }
}

/// The table of `source` (chain l0 → `tip`), after checking that it reproduces the URDF
/// multiplied out, in both conventions.
fn table(source: &str, tip: &str) -> DhTable {
    for convention in [Convention::Standard, Convention::Modified] {
        let (_, report) = parse_checked(source, None, &chain(tip, convention), 200).unwrap_or_else(|e| panic!("{e}"));
        assert!(report.worst < 1e-14, "{convention:?}: K(q) off the URDF by {:e}", report.worst);
    }
    urdf::parse(source, None, &chain(tip, Convention::Standard)).unwrap().table
}

/// The rows' (θ, d, a, α).
fn rows(t: &DhTable) -> Vec<[f64; 4]> {
    t.joints.iter().map(|j| j.params()).collect()
}

fn close(got: &[[f64; 4]], want: &[[f64; 4]]) {
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(want) {
        assert!(g.iter().zip(w).all(|(a, b)| (a - b).abs() < 1e-14), "rows {got:?}, expected {want:?}");
    }
}

#[test]
fn skew_axes_take_their_common_normal() {
    // Axis 1 along z through the origin, axis 2 along x, 0.4 m up and 0.3 m over in y:
    // the normal runs along y, a1 = 0.3 (x₁ = +y keeps θ₁ = 90° from x₀ = x), α1 = 90°.
    let t = table(&robot(&[("j1", "revolute", "xyz=\"0 0 0\"", "0 0 1"), ("j2", "revolute", "xyz=\"0 0.3 0.4\"", "1 0 0")], ""), "l2");
    assert_eq!(t.joints[0].params()[1..3], [0.4, 0.3]);
    assert!((t.joints[0].theta - FRAC_PI_2).abs() < 1e-15 && (t.joints[0].alpha - FRAC_PI_2).abs() < 1e-15);
}

#[test]
fn intersecting_axes_have_no_length() {
    let t = table(&robot(&[("j1", "revolute", "xyz=\"0 0 0\"", "0 0 1"), ("j2", "revolute", "xyz=\"0 0 0.5\"", "0 1 0")], ""), "l2");
    close(&rows(&t)[..1], &[[0.0, 0.5, 0.0, -FRAC_PI_2]]);
}

#[test]
fn parallel_axes_keep_d_zero_and_anti_parallel_ones_turn_by_pi() {
    let t = table(
        &robot(
            &[
                ("j1", "revolute", "xyz=\"0 0 0\"", "0 0 1"),
                ("j2", "revolute", "xyz=\"0.5 0 0.2\"", "0 0 1"),
                ("j3", "continuous", "xyz=\"0.4 0 0.1\"", "0 0 -1"),
            ],
            "",
        ),
        "l3",
    );
    // d1 = d2 = 0 (each normal through the previous frame's origin); frame 3 sits at the
    // tip, 0.3 m up, which is −0.3 along z₂ = −z, and turns back to +z (α3 = π).
    close(&rows(&t), &[[0.0, 0.0, 0.5, 0.0], [0.0, 0.0, 0.4, PI], [0.0, -0.3, 0.0, PI]]);
    assert_eq!(t.joints[2].limits, None, "a continuous joint has no limits");
}

#[test]
fn coincident_axes_have_neither_length_nor_twist() {
    let t = table(&robot(&[("j1", "revolute", "xyz=\"0 0 0.1\"", "0 0 1"), ("j2", "revolute", "xyz=\"0 0 0.3\"", "0 0 1")], ""), "l2");
    close(&rows(&t), &[[0.0, 0.0, 0.0, 0.0], [0.0, 0.4, 0.0, 0.0]]);
}

#[test]
fn a_prismatic_joint_moves_d_and_takes_the_line_through_the_next_axis() {
    // A slide along z at x = 0.7, then a revolute axis along z at x = 0.2: the slide's
    // line is put on the revolute axis, so a1 = 0 and the 0.2 m is the base's.
    let source = robot(&[("s", "prismatic", "xyz=\"0.7 0 0\"", "0 0 1"), ("r", "revolute", "xyz=\"-0.5 0 0.3\"", "0 0 1")], "");
    let t = table(&source, "l2");
    assert_eq!(t.joints[0].kind, JointKind::Prismatic);
    assert_eq!((t.joints[0].a, t.joints[1].a), (0.0, 0.0));
    let base = t.base.expect("a base").xyz;
    assert!((base[0] - 0.2).abs() < 1e-15 && base[1..] == [0.0, 0.0], "{base:?}");
}

#[test]
fn q_is_the_urdfs_joint_position_with_its_sign() {
    // An axis along −z: q turns the link clockwise seen from above, so the tip at
    // (1, 0, 0) moves to (cos q, −sin q, 0).
    let source = robot(&[("j", "revolute", "xyz=\"0 0 0\"", "0 0 -1"), ("tip", "fixed", "xyz=\"1 0 0\"", "1 0 0")], "");
    let t = table(&source, "l2");
    let k = DhChain::<f64, 1>::from_table(&t).unwrap().fk(&SVector::from([0.3]));
    assert!((k[(0, 3)] - 0.3f64.cos()).abs() < 1e-15 && (k[(1, 3)] + 0.3f64.sin()).abs() < 1e-15, "{k}");
}

#[test]
fn a_mass_on_a_fixed_joint_is_lumped_into_its_link() {
    // A pendulum about y: the massless arm l1 carries, through a fixed joint, a 2 kg
    // point mass 0.5 m out along x. q turns x towards −z about +y, so the height is
    // −l sin q and G = ∂V/∂q = −m g l cos q.
    let mass = "<inertial><origin xyz=\"0.1 0 0\" rpy=\"0.3 0.2 0.1\"/><mass value=\"2\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>";
    let source = robot(&[("j", "revolute", "xyz=\"0 0 0\"", "0 1 0"), ("weld", "fixed", "xyz=\"0.4 0 0\"", "1 0 0")], "")
        .replace("<link name=\"l2\"/>", &format!("<link name=\"l2\">{mass}</link>"));
    let t = table(&source, "l1");
    assert_eq!(t.joints[0].inertial.map(|i| i.mass), Some(2.0));
    let arm = DhChain::<f64, 1>::from_table(&t).unwrap();
    for q in [0.0, 0.4, -1.1] {
        let g = arm.gravity(&SVector::from([q]))[0];
        assert!((g + 2.0 * 9.81 * 0.5 * q.cos()).abs() < 1e-13, "G({q}) = {g}");
    }
}

#[test]
fn a_chain_without_inertials_is_kinematics_only() {
    let t = table(&robot(&[("j1", "revolute", "xyz=\"0 0 0\"", "0 0 1")], ""), "l1");
    assert!(t.joints.iter().all(|j| j.inertial.is_none()));
}

#[test]
fn off_chain_joints_are_held_with_a_warning_and_their_mass_lumped() {
    let finger = "  <link name=\"finger\"><inertial><mass value=\"0.5\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n  <joint name=\"grip\" type=\"prismatic\"><parent link=\"l1\"/><child link=\"finger\"/><origin xyz=\"1 0 0\"/><axis xyz=\"0 1 0\"/></joint>\n";
    let source = robot(&[("j1", "revolute", "xyz=\"0 0 0\"", "0 0 1"), ("j2", "revolute", "xyz=\"1 0 0\"", "0 0 1")], finger);
    let loaded = urdf::parse(&source, None, &chain("l2", Convention::Standard)).unwrap();
    let held: Vec<_> = loaded.warnings.iter().filter(|w| w.warning == TableWarning::Urdf(UrdfWarning::HeldAtZero)).collect();
    assert_eq!(held.len(), 1);
    assert!(held[0].message.contains("`grip`") && held[0].message.contains("`finger`") && held[0].message.contains("`j1`"), "{}", held[0].message);
    assert_eq!(loaded.table.joints[0].inertial.map(|i| i.mass), Some(0.5));
    assert_eq!(loaded.table.joints[1].inertial.map(|i| i.mass), Some(0.0), "a link without <inertial> is massless");
}

#[test]
fn an_unnormalised_axis_is_normalised_with_a_warning() {
    let source = robot(&[("j1", "revolute", "xyz=\"0 0 0\"", "0 0 2")], "");
    let loaded = urdf::parse(&source, None, &chain("l1", Convention::Standard)).unwrap();
    let w = &loaded.warnings[0];
    assert_eq!((w.warning, w.line), (TableWarning::Urdf(UrdfWarning::AxisNormalised), 8));
    assert!(w.to_string().contains("joint `j1`: `<axis>` has length 2"), "{w}");
    let k = DhChain::<f64, 1>::from_table(&loaded.table).unwrap().fk(&SVector::from([0.0]));
    assert_eq!(k, denavit_runtime::nalgebra::Matrix4::identity(), "the unit axis, not twice it");
}

#[test]
fn nearly_parallel_axes_stay_exact_with_a_warning_naming_the_pair() {
    // Calibration-sized: 1e-3 rad between two axes 0.5 m apart.
    let source = robot(&[("j1", "revolute", "xyz=\"0 0 0\"", "0 0 1"), ("j2", "revolute", "xyz=\"0.5 0 0\" rpy=\"0 0.001 0\"", "0 0 1")], "");
    let (loaded, report) = parse_checked(&source, None, &chain("l2", Convention::Standard), 200).unwrap();
    assert!(report.worst < 1e-12, "{}", report.worst);
    let w = loaded.warnings.iter().find(|w| w.warning == TableWarning::Urdf(UrdfWarning::NearlyParallel)).expect("a warning");
    assert!(w.message.contains("`j1` and `j2`") && w.message.contains("1.0e-3 rad"), "{}", w.message);
    assert!(loaded.table.joints[1].d.abs() > 100.0, "the exact normal lies far away");
}

/// `source`'s one error for chain l0 → `tip`, as `line:column: message`.
fn error(source: &str, tip: &str) -> String {
    let e = urdf::parse(source, None, &chain(tip, Convention::Standard)).expect_err("rejected");
    assert_eq!(e.iter().count(), 1, "{e}");
    e.to_string()
}

#[test]
fn bad_values_are_errors_at_their_line_and_column() {
    let two = [("j1", "revolute", "xyz=\"0 0 0\"", "0 0 1"), ("j2", "revolute", "xyz=\"1 0 0\"", "0 0 1")];
    let ok = robot(&two, "");
    assert_eq!(error(&ok.replace("xyz=\"1 0 0\"", "xyz=\"1 0\""), "l2"), "14:18: joint `j2`: `<origin>`: `xyz`: expected 3 finite numbers, found \"1 0\"");
    assert_eq!(error(&ok.replace("xyz=\"1 0 0\"", "xyz=\"one 0 0\""), "l2"), "14:18: joint `j2`: `<origin>`: `xyz`: expected 3 finite numbers, found \"one 0 0\"");
    assert!(error(&ok.replace("xyz=\"1 0 0\"", "xyz=\"${a} 0 0\""), "l2").contains("run xacro first"));
    assert_eq!(error(&ok.replace("<parent link=\"l1\"/>", "<parent link=\"l9\"/>"), "l2"), "12:19: joint `j2`: parent link `l9` does not exist; the nearest names: `l0`, `l1`, `l2`");
    assert_eq!(error(&ok.replace("type=\"revolute\">\n    <parent link=\"l1\"", "type=\"hinge\">\n    <parent link=\"l1\""), "l2"), "11:26: joint `j2`: unknown `type` `hinge`; expected revolute, continuous, prismatic, fixed, floating or planar");
    assert_eq!(error(&ok.replace("<axis xyz=\"0 0 1\"/>\n  </joint>\n</robot>", "<axis xyz=\"0 0 0\"/>\n  </joint>\n</robot>"), "l2"), "15:16: joint `j2`: `<axis>` is zero; expected a direction");
    assert_eq!(error(&ok.replace("<axis xyz=\"0 0 1\"/>\n  </joint>\n</robot>", "<axis/>\n  </joint>\n</robot>"), "l2"), "15:5: joint `j2`: `<axis>`: no `xyz`; expected 3 finite numbers");
    assert!(error(&ok.replace("<link name=\"l1\"/>", "<link name=\"l1\"><inertial><mass value=\"1\"/></inertial></link>"), "l2").starts_with("3:19: link `l1`: `<inertial>` has no `<inertia>`"));
}

#[test]
fn a_broken_tree_is_an_error_naming_it() {
    let two = [("j1", "revolute", "xyz=\"0 0 0\"", "0 0 1"), ("j2", "revolute", "xyz=\"1 0 0\"", "0 0 1")];
    let ok = robot(&two, "");
    let twice = urdf::parse(&ok.replace("<link name=\"l2\"/>", "<link name=\"l1\"/>"), None, &chain("l1", Convention::Standard)).unwrap_err();
    assert_eq!(twice.to_string(), "4:15: duplicate link name `l1`\n13:18: joint `j2`: child link `l2` does not exist; the nearest names: `l0`, `l1`");
    assert!(error(&ok.replace("name=\"j2\"", "name=\"j1\""), "l2").starts_with("11:16: duplicate joint name `j1`"));
    let cycle = ok.replace("<parent link=\"l0\"/>", "<parent link=\"l2\"/>");
    assert!(error(&cycle, "l2").contains("closes a cycle"), "{}", error(&cycle, "l2"));
    assert_eq!(error(&ok, "l7"), "unknown link `l7`; the nearest names: `l0`, `l1`, `l2`");
    let upside = urdf::parse(&ok, None, &UrdfChain { root: Some("l2"), tip: "l0", convention: Convention::Standard }).unwrap_err();
    assert_eq!(upside.to_string(), "link `l0` is not below link `l2`; the tip must be a descendant of the root");
    let mimic = ok.replace("<axis xyz=\"0 0 1\"/>\n  </joint>\n</robot>", "<axis xyz=\"0 0 1\"/>\n    <mimic joint=\"j1\"/>\n  </joint>\n</robot>");
    assert_eq!(error(&mimic, "l2"), "16:5: joint `j2` on the chain is a mimic joint; expected an independent joint (a mimic joint has no variable of its own)");
    assert!(error(&ok.replace("\"j2\" type=\"revolute\"", "\"j2\" type=\"floating\""), "l2").starts_with("11:26: joint `j2` on the chain is floating"));
    assert_eq!(error(&robot(&[("w", "fixed", "xyz=\"0 0 0\"", "1 0 0")], ""), "l1"), "the chain has no revolute, continuous or prismatic joint; expected at least one");
}

#[test]
fn xml_that_is_not_urdf_and_xacro_are_errors() {
    assert!(error("<robot name=\"x\"><link name=\"a\"></robot>", "a").starts_with("1:32: not a URDF file: expected 'link' tag, not 'robot'"), "{}", error("<robot name=\"x\"><link name=\"a\"></robot>", "a"));
    assert_eq!(error("<sdf version=\"1.6\"/>", "a"), "1:1: expected a `<robot>` element, found `<sdf>`");
    let xacro = "<robot name=\"x\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n  <xacro:property name=\"l\" value=\"1\"/>\n</robot>";
    assert_eq!(error(xacro, "a"), "2:3: `xacro:property` is xacro markup; run xacro first (`xacro robot.urdf.xacro > robot.urdf`)");
    assert!(error("<robot name=\"x\">\n  <xacro:macro name=\"m\"/>\n</robot>", "a").contains("run xacro first"));
    let e = urdf::read(Path::new("robot.urdf.xacro"), &chain("a", Convention::Standard)).unwrap_err();
    assert!(e.to_string().starts_with("robot.urdf.xacro: a xacro file; run xacro first"), "{e}");
    let e = DhTable::from_urdf_path("no/such.urdf", None, "a").unwrap_err();
    assert_eq!(e.to_string(), "no/such.urdf: cannot read the URDF file: no such file");
    assert!(matches!(e.first().kind, LoadErrorKind::Io(_)));
}

#[test]
fn every_problem_of_a_file_is_reported_at_once() {
    let two = [("j1", "revolute", "xyz=\"0 0 x\"", "0 0 1"), ("j2", "revolute", "xyz=\"1 0 0\" rpy=\"a b c\"", "0 0 1")];
    let e = urdf::parse(&robot(&two, ""), None, &chain("l2", Convention::Standard)).unwrap_err();
    let lines: Vec<String> = e.iter().map(|e| format!("{}:{}", e.line, e.column)).collect();
    assert_eq!(lines, ["8:18", "14:30"], "{e}");
}

#[test]
fn from_urdf_str_and_path_give_the_same_standard_table() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/urdf");
    let text = std::fs::read_to_string(dir.join("twodofs.urdf")).unwrap();
    let a = DhTable::from_urdf_str(&text, None, "Tip").unwrap();
    let b = DhTable::from_urdf_path(dir.join("twodofs.urdf"), None, "Tip").unwrap();
    assert!(a.same_model(&b) && a.convention == Convention::Standard && a.dof() == 2);
    let k = DhChain::<f64, 2>::from_table(&a).unwrap().fk(&Vector2::new(0.1, 0.2));
    assert!(k.iter().all(|x| x.is_finite()));
}
