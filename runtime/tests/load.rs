//! The TOML loader: every error at its line and column, SI values after unit
//! conversion, warnings placed at the `inertia` value.

use std::f64::consts::PI;
use std::path::Path;

use denavit_runtime::load::{self, parse};
use denavit_runtime::table::{JOINT_NAME_LEN, MAX_JOINTS, TABLE_NAME_LEN};
use denavit_runtime::{Convention, DhTable, JointKind, LoadErrorKind, TableError, TableWarning};

/// Lines 1–2.
const HEAD: &str = "name = \"arm\"\nconvention = \"standard\"\n";
/// A revolute joint, 6 lines: header, type, theta, d, a, alpha.
const JOINT: &str = "[[joint]]\ntype = \"revolute\"\ntheta = 0\nd = 0\na = 1\nalpha = 0\n";
/// The inertial group, 3 lines: mass, com, inertia.
const INERTIAL: &str = "mass = 1\ncom = [0, 0, 0]\ninertia = [1, 1, 1, 0, 0, 0]\n";

fn file(parts: &[&str]) -> String {
    parts.concat()
}

/// Asserts that `source` fails with one error, at `line`:`column` with a message
/// containing `part`, and that Display and the span agree with that position.
fn fails_at(source: &str, line: usize, column: usize, part: &str) -> LoadErrorKind {
    let errors = parse(source, None).expect_err("the source should be rejected");
    assert_eq!(errors.iter().count(), 1, "{errors}");
    let e = errors.into_iter().next().unwrap();
    assert_eq!((e.line, e.column), (line, column), "{e}");
    assert!(e.message.contains(part), "message `{}` lacks `{part}`", e.message);
    assert!(e.message.chars().next().is_some_and(|c| !c.is_uppercase()), "{e}");
    assert_eq!(e.to_string(), format!("{line}:{column}: {}", e.message));
    let before = &source[..e.span.start];
    assert_eq!(before.lines().count().max(1) + usize::from(before.ends_with('\n')), line);
    e.kind
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

fn all_close<const K: usize>(a: [f64; K], b: [f64; K]) -> bool {
    a.iter().zip(&b).all(|(&x, &y)| close(x, y))
}

#[test]
fn a_full_file_lands_in_si_units() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/load/full.toml");
    let t = DhTable::from_path(&path).unwrap();
    assert_eq!(t.name.as_str(), "test arm");
    assert_eq!(t.convention, Convention::Modified);
    assert_eq!(t.source.as_str(), "made up for the loader test");
    assert_eq!(t.gravity, [0.0, -9.81, 0.0]);
    let base = t.base.unwrap();
    assert!(all_close(base.xyz, [0.1, 0.2, 0.3]));
    assert!(all_close(base.rpy, [PI / 2.0, 0.0, -PI / 4.0]));
    let tool = t.tool.unwrap();
    assert!(all_close(tool.xyz, [0.0, 0.0, 0.05]) && tool.rpy == [0.0; 3]);
    assert_eq!(t.dof(), 2);

    let j1 = &t.joints[0];
    assert_eq!((j1.name.as_str(), j1.kind), ("shoulder", JointKind::Revolute));
    assert!(all_close(j1.params(), [-PI / 2.0, 0.25, 0.0, 0.0]));
    assert!(all_close(j1.limits.unwrap(), [-17.0 * PI / 18.0, 17.0 * PI / 18.0]));
    let i1 = j1.inertial.unwrap();
    assert_eq!(i1.mass, 2.5);
    assert!(all_close(i1.com.into(), [0.0, -0.01, 0.1]));
    assert_eq!(i1.inertia_entries(), [0.02, 0.03, 0.04, 0.001, -0.002, 0.003]);

    let j2 = &t.joints[1];
    assert_eq!((j2.name.as_str(), j2.kind), ("q2", JointKind::Prismatic));
    assert!(all_close(j2.params(), [0.0, 0.1, 0.4005, PI / 2.0]));
    assert!(all_close(j2.limits.unwrap(), [0.0, 0.5]));
    let i2 = j2.inertial.unwrap();
    assert_eq!(i2.mass, 1.0);
    assert!(all_close(i2.com.into(), [0.0, 0.0, -0.2]));
    assert_eq!(i2.inertia_entries(), [0.01, 0.01, 0.005, 0.0, 0.0, 0.0]);
    assert!(t.has_dynamics());
    assert_eq!(t.warnings().count(), 0);
}

#[test]
fn defaults_are_metres_radians_standard_gravity_and_no_base_or_tool() {
    let src = file(&[
        HEAD,
        JOINT,
        "limits = [-2, 2]\n",
        "[[joint]]\ntype = \"prismatic\"\ntheta = 0.5\nd = 0\na = 0\nalpha = -1\nlimits = [0, 0.3]\n",
    ]);
    let t = DhTable::from_toml_str(&src).unwrap();
    assert_eq!(t.convention, Convention::Standard);
    assert_eq!(t.gravity, [0.0, 0.0, -9.81]);
    assert_eq!((t.base, t.tool), (None, None));
    assert_eq!(t.source.as_str(), "");
    assert_eq!(t.joints[0].limits, Some([-2.0, 2.0]));
    assert_eq!(t.joints[1].params(), [0.5, 0.0, 0.0, -1.0]);
    assert_eq!(t.joints[1].limits, Some([0.0, 0.3]));
    assert_eq!(t.joints[1].inertial, None);
}

#[test]
fn only_one_unit_may_be_given_and_the_other_stays_si() {
    let src = file(&[HEAD, "units = { angle = \"deg\" }\n", JOINT]);
    let t = DhTable::from_toml_str(&src.replace("theta = 0", "theta = 180")).unwrap();
    assert_eq!(t.joints[0].params(), [PI, 0.0, 1.0, 0.0]);
}

#[test]
fn integers_are_numbers() {
    let src = file(&[HEAD, "gravity = [0, 0, -10]\n", JOINT, INERTIAL]);
    let t = DhTable::from_toml_str(&src).unwrap();
    assert_eq!(t.gravity, [0.0, 0.0, -10.0]);
    assert_eq!(t.joints[0].a, 1.0);
    assert_eq!(t.joints[0].inertial.unwrap().inertia_entries(), [1.0, 1.0, 1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn unknown_key_at_top_level() {
    let kind = fails_at(
        &file(&[HEAD, "colour = \"red\"\n", JOINT]),
        3,
        1,
        "unknown key `colour`; expected one of `name`, `convention`",
    );
    assert!(matches!(kind, LoadErrorKind::Syntax));
}

#[test]
fn unknown_key_in_a_joint() {
    fails_at(&file(&[HEAD, JOINT, "mas = 1\n"]), 9, 1, "joint 1: unknown key `mas`; expected one of `name`, `type`, `theta`");
}

#[test]
fn unknown_key_in_units() {
    fails_at(
        &file(&[HEAD, "units = { length = \"mm\", time = \"s\" }\n", JOINT]),
        3,
        26,
        "`units`: unknown key `time`; expected `length` or `angle`",
    );
}

#[test]
fn unknown_key_in_base_and_tool() {
    fails_at(
        &file(&[HEAD, "base = { xyz = [0, 0, 0], quat = 1 }\n", JOINT]),
        3,
        27,
        "`base`: unknown key `quat`; expected `xyz` or `rpy`",
    );
    fails_at(
        &file(&[HEAD, "[tool]\nrpy = [0, 0, 0]\nzyx = 1\n", JOINT]),
        5,
        1,
        "`tool`: unknown key `zyx`; expected `xyz` or `rpy`",
    );
}

#[test]
fn missing_key_in_a_joint_points_at_the_joint() {
    let src = file(&[HEAD, JOINT, &JOINT.replace("theta = 0\n", "")]);
    fails_at(&src, 9, 1, "joint 2: missing key `theta`");
}

#[test]
fn missing_type_and_missing_convention() {
    fails_at(&file(&[HEAD, &JOINT.replace("type = \"revolute\"\n", "")]), 3, 1, "joint 1: missing key `type`");
    fails_at(&file(&["name = \"arm\"\n", JOINT]), 1, 1, "missing key `convention`");
}

#[test]
fn wrong_types_say_what_was_expected() {
    fails_at(&file(&[HEAD, &JOINT.replace("a = 1", "a = \"one\"")]), 7, 5, "joint 1: `a`: expected a number, found string \"one\"");
    fails_at(&file(&[HEAD, JOINT, "name = 7\n"]), 9, 8, "joint 1: `name`: expected a string, found integer `7`");
    fails_at(
        &file(&[HEAD, "units = \"mm\"\n", JOINT]),
        3,
        9,
        "`units`: expected a table like `{ length = \"mm\", angle = \"deg\" }`, found string \"mm\"",
    );
    fails_at(&file(&[HEAD, "gravity = [0, 0, \"down\"]\n", JOINT]), 3, 18, "`gravity`: expected a number, found string \"down\"");
    fails_at(&file(&[HEAD, JOINT, "limits = 3\n"]), 9, 10, "joint 1: `limits`: expected an array, found integer `3`");
}

#[test]
fn non_finite_numbers_are_rejected_at_the_value() {
    fails_at(&file(&[HEAD, &JOINT.replace("a = 1", "a = nan")]), 7, 5, "joint 1: `a`: expected a finite number, found `nan`");
    fails_at(&file(&[HEAD, &JOINT.replace("d = 0", "d = +inf")]), 6, 5, "joint 1: `d`: expected a finite number, found `inf`");
    fails_at(&file(&[HEAD, "gravity = [0, 0, -inf]\n", JOINT]), 3, 18, "`gravity`: expected a finite number, found `-inf`");
}

#[test]
fn arrays_of_the_wrong_length() {
    fails_at(&file(&[HEAD, "gravity = [0, -9.81]\n", JOINT]), 3, 11, "`gravity`: expected 3 numbers `[x, y, z]`, found 2");
    fails_at(&file(&[HEAD, JOINT, "limits = [1, 2, 3]\n"]), 9, 10, "joint 1: `limits`: expected 2 numbers `[lower, upper]`, found 3");
    let inertia5 = INERTIAL.replace("[1, 1, 1, 0, 0, 0]", "[1, 1, 1, 0, 0]");
    fails_at(&file(&[HEAD, JOINT, &inertia5]), 11, 11, "joint 1: `inertia`: expected 6 numbers `[ixx, iyy, izz, ixy, ixz, iyz]`, found 5");
}

#[test]
fn unknown_joint_type() {
    let kind = fails_at(
        &file(&[HEAD, &JOINT.replace("\"revolute\"", "\"rotary\"")]),
        4,
        8,
        "joint 1: `type`: unknown joint type `rotary`; expected `revolute` or `prismatic`",
    );
    assert!(matches!(kind, LoadErrorKind::Value));
}

#[test]
fn unknown_convention() {
    fails_at(
        &file(&["name = \"arm\"\nconvention = \"craig\"\n", JOINT]),
        2,
        14,
        "`convention`: unknown convention `craig`; expected `standard` or `modified`",
    );
}

#[test]
fn unknown_units() {
    fails_at(
        &file(&[HEAD, "units = { length = \"cm\" }\n", JOINT]),
        3,
        20,
        "`units.length`: unknown length unit `cm`; expected `mm` or `m`",
    );
    fails_at(
        &file(&[HEAD, "units = { angle = \"grad\" }\n", JOINT]),
        3,
        19,
        "`units.angle`: unknown angle unit `grad`; expected `deg` or `rad`",
    );
}

#[test]
fn no_joints() {
    let kind = fails_at(HEAD, 1, 1, "no joints; expected at least one `[[joint]]`");
    assert!(matches!(kind, LoadErrorKind::Table(TableError::NoJoints)));
}

#[test]
fn seventeen_joints_fail_at_the_seventeenth() {
    let ok = file(&[HEAD, &JOINT.repeat(MAX_JOINTS)]);
    assert_eq!(DhTable::from_toml_str(&ok).unwrap().dof(), MAX_JOINTS);
    let src = file(&[HEAD, &JOINT.repeat(MAX_JOINTS + 1)]);
    let kind = fails_at(&src, 3 + 6 * MAX_JOINTS, 1, "more than 16 joints");
    assert!(matches!(kind, LoadErrorKind::Table(TableError::TooManyJoints)));
}

#[test]
fn limits_with_lower_above_upper() {
    let kind =
        fails_at(&file(&[HEAD, JOINT, JOINT, "limits = [90, -90]\n"]), 15, 10, "joint 2: `limits`: lower > upper");
    assert!(matches!(kind, LoadErrorKind::Table(TableError::InvertedLimits { joint: 1 })));
}

#[test]
fn negative_mass_fails_and_zero_mass_is_a_massless_link() {
    let src = file(&[HEAD, JOINT, &INERTIAL.replace("mass = 1", "mass = -2.5")]);
    let kind = fails_at(&src, 9, 8, "joint 1: mass is negative; expected a mass ≥ 0 kg (0 for a massless link)");
    assert!(matches!(kind, LoadErrorKind::Table(TableError::NegativeMass { joint: 0 })));
    let massless = file(&[HEAD, JOINT, &INERTIAL.replace("mass = 1", "mass = 0")]);
    let loaded = parse(&massless, None).unwrap();
    assert_eq!(loaded.table.joints[0].inertial.map(|i| i.mass), Some(0.0));
    // m = 0 with I = diag(1, 1, 1): accepted, with a warning at the inertia value.
    let w: Vec<_> = loaded.warnings.iter().map(|w| (w.warning, w.line)).collect();
    assert_eq!(w, [(TableWarning::MasslessWithInertia { joint: 0 }, 11)]);
}

#[test]
fn inertial_parameters_for_some_links_only_fail_at_the_first_link_without() {
    let src = file(&[HEAD, JOINT, INERTIAL, JOINT, JOINT, INERTIAL]);
    let kind = fails_at(&src, 12, 1, "joint 2: no `mass`, `com` and `inertia`, but other links have them");
    assert!(matches!(kind, LoadErrorKind::Table(TableError::PartialInertia { joint: 1 })));
}

#[test]
fn a_partial_inertial_group_fails_at_its_first_key() {
    let no_com = INERTIAL.replace("com = [0, 0, 0]\n", "");
    fails_at(
        &file(&[HEAD, JOINT, &no_com]),
        9,
        8,
        "incomplete inertial parameters, missing `com`; expected `mass`, `com` and `inertia` together",
    );
    let only_inertia = "inertia = [1, 1, 1, 0, 0, 0]\n";
    fails_at(&file(&[HEAD, JOINT, only_inertia]), 9, 11, "missing `mass` and `com`");
}

#[test]
fn an_inertia_tensor_that_is_not_psd() {
    // det [[1, 2, 0], [2, 1, 0], [0, 0, 1]] = -3 < 0.
    let bad = INERTIAL.replace("[1, 1, 1, 0, 0, 0]", "[1, 1, 1, 2, 0, 0]");
    let kind = fails_at(&file(&[HEAD, JOINT, &bad]), 11, 11, "not positive semi-definite");
    assert!(matches!(kind, LoadErrorKind::Table(TableError::InertiaNotPsd { joint: 0 })));
}

#[test]
fn names_longer_than_their_capacity_are_errors() {
    let fits = "n".repeat(JOINT_NAME_LEN);
    let src = file(&[HEAD, JOINT, &format!("name = \"{fits}\"\n")]);
    assert_eq!(DhTable::from_toml_str(&src).unwrap().joints[0].name.as_str(), fits);
    let long = file(&[HEAD, JOINT, &format!("name = \"{fits}é\"\n")]);
    fails_at(&long, 9, 8, "joint 1: `name`: 34 bytes long; expected at most 32 bytes");
    let table_name = "t".repeat(TABLE_NAME_LEN + 1);
    let src = file(&[&format!("name = \"{table_name}\"\n"), "convention = \"modified\"\n", JOINT]);
    fails_at(&src, 1, 8, "`name`: 65 bytes long; expected at most 64 bytes");
}

#[test]
fn toml_syntax_errors_have_a_position() {
    fails_at(&file(&[HEAD, JOINT, "limits = = 1\n"]), 9, 10, "`limits`: ");
}

#[test]
fn columns_count_characters_not_bytes() {
    let line = "joint = [{ name = \"äöü\", type = \"rotary\", theta = 0, d = 0, a = 0, alpha = 0 }]";
    let byte = line.find("\"rotary\"").unwrap();
    let column = line[..byte].chars().count() + 1;
    assert_eq!(column + 3, byte + 1);
    fails_at(&file(&[HEAD, line, "\n"]), 3, column, "joint 1: `type`: unknown joint type `rotary`");
}

#[test]
fn the_triangle_inequality_is_a_warning_at_the_inertia_value() {
    // 0.1 + 0.1 < 1: no real body, but accepted.
    let bad = INERTIAL.replace("[1, 1, 1, 0, 0, 0]", "[0.1, 0.1, 1, 0, 0, 0]");
    let src = file(&[HEAD, JOINT, INERTIAL, JOINT, &bad]);
    let loaded = parse(&src, Some(Path::new("arm.toml"))).unwrap();
    let expected = TableWarning::TriangleInequality { joint: 1 };
    assert_eq!(loaded.warnings.len(), 1);
    let w = &loaded.warnings[0];
    assert_eq!((w.warning, w.line, w.column), (expected, 20, 11));
    assert_eq!(&src[w.span.clone()], "[0.1, 0.1, 1, 0, 0, 0]");
    assert!(w.to_string().starts_with("arm.toml:20:11: warning: joint 2: the inertia breaks the triangle inequality"));
    assert_eq!(loaded.table.warnings().collect::<Vec<_>>(), vec![expected]);
}

#[test]
fn from_path_names_the_file_in_errors() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/load/unknown-unit.toml");
    let e = DhTable::from_path(&path).unwrap_err();
    assert_eq!(e.first().path.as_deref(), Some(path.as_path()));
    let message = "`units.length`: unknown length unit `cm`; expected `mm` or `m`";
    assert_eq!(e.to_string(), format!("{}:3:20: {message}", path.display()));
}

#[test]
fn a_missing_file_is_an_io_error_without_position() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/load/no-such-file.toml");
    let errors = DhTable::from_path(&path).unwrap_err();
    assert_eq!((errors.iter().count(), errors.partial_table()), (1, None));
    let e = errors.first();
    assert!(matches!(&e.kind, LoadErrorKind::Io(io) if io.kind() == std::io::ErrorKind::NotFound));
    assert_eq!((e.line, e.column, e.span.clone()), (0, 0, 0..0));
    assert_eq!(e.to_string(), format!("{}: cannot read the table file: no such file", path.display()));
    assert!(std::error::Error::source(e).is_some());
    assert!(std::error::Error::source(&errors).is_some());
}

/// The one error of `source`: line, column and message.
fn only_error(source: &str) -> (usize, usize, String) {
    let errors = parse(source, None).expect_err(source);
    assert_eq!(errors.iter().count(), 1, "{errors}");
    let e = errors.first();
    (e.line, e.column, e.message.clone())
}

#[test]
fn every_error_names_its_joint_and_key() {
    let joint = |from: &str, to: &str| file(&[HEAD, &JOINT.replace(from, to), INERTIAL]);
    let inertial = |from: &str, to: &str| file(&[HEAD, JOINT, &INERTIAL.replace(from, to)]);
    let top = |line: &str| file(&[HEAD, line, "\n", JOINT]);
    let cases = [
        (joint("theta = 0", "theta = \"ninety\""), 5, 9, "joint 1: `theta`: expected a number, found string \"ninety\""),
        (joint("d = 0", "d = true"), 6, 5, "joint 1: `d`: expected a number, found boolean `true`"),
        (joint("alpha = 0", "alpha = [90]"), 8, 9, "joint 1: `alpha`: expected a number, found an array"),
        (joint("type = \"revolute\"", "type = 1"), 4, 8, "joint 1: `type`: expected a string, found integer `1`"),
        (joint("a = 1", "a = { x = 1 }"), 7, 5, "joint 1: `a`: expected a number, found a table"),
        (joint("a = 1", "a = 1\nlimits = [0, \"x\"]"), 8, 14, "joint 1: `limits`: expected a number, found string \"x\""),
        (inertial("mass = 1", "mass = \"heavy\""), 9, 8, "joint 1: `mass`: expected a number, found string \"heavy\""),
        (inertial("[0, 0, 0]", "[0, 0, true]"), 10, 14, "joint 1: `com`: expected a number, found boolean `true`"),
        (inertial("[1, 1, 1, 0, 0, 0]", "1.5"), 11, 11, "joint 1: `inertia`: expected an array, found float `1.5`"),
        (inertial("[0, 0, 0]", "[0, 0]"), 10, 7, "joint 1: `com`: expected 3 numbers `[x, y, z]`, found 2"),
        (top("units = { length = 1 }"), 3, 20, "`units.length`: expected a string, found integer `1`"),
        (top("base = { xyz = \"up\" }"), 3, 16, "`base.xyz`: expected an array, found string \"up\""),
        (top("tool = { rpy = [0, 0] }"), 3, 16, "`tool.rpy`: expected 3 numbers `[roll, pitch, yaw]`, found 2"),
        (top("source = []"), 3, 10, "`source`: expected a string, found an array"),
        (top("gravity = 9.81"), 3, 11, "`gravity`: expected an array, found float `9.81`"),
        (top("base = [0, 0, 1]"), 3, 8, "`base`: expected a table like `{ xyz = [x, y, z], rpy = [roll, pitch, yaw] }`, found an array"),
        (file(&["name = 1979-05-27\nconvention = \"standard\"\n", JOINT]), 1, 8, "`name`: expected a string, found date-time `1979-05-27`"),
        (file(&["name = \"arm\"\nconvention = 2\n", JOINT]), 2, 14, "`convention`: expected a string, found integer `2`"),
        (file(&[HEAD, "joint = 3\n"]), 3, 9, "`joint`: expected an array of `[[joint]]` tables, found integer `3`"),
        (file(&[HEAD, "joint = [1]\n"]), 3, 10, "joint 1: expected a `[[joint]]` table, found integer `1`"),
        (file(&[HEAD, JOINT, "alpha = 1\n"]), 9, 1, "duplicate key `alpha` in table `joint`"),
        (file(&[HEAD, JOINT, "limits = [1, 2\n"]), 10, 1, "`limits`: invalid array; expected `]`"),
        // Found by tests/load_fuzz.rs: the parser has no message of its own for this one.
        (file(&[HEAD, "# note\u{0}\n", JOINT]), 3, 7, "invalid TOML: unexpected '\\0'"),
    ];
    for (source, line, column, message) in cases {
        assert_eq!(only_error(&source), (line, column, message.to_owned()), "{source}");
    }
}

#[test]
fn a_table_with_three_mistakes_gives_three_errors_in_file_order() {
    let src = file(&[
        HEAD,
        &JOINT.replace("alpha = 0", "alpha = \"ninety\""),
        &JOINT.replace("\"revolute\"", "\"rotary\""),
        JOINT,
        "limits = [90, -90]\n",
    ]);
    let errors = parse(&src, Some(Path::new("robots/x.toml"))).unwrap_err();
    let found: Vec<_> = errors.iter().map(|e| (e.line, e.column, e.message.as_str())).collect();
    assert_eq!(
        found,
        [
            (8, 9, "joint 1: `alpha`: expected a number, found string \"ninety\""),
            (10, 8, "joint 2: `type`: unknown joint type `rotary`; expected `revolute` or `prismatic`"),
            (21, 10, "joint 3: `limits`: lower > upper; expected `[lower, upper]`"),
        ]
    );
    let kinds: Vec<_> = errors.iter().map(|e| &e.kind).collect();
    assert!(matches!(
        kinds[..],
        [LoadErrorKind::Syntax, LoadErrorKind::Value, LoadErrorKind::Table(TableError::InvertedLimits { joint: 2 })]
    ));
    assert_eq!(
        errors.to_string(),
        "robots/x.toml:8:9: joint 1: `alpha`: expected a number, found string \"ninety\"\n\
         robots/x.toml:10:8: joint 2: `type`: unknown joint type `rotary`; expected `revolute` or `prismatic`\n\
         robots/x.toml:21:10: joint 3: `limits`: lower > upper; expected `[lower, upper]`"
    );
    // The table as far as it was read: three rows, placeholders in the bad cells.
    let partial = errors.partial_table().unwrap();
    assert_eq!((partial.dof(), partial.joints[0].alpha, partial.joints[1].kind), (3, 0.0, JointKind::Revolute));
}

#[test]
fn each_missing_key_is_an_error_at_its_joint() {
    let src = file(&[HEAD, JOINT, &JOINT.replace("theta = 0\n", "").replace("a = 1\n", "")]);
    let errors = parse(&src, None).unwrap_err();
    let found: Vec<_> = errors.iter().map(|e| (e.line, e.column, e.message.as_str())).collect();
    assert_eq!(found, [(9, 1, "joint 2: missing key `theta`"), (9, 1, "joint 2: missing key `a`")]);
}

#[test]
fn a_row_that_is_no_table_keeps_the_others_numbered_and_adds_no_second_error() {
    let row = "{ type = \"revolute\", theta = 0, d = 0, a = 1, alpha = 0, mass = 1, com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0] }";
    let bad_limits = row.replace("alpha = 0", "alpha = 0, limits = [1, -1]");
    let src = file(&[HEAD, &format!("joint = [\n  {row},\n  5,\n  {bad_limits},\n]\n")]);
    let errors = parse(&src, None).unwrap_err();
    let found: Vec<_> = errors.iter().map(|e| (e.line, e.message.as_str())).collect();
    assert_eq!(
        found,
        [
            (5, "joint 2: expected a `[[joint]]` table, found integer `5`"),
            (6, "joint 3: `limits`: lower > upper; expected `[lower, upper]`"),
        ]
    );
}

/// `alpha = -90` and `limits = [-165, 165]` without an angle unit are −90 rad and
/// ±165 rad: accepted, with a warning at each key; a prismatic joint's limits are
/// lengths, and with `units = { angle = "deg" }` nothing is doubtful.
#[test]
fn bare_angles_beyond_two_pi_are_a_warning_suggesting_degrees() {
    let abb = "[[joint]]\ntype = \"revolute\"\ntheta = 0\nd = 0.29\na = 0\nalpha = -90\nlimits = [-165, 165]\n";
    let slide = "[[joint]]\ntype = \"prismatic\"\ntheta = 6.2\nd = 0\na = 0\nalpha = 0\nlimits = [0, 10]\n";
    let tool = "tool = { xyz = [0, 0, 0.1], rpy = [180, 0, 0] }\n";
    let src = file(&[HEAD, tool, abb, slide]);
    let loaded = parse(&src, Some(Path::new("irb120.toml"))).unwrap();
    assert_eq!(loaded.table.joints[0].alpha, -90.0, "still radians");
    let found: Vec<_> = loaded.warnings.iter().map(|w| (w.warning, w.line, w.column, &src[w.span.clone()])).collect();
    assert_eq!(
        found,
        [
            (TableWarning::BareAngle { joint: None, field: "tool" }, 3, 35, "[180, 0, 0]"),
            (TableWarning::BareAngle { joint: Some(0), field: "alpha" }, 9, 9, "-90"),
            (TableWarning::BareAngle { joint: Some(0), field: "limits" }, 10, 10, "[-165, 165]"),
        ]
    );
    assert_eq!(
        loaded.warnings[1].to_string(),
        "irb120.toml:9:9: warning: joint 1: `alpha` exceeds 2π, read as radians because the file has no angle unit; for degrees add `units = { angle = \"deg\" }`"
    );
    assert!(loaded.warnings[0].to_string().contains("`tool` rpy exceeds 2π"), "{}", loaded.warnings[0]);
    // An angle unit, even `rad`, says the numbers are meant: no warning.
    for units in ["units = { angle = \"deg\" }\n", "units = { length = \"m\", angle = \"rad\" }\n"] {
        let src = file(&[HEAD, units, abb]);
        assert_eq!(parse(&src, None).unwrap().warnings, [], "{units}");
    }
    // ±2π itself and a length unit alone: no warning, and a warning.
    let turn = abb.replace("alpha = -90\nlimits = [-165, 165]", "alpha = -6.283185307179586\nlimits = [-3, 3]");
    assert_eq!(parse(&file(&[HEAD, &turn]), None).unwrap().warnings, []);
    let mm = file(&[HEAD, "units = { length = \"mm\" }\n", abb]);
    assert_eq!(parse(&mm, None).unwrap().warnings.len(), 2);
}

/// A misspelt key is one error that names the key meant, not an unknown key and a
/// missing one; a key near none that is missing keeps both errors, and a near-miss of a
/// key that is there gets the list.
#[test]
fn a_misspelt_key_is_one_error_with_did_you_mean() {
    let typo = file(&[HEAD, &JOINT.replace("alpha = 0", "alhpa = 0")]);
    fails_at(&typo, 8, 1, "joint 1: unknown key `alhpa`; did you mean `alpha`?");
    let other = file(&[HEAD, &JOINT.replace("alpha = 0", "colour = 0")]);
    let found: Vec<String> = parse(&other, None).unwrap_err().iter().map(|e| e.message.clone()).collect();
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(found.iter().any(|m| m.starts_with("joint 1: unknown key `colour`; expected one of `name`, `type`")), "{found:?}");
    assert!(found.iter().any(|m| m == "joint 1: missing key `alpha`"), "{found:?}");
    let extra = file(&[HEAD, JOINT, "thetta = 0\n"]);
    fails_at(&extra, 9, 1, "joint 1: unknown key `thetta`; expected one of");
    fails_at(&file(&["nmae = \"arm\"\nconvention = \"standard\"\n", JOINT]), 1, 1, "unknown key `nmae`; did you mean `name`?");
}

/// A file without a length unit whose largest `a` or `d` is beyond 10 m (a data sheet's
/// millimetres) gets one warning at that value; a length unit, or lengths up to 10 m,
/// none.
#[test]
fn millimetre_looking_lengths_are_one_warning() {
    let irb = |d4: &str| file(&[HEAD, JOINT.replace("d = 0", "d = 290").as_str(), JOINT.replace("d = 0", d4).as_str()]);
    let loaded = parse(&irb("d = 302"), Some(Path::new("irb120.toml"))).unwrap();
    let found: Vec<_> = loaded.warnings.iter().map(|w| (w.warning, w.line, w.column)).collect();
    assert_eq!(found, [(TableWarning::LengthsLikeMillimetres { joint: 1, field: "d" }, 12, 5)]);
    assert_eq!(
        loaded.warnings[0].to_string(),
        "irb120.toml:12:5: warning: joint 2: `d` is over 10 m: the lengths look like millimetres, read as metres because the file has no length unit; for millimetres add `units = { length = \"mm\" }` (`length = \"m\"` says metres are meant)"
    );
    assert_eq!(loaded.table.joints[1].d, 302.0, "still metres");
    for units in ["units = { length = \"m\" }\n", "units = { length = \"mm\" }\n"] {
        let src = file(&[HEAD, units, &JOINT.replace("d = 0", "d = 290")]);
        assert_eq!(parse(&src, None).unwrap().warnings, [], "{units}");
    }
    let metres = file(&[HEAD, &JOINT.replace("d = 0", "d = 10")]);
    assert_eq!(parse(&metres, None).unwrap().warnings, []);
}

/// [`load::summary`]: several bare angles are one line at the first, naming each key
/// by joint; one bare angle and the other warnings are as they display.
#[test]
fn bare_angles_are_summarised_in_one_line() {
    let abb = "[[joint]]\ntype = \"revolute\"\ntheta = 0\nd = 0.29\na = 0\nalpha = -90\nlimits = [-165, 165]\n";
    let tool = "tool = { xyz = [0, 0, 0.1], rpy = [180, 0, 0] }\n";
    let src = file(&[HEAD, tool, abb, &abb.replace("theta = 0", "theta = -90"), &abb.replace("d = 0.29", "d = 290")]);
    let loaded = parse(&src, Some(Path::new("irb120.toml"))).unwrap();
    let lines: Vec<String> = load::summary(&loaded.warnings).iter().map(ToString::to_string).collect();
    assert_eq!(
        lines,
        [
            "irb120.toml:3:35: warning: 8 angles exceed 2π, read as radians because the file has no angle unit (`tool` rpy; joint 1 `alpha`, `limits`; joint 2 `theta`, `alpha`, `limits`; joint 3 `alpha`, `limits`); for degrees add `units = { angle = \"deg\" }`".to_owned(),
            loaded.warnings.iter().find(|w| matches!(w.warning, TableWarning::LengthsLikeMillimetres { .. })).unwrap().to_string(),
        ]
    );
    let one = file(&[HEAD, &abb.replace("limits = [-165, 165]", "limits = [-3, 3]")]);
    let loaded = parse(&one, None).unwrap();
    let lines: Vec<String> = load::summary(&loaded.warnings).iter().map(ToString::to_string).collect();
    assert_eq!(lines, [loaded.warnings[0].to_string()]);
}
