//! The generated closed-form solver of every robot in `robots/` in a family, checked
//! against the runtime twin at many configurations (the expansion-time self-check runs
//! at a few), and the tables in no family refused with the runtime's reason.

use denavit_codegen::ik;
use denavit_runtime::closed_form::IkFamily;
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
        assert_eq!(e.to_string(), "no closed-form family has 7 joints: planar arms have 2 to 4, a spherical wrist arm 6");
    }
}

#[path = "../../runtime/tests/support/family_tables.rs"]
mod family_tables;

use denavit_runtime::Convention;
use family_tables::{planar_table, three_parallel_table, wrist_table};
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

    #[test]
    fn random_planar_and_scara_tables(v in proptest::collection::vec(-1.0f64..1.0, 32), modified: bool, n in 2usize..=4, at in 0usize..4) {
        let family = match n {
            2 => IkFamily::Planar2R,
            3 => IkFamily::Planar3R,
            _ => IkFamily::Scara,
        };
        agrees(&planar_table(convention(modified), &v, n, at), family)?;
    }
}
