//! Which branch of a closed-form family a solution is on, defined geometrically from
//! K(q) and J(q) alone: the [`Configuration`] (shoulder, elbow, wrist), as robot
//! programmers choose solutions (ABB's configuration flags, KUKA's Status bits).
//!
//! The axes at q come from the Jacobian: column i of a revolute joint is
//! [z_i × (p − o_i); z_i] (p the tool point), so z_i is its lower half and
//! c_i = p + z_i × v_i (v_i its upper half) is the point of axis i nearest p. Each
//! choice of a family's solver is the sign of one scalar that vanishes exactly where
//! its two branches meet (a singularity), and that is opposite on the two branches of
//! every pose:
//!
//! - shoulder: S = (w − c_1) · (z_1 × z_2), w the family's reach point (the wrist
//!   centre; axes 5 ∩ 6 of a UR arm; the foot of the tool point on the roll axis of a
//!   pan–pitch–roll arm), moved with the last link: w(q) = K(q) K(0)⁻¹ w(0). The two
//!   q_1 of a pose put w on either side of the plane of axis 1 and axis 2's normal, and
//!   S = 0 is the shoulder singularity (w on that plane: on axis 1 without an offset).
//! - elbow: E = z_b · ((a − c_b) × (e − c_b)), the signed area of the triangle of the
//!   two elbow axes a, b (or the point where axes 1 and 2 meet, for a) and the point e
//!   they place (w, or the next parallel axis), seen along axis b; the two elbows are
//!   mirror images in the line from a to e, and E = 0 is the stretched (or folded) arm.
//!   With a shoulder, the elbow's sign is that of E · sign(S), so that "up" stays on
//!   the same side of the arm when the shoulder turns to the back (z_b turns with it).
//! - wrist: W = z_5 · (z_4 × z_6); the two wrists of a pose turn axis 5 by π about
//!   axis 4 (z_5 → −z_5), and W = 0 is the wrist singularity (axes 4 and 6 parallel).
//!
//! Per family: planar arms have an elbow (the first two revolute axes placing the
//! tool point, or the third revolute axis); the spherical wrist a shoulder (when axes 1
//! and 2 are not parallel), an elbow (a revolute joint 3) and a wrist; the UR family all
//! three; the pan–pitch–roll arm a shoulder (pan to the front or over the base) and an
//! elbow. A choice the family does not make is `None`.
//!
//! The names follow the signs, through the table's axis directions: front is the side
//! of z_1 × z_2, up the side E · sign(S) > 0, no flip W > 0.

use core::fmt;

use nalgebra::{Matrix4, RealField, SMatrix, SVector, Vector3};

use super::family::{ClosedFormIkError, Geometry, Plan, Shoulder as ShoulderPlan};
use super::solutions::{IkSolutions, MAX_SOLUTIONS};
use crate::kinematics::Kinematics;
use crate::model::chain::DhChain;
use crate::model::table::JointKind;

/// The side of the shoulder: the reach point in front of (S > 0) or behind axis 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShoulderSide {
    /// S > 0: on the side of z_1 × z_2.
    Front,
    /// S < 0.
    Back,
}

/// The side of the elbow: E · sign(S) > 0 (up) or < 0 (down).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Elbow {
    /// E · sign(S) > 0.
    Up,
    /// E · sign(S) < 0.
    Down,
}

/// The wrist: W = z_5 · (z_4 × z_6) > 0 (no flip) or < 0 (flipped).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Wrist {
    /// W > 0.
    NoFlip,
    /// W < 0.
    Flip,
}

/// The branch of a closed-form family a solution is on (module docs): each choice the
/// family makes, `None` where it makes none. [`Configuration::default`] has none.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Configuration {
    /// The shoulder (6-joint and pan–pitch–roll arms).
    pub shoulder: Option<ShoulderSide>,
    /// The elbow (every family but a prismatic joint 3 of a spherical-wrist arm).
    pub elbow: Option<Elbow>,
    /// The wrist (6-joint arms).
    pub wrist: Option<Wrist>,
}

impl fmt::Display for Configuration {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let shoulder = self.shoulder.map(|s| if s == ShoulderSide::Front { "shoulder front" } else { "shoulder back" });
        let elbow = self.elbow.map(|e| if e == Elbow::Up { "elbow up" } else { "elbow down" });
        let wrist = self.wrist.map(|w| if w == Wrist::NoFlip { "wrist no flip" } else { "wrist flip" });
        let mut first = true;
        for part in [shoulder, elbow, wrist].into_iter().flatten() {
            f.write_str(if first { "" } else { ", " })?;
            f.write_str(part)?;
            first = false;
        }
        if first {
            f.write_str("no choice")?;
        }
        Ok(())
    }
}

/// A point the elbow's triangle is made of.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Corner<T> {
    /// The point of axis i (from 0) nearest the tool point, c_i.
    Axis(usize),
    /// A fixed point of the world frame (axes 1 ∩ 2).
    Fixed(Vector3<T>),
    /// The reach point w(q).
    Reach,
}

/// The elbow's triangle: corners a and e, and axis b (from 0) at the third corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElbowAxes<T> {
    /// The first corner.
    pub a: Corner<T>,
    /// The elbow axis, from 0.
    pub b: usize,
    /// The corner the elbow places.
    pub e: Corner<T>,
}

/// What the [`Configuration`] of a family is made of (module docs): the reach point in
/// the last link's frame (w(q) = K(q) `reach`), which choices exist, and the arm's size
/// (the scale of the singular values).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Labelling<T> {
    /// K(0)⁻¹ w(0).
    pub reach: Vector3<T>,
    /// Whether the family chooses the shoulder.
    pub shoulder: bool,
    /// The elbow's triangle, if the family chooses an elbow.
    pub elbow: Option<ElbowAxes<T>>,
    /// Whether the family chooses the wrist.
    pub wrist: bool,
    /// The arm's size, m.
    pub scale: T,
}

/// The signed scalars S, E · sign(S), W of a configuration (module docs).
pub type Signs<T> = [Option<T>; 3];

impl<T: RealField + Copy> Labelling<T> {
    /// The labelling of the family `plan` of the axes `g`.
    #[must_use]
    pub fn of<const N: usize>(g: &Geometry<T, N>, plan: &Plan<T>) -> Self {
        let axis = Corner::Axis;
        let (w, shoulder, elbow, wrist) = match plan {
            Plan::Planar { revolute, count, .. } => {
                let home: Vector3<T> = g.m.fixed_view::<3, 1>(0, 3).into_owned();
                let (w, e) = if *count == 2 { (home, Corner::Reach) } else { (g.c[revolute[2]], axis(revolute[2])) };
                (w, false, Some(ElbowAxes { a: axis(revolute[0]), b: revolute[1], e }), false)
            }
            Plan::Wrist { w, shoulder } => {
                let a = match shoulder {
                    ShoulderPlan::Meet(o) => Corner::Fixed(*o),
                    ShoulderPlan::Parallel => axis(1),
                };
                let elbow = (g.kind[2] == JointKind::Revolute).then_some(ElbowAxes { a, b: 2, e: Corner::Reach });
                (*w, g.h[0].cross(&g.h[1]).norm() > g.tol, elbow, true)
            }
            Plan::Parallel { p56 } => (*p56, true, Some(ElbowAxes { a: axis(1), b: 2, e: axis(3) }), true),
            Plan::PanPitchRoll { w, .. } => (*w, true, Some(ElbowAxes { a: axis(1), b: 2, e: axis(3) }), false),
        };
        let reach = g.m.try_inverse().map_or_else(Vector3::zeros, |inv| (inv * w.push(T::one())).xyz());
        Self { reach, shoulder, elbow, wrist, scale: g.scale }
    }

    /// S, E · sign(S) and W at the pose K = `k` with Jacobian `j` (module docs).
    #[must_use]
    pub fn signs<const N: usize>(&self, k: &Matrix4<T>, j: &SMatrix<T, 6, N>) -> Signs<T> {
        let p: Vector3<T> = k.fixed_view::<3, 1>(0, 3).into_owned();
        let z = |i: usize| -> Vector3<T> { j.fixed_view::<3, 1>(3, i.min(N.saturating_sub(1))).into_owned() };
        let c = |i: usize| -> Vector3<T> { p + z(i).cross(&j.fixed_view::<3, 1>(0, i.min(N.saturating_sub(1))).into_owned()) };
        let w = (k * self.reach.push(T::one())).xyz();
        let corner = |x: &Corner<T>| match x {
            Corner::Axis(i) => c(*i),
            Corner::Fixed(o) => *o,
            Corner::Reach => w,
        };
        let s = self.shoulder.then(|| (w - c(0)).dot(&z(0).cross(&z(1))));
        let side = s.map_or(T::one(), |s| if s < T::zero() { -T::one() } else { T::one() });
        let e = self.elbow.map(|t| {
            let cb = c(t.b);
            z(t.b).dot(&(corner(&t.a) - cb).cross(&(corner(&t.e) - cb))) * side
        });
        let wr = self.wrist.then(|| z(4).dot(&z(3).cross(&z(5))));
        [s, e, wr]
    }

    /// The configuration of the signs `signs` (0 counts as positive).
    #[must_use]
    pub fn configuration(signs: &Signs<T>) -> Configuration {
        let positive = |x: &Option<T>| x.map(|x| x >= T::zero());
        Configuration {
            shoulder: positive(&signs[0]).map(|p| if p { ShoulderSide::Front } else { ShoulderSide::Back }),
            elbow: positive(&signs[1]).map(|p| if p { Elbow::Up } else { Elbow::Down }),
            wrist: positive(&signs[2]).map(|p| if p { Wrist::NoFlip } else { Wrist::Flip }),
        }
    }

    /// Whether a solution with `signs` is on the branch `config`: every choice `config`
    /// makes (a `None` there is any) equal, or (where `exact` is false) differing only
    /// where its scalar is within √ε of 0 (relative: S / size, E / size², W), on the
    /// singularity where the two branches meet and their solutions are one.
    #[must_use]
    pub fn matches(&self, signs: &Signs<T>, config: &Configuration, exact: bool) -> bool {
        let own = Self::configuration(signs);
        let near = T::default_epsilon().sqrt();
        let units = [self.scale, self.scale * self.scale, T::one()];
        let same = [
            config.shoulder.map_or(true, |c| own.shoulder == Some(c)),
            config.elbow.map_or(true, |c| own.elbow == Some(c)),
            config.wrist.map_or(true, |c| own.wrist == Some(c)),
        ];
        (0..3).all(|i| same[i] || (!exact && signs[i].is_some_and(|x| x.abs() <= near * units[i])))
    }

    /// The solution of `all` (of one target, on `robot`) on the branch `config`: the
    /// one whose configuration is `config`, else one that differs only on a
    /// singularity ([`Labelling::matches`]); `None` when no branch solves the target.
    #[must_use]
    pub fn pick<K: Kinematics<T, N> + ?Sized, const N: usize>(&self, robot: &K, all: &IkSolutions<T, N>, config: &Configuration) -> Option<SVector<T, N>> {
        let mut signs: heapless::Vec<Signs<T>, MAX_SOLUTIONS> = heapless::Vec::new();
        for s in all.iter() {
            let (k, j) = robot.fk_jacobian(s);
            let _ = signs.push(self.signs(&k, &j));
        }
        [true, false].into_iter().find_map(|exact| all.iter().zip(&signs).find(|(_, x)| self.matches(x, config, exact)).map(|(s, _)| *s))
    }
}

impl<T: RealField + Copy, const N: usize> DhChain<T, N> {
    /// The [`Labelling`] of the table's family (of its nominal table, for a calibrated
    /// one: [`Geometry::nominal`]).
    ///
    /// # Errors
    /// As [`DhChain::ik_family`].
    pub fn labelling(&self) -> Result<Labelling<T>, ClosedFormIkError> {
        let nominal = Geometry::new(self).nominal()?;
        Ok(Labelling::of(&nominal.geometry, &nominal.plan))
    }

    /// The [`Configuration`] of q, defined geometrically (see [`Labelling`]): the branch
    /// of [`DhChain::ik_all`] that q is on, for every q.
    ///
    /// ```
    /// use denavit_runtime::closed_form::{Configuration, Elbow};
    /// use denavit_runtime::{Convention, DhChain, DhTable, Joint, Kinematics};
    /// use denavit_runtime::nalgebra::Vector2;
    /// let table = DhTable::new("2R", Convention::Standard)
    ///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 0.8, 0.0)])?;
    /// let arm = DhChain::<f64, 2>::from_table(&table)?;
    /// let q = Vector2::new(0.3, 1.2);
    /// // q2 > 0: the elbow right of (below) the line from axis 1 to the tool point, seen
    /// // from +z
    /// let down = arm.configuration(&q).unwrap();
    /// assert_eq!(down, Configuration { elbow: Some(Elbow::Down), ..Default::default() });
    /// let up = Configuration { elbow: Some(Elbow::Up), ..Default::default() };
    /// let other = arm.ik_configured(&arm.fk(&q), &up).unwrap().unwrap();
    /// assert!((other[1] + 1.2).abs() < 1e-12);
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
    ///
    /// # Errors
    /// As [`DhChain::ik_family`].
    pub fn configuration(&self, q: &SVector<T, N>) -> Result<Configuration, ClosedFormIkError> {
        let (k, j) = self.fk_jacobian(q);
        Ok(Labelling::configuration(&self.labelling()?.signs(&k, &j)))
    }

    /// The solution of [`DhChain::ik_all`] on the branch `config` ([`Labelling::pick`]:
    /// a `None` in `config` is any), `Ok(None)` when that branch does not reach `target`
    /// or is outside the limits.
    ///
    /// # Errors
    /// As [`DhChain::ik_all`].
    pub fn ik_configured(&self, target: &Matrix4<T>, config: &Configuration) -> Result<Option<SVector<T, N>>, ClosedFormIkError> {
        let all = self.ik_all(target)?;
        Ok(self.labelling()?.pick(self, &all, config))
    }
}
