//! Tests of the URDF form on the repository's URDFs (`robots/urdf/`): the loader's table,
//! the mistakes of the attribute, and the URDF's warnings on the literal.

use std::path::{Path, PathBuf};

use denavit_runtime::urdf::{self, UrdfChain};
use denavit_runtime::Convention;
use syn::LitStr;

use super::file::Named;
use super::urdf::unfaithful;
use super::{parse_args, Input};
use crate::settings::Settings;

/// The repository's root, which `urdf = "robots/urdf/…"` is relative to here.
fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn parse(args: &str) -> syn::Result<Input> {
    parse_args(syn::parse_str(args).unwrap(), Some(&repo()), "Robot")
}

fn errors(args: &str) -> Vec<String> {
    parse(args).map(|_| ()).unwrap_err().into_iter().map(|e| e.to_string()).collect()
}

/// The chains of `robots/urdf/README.md`: file, root, tip.
const CHAINS: [(&str, &str, &str); 4] = [
    ("ur5_robot.urdf", "base_link", "tool0"),
    ("panda.urdf", "panda_link0", "panda_hand_tcp"),
    ("kinova.urdf", "base", "j2s6s200_end_effector"),
    ("twodofs.urdf", "world", "Tip"),
];

/// The table is exactly the loader's, in both conventions, and the path is the URDF's.
#[test]
fn the_urdf_form_is_the_loaders_table() {
    for (file, root, tip) in CHAINS {
        for (written, convention) in [("standard", Convention::Standard), ("modified", Convention::Modified)] {
            let args =
                format!(r#"urdf = "robots/urdf/{file}", root = "{root}", tip = "{tip}", convention = {written}"#);
            let input = parse(&args).unwrap_or_else(|e| panic!("{args}: {e}"));
            let path = repo().join("robots/urdf").join(file);
            let loaded = urdf::read(&path, &UrdfChain { root: Some(root), tip, convention }).unwrap();
            assert_eq!(input.table, loaded.table, "{args}");
            assert_eq!(input.file.as_deref(), Some(path.as_path()));
        }
    }
    // Without `root`: the URDF's root link (`world`, fixed to `base_link` by the identity).
    let input =
        parse(r#"urdf = "robots/urdf/ur5_robot.urdf", tip = "tool0", ik = "closed_form", listing = true"#).unwrap();
    assert_eq!(input.table.dof(), 6);
    assert!(input.listing && input.closed_form_ik.is_some());
    let input = parse(r#"urdf = "robots/urdf/panda.urdf", tip = "panda_link8", ik_free = "panda_joint3""#).unwrap();
    assert_eq!(input.ik_free.map(|(name, _)| name).as_deref(), Some("panda_joint3"));
}

/// `tip` is required; `tip` and `root` need `urdf`; beside `urdf` only its keys and the
/// generator options, each once.
#[test]
fn urdf_form_mistakes_are_errors() {
    let ur5 = r#"urdf = "robots/urdf/ur5_robot.urdf""#;
    assert_eq!(
        errors(ur5),
        ["`urdf` without `tip`; expected `tip = \"LINK\"`, the URDF link at the chain's end, whose pose K(q) is (e.g. `tip = \"tool0\"`)"]
    );
    let without = |key: &str| {
        format!("`{key}` without `urdf`; `{key}` names a link of the URDF the table is read from, as in `urdf = \"robot.urdf\", tip = \"tool0\"`")
    };
    assert_eq!(errors(r#"tip = "tool0", revolute(q1, 0, 1m, 0)"#), [without("tip")]);
    assert_eq!(errors(r#"file = "robots/scara.toml", root = "base_link""#), [without("root")]);
    assert_eq!(
        errors(&format!(r#"{ur5}, tip = "tool0", file = "robots/scara.toml""#)),
        ["`file` beside `urdf`; the table comes from one of them, a table file (`file`) or a URDF (`urdf`)"]
    );
    assert_eq!(
        errors(&format!(r#"{ur5}, tip = "tool0", name = "ur5", revolute(q1, 0, 1m, 0), tip = "ee_link""#)),
        [
            "`name` beside `urdf`; the URDF holds the whole robot",
            "a row beside `urdf`; the URDF holds the whole robot",
            "duplicate key `tip`",
        ]
    );
}

/// The loader's errors on the literal, the file named as written: an unknown link with
/// the nearest names, a missing file with where it was looked for, a xacro file.
#[test]
fn the_loaders_errors_name_the_file_as_written() {
    let e = errors(r#"urdf = "robots/urdf/ur5_robot.urdf", tip = "tool""#);
    assert_eq!(e.len(), 1);
    assert!(e[0].starts_with("robots/urdf/ur5_robot.urdf: unknown link `tool`; the nearest names: `tool0`"), "{e:?}");
    let e = errors(r#"urdf = "robots/urdf/ur10.urdf", tip = "tool0""#);
    let expected = format!(
        "robots/urdf/ur10.urdf: cannot read the URDF file: no such file; looked for `{}` (`urdf` is relative to CARGO_MANIFEST_DIR, the directory of the package's Cargo.toml)",
        repo().join("robots/urdf/ur10.urdf").display()
    );
    assert_eq!(e, [expected]);
    let e = errors(r#"urdf = "robots/ur5.urdf.xacro", tip = "tool0""#);
    assert_eq!(e, ["robots/ur5.urdf.xacro: a xacro file; run xacro first (`xacro robot.urdf.xacro > robot.urdf`) and read the URDF it prints"]);
}

/// The Panda's fingers, off the chain, are held at 0: a warning each, at the joint's
/// line and column in the URDF.
#[test]
fn held_joints_are_warnings_on_the_literal() {
    let input = parse(r#"urdf = "robots/urdf/panda.urdf", tip = "panda_hand_tcp""#).unwrap();
    let w: Vec<String> = input.warnings.iter().map(|w| format!("{}: {}", w.kind, w.message)).collect();
    assert_eq!(
        w,
        [
            "held_joint: robots/urdf/panda.urdf:334:18: joint `panda_finger_joint1` is not on the chain: held at 0, and link `panda_leftfinger` lumped into the link of joint `panda_joint7`",
            "held_joint: robots/urdf/panda.urdf:342:18: joint `panda_finger_joint2` is not on the chain: held at 0, and link `panda_rightfinger` lumped into the link of joint `panda_joint7`",
        ]
    );
    assert!(parse(r#"urdf = "robots/urdf/ur5_robot.urdf", tip = "tool0""#).unwrap().warnings.is_empty());
}

/// Beyond the tolerance, or NaN, the direct evaluation of the URDF is an error on the
/// literal naming the difference.
#[test]
fn a_table_that_does_not_reproduce_the_urdf_is_an_error() {
    let lit: LitStr = syn::parse_quote!("arm.urdf");
    let file = Named::new(&lit, "urdf", None);
    let settings = Settings::DEFAULT;
    assert!(unfaithful(&file, 0.0, &settings).is_none());
    assert!(unfaithful(&file, 1e-9, &settings).is_none());
    let e = unfaithful(&file, 2.5e-6, &settings).map(|e| e.to_string());
    assert_eq!(
        e.as_deref(),
        Some("arm.urdf: the DH table does not reproduce the URDF: its K(q) differs from the URDF's joint transforms multiplied out by 2.5e-6 (more than 1e-9) at 256 seeded configurations; please report this URDF")
    );
    assert!(unfaithful(&file, f64::NAN, &settings).is_some());
}
