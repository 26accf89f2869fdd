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
