//! The DH link frames of a chain of joint axes, at q = 0 in the root frame, and the
//! rows they give.
//!
//! z_i lies on a joint axis, pointing as the URDF's axis does (so q is not negated).
//! Between consecutive axes A and B the frames follow their common normal:
//! - skew axes: the unique normal, from its foot on A to its foot on B;
//! - intersecting axes: a = 0, x = ±(z_A × z_B);
//! - parallel and anti-parallel axes (α = 0 or π): the normal through the point where
//!   the previous normal meets A, so that d = 0;
//! - coincident axes: a = 0, α = 0 or π, x kept (θ = 0, d = 0).
//!
//! x's sign is the one that keeps θ within ±90° of the previous x. Standard DH puts
//! frame i on axis i+1 (at the normal's foot on B), modified DH on axis i (its foot on
//! A). Frame 0 sits on axis 1 at the foot of the root origin, its x the root's x made
//! perpendicular; the last frame at the foot of the tip origin on the last axis, its x
//! the tip's. A prismatic joint fixes a direction only: its line is put through the
//! next axis (the last joint's: through the previous axis), which makes one a zero.
//!
//! The rows come from the frames ([`row`]); the frames are then rebuilt as the
//! product of the rows, so that base, rows and tool reproduce the URDF exactly, and
//! `base` and `tool` are what the product leaves over.

use nalgebra::{Isometry3, Matrix4, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

use crate::model::table::Convention;
use crate::model::transform::dh_transform;

/// Below this, a sine of the angle between two axes is rounding (the axes are
/// parallel), and so is a length relative to the chain's size (lines meet).
pub(super) const ROUNDING: f64 = 1e-13;

/// A joint axis at q = 0 in the root frame: a point on it and its unit direction.
#[derive(Clone, Copy, Debug)]
pub(super) struct Axis {
    pub(super) point: Point3<f64>,
    pub(super) dir: Vector3<f64>,
    pub(super) prismatic: bool,
}

/// A DH frame: origin, x and z (unit, perpendicular).
#[derive(Clone, Copy, Debug)]
struct Frame {
    origin: Point3<f64>,
    x: Vector3<f64>,
    z: Vector3<f64>,
}

/// Consecutive axes nearly but not exactly parallel (a calibrated URDF, or angles
/// written with too few digits). Their common normal lies far away, where its large d
/// cancel and lose digits, or, where that would lose more than the angle moves the
/// chain, the axes are taken as parallel.
#[derive(Clone, Copy, Debug)]
pub(super) struct FarNormal {
    /// The first axis of the pair (from 0).
    pub(super) axis: usize,
    /// The angle between them, rad.
    pub(super) angle: f64,
    /// How far the exact normal lies from the chain's points, m.
    pub(super) distance: f64,
    /// Whether the axes were taken as parallel (K(q) off by about angle × size) rather
    /// than kept (K(q) off by about [`NORMAL_ROUNDING`] × distance).
    pub(super) parallel: bool,
}

/// The rows (θ, d, a, α) with q = 0 in the variable's cell, the base and tool
/// transforms, the DH frames at q = 0 (frame 0 … n, in the root frame) and the far
/// normals of a chain of `axes` ending at `tip` (the tip link's pose at q = 0).
#[derive(Debug)]
pub(super) struct Dh {
    pub(super) rows: Vec<[f64; 4]>,
    pub(super) base: Isometry3<f64>,
    pub(super) tool: Isometry3<f64>,
    pub(super) frames: Vec<Isometry3<f64>>,
    pub(super) far: Vec<FarNormal>,
}

/// The DH description of `axes` in `convention`; `scale` is the chain's size (m).
pub(super) fn dh(axes: &[Axis], tip: &Isometry3<f64>, convention: Convention, scale: f64) -> Dh {
    let mut axes = prismatic_lines(axes);
    let mut far = Vec::new();
    let first = axes[0];
    let origin = foot(&Point3::origin(), &first);
    let mut frames = vec![Frame { origin, x: perpendicular(&Vector3::x(), &Vector3::y(), &first.dir), z: first.dir }];
    // The point where the previous normal meets the current axis.
    let mut on_axis = origin;
    for i in 0..axes.len() - 1 {
        let (a, b) = (axes[i], axes[i + 1]);
        let n = normal(on_axis, &a, &b, &frames[i].x, scale);
        if let Some(f) = n.far {
            far.push(FarNormal { axis: i, ..f });
        }
        if n.far.is_some_and(|f| f.parallel) {
            // Taken as parallel: the next axis turned onto A's direction (or its reverse).
            axes[i + 1].dir = a.dir * a.dir.dot(&b.dir).signum();
        }
        frames.push(match convention {
            Convention::Standard => Frame { origin: n.foot_b, x: n.x, z: axes[i + 1].dir },
            Convention::Modified => Frame { origin: n.foot_a, x: n.x, z: a.dir },
        });
        on_axis = n.foot_b;
    }
    frames.push(last_frame(&axes[axes.len() - 1], tip, convention));
    rows_and_ends(&frames, tip, convention, scale, far)
}

/// The rows from `frames`, the frames rebuilt as their product, base and tool.
fn rows_and_ends(frames: &[Frame], tip: &Isometry3<f64>, convention: Convention, scale: f64, far: Vec<FarNormal>) -> Dh {
    let poses: Vec<Isometry3<f64>> = frames.iter().map(Frame::pose).collect();
    let base = snap(poses[0], scale);
    let rows: Vec<[f64; 4]> = poses.windows(2).map(|p| row(&(p[0].inverse() * p[1]), convention, scale)).collect();
    let mut rebuilt = vec![base];
    for r in &rows {
        let last = rebuilt[rebuilt.len() - 1];
        rebuilt.push(last * link(r, convention));
    }
    let tool = snap(rebuilt[rebuilt.len() - 1].inverse() * tip, scale);
    Dh { rows, base, tool, frames: rebuilt, far }
}

impl Frame {
    fn pose(&self) -> Isometry3<f64> {
        let y = self.z.cross(&self.x);
        let r = Rotation3::from_basis_unchecked(&[self.x, y, self.z]);
        Isometry3::from_parts(Translation3::from(self.origin.coords), UnitQuaternion::from_rotation_matrix(&r))
    }
}

/// The common normal of axes A (through `on_a`) and B: its feet and direction.
struct Normal {
    foot_a: Point3<f64>,
    foot_b: Point3<f64>,
    x: Vector3<f64>,
    /// For nearly parallel axes: how far the exact normal lies, and whether the axes
    /// are taken as parallel instead.
    far: Option<FarNormal>,
}

/// What K(q) loses to rounding per metre of a far common normal's distance: tens of ε
/// (the two cancelling terms d_i z_{i−1} of that length, each with the rounding of the
/// rotations before it: up to 70 ε on the random chains of tests/urdf at 2000 cases).
pub(super) const NORMAL_ROUNDING: f64 = 64.0 * f64::EPSILON;

/// The common normal of A (through `on_a`) and B; x keeps within 90° of `prev_x`.
///
/// Parallel axes take the normal through `on_a`. Nearly parallel ones keep their exact
/// normal unless its rounding, about [`NORMAL_ROUNDING`] × its distance, would cost
/// more than taking them as parallel, about sine × `scale`.
fn normal(on_a: Point3<f64>, a: &Axis, b: &Axis, prev_x: &Vector3<f64>, scale: f64) -> Normal {
    let cross = a.dir.cross(&b.dir);
    let sine = cross.norm();
    let exact = (sine > 0.0).then(|| closest(on_a, a.dir, b));
    let distance = exact.map_or(f64::INFINITY, |(fa, fb)| (fa - on_a).norm().max((fb - b.point).norm()));
    // Parallel to rounding (no direction of their cross product means anything), or
    // nearly so where the exact normal would lose more than the angle moves the chain.
    let parallel = sine <= ROUNDING || !distance.is_finite() || sine * scale <= NORMAL_ROUNDING * distance;
    let far = (distance > 10.0 * scale && sine > ROUNDING).then_some(FarNormal { axis: 0, angle: sine.asin(), distance, parallel });
    let turned = Axis { dir: a.dir * a.dir.dot(&b.dir).signum(), ..*b };
    let (foot_a, foot_b) = match exact {
        Some(feet) if !parallel => feet,
        _ => (on_a, foot(&on_a, &turned)),
    };
    // The feet's rounding grows with how far out they lie, and for axes kept apart
    // (not parallel) with 1 / sine: their normal is then ±(A × B) / sine, normal to both
    // to rounding, the sign the gap's where the gap is more than that rounding (a gap
    // of rounding noise taken as x would not be normal to B: the twist of the row off).
    let gap = foot_b - foot_a;
    let reach = scale.max(foot_a.coords.norm()).max(foot_b.coords.norm());
    let x = if !parallel {
        let n = cross / sine;
        let along = gap.dot(&n);
        if along.abs() > ROUNDING * reach / sine { n * along.signum() } else { n }
    } else {
        let across = gap - a.dir * gap.dot(&a.dir);
        if across.norm() > ROUNDING * reach { across.normalize() } else { *prev_x }
    };
    let x = if x.dot(prev_x) < 0.0 { -x } else { x };
    Normal { foot_a, foot_b, x, far }
}

/// The closest points p + s u and q + t v of the skew or intersecting lines (p, u) and
/// b = (q, v): with n = u × v, s = ((q − p) × v)·n / |n|² and t = ((q − p) × u)·n / |n|².
/// In this form the rounding of nearly parallel lines grows like 1/|n|, not 1/|n|² as
/// in the form with 1 − (u·v)².
fn closest(p: Point3<f64>, u: Vector3<f64>, b: &Axis) -> (Point3<f64>, Point3<f64>) {
    let n = u.cross(&b.dir);
    let w = b.point - p;
    let det = n.norm_squared();
    let (s, t) = (w.cross(&b.dir).dot(&n) / det, w.cross(&u).dot(&n) / det);
    (p + u * s, b.point + b.dir * t)
}

/// The foot of `p` on axis `a`.
fn foot(p: &Point3<f64>, a: &Axis) -> Point3<f64> {
    a.point + a.dir * (p - a.point).dot(&a.dir)
}

/// `v` made perpendicular to unit `z` and normalised; `w` instead where `v` lies along z.
fn perpendicular(v: &Vector3<f64>, w: &Vector3<f64>, z: &Vector3<f64>) -> Vector3<f64> {
    let p = v - z * v.dot(z);
    if p.norm() > 1e-6 {
        p.normalize()
    } else {
        (w - z * w.dot(z)).normalize()
    }
}

/// The last frame, on the last axis at the foot of the tip origin, turned so that the
/// tool's rotation is well away from roll-pitch-yaw's gimbal lock: its x is
/// perpendicular to the axis and to the tip's z (the tip's x made perpendicular where
/// those two are parallel). Standard DH also shifts it along x towards the tip origin
/// and turns it about x onto the tip's z, so that the tool is a turn about z.
fn last_frame(last: &Axis, tip: &Isometry3<f64>, convention: Convention) -> Frame {
    let r = tip.rotation.to_rotation_matrix();
    let (tip_x, tip_y, tip_z) = (r * Vector3::x(), r * Vector3::y(), r * Vector3::z());
    let tip_origin = Point3::from(tip.translation.vector);
    let across = last.dir.cross(&tip_z);
    let x = if across.norm() > 1e-6 { across.normalize() } else { perpendicular(&tip_x, &tip_y, &last.dir) };
    let x = if x.dot(&tip_x) < 0.0 { -x } else { x };
    let on_axis = foot(&tip_origin, last);
    match convention {
        Convention::Modified => Frame { origin: on_axis, x, z: last.dir },
        Convention::Standard => {
            let a = (tip_origin - on_axis).dot(&x);
            Frame { origin: on_axis + x * a, x, z: (tip_z - x * tip_z.dot(&x)).normalize() }
        }
    }
}

/// The axes with each prismatic joint's line moved to meet the next axis (the last
/// one's: the previous axis) at the foot of the joint's own origin on it, so that the
/// pair's common normal has length 0 near the joint rather than wherever two skew lines
/// come closest (far away for nearly parallel ones). A single prismatic joint, or one
/// between prismatic joints at the end, keeps its line.
fn prismatic_lines(axes: &[Axis]) -> Vec<Axis> {
    let mut out = axes.to_vec();
    let n = out.len();
    for i in (0..n).rev() {
        if !out[i].prismatic {
            continue;
        }
        let other = if i + 1 < n { Some(out[i + 1]) } else if i > 0 && !out[i - 1].prismatic { Some(out[i - 1]) } else { None };
        if let Some(o) = other {
            out[i].point = foot(&out[i].point, &o);
        }
    }
    out
}

/// θ, d, a, α of the link transform `t` between consecutive DH frames.
///
/// Standard: t = Rot(z, θ) Trans(z, d) Trans(x, a) Rot(x, α), so θ = atan2(t₁₀, t₀₀),
/// α = atan2(t₂₁, t₂₂), d = t₂₃, a = t₀₃ cθ + t₁₃ sθ. Modified: t = Rot(x, α) Trans(x, a)
/// Rot(z, θ) Trans(z, d), so θ = atan2(−t₀₁, t₀₀), α = atan2(−t₁₂, t₂₂), a = t₀₃,
/// d = −sα t₁₃ + cα t₂₃. Rounding-sized values are snapped (angles to multiples of
/// π/2, lengths to 0).
fn row(t: &Isometry3<f64>, convention: Convention, scale: f64) -> [f64; 4] {
    let m = t.to_homogeneous();
    let (theta, alpha) = match convention {
        Convention::Standard => (m[(1, 0)].atan2(m[(0, 0)]), m[(2, 1)].atan2(m[(2, 2)])),
        Convention::Modified => ((-m[(0, 1)]).atan2(m[(0, 0)]), (-m[(1, 2)]).atan2(m[(2, 2)])),
    };
    let (theta, alpha) = (snap_angle(theta), snap_angle(alpha));
    let (d, a) = match convention {
        Convention::Standard => (m[(2, 3)], m[(0, 3)] * theta.cos() + m[(1, 3)] * theta.sin()),
        Convention::Modified => (-alpha.sin() * m[(1, 3)] + alpha.cos() * m[(2, 3)], m[(0, 3)]),
    };
    [theta, snap_length(d, scale), snap_length(a, scale), alpha]
}

/// A_i of a row at q = 0 as a rigid transform.
fn link(&[theta, d, a, alpha]: &[f64; 4], convention: Convention) -> Isometry3<f64> {
    isometry(&dh_transform(convention, theta, d, a, alpha.sin_cos()))
}

fn isometry(m: &Matrix4<f64>) -> Isometry3<f64> {
    let r = Rotation3::from_matrix_unchecked(m.fixed_view::<3, 3>(0, 0).into_owned());
    Isometry3::from_parts(Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]), UnitQuaternion::from_rotation_matrix(&r))
}

/// An angle within rounding of a multiple of π/2 is that multiple.
fn snap_angle(x: f64) -> f64 {
    let quarter = core::f64::consts::FRAC_PI_2;
    let k = (x / quarter).round();
    if (x - k * quarter).abs() < ROUNDING {
        match k as i64 {
            0 => 0.0,
            1 => quarter,
            -1 => -quarter,
            _ => k.signum() * core::f64::consts::PI,
        }
    } else {
        x
    }
}

/// 0 for a rounding-sized length, else [`tidy`].
fn snap_length(x: f64, scale: f64) -> f64 {
    if x.abs() < ROUNDING * scale {
        0.0
    } else {
        tidy(x)
    }
}

/// `x` as the nearest number of 15 significant digits where that is within 4 units in
/// the last place: the URDF's `0.39225` rather than the `0.39225000000000004` that
/// products of its transforms leave. (No precision is lost that the products had.)
pub(super) fn tidy(x: f64) -> f64 {
    let short: f64 = format!("{x:.14e}").parse().unwrap_or(x);
    if (short - x).abs() <= 4.0 * f64::EPSILON * x.abs() {
        short
    } else {
        x
    }
}

/// A transform within rounding of the identity (or of a rotation by a multiple of
/// π/2 about an axis) is that.
fn snap(t: Isometry3<f64>, scale: f64) -> Isometry3<f64> {
    let v = t.translation.vector.map(|x| snap_length(x, scale));
    let m = t.rotation.to_rotation_matrix().into_inner().map(|x| if x.abs() < ROUNDING { 0.0 } else if (x.abs() - 1.0).abs() < ROUNDING { x.signum() } else { x });
    let r = Rotation3::from_matrix_unchecked(m);
    Isometry3::from_parts(Translation3::from(v), UnitQuaternion::from_rotation_matrix(&r))
}
