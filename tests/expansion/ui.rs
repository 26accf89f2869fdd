//! Compile-error tests of `#[robot]`: one file per mistake in `ui/` (the table files they
//! read stay in the repository's `tests/ui/`, beside the CLI's tests of the same files), the
//! compiler's output beside it (`TRYBUILD=overwrite cargo test -p denavit-expansion-tests --test ui` updates them).

/// trybuild compiles the cases in a package under `target/`; `file = "…"` paths are
/// meant relative to the repository root, which `DENAVIT_MANIFEST_DIR` tells the macro.
fn cases() -> trybuild::TestCases {
    std::env::set_var("DENAVIT_MANIFEST_DIR", concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    trybuild::TestCases::new()
}

/// Mistakes of the inline table and of the attribute, each a compile error on its token.
#[test]
fn inline_mistakes_are_compile_errors() {
    let t = cases();
    for case in [
        "unknown-unit",
        "missing-cell",
        "extra-cell",
        "two-variables",
        "variable-in-alpha",
        "variable-in-wrong-cell",
        "no-variable",
        "not-a-number",
        "wrong-unit",
        "unknown-key",
        "unknown-row-key",
        "unknown-convention",
        "duplicate-key",
        "no-joints",
        "too-many-joints",
        "inverted-limits",
        "negative-mass",
        "partial-inertia",
        "incomplete-inertia",
        "inertia-not-psd",
        "non-finite",
        "all-errors-together",
        "three-mistakes",
        "struct-still-defined",
        "bad-cell-with-uses",
        "unparsable-row-with-uses",
        "not-a-struct",
        "generic-struct",
        "missing-file",
        "file-with-rows",
        "ik-not-closed-form",
        "ik-unknown-option",
        "ik-free-mistakes",
    ] {
        t.compile_fail(format!("ui/{case}.rs"));
    }
    t.pass("ui/pass-inline.rs");
    t.pass("ui/pass-ik.rs");
}

/// The short names the generated functions import inside their bodies collide with
/// nothing of the user's: items and robots named like them compile, warnings denied.
#[test]
fn imported_names_collide_with_nothing() {
    cases().pass("ui/pass-hostile-names.rs");
}

/// The file form end to end: a table that parses, one that does not and one that is no
/// robot (their errors carry the file's line:column, as the loader and the CLI say).
#[test]
fn file_form() {
    let t = cases();
    t.pass("ui/pass-file.rs");
    t.compile_fail("ui/bad-toml.rs");
    t.compile_fail("ui/not-a-robot.rs");
    t.compile_fail("ui/bad-file-with-uses.rs");
    t.compile_fail("ui/not-toml-with-uses.rs");
}

/// The URDF form end to end: the UR5 and the Panda from their URDFs; the loader's
/// errors (file:line:column) on the `urdf` string; the keys it needs and refuses; its
/// warnings.
#[test]
fn urdf_form() {
    let t = cases();
    t.pass("ui/pass-urdf.rs");
    for case in [
        "urdf-unknown-tip",
        "urdf-bad-value",
        "urdf-beside-file",
        "tip-without-urdf",
        "urdf-without-tip",
        "urdf-xacro",
        "urdf-warnings",
    ] {
        t.compile_fail(format!("ui/{case}.rs"));
    }
}

/// A method or bound of a trait the robot does not implement, or that is not in scope:
/// the message names `denavit::…` and says what the table lacks.
#[test]
fn missing_traits_say_what_is_missing() {
    let t = cases();
    for case in ["no-dynamics", "wrong-joint-count", "trait-not-imported", "no-ik-free"] {
        t.compile_fail(format!("ui/{case}.rs"));
    }
}
