//! An iterate of the solver ([`Point`]), when one is progress ([`reduces`]), and why a
//! step could not be taken ([`Failure`]).

use nalgebra::{RealField, SVector, Vector6};

use super::error::IkError;
use super::options::IkSolution;

/// Why a step could not be taken.
pub(super) enum Failure {
    Singular,
    Unreachable,
}

impl Failure {
    /// The error with the best iterate; its steps are set where the solve ends.
    pub(super) fn with<T: RealField + Copy, const N: usize>(self, best: IkSolution<T, N>) -> IkError<T, N> {
        match self {
            Self::Singular => IkError::Singular { best, steps: 0 },
            Self::Unreachable => IkError::Unreachable { best, steps: 0, out_of_reach: None },
        }
    }
}

/// An iterate: q, its task error e = S e(q), f = ‖e‖, and the step that reached it.
#[derive(Clone, Copy)]
pub(super) struct Point<T: RealField + Copy, const N: usize> {
    pub(super) q: SVector<T, N>,
    pub(super) e: Vector6<T>,
    pub(super) f: T,
    pub(super) iteration: usize,
}

impl<T: RealField + Copy, const N: usize> Point<T, N> {
    pub(super) fn solution(&self) -> IkSolution<T, N> {
        IkSolution { q: self.q, error: self.f, iterations: self.iteration }
    }
}

/// Sufficient decrease: f_new < (1 − √ε) f, so rounding noise is not progress.
pub(super) fn reduces<T: RealField + Copy, const N: usize>(p: &Point<T, N>, current: &Point<T, N>) -> bool {
    p.f < current.f * (T::one() - T::default_epsilon().sqrt())
}

pub(super) fn is_finite<T: RealField + Copy, const N: usize>(q: &SVector<T, N>) -> bool {
    q.iter().all(|x| x.is_finite())
}
