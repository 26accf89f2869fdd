//! Parser tests: attribute text in, `DhTable` (or error messages) out, against tables
//! written out by hand in SI units.

use std::f64::consts::PI;

use denavit_runtime::{Convention, DhTable, Joint, JointKind, Transform};
use proc_macro2::TokenStream;

use super::parse_args;

/// The lecture's KUKA SCARA, inline, with every kind of entry.
pub(crate) const SCARA: &str = r#"
    name = "KUKA SCARA",
    convention = standard,
    gravity = [0, 0, -9.81],
    base = { xyz = [0, 0, 100mm], rpy = [0, 0, 90deg] },
    //          θ           d      a      α
    revolute(   q1,         246mm, 125mm, 0,      limits = [-170deg, 170deg],
                mass = 4.0, com = [-60mm, 0, 0], inertia = [0.01, 0.02, 0.02, 0, 0, 0]),
    revolute(   q2 - 90deg, 0,     225mm, 0,      limits = [-145deg, 145deg],
                mass = 2.0, com = [-0.1, 0, 0],  inertia = [0.005, 0.01, 0.01, 0, 0, 0]),
    prismatic(  0,          q3,    0,     0,      limits = [0, 100mm],
                mass = 0.5, com = [0, 0, -50mm], inertia = [0.001, 0.001, 0.0001, 0, 0, 0]),
    revolute(   q4,         0,     0,     pi,
                mass = 0.2, com = [0, 0, 10mm],  inertia = [0.0001, 0.0001, 0.0001, 0, 0, 0]),
"#;

fn table(args: &str) -> DhTable {
    let tokens: TokenStream = syn::parse_str(args).unwrap();
    parse_args(tokens, None, "Robot").unwrap_or_else(|e| panic!("{e}")).table
}

fn errors(args: &str) -> Vec<String> {
    let tokens: TokenStream = syn::parse_str(args).unwrap();
    parse_args(tokens, None, "Robot").unwrap_err().into_iter().map(|e| e.to_string()).collect()
}

/// Asserts two tables equal field by field, numbers to 1e-12 (unit conversions may
/// round differently by an ulp).
pub(crate) fn assert_tables_close(a: &DhTable, b: &DhTable) {
    let close = |x: &[f64], y: &[f64], what: &str| {
        assert_eq!(x.len(), y.len(), "{what}");
        for (p, q) in x.iter().zip(y) {
            assert!((p - q).abs() <= 1e-12, "{what}: {x:?} vs {y:?}");
        }
    };
    assert_eq!(a.name, b.name);
    assert_eq!(a.convention, b.convention);
    assert_eq!(a.source, b.source);
    close(&a.gravity, &b.gravity, "gravity");
    for (what, s, t) in [("base", a.base, b.base), ("tool", a.tool, b.tool)] {
        assert_eq!(s.is_some(), t.is_some(), "{what}");
        if let (Some(s), Some(t)) = (s, t) {
            close(&s.xyz, &t.xyz, what);
            close(&s.rpy, &t.rpy, what);
        }
    }
    assert_eq!(a.dof(), b.dof());
    for (i, (j, k)) in a.joints.iter().zip(&b.joints).enumerate() {
        let what = format!("joint {}", i + 1);
        assert_eq!(j.name, k.name, "{what}");
        assert_eq!(j.kind, k.kind, "{what}");
        close(&j.params(), &k.params(), &what);
        close(&j.limits.unwrap_or_default(), &k.limits.unwrap_or_default(), &what);
        assert_eq!(j.limits.is_some(), k.limits.is_some(), "{what}");
        assert_eq!(j.inertial.is_some(), k.inertial.is_some(), "{what}");
        if let (Some(p), Some(q)) = (j.inertial, k.inertial) {
            close(&[p.mass], &[q.mass], &what);
            close(p.com.as_slice(), q.com.as_slice(), &what);
            close(p.inertia.as_slice(), q.inertia.as_slice(), &what);
        }
    }
}

#[test]
fn the_inline_scara_is_the_table_written_in_si_units() {
    let deg = PI / 180.0;
    let mut expected = DhTable::new("KUKA SCARA", Convention::Standard)
        .with_joints([
            Joint::revolute(0.0, 0.246, 0.125, 0.0)
                .named("q1")
                .with_limits(-170.0 * deg, 170.0 * deg)
                .with_inertial(4.0, [-0.06, 0.0, 0.0], [0.01, 0.02, 0.02, 0.0, 0.0, 0.0]),
            Joint::revolute(-PI / 2.0, 0.0, 0.225, 0.0)
                .named("q2")
                .with_limits(-145.0 * deg, 145.0 * deg)
                .with_inertial(2.0, [-0.1, 0.0, 0.0], [0.005, 0.01, 0.01, 0.0, 0.0, 0.0]),
            Joint::prismatic(0.0, 0.0, 0.0, 0.0)
                .named("q3")
                .with_limits(0.0, 0.1)
                .with_inertial(0.5, [0.0, 0.0, -0.05], [0.001, 0.001, 0.0001, 0.0, 0.0, 0.0]),
            Joint::revolute(0.0, 0.0, 0.0, PI)
                .named("q4")
                .with_inertial(0.2, [0.0, 0.0, 0.01], [0.0001, 0.0001, 0.0001, 0.0, 0.0, 0.0]),
        ])
        .unwrap();
    expected.base = Some(Transform { xyz: [0.0, 0.0, 0.1], rpy: [0.0, 0.0, PI / 2.0] });
    assert_tables_close(&table(SCARA), &expected);
}

#[test]
fn the_inline_scara_equals_the_file_form() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let tokens: TokenStream = syn::parse_str(r#"file = "tests/ui/scara.toml""#).unwrap();
    let input = parse_args(tokens, Some(&dir), "Robot").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(input.file, Some(dir.join("tests/ui/scara.toml")));
    assert_tables_close(&table(SCARA), &input.table);
}

#[test]
fn pi_expressions_units_and_offsets_evaluate_in_si() {
    let t = table("revolute(q1 + pi/4, 1.5m - 500mm, 2*pi/3, -pi), prismatic(10deg, 20mm + q2, (1 + 1) * 0.5, 1rad)");
    let params: Vec<[f64; 4]> = t.joints.iter().map(Joint::params).collect();
    let close = |x: f64, y: f64| assert!((x - y).abs() < 1e-15, "{x} vs {y}");
    for (p, q) in params[0].iter().zip([PI / 4.0, 1.0, 2.0 * PI / 3.0, -PI]) {
        close(*p, q);
    }
    for (p, q) in params[1].iter().zip([10.0 * PI / 180.0, 0.02, 1.0, 1.0]) {
        close(*p, q);
    }
    assert_eq!(t.joints[1].kind, JointKind::Prismatic);
    assert_eq!(t.name.as_str(), "Robot");
}

#[test]
fn modified_convention_tool_and_source_are_read() {
    let t = table(r#"convention = modified, source = "Craig, ex. 3.3", tool = { xyz = [0, 0, 50mm] },
                     revolute(q1, 0, 0, 0), revolute(q2, 0, 1, -90deg)"#);
    assert_eq!(t.convention, Convention::Modified);
    assert_eq!(t.source.as_str(), "Craig, ex. 3.3");
    assert_eq!(t.tool, Some(Transform { xyz: [0.0, 0.0, 0.05], rpy: [0.0; 3] }));
    assert_eq!(t.gravity, denavit_runtime::table::DEFAULT_GRAVITY);
    assert!((t.joints[1].alpha + PI / 2.0).abs() < 1e-15);
}

#[test]
fn errors_of_one_table_are_reported_together() {
    let e = errors("revolute(q1, 246cm, 0, 0), revolute(q2, 0, 0), prismatic(q3, 0, 0, 0), colour = red");
    assert_eq!(
        e,
        [
            "unknown key `colour`; expected one of: `revolute`, `prismatic`, `name`, `convention`, `gravity`, `base`, `tool`, `source`, `ik`, `ik_free`, `listing`, `file`, `urdf`, `tip`, `root`",
            "unknown unit `cm`; expected one of `mm`, `m`, `deg`, `rad`",
            "missing the α cell; expected `revolute(θ, d, a, α)`",
            "joint variable `q3` in the θ cell of a prismatic joint; expected it in the d cell, or write `revolute(…)`",
        ],
        "a syntax error does not stop the parse; syntax errors come first"
    );
    let e = errors("revolute(q1, 0, 1, 0), revolute(q2, 246cm, 0, 0), revolute(q3, 0, 0), prismatic(q4, 0, 0, 0), revolute(q1, 0, 0, 0)");
    assert_eq!(
        e,
        [
            "unknown unit `cm`; expected one of `mm`, `m`, `deg`, `rad`",
            "missing the α cell; expected `revolute(θ, d, a, α)`",
            "joint variable `q4` in the θ cell of a prismatic joint; expected it in the d cell, or write `revolute(…)`",
            "duplicate joint name `q1`; `q1` names an earlier row",
        ]
    );
}

#[test]
fn validation_errors_come_with_the_others_one_per_cell() {
    let psd = "mass = 1, com = [0, 0, 0], inertia = [1, 1, 1, 2, 0, 0]";
    let ok = "mass = 1, com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0]";
    let e = errors(&format!(
        "revolute(q1, 246cm, 0, 0, {ok}), revolute(q2, 0, 1, 0, limits = [1, -1], {psd}), revolute(q3, 0, 1, 0, mass = 2m, com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0])"
    ));
    assert_eq!(
        e,
        [
            "unknown unit `cm`; expected one of `mm`, `m`, `deg`, `rad`",
            "expected a plain number without a unit, found a length",
            "the lower limit is above the upper one; expected `[lower, upper]`",
            "the inertia tensor is not positive semi-definite; expected `[ixx, iyy, izz, ixy, ixz, iyz]` of a real body",
        ],
        "a wrong mass is one error: no `incomplete` or `no inertial parameters` beside it"
    );
}

#[test]
fn a_rejected_table_keeps_one_row_per_row_written() {
    let tokens: TokenStream = syn::parse_str(
        "revolute(q1, 0 0, 1, 0), revolute q2, prismatic(0, q3, 0, 0, mass = x, com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0]), colour = red",
    )
    .unwrap();
    let r = super::read_args(tokens, None, "Robot").unwrap_err();
    assert_eq!(r.error.into_iter().count(), 4, "one error per mistake");
    let t = r.partial.unwrap();
    assert_eq!(t.dof(), 3);
    assert_eq!(t.joints[2].kind, JointKind::Prismatic);
    assert_eq!(t.joints[2].name.as_str(), "q3");
    assert!(t.joints[2].inertial.is_some(), "the row asks for dynamics");
}

#[test]
fn variables_must_sit_in_their_cell_alone() {
    assert_eq!(
        errors("revolute(q1, q2, 0, 0)"),
        ["second joint variable `q2` in one row; this row's variable is `q1`"]
    );
    assert_eq!(
        errors("revolute(0, 0, q1, 0)"),
        ["joint variable `q1` in the a cell; a variable goes in the θ cell (revolute) or the d cell (prismatic)"]
    );
    assert_eq!(
        errors("revolute(q1 + q2, 0, 0, 0)"),
        ["`q2` is not a number; a joint variable stands alone in its cell, as `q2`, `q2 + offset` or `q2 - offset`"]
    );
    assert_eq!(
        errors("revolute(0, 0, 1, 0)"),
        ["revolute joint without a variable; write its name in the θ cell, e.g. `q1` or `q1 + 0.5`"]
    );
}

#[test]
fn units_must_fit_their_cell() {
    assert_eq!(errors("revolute(q1, 0, 90deg, 0)"), ["expected a length (`mm`, `m`, or a plain number in m), found an angle"]);
    assert_eq!(errors("revolute(q1, 0, 0, 0, mass = 2mm, com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0])"), ["expected a plain number without a unit, found a length"]);
    assert_eq!(errors("revolute(q1, 0, 1m + 1deg, 0)"), ["cannot add a length and an angle"]);
    assert_eq!(errors("revolute(q1, 0, 1e400, 0)"), ["`1e400` is not a finite number"]);
}

#[test]
fn validation_errors_name_the_field() {
    assert_eq!(errors("revolute(q1, 0, 1, 0, limits = [1, -1])"), ["the lower limit is above the upper one; expected `[lower, upper]`"]);
    let inertial = "com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0]";
    assert_eq!(errors(&format!("revolute(q1, 0, 1, 0, mass = -1, {inertial})")), ["`mass` is negative; expected a mass ≥ 0 kg (0 for a massless link)"]);
    assert_eq!(
        errors(&format!("revolute(q1, 0, 1, 0, mass = 1, {inertial}), revolute(q2, 0, 1, 0)")),
        ["no inertial parameters for this link, but other links have them; give `mass`, `com` and `inertia` for every link or none"]
    );
    assert_eq!(errors("revolute(q1, 0, 1, 0, mass = 1)"), ["incomplete inertial parameters; a link has `mass`, `com` and `inertia` together"]);
    assert_eq!(errors(""), ["the table has no joints; expected at least one row such as `revolute(q1, 0, 1m, 0)`"]);
    let many = vec!["revolute(q, 0, 1, 0)"; 17].iter().enumerate().map(|(i, r)| r.replace('q', &format!("q{i}"))).collect::<Vec<_>>().join(",");
    assert_eq!(errors(&many), ["more than 16 joints; a table has at most 16"]);
}

#[test]
fn keys_are_checked() {
    assert_eq!(errors(r#"name = "a", name = "b", revolute(q1, 0, 1, 0)"#), ["duplicate key `name`"]);
    assert_eq!(errors("revolute(q1, 0, 1, 0, limits = [0, 1], limits = [0, 2])"), ["duplicate key `limits`"]);
    assert_eq!(errors("revolute(q1, 0, 1, 0, mass = 1, speed = 2)").len(), 1);
    assert_eq!(errors(r#"file = "x.toml", revolute(q1, 0, 1, 0)"#), ["a row beside `file`; the table file holds the whole robot"]);
    assert_eq!(errors(r#"file = "no/such.toml""#), ["no/such.toml: cannot read the table file: no such file"]);
    assert_eq!(errors("gravity = [0, -9.81], revolute(q1, 0, 1, 0)"), ["expected 3 numbers `[gx, gy, gz]`, found 2"]);
}

fn warnings(args: &str) -> Vec<String> {
    let tokens: TokenStream = syn::parse_str(args).unwrap();
    let input = parse_args(tokens, None, "Robot").unwrap_or_else(|e| panic!("{e}"));
    input.warnings.iter().map(|w| format!("{}: {}", w.kind, w.message)).collect()
}

/// A new user's IRB 120 in degrees without `deg`: every bare angle beyond ±2π is a
/// warning naming its cell and its value in rad and degrees, in the order written.
#[test]
fn bare_angles_beyond_a_turn_are_warnings() {
    let w = warnings(
        "revolute(q1, 290mm, 0, -90, limits = [-165, 165]),
         revolute(q2 - 90, 0, 270mm, 0, limits = [-110deg, 110deg]),
         prismatic(400, q3, 0, 0, limits = [0, 100]),
         revolute(q4, 0, 0, 2 * 180),
         base = { xyz = [0, 0, 1000], rpy = [0, 0, 180] }",
    );
    let degrees = "a bare angle is in radians; for degrees";
    assert_eq!(
        w,
        [
            format!("bare_angle: `-90` in the α cell of joint 1 is -90 rad (-5156.6°): {degrees} write `-90deg`"),
            format!("bare_angle: `-165` in the `limits` of joint 1 is -165 rad (-9453.8°): {degrees} write `-165deg`"),
            format!("bare_angle: `165` in the `limits` of joint 1 is 165 rad (9453.8°): {degrees} write `165deg`"),
            format!("bare_angle: `90` in the θ cell of joint 2 is 90 rad (5156.6°): {degrees} write `90deg`"),
            format!("bare_angle: `400` in the θ cell of joint 3 is 400 rad (22918.3°): {degrees} write `400deg`"),
            format!("bare_angle: `2 * 180` in the α cell of joint 4 is 360 rad (20626.5°): {degrees} give its numbers the suffix `deg`"),
            format!("bare_angle: `180` in the `rpy` of `base` is 180 rad (10313.2°): {degrees} write `180deg`"),
        ]
    );
}

/// Units, ±2π and lengths are not warnings; nor is the prismatic joint's stroke.
#[test]
fn angles_with_units_or_within_a_turn_are_not_warnings() {
    assert_eq!(warnings(SCARA), Vec::<String>::new());
    let w = warnings(
        "revolute(q1 - 2*pi, 0, 1, -pi, limits = [-400deg, 400deg]),
         revolute(q2, 1000mm, 500, 6.2),
         prismatic(0, q3 + 100, 0, 0, limits = [-500, 500]),
         tool = { xyz = [0, 0, 100mm], rpy = [10rad, 0, 0] }",
    );
    assert_eq!(w, Vec::<String>::new());
}

/// A missing file names the path as written and where it was looked for; a file
/// without an angle unit whose angles exceed 2π gives one warning for all of them, and
/// one without a length unit whose lengths look like millimetres one more, on the
/// literal, with the file's line and column.
#[test]
fn the_file_form_says_where_it_looked_and_passes_on_units_warnings() {
    let dir = std::env::temp_dir().join(format!("denavit-codegen-file-form-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let parse = |args: &str| parse_args(syn::parse_str(args).unwrap(), Some(&dir), "Robot");
    let e = parse(r#"file = "robots/irb120.toml""#).unwrap_err().to_string();
    let expected = format!(
        "robots/irb120.toml: cannot read the table file: no such file; looked for `{}` (`file` is relative to CARGO_MANIFEST_DIR, the directory of the package's Cargo.toml)",
        dir.join("robots/irb120.toml").display()
    );
    assert_eq!(e, expected);
    let toml = "name = \"irb120\"\nconvention = \"standard\"\n\n[[joint]]\ntype = \"revolute\"\ntheta = 0\nd = 0.29\na = 0\nalpha = -90\nlimits = [-165, 165]\n";
    std::fs::write(dir.join("irb120.toml"), toml).unwrap();
    let input = parse(r#"file = "irb120.toml""#).unwrap_or_else(|e| panic!("{e}"));
    let w: Vec<String> = input.warnings.iter().map(|w| format!("{}: {}", w.kind, w.message)).collect();
    let tail = "read as radians because the file has no angle unit (joint 1 `alpha`, `limits`); for degrees add `units = { angle = \"deg\" }`";
    assert_eq!(w, [format!("bare_angle: irb120.toml:9:9: 2 angles exceed 2π, {tail}")]);
    assert_eq!(input.table.joints[0].alpha, -90.0);
    // The same in millimetres: one more warning, for the lengths.
    std::fs::write(dir.join("irb120.toml"), toml.replace("d = 0.29", "d = 290")).unwrap();
    let input = parse(r#"file = "irb120.toml""#).unwrap_or_else(|e| panic!("{e}"));
    let kinds: Vec<&str> = input.warnings.iter().map(|w| w.kind).collect();
    assert_eq!(kinds, ["millimetre_lengths", "bare_angle"]);
    assert!(input.warnings[0].message.starts_with("irb120.toml:7:5: joint 1: `d` is over 10 m: the lengths look like millimetres"), "{}", input.warnings[0].message);
    let _ = std::fs::remove_dir_all(&dir);
}
