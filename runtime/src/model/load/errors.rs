//! What a load reports: a [`LoadError`] of a [`LoadErrorKind`] at its place in the
//! file, all of them as [`LoadErrors`] (with the table as far as it was read), a
//! [`LoadWarning`] for a doubtful value, each shown as `path:line:column: message`.

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use crate::model::table::{DhTable, TableError, TableWarning};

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
    /// What is doubtful, in words: the warning's own, or with the names only the file
    /// has (a URDF's joints).
    pub message: String,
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
    pub(super) first: Box<LoadError>,
    pub(super) rest: Vec<LoadError>,
    pub(super) table: Option<Box<DhTable>>,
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

    pub(super) fn one(error: LoadError) -> Self {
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

impl LoadError {
    pub(super) fn new(source: &str, path: Option<&Path>, span: Range<usize>, message: String, kind: LoadErrorKind) -> Self {
        let (line, column) = line_column(source, span.start);
        Self { path: path.map(Path::to_path_buf), line, column, span, message, kind }
    }
}

/// The 1-based line and character column of byte `offset` (clamped to the source).
pub(super) fn line_column(source: &str, offset: usize) -> (usize, usize) {
    let before = source.char_indices().take_while(|&(i, _)| i < offset).map(|(_, c)| c);
    before.fold((1, 1), |(line, column), c| match c {
        '\n' => (line + 1, 1),
        _ => (line, column + 1),
    })
}

/// Writes `path:line:column: `, leaving out what is absent.
pub(super) fn write_place(f: &mut fmt::Formatter<'_>, path: Option<&Path>, line: usize, column: usize) -> fmt::Result {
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

impl fmt::Display for LoadWarning {
    /// `path:line:column: warning: message`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_place(f, self.path.as_deref(), self.line, self.column)?;
        write!(f, "warning: {}", self.message)
    }
}
