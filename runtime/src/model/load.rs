//! The TOML loader of [`DhTable`] (feature `std`).
//!
//! A table file has top-level keys `name` and `convention` (`"standard"` or
//! `"modified"`), optional `units`, `gravity`, `source`, `base` and `tool`, and one
//! `[[joint]]` table per row, joint 1 first:
//!
//! ```toml
//! name = "KUKA SCARA (lecture II)"
//! convention = "standard"
//! units = { length = "mm", angle = "deg" }   # optional; default m and rad
//! gravity = [0.0, 0.0, -9.81]                # optional, m/s², world frame
//! source = "lecture II"                      # optional, free text
//! base = { xyz = [0, 0, 100], rpy = [0, 0, 90] }   # optional, both keys too
//!
//! [[joint]]
//! name = "q1"                  # optional; default q1, q2, …
//! type = "revolute"            # or "prismatic"
//! theta = 0.0                  # revolute: offset added to q
//! d = 246.0                    # prismatic: offset added to q
//! a = 125.0
//! alpha = 0.0
//! limits = [-170.0, 170.0]     # optional, in the file's units
//! mass = 2.0                   # optional group: mass, com, inertia, all or none
//! com = [-60.0, 0.0, 0.0]      # link frame i
//! inertia = [0.01, 0.02, 0.02, 0.0, 0.0, 0.0]   # ixx iyy izz ixy ixz iyz, about the COM
//! ```
//!
//! Units: the length unit (`"m"` or `"mm"`) applies to `d`, `a`, `com`, base/tool
//! `xyz` and the limits of prismatic joints; the angle unit (`"rad"` or `"deg"`) to
//! `theta`, `alpha`, base/tool `rpy` and the limits of revolute joints. `mass` is always
//! kg, `inertia` always kg·m², `gravity` always m/s². The [`DhTable`] holds SI values.
//!
//! Unknown keys, missing keys, values of the wrong type, `nan`/`inf`, unknown keywords
//! and everything [`DhTable::errors`] lists are each a [`LoadError`] at the line and
//! column of the offending value, its message naming the joint and the key:
//! ``joint 2: `alpha`: expected a number, found string "ninety"``. One reading reports
//! them all, in file order, as [`LoadErrors`]; only a text that is not TOML stops at its
//! first syntax error. Doubtful but accepted tables (see [`TableWarning`]) load with a
//! [`LoadWarning`] each: an inertia that breaks the triangle inequality, and, in a file
//! without an angle unit, an angle beyond ±2π (`alpha = -90` is −90 rad: write
//! `units = { angle = "deg" }` for degrees).
//!
//! [`read`] is the one way from a file to a table: [`DhTable::from_path`], the code
//! generator's `expand_file`, the `#[robot(file = "…")]` attribute and every `denavit`
//! subcommand go through it, so they report the same messages:
//! `path:line:column: message` for a problem in the text (validation errors name the
//! joint, `joint 2: mass is negative; …`, at the offending value), and
//! `path: cannot read the table file: no such file` when there is no text.
//!
//! The pieces: the walk of the TOML text into the raw format (`raw.rs`), raw → table in
//! SI units (`convert.rs`), the warnings only the file shows (`angles.rs`: bare angles,
//! `lengths.rs`: millimetre-like lengths), what a load reports (`errors.rs`) and the
//! warnings as lines for a user ([`summary()`], `summary.rs`).

mod angles;
mod convert;
mod errors;
mod lengths;
mod raw;
mod summary;
pub mod urdf;
mod write;

use std::ops::Range;
use std::path::Path;

use crate::model::table::{DhTable, TableWarning};
use errors::line_column;
pub use errors::{LoadError, LoadErrorKind, LoadErrors, LoadWarning};
use raw::Problem;
pub use summary::{summary, WarningLine};
pub use write::to_toml;

/// A table read from a file, with the warnings it raised.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    /// The table, validated, in SI units.
    pub table: DhTable,
    /// Doubtful but accepted features, each at the value it is about, in file order.
    pub warnings: Vec<LoadWarning>,
}

/// Reads a table file's text; `path`, if given, is named in errors and warnings.
///
/// Lengths are converted from the file's length unit, angles from its angle unit (see
/// the [module documentation](self)); mass is kg, inertia kg·m² and gravity m/s² in
/// every file. The table is validated.
///
/// # Errors
/// Every problem found, in file order, each with its line and column: unknown and
/// missing keys, values of the wrong type, bad keywords and what
/// [`DhTable::errors`] lists (only a text that is not TOML stops at its first error).
pub fn parse(source: &str, path: Option<&Path>) -> Result<Loaded, LoadErrors> {
    let at = |p: Problem| LoadError::new(source, path, p.span, p.message, p.kind);
    let (raw, mut problems) = raw::read(source).map_err(|p| LoadErrors::one(at(p)))?;
    let table = convert::table(&raw, &mut problems);
    for e in table.errors().filter(|e| !convert::about_unreadable(&raw, e)) {
        let span = convert::error_span(&raw, &e);
        problems.push(Problem { span, message: e.to_string(), kind: LoadErrorKind::Table(e) });
    }
    // File order; a stable sort keeps a value's own problem before its validation error.
    problems.sort_by_key(|p| p.span.start);
    let mut errors = problems.into_iter().map(at);
    if let Some(first) = errors.next() {
        return Err(LoadErrors { first: Box::new(first), rest: errors.collect(), table: Some(Box::new(table)) });
    }
    let at_inertia = |joint: usize| raw.joint.get(joint).and_then(|j| convert::joint_field(j.get_ref(), "inertia"));
    let mut warnings: Vec<(TableWarning, Range<usize>)> =
        table.warnings().map(|warning| (warning, warning.joint().and_then(at_inertia).unwrap_or(0..0))).collect();
    warnings.extend(angles::bare_angles(&raw));
    warnings.extend(lengths::millimetre_like(&raw));
    warnings.sort_by_key(|(_, span)| span.start);
    let warnings = warnings
        .into_iter()
        .map(|(warning, span)| {
            let (line, column) = line_column(source, span.start);
            LoadWarning { warning, message: warning.to_string(), path: path.map(Path::to_path_buf), line, column, span }
        })
        .collect();
    Ok(Loaded { table, warnings })
}

/// Reads and [`parse`]s the table file at `path`, named by `path` in errors and warnings.
///
/// # Errors
/// One [`LoadError`] of kind [`LoadErrorKind::Io`] (line and column 0, message
/// `cannot read the table file: …`) if the file cannot be read, else every problem of
/// the text, as [`parse`].
pub fn read(path: &Path) -> Result<Loaded, LoadErrors> {
    let source = std::fs::read_to_string(path).map_err(|e| {
        LoadErrors::one(LoadError {
            path: Some(path.to_path_buf()),
            line: 0,
            column: 0,
            span: 0..0,
            message: format!("cannot read the table file: {}", io_reason(&e)),
            kind: LoadErrorKind::Io(e),
        })
    })?;
    parse(&source, Some(path))
}

/// Why a file could not be read, lowercase: `no such file` rather than the system's
/// `No such file or directory (os error 2)`.
fn io_reason(e: &std::io::Error) -> String {
    if e.kind() == std::io::ErrorKind::NotFound {
        return "no such file".to_owned();
    }
    let text = e.to_string();
    let mut chars = text.chars();
    chars.next().map_or_else(String::new, |c| c.to_lowercase().chain(chars).collect())
}

impl DhTable {
    /// Reads a table from the text of a table file (format in [`crate::model::load`]). Lengths
    /// in the file's unit (m or mm), angles in its unit (rad or deg); mass in kg,
    /// inertia in kg·m², gravity in m/s²; the table holds SI values and is validated.
    /// Warnings are dropped here; [`DhTable::warnings`] lists them, [`parse`] places them.
    ///
    /// ```
    /// use denavit_runtime::{DhTable, JointKind};
    ///
    /// let t = DhTable::from_toml_str(r#"
    ///     name = "planar 2R"
    ///     convention = "standard"
    ///     units = { length = "mm", angle = "deg" }
    ///
    ///     [[joint]]
    ///     type = "revolute"
    ///     theta = 90
    ///     d = 0
    ///     a = 300
    ///     alpha = 0
    ///
    ///     [[joint]]
    ///     name = "elbow"
    ///     type = "revolute"
    ///     theta = 0
    ///     d = 0
    ///     a = 250
    ///     alpha = 0
    ///     limits = [-150, 150]
    /// "#)?;
    /// assert_eq!(t.dof(), 2);
    /// assert_eq!(t.joints[0].name.as_str(), "q1");
    /// assert_eq!(t.joints[0].kind, JointKind::Revolute);
    /// assert_eq!(t.joints[0].theta, std::f64::consts::FRAC_PI_2);
    /// assert_eq!(t.joints[1].a, 0.25);
    /// assert_eq!(t.joints[1].limits, Some([(-150.0f64).to_radians(), 150.0f64.to_radians()]));
    ///
    /// // Every problem at once, each at its line:column, naming its key.
    /// let joint = "joint = [{ type = \"revolute\", theta = 0, d = 0, a = \"one\", alpha = 0 }]";
    /// let e = DhTable::from_toml_str(&format!("name = \"x\"\nconvention = \"craig\"\n{joint}\n")).unwrap_err();
    /// assert_eq!(e.to_string(), "\
    ///     2:14: `convention`: unknown convention `craig`; expected `standard` or `modified`\n\
    ///     3:53: joint 1: `a`: expected a number, found string \"one\"");
    /// # Ok::<(), denavit_runtime::LoadErrors>(())
    /// ```
    ///
    /// # Errors
    /// Every problem of the text, as [`parse`].
    pub fn from_toml_str(s: &str) -> Result<DhTable, LoadErrors> {
        parse(s, None).map(|l| l.table)
    }

    /// Reads a table file (see [`DhTable::from_toml_str`]) with [`read`]; errors name
    /// the path. Warnings are dropped here, as in [`DhTable::from_toml_str`].
    ///
    /// # Errors
    /// As [`read`]: one [`LoadErrorKind::Io`] error (line and column 0) if the file
    /// cannot be read, else every problem of the text.
    pub fn from_path(path: impl AsRef<Path>) -> Result<DhTable, LoadErrors> {
        read(path.as_ref()).map(|l| l.table)
    }
}
