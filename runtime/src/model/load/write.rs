//! A table as the text of a table file ([`to_toml`]): the format [`super::parse`] reads,
//! in metres and radians, every number written so that it reads back to the same f64.

use std::fmt::Write as _;

use crate::model::table::{Convention, DhTable, JointKind, Transform};

/// The table file of `table`: `header` as comment lines at the top, then the keys, and
/// each row preceded by its comment from `row_comments` (if any). Numbers are in m and
/// rad, written in Rust's shortest round-trip form, so that [`super::parse`] of the text
/// gives a table [`DhTable::same_model`] as `table`.
#[must_use]
pub fn to_toml(table: &DhTable, header: &str, row_comments: &[String]) -> String {
    let mut out = String::new();
    for line in header.lines() {
        let _ = writeln!(out, "# {line}");
    }
    let convention = match table.convention {
        Convention::Standard => "standard",
        Convention::Modified => "modified",
    };
    let _ = writeln!(out, "\nname = {}\nconvention = \"{convention}\"", string(&table.name));
    let _ = writeln!(out, "units = {{ length = \"m\", angle = \"rad\" }}\ngravity = {}", numbers(&table.gravity));
    if !table.source.is_empty() {
        let _ = writeln!(out, "source = {}", string(&table.source));
    }
    for (key, t) in [("base", &table.base), ("tool", &table.tool)] {
        if let Some(Transform { xyz, rpy }) = t {
            let _ = writeln!(out, "{key} = {{ xyz = {}, rpy = {} }}", numbers(xyz), numbers(rpy));
        }
    }
    for (i, j) in table.joints.iter().enumerate() {
        out.push('\n');
        if let Some(comment) = row_comments.get(i) {
            let _ = writeln!(out, "# {comment}");
        }
        let kind = match j.kind {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        };
        let _ = writeln!(out, "[[joint]]\nname = {}\ntype = \"{kind}\"", string(&j.name));
        let _ = writeln!(out, "theta = {:?}\nd = {:?}\na = {:?}\nalpha = {:?}", j.theta, j.d, j.a, j.alpha);
        if let Some(limits) = j.limits {
            let _ = writeln!(out, "limits = {}", numbers(&limits));
        }
        if let Some(inertial) = j.inertial {
            let _ = writeln!(out, "mass = {:?}\ncom = {}", inertial.mass, numbers(inertial.com.as_slice()));
            let _ = writeln!(out, "inertia = {}   # ixx iyy izz ixy ixz iyz, about the COM", numbers(&inertial.inertia_entries()));
        }
    }
    out
}

/// `[x, y, …]`, each in shortest round-trip form.
fn numbers(xs: &[f64]) -> String {
    let list: Vec<String> = xs.iter().map(|x| format!("{x:?}")).collect();
    format!("[{}]", list.join(", "))
}

/// A TOML basic string: `"…"` with `"`, `\\` and control characters escaped.
fn string(s: &str) -> String {
    let mut out = String::from('"');
    for c in s.chars() {
        match c {
            '"' | '\\' => {
                out.push('\\');
                out.push(c);
            }
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
