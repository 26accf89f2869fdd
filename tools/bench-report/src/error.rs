//! What can go wrong in making the report.

use std::fmt;
use std::path::{Path, PathBuf};

/// Why the report could not be made.
#[derive(Debug)]
#[non_exhaustive]
pub(crate) enum ReportError {
    /// A file or directory could not be read or written.
    Io {
        /// The path.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A criterion file is not what criterion 0.5 writes.
    Json {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: serde_json::Error,
    },
    /// The Pinocchio table is not what `benches/pinocchio/bench.cpp` prints.
    Pinocchio {
        /// The file.
        path: PathBuf,
        /// The line (from 1) at fault, if one is.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// The command line is wrong; the text says how.
    Usage(String),
    /// No `<function>/<implementation>` benchmark under the directory.
    NoBenchmarks(PathBuf),
    /// Drawing the chart failed.
    Chart(String),
}

impl ReportError {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io { path: path.to_path_buf(), source }
    }

    pub(crate) fn json(path: &Path, source: serde_json::Error) -> Self {
        Self::Json { path: path.to_path_buf(), source }
    }
}

impl fmt::Display for ReportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, source } => write!(f, "{}: {source}", path.display()),
            Self::Json { path, source } => {
                write!(f, "{}: {source}; expected a file criterion 0.5 wrote", path.display())
            }
            Self::Pinocchio { path, line: Some(line), message } => write!(f, "{}:{line}: {message}", path.display()),
            Self::Pinocchio { path, line: None, message } => write!(f, "{}: {message}", path.display()),
            Self::Usage(msg) => write!(f, "{msg}"),
            Self::NoBenchmarks(root) => write!(
                f,
                "{}: no benchmark with ids `<group>/<function>/<implementation>`; run `cargo bench --bench peers` first",
                root.display()
            ),
            Self::Chart(msg) => write!(f, "drawing the chart: {msg}"),
        }
    }
}

impl std::error::Error for ReportError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            Self::Json { source, .. } => Some(source),
            _ => None,
        }
    }
}
