//! Calibrated tables: the nominal table of a table near a family, the nearest one in
//! it, as its joint axes at q = 0 ([`Geometry::nominal`]).
//!
//! A calibrated robot's table is its nominal one with every cell corrected by a little:
//! axes meant to be parallel are 1e-4..1e-3 rad apart, wrist axes meant to meet miss by
//! a fraction of a mm. Such a table is *near* its family when, classified with the
//! calibration bounds instead of exact ones, every relation of the family holds:
//! angles between axes within [`CALIBRATION_ANGLE`] (5e-3 rad) and lengths within
//! [`CALIBRATION_LENGTH`] (2e-3) of the arm's size. The nominal axes then snap each
//! relation exactly:
//! - axes that should be parallel to axis k: h_i ← sign(h_i · h_k) h_k;
//! - axes that should meet in one point: each moved, keeping its direction, through the
//!   point nearest all of them (least squares: Σ (I − h_i h_iᵀ)(w − c_i) = 0; for two
//!   lines the middle of their common normal);
//! - a roll axis that should be normal to the pitch axes h: h_5 ← (h_5 − (h_5 · h) h) / |…|.
//!
//! With K(0) kept, the nominal arm K'(q) = Δ'_1(q_1) ⋯ Δ'_N(q_N) K(0) is in the family
//! exactly; its closed form gives candidates within about the deviation of the real
//! solutions, and Newton on the real table takes each there ([`Acceptance::push_refined`]).
//!
//! Why these bounds: they hold the calibration corrections of industrial arms (up to
//! ~2e-3 rad and ~1 mm for 1–2 m arms, a few times over), and keep the candidates close
//! enough (an error ~ the deviation times the arm's size) that Newton converges to the
//! real solution of the candidate's branch in a few steps, and that the real arm's
//! solutions are the nominal's moved a little: further out, a perturbed arm may gain
//! solutions the nominal has not, or two branches converge to one.
//!
//! [`Acceptance::push_refined`]: super::Acceptance::push_refined

use nalgebra::{Matrix3, RealField, Vector3};

use super::family::{Bounds, ClosedFormIkError, Geometry, Plan, Shoulder};

/// The largest angle (rad) between axes of a calibrated table and its family's relation.
pub const CALIBRATION_ANGLE: f64 = 5e-3;

/// The largest distance of a calibrated table's axes from its family's relation, relative
/// to the arm's size ([`Geometry::scale`]).
pub const CALIBRATION_LENGTH: f64 = 2e-3;

/// How far a table is from the nominal table of its family: the largest angle an axis
/// was turned by (rad) and the largest distance an axis was moved by (m).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Deviation {
    /// rad.
    pub angle: f64,
    /// m.
    pub length: f64,
}

/// The nominal table of a table in or near a family: its axes, its plan and how far the
/// real table is from it (`None`: the table is in the family within
/// [`Geometry::tol`], and is its own nominal table).
#[derive(Clone, Debug)]
pub struct Nominal<T: RealField + Copy, const N: usize> {
    /// The nominal axes (the real ones for an exact family).
    pub geometry: Geometry<T, N>,
    /// The family's plan on them.
    pub plan: Plan<T>,
    /// The deviation of the real table, for a calibrated one.
    pub deviation: Option<Deviation>,
}

fn to_f64<T: RealField + Copy>(x: T) -> f64 {
    nalgebra::try_convert::<T, f64>(x).unwrap_or(f64::NAN)
}

/// The point nearest the lines (c_i, h_i) in the least-squares sense:
/// w = (Σ P_i)⁻¹ Σ P_i c_i with P_i = I − h_i h_iᵀ; `None` when they are all parallel.
fn nearest_point<T: RealField + Copy>(lines: &[(Vector3<T>, Vector3<T>)]) -> Option<Vector3<T>> {
    let (mut a, mut b) = (Matrix3::zeros(), Vector3::zeros());
    for (c, h) in lines {
        let p = Matrix3::identity() - h * h.transpose();
        a += p;
        b += p * c;
    }
    a.try_inverse().map(|a| a * b)
}

impl<T: RealField + Copy, const N: usize> Geometry<T, N> {
    /// The nominal table: `self` with its plan when it is in a family (exactly, as
    /// [`Geometry::classify`]), else, when it is near one (every relation within the
    /// calibration bounds), the nearest axes in that family (see the module docs).
    ///
    /// # Errors
    /// The [`ClosedFormIkError`] of the condition that fails beyond the calibration
    /// bounds (for a 6-joint arm in neither family, the nearer family's).
    pub fn nominal(&self) -> Result<Nominal<T, N>, ClosedFormIkError> {
        if let Ok(plan) = self.classify() {
            return Ok(Nominal { geometry: self.clone(), plan, deviation: None });
        }
        let bounds = Bounds { angle: nalgebra::convert(CALIBRATION_ANGLE), length: self.scale * nalgebra::convert(CALIBRATION_LENGTH) };
        let near = self.classify_within(&bounds)?;
        let mut snap = Snap { g: self.clone(), deviation: Deviation::default() };
        snap.plan(&near);
        let plan = snap.g.classify()?;
        Ok(Nominal { geometry: snap.g, plan, deviation: Some(snap.deviation) })
    }
}

/// The axes being snapped, and the largest turn and move so far.
struct Snap<T: RealField + Copy, const N: usize> {
    g: Geometry<T, N>,
    deviation: Deviation,
}

impl<T: RealField + Copy, const N: usize> Snap<T, N> {
    /// Snaps the relations of `plan` (classified within the calibration bounds).
    fn plan(&mut self, plan: &Plan<T>) {
        match *plan {
            Plan::Planar { h, .. } => (0..N).for_each(|i| self.parallel(i, &h)),
            Plan::Wrist { shoulder, .. } => {
                match shoulder {
                    Shoulder::Meet(_) => self.meet(&[0, 1]),
                    Shoulder::Parallel => {
                        let h = self.g.h[1];
                        self.parallel(2, &h);
                    }
                }
                self.meet(&[3, 4, 5]);
            }
            Plan::Parallel { .. } => {
                let h = self.g.h[1];
                (2..4).for_each(|i| self.parallel(i, &h));
                self.meet(&[4, 5]);
            }
            Plan::PanPitchRoll { through_axis_1, .. } => {
                let h = self.g.h[1];
                (2..4).for_each(|i| self.parallel(i, &h));
                self.normal(4, &h);
                if through_axis_1 {
                    // w, the tool point's foot on the snapped axis 5, into axis 1's plane.
                    let (c5, h5) = (self.g.c[4], self.g.h[4]);
                    let p0: Vector3<T> = self.g.m.fixed_view::<3, 1>(0, 3).into_owned();
                    let w = c5 + h5 * h5.dot(&(p0 - c5));
                    self.normal(0, &h);
                    self.shift(0, &(h * h.dot(&(w - self.g.c[0]))));
                }
            }
        }
    }

    /// Axis i turned onto the direction ±h (the sign of h_i · h).
    fn parallel(&mut self, i: usize, h: &Vector3<T>) {
        let hi = self.g.h[i];
        let along = if hi.dot(h) < T::zero() { -*h } else { *h };
        self.turn(i, along);
    }

    /// Axis i turned normal to h: (h_i − (h_i · h) h) / |…|.
    fn normal(&mut self, i: usize, h: &Vector3<T>) {
        let hi = self.g.h[i];
        if let Some(n) = (hi - h * hi.dot(h)).try_normalize(T::zero()) {
            self.turn(i, n);
        }
    }

    /// Axis i along the unit vector `to`, the angle recorded.
    fn turn(&mut self, i: usize, to: Vector3<T>) {
        let angle = to_f64(self.g.h[i].cross(&to).norm().min(T::one()).asin());
        self.deviation.angle = self.deviation.angle.max(angle);
        self.g.h[i] = to;
    }

    /// Axis i moved by `by`, the distance recorded.
    fn shift(&mut self, i: usize, by: &Vector3<T>) {
        self.deviation.length = self.deviation.length.max(to_f64(by.norm()));
        self.g.c[i] += by;
    }

    /// The axes `axes` moved through the point nearest all of them.
    fn meet(&mut self, axes: &[usize]) {
        let mut lines = heapless::Vec::<(Vector3<T>, Vector3<T>), 3>::new();
        for &i in axes {
            let _ = lines.push((self.g.c[i], self.g.h[i]));
        }
        let Some(w) = nearest_point(&lines) else { return };
        for &i in axes {
            let v = w - self.g.c[i];
            let off = v - self.g.h[i] * self.g.h[i].dot(&v);
            self.shift(i, &off);
        }
    }
}
