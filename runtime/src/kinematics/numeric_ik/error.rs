//! [`IkError`]: why a numeric solve found no solution, with its best iterate, and
//! [`OutOfReach`], a target farther than the arm reaches.

use core::fmt;

use nalgebra::RealField;

use super::options::IkSolution;

/// Why [`Kinematics::ik`](crate::Kinematics::ik) found no solution. Where the solver ran,
/// `best` is the iterate with the smallest task error (within the joint limits), and
/// `steps` counts every step run, from every start; `best.iterations` is the step at
/// which `best` was reached.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum IkError<T: RealField + Copy, const N: usize> {
    /// The target has a NaN or infinite entry, or, for a task with orientation, a
    /// rotation block that is not a rotation.
    InvalidTarget,
    /// The start q0 has a NaN or infinite entry.
    InvalidStart,
    /// [`IkMethod::Newton`](super::IkMethod::Newton) was asked for, but the task has `rows` components, not N.
    NotSquare {
        /// The task dimension m.
        rows: usize,
    },
    /// [`IkMethod::Newton`](super::IkMethod::Newton) met a singular J.
    #[non_exhaustive]
    Singular {
        /// The best iterate.
        best: IkSolution<T, N>,
        /// The steps run.
        steps: usize,
    },
    /// The target is out of reach within the joint limits: either it lies farther from
    /// the base than the arm reaches ([`Kinematics::reach`](crate::Kinematics::reach);
    /// then no step is run, `out_of_reach` says how far, and `best` is the start), or no
    /// step reduces the error any more and it is above the tolerance (or this is a local
    /// minimum of ‖S e‖, or the tolerance is below what rounding allows).
    #[non_exhaustive]
    Unreachable {
        /// The best iterate.
        best: IkSolution<T, N>,
        /// The steps run.
        steps: usize,
        /// Where the target is beyond the reach of the arm, by how much.
        out_of_reach: Option<OutOfReach<T>>,
    },
    /// `max_iterations` steps (from each start) did not reach the tolerance.
    #[non_exhaustive]
    NotConverged {
        /// The best iterate.
        best: IkSolution<T, N>,
        /// The steps run.
        steps: usize,
    },
}

/// A target beyond the reach of the arm: the selected components of p_target − c
/// (the position rows of the task) have the length `distance` > `reach` + tolerance,
/// where every tool point lies within `reach` of c (see
/// [`Kinematics::reach`](crate::Kinematics::reach)), so ‖S e(q)‖ ≥ distance − reach
/// for every q.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutOfReach<T> {
    /// ‖S_p (p_target − c)‖, m.
    pub distance: T,
    /// R, the most the tool point is from c, m.
    pub reach: T,
}

impl<T: RealField + Copy, const N: usize> IkError<T, N> {
    /// The best iterate, where the solver ran.
    #[must_use]
    pub fn best(&self) -> Option<&IkSolution<T, N>> {
        match self {
            Self::Singular { best, .. } | Self::Unreachable { best, .. } | Self::NotConverged { best, .. } => {
                Some(best)
            }
            Self::InvalidTarget | Self::InvalidStart | Self::NotSquare { .. } => None,
        }
    }

    /// The steps run, from every start, where the solver ran.
    #[must_use]
    pub fn steps(&self) -> Option<usize> {
        match self {
            Self::Singular { steps, .. } | Self::Unreachable { steps, .. } | Self::NotConverged { steps, .. } => {
                Some(*steps)
            }
            Self::InvalidTarget | Self::InvalidStart | Self::NotSquare { .. } => None,
        }
    }

    /// This error with `total` as its steps run.
    pub(super) fn with_steps(mut self, total: usize) -> Self {
        if let Self::Singular { steps, .. } | Self::Unreachable { steps, .. } | Self::NotConverged { steps, .. } =
            &mut self
        {
            *steps = total;
        }
        self
    }
}

impl<T: RealField + Copy, const N: usize> fmt::Display for IkError<T, N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidTarget => {
                write!(f, "the target pose is not finite or not a rigid transform")
            }
            Self::InvalidStart => write!(f, "the start joint vector is not finite"),
            Self::NotSquare { rows } => {
                write!(f, "newton's method needs a square task; the task has {rows} components for {N} joints")
            }
            Self::Singular { best, steps } => write!(
                f,
                "the jacobian is singular after {steps} steps (smallest task error {}, at step {})",
                best.error, best.iterations
            ),
            Self::Unreachable { out_of_reach: Some(far), .. } => write!(
                f,
                "the target is out of reach: {} m from the base, and the arm reaches {} m at most",
                far.distance, far.reach
            ),
            Self::Unreachable { best, steps, out_of_reach: None } => write!(
                f,
                "the target is out of reach: no step reduces the task error after {steps} steps (smallest {}, at step {})",
                best.error, best.iterations
            ),
            Self::NotConverged { best, steps } => write!(
                f,
                "not converged in {steps} steps (smallest task error {}, at step {})",
                best.error, best.iterations
            ),
        }
    }
}

#[cfg(feature = "std")]
impl<T: RealField + Copy, const N: usize> std::error::Error for IkError<T, N> {}
