//! The file form, `file = "robots/x.toml"`: the whole table from a TOML file, the path
//! relative to the package's `CARGO_MANIFEST_DIR`. The file is read by the runtime's
//! loader, [`denavit_runtime::load::read`], as everywhere else; this only puts its
//! error on the string literal and names the file as the literal does, and where it
//! was looked for when it cannot be read ([`Named`], which the URDF form shares).

use std::path::{Path, PathBuf};

use denavit_runtime::load;
use denavit_runtime::{Convention, DhTable, Joint, LoadErrorKind, LoadErrors, LoadWarning, TableWarning};
use syn::LitStr;

use super::warnings::Warning;
use super::Rejected;

/// The table of `file = "…"`, the absolute path it was read from and the file's
/// bare-angle warnings (on the literal, with their line and column in the file). Errors
/// sit on the string literal, one per problem of the file, and name the file as written
/// there and, when it cannot be read, the path it was looked for at (`manifest_dir`
/// joined with it); on an error, also the table as far as the file could be read.
pub(crate) fn from_literal(
    lit: &LitStr,
    manifest_dir: Option<&Path>,
) -> Result<(DhTable, PathBuf, Vec<Warning>), Rejected> {
    let file = Named::new(lit, "file", manifest_dir);
    let loaded = load::read(&file.path).map_err(|mut errors| {
        let error = file.errors(&mut errors);
        let partial = errors.partial_table().cloned().or_else(|| placeholder_rows(&file.path));
        Rejected { error, partial: partial.map(Box::new) }
    })?;
    // The units mistakes (an impossible inertia "as published" is the table's business).
    let units: Vec<LoadWarning> = loaded
        .warnings
        .iter()
        .filter(|w| matches!(w.warning, TableWarning::BareAngle { .. } | TableWarning::LengthsLikeMillimetres { .. }))
        .cloned()
        .collect();
    let warnings = load::summary(&units)
        .iter()
        .map(|w| {
            let kind = match w.first.warning {
                TableWarning::BareAngle { .. } => "bare_angle",
                _ => "millimetre_lengths",
            };
            file.warning(kind, w.first, &w.message)
        })
        .collect();
    Ok((loaded.table, file.path, warnings))
}

/// A file named by a string literal of the attribute, `file = "…"` or `urdf = "…"`:
/// its errors and warnings sit on the literal and name the file as written there.
#[derive(Debug)]
pub(super) struct Named<'a> {
    /// The literal.
    lit: &'a LitStr,
    /// Its key, `file` or `urdf`.
    key: &'static str,
    /// The path as written.
    pub(super) written: String,
    /// Where it is read: `manifest_dir` joined with the path written.
    pub(super) path: PathBuf,
    /// Whether `path` was joined to a manifest directory.
    joined: bool,
}

impl<'a> Named<'a> {
    /// The file `key = lit`, relative to `manifest_dir` if known.
    pub(super) fn new(lit: &'a LitStr, key: &'static str, manifest_dir: Option<&Path>) -> Self {
        let written = lit.value();
        let path = manifest_dir.map_or_else(|| PathBuf::from(&written), |dir| dir.join(&written));
        Self { lit, key, written, path, joined: manifest_dir.is_some() }
    }

    /// The loader's `errors` as one error on the literal per problem, each
    /// `written:line:column: message`, and for a file that cannot be read where it was
    /// looked for. Renames the file in `errors` to the path as written.
    pub(super) fn errors(&self, errors: &mut LoadErrors) -> syn::Error {
        for e in errors.iter_mut() {
            if matches!(e.kind, LoadErrorKind::Io(_)) && self.joined {
                e.message = self.looked_for(&e.message);
            }
            e.path = Some(PathBuf::from(&self.written));
        }
        let mut all = self.error(errors.first());
        for e in errors.iter().skip(1) {
            all.combine(self.error(e));
        }
        all
    }

    /// An error on the literal.
    pub(super) fn error(&self, message: impl std::fmt::Display) -> syn::Error {
        syn::Error::new(self.lit.span(), message)
    }

    /// A loader warning (`first` for its place) as a warning of `kind` on the literal,
    /// `written:line:column: message`.
    pub(super) fn warning(&self, kind: &'static str, first: &LoadWarning, message: &str) -> Warning {
        let message = format!("{}:{}:{}: {message}", self.written, first.line, first.column);
        Warning { kind, span: self.lit.span(), message }
    }

    /// The loader's `message` and where the file was looked for: `cannot read the table
    /// file: no such file; looked for `/…/robots/x.toml` (`file` is relative to …)`.
    fn looked_for(&self, message: &str) -> String {
        format!(
            "{message}; looked for `{}` (`{}` is relative to CARGO_MANIFEST_DIR, the directory of the package's Cargo.toml)",
            self.path.display(),
            self.key
        )
    }
}

/// For a file that is not TOML (the loader has no partial table): a table of as many
/// placeholder rows as the text has `[[joint]]` headers, with inertial parameters where
/// it has a `mass` key, so that the macro's placeholder impls have the user's N and the
/// uses of the struct add no errors of their own. `None` without headers.
fn placeholder_rows(path: &Path) -> Option<DhTable> {
    let text = std::fs::read_to_string(path).ok()?;
    let rows = text.lines().filter(|l| l.trim_start().starts_with("[[joint]]")).count();
    let mass = text.lines().any(|l| l.trim_start().starts_with("mass"));
    let row = |_| {
        let joint = Joint::revolute(0.0, 0.0, 0.0, 0.0);
        if mass { joint.with_inertial(0.0, [0.0; 3], [0.0; 6]) } else { joint }
    };
    (rows > 0).then(|| DhTable::new("placeholder", Convention::Standard).with_joints((0..rows).map(row)).ok()).flatten()
}
