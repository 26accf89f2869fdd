//! Why a table has no closed form, in the table's own cells: the runtime's reason (a
//! condition on the joint axes) followed by the DH parameters that decide it, so that
//! `ik = "closed_form"` points at the cell to change.

use denavit_runtime::closed_form::ClosedFormIkError;
use denavit_runtime::{Convention, DhTable};

/// The row (from 0) and name of the cell between axes i and i + 1 (from 1): row i of a
/// standard table (`a3` is row 3's a), row i + 1 of a modified one (`a3` is row 4's
/// a_{i−1}); the same symbol either way.
fn link(table: &DhTable, i: usize) -> Option<usize> {
    let row = match table.convention {
        Convention::Standard => i.checked_sub(1)?,
        Convention::Modified => i,
    };
    (row < table.dof()).then_some(row)
}

/// `a5 = 0.1 m` for the common normal of axes i and i + 1.
fn length(table: &DhTable, i: usize) -> Option<String> {
    link(table, i).map(|r| format!("a{i} = {} m", trim(table.joints[r].a)))
}

/// `alpha2 = 0.5 rad` for the twist of axes i and i + 1.
fn twist(table: &DhTable, i: usize) -> Option<String> {
    link(table, i).map(|r| format!("alpha{i} = {} rad", trim(table.joints[r].alpha)))
}

fn trim(x: f64) -> String {
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

/// The cells that decide the failed condition.
fn cells(table: &DhTable, e: &ClosedFormIkError) -> Vec<String> {
    match *e {
        ClosedFormIkError::WristApart { axes: [i, j], .. } if j == i + 1 => [length(table, i), twist(table, i)].into_iter().flatten().collect(),
        ClosedFormIkError::WristPoints { .. } => vec![format!("d5 = {} m", trim(table.joints.get(4).map_or(0.0, |j| j.d)))],
        ClosedFormIkError::Shoulder { .. } => [length(table, 1), twist(table, 2)].into_iter().flatten().collect(),
        ClosedFormIkError::NotParallel { axes: [_, j], .. } => (1..j).filter_map(|i| twist(table, i)).collect(),
        ClosedFormIkError::AxesApart { axes: [i, j], .. } if j == i + 1 => length(table, i).into_iter().collect(),
        ClosedFormIkError::PitchAxes { axes: [i, j], .. } => (i..j).filter_map(|k| twist(table, k)).collect(),
        ClosedFormIkError::RollAxis { .. } => twist(table, 4).into_iter().collect(),
        ClosedFormIkError::ParallelAxes { axes: [1, 2] } if table.dof() == 5 => twist(table, 1).into_iter().collect(),
        _ => Vec::new(),
    }
}

/// The runtime's reason, with the cells that decide it: "axes 4, 5, 6 do not meet: axes
/// 5 and 6 are 0.1 m apart (a5 = 0.1 m, alpha5 = 1.570796 rad)".
#[must_use]
pub fn explain(table: &DhTable, e: &ClosedFormIkError) -> String {
    let cells = cells(table, e);
    if cells.is_empty() {
        e.to_string()
    } else {
        format!("{e} ({})", cells.join(", "))
    }
}
