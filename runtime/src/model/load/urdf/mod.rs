//! The URDF loader of [`DhTable`] (feature `std`): a serial chain of a URDF, from a
//! root link down to a tip link, as an exact DH table.
//!
//! - **q is the URDF's joint positions**: rows are the chain's revolute, continuous and
//!   prismatic joints in order, z_i along each joint's axis with its sign, and θ (or d)
//!   offsets chosen so that the DH frames at q = 0 are where the URDF puts its links at
//!   q = 0. K(q) of the table is the tip link's pose in the root link's frame, for every
//!   q; `base` and `tool` carry what DH cannot.
//! - **Geometry** (`frames.rs`): the common normal of consecutive axes; parallel,
//!   anti-parallel (α = π), intersecting and coincident axes and prismatic joints (a
//!   direction with a free line) each take the choice that keeps a and d small.
//!   Nearly parallel axes (a calibrated URDF) stay exact, with a warning naming the two
//!   joints and the precision their far-away normal costs.
//! - **Inertia** (`lump.rs`): each link's `<inertial>` (origin xyz and rpy, mass, tensor
//!   about the COM in the rotated frame) re-expressed in the DH link frame that carries
//!   it; links carried through fixed joints, and through movable joints off the chain
//!   (held at 0, with a warning naming them), are lumped into one body per DH link. A
//!   link without `<inertial>` is massless; a chain without any gives a kinematics-only
//!   table.
//! - **Joints**: revolute (limits from `<limit>`), continuous (no limits), prismatic,
//!   fixed. A mimic, floating or planar joint on the chain is an error naming it, and so
//!   are a tip not below the root and an unknown link (with the nearest names).
//! - **Errors** name the line and column and what was expected: a value that is not
//!   numbers, a missing attribute, a joint whose link does not exist, duplicate names, a
//!   cycle; xacro markup says to run xacro first.
//!
//! ```
//! use denavit_runtime::urdf::{self, UrdfChain};
//! use denavit_runtime::{Convention, DhChain, Kinematics};
//! use denavit_runtime::nalgebra::Vector2;
//!
//! let urdf = r#"<robot name="two links">
//!   <link name="base"/> <link name="upper"/> <link name="tool"/>
//!   <joint name="shoulder" type="revolute">
//!     <parent link="base"/> <child link="upper"/>
//!     <origin xyz="0 0 0.3"/> <axis xyz="0 0 1"/> <limit lower="-2" upper="2" effort="1" velocity="1"/>
//!   </joint>
//!   <joint name="elbow" type="continuous">
//!     <parent link="upper"/> <child link="tool"/> <origin xyz="0.5 0 0"/> <axis xyz="0 0 1"/>
//!   </joint>
//! </robot>"#;
//! let loaded = urdf::parse(urdf, None, &UrdfChain { root: None, tip: "tool", convention: Convention::Standard })?;
//! let t = &loaded.table;
//! // Parallel axes: the normal through frame 0's origin (d1 = 0), so the 0.3 m is d2.
//! assert_eq!((t.joints[0].name.as_str(), t.joints[0].d, t.joints[0].a), ("shoulder", 0.0, 0.5));
//! assert_eq!((t.joints[1].name.as_str(), t.joints[1].d, t.joints[1].a), ("elbow", 0.3, 0.0));
//! assert_eq!(t.joints[0].limits, Some([-2.0, 2.0]));
//! let arm = DhChain::<f64, 2>::from_table(t)?;
//! let k = arm.fk(&Vector2::new(0.5, 0.0));
//! assert!((k[(0, 3)] - 0.5 * 0.5f64.cos()).abs() < 1e-15 && (k[(2, 3)] - 0.3).abs() < 1e-15);
//!
//! // Errors at line:column, naming what is wrong.
//! let e = DhTable::from_urdf_str(&urdf.replace("0.5 0 0", "0.5 0"), None, "tool").unwrap_err();
//! assert_eq!(e.to_string(), "8:62: joint `elbow`: `<origin>`: `xyz`: expected 3 finite numbers, found \"0.5 0\"");
//! # use denavit_runtime::DhTable;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod check;
mod convert;
mod frames;
mod lump;
mod tree;
mod xml;

use std::path::Path;

use super::errors::{line_column, LoadError, LoadErrorKind, LoadErrors, LoadWarning};
use super::raw::Problem;
use super::{io_reason, Loaded};
use crate::model::table::{Convention, DhTable, TableError, TableWarning};
use tree::Fault;

/// What [`parse_checked`] found beside the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The largest difference between the table's K(q) and the URDF multiplied out, in
    /// the entries of the 4×4 matrices, translations relative to the chain's size (0
    /// when no configuration was checked).
    pub worst: f64,
    /// Per row, the URDF joint and child link it comes from:
    /// ``URDF joint `elbow` → link `forearm` ``.
    pub rows: Vec<String>,
}

/// Which chain of a URDF to read, and in which DH convention.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UrdfChain<'a> {
    /// The chain's first link, whose frame is the table's world frame; `None`: the
    /// URDF's root link.
    pub root: Option<&'a str>,
    /// The chain's last link, whose pose K(q) is.
    pub tip: &'a str,
    /// The rows' convention.
    pub convention: Convention,
}

/// Reads the chain `chain` of the URDF text `source`; `path`, if given, is named in
/// errors and warnings (see the [module documentation](self)).
///
/// # Errors
/// Every problem of the text at its line and column (only a text that is not XML stops
/// at its first), then those of the chain; a root or tip that is not a link has line
/// and column 0.
pub fn parse(source: &str, path: Option<&Path>, chain: &UrdfChain<'_>) -> Result<Loaded, LoadErrors> {
    parse_checked(source, path, chain, 0).map(|(loaded, _)| loaded)
}

/// [`parse`], and the URDF evaluated directly against the table at `samples` seeded
/// configurations (within the limits; revolute joints without limits in ±π, prismatic
/// ones in ±the chain's size): the tip pose as the product of the chain's origin
/// transforms and joint motions, with nothing of the DH code, against K(q) (the
/// [`Report`]'s `worst`). `denavit urdf --check` prints it; the `#[robot(urdf = …)]`
/// attribute refuses a table where it exceeds 1e-9.
///
/// # Errors
/// As [`parse`].
pub fn parse_checked(source: &str, path: Option<&Path>, chain: &UrdfChain<'_>, samples: usize) -> Result<(Loaded, Report), LoadErrors> {
    let at = |p: Problem| LoadError::new(source, path, p.span, p.message, p.kind);
    let mut problems = Vec::new();
    let urdf = xml::read(source, &mut problems).map_err(|p| LoadErrors::one(at(p)))?;
    if !problems.is_empty() {
        return Err(errors(problems.into_iter().map(at).collect()));
    }
    let tree = tree::chain(&urdf, chain.root, chain.tip).map_err(|faults| {
        errors(faults.into_iter().map(|f| match f {
            Fault::Text(p) => at(p),
            Fault::Argument(message) => unplaced(path, message, LoadErrorKind::Value),
        }).collect())
    })?;
    let ends = (urdf.links[tree.root].name.as_str(), chain.tip);
    let (table, caveats, scale) = convert::table(&urdf, &tree, chain.convention, path, ends).map_err(|stops| {
        errors(stops.into_iter().map(|(span, message, e)| {
            let kind = e.map_or(LoadErrorKind::Value, LoadErrorKind::Table);
            if span.is_empty() { unplaced(path, message, kind) } else { at(Problem { span, message, kind }) }
        }).collect())
    })?;
    // A joint's problems and doubts sit on its `name` in the URDF.
    let joint_span = |k: Option<usize>| k.and_then(|k| tree.movable.get(k)).map_or(0..0, |&j| urdf.joints[j].span.clone());
    let invalid: Vec<LoadError> = table.errors().map(|e| {
        let message = match table_joint(&e) {
            Some(k) => format!("joint `{}`: {}", table.joints[k].name, e.to_string().split_once(": ").map_or(e.to_string(), |(_, m)| m.to_owned())),
            None => e.to_string(),
        };
        at(Problem { span: joint_span(table_joint(&e)), message, kind: LoadErrorKind::Table(e) })
    }).collect();
    if !invalid.is_empty() {
        return Err(errors(invalid));
    }
    let mut warnings: Vec<LoadWarning> = caveats
        .into_iter()
        .map(|(kind, span, message)| {
            let (line, column) = line_column(source, span.start);
            LoadWarning { warning: TableWarning::Urdf(kind), message, path: path.map(Path::to_path_buf), line, column, span }
        })
        .collect();
    warnings.extend(table.warnings().map(|warning| {
        let span = joint_span(warning.joint());
        let (line, column) = line_column(source, span.start);
        LoadWarning { warning, message: warning.to_string(), path: path.map(Path::to_path_buf), line, column, span }
    }));
    warnings.sort_by_key(|w| w.span.start);
    let worst = if samples > 0 { check::worst(&urdf, &tree, &table, samples, scale) } else { 0.0 };
    Ok((Loaded { table, warnings }, Report { worst, rows: convert::rows(&urdf, &tree) }))
}

/// Reads and [`parse`]s the URDF file at `path`.
///
/// # Errors
/// One [`LoadErrorKind::Io`] error if the file cannot be read, one error for a `.xacro`
/// file, else every problem, as [`parse`].
pub fn read(path: &Path, chain: &UrdfChain<'_>) -> Result<Loaded, LoadErrors> {
    read_checked(path, chain, 0).map(|(loaded, _)| loaded)
}

/// Reads the URDF file at `path` and checks its table, as [`parse_checked`].
///
/// # Errors
/// As [`read`].
pub fn read_checked(path: &Path, chain: &UrdfChain<'_>, samples: usize) -> Result<(Loaded, Report), LoadErrors> {
    if path.extension().is_some_and(|e| e == "xacro") {
        let message = "a xacro file; run xacro first (`xacro robot.urdf.xacro > robot.urdf`) and read the URDF it prints".to_owned();
        return Err(LoadErrors::one(unplaced(Some(path), message, LoadErrorKind::Syntax)));
    }
    let source = std::fs::read_to_string(path).map_err(|e| {
        let message = format!("cannot read the URDF file: {}", io_reason(&e));
        LoadErrors::one(unplaced(Some(path), message, LoadErrorKind::Io(e)))
    })?;
    parse_checked(&source, Some(path), chain, samples)
}

/// Errors in file order (at least one).
fn errors(mut all: Vec<LoadError>) -> LoadErrors {
    all.sort_by_key(|e| e.span.start);
    let mut all = all.into_iter();
    // Never empty: every caller has at least one error.
    let first = all.next().unwrap_or_else(|| unplaced(None, "no error".to_owned(), LoadErrorKind::Syntax));
    LoadErrors { first: Box::new(first), rest: all.collect(), table: None }
}

/// An error without a place in the text (line and column 0).
fn unplaced(path: Option<&Path>, message: String, kind: LoadErrorKind) -> LoadError {
    LoadError { path: path.map(Path::to_path_buf), line: 0, column: 0, span: 0..0, message, kind }
}

/// The joint (from 0) a validation error is about.
fn table_joint(e: &TableError) -> Option<usize> {
    match *e {
        TableError::NonFinite { joint, .. } => joint,
        TableError::InvertedLimits { joint } | TableError::NegativeMass { joint } | TableError::PartialInertia { joint } | TableError::InertiaNotPsd { joint } => Some(joint),
        _ => None,
    }
}

impl DhTable {
    /// Reads the chain `root` (default: the URDF's root link) → `tip` of a URDF text as
    /// a standard-DH table (see [`crate::load::urdf`]; [`parse`] for the modified
    /// convention and the warnings).
    ///
    /// # Errors
    /// Every problem, as [`parse`].
    pub fn from_urdf_str(source: &str, root: Option<&str>, tip: &str) -> Result<DhTable, LoadErrors> {
        parse(source, None, &UrdfChain { root, tip, convention: Convention::Standard }).map(|l| l.table)
    }

    /// Reads the chain `root` → `tip` of a URDF file as a standard-DH table, as
    /// [`DhTable::from_urdf_str`]; errors name the path.
    ///
    /// # Errors
    /// As [`read`].
    pub fn from_urdf_path(path: impl AsRef<Path>, root: Option<&str>, tip: &str) -> Result<DhTable, LoadErrors> {
        read(path.as_ref(), &UrdfChain { root, tip, convention: Convention::Standard }).map(|l| l.table)
    }
}
