//! A URDF chain as a DH table: the axes at q = 0 into rows ([`super::frames`]), the
//! carried links' inertials into each DH link ([`super::lump`]), names, limits, base
//! and tool; and the caveats as warnings at their place in the file.

use std::ops::Range;
use std::path::Path;

use nalgebra::{Isometry3, Point3};

use super::frames::{self, Axis};
use super::lump::lumped;
use super::tree::Chain;
use super::xml::{JointType, Urdf};
use crate::model::inertial::Inertial;
use crate::model::table::{truncated, Convention, DhTable, Joint, TableError, Transform, UrdfWarning};

/// A warning of the conversion: its kind, the place it is about, and its message.
pub(super) type Caveat = (UrdfWarning, Range<usize>, String);

/// What stops a conversion: a place in the file and the reason.
pub(super) type Stop = (Range<usize>, String, Option<TableError>);

/// The table of `chain` in `urdf`, its caveats, and the chain's size (m).
///
/// Each row's URDF joint and child link, `URDF joint `elbow` → link `forearm``, are
/// [`rows`].
///
/// # Errors
/// A zero `<axis>` on the chain, more movable joints than a table holds, or a chain with
/// none.
pub(super) fn table(urdf: &Urdf, chain: &Chain, convention: Convention, path: Option<&Path>, ends: (&str, &str)) -> Result<(DhTable, Vec<Caveat>, f64), Vec<Stop>> {
    let mut caveats = Vec::new();
    let axes = axes(urdf, chain, &mut caveats)?;
    let tip = chain.placement[chain.tip].map_or(Isometry3::identity(), |(_, pose)| pose);
    let scale = size(&axes, &tip);
    let dh = frames::dh(&axes, &tip, convention, scale);
    for far in &dh.far {
        caveats.push(nearly_parallel(urdf, chain, far));
    }
    let inertials = inertials(urdf, chain, &dh.frames, scale);
    let mut table = DhTable::new(&urdf.name, convention);
    for (k, (&j, row)) in chain.movable.iter().zip(&dh.rows).enumerate() {
        let joint = &urdf.joints[j];
        let mut row = match joint.kind {
            JointType::Prismatic => Joint::prismatic(row[0], row[1], row[2], row[3]),
            _ => Joint::revolute(row[0], row[1], row[2], row[3]),
        }
        .named(&joint.name);
        row.limits = if joint.kind == JointType::Continuous { None } else { joint.limits };
        row.inertial = inertials.as_ref().map(|all| all[k]);
        table.push(row).map_err(|e| vec![(joint.span.clone(), format!("joint `{}`: {e}", joint.name), Some(e))])?;
    }
    table.base = transform(&dh.base);
    table.tool = transform(&dh.tool);
    let file = path.and_then(Path::file_name).map_or("URDF".into(), |f| f.to_string_lossy());
    table.source = truncated(&format!("{file}: the chain {} → {}", ends.0, ends.1));
    caveats.extend(chain.held.iter().map(|&j| held(urdf, chain, j)));
    caveats.extend(right_angles(urdf));
    Ok((table, caveats, scale))
}

/// The movable chain joints' axes at q = 0 in the root frame, normalised (a caveat for
/// each that was not of unit length).
fn axes(urdf: &Urdf, chain: &Chain, caveats: &mut Vec<Caveat>) -> Result<Vec<Axis>, Vec<Stop>> {
    if chain.movable.is_empty() {
        let message = "the chain has no revolute, continuous or prismatic joint; expected at least one".to_owned();
        return Err(vec![(0..0, message, Some(TableError::NoJoints))]);
    }
    let mut stops = Vec::new();
    let axes = chain
        .movable
        .iter()
        .map(|&j| {
            let joint = &urdf.joints[j];
            let child = urdf.links.iter().position(|l| l.name == joint.child);
            let pose = child.and_then(|c| chain.placement[c]).map_or(Isometry3::identity(), |(_, pose)| pose);
            let length = joint.axis.norm();
            if length == 0.0 {
                stops.push((joint.axis_span.clone(), format!("joint `{}`: `<axis>` is zero; expected a direction", joint.name), None));
            } else if (length - 1.0).abs() > 1e-9 {
                let message = format!("joint `{}`: `<axis>` has length {length}, not 1; normalised", joint.name);
                caveats.push((UrdfWarning::AxisNormalised, joint.axis_span.clone(), message));
            }
            let dir = pose.rotation * (joint.axis / if length > 0.0 { length } else { 1.0 });
            Axis { point: Point3::from(pose.translation.vector), dir, prismatic: joint.kind == JointType::Prismatic }
        })
        .collect();
    if stops.is_empty() {
        Ok(axes)
    } else {
        Err(stops)
    }
}

/// The chain's size: the length of the polyline root origin → joint origins → tip
/// origin (1 m for a chain whose origins all coincide).
fn size(axes: &[Axis], tip: &Isometry3<f64>) -> f64 {
    let points: Vec<Point3<f64>> = core::iter::once(Point3::origin())
        .chain(axes.iter().map(|a| a.point))
        .chain(core::iter::once(Point3::from(tip.translation.vector)))
        .collect();
    let length: f64 = points.windows(2).map(|p| (p[1] - p[0]).norm()).sum();
    if length > 0.0 {
        length
    } else {
        1.0
    }
}

/// Each DH link's lumped inertial parameters in its frame, or `None` when no link below
/// the root has an `<inertial>` (a kinematics-only table).
fn inertials(urdf: &Urdf, chain: &Chain, dh_frames: &[Isometry3<f64>], scale: f64) -> Option<Vec<Inertial<f64>>> {
    let carried = |k: usize| {
        urdf.links.iter().zip(&chain.placement).filter_map(move |(link, place)| match (place, &link.inertial) {
            (Some((owner, pose)), Some(inertial)) if *owner == k => Some((dh_frames[k].inverse() * pose, inertial)),
            _ => None,
        })
    };
    let n = chain.movable.len();
    if (1..=n).all(|k| carried(k).next().is_none()) {
        return None;
    }
    Some((1..=n).map(|k| tidy(lumped(carried(k)), scale)).collect())
}

/// `inertial` with rounding-sized entries (of the centre of mass relative to the
/// chain's size, of the tensor relative to its largest entry) set to 0: the
/// 1e-17 m offsets and 1e-34 kg·m² products that turning frames by π/2 in floating
/// point leaves.
fn tidy(mut inertial: Inertial<f64>, scale: f64) -> Inertial<f64> {
    let largest = inertial.inertia.amax();
    inertial.com.apply(|c| *c = if c.abs() < frames::ROUNDING * scale { 0.0 } else { frames::tidy(*c) });
    inertial.inertia.apply(|i| *i = if i.abs() < frames::ROUNDING * largest { 0.0 } else { frames::tidy(*i) });
    inertial.mass = frames::tidy(inertial.mass);
    inertial
}

/// A transform as the table holds it, `None` for the identity.
fn transform(t: &Isometry3<f64>) -> Option<Transform> {
    if t.translation.vector == nalgebra::Vector3::zeros() && t.rotation.angle() == 0.0 {
        return None;
    }
    let v = t.translation.vector;
    let rpy = rpy(&t.rotation.to_rotation_matrix().into_inner()).map(frames::tidy);
    Some(Transform { xyz: [v.x, v.y, v.z].map(frames::tidy), rpy })
}

/// Roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll): the pitch from atan2 (not asin,
/// which loses its digits near ±90°), the yaw from the first column, and the roll from
/// what is left, Ry(pitch)ᵀ Rz(yaw)ᵀ R = Rx(roll), so that near gimbal lock, where yaw
/// and roll are each poorly determined, their combination still reproduces R.
fn rpy(m: &nalgebra::Matrix3<f64>) -> [f64; 3] {
    let cos_pitch = m[(0, 0)].hypot(m[(1, 0)]);
    let pitch = (-m[(2, 0)]).atan2(cos_pitch);
    let yaw = if cos_pitch > 0.0 { m[(1, 0)].atan2(m[(0, 0)]) } else { 0.0 };
    let turn = |axis, angle| nalgebra::Rotation3::from_axis_angle(&axis, angle).into_inner();
    let rest = turn(nalgebra::Vector3::y_axis(), -pitch) * turn(nalgebra::Vector3::z_axis(), -yaw) * m;
    [rest[(2, 1)].atan2(rest[(2, 2)]), pitch, yaw]
}

fn nearly_parallel(urdf: &Urdf, chain: &Chain, far: &frames::FarNormal) -> Caveat {
    let (a, b) = (&urdf.joints[chain.movable[far.axis]], &urdf.joints[chain.movable[far.axis + 1]]);
    let kept = frames::NORMAL_ROUNDING * far.distance;
    let what = if far.parallel {
        format!("taken as parallel, which moves K(q) by about {:.0e} of the arm's size, less than the {kept:.0e} m that rounding costs at their exact common normal, {:.3e} m away", far.angle, far.distance)
    } else {
        format!("their common normal lies {:.3} m from the joints; exact, but K(q) loses about {kept:.0e} m to rounding in the cancelling terms", far.distance)
    };
    let message = format!("joints `{}` and `{}`: axes {:.1e} rad from parallel (a calibrated URDF, or angles written with few digits?): {what}", a.name, b.name, far.angle);
    (UrdfWarning::NearlyParallel, b.axis_span.clone(), message)
}

fn held(urdf: &Urdf, chain: &Chain, j: usize) -> Caveat {
    let joint = &urdf.joints[j];
    let carrier = urdf.links.iter().position(|l| l.name == joint.parent).and_then(|p| chain.placement[p]).map_or(0, |(k, _)| k);
    let row = &urdf.joints[chain.movable[carrier.max(1) - 1]].name;
    let message = format!("joint `{}` is not on the chain: held at 0, and link `{}` lumped into the link of joint `{row}`", joint.name, joint.child);
    (UrdfWarning::HeldAtZero, joint.span.clone(), message)
}

/// Per row, its URDF joint and child link: `URDF joint `elbow` → link `forearm``.
pub(super) fn rows(urdf: &Urdf, chain: &Chain) -> Vec<String> {
    chain.movable.iter().map(|&j| format!("URDF joint `{}` → link `{}`", urdf.joints[j].name, urdf.joints[j].child)).collect()
}

/// One caveat for every `rpy` angle read as a multiple of π/2, at the first.
fn right_angles(urdf: &Urdf) -> Option<Caveat> {
    let first = urdf.right_angles.first()?;
    let message = format!(
        "{} `rpy` angles within {:.0e} rad of a multiple of π/2 are read as that multiple (this one is {:.1e} rad off: π/2 written with few digits)",
        urdf.right_angles.len(),
        super::xml::RIGHT_ANGLE,
        urdf.right_angle_offset
    );
    Some((UrdfWarning::RightAngles, first.clone(), message))
}
