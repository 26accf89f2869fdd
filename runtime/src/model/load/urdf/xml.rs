//! The URDF text as data: its links and joints, each value with the byte range it was
//! read from, out of an XML tree (roxmltree). Only what a chain and its inertia need is
//! read; `<visual>`, `<collision>`, `<material>`, `<transmission>`, `<gazebo>` and the
//! joints' `<dynamics>`, `<calibration>` and `<safety_controller>` are skipped.
//!
//! A bad value is reported as a [`Problem`] at its attribute and read as a placeholder
//! (zero), so that one reading reports every problem of the file.

use std::ops::Range;

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use roxmltree::{Document, Node};

use super::super::errors::LoadErrorKind;
use super::super::raw::Problem;

/// A URDF `<robot>`: its name, links and joints in file order.
#[derive(Debug)]
pub(super) struct Urdf {
    pub(super) name: String,
    pub(super) links: Vec<Link>,
    pub(super) joints: Vec<UrdfJoint>,
    /// The `rpy` values read as a multiple of π/2 ([`RIGHT_ANGLE`]), and how far off
    /// the first of them was written.
    pub(super) right_angles: Vec<Range<usize>>,
    pub(super) right_angle_offset: f64,
}

/// An `rpy` angle within this of a multiple of π/2 (rad) is read as that multiple:
/// URDFs write π/2 with 9 to 12 digits (`1.57079632679` is 4.9e-12 short of it), which
/// would otherwise leave 1e-12-sized twists and offsets in every row, a term each in the
/// generated code, and keep a UR or a PUMA out of its closed-form family. Six-digit
/// values (`1.5708`, 3.7e-6 off) are kept as written.
pub(super) const RIGHT_ANGLE: f64 = 1e-9;

/// A `<link>`: its name and, if it has one, its `<inertial>`.
#[derive(Debug)]
pub(super) struct Link {
    pub(super) name: String,
    /// The `name` attribute's value.
    pub(super) span: Range<usize>,
    pub(super) inertial: Option<UrdfInertial>,
}

/// A link's `<inertial>`: the centre-of-mass frame in the link frame, the mass and the
/// tensor about the centre of mass in that (rotated) frame.
#[derive(Clone, Copy, Debug)]
pub(super) struct UrdfInertial {
    pub(super) origin: Isometry3<f64>,
    pub(super) mass: f64,
    pub(super) inertia: Matrix3<f64>,
}

/// A joint's `type` (the placeholder of a bad one: fixed).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) enum JointType {
    Revolute,
    Continuous,
    Prismatic,
    #[default]
    Fixed,
    Floating,
    Planar,
}

impl JointType {
    /// Whether the joint has a variable (revolute, continuous or prismatic).
    pub(super) fn is_movable(self) -> bool {
        matches!(self, Self::Revolute | Self::Continuous | Self::Prismatic)
    }
}

/// A `<joint>`, each value with its place.
#[derive(Debug)]
pub(super) struct UrdfJoint {
    pub(super) name: String,
    /// The `name` attribute's value.
    pub(super) span: Range<usize>,
    pub(super) kind: JointType,
    pub(super) kind_span: Range<usize>,
    pub(super) parent: String,
    pub(super) parent_span: Range<usize>,
    pub(super) child: String,
    pub(super) child_span: Range<usize>,
    /// The joint frame in the parent link frame (`<origin>`; identity without one).
    pub(super) origin: Isometry3<f64>,
    /// `<axis xyz>` as written (default (1, 0, 0)), and its place (the element's, or
    /// the joint's without one).
    pub(super) axis: Vector3<f64>,
    pub(super) axis_span: Range<usize>,
    /// `<limit lower upper>`, where both are given.
    pub(super) limits: Option<[f64; 2]>,
    /// The `<mimic>` element's place, if the joint has one.
    pub(super) mimic: Option<Range<usize>>,
}

/// Reads the URDF document `source`; every bad value is a [`Problem`] in `problems`.
///
/// # Errors
/// The one problem that stops the reading: not XML, a root element other than
/// `<robot>`, or xacro markup (which needs `xacro` run first).
pub(super) fn read(source: &str, problems: &mut Vec<Problem>) -> Result<Urdf, Problem> {
    let doc = Document::parse(source).map_err(|e| not_xml(source, &e))?;
    let robot = doc.root_element();
    if let Some(x) = robot.descendants().find(|n| is_xacro(n)) {
        return Err(syntax(x.range(), format!("`{}` is xacro markup; run xacro first (`xacro robot.urdf.xacro > robot.urdf`)", qname(source, x))));
    }
    if robot.tag_name().name() != "robot" {
        return Err(syntax(robot.range(), format!("expected a `<robot>` element, found `<{}>`", robot.tag_name().name())));
    }
    let mut r = Reader { problems, right_angles: Vec::new(), right_angle_offset: 0.0 };
    let name = robot.attribute("name").unwrap_or_default().to_owned();
    let links = robot.children().filter(|n| n.has_tag_name("link")).map(|n| r.link(n)).collect();
    let joints = robot.children().filter(|n| n.has_tag_name("joint")).map(|n| r.joint(n)).collect();
    Ok(Urdf { name, links, joints, right_angles: r.right_angles, right_angle_offset: r.right_angle_offset })
}

/// A roxmltree error as a problem at its position; an undeclared `xacro:` prefix says
/// to run xacro.
fn not_xml(source: &str, e: &roxmltree::Error) -> Problem {
    let pos = e.pos();
    let at = offset(source, pos.row as usize, pos.col as usize);
    let message = match e {
        roxmltree::Error::UnknownNamespace(prefix, _) if prefix == "xacro" => {
            "`xacro:` markup; run xacro first (`xacro robot.urdf.xacro > robot.urdf`)".to_owned()
        }
        e => format!("not a URDF file: {}", lowercase_first(&strip_position(&e.to_string()))),
    };
    syntax(at..at, message)
}

/// roxmltree's message without its ` at 3:5` tail (the place is given as line:column).
fn strip_position(message: &str) -> String {
    match message.rfind(" at ") {
        Some(i) if message[i + 4..].chars().all(|c| c.is_ascii_digit() || c == ':') => message[..i].to_owned(),
        _ => message.to_owned(),
    }
}

fn lowercase_first(s: &str) -> String {
    let mut chars = s.chars();
    chars.next().map_or_else(String::new, |c| c.to_lowercase().chain(chars).collect())
}

/// The byte offset of 1-based `row` and character `col` in `source` (clamped).
fn offset(source: &str, row: usize, col: usize) -> usize {
    let line_start = source.split_inclusive('\n').take(row.saturating_sub(1)).map(str::len).sum::<usize>();
    let line = &source[line_start.min(source.len())..];
    line_start + line.char_indices().nth(col.saturating_sub(1)).map_or(line.len(), |(i, _)| i)
}

fn is_xacro(n: &Node<'_, '_>) -> bool {
    n.is_element() && n.tag_name().namespace().is_some_and(|ns| ns.contains("xacro"))
}

/// An element's name as written, `xacro:property`.
fn qname<'a>(source: &'a str, n: Node<'_, '_>) -> &'a str {
    let text = &source[n.range()];
    let name = text.trim_start_matches('<');
    let end = name.find(|c: char| c.is_whitespace() || c == '>' || c == '/').unwrap_or(name.len());
    &name[..end]
}

fn syntax(span: Range<usize>, message: String) -> Problem {
    Problem { span, message, kind: LoadErrorKind::Syntax }
}

/// The element reader: reports into `problems` and goes on with placeholders.
struct Reader<'p> {
    problems: &'p mut Vec<Problem>,
    right_angles: Vec<Range<usize>>,
    right_angle_offset: f64,
}

impl Reader<'_> {
    fn link(&mut self, n: Node<'_, '_>) -> Link {
        let (name, span) = self.name(n, "link");
        let inertial = n.children().find(|c| c.has_tag_name("inertial")).map(|i| self.inertial(i, &name));
        Link { name, span, inertial }
    }

    fn inertial(&mut self, n: Node<'_, '_>, link: &str) -> UrdfInertial {
        let origin = self.origin(n, &format!("link `{link}`: `<inertial>`"));
        let what = format!("link `{link}`: `<mass>`");
        let mass = match n.children().find(|c| c.has_tag_name("mass")) {
            Some(m) => self.numbers::<1>(m, "value", &what).map_or(0.0, |[m]| m),
            None => self.missing(n.range(), &format!("link `{link}`: `<inertial>` has no `<mass>`; expected `<mass value=\"…\"/>`")),
        };
        if mass < 0.0 {
            let span = n.children().find(|c| c.has_tag_name("mass")).map_or(n.range(), |m| value_span(m, "value"));
            self.problem(span, format!("{what}: negative; expected a mass ≥ 0 kg"), LoadErrorKind::Value);
        }
        let inertia = match n.children().find(|c| c.has_tag_name("inertia")) {
            Some(i) => self.inertia(i, link),
            None => self.missing(n.range(), &format!("link `{link}`: `<inertial>` has no `<inertia>`; expected `<inertia ixx=… ixy=… ixz=… iyy=… iyz=… izz=…/>`")),
        };
        UrdfInertial { origin, mass, inertia }
    }

    fn inertia(&mut self, n: Node<'_, '_>, link: &str) -> Matrix3<f64> {
        let what = format!("link `{link}`: `<inertia>`");
        let mut v = |key| self.numbers::<1>(n, key, &what).map_or(0.0, |[x]| x);
        let (ixx, ixy, ixz, iyy, iyz, izz) = (v("ixx"), v("ixy"), v("ixz"), v("iyy"), v("iyz"), v("izz"));
        Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz)
    }

    fn joint(&mut self, n: Node<'_, '_>) -> UrdfJoint {
        let (name, span) = self.name(n, "joint");
        let what = format!("joint `{name}`");
        let (kind, kind_span) = self.kind(n, &what);
        let (parent, parent_span) = self.link_ref(n, "parent", &what);
        let (child, child_span) = self.link_ref(n, "child", &what);
        let origin = self.origin(n, &what);
        let (axis, axis_span) = match n.children().find(|c| c.has_tag_name("axis")) {
            Some(a) => (self.numbers::<3>(a, "xyz", &format!("{what}: `<axis>`")).map_or(Vector3::x(), Vector3::from), value_span(a, "xyz")),
            None => (Vector3::x(), n.range()),
        };
        let limit = n.children().find(|c| c.has_tag_name("limit"));
        let limits = limit.and_then(|l| self.limits(l, &what));
        let mimic = n.children().find(|c| c.has_tag_name("mimic")).map(|m| m.range());
        UrdfJoint { name, span, kind, kind_span, parent, parent_span, child, child_span, origin, axis, axis_span, limits, mimic }
    }

    /// `<limit lower upper>`: both, where the element gives either (a missing one is 0,
    /// as in the URDF specification); none where it gives neither.
    fn limits(&mut self, n: Node<'_, '_>, what: &str) -> Option<[f64; 2]> {
        if n.attribute("lower").is_none() && n.attribute("upper").is_none() {
            return None;
        }
        let what = format!("{what}: `<limit>`");
        let mut bound = |key| match n.attribute(key) {
            Some(_) => self.numbers::<1>(n, key, &what).map_or(0.0, |[x]| x),
            None => 0.0,
        };
        let (lower, upper) = (bound("lower"), bound("upper"));
        if lower > upper {
            self.problem(n.range(), format!("{what}: `lower` > `upper`; expected lower ≤ upper"), LoadErrorKind::Value);
        }
        Some([lower, upper])
    }

    fn kind(&mut self, n: Node<'_, '_>, what: &str) -> (JointType, Range<usize>) {
        let span = value_span(n, "type");
        let kind = match n.attribute("type") {
            Some("revolute") => JointType::Revolute,
            Some("continuous") => JointType::Continuous,
            Some("prismatic") => JointType::Prismatic,
            Some("fixed") => JointType::Fixed,
            Some("floating") => JointType::Floating,
            Some("planar") => JointType::Planar,
            Some(other) => {
                let message = format!("{what}: unknown `type` `{other}`; expected revolute, continuous, prismatic, fixed, floating or planar");
                self.problem(span.clone(), message, LoadErrorKind::Value);
                JointType::Fixed
            }
            None => self.missing(n.range(), &format!("{what}: no `type`; expected e.g. `type=\"revolute\"`")),
        };
        (kind, span)
    }

    /// `<parent link="…"/>` or `<child link="…"/>` of a joint.
    fn link_ref(&mut self, n: Node<'_, '_>, tag: &str, what: &str) -> (String, Range<usize>) {
        let Some(e) = n.children().find(|c| c.has_tag_name(tag)) else {
            let message = format!("{what}: no `<{tag}>`; expected `<{tag} link=\"…\"/>`");
            return (self.missing(n.range(), &message), n.range());
        };
        match e.attribute("link") {
            Some(link) => (link.to_owned(), value_span(e, "link")),
            None => (self.missing(e.range(), &format!("{what}: `<{tag}>` has no `link`")), e.range()),
        }
    }

    /// The `name` attribute of a `<link>` or `<joint>`.
    fn name(&mut self, n: Node<'_, '_>, tag: &str) -> (String, Range<usize>) {
        match n.attribute("name") {
            Some(name) => (name.to_owned(), value_span(n, "name")),
            None => (self.missing(n.range(), &format!("a `<{tag}>` without `name`")), n.range()),
        }
    }

    /// The `<origin xyz rpy>` child of `n` (each absent part zero), as a transform.
    fn origin(&mut self, n: Node<'_, '_>, what: &str) -> Isometry3<f64> {
        let Some(o) = n.children().find(|c| c.has_tag_name("origin")) else { return Isometry3::identity() };
        let what = format!("{what}: `<origin>`");
        let mut part = |key| match o.attribute(key) {
            Some(_) => self.numbers::<3>(o, key, &what).unwrap_or_default(),
            None => [0.0; 3],
        };
        let ([x, y, z], rpy) = (part("xyz"), part("rpy"));
        let [roll, pitch, yaw] = rpy.map(|a| self.right_angle(a, value_span(o, "rpy")));
        Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(roll, pitch, yaw))
    }

    /// `angle`, or the multiple of π/2 within [`RIGHT_ANGLE`] of it (noted at `span`).
    fn right_angle(&mut self, angle: f64, span: Range<usize>) -> f64 {
        let quarter = core::f64::consts::FRAC_PI_2;
        let multiple = (angle / quarter).round() * quarter;
        let off = (angle - multiple).abs();
        if off == 0.0 || off > RIGHT_ANGLE {
            return angle;
        }
        if self.right_angles.is_empty() {
            self.right_angle_offset = angle - multiple;
        }
        self.right_angles.push(span);
        multiple
    }

    /// `K` finite numbers in attribute `key` of `n`, separated by white space.
    fn numbers<const K: usize>(&mut self, n: Node<'_, '_>, key: &str, what: &str) -> Option<[f64; K]> {
        let Some(text) = n.attribute(key) else {
            let message = format!("{what}: no `{key}`; expected {}", count(K));
            return self.missing(n.range(), &message);
        };
        let parsed: Vec<Option<f64>> = text.split_whitespace().map(|w| w.parse::<f64>().ok().filter(|x| x.is_finite())).collect();
        match <[Option<f64>; K]>::try_from(parsed) {
            Ok(all) if all.iter().all(Option::is_some) => Some(all.map(|x| x.unwrap_or_default())),
            _ => {
                let hint = if text.contains("${") { "; `${…}` is a xacro expression: run xacro first" } else { "" };
                let message = format!("{what}: `{key}`: expected {}, found \"{text}\"{hint}", count(K));
                self.problem(value_span(n, key), message, LoadErrorKind::Syntax);
                None
            }
        }
    }

    /// Reports a missing element or attribute at `span` and gives the placeholder.
    fn missing<V: Default>(&mut self, span: Range<usize>, message: &str) -> V {
        self.problem(span, message.to_owned(), LoadErrorKind::Syntax);
        V::default()
    }

    fn problem(&mut self, span: Range<usize>, message: String, kind: LoadErrorKind) {
        self.problems.push(Problem { span, message, kind });
    }
}

/// "3 numbers", "a number".
fn count(k: usize) -> String {
    match k {
        1 => "a finite number".to_owned(),
        k => format!("{k} finite numbers"),
    }
}

/// The byte range of attribute `key`'s value in `n`, or of `n` without it.
fn value_span(n: Node<'_, '_>, key: &str) -> Range<usize> {
    n.attribute_node(key).map_or(n.range(), |a| a.range_value())
}
