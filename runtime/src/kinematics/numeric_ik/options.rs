//! What a numeric solve is asked for ([`IkOptions`], with the step, [`IkMethod`]) and
//! what it returns ([`IkSolution`]).

use nalgebra::{RealField, SVector};

use crate::kinematics::task::Task;

/// Which step the solver takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum IkMethod {
    /// Newton where the task is square and the step reduces the error; otherwise a
    /// damped least-squares step.
    #[default]
    Auto,
    /// The lecture's iteration q_{k+1} = q_k + J⁻¹(q_k) e(q_k), every step taken; needs
    /// a square task (m = N).
    Newton,
    /// Damped least squares with Levenberg–Marquardt step acceptance: a step is taken
    /// only if it reduces ‖S e‖, then λ ← λ/3; otherwise λ ← 4λ and the step is retried.
    ///
    /// Both this and `Auto` keep a watchdog: after 6 steps without ‖S e‖ halving, or
    /// where no damped step reduces it, they take Gauss–Newton steps unconditionally
    /// (8, then 16, 32, … of them) until one halves the error of the point where the
    /// trial began, or else go back to that point.
    DampedLeastSquares,
}

/// Options of [`Kinematics::ik`](crate::Kinematics::ik).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions<T> {
    /// The controlled components of the pose error (default: all six).
    pub task: Task,
    /// The step (default [`IkMethod::Auto`]).
    pub method: IkMethod,
    /// Converged when ‖S e‖ ≤ tolerance (metres and radians in one norm); default
    /// ε^(2/3) of `T`: 3.7e-11 for f64, 2.4e-5 for f32.
    pub tolerance: T,
    /// The most steps from each start (default 100).
    pub max_iterations: usize,
    /// The initial damping λ of damped least squares (default 1e-3, in the units of J);
    /// it adapts from there.
    pub damping: T,
    /// Further starts tried after a failure from q0 (default 0): deterministic
    /// pseudo-random points within the limits, each with `max_iterations` steps; the
    /// first that converges is returned, else the failure closest to the target.
    pub restarts: usize,
}

impl<T: RealField + Copy> Default for IkOptions<T> {
    fn default() -> Self {
        let eps = T::default_epsilon();
        Self {
            task: Task::full(),
            method: IkMethod::Auto,
            tolerance: (eps * eps).cbrt(),
            max_iterations: 100,
            damping: nalgebra::convert(1e-3),
            restarts: 0,
        }
    }
}

impl<T: RealField + Copy> IkOptions<T> {
    /// The default options for `task`.
    #[must_use]
    pub fn for_task(task: Task) -> Self {
        Self { task, ..Self::default() }
    }
}

/// A joint vector found by [`Kinematics::ik`](crate::Kinematics::ik) and how well it
/// meets the target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolution<T: RealField + Copy, const N: usize> {
    /// The joint values, within the joint limits.
    pub q: SVector<T, N>,
    /// ‖S e(q)‖, the norm of the task error.
    pub error: T,
    /// The steps taken to reach q, counting those from earlier starts.
    pub iterations: usize,
}
