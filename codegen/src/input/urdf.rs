//! The URDF form, `urdf = "robots/urdf/ur5_robot.urdf", tip = "tool0"` (optionally
//! `root = "base_link"`, default the URDF's root link, and `convention = modified`): the
//! table of the chain root → tip, the path relative to `CARGO_MANIFEST_DIR` as for
//! `file`. The URDF is read by the runtime's loader, [`denavit_runtime::urdf`], so the
//! table is the one `denavit urdf` prints. At expansion time the loader also multiplies
//! the URDF out at [`Settings::urdf_check_configs`] seeded configurations against the
//! table's K(q); a difference beyond [`Settings::urdf_check_tolerance`] is an error.
//! Errors and warnings sit on the `urdf` literal, as the file form's (see [`Named`]).

use std::path::{Path, PathBuf};

use denavit_runtime::urdf::{read_checked, UrdfChain};
use denavit_runtime::{Convention, DhTable, LoadWarning, TableWarning, UrdfWarning};
use syn::LitStr;

use super::file::Named;
use super::warnings::Warning;
use super::Rejected;
use crate::settings::Settings;

/// The URDF chain an attribute names.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Chain<'a> {
    /// `urdf = "…"`.
    pub(crate) lit: &'a LitStr,
    /// `tip = "…"`.
    pub(crate) tip: &'a LitStr,
    /// `root = "…"`, if given.
    pub(crate) root: Option<&'a LitStr>,
    /// `convention = …`, default standard.
    pub(crate) convention: Convention,
}

/// The table of the chain, the absolute path of the URDF and the URDF's warnings (held
/// joints, nearly parallel axes, normalised axes) on the literal with their line and
/// column in the file. Errors sit on the literal, one per problem, as the file form's;
/// a table that does not reproduce the URDF's K(q) is an error naming the difference.
pub(crate) fn from_literal(
    chain: &Chain<'_>,
    manifest_dir: Option<&Path>,
) -> Result<(DhTable, PathBuf, Vec<Warning>), Rejected> {
    let file = Named::new(chain.lit, "urdf", manifest_dir);
    let (tip, root) = (chain.tip.value(), chain.root.map(LitStr::value));
    let which = UrdfChain { root: root.as_deref(), tip: &tip, convention: chain.convention };
    let settings = Settings::DEFAULT;
    let (loaded, report) = read_checked(&file.path, &which, settings.urdf_check_configs)
        .map_err(|mut errors| Rejected { error: file.errors(&mut errors), partial: None })?;
    if let Some(error) = unfaithful(&file, report.worst, &settings) {
        return Err(Rejected { error, partial: Some(Box::new(loaded.table)) });
    }
    let warnings = loaded.warnings.iter().filter_map(|w| Some(file.warning(kind(w)?, w, &w.message))).collect();
    Ok((loaded.table, file.path, warnings))
}

/// The error for a table whose K(q) differs from the URDF multiplied out by `worst`
/// (relative to the chain's size), if that is beyond the tolerance or not a number.
pub(super) fn unfaithful(file: &Named<'_>, worst: f64, settings: &Settings) -> Option<syn::Error> {
    let (tol, configs) = (settings.urdf_check_tolerance, settings.urdf_check_configs);
    (worst.is_nan() || worst > tol).then(|| {
        file.error(format!(
            "{}: the DH table does not reproduce the URDF: its K(q) differs from the URDF's joint transforms multiplied out by {worst:.1e} (more than {tol:.0e}) at {configs} seeded configurations; please report this URDF",
            file.written
        ))
    })
}

/// The warning kind (a Rust identifier, shown as the deprecated constant's name) of a
/// loader warning the macro passes on: the URDF's caveats. The table's own doubts (an
/// inertia breaking the triangle inequality) are left out, as in the file form, and so
/// is the reading of π/2 written with few digits as π/2, which nearly every ROS URDF
/// would raise on every build (`denavit urdf` shows it).
fn kind(w: &LoadWarning) -> Option<&'static str> {
    match w.warning {
        TableWarning::Urdf(UrdfWarning::HeldAtZero) => Some("held_joint"),
        TableWarning::Urdf(UrdfWarning::NearlyParallel) => Some("nearly_parallel_axes"),
        TableWarning::Urdf(UrdfWarning::AxisNormalised) => Some("normalised_axis"),
        TableWarning::Urdf(UrdfWarning::RightAngles) => None,
        TableWarning::Urdf(_) => Some("urdf_caveat"),
        _ => None,
    }
}
