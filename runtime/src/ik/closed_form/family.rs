//! Which closed form a table has: the joint axes as lines in the world frame at q = 0,
//! and their relations (parallel, intersecting, meeting in one point), which do not
//! change with q.
//!
//! With Δ_i the motion of joint i about (along) its axis at q = 0, K(q) = Δ_1(q_1) ⋯
//! Δ_N(q_N) K(0) (the product of exponentials), in either convention and with base and
//! tool included: the base moves the axes, the tool only K(0). Solving on these axes is
//! solving T' = base⁻¹ T tool⁻¹ on the bare table.

use core::fmt;

use nalgebra::{Matrix4, RealField, SVector, Vector3};

use crate::kinematics::Kinematics;
use crate::model::chain::DhChain;
use crate::model::table::JointKind;

/// The closed-form family of a table, from [`DhChain::ik_family`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum IkFamily {
    /// Two revolute joints with parallel axes; task: the tool point in their plane
    /// (x, y for an arm in the x–y plane).
    Planar2R,
    /// Three revolute joints with parallel axes; task: the tool point in their plane and
    /// the angle about the axes (x, y, rz).
    Planar3R,
    /// Three revolute joints with parallel axes and one prismatic joint along them, in
    /// any order (the lecture's SCARA: R R P R); task: x, y, z and the angle about the
    /// axes (yaw).
    Scara,
    /// Six joints, the last three revolute with axes meeting in one point (the wrist
    /// centre); axes 1 and 2 intersect (joint 3 revolute or prismatic: PUMA 560,
    /// Stanford arm) or axes 2 and 3 are parallel; task: the full pose.
    SphericalWrist,
    /// Six revolute joints, axes 2, 3, 4 parallel and axes 5, 6 meeting in a point (UR5
    /// and its family); task: the full pose.
    ThreeParallel,
    /// Five revolute joints: a pan (axis 1), three parallel pitch axes 2 ∥ 3 ∥ 4 not
    /// parallel to axis 1, and a roll axis 5 normal to them (the SO-100/SO-101 class;
    /// any offsets, so the arm's plane may pass beside axis 1). The arm's plane is the
    /// plane normal to the pitch axes; axis 5 stays parallel to it. Task: the pitch–roll
    /// task — the position of the tool point w (its foot on axis 5: the tool point itself
    /// when it lies on the roll axis), the direction of the roll axis within the arm's
    /// plane (its pitch, q2 + q3 + q4 for parallel pitch axes) and the roll about it.
    /// Of a target T that no K(q) equals, a solution reproduces T turned about w by the
    /// least rotation that brings T's roll axis into that solution's arm's plane (the
    /// nearest pose the arm reaches with w in place); a target K(q) is reproduced exactly.
    PanPitchRoll,
}

impl fmt::Display for IkFamily {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            IkFamily::Planar2R => "planar 2R (task: the point in the plane of the arm)",
            IkFamily::Planar3R => "planar 3R (task: the point in the plane and the angle about the axes)",
            IkFamily::Scara => "SCARA (task: x, y, z and the angle about the axes)",
            IkFamily::SphericalWrist => "6-DoF with a spherical wrist (task: the full pose)",
            IkFamily::ThreeParallel => "6R with three parallel axes 2, 3, 4 (task: the full pose)",
            IkFamily::PanPitchRoll => {
                "5R pan, three parallel pitch axes and roll (task: x, y, z, the roll axis' pitch in the arm's plane and the roll)"
            }
        })
    }
}

/// Why a table has no closed form here, or why a target cannot be solved.
/// Joints and axes are numbered from 1; lengths in m, angles in rad.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum ClosedFormIkError {
    /// No family has this many joints (planar 2–4, pan–pitch–roll 5, six-joint 6).
    JointCount {
        /// The table's joint count.
        dof: usize,
    },
    /// Joint `joint` has the wrong type for the family its joint count allows.
    JointType {
        /// The joint, from 1.
        joint: usize,
        /// The type the family needs there.
        expected: JointKind,
    },
    /// A planar arm (2–4 joints) whose axes are not all parallel.
    NotParallel {
        /// The axes, from 1.
        axes: [usize; 2],
        /// The angle between them, rad.
        angle: f64,
    },
    /// Axes 4, 5, 6 do not meet in one point: two consecutive wrist axes miss each
    /// other (or are parallel: `distance` is then infinite).
    WristApart {
        /// The two axes, from 1.
        axes: [usize; 2],
        /// Their distance, m.
        distance: f64,
    },
    /// Axes 4 ∩ 5 and 5 ∩ 6 are two points on axis 5.
    WristPoints {
        /// The distance of the two points, m.
        distance: f64,
    },
    /// The wrist centre lies on axis 3 (revolute): axes 3 to 6 meet in one point, so
    /// joints 1 and 2 alone place it and the arm has fewer than 6 degrees of freedom
    /// everywhere (its Jacobian is never of rank 6).
    WristOnAxis3 {
        /// The distance of the wrist centre from axis 3, m.
        distance: f64,
    },
    /// Axes 1, 2 and 3 (revolute) meet in one point: joints 1 to 3 keep the wrist
    /// centre's distance from it, so the arm has fewer than 6 degrees of freedom.
    ShoulderOnAxis3 {
        /// The distance of the point where axes 1 and 2 meet from axis 3, m.
        distance: f64,
    },
    /// Neither do axes 1 and 2 intersect nor are axes 2 and 3 (revolute) parallel.
    Shoulder {
        /// The distance of axes 1 and 2, m (infinite when parallel).
        distance: f64,
        /// The angle between axes 2 and 3, rad.
        angle: f64,
    },
    /// Axes 2, 3, 4 are parallel (the UR family) but these two axes are parallel too.
    ParallelAxes {
        /// The axes, from 1.
        axes: [usize; 2],
    },
    /// Axes 2, 3, 4 are parallel (the UR family) but these two axes do not meet
    /// (`distance` infinite: parallel).
    AxesApart {
        /// The axes, from 1.
        axes: [usize; 2],
        /// Their distance, m.
        distance: f64,
    },
    /// A 6-joint arm without a spherical wrist whose axes 2, 3, 4 are not parallel
    /// either (the UR family being the nearer: see [`Geometry::classify`]).
    NotThreeParallel {
        /// The axes, from 1.
        axes: [usize; 2],
        /// The angle between them, rad.
        angle: f64,
    },
    /// A 5-joint arm (pan, pitch, pitch, pitch, roll) whose axes 2, 3, 4 are not parallel.
    PitchAxes {
        /// The axes, from 1.
        axes: [usize; 2],
        /// The angle between them, rad.
        angle: f64,
    },
    /// A 5-joint arm whose roll axis 5 is not normal to its parallel axes 2, 3, 4.
    RollAxis {
        /// How far axis 5 is from normal to them, rad.
        angle: f64,
    },
    /// `ik_all_free` was asked to hold a joint the arm does not have.
    NoSuchJoint {
        /// The joint, from 1.
        joint: usize,
    },
    /// The generated solver of a 7-joint arm holds a joint before its first joint or
    /// between the shoulder, elbow and wrist of a spherical-wrist arm whose shoulder axes
    /// meet, with a revolute elbow, in a family that does not change with the held angle;
    /// this joint is elsewhere (the runtime's `ik_all_free` solves it all the same).
    HeldJointPlacement {
        /// The held joint, from 1.
        joint: usize,
    },
    /// The target is not a finite rigid transform (rotation block orthonormal with
    /// determinant 1 within √ε, last row 0 0 0 1).
    InvalidTarget,
}

/// A length or angle for a message: up to 6 decimals without trailing zeros, or in
/// scientific notation below 1e-3.
struct Num(f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use fmt::Write;
        let x = self.0;
        if x != 0.0 && x.abs() < 1e-3 {
            return write!(f, "{x:.3e}");
        }
        let mut s = heapless::String::<48>::new();
        if write!(s, "{x:.6}").is_err() {
            return write!(f, "{x}");
        }
        let t = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.') } else { &s };
        f.write_str(t)
    }
}

impl fmt::Display for ClosedFormIkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::JointCount { dof } => {
                write!(f, "no closed-form family has {dof} joints: planar arms have 2 to 4, a pan–pitch–roll arm 5, a spherical wrist arm 6")
            }
            Self::JointType { joint, expected } => {
                let kind = if expected == JointKind::Revolute { "revolute" } else { "prismatic" };
                write!(f, "joint {joint} must be {kind} for a closed form")
            }
            Self::NotParallel { axes: [i, j], angle } => {
                write!(f, "a planar arm needs parallel axes: axes {i} and {j} are {} rad apart", Num(angle))
            }
            Self::WristApart { axes: [i, j], distance } if distance.is_infinite() => {
                write!(f, "axes 4, 5, 6 do not meet: axes {i} and {j} are parallel")
            }
            Self::WristApart { axes: [i, j], distance } => {
                write!(f, "axes 4, 5, 6 do not meet: axes {i} and {j} are {} m apart", Num(distance))
            }
            Self::WristPoints { distance } => {
                write!(f, "axes 4, 5, 6 do not meet: 4 ∩ 5 and 5 ∩ 6 are {} m apart on axis 5", Num(distance))
            }
            Self::WristOnAxis3 { distance } => write!(
                f,
                "the wrist centre lies on axis 3 ({} m from it): axes 3, 4, 5, 6 meet in one point, so the arm has fewer than 6 degrees of freedom",
                Num(distance)
            ),
            Self::ShoulderOnAxis3 { distance } => write!(
                f,
                "axes 1, 2, 3 meet in one point ({} m from axis 3): joints 1 to 3 keep the wrist centre's distance from it, so the arm has fewer than 6 degrees of freedom",
                Num(distance)
            ),
            Self::Shoulder { distance, angle } => write!(
                f,
                "no closed form for joints 1 to 3: axes 1 and 2 are {} m apart and axes 2 and 3 {} rad",
                Num(distance),
                Num(angle)
            ),
            Self::ParallelAxes { axes: [i, j] } => {
                write!(f, "axes 2, 3, 4 are parallel, but so are axes {i} and {j}")
            }
            Self::AxesApart { axes: [i, j], distance } => {
                write!(f, "axes 2, 3, 4 are parallel, but axes {i} and {j} do not meet: {} m apart", Num(distance))
            }
            Self::NotThreeParallel { axes: [i, j], angle } => write!(
                f,
                "no spherical wrist, and axes 2, 3, 4 are not parallel (the UR family): axes {i} and {j} are {} rad apart",
                Num(angle)
            ),
            Self::PitchAxes { axes: [i, j], angle } => {
                write!(f, "a 5-joint arm needs axes 2, 3, 4 parallel: axes {i} and {j} are {} rad apart", Num(angle))
            }
            Self::RollAxis { angle } => {
                write!(f, "a 5-joint arm needs axis 5 normal to axes 2, 3, 4: it is {} rad off", Num(angle))
            }
            Self::NoSuchJoint { joint } => write!(f, "the arm has no joint {joint} to hold"),
            Self::HeldJointPlacement { joint } => write!(
                f,
                "the generated solver holds a joint before the other six, or between their shoulder and elbow or their elbow and wrist (a spherical-wrist arm whose shoulder axes meet, with a revolute elbow); joint {joint} is elsewhere (the runtime's `DhChain::ik_all_free` solves it)"
            ),
            Self::InvalidTarget => f.write_str("the target is not a finite rigid transform"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for ClosedFormIkError {}

/// How joints 1 to 3 of a spherical-wrist arm place the wrist centre.
#[derive(Clone, Copy, Debug)]
pub enum Shoulder<T> {
    /// Axes 1 and 2 meet in this point.
    Meet(Vector3<T>),
    /// Axes 2 and 3 are parallel (both revolute).
    Parallel,
}

/// The family with what its solver needs.
#[derive(Clone, Copy, Debug)]
pub enum Plan<T> {
    /// Parallel axes along `h`: the revolute joints (2 or 3, in order) and the prismatic.
    Planar {
        /// The common direction of the axes.
        h: Vector3<T>,
        /// The revolute joints (from 0), `count` of them.
        revolute: [usize; 3],
        /// How many revolute joints: 2 or 3.
        count: usize,
        /// The prismatic joint (the SCARA's), from 0.
        prismatic: Option<usize>,
    },
    /// A spherical wrist with centre `w` (at q = 0).
    Wrist {
        /// The wrist centre at q = 0.
        w: Vector3<T>,
        /// How joints 1 to 3 place it.
        shoulder: Shoulder<T>,
    },
    /// Axes 2 ∥ 3 ∥ 4, axes 5 and 6 meeting in `p56` (at q = 0).
    Parallel {
        /// The point where axes 5 and 6 meet, at q = 0.
        p56: Vector3<T>,
    },
    /// Five joints: pan, pitch axes 2 ∥ 3 ∥ 4, roll axis 5 normal to them.
    PanPitchRoll {
        /// The foot of the tool point on axis 5, at q = 0: the point the task places.
        w: Vector3<T>,
        /// Whether the arm's plane (normal to axes 2–4, through w) holds axis 1: axis 1
        /// normal to axes 2–4 and w off axis 1 by nothing along them (within the
        /// classification's tolerance). Then the pans q1 and q1 + π share one plane.
        through_axis_1: bool,
    },
}

impl<T: RealField + Copy> Plan<T> {
    /// The family of the plan.
    #[must_use]
    pub fn family(&self) -> IkFamily {
        match self {
            Plan::Planar { prismatic: Some(_), .. } => IkFamily::Scara,
            Plan::Planar { count: 2, .. } => IkFamily::Planar2R,
            Plan::Planar { .. } => IkFamily::Planar3R,
            Plan::Wrist { .. } => IkFamily::SphericalWrist,
            Plan::Parallel { .. } => IkFamily::ThreeParallel,
            Plan::PanPitchRoll { .. } => IkFamily::PanPitchRoll,
        }
    }
}

/// The joint axes at q = 0 in the world frame, K(0), the arm's size and tolerances.
#[derive(Clone, Debug)]
pub struct Geometry<T: RealField + Copy, const N: usize> {
    /// Unit directions of the axes.
    pub h: [Vector3<T>; N],
    /// A point on each axis.
    pub c: [Vector3<T>; N],
    /// The joint types.
    pub kind: [JointKind; N],
    /// K(0).
    pub m: Matrix4<T>,
    /// The arm's size: Σ (|a_i| + |d_i| + a prismatic joint's largest |limit|) + the
    /// lengths of the base's and the tool's translations (1 m if all are 0).
    pub scale: T,
    /// Relative tolerance of the classification: max(1e-10, 100 ε).
    pub tol: T,
}

/// The largest deviation a relation may have and hold: the sine of an angle between
/// axes, and a length (m).
#[derive(Clone, Copy, Debug)]
pub(super) struct Bounds<T> {
    pub(super) angle: T,
    pub(super) length: T,
}

impl<T: RealField + Copy> Bounds<T> {
    /// How far beyond its bound the condition of a wrist's refusal `e` is (a ratio);
    /// 0 for the degenerate arms, whose relations hold, infinite for a joint type.
    fn excess(&self, e: &ClosedFormIkError) -> f64 {
        let (angle, length) = (to_f64(self.angle), to_f64(self.length));
        match *e {
            ClosedFormIkError::WristApart { distance, .. } | ClosedFormIkError::WristPoints { distance } => distance / length,
            ClosedFormIkError::Shoulder { distance, angle: a } => (distance / length).min(<f64 as nalgebra::ComplexField>::sin(a) / angle),
            ClosedFormIkError::WristOnAxis3 { .. } | ClosedFormIkError::ShoulderOnAxis3 { .. } => 0.0,
            _ => f64::INFINITY,
        }
    }
}

fn to_f64<T: RealField + Copy>(x: T) -> f64 {
    nalgebra::try_convert::<T, f64>(x).unwrap_or(f64::NAN)
}

/// The points of two non-parallel lines closest to each other, and their distance
/// |(c1 − c2) · n| / |n| with n = h1 × h2 (exact to ε / |n|, where the points are only
/// to ε / |n|²); `None` when the lines are parallel within `tol`.
fn closest<T: RealField + Copy>(
    (c1, h1): (&Vector3<T>, &Vector3<T>),
    (c2, h2): (&Vector3<T>, &Vector3<T>),
    tol: T,
) -> Option<(Vector3<T>, Vector3<T>, T)> {
    let n = h1.cross(h2);
    let sin = n.norm();
    if sin <= tol {
        return None;
    }
    let b = h1.dot(h2);
    let denom = T::one() - b * b;
    let w = c1 - c2;
    let (d, e) = (h1.dot(&w), h2.dot(&w));
    let t1 = (b * e - d) / denom;
    let t2 = (e - b * d) / denom;
    Some((c1 + h1 * t1, c2 + h2 * t2, w.dot(&n).abs() / sin))
}

impl<T: RealField + Copy, const N: usize> Geometry<T, N> {
    /// The axes of `chain` at q = 0.
    #[must_use]
    pub fn new(chain: &DhChain<T, N>) -> Self {
        let zero = SVector::<T, N>::zeros();
        let frames = chain.frames(&zero);
        let mut h = [Vector3::z(); N];
        let mut c = [Vector3::zeros(); N];
        for i in 0..N {
            if let Some((z, o)) = chain.joint_axis(&frames, i) {
                h[i] = z.try_normalize(T::zero()).unwrap_or(z);
                c[i] = o;
            }
        }
        let translation = |m: &Matrix4<T>| m.fixed_view::<3, 1>(0, 3).norm();
        let mut scale = translation(&chain.base) + translation(&chain.tool);
        for j in &chain.joints {
            scale += j.a.abs() + j.d.abs();
            if let (JointKind::Prismatic, Some([lo, hi])) = (j.kind, j.limits) {
                scale += lo.abs().max(hi.abs());
            }
        }
        if !(scale > T::zero() && scale.is_finite()) {
            scale = T::one();
        }
        let tol = super::tolerance::classification();
        Self { h, c, kind: chain.joints.map(|j| j.kind), m: chain.fk(&zero), scale, tol }
    }

    /// The family, or why there is none (§1 of the closed-form notes): every relation
    /// exact within [`Geometry::tol`] (angles' sines, and lengths relative to the arm's
    /// size). [`Geometry::nominal`] admits calibrated tables too.
    ///
    /// # Errors
    /// The [`ClosedFormIkError`] naming the condition that fails.
    pub fn classify(&self) -> Result<Plan<T>, ClosedFormIkError> {
        self.classify_within(&Bounds { angle: self.tol, length: self.tol * self.scale })
    }

    /// The family with every relation within `b`; the plan's points (wrist centre,
    /// 5 ∩ 6) are then the middles of the closest points.
    pub(super) fn classify_within(&self, b: &Bounds<T>) -> Result<Plan<T>, ClosedFormIkError> {
        match N {
            2..=4 => self.planar(b),
            5 => self.pan_pitch_roll(b),
            6 => self.six(b),
            dof => Err(ClosedFormIkError::JointCount { dof }),
        }
    }

    fn planar(&self, b: &Bounds<T>) -> Result<Plan<T>, ClosedFormIkError> {
        let h = self.h[0];
        let mut revolute = [0; 3];
        let (mut count, mut prismatic) = (0, None);
        for i in 0..N {
            let angle = self.h[i].cross(&h).norm();
            if angle > b.angle {
                return Err(ClosedFormIkError::NotParallel { axes: [1, i + 1], angle: to_f64(angle.asin()) });
            }
            match self.kind[i] {
                JointKind::Revolute if count < 3 => {
                    revolute[count] = i;
                    count += 1;
                }
                JointKind::Prismatic if N == 4 && prismatic.is_none() => prismatic = Some(i),
                kind => {
                    let expected = if kind == JointKind::Revolute { JointKind::Prismatic } else { JointKind::Revolute };
                    return Err(ClosedFormIkError::JointType { joint: i + 1, expected });
                }
            }
        }
        if N == 4 && prismatic.is_none() {
            return Err(ClosedFormIkError::JointType { joint: 4, expected: JointKind::Prismatic });
        }
        Ok(Plan::Planar { h, revolute, count, prismatic })
    }

    /// Five revolute joints: axes 2 ∥ 3 ∥ 4 (along h), axis 1 not along h, axis 5 normal
    /// to h; the plan keeps the foot of the tool point on axis 5.
    fn pan_pitch_roll(&self, b: &Bounds<T>) -> Result<Plan<T>, ClosedFormIkError> {
        if let Some(joint) = (1..=5).find(|&j| self.kind[j - 1] != JointKind::Revolute) {
            return Err(ClosedFormIkError::JointType { joint, expected: JointKind::Revolute });
        }
        let h = self.h[1];
        for i in [3, 4] {
            let angle = self.h[i - 1].cross(&h).norm();
            if angle > b.angle {
                return Err(ClosedFormIkError::PitchAxes { axes: [2, i], angle: to_f64(angle.asin()) });
            }
        }
        if self.h[0].cross(&h).norm() <= b.angle {
            return Err(ClosedFormIkError::ParallelAxes { axes: [1, 2] });
        }
        let off = self.h[4].dot(&h).abs();
        if off > b.angle {
            return Err(ClosedFormIkError::RollAxis { angle: to_f64(off.min(T::one()).asin()) });
        }
        let p0: Vector3<T> = self.m.fixed_view::<3, 1>(0, 3).into_owned();
        let w = self.c[4] + self.h[4] * self.h[4].dot(&(p0 - self.c[4]));
        let through_axis_1 = self.h[0].dot(&h).abs() <= b.angle && h.dot(&(w - self.c[0])).abs() <= b.length;
        Ok(Plan::PanPitchRoll { w, through_axis_1 })
    }

    fn axis(&self, i: usize) -> (&Vector3<T>, &Vector3<T>) {
        (&self.c[i], &self.h[i])
    }

    /// The distance of the point p from axis i.
    fn off_axis(&self, i: usize, p: &Vector3<T>) -> T {
        let v = p - self.c[i];
        (v - self.h[i] * self.h[i].dot(&v)).norm()
    }

    /// A spherical wrist, else (axes 2 ∥ 3 ∥ 4 within `b`) the UR family; in neither,
    /// the reason of the nearer family: the wrist's unless axes 2, 3, 4 are nearer
    /// parallel than the wrist's axes are to meeting, each relative to its bound
    /// ([`Bounds::excess`]): a UR5 with α3 off by 0.1 rad is refused for axes 2 and 3,
    /// not for its wrist, which no UR arm has.
    fn six(&self, b: &Bounds<T>) -> Result<Plan<T>, ClosedFormIkError> {
        let wrist = self.wrist(b);
        let (axis, sin) = (3..=4).map(|i| (i, self.h[i - 1].cross(&self.h[1]).norm())).fold((3, T::zero()), |m, x| if x.1 > m.1 { x } else { m });
        match wrist {
            Err(_) if sin <= b.angle => self.three_parallel(b),
            Err(e) if to_f64(sin / b.angle) < b.excess(&e) => {
                Err(ClosedFormIkError::NotThreeParallel { axes: [2, axis], angle: to_f64(sin.min(T::one()).asin()) })
            }
            w => w,
        }
    }

    fn three_parallel(&self, b: &Bounds<T>) -> Result<Plan<T>, ClosedFormIkError> {
        if let Some(joint) = (1..=6).find(|&j| self.kind[j - 1] != JointKind::Revolute) {
            return Err(ClosedFormIkError::JointType { joint, expected: JointKind::Revolute });
        }
        for (i, j) in [(1, 2), (5, 2)] {
            let angle = self.h[i - 1].cross(&self.h[j - 1]).norm();
            if angle <= b.angle {
                return Err(ClosedFormIkError::ParallelAxes { axes: [i, j] });
            }
        }
        match closest(self.axis(4), self.axis(5), b.angle) {
            Some((p5, p6, d)) if d <= b.length => {
                let two = T::one() + T::one();
                Ok(Plan::Parallel { p56: (p5 + p6) / two })
            }
            s => Err(ClosedFormIkError::AxesApart {
                axes: [5, 6],
                distance: s.map_or(f64::INFINITY, |(_, _, d)| to_f64(d)),
            }),
        }
    }

    fn wrist(&self, b: &Bounds<T>) -> Result<Plan<T>, ClosedFormIkError> {
        for joint in [1, 2, 4, 5, 6] {
            if self.kind[joint - 1] != JointKind::Revolute {
                return Err(ClosedFormIkError::JointType { joint, expected: JointKind::Revolute });
            }
        }
        let len = b.length;
        let meet = |i: usize, j: usize| match closest(self.axis(i - 1), self.axis(j - 1), b.angle) {
            None => Err(ClosedFormIkError::WristApart { axes: [i, j], distance: f64::INFINITY }),
            // the point on axis 5
            Some((p, q, d)) if d <= len => Ok(if i == 5 { p } else { q }),
            Some((_, _, d)) => Err(ClosedFormIkError::WristApart { axes: [i, j], distance: to_f64(d) }),
        };
        let p45 = meet(4, 5)?;
        let p56 = meet(5, 6)?;
        let apart = (p45 - p56).norm();
        if apart > len {
            return Err(ClosedFormIkError::WristPoints { distance: to_f64(apart) });
        }
        let two = T::one() + T::one();
        let w = (p45 + p56) / two;
        let off3 = self.off_axis(2, &w);
        if self.kind[2] == JointKind::Revolute && off3 <= len {
            return Err(ClosedFormIkError::WristOnAxis3 { distance: to_f64(off3) });
        }
        let shoulder = closest(self.axis(0), self.axis(1), b.angle);
        let angle23 = self.h[1].cross(&self.h[2]).norm();
        let shoulder = match shoulder {
            Some((p1, p2, d)) if d <= len => {
                let o = (p1 + p2) / two;
                let off = self.off_axis(2, &o);
                if self.kind[2] == JointKind::Revolute && off <= len {
                    return Err(ClosedFormIkError::ShoulderOnAxis3 { distance: to_f64(off) });
                }
                Shoulder::Meet(o)
            }
            _ if self.kind[2] == JointKind::Revolute && angle23 <= b.angle => Shoulder::Parallel,
            s => {
                let distance = s.map_or(f64::INFINITY, |(_, _, d)| to_f64(d));
                return Err(ClosedFormIkError::Shoulder { distance, angle: to_f64(angle23.asin()) });
            }
        };
        Ok(Plan::Wrist { w, shoulder })
    }
}
