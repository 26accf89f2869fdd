//! [`IkSolutions`]: the fixed-capacity list of joint solutions both closed-form solvers
//! return (at most [`MAX_SOLUTIONS`], no heap), merged 2π-aware by the joint distance,
//! and [`wrap_angle`], the wrap of a revolute angle into (−π, π] that distance uses.

use core::ops::Deref;

use nalgebra::{RealField, SVector};

use crate::model::table::JointKind;

/// The largest number of solutions an [`IkSolutions`] holds.
pub const MAX_SOLUTIONS: usize = 16;

/// The raw candidates of a solver, before checking.
pub(crate) type Candidates<T, const N: usize> = heapless::Vec<SVector<T, N>, MAX_SOLUTIONS>;

/// The wrap of an angle into (−π, π]: θ − 2π round(θ / 2π), then + 2π at −π; within
/// 3π of 0 (a difference of two wrapped angles) by one step of ±2π, without the
/// rounding's library call on targets without SSE4.1.
#[inline]
#[must_use]
pub fn wrap_angle<T: RealField + Copy>(theta: T) -> T {
    let (pi, two_pi) = (T::pi(), T::two_pi());
    if theta > -pi && theta <= pi {
        return theta;
    }
    if theta > pi && theta <= pi * nalgebra::convert(3.0) {
        return theta - two_pi;
    }
    if theta <= -pi && theta > -pi * nalgebra::convert(3.0) {
        return theta + two_pi;
    }
    let w = theta - two_pi * (theta / two_pi).round();
    if w <= -T::pi() {
        w + two_pi
    } else if w > T::pi() {
        w - two_pi
    } else {
        w
    }
}

/// A fixed-capacity list of joint solutions (at most [`MAX_SOLUTIONS`] = 16, no heap)
/// that derefs to `[SVector<T, N>]`. [`IkSolutions::push`] merges a solution within a
/// tolerance of one already there, by the joint distance [`IkSolutions::distance`].
#[derive(Clone, Debug, PartialEq)]
pub struct IkSolutions<T: RealField + Copy, const N: usize> {
    pub(super) items: [SVector<T, N>; MAX_SOLUTIONS],
    pub(super) len: usize,
    kinds: [JointKind; N],
}

impl<T: RealField + Copy, const N: usize> Default for IkSolutions<T, N> {
    fn default() -> Self {
        Self::new([JointKind::Revolute; N])
    }
}

impl<T: RealField + Copy, const N: usize> Deref for IkSolutions<T, N> {
    type Target = [SVector<T, N>];
    fn deref(&self) -> &[SVector<T, N>] {
        &self.items[..self.len]
    }
}

impl<'a, T: RealField + Copy, const N: usize> IntoIterator for &'a IkSolutions<T, N> {
    type Item = &'a SVector<T, N>;
    type IntoIter = core::slice::Iter<'a, SVector<T, N>>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl<T: RealField + Copy, const N: usize> IkSolutions<T, N> {
    /// An empty list for joints of these types (revolute differences are 2π-aware).
    #[must_use]
    pub fn new(kinds: [JointKind; N]) -> Self {
        Self { items: [SVector::zeros(); MAX_SOLUTIONS], len: 0, kinds }
    }

    /// The joint types, revolute or prismatic.
    #[must_use]
    pub fn kinds(&self) -> &[JointKind; N] {
        &self.kinds
    }

    /// The joint distance max_i |Δq_i|, Δq_i = wrap(a_i − b_i) into (−π, π] for a
    /// revolute joint, a_i − b_i for a prismatic one.
    #[must_use]
    pub fn distance(&self, a: &SVector<T, N>, b: &SVector<T, N>) -> T {
        let mut d = T::zero();
        for i in 0..N {
            let x = a[i] - b[i];
            let x = if self.kinds[i] == JointKind::Revolute { wrap_angle(x) } else { x };
            d = d.max(x.abs());
        }
        d
    }

    /// Adds `q` unless a solution within `tolerance` ([`IkSolutions::distance`]) is
    /// there already or the list is full; whether it was added.
    pub fn push(&mut self, q: SVector<T, N>, tolerance: T) -> bool {
        // Joint by joint, stopping at the first that differs (most pairs differ in one).
        let close = |s: &SVector<T, N>| {
            (0..N).all(|i| {
                let x = s[i] - q[i];
                let x = if self.kinds[i] == JointKind::Revolute { wrap_angle(x) } else { x };
                x.abs() <= tolerance
            })
        };
        if self.len >= MAX_SOLUTIONS || self.iter().any(close) {
            return false;
        }
        self.items[self.len] = q;
        self.len += 1;
        true
    }

    /// The solution nearest to `q_ref` by the 2π-aware joint distance (Euclidean norm of
    /// the wrapped differences), as stored (so possibly a turn away from `q_ref`:
    /// [`IkSolutions::nearest_within`] returns the representative within the limits
    /// nearest it); `None` for an empty list.
    #[must_use]
    pub fn nearest(&self, q_ref: &SVector<T, N>) -> Option<SVector<T, N>> {
        let dist = |s: &SVector<T, N>| {
            let mut sum = T::zero();
            for i in 0..N {
                let x = s[i] - q_ref[i];
                let x = if self.kinds[i] == JointKind::Revolute { wrap_angle(x) } else { x };
                sum += x * x;
            }
            sum
        };
        let mut best: Option<(T, SVector<T, N>)> = None;
        for s in self.iter() {
            let d = dist(s);
            if best.as_ref().map_or(true, |(b, _)| d < *b) {
                best = Some((d, *s));
            }
        }
        best.map(|(_, s)| s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_into_half_open_interval() {
        let pi = core::f64::consts::PI;
        assert_eq!(wrap_angle(-pi), pi);
        assert_eq!(wrap_angle(pi), pi);
        assert!((wrap_angle(3.0 * pi + 0.1) - (-pi + 0.1)).abs() < 1e-12);
        assert!((wrap_angle(-0.2f64) + 0.2).abs() < 1e-15);
    }

    /// The one-step path within 3π and the rounding beyond it agree, at the interval's
    /// ends too: every result in (−π, π], 2π k from the angle.
    #[test]
    fn wrap_by_one_step_and_by_rounding_agree() {
        let pi = core::f64::consts::PI;
        let next = |x: f64, up: bool| f64::from_bits(if (x > 0.0) == up { x.to_bits() + 1 } else { x.to_bits() - 1 });
        let angles = [pi, next(pi, true), 3.0 * pi, next(3.0 * pi, true), -pi, next(-pi, false), -3.0 * pi, next(-3.0 * pi, false), 2.0 * pi, -2.0 * pi, 7.5, -7.5, 100.0, -1e6];
        for x in angles {
            let w = wrap_angle(x);
            let turns = (x - w) / (2.0 * pi);
            assert!(w > -pi && w <= pi && (turns - turns.round()).abs() < 1e-9, "{x} wraps to {w}");
        }
        assert_eq!(wrap_angle(3.0 * pi), 3.0 * pi - 2.0 * pi);
        assert_eq!(wrap_angle(next(-pi, false)), next(-pi, false) + 2.0 * pi);
    }

    #[test]
    fn solutions_merge_two_pi_aware() {
        let mut s = IkSolutions::<f64, 2>::default();
        assert!(s.push(SVector::from([0.1, 3.0]), 1e-6));
        assert!(!s.push(SVector::from([0.1 + core::f64::consts::TAU, 3.0]), 1e-6));
        assert!(s.push(SVector::from([0.1, -3.0]), 1e-6));
        assert_eq!(s.len(), 2);
        let near = s.nearest(&SVector::from([0.0, -2.95])).unwrap();
        assert_eq!(near[1], -3.0);
    }
}
