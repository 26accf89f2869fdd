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

mod angles;
mod convert;
mod lengths;
mod raw;

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use crate::model::table::{DhTable, TableError, TableWarning};
use raw::Problem;

/// A table read from a file, with the warnings it raised.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    /// The table, validated, in SI units.
    pub table: DhTable,
    /// Doubtful but accepted features, each at the value it is about, in file order.
    pub warnings: Vec<LoadWarning>,
}

/// Why a table file was not loaded, and where.
///
/// `line` and `column` count from 1 (columns in characters) and point at the start of
/// `span`, the byte range of the offending text in the source. An error that has no
/// place in the text (the file could not be read, [`LoadErrorKind::Io`]) has line and
/// column 0 and an empty span. Display is `path:line:column: message`, leaving out the
/// parts that are absent.
#[derive(Debug)]
#[non_exhaustive]
pub struct LoadError {
    /// The file, if the source came from one.
    pub path: Option<PathBuf>,
    /// Line of the offending value, from 1 (0: no position).
    pub line: usize,
    /// Column of the offending value in characters, from 1 (0: no position).
    pub column: usize,
    /// Byte range of the offending value in the source.
    pub span: Range<usize>,
    /// What is wrong and what was expected, lowercase.
    pub message: String,
    /// The kind of error.
    pub kind: LoadErrorKind,
}

/// The kinds of [`LoadError`].
#[derive(Debug)]
#[non_exhaustive]
pub enum LoadErrorKind {
    /// The file could not be read; line and column are 0.
    Io(std::io::Error),
    /// Not TOML, or not shaped like a table file: an unknown or missing key, a value
    /// of the wrong type, a number that is not finite.
    Syntax,
    /// A value the format does not accept: an unknown keyword or unit, an array of the
    /// wrong length, a name too long for its fixed-capacity string, an incomplete
    /// inertial group.
    Value,
    /// The table is not a valid robot ([`DhTable::errors`], or too many joints).
    Table(TableError),
}

/// A [`TableWarning`] at the place in the file it is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoadWarning {
    /// What is doubtful.
    pub warning: TableWarning,
    /// The file, if the source came from one.
    pub path: Option<PathBuf>,
    /// Line of the value it is about (a joint's `inertia`, an angle), from 1.
    pub line: usize,
    /// Column of that value in characters, from 1.
    pub column: usize,
    /// Byte range of that value.
    pub span: Range<usize>,
}

/// Every problem of a table file, in file order, and the table as far as it could be
/// read.
///
/// Display is one `path:line:column: message` line per problem. The first problem is
/// [`LoadErrors::first`]; [`LoadErrors::iter`] gives them all.
#[derive(Debug)]
pub struct LoadErrors {
    first: Box<LoadError>,
    rest: Vec<LoadError>,
    table: Option<Box<DhTable>>,
}

impl LoadErrors {
    /// The first problem in the file.
    #[must_use]
    pub fn first(&self) -> &LoadError {
        &self.first
    }

    /// Every problem, in file order.
    pub fn iter(&self) -> impl Iterator<Item = &LoadError> {
        core::iter::once(&*self.first).chain(&self.rest)
    }

    /// Every problem, in file order, to change (e.g. to name the file differently).
    pub fn iter_mut(&mut self) -> impl Iterator<Item = &mut LoadError> {
        core::iter::once(&mut *self.first).chain(&mut self.rest)
    }

    /// The table as far as the text could be read, a placeholder (zero, or the first
    /// keyword) in place of each bad value; not a valid robot. `None` when the text is
    /// not TOML or could not be read. For tools that carry on after an error, e.g. to
    /// know how many rows a file has.
    #[must_use]
    pub fn partial_table(&self) -> Option<&DhTable> {
        self.table.as_deref()
    }

    fn one(error: LoadError) -> Self {
        Self { first: Box::new(error), rest: Vec::new(), table: None }
    }
}

impl IntoIterator for LoadErrors {
    type Item = LoadError;
    type IntoIter = core::iter::Chain<core::iter::Once<LoadError>, std::vec::IntoIter<LoadError>>;

    fn into_iter(self) -> Self::IntoIter {
        core::iter::once(*self.first).chain(self.rest)
    }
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
            LoadWarning { warning, path: path.map(Path::to_path_buf), line, column, span }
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

impl LoadError {
    fn new(source: &str, path: Option<&Path>, span: Range<usize>, message: String, kind: LoadErrorKind) -> Self {
        let (line, column) = line_column(source, span.start);
        Self { path: path.map(Path::to_path_buf), line, column, span, message, kind }
    }
}

/// The 1-based line and character column of byte `offset` (clamped to the source).
fn line_column(source: &str, offset: usize) -> (usize, usize) {
    let before = source.char_indices().take_while(|&(i, _)| i < offset).map(|(_, c)| c);
    before.fold((1, 1), |(line, column), c| match c {
        '\n' => (line + 1, 1),
        _ => (line, column + 1),
    })
}

/// Writes `path:line:column: `, leaving out what is absent.
fn write_place(f: &mut fmt::Formatter<'_>, path: Option<&Path>, line: usize, column: usize) -> fmt::Result {
    if let Some(p) = path {
        write!(f, "{}:", p.display())?;
    }
    if line > 0 {
        write!(f, "{line}:{column}:")?;
    }
    match path.is_some() || line > 0 {
        true => f.write_str(" "),
        false => Ok(()),
    }
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_place(f, self.path.as_deref(), self.line, self.column)?;
        f.write_str(&self.message)
    }
}

impl std::error::Error for LoadError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.kind {
            LoadErrorKind::Io(e) => Some(e),
            LoadErrorKind::Table(e) => Some(e),
            LoadErrorKind::Syntax | LoadErrorKind::Value => None,
        }
    }
}

impl fmt::Display for LoadErrors {
    /// One `path:line:column: message` line per problem.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.iter().enumerate() {
            if i > 0 {
                f.write_str("\n")?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for LoadErrors {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.first.source()
    }
}

/// One line of warnings to show a user: a [`LoadWarning`], or every bare angle of a
/// file at the first (see [`summary`]). Display is `path:line:column: warning: message`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WarningLine<'a> {
    /// The warning (the first, for several bare angles): its kind and place.
    pub first: &'a LoadWarning,
    /// What is doubtful, without the place.
    pub message: String,
}

/// `warnings` as lines to show a user, in file order: each as [`LoadWarning`] says it,
/// but every bare angle in one line at the first (a data sheet typed in without
/// `units` has a dozen): `12 angles exceed 2π, read as radians because the file has no
/// angle unit (joint 1 `alpha`, `limits`; joint 2 …); for degrees add
/// `units = { angle = "deg" }``.
#[must_use]
pub fn summary(warnings: &[LoadWarning]) -> Vec<WarningLine<'_>> {
    let bare: Vec<&LoadWarning> = warnings.iter().filter(|w| matches!(w.warning, TableWarning::BareAngle { .. })).collect();
    let mut out = Vec::new();
    for w in warnings {
        match w.warning {
            TableWarning::BareAngle { .. } if bare.len() > 1 => {
                if core::ptr::eq(w, bare[0]) {
                    out.push(WarningLine { first: w, message: bare_angles(&bare) });
                }
            }
            _ => out.push(WarningLine { first: w, message: w.warning.to_string() }),
        }
    }
    out
}

/// The message of several bare-angle warnings: how many, and each joint's keys.
fn bare_angles(bare: &[&LoadWarning]) -> String {
    let mut cells = String::new();
    let mut last = None;
    for w in bare {
        let TableWarning::BareAngle { joint, field } = w.warning else { continue };
        let same = last == Some(joint);
        let sep = if cells.is_empty() { "" } else if same { ", " } else { "; " };
        let owner = match joint {
            Some(j) if !same => format!("joint {} ", j + 1),
            _ => String::new(),
        };
        let rpy = if joint.is_none() { " rpy" } else { "" };
        cells.push_str(&format!("{sep}{owner}`{field}`{rpy}"));
        last = Some(joint);
    }
    format!(
        "{} angles exceed 2π, read as radians because the file has no angle unit ({cells}); for degrees add `units = {{ angle = \"deg\" }}`",
        bare.len()
    )
}

impl fmt::Display for WarningLine<'_> {
    /// `path:line:column: warning: message`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_place(f, self.first.path.as_deref(), self.first.line, self.first.column)?;
        write!(f, "warning: {}", self.message)
    }
}

impl fmt::Display for LoadWarning {
    /// `path:line:column: warning: message`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_place(f, self.path.as_deref(), self.line, self.column)?;
        write!(f, "warning: {}", self.warning)
    }
}
