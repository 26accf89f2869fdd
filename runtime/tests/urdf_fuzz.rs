//! Bad URDF at scale: random edits of real and small URDF files (byte ranges deleted,
//! duplicated or moved, snippets of markup and odd values inserted, attribute values
//! replaced) and random text, read with random chains. The loader never panics; a text
//! it accepts gives a valid table whose chain evaluates to finite numbers, and a
//! rejection carries at least one error, each placed within the text or unplaced.

use std::path::Path;

use denavit_runtime::urdf::{parse_checked, UrdfChain};
use denavit_runtime::{with_dof, Convention, DhChain, DhTable, Kinematics};
use proptest::prelude::*;

/// Snippets to insert or to put in place of an attribute value.
const SNIPPETS: &[&str] = &[
    "<", ">", "/>", "</joint>", "</link>", "<link name=\"l1\"/>", "<joint name=\"j\" type=\"fixed\"><parent link=\"l0\"/><child link=\"l0\"/></joint>",
    "<inertial><mass value=\"-1\"/></inertial>", "<inertia ixx=\"1\" ixy=\"5\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>", "<mimic joint=\"j1\"/>",
    "<axis xyz=\"0 0 0\"/>", "<limit lower=\"2\" upper=\"1\"/>", "<origin rpy=\"1e308 1e308 1e308\"/>", "xacro:", "${pi}", "&amp;", "&bad;",
    "<!-- -->", "<![CDATA[x]]>", "\"", "'", "=", " ", "\n", "nan", "inf", "-0", "1e-320", "1e400", "ü", "type=\"planar\"", "type=\"floating\"",
];

/// Values for an attribute.
const VALUES: &[&str] = &["", "0", "1 2", "1 2 3", "nan 0 0", "0 0 1e300", "l0", "l1", "l2", "tool0", "revolute", "prismatic", "continuous", "x y z", "1e-300 0 0"];

fn small() -> String {
    let mut s = String::from("<robot name=\"r\">\n  <link name=\"l0\"/>\n");
    for i in 1..=3 {
        s += &format!(
            "  <link name=\"l{i}\"><inertial><origin xyz=\"0.1 0 0\" rpy=\"0.1 0.2 0.3\"/><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n  <joint name=\"j{i}\" type=\"{}\"><parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"0.{i} 0 0.2\" rpy=\"0 {}.5 0\"/><axis xyz=\"0 {} 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
            if i == 2 { "prismatic" } else { "revolute" },
            i - 1,
            i % 2,
            i - 1
        );
    }
    s + "</robot>\n"
}

fn sources() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/urdf");
    let mut all = vec![small()];
    all.extend(["twodofs.urdf", "ur5_robot.urdf"].iter().map(|f| std::fs::read_to_string(dir.join(f)).unwrap()));
    all
}

/// One edit of a text; positions are fractions of its length.
#[derive(Clone, Debug)]
enum Edit {
    Delete(f64, usize),
    Duplicate(f64, usize),
    Insert(f64, usize),
    Value(f64, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (0.0..1.0, 1..40usize).prop_map(|(at, n)| Edit::Delete(at, n)),
        (0.0..1.0, 1..200usize).prop_map(|(at, n)| Edit::Duplicate(at, n)),
        (0.0..1.0, 0..SNIPPETS.len()).prop_map(|(at, s)| Edit::Insert(at, s)),
        (0.0..1.0, 0..VALUES.len()).prop_map(|(at, v)| Edit::Value(at, v)),
    ]
}

/// The char boundary at or before fraction `at` of `s`.
fn boundary(s: &str, at: f64) -> usize {
    let mut i = ((s.len() as f64) * at) as usize;
    while !s.is_char_boundary(i.min(s.len())) {
        i -= 1;
    }
    i.min(s.len())
}

fn apply(s: &mut String, e: &Edit) {
    match *e {
        Edit::Delete(at, n) => {
            let a = boundary(s, at);
            let b = boundary(s, ((a + n) as f64 / s.len().max(1) as f64).min(1.0));
            s.replace_range(a..b.max(a), "");
        }
        Edit::Duplicate(at, n) => {
            let a = boundary(s, at);
            let b = boundary(s, ((a + n) as f64 / s.len().max(1) as f64).min(1.0)).max(a);
            let piece = s[a..b].to_owned();
            s.insert_str(b, &piece);
        }
        Edit::Insert(at, k) => {
            let a = boundary(s, at);
            s.insert_str(a, SNIPPETS[k]);
        }
        Edit::Value(at, k) => {
            // The value of the first attribute after the position.
            let a = boundary(s, at);
            if let Some(open) = s[a..].find("=\"").map(|i| a + i + 2) {
                if let Some(close) = s[open..].find('"').map(|i| open + i) {
                    s.replace_range(open..close, VALUES[k]);
                }
            }
        }
    }
}

fn evaluates<const N: usize>(table: &DhTable) -> bool {
    DhChain::<f64, N>::from_table(table).is_ok_and(|c| c.fk(&nalgebra_zero()).iter().all(|x| x.is_finite()))
}

fn nalgebra_zero<const N: usize>() -> denavit_runtime::nalgebra::SVector<f64, N> {
    denavit_runtime::nalgebra::SVector::zeros()
}

/// Reads `text` with every chain the tip names give, checking the contract.
fn holds(text: &str, tips: &[&str]) -> Result<(), TestCaseError> {
    let lines = text.lines().count() + 1;
    for tip in tips {
        for convention in [Convention::Standard, Convention::Modified] {
            match parse_checked(text, None, &UrdfChain { root: None, tip, convention }, 4) {
                Ok((loaded, _)) => {
                    let t = &loaded.table;
                    prop_assert!(t.errors().next().is_none(), "an accepted table is valid");
                    prop_assert!(with_dof!(t.dof(), evaluates(t), false), "an accepted table evaluates");
                }
                Err(errors) => {
                    for e in errors.iter() {
                        prop_assert!(!e.message.is_empty());
                        prop_assert!(e.line <= lines, "line {} of {lines}: {e}", e.line);
                    }
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 384, ..ProptestConfig::default() })]

    #[test]
    fn edited_urdfs_never_panic(which in 0..3usize, edits in prop::collection::vec(edit(), 1..6)) {
        let mut text = sources()[which].clone();
        for e in &edits {
            apply(&mut text, e);
        }
        holds(&text, &["l3", "l1", "Tip", "tool0", "wrist_3_link", "nowhere"])?;
    }

    #[test]
    fn random_text_never_panics(text in "(<robot|<link|<joint|name=\"l[0-3]\"|/>|>|<| |\"|[a-z0-9 .=-]{0,8}|<origin xyz=\"[0-9 .e-]{0,12}\"){0,40}") {
        holds(&text, &["l1", "l2"])?;
    }
}
