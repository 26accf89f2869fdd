//! The generated closed-form solver of every robot in `robots/` in a family, checked
//! against the runtime twin at many configurations (the expansion-time self-check runs
//! at a few), and the tables in no family refused with the runtime's reason.

use denavit_codegen::ik;
use denavit_runtime::closed_form::{ClosedFormIkError, IkFamily};
use denavit_runtime::DhTable;

fn robot(name: &str) -> DhTable {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../robots/{name}.toml"));
    DhTable::from_path(&path).unwrap()
}

#[test]
fn every_family_agrees_with_the_runtime_twin() {
    let families = [
        ("planar2r", IkFamily::Planar2R),
        ("planar3r", IkFamily::Planar3R),
        ("scara", IkFamily::Scara),
        ("puma560", IkFamily::SphericalWrist),
        ("stanford", IkFamily::SphericalWrist),
        ("ur5", IkFamily::ThreeParallel),
        ("so100", IkFamily::PanPitchRoll),
    ];
    for (name, family) in families {
        let table = robot(name);
        let model = ik::model(&table).unwrap();
        assert_eq!(model.family, family, "{name}");
        ik::check(&table, &model, 500).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn seven_joints_have_no_closed_form() {
    for name in ["iiwa7", "panda"] {
        let e = ik::model(&robot(name)).unwrap_err();
        assert_eq!(e.to_string(), "no closed-form family has 7 joints: planar arms have 2 to 4, a pan–pitch–roll arm 5, a spherical wrist arm 6");
    }
}

/// A 5-joint table outside the family names the cells that decide it.
#[test]
fn five_joints_outside_the_family_name_their_cells() {
    let mut table = robot("so100");
    table.joints[2].alpha = 0.01;
    let e = ik::model(&table).unwrap_err();
    assert_eq!(ik::explain(&table, &e), "a 5-joint arm needs axes 2, 3, 4 parallel: axes 2 and 4 are 0.01 rad apart (alpha2 = 0 rad, alpha3 = 0.01 rad)");
    let mut table = robot("so100");
    table.joints[3].alpha += 0.01;
    let e = ik::model(&table).unwrap_err();
    assert_eq!(ik::explain(&table, &e), "a 5-joint arm needs axis 5 normal to axes 2, 3, 4: it is 0.01 rad off (alpha4 = 1.580796 rad)");
    let mut table = robot("so100");
    table.joints[0].alpha = 0.0;
    let e = ik::model(&table).unwrap_err();
    assert_eq!(ik::explain(&table, &e), "axes 2, 3, 4 are parallel, but so are axes 1 and 2 (alpha1 = 0 rad)");
}

#[test]
fn iiwa_with_a1_or_a3_held_agrees_with_the_runtime_twin() {
    let table = robot("iiwa7");
    for free in [0, 2] {
        let model = ik::model_free(&table, free).unwrap();
        assert_eq!((model.family, model.free), (IkFamily::SphericalWrist, Some(free)));
        ik::check_free(&table, &model, 500).unwrap_or_else(|e| panic!("A{} held: {e}", free + 1));
    }
}

#[test]
fn held_joints_the_generator_does_not_solve_say_why() {
    let iiwa = robot("iiwa7");
    // A2 between the meeting shoulder axes (the runtime solves it), A4 with the shoulder
    // on the elbow axis, A5–A7 inside the wrist.
    assert_eq!(ik::model_free(&iiwa, 1).unwrap_err(), ClosedFormIkError::HeldJointPlacement { joint: 2 });
    assert!(matches!(ik::model_free(&iiwa, 3), Err(ClosedFormIkError::ShoulderOnAxis3 { .. })));
    for free in 4..7 {
        assert!(ik::model_free(&iiwa, free).is_err(), "A{} held", free + 1);
    }
    assert_eq!(ik::model_free(&iiwa, 7).unwrap_err(), ClosedFormIkError::NoSuchJoint { joint: 8 });
    for free in 0..7 {
        assert!(ik::model_free(&robot("panda"), free).is_err(), "Panda, joint {} held", free + 1);
    }
    assert_eq!(ik::model_free(&robot("puma560"), 2).unwrap_err(), ClosedFormIkError::JointCount { dof: 6 });
}

#[path = "../../runtime/tests/support/family_tables.rs"]
mod family_tables;

use denavit_runtime::Convention;
use family_tables::{held_table, pan_pitch_roll_table, planar_table, three_parallel_table, wrist_table};
use proptest::prelude::*;

fn convention(modified: bool) -> Convention {
    if modified {
        Convention::Modified
    } else {
        Convention::Standard
    }
}

/// The generated solver of `table` in `family` equals the runtime twin's at 20 poses.
fn agrees(table: &DhTable, family: IkFamily) -> Result<(), TestCaseError> {
    let model = ik::model(table).map_err(|e| TestCaseError::fail(format!("{e}: {table:?}")))?;
    prop_assert_eq!(model.family, family);
    ik::check(table, &model, 20).map_err(|e| TestCaseError::fail(format!("{e}: {table:?}")))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, rng_seed: proptest::test_runner::RngSeed::Fixed(0x9e4e_1c), ..ProptestConfig::default() })]
    #[test]
    fn random_spherical_wrist_tables(v in proptest::collection::vec(-1.0f64..1.0, 32), modified: bool, prismatic: bool, parallel: bool) {
        // Axes 2 ∥ 3 decouple with a revolute joint 3 only.
        agrees(&wrist_table(convention(modified), &v, prismatic, parallel && !prismatic), IkFamily::SphericalWrist)?;
    }

    #[test]
    fn random_three_parallel_tables(v in proptest::collection::vec(-1.0f64..1.0, 32), modified: bool) {
        agrees(&three_parallel_table(convention(modified), &v), IkFamily::ThreeParallel)?;
    }

    /// 5R pan–pitch–roll tables (the SO-100 class), the arm's plane through axis 1 or
    /// beside it, the tool point off the roll axis, both conventions, base and tool.
    #[test]
    fn random_pan_pitch_roll_tables(v in proptest::collection::vec(-1.0f64..1.0, 32), modified: bool, through_axis_1: bool) {
        agrees(&pan_pitch_roll_table(convention(modified), &v, through_axis_1), IkFamily::PanPitchRoll)?;
    }

    #[test]
    fn random_planar_and_scara_tables(v in proptest::collection::vec(-1.0f64..1.0, 32), modified: bool, n in 2usize..=4, at in 0usize..4) {
        let family = match n {
            2 => IkFamily::Planar2R,
            3 => IkFamily::Planar3R,
            _ => IkFamily::Scara,
        };
        agrees(&planar_table(convention(modified), &v, n, at), family)?;
    }

    /// 7-joint tables with the held joint before the shoulder, between shoulder and
    /// elbow or between elbow and wrist (`ik_all_free`), both conventions, base and tool.
    #[test]
    fn random_tables_with_a_held_joint(
        v in proptest::collection::vec(-1.0f64..1.0, 32),
        extra in proptest::array::uniform4(-1.0f64..1.0),
        at in prop_oneof![Just(0usize), Just(2), Just(3)],
        modified: bool,
    ) {
        let table = held_table(convention(modified), &v, at, extra);
        let model = ik::model_free(&table, at).map_err(|e| TestCaseError::fail(format!("{e}: {table:?}")))?;
        prop_assert_eq!(model.family, IkFamily::SphericalWrist);
        ik::check_free(&table, &model, 20).map_err(|e| TestCaseError::fail(format!("{e}: {table:?}")))?;
    }
}
