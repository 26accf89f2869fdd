//! The closed-form IK's tolerances, stated once. The runtime twin and the generated
//! solver use the same: the emitted `ik_all` calls [`subproblem`] and [`on_axis`], and
//! the generator's self-check evaluates its candidates with them, so a generated and a
//! runtime solution differ by rounding only. In multiples of ε, the type's machine
//! epsilon (2.2e-16 in f64, 1.2e-7 in f32); lengths relative to the arm's size.
//!
//! | tolerance | value | where |
//! |---|---|---|
//! | [`classification`] | max(1e-10, 100 ε) | axes parallel, meeting, normal at q = 0 |
//! | [`subproblem`] | 1000 ε | a square root's argument ≥ −tol, a vector on an axis |
//! | [`on_axis`] | min(1000 ε, 1e-6) | a point on an axis: its angle free, 0 taken |
//! | [`rigid`] | √ε | a target's rotation orthonormal |
//! | [`reproduces`] | min(1e4 ε, 1e-5) | a solution reproduces the target's task |
//! | [`merged`] | 10 √ε | two solutions are one (per joint, 2π-aware) |
//! | [`coaxial`] | 100 ε | two joints' columns of J equal: one line |
//! | [`limit_slack`] | 100 ε (1 + \|x\|) | a solution a rounding past its limit x is within |

use nalgebra::RealField;

fn times<T: RealField + Copy>(k: f64, x: T) -> T {
    nalgebra::convert::<f64, T>(k) * x
}

/// The relative tolerance of the classification at q = 0: max(1e-10, 100 ε) (a
/// calibrated wrist that misses by 1e-7 of the arm's size is not spherical, but near
/// its family: `Geometry::nominal`).
#[must_use]
pub fn classification<T: RealField + Copy>() -> T {
    nalgebra::convert::<f64, T>(1e-10).max(times(100.0, T::default_epsilon()))
}

/// The subproblems' tolerance: 1000 ε. A square root's argument down to −1000 ε (times
/// its scale) is a double root, not none; a vector within it of an axis has no angle.
#[must_use]
pub fn subproblem<T: RealField + Copy>() -> T {
    times(1e3, T::default_epsilon())
}

/// A point on an axis, whose angle about it is then free (0 is taken): within
/// min(`eps`, 1e-6) of the axis. Taking the angle as 0 leaves an error up to this in
/// the candidate, which the acceptance's polish removes: in f64 this is `eps`
/// (1000 ε = 2.2e-13), in f32 1e-6 rather than 1000 ε = 1.2e-4.
#[must_use]
pub fn on_axis<T: RealField + Copy>(eps: T) -> T {
    eps.min(nalgebra::convert(1e-6))
}

/// A target is a rigid transform when RᵀR = I and det R = 1 within √ε.
#[must_use]
pub fn rigid<T: RealField + Copy>() -> T {
    T::default_epsilon().sqrt()
}

/// What a solution reproduces the target's task to: min(1e4 ε, 1e-5) (2.2e-12 in f64,
/// 1e-5 in f32), positions relative to the arm's size.
#[must_use]
pub fn reproduces<T: RealField + Copy>() -> T {
    times(1e4, T::default_epsilon()).min(nalgebra::convert(1e-5))
}

/// Two solutions closer than 10 √ε in every joint (revolute differences wrapped) are
/// one; a joint within it of 0 may be the free angle a solver took.
#[must_use]
pub fn merged<T: RealField + Copy>() -> T {
    times(10.0, T::default_epsilon().sqrt())
}

/// Two revolute joints whose columns of J(q) agree within 100 ε (relative) turn about
/// one line.
#[must_use]
pub fn coaxial<T: RealField + Copy>() -> T {
    times(100.0, T::default_epsilon())
}

/// The slack of a joint limit x: 100 ε (1 + |x|).
#[must_use]
pub fn limit_slack<T: RealField + Copy>(x: T) -> T {
    times(100.0, T::default_epsilon()) * (T::one() + x.abs())
}
