//! `#[robot(urdf = …)]` gives the table `denavit urdf` prints: for every chain of
//! `robots/urdf/README.md`, in both conventions, the macro's `table()` is the loader's
//! table, and the same model as the TOML the CLI writes (`load::to_toml`, as
//! `cli/src/urdf.rs` calls it) read back with `DhTable::from_toml_str`.

// The Panda's fingers are held at 0 with a warning each, as they should be
// (`ui/urdf-warnings.rs` pins the warnings).
#![allow(deprecated)]

use std::path::Path;

use denavit::load::to_toml;
use denavit::urdf::{read_checked, UrdfChain};
use denavit::{Convention, DhChain, DhTable};

/// The loader's table of a chain and the TOML of it, as `denavit urdf` makes them.
fn loaded_and_printed(file: &str, root: &str, tip: &str, convention: Convention) -> (DhTable, String) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    let chain = UrdfChain { root: Some(root), tip, convention };
    let (loaded, report) = read_checked(&path, &chain, 0).unwrap_or_else(|e| panic!("{e}"));
    let header = format!("{}, as a DH table (`denavit urdf`).", loaded.table.source);
    let text = to_toml(&loaded.table, &header, &report.rows);
    (loaded.table, text)
}

/// One test per chain and convention: a robot from the URDF (the path relative to this
/// package, `tests/expansion/`), compared with the loader.
macro_rules! chains {
    ($($test:ident: $robot:ident, $file:tt, $root:tt, $tip:tt, $conv:ident, $n:literal;)*) => {$(
        #[denavit::robot(urdf = $file, root = $root, tip = $tip, convention = $conv)]
        struct $robot;

        #[test]
        fn $test() {
            let convention = if stringify!($conv) == "modified" { Convention::Modified } else { Convention::Standard };
            let (loaded, toml) = loaded_and_printed($file, $root, $tip, convention);
            let table = $robot::table();
            assert_eq!(table, loaded, "the macro's table is the loader's, labels and all");
            let printed = DhTable::from_toml_str(&toml).unwrap_or_else(|e| panic!("{e}\n{toml}"));
            assert!(table.same_model(&printed), "the macro's table\n{table:?}\nis not the model `denavit urdf` prints\n{toml}");
            assert_eq!($robot::chain(), DhChain::<f64, $n>::from_table(&printed).unwrap());
        }
    )*};
}

chains! {
    ur5_standard: Ur5, "../../robots/urdf/ur5_robot.urdf", "base_link", "tool0", standard, 6;
    ur5_modified: Ur5Modified, "../../robots/urdf/ur5_robot.urdf", "base_link", "tool0", modified, 6;
    panda_standard: Panda, "../../robots/urdf/panda.urdf", "panda_link0", "panda_hand_tcp", standard, 7;
    panda_modified: PandaModified, "../../robots/urdf/panda.urdf", "panda_link0", "panda_hand_tcp", modified, 7;
    kinova_standard: Kinova, "../../robots/urdf/kinova.urdf", "base", "j2s6s200_end_effector", standard, 6;
    kinova_modified: KinovaModified, "../../robots/urdf/kinova.urdf", "base", "j2s6s200_end_effector", modified, 6;
    twodofs_standard: TwoDofs, "../../robots/urdf/twodofs.urdf", "world", "Tip", standard, 2;
    twodofs_modified: TwoDofsModified, "../../robots/urdf/twodofs.urdf", "world", "Tip", modified, 2;
}
