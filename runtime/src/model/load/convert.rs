//! Raw file → [`DhTable`] in SI units, and the way back from a [`TableError`] to the
//! span of the value that caused it. A value the format does not accept is recorded as
//! a [`Problem`] and replaced by a placeholder that passes validation (the first unit or
//! keyword, no array), so that conversion goes on.

use core::ops::Range;

use super::errors::LoadErrorKind;
use super::raw::{one_of, Num, Nums, Place, Problem, RawJoint, RawTable, RawTransform, RawUnits, Spanned};
use crate::model::inertial::Inertial;
use crate::model::table::{Convention, DhTable, Joint, JointKind, TableError, Transform, DEFAULT_GRAVITY, MAX_JOINTS};

/// Records a value the format does not accept.
fn bad(problems: &mut Vec<Problem>, span: Range<usize>, place: Place<'_>, detail: impl core::fmt::Display) {
    problems.push(Problem { span, message: place.say(detail), kind: LoadErrorKind::Value });
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Length {
    Metre,
    Millimetre,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Angle {
    Radian,
    Degree,
}

/// The file's units; lengths and angles are divided down to m and rad.
#[derive(Clone, Copy, Debug)]
struct Units {
    length: Length,
    angle: Angle,
}

impl Units {
    fn length(self, x: f64) -> f64 {
        match self.length {
            Length::Metre => x,
            Length::Millimetre => x / 1000.0,
        }
    }

    fn angle(self, x: f64) -> f64 {
        match self.angle {
            Angle::Radian => x,
            Angle::Degree => x.to_radians(),
        }
    }
}

/// The table of the file in SI units, joints pushed in order (past [`MAX_JOINTS`], the
/// first joint too many is a problem and the rest are dropped), and the problems of its
/// values. Not yet validated.
pub(super) fn table(raw: &RawTable, problems: &mut Vec<Problem>) -> DhTable {
    let units = match &raw.units {
        Some(u) => units(u.get_ref(), problems),
        None => Units { length: Length::Metre, angle: Angle::Radian },
    };
    let conventions = [("standard", Convention::Standard), ("modified", Convention::Modified)];
    let convention = keyword(&raw.convention, Place::ROOT.key("convention"), "convention", &conventions, problems);
    let mut t = DhTable::new("", convention.unwrap_or(Convention::Standard));
    t.name = fixed(&raw.name, Place::ROOT.key("name"), problems);
    if let Some(s) = &raw.source {
        t.source = fixed(s, Place::ROOT.key("source"), problems);
    }
    let gravity = raw.gravity.as_ref().and_then(|g| numbers(g, Place::ROOT.key("gravity"), "`[x, y, z]`", problems));
    t.gravity = gravity.unwrap_or(DEFAULT_GRAVITY);
    t.base = raw.base.as_ref().map(|b| transform(b.get_ref(), "base", units, problems));
    t.tool = raw.tool.as_ref().map(|b| transform(b.get_ref(), "tool", units, problems));
    for (i, rj) in raw.joint.iter().enumerate() {
        let j = joint(i, rj.get_ref(), units, problems);
        if i == MAX_JOINTS {
            let e = TableError::TooManyJoints;
            problems.push(Problem { span: rj.span(), message: e.to_string(), kind: LoadErrorKind::Table(e) });
        }
        // Past MAX_JOINTS the joint is only read for its problems.
        let _ = t.push(j);
    }
    t
}

fn units(raw: &RawUnits, problems: &mut Vec<Problem>) -> Units {
    let units = Place { table: Some("units"), ..Place::ROOT };
    let lengths = [("mm", Length::Millimetre), ("m", Length::Metre)];
    let angles = [("deg", Angle::Degree), ("rad", Angle::Radian)];
    let length = raw.length.as_ref().and_then(|l| keyword(l, units.key("length"), "length unit", &lengths, problems));
    let angle = raw.angle.as_ref().and_then(|a| keyword(a, units.key("angle"), "angle unit", &angles, problems));
    Units { length: length.unwrap_or(Length::Metre), angle: angle.unwrap_or(Angle::Radian) }
}

/// `base` or `tool` (`which`); a part that is not three numbers is zero.
fn transform(raw: &RawTransform, which: &str, units: Units, problems: &mut Vec<Problem>) -> Transform {
    let place = Place { table: Some(which), ..Place::ROOT };
    let mut t = Transform::default();
    if let Some(xyz) = raw.xyz.as_ref().and_then(|v| numbers(v, place.key("xyz"), "`[x, y, z]`", problems)) {
        t.xyz = xyz.map(|x| units.length(x));
    }
    if let Some(rpy) = raw.rpy.as_ref().and_then(|v| numbers(v, place.key("rpy"), "`[roll, pitch, yaw]`", problems)) {
        t.rpy = rpy.map(|x| units.angle(x));
    }
    t
}

/// Row `i`: θ and α in the angle unit, d and a in the length unit, limits in the unit of
/// the joint variable (angle for revolute, length for prismatic).
fn joint(i: usize, raw: &RawJoint, units: Units, problems: &mut Vec<Problem>) -> Joint {
    let at = Place::joint(i);
    let kinds = [("revolute", JointKind::Revolute), ("prismatic", JointKind::Prismatic)];
    let kind = keyword(&raw.kind, at.key("type"), "joint type", &kinds, problems).unwrap_or(JointKind::Revolute);
    let variable = |x| match kind {
        JointKind::Revolute => units.angle(x),
        JointKind::Prismatic => units.length(x),
    };
    let name = raw.name.as_ref().map(|n| fixed(n, at.key("name"), problems)).unwrap_or_default();
    let limits = raw.limits.as_ref().and_then(|l| numbers(l, at.key("limits"), "`[lower, upper]`", problems));
    Joint {
        name,
        kind,
        theta: units.angle(num(&raw.theta)),
        d: units.length(num(&raw.d)),
        a: units.length(num(&raw.a)),
        alpha: units.angle(num(&raw.alpha)),
        limits: limits.map(|l| l.map(variable)),
        inertial: inertial(i, raw, units, problems),
    }
}

/// The group `mass`, `com`, `inertia`: all three or none. An incomplete group, or an
/// array of the wrong length in it, is a problem; the group then stands with zeros (and
/// a mass of 1) in place of what is missing, so that only the problem is reported.
fn inertial(i: usize, raw: &RawJoint, units: Units, problems: &mut Vec<Problem>) -> Option<Inertial<f64>> {
    let (mass, com, inertia) = (&raw.mass, &raw.com, &raw.inertia);
    match (mass.is_some(), com.is_some(), inertia.is_some()) {
        (false, false, false) => return None,
        (true, true, true) => {}
        _ => partial_group(i, raw, problems),
    }
    let at = Place::joint(i);
    let com = com.as_ref().and_then(|c| numbers(c, at.key("com"), "`[x, y, z]`", problems));
    let shape = "`[ixx, iyy, izz, ixy, ixz, iyz]`";
    let inertia = inertia.as_ref().and_then(|v| numbers(v, at.key("inertia"), shape, problems));
    Some(Inertial::new(
        mass.as_ref().map_or(1.0, num),
        com.unwrap_or_default().map(|x| units.length(x)),
        inertia.unwrap_or_default(),
    ))
}

/// Records an incomplete inertial group, at its first key present.
fn partial_group(i: usize, raw: &RawJoint, problems: &mut Vec<Problem>) {
    let group = [("mass", span(&raw.mass)), ("com", span(&raw.com)), ("inertia", span(&raw.inertia))];
    let missing: Vec<String> = group.iter().filter(|(_, s)| s.is_none()).map(|(k, _)| format!("`{k}`")).collect();
    let first = group.iter().find_map(|(_, s)| s.clone()).unwrap_or(0..0);
    let message = format!(
        "incomplete inertial parameters, missing {}; expected `mass`, `com` and `inertia` together, or none of them",
        missing.join(" and ")
    );
    bad(problems, first, Place::joint(i), message);
}

fn num(v: &Spanned<Num>) -> f64 {
    v.get_ref().0
}

fn span<T>(v: &Option<Spanned<T>>) -> Option<Range<usize>> {
    v.as_ref().map(Spanned::span)
}

/// The K numbers of an array written like `shape`, or `None` (and a problem).
fn numbers<const K: usize>(v: &Nums, place: Place<'_>, shape: &str, problems: &mut Vec<Problem>) -> Option<[f64; K]> {
    let xs = v.get_ref();
    if xs.len() != K {
        bad(problems, v.span(), place, format_args!("expected {K} numbers {shape}, found {}", xs.len()));
        return None;
    }
    let mut out = [0.0; K];
    for (o, x) in out.iter_mut().zip(xs) {
        *o = num(x);
    }
    Some(out)
}

/// One of the `options` (spelling, value), or `None` and a problem listing them.
fn keyword<T: Copy>(
    v: &Spanned<String>,
    place: Place<'_>,
    what: &str,
    options: &[(&str, T)],
    problems: &mut Vec<Problem>,
) -> Option<T> {
    let word = v.get_ref().as_str();
    let found = options.iter().find(|(k, _)| *k == word).map(|&(_, t)| t);
    if found.is_none() {
        let names: Vec<&str> = options.iter().map(|(k, _)| *k).collect();
        bad(problems, v.span(), place, format_args!("unknown {what} `{word}`; expected {}", one_of(&names)));
    }
    found
}

/// The string in a fixed-capacity string; one that does not fit is a problem, and cut.
fn fixed<const L: usize>(v: &Spanned<String>, place: Place<'_>, problems: &mut Vec<Problem>) -> heapless::String<L> {
    let n = v.get_ref().len();
    if n > L {
        bad(problems, v.span(), place, format_args!("{n} bytes long; expected at most {L} bytes"));
    }
    crate::model::table::truncated(v.get_ref())
}

/// The span of the value a [`TableError`] is about (the file's start for errors of the
/// whole table).
pub(super) fn error_span(raw: &RawTable, e: &TableError) -> Range<usize> {
    let at_joint = |j: usize, field: &str| {
        raw.joint.get(j).map(|rj| joint_field(rj.get_ref(), field).unwrap_or_else(|| rj.span()))
    };
    let span = match *e {
        TableError::TooManyJoints => raw.joint.get(MAX_JOINTS).map(Spanned::span),
        TableError::NonFinite { joint: None, field } => table_field(raw, field),
        TableError::NonFinite { joint: Some(j), field } => at_joint(j, field),
        TableError::InvertedLimits { joint } => at_joint(joint, "limits"),
        TableError::NegativeMass { joint } => at_joint(joint, "mass"),
        TableError::PartialInertia { joint } => at_joint(joint, ""),
        TableError::InertiaNotPsd { joint } => at_joint(joint, "inertia"),
        _ => None,
    };
    span.unwrap_or(0..0)
}

fn table_field(raw: &RawTable, field: &str) -> Option<Range<usize>> {
    match field {
        "gravity" => span(&raw.gravity),
        "base" => span(&raw.base),
        "tool" => span(&raw.tool),
        _ => None,
    }
}

/// The span of a joint's value by its key.
pub(super) fn joint_field(raw: &RawJoint, field: &str) -> Option<Range<usize>> {
    match field {
        "theta" => Some(raw.theta.span()),
        "d" => Some(raw.d.span()),
        "a" => Some(raw.a.span()),
        "alpha" => Some(raw.alpha.span()),
        "limits" => span(&raw.limits),
        "mass" => span(&raw.mass),
        "com" => span(&raw.com),
        "inertia" => span(&raw.inertia),
        _ => None,
    }
}

/// Whether validation error `e` is only about a row that could not be read at all (or
/// about `joint` when it is no array of tables), so already reported.
pub(super) fn about_unreadable(raw: &RawTable, e: &TableError) -> bool {
    match *e {
        TableError::NoJoints => raw.joint_unreadable,
        TableError::PartialInertia { joint } => raw.joint.get(joint).is_some_and(|j| j.get_ref().unreadable),
        _ => false,
    }
}
