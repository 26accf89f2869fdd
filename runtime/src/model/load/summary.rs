//! Warnings as lines to show a user ([`summary`]): each [`LoadWarning`] as it says
//! itself, but every bare angle of a file in one line at the first.

use std::fmt;

use super::errors::{write_place, LoadWarning};
use crate::model::table::TableWarning;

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
            _ => out.push(WarningLine { first: w, message: w.message.clone() }),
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
