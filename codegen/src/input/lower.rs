//! Lowering the parsed arguments to a [`DhTable`]: numbers and units, the joint
//! variable of each row, the keys; every mistake recorded on its tokens.

use denavit_runtime::table::{truncated, JOINT_NAME_LEN, MAX_JOINTS, SOURCE_LEN, TABLE_NAME_LEN};
use denavit_runtime::{Convention, DhTable, Inertial, Joint, JointKind, TableError, Transform};
use proc_macro2::{Span, TokenStream};
use quote::ToTokens;
use syn::LitStr;

use super::errors::Errors;
use super::Rejected;
use super::grammar::{Args, Entry, Key, Pose, Row, RowBody, Setting};
use super::quantity::{self, Cell, Want};

/// Where each part of an inline table was written, to put validation errors on it.
#[derive(Debug, Default)]
pub(crate) struct Spans {
    /// Table-level fields (`gravity`, `base`, `tool`) and their tokens.
    settings: Vec<(&'static str, TokenStream)>,
    /// One entry per row.
    joints: Vec<JointSpans>,
}

/// Where the parts of one row were written.
#[derive(Debug)]
struct JointSpans {
    /// The `revolute`/`prismatic` keyword.
    row: Span,
    /// Fields (`theta`, `d`, `a`, `alpha`, `limits`, `mass`, `com`, `inertia`) and their tokens.
    fields: Vec<(&'static str, TokenStream)>,
}

impl JointSpans {
    /// A row known only by its keyword.
    fn of(row: &Row) -> Self {
        Self { row: row.span, fields: Vec::new() }
    }
}

/// The names of the four cells, as in the lecture and as in the TOML format.
const CELLS: [(&str, &str); 4] = [("θ", "theta"), ("d", "d"), ("a", "a"), ("α", "alpha")];

/// The table written inline in `args`, named `default_name` unless it says `name = …`.
/// On a mistake, every mistake, and the table as far as it could be read: one row per
/// row written, placeholders in the bad cells.
pub(crate) fn lower(args: &Args, default_name: &str) -> Result<DhTable, Rejected> {
    let mut errors = Errors::default();
    let mut table = DhTable::new(default_name, Convention::Standard);
    let mut spans = Spans::default();
    let mut seen = Vec::new();
    let mut names: Vec<syn::Ident> = Vec::new();
    let mut unreadable = Vec::new();
    for entry in &args.entries {
        match entry {
            Entry::Setting(key, Setting::Tip(_) | Setting::Root(_)) => errors.at(key.span, super::without_urdf(key.name)),
            Entry::Setting(key, setting) => {
                if duplicate(&mut seen, key, &mut errors) {
                    continue;
                }
                setting_into(&mut table, &mut spans, setting, &mut errors);
            }
            Entry::Row(row) => {
                let (joint, var, js) = match lower_row(row) {
                    Ok((row, result)) => {
                        errors.ok(result);
                        row
                    }
                    Err(e) => {
                        errors.push(e);
                        unreadable.push(spans.joints.len());
                        (Joint { kind: row.kind, ..Joint::revolute(0.0, 0.0, 0.0, 0.0) }, None, JointSpans::of(row))
                    }
                };
                if let Some(var) = var {
                    if let Some(first) = names.iter().find(|n| **n == var) {
                        errors.at(var.span(), format!("duplicate joint name `{var}`; `{first}` names an earlier row"));
                    }
                    names.push(var);
                }
                if table.push(joint).is_err() && spans.joints.len() == MAX_JOINTS {
                    errors.at(row.span, format!("more than {MAX_JOINTS} joints; a table has at most {MAX_JOINTS}"));
                }
                spans.joints.push(js);
            }
        }
    }
    let other_errors = errors.any() || args.error.is_some();
    for e in table.errors() {
        match e {
            // Rows that did not parse, or rows lost to a syntax error.
            TableError::NoJoints if other_errors => {}
            TableError::PartialInertia { joint } if unreadable.contains(&joint) => {}
            _ => errors.push(spans.error(&e)),
        }
    }
    match errors.finish(()) {
        Ok(()) => Ok(table),
        Err(error) => Err(Rejected { error, partial: Some(Box::new(table)) }),
    }
}

/// Records a duplicate key (and says so); otherwise remembers it.
fn duplicate(seen: &mut Vec<&'static str>, key: &Key, errors: &mut Errors) -> bool {
    let dup = seen.contains(&key.name);
    match dup {
        true => errors.at(key.span, format!("duplicate key `{}`", key.name)),
        false => seen.push(key.name),
    }
    dup
}

fn setting_into(table: &mut DhTable, spans: &mut Spans, setting: &Setting, errors: &mut Errors) {
    match setting {
        Setting::Name(lit) => {
            if let Some(s) = errors.ok(text(lit, TABLE_NAME_LEN)) {
                table.name = truncated(&s);
            }
        }
        Setting::Source(lit) => {
            if let Some(s) = errors.ok(text(lit, SOURCE_LEN)) {
                table.source = truncated(&s);
            }
        }
        Setting::Convention(c) => table.convention = *c,
        Setting::Gravity(e) => {
            spans.settings.push(("gravity", e.to_token_stream()));
            if let Some(g) = errors.ok(quantity::list::<3>(e, Want::Number, "[gx, gy, gz]")) {
                table.gravity = g;
            }
        }
        Setting::Base(p) => table.base = errors.ok(pose(p)),
        Setting::Tool(p) => table.tool = errors.ok(pose(p)),
        // Generator options, the file and URDF forms and a URDF chain's ends are taken
        // apart before lowering (see `super::read_args`, and `lower` for `tip`, `root`).
        Setting::Ik(_) | Setting::IkFree(_) | Setting::Listing(_) | Setting::Urdf(_) | Setting::Tip(_) | Setting::Root(_) => {}
        Setting::File(lit) => errors.at(lit.span(), "`file` cannot be combined with an inline table"),
    }
}

/// The string of `lit`, if it fits in `max` bytes.
fn text(lit: &LitStr, max: usize) -> syn::Result<String> {
    let s = lit.value();
    match s.len() <= max {
        true => Ok(s),
        false => Err(syn::Error::new(lit.span(), format!("longer than {max} bytes"))),
    }
}

/// `{ xyz = [..], rpy = [..] }`; a missing part is zero.
fn pose(p: &Pose) -> syn::Result<Transform> {
    let mut errors = Errors::default();
    let mut seen = Vec::new();
    let mut t = Transform::default();
    for (key, e) in &p.entries {
        if duplicate(&mut seen, key, &mut errors) {
            continue;
        }
        let (slot, want, shape) = match key.name {
            "xyz" => (&mut t.xyz, Want::Length, "[x, y, z]"),
            _ => (&mut t.rpy, Want::Angle, "[roll, pitch, yaw]"),
        };
        if let Some(v) = errors.ok(quantity::list::<3>(e, want, shape)) {
            *slot = v;
        }
    }
    errors.finish(t)
}

/// A lowered row: the joint, its variable (if found), where its parts are.
type Lowered = (Joint, Option<syn::Ident>, JointSpans);

/// One row, as far as it goes (placeholders where a cell or key is wrong), and its
/// mistakes; `Err` when its body did not parse.
fn lower_row(row: &Row) -> syn::Result<(Lowered, syn::Result<()>)> {
    let body = row.body.as_ref().map_err(Clone::clone)?;
    let mut errors = Errors::default();
    let kind_name = kind_name(row.kind);
    if let Some((missing, _)) = CELLS.get(body.cells.len()) {
        errors.at(row.close, format!("missing the {missing} cell; expected `{kind_name}(θ, d, a, α)`"));
    }
    for extra in body.cells.iter().skip(CELLS.len()) {
        errors.push(syn::Error::new_spanned(
            extra,
            format!("extra cell; a row is `{kind_name}(θ, d, a, α)`, then keys such as `limits = [..]`"),
        ));
    }
    let cells: Vec<Option<Cell>> = body.cells.iter().take(4).map(|e| errors.ok(quantity::cell(e))).collect();
    let var = variable(row, &cells, &mut errors);
    let mut params = [0.0; 4];
    let mut fields = Vec::new();
    for (i, (expr, cell)) in body.cells.iter().zip(&cells).enumerate().take(4) {
        let want = if i % 3 == 0 { Want::Angle } else { Want::Length };
        fields.push((CELLS[i].1, expr.to_token_stream()));
        if let Some(x) = cell.as_ref().and_then(|c| errors.ok(quantity::checked(expr, c, want))) {
            params[i] = x;
        }
    }
    let [theta, d, a, alpha] = params;
    let mut joint = Joint { kind: row.kind, theta, d, a, alpha, ..Joint::revolute(0.0, 0.0, 0.0, 0.0) };
    keys_into(&mut joint, row, body, &mut fields, &mut errors);
    if let Some(var) = &var {
        let name = var.to_string();
        if name.len() > JOINT_NAME_LEN {
            errors.at(var.span(), format!("joint name `{name}` is longer than {JOINT_NAME_LEN} bytes"));
        }
        joint.name = truncated(&name);
    }
    Ok(((joint, var, JointSpans { row: row.span, fields }), errors.finish(())))
}

fn kind_name(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "revolute",
        JointKind::Prismatic => "prismatic",
    }
}

/// The row's one joint variable, in the θ cell of a revolute joint or the d cell of a
/// prismatic one.
fn variable(row: &Row, cells: &[Option<Cell>], errors: &mut Errors) -> Option<syn::Ident> {
    let home = match row.kind {
        JointKind::Revolute => 0,
        JointKind::Prismatic => 1,
    };
    let (home_name, other) = match row.kind {
        JointKind::Revolute => ("θ", "prismatic"),
        JointKind::Prismatic => ("d", "revolute"),
    };
    let vars: Vec<(usize, &syn::Ident)> =
        cells.iter().enumerate().filter_map(|(i, c)| Some((i, c.as_ref()?.var.as_ref()?))).collect();
    let Some(&(i, v)) = vars.first() else {
        if cells.len() == 4 && cells.iter().all(Option::is_some) {
            errors.at(
                row.span,
                format!(
                    "{} joint without a variable; write its name in the {home_name} cell, e.g. `q1` or `q1 + 0.5`",
                    kind_name(row.kind)
                ),
            );
        }
        return None;
    };
    for (_, w) in &vars[1..] {
        errors.at(w.span(), format!("second joint variable `{w}` in one row; this row's variable is `{v}`"));
    }
    let cell = CELLS[i].0;
    match i {
        _ if i == home => {}
        0 | 1 => errors.at(
            v.span(),
            format!(
                "joint variable `{v}` in the {cell} cell of a {} joint; expected it in the {home_name} cell, or write `{other}(…)`",
                kind_name(row.kind)
            ),
        ),
        _ => errors.at(
            v.span(),
            format!("joint variable `{v}` in the {cell} cell; a variable goes in the θ cell (revolute) or the d cell (prismatic)"),
        ),
    }
    Some(v.clone())
}

/// `limits`, `mass`, `com`, `inertia` of a row.
fn keys_into(
    joint: &mut Joint,
    row: &Row,
    body: &RowBody,
    fields: &mut Vec<(&'static str, TokenStream)>,
    errors: &mut Errors,
) {
    let limit_unit = match row.kind {
        JointKind::Revolute => Want::Angle,
        JointKind::Prismatic => Want::Length,
    };
    let mut seen = Vec::new();
    let (mut mass, mut com, mut inertia) = (None, None, None);
    for (key, e) in &body.keys {
        if duplicate(&mut seen, key, errors) {
            continue;
        }
        fields.push((key.name, e.to_token_stream()));
        match key.name {
            "limits" => joint.limits = errors.ok(quantity::list::<2>(e, limit_unit, "[lower, upper]")),
            "mass" => mass = errors.ok(quantity::value(e, Want::Number)),
            "com" => com = errors.ok(quantity::list::<3>(e, Want::Length, "[x, y, z]")),
            _ => inertia = errors.ok(quantity::list::<6>(e, Want::Number, "[ixx, iyy, izz, ixy, ixz, iyz]")),
        }
    }
    let given = ["mass", "com", "inertia"].into_iter().filter(|k| seen.contains(k)).count();
    if given > 0 && given < 3 {
        errors.at(row.span, "incomplete inertial parameters; a link has `mass`, `com` and `inertia` together");
    }
    // What is missing or wrong stands in as a placeholder (mass 1, zeros) that keeps the
    // group, so that validation reports only real mistakes.
    if given > 0 {
        let (mass, com, inertia) = (mass.unwrap_or(1.0), com.unwrap_or_default(), inertia.unwrap_or_default());
        joint.inertial = Some(Inertial::new(mass, com, inertia));
    }
}

impl Spans {
    /// The validation error `e` on the tokens of the field it names.
    fn error(&self, e: &TableError) -> syn::Error {
        let (joint, field, message) = match *e {
            TableError::NoJoints => {
                let m = "the table has no joints; expected at least one row such as `revolute(q1, 0, 1m, 0)`";
                return syn::Error::new(Span::call_site(), m);
            }
            TableError::NonFinite { joint, field } => (joint, field, format!("`{field}` is not a finite number")),
            TableError::InvertedLimits { joint } => (
                Some(joint),
                "limits",
                "the lower limit is above the upper one; expected `[lower, upper]`".to_owned(),
            ),
            TableError::NegativeMass { joint } => (Some(joint), "mass", "`mass` is negative; expected a mass ≥ 0 kg (0 for a massless link)".to_owned()),
            TableError::PartialInertia { joint } => (
                Some(joint),
                "",
                "no inertial parameters for this link, but other links have them; give `mass`, `com` and `inertia` for every link or none".to_owned(),
            ),
            TableError::InertiaNotPsd { joint } => (
                Some(joint),
                "inertia",
                "the inertia tensor is not positive semi-definite; expected `[ixx, iyy, izz, ixy, ixz, iyz]` of a real body".to_owned(),
            ),
            _ => (None, "", e.to_string()),
        };
        match self.tokens(joint, field) {
            Some(tokens) => syn::Error::new_spanned(tokens, message),
            None => {
                let span = joint.and_then(|j| self.joints.get(j)).map_or_else(Span::call_site, |j| j.row);
                syn::Error::new(span, message)
            }
        }
    }

    fn tokens(&self, joint: Option<usize>, field: &str) -> Option<&TokenStream> {
        let fields = match joint {
            Some(j) => &self.joints.get(j)?.fields,
            None => &self.settings,
        };
        fields.iter().find(|(f, _)| *f == field).map(|(_, t)| t)
    }
}
