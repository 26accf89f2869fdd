//! Random URDF chains for property tests, the geometric special cases on purpose.
//!
//! [`chain()`] is a proptest strategy of [`ChainSpec`]s; [`ChainSpec::build`] writes one
//! as URDF text with its root and tip. Each of its 1–7 steps is one movable joint
//! (revolute, continuous or prismatic) whose axis is placed against the previous
//! movable axis (the root's z for the first), seen in the frame of the link that carries
//! the joint: free, parallel, anti-parallel, intersecting, coincident (either sense) or
//! 1e-4–1e-3 rad from parallel. Origins have xyz in ±0.5 m and rpy zero, in quarter turns
//! or random; axes are written unnormalised at times (`0 0 2`). Around the steps:
//! fixed joints with massive links before a movable joint, a fixed tip after the last
//! movable joint's link and a massive link fixed beyond the tip, links without
//! `<inertial>`, inertials with rpy and off-diagonal tensors, branches off the chain
//! through a movable joint (held at 0 by the converter), a world link above the root
//! with a massive sibling of the root, and the joints written in reverse order.

use std::f64::consts::PI;
use std::fmt::Write as _;

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use proptest::prelude::*;

use crate::reference::rpy_matrix;

/// A `<origin xyz rpy>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Origin {
    /// Translation, m.
    pub xyz: [f64; 3],
    /// Fixed-axis roll, pitch, yaw, rad.
    pub rpy: [f64; 3],
}

/// A link's `<inertial>`: mass, COM frame, and a tensor R₂ diag(b+c, a+c, a+b) R₂ᵀ in it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InertialSpec {
    /// kg.
    pub mass: f64,
    /// The COM frame in the link frame.
    pub origin: Origin,
    /// The second moments a, b, c of the principal axes, kg·m².
    pub moments: [f64; 3],
    /// The principal axes in the COM frame, as rpy.
    pub axes_rpy: [f64; 3],
}

/// A movable joint's type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `revolute`, limits ±π.
    Revolute,
    /// `continuous`.
    Continuous,
    /// `prismatic`, limits ±0.5 m.
    Prismatic,
}

/// Where a joint axis lies against the previous movable axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// Origin and axis as drawn.
    Free,
    /// The same direction, the origin as drawn.
    Parallel,
    /// The opposite direction, the origin as drawn.
    AntiParallel,
    /// The origin on the previous axis, the axis as drawn.
    Intersecting,
    /// The same line, the same sense.
    Coincident,
    /// The same line, the opposite sense.
    CoincidentAnti,
    /// 1e-4–1e-3 rad from parallel (a calibrated URDF).
    NearParallel,
}

impl Relation {
    /// Every relation but [`Relation::Free`]: the special cases the converter must get right.
    pub const SPECIAL: [Relation; 6] = [
        Relation::Parallel,
        Relation::AntiParallel,
        Relation::Intersecting,
        Relation::Coincident,
        Relation::CoincidentAnti,
        Relation::NearParallel,
    ];
}

/// A massive link hung off the chain by a movable joint, optionally with a fixed child.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BranchSpec {
    /// The joint's type.
    pub kind: Kind,
    /// The joint's origin in the chain link.
    pub origin: Origin,
    /// The joint's axis.
    pub axis: [f64; 3],
    /// The branch link's inertial.
    pub inertial: InertialSpec,
    /// A link fixed to the branch link.
    pub child: Option<(Origin, InertialSpec)>,
}

/// One movable joint of the chain and what hangs around it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// A fixed joint and link between the previous link and this joint.
    pub fixed_before: Option<(Origin, Option<InertialSpec>)>,
    /// The joint's type.
    pub kind: Kind,
    /// The axis against the previous movable axis.
    pub relation: Relation,
    /// The joint origin as drawn (xyz replaced for intersecting and coincident axes).
    pub origin: Origin,
    /// The axis direction as drawn (replaced except for free and intersecting axes).
    pub axis: [f64; 3],
    /// The written axis length.
    pub axis_scale: f64,
    /// Where on the previous axis the origin goes (intersecting, coincident), m.
    pub along: f64,
    /// The angle from parallel (near-parallel), rad.
    pub tilt: f64,
    /// The child link's inertial; none is a link without `<inertial>`.
    pub inertial: Option<InertialSpec>,
    /// A branch off the child link.
    pub branch: Option<BranchSpec>,
}

/// A random chain.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainSpec {
    /// The movable joints, 1–7.
    pub steps: Vec<Step>,
    /// A tip link fixed to the last movable joint's link.
    pub fixed_tip: Option<(Origin, Option<InertialSpec>)>,
    /// A massive link fixed beyond the tip.
    pub beyond_tip: Option<(Origin, InertialSpec)>,
    /// A world link above the root (root then named), with a massive sibling of the root.
    pub world: Option<(Origin, InertialSpec)>,
    /// The root link's own inertial (which moves with nothing).
    pub root_inertial: Option<InertialSpec>,
    /// Write the joints in reverse order.
    pub reversed: bool,
    /// Drop every inertial: a kinematics-only chain.
    pub massless: bool,
}

/// A chain written out.
#[derive(Clone, Debug)]
pub struct BuiltChain {
    /// The URDF text.
    pub urdf: String,
    /// The root to ask for (none: the URDF's root).
    pub root: Option<String>,
    /// The tip link.
    pub tip: String,
    /// The number of movable chain joints.
    pub dof: usize,
    /// Whether a branch is held at 0.
    pub has_branch: bool,
}

fn coordinate() -> impl Strategy<Value = f64> {
    -0.5..0.5f64
}

fn xyz() -> impl Strategy<Value = [f64; 3]> {
    [coordinate(), coordinate(), coordinate()]
}

/// rpy: zero, quarter turns, or random in ±π.
fn rpy() -> impl Strategy<Value = [f64; 3]> {
    let quarter = (-2..=2i32).prop_map(|k| f64::from(k) * PI / 2.0);
    prop_oneof![
        3 => Just([0.0; 3]),
        2 => [quarter.clone(), quarter.clone(), quarter],
        5 => [-PI..PI, -PI..PI, -PI..PI],
    ]
}

fn origin() -> impl Strategy<Value = Origin> {
    (xyz(), rpy()).prop_map(|(xyz, rpy)| Origin { xyz, rpy })
}

/// A direction: a principal axis (either sense) or random, never near zero.
fn direction() -> impl Strategy<Value = [f64; 3]> {
    let principal = (0..3usize, any::<bool>()).prop_map(|(k, neg)| {
        let mut v = [0.0; 3];
        v[k] = if neg { -1.0 } else { 1.0 };
        v
    });
    let random = [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64]
        .prop_filter("a direction", |v| Vector3::from(*v).norm() > 0.2);
    prop_oneof![2 => principal, 3 => random]
}

fn axis_scale() -> impl Strategy<Value = f64> {
    prop_oneof![6 => Just(1.0), 2 => Just(2.0), 1 => Just(0.5), 1 => 0.1..3.0f64]
}

fn inertial() -> impl Strategy<Value = InertialSpec> {
    (0.05..5.0f64, origin().prop_map(|o| Origin { xyz: o.xyz.map(|x| 0.6 * x), ..o }), [1e-3..0.1f64, 1e-3..0.1, 1e-3..0.1], rpy())
        .prop_map(|(mass, origin, moments, axes_rpy)| InertialSpec { mass, origin, moments, axes_rpy })
}

fn maybe_inertial() -> impl Strategy<Value = Option<InertialSpec>> {
    prop_oneof![1 => Just(None), 3 => inertial().prop_map(Some)]
}

fn kind() -> impl Strategy<Value = Kind> {
    prop_oneof![11 => Just(Kind::Revolute), 3 => Just(Kind::Continuous), 6 => Just(Kind::Prismatic)]
}

fn relation() -> impl Strategy<Value = Relation> {
    prop_oneof![
        6 => Just(Relation::Free),
        3 => Just(Relation::Parallel),
        2 => Just(Relation::AntiParallel),
        3 => Just(Relation::Intersecting),
        2 => Just(Relation::Coincident),
        1 => Just(Relation::CoincidentAnti),
        2 => Just(Relation::NearParallel),
    ]
}

fn branch() -> impl Strategy<Value = BranchSpec> {
    let child = prop::option::weighted(0.5, (origin(), inertial()));
    (prop_oneof![Just(Kind::Revolute), Just(Kind::Prismatic)], origin(), direction(), inertial(), child)
        .prop_map(|(kind, origin, axis, inertial, child)| BranchSpec { kind, origin, axis, inertial, child })
}

fn step() -> impl Strategy<Value = Step> {
    let fixed_before = prop::option::weighted(0.25, (origin(), maybe_inertial()));
    let placement = (kind(), relation(), origin(), direction(), axis_scale(), -0.5..0.5f64, 1e-4..1e-3f64);
    (fixed_before, placement, maybe_inertial(), prop::option::weighted(0.15, branch())).prop_map(
        |(fixed_before, (kind, relation, origin, axis, axis_scale, along, tilt), inertial, branch)| Step {
            fixed_before,
            kind,
            relation,
            origin,
            axis,
            axis_scale,
            along,
            tilt,
            inertial,
            branch,
        },
    )
}

/// Random chains of 1–7 movable joints.
pub fn chain() -> impl Strategy<Value = ChainSpec> {
    chain_of(1..=7)
}

/// Random chains with a joint count in `dofs`.
pub fn chain_of(dofs: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = ChainSpec> {
    let around = (
        prop::option::weighted(0.4, (origin(), maybe_inertial())),
        prop::option::weighted(0.25, (origin(), inertial())),
        prop::option::weighted(0.3, (origin(), inertial())),
        maybe_inertial(),
        any::<bool>(),
        prop::bool::weighted(0.1),
    );
    (prop::collection::vec(step(), dofs), around).prop_map(
        |(steps, (fixed_tip, beyond_tip, world, root_inertial, reversed, massless))| ChainSpec {
            steps,
            fixed_tip,
            beyond_tip,
            world,
            root_inertial,
            reversed,
            massless,
        },
    )
}

/// A line (point, unit direction) in some link frame.
#[derive(Clone, Copy, Debug)]
struct Line {
    point: Vector3<f64>,
    dir: Vector3<f64>,
}

impl Line {
    /// The line seen from the child frame of an `origin`: R ᵀ (x − p).
    fn into_child(self, o: &Origin) -> Line {
        let r = rpy_matrix(o.rpy);
        Line { point: r.transpose() * (self.point - Vector3::from(o.xyz)), dir: r.transpose() * self.dir }
    }
}

/// The URDF text being written.
#[derive(Debug, Default)]
struct Writer {
    links: Vec<String>,
    joints: Vec<String>,
    massless: bool,
}

impl Writer {
    fn link(&mut self, name: &str, inertial: Option<&InertialSpec>) {
        let body = match inertial.filter(|_| !self.massless) {
            Some(i) => format!("<link name=\"{name}\">\n{}  </link>", inertial_xml(i)),
            None => format!("<link name=\"{name}\"/>"),
        };
        self.links.push(format!("  {body}\n"));
    }

    /// A `<joint>` with its origin, parent and child, then `extra` (axis, limit).
    fn joint(&mut self, head: (&str, &str), parent: &str, child: &str, origin: &Origin, extra: &str) {
        let (name, kind) = head;
        let mut s = format!("  <joint name=\"{name}\" type=\"{kind}\">\n");
        let _ = writeln!(s, "    <origin xyz=\"{}\" rpy=\"{}\"/>", triple(origin.xyz), triple(origin.rpy));
        let _ = writeln!(s, "    <parent link=\"{parent}\"/>\n    <child link=\"{child}\"/>");
        s.push_str(extra);
        s.push_str("  </joint>\n");
        self.joints.push(s);
    }

    fn fixed(&mut self, name: &str, parent: &str, child: &str, origin: &Origin) {
        self.joint((name, "fixed"), parent, child, origin, "");
    }

    fn movable(&mut self, name: &str, kind: Kind, parent: &str, child: &str, origin: &Origin, axis: [f64; 3]) {
        let (ty, limit) = match kind {
            Kind::Revolute => ("revolute", Some(PI)),
            Kind::Continuous => ("continuous", None),
            Kind::Prismatic => ("prismatic", Some(0.5)),
        };
        let mut extra = format!("    <axis xyz=\"{}\"/>\n", triple(axis));
        if let Some(l) = limit {
            let _ = writeln!(extra, "    <limit lower=\"{}\" upper=\"{l}\" effort=\"100\" velocity=\"1\"/>", -l);
        }
        self.joint((name, ty), parent, child, origin, &extra);
    }

    fn finish(mut self, reversed: bool) -> String {
        if reversed {
            self.joints.reverse();
        }
        format!("<?xml version=\"1.0\"?>\n<robot name=\"random\">\n{}{}</robot>\n", self.links.concat(), self.joints.concat())
    }
}

fn triple(v: [f64; 3]) -> String {
    format!("{} {} {}", v[0], v[1], v[2])
}

/// The `<inertial>` element; the tensor is I = R₂ diag(b+c, a+c, a+b) R₂ᵀ.
fn inertial_xml(i: &InertialSpec) -> String {
    let [a, b, c] = i.moments;
    let r = rpy_matrix(i.axes_rpy);
    let t = r * Matrix3::from_diagonal(&Vector3::new(b + c, a + c, a + b)) * r.transpose();
    format!(
        "    <inertial>\n      <origin xyz=\"{}\" rpy=\"{}\"/>\n      <mass value=\"{}\"/>\n      \
         <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n    </inertial>\n",
        triple(i.origin.xyz),
        triple(i.origin.rpy),
        i.mass,
        t[(0, 0)],
        t[(0, 1)],
        t[(0, 2)],
        t[(1, 1)],
        t[(1, 2)],
        t[(2, 2)]
    )
}

/// Components below 1e-12 set to zero, so that quarter turns write `0 0 1`, not `6e-17 0 1`.
fn cleaned(v: Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z].map(|x| if x.abs() < 1e-12 { 0.0 } else { x })
}

/// A unit vector perpendicular to d, leaning towards `hint`.
fn perpendicular(d: &Vector3<f64>, hint: [f64; 3]) -> Unit<Vector3<f64>> {
    let n = d.cross(&Vector3::from(hint));
    if n.norm() > 1e-6 {
        Unit::new_normalize(n)
    } else {
        // The coordinate axis least aligned with d.
        let k = d.iamin();
        Unit::new_normalize(d.cross(&Vector3::ith(k, 1.0)))
    }
}

impl Step {
    /// The origin and written axis of this joint, given the previous axis in the
    /// carrying link's frame.
    fn placed(&self, prev: &Line) -> (Origin, [f64; 3]) {
        let mut origin = self.origin;
        let on_prev = prev.point + prev.dir * self.along;
        let r_t = rpy_matrix(origin.rpy).transpose();
        let s = self.axis_scale;
        let axis = match self.relation {
            Relation::Free | Relation::Intersecting => Vector3::from(self.axis) * s,
            Relation::Parallel | Relation::Coincident => r_t * prev.dir * s,
            Relation::AntiParallel | Relation::CoincidentAnti => -(r_t * prev.dir) * s,
            Relation::NearParallel => {
                let n = perpendicular(&prev.dir, self.axis);
                r_t * (Rotation3::from_axis_angle(&n, self.tilt) * prev.dir) * s
            }
        };
        if matches!(self.relation, Relation::Intersecting | Relation::Coincident | Relation::CoincidentAnti) {
            origin.xyz = [on_prev.x, on_prev.y, on_prev.z];
        }
        (origin, cleaned(axis))
    }
}

impl ChainSpec {
    /// The URDF text, root and tip.
    #[must_use]
    pub fn build(&self) -> BuiltChain {
        let mut w = Writer { massless: self.massless, ..Writer::default() };
        w.link("base", self.root_inertial.as_ref());
        let root = self.world.map(|(o, i)| {
            w.link("world", None);
            w.link("other", Some(&i));
            w.fixed("world_base", "world", "base", &o);
            w.fixed("world_other", "world", "other", &Origin { xyz: [0.3, 0.0, 0.0], rpy: [0.0; 3] });
            "base".to_owned()
        });
        let mut parent = "base".to_owned();
        let mut prev = Line { point: Vector3::zeros(), dir: Vector3::z() };
        for (k, step) in self.steps.iter().enumerate() {
            let n = k + 1;
            if let Some((o, i)) = &step.fixed_before {
                let name = format!("f{n}");
                w.link(&name, i.as_ref());
                w.fixed(&format!("fixed{n}"), &parent, &name, o);
                prev = prev.into_child(o);
                parent = name;
            }
            let (origin, axis) = step.placed(&prev);
            let link = format!("l{n}");
            w.link(&link, step.inertial.as_ref());
            w.movable(&format!("j{n}"), step.kind, &parent, &link, &origin, axis);
            if let Some(b) = &step.branch {
                add_branch(&mut w, n, &link, b);
            }
            prev = Line { point: Vector3::zeros(), dir: Vector3::from(axis).normalize() };
            parent = link;
        }
        let tip = match &self.fixed_tip {
            Some((o, i)) => {
                w.link("tip", i.as_ref());
                w.fixed("tip_joint", &parent, "tip", o);
                "tip".to_owned()
            }
            None => parent,
        };
        if let Some((o, i)) = &self.beyond_tip {
            w.link("beyond", Some(i));
            w.fixed("beyond_joint", &tip, "beyond", o);
        }
        let has_branch = self.steps.iter().any(|s| s.branch.is_some());
        BuiltChain { urdf: w.finish(self.reversed), root, tip, dof: self.steps.len(), has_branch }
    }
}

fn add_branch(w: &mut Writer, n: usize, link: &str, b: &BranchSpec) {
    let name = format!("b{n}");
    w.link(&name, Some(&b.inertial));
    w.movable(&format!("branch{n}"), b.kind, link, &name, &b.origin, b.axis);
    if let Some((o, i)) = &b.child {
        let child = format!("b{n}x");
        w.link(&child, Some(i));
        w.fixed(&format!("branch{n}_fixed"), &name, &child, o);
    }
}
