//! Numeric inverse kinematics: a q within the joint limits with S e(q) ≈ 0, e the pose
//! error of K(q) with respect to a target pose ([`pose_error`]) and S the selection of a
//! [`Task`].
//!
//! Two steps, both from the first-order model e(q + δq) ≈ e(q) − J δq (J = S J(q), e = S e):
//!
//! - Newton (the lecture): δq = J⁻¹ e, for a square task (m = N);
//! - damped least squares (Levenberg–Marquardt): δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e
//!   = (Jᵀ J + λ² I)⁻¹ Jᵀ e, for any m; λ > 0 keeps the step bounded near a
//!   singularity, and λ → 0 gives the Gauss–Newton (pseudo-inverse) step.
//!
//! Each step is projected onto the joint limits (q_i clamped to [lower, upper], after a
//! revolute joint is turned by ∓2π where that brings it within them), so every iterate,
//! and every q returned, is within the limits.
//!
//! Near a singular solution the damped steps crawl along a narrow valley of ‖S e‖; a
//! watchdog then tries undamped (Gauss–Newton) steps whatever they do to the error, and
//! goes back if they do not halve it (see [`IkMethod`]). A local minimum of ‖S e‖ (a
//! singular one, or one made by the joint limits) is left by
//! [`restarts`](IkOptions::restarts) from other starts.

use core::fmt;

use nalgebra::{Matrix4, Matrix6, RealField, SMatrix, SVector, Vector3, Vector6};

use crate::model::sample::SplitMix64;
use crate::kinematics::task::{is_valid_target, pose_error, Task};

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
    /// [`IkMethod::Newton`] was asked for, but the task has `rows` components, not N.
    NotSquare {
        /// The task dimension m.
        rows: usize,
    },
    /// [`IkMethod::Newton`] met a singular J.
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
    fn with_steps(mut self, total: usize) -> Self {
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

/// Solves K(q) = `target` in the components of `options.task`, starting from `q0`, for
/// the chain given by `fk`: q ↦ K(q), `jacobian`: q ↦ J(q) = [J_v; J_ω] (6×N, in the frame
/// of K) and the joint `limits` (see the [module docs](self)); [`solve_within`] without a
/// reach.
///
/// # Errors
/// [`IkError::InvalidTarget`], [`IkError::InvalidStart`], [`IkError::NotSquare`] before
/// any step; [`IkError::Singular`], [`IkError::Unreachable`], [`IkError::NotConverged`]
/// with the best iterate when the tolerance is not met within the joint limits.
pub fn solve<T, K, J, const N: usize>(
    fk: K,
    jacobian: J,
    limits: [Option<[T; 2]>; N],
    target: &Matrix4<T>,
    q0: &SVector<T, N>,
    options: &IkOptions<T>,
) -> Result<IkSolution<T, N>, IkError<T, N>>
where
    T: RealField + Copy,
    K: Fn(&SVector<T, N>) -> Matrix4<T>,
    J: Fn(&SVector<T, N>) -> SMatrix<T, 6, N>,
{
    solve_within(None, fk, jacobian, limits, target, q0, options)
}

/// [`solve`] for a chain whose tool point stays within `reach` = (c, R),
/// ‖p(q) − c‖ ≤ R: a target whose selected position components are farther than
/// R + tolerance from c is [`IkError::Unreachable`] at once, with
/// [`OutOfReach`] and the start as `best`; what
/// [`Kinematics::ik`](crate::Kinematics::ik) calls, with
/// [`Kinematics::reach`](crate::Kinematics::reach).
///
/// ```
/// use denavit_runtime::{Convention, DhChain, DhTable, IkError, IkOptions, Joint, Kinematics, Task};
/// use denavit_runtime::nalgebra::{Matrix4, Vector2, Vector3};
///
/// let table = DhTable::new("2R", Convention::Standard)
///     .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 0.8, 0.0)])?;
/// let arm = DhChain::<f64, 2>::from_table(&table)?;
/// let far = Matrix4::new_translation(&Vector3::new(2.0, 1.0, 0.0));   // √5 m > 1.8 m
/// let e = arm.ik(&far, &Vector2::new(0.3, 0.4), &IkOptions::for_task(Task::X | Task::Y)).unwrap_err();
/// assert!(matches!(e, IkError::Unreachable { steps: 0, out_of_reach: Some(_), .. }));
/// assert_eq!(e.to_string(), format!("the target is out of reach: {} m from the base, and the arm reaches 1.8 m at most", 5f64.sqrt()));
/// # Ok::<(), denavit_runtime::TableError>(())
/// ```
///
/// # Errors
/// As [`solve`].
pub fn solve_within<T, K, J, const N: usize>(
    reach: Option<(Vector3<T>, T)>,
    fk: K,
    jacobian: J,
    limits: [Option<[T; 2]>; N],
    target: &Matrix4<T>,
    q0: &SVector<T, N>,
    options: &IkOptions<T>,
) -> Result<IkSolution<T, N>, IkError<T, N>>
where
    T: RealField + Copy,
    K: Fn(&SVector<T, N>) -> Matrix4<T>,
    J: Fn(&SVector<T, N>) -> SMatrix<T, 6, N>,
{
    let task = options.task;
    if !is_valid_target(target, task) {
        return Err(IkError::InvalidTarget);
    }
    if !is_finite(q0) {
        return Err(IkError::InvalidStart);
    }
    if options.method == IkMethod::Newton && task.dim() != N {
        return Err(IkError::NotSquare { rows: task.dim() });
    }
    let problem = Problem::new(fk, jacobian, limits, target, task, q0);
    if let Some(far) = reach.and_then(|(c, r)| out_of_reach(target, task, &c, r, options.tolerance)) {
        let best = problem.point(problem.clamp(q0), 0).solution();
        return Err(IkError::Unreachable { best, steps: 0, out_of_reach: Some(far) });
    }
    let mut steps = 0;
    let mut result = problem.descend(problem.clamp(q0), &mut steps, options);
    let mut rng = SplitMix64::new(RESTART_SEED);
    for _ in 0..options.restarts {
        let Err(failed) = result else { break };
        let start = restart(&mut rng, q0, &problem.limits);
        result = problem.descend(problem.clamp(&start), &mut steps, options).map_err(|e| closer(e, failed));
    }
    result.map_err(|e| e.with_steps(steps))
}

/// The target's distance from `c` in the position rows of `task`, if it exceeds the
/// reach `r` by more than `tolerance` (and rounding, √ε (r + distance)): then
/// ‖S e(q)‖ ≥ distance − r > tolerance for every q.
fn out_of_reach<T: RealField + Copy>(
    target: &Matrix4<T>,
    task: Task,
    c: &Vector3<T>,
    r: T,
    tolerance: T,
) -> Option<OutOfReach<T>> {
    let d = Vector3::from_fn(|k, _| if task.selects(k) { target[(k, 3)] - c[k] } else { T::zero() });
    let distance = d.norm();
    let slack = T::default_epsilon().sqrt() * (r + distance);
    let beyond = r.is_finite() && distance > r + tolerance.max(T::zero()) + slack;
    beyond.then_some(OutOfReach { distance, reach: r })
}

/// Of two failures, the one whose best iterate has the smaller error.
fn closer<T: RealField + Copy, const N: usize>(a: IkError<T, N>, b: IkError<T, N>) -> IkError<T, N> {
    match (a.best(), b.best()) {
        (Some(x), Some(y)) if y.error < x.error => b,
        _ => a,
    }
}

/// The seed of the restart points of [`IkOptions::restarts`].
const RESTART_SEED: u64 = 0x9E37_79B9_7F4A_7C15;

/// The next restart point of [`IkOptions::restarts`]: q_i = lower_i + (upper_i − lower_i) u,
/// or q0_i + π (2u − 1) where unlimited, u uniform in [0, 1) from `rng`, a fixed
/// [`SplitMix64`] sequence, so that every solve is reproducible.
fn restart<T: RealField + Copy, const N: usize>(
    rng: &mut SplitMix64,
    q0: &SVector<T, N>,
    limits: &[Option<[T; 2]>; N],
) -> SVector<T, N> {
    SVector::from_fn(|i, _| {
        let u: T = nalgebra::convert(rng.next_f64());
        match limits[i] {
            Some([lo, hi]) => lo + (hi - lo) * u,
            None => q0[i] + T::pi() * (u + u - T::one()),
        }
    })
}

/// Why a step could not be taken.
enum Failure {
    Singular,
    Unreachable,
}

impl Failure {
    /// The error with the best iterate; its steps are set where the solve ends.
    fn with<T: RealField + Copy, const N: usize>(self, best: IkSolution<T, N>) -> IkError<T, N> {
        match self {
            Self::Singular => IkError::Singular { best, steps: 0 },
            Self::Unreachable => IkError::Unreachable { best, steps: 0, out_of_reach: None },
        }
    }
}

/// An iterate: q, its task error e = S e(q), f = ‖e‖, and the step that reached it.
#[derive(Clone, Copy)]
struct Point<T: RealField + Copy, const N: usize> {
    q: SVector<T, N>,
    e: Vector6<T>,
    f: T,
    iteration: usize,
}

impl<T: RealField + Copy, const N: usize> Point<T, N> {
    fn solution(&self) -> IkSolution<T, N> {
        IkSolution { q: self.q, error: self.f, iterations: self.iteration }
    }
}

/// Sufficient decrease: f_new < (1 − √ε) f, so rounding noise is not progress.
fn reduces<T: RealField + Copy, const N: usize>(p: &Point<T, N>, current: &Point<T, N>) -> bool {
    p.f < current.f * (T::one() - T::default_epsilon().sqrt())
}

fn is_finite<T: RealField + Copy, const N: usize>(q: &SVector<T, N>) -> bool {
    q.iter().all(|x| x.is_finite())
}

/// Steps without the error halving after which [`IkMethod::Auto`] and
/// [`IkMethod::DampedLeastSquares`] try Gauss–Newton steps whatever they do to the error.
const STALL_STEPS: usize = 6;

/// The Gauss–Newton steps of the first such trial; each failed trial doubles it.
const TRIAL_STEPS: usize = 8;

/// The watchdog of the damped methods, a non-monotone strategy: near a singular
/// solution the damped steps crawl along a valley of ‖S e‖ that the undamped Newton
/// iteration crosses. After [`STALL_STEPS`] steps without the error halving (or where no
/// damped step reduces it), Gauss–Newton steps are taken unconditionally until one
/// halves the error; if none does within the trial, the iterate and λ go back to where
/// the trial began and the damped steps go on.
struct Watchdog<T: RealField + Copy, const N: usize> {
    /// The error when it last halved, or where the trial began.
    anchor: T,
    /// Steps since then.
    since: usize,
    /// Steps left in the trial, 0 outside one.
    trial: usize,
    /// Trials that failed.
    failed: usize,
    /// Whether a trial may start: not at the point a failed one went back to.
    armed: bool,
    /// The iterate and λ where the trial began.
    stall: Option<(Point<T, N>, T)>,
}

impl<T: RealField + Copy, const N: usize> Watchdog<T, N> {
    fn new(start: &Point<T, N>) -> Self {
        Self { anchor: start.f, since: 0, trial: 0, failed: 0, armed: true, stall: None }
    }

    fn trying(&self) -> bool {
        self.trial > 0
    }

    /// Starts a trial at `at` unless it is where the last one went back to; whether it did.
    fn start(&mut self, at: &Point<T, N>, lambda: T) -> bool {
        if self.armed {
            self.trial = TRIAL_STEPS << self.failed.min(8);
            self.anchor = at.f;
            self.since = 0;
            self.stall = Some((*at, lambda));
        }
        self.armed
    }

    /// The iterate to go on from after the step to `next`: `next`, or the start of a
    /// failed trial (then with `lambda` restored).
    fn watch(&mut self, next: Point<T, N>, lambda: &mut T) -> Point<T, N> {
        let half: T = nalgebra::convert(0.5);
        if next.f <= self.anchor * half {
            *self = Self { failed: self.failed, ..Self::new(&next) };
            return next;
        }
        self.since += 1;
        match (self.trial, self.stall.take()) {
            (1, Some((p, l))) => {
                *self = Self { failed: self.failed + 1, armed: false, ..Self::new(&p) };
                *lambda = l;
                Point { iteration: next.iteration, ..p }
            }
            (0, _) => {
                self.armed = true;
                if self.since >= STALL_STEPS {
                    self.start(&next, *lambda);
                }
                next
            }
            (_, stall) => {
                self.trial -= 1;
                self.stall = stall;
                next
            }
        }
    }
}

/// The fixed data of one solve.
struct Problem<'a, T: RealField + Copy, K, J, const N: usize> {
    /// q ↦ K(q).
    fk: K,
    /// q ↦ J(q).
    jacobian: J,
    target: &'a Matrix4<T>,
    task: Task,
    limits: [Option<[T; 2]>; N],
    /// Which joints are revolute: those whose column of J_ω is a unit axis z_i, not 0.
    revolute: [bool; N],
}

impl<'a, T, K, J, const N: usize> Problem<'a, T, K, J, N>
where
    T: RealField + Copy,
    K: Fn(&SVector<T, N>) -> Matrix4<T>,
    J: Fn(&SVector<T, N>) -> SMatrix<T, 6, N>,
{
    fn new(
        fk: K,
        jacobian: J,
        limits: [Option<[T; 2]>; N],
        target: &'a Matrix4<T>,
        task: Task,
        q0: &SVector<T, N>,
    ) -> Self {
        let j = jacobian(q0);
        let half: T = nalgebra::convert(0.5);
        let revolute = core::array::from_fn(|i| j.fixed_view::<3, 1>(3, i).norm() > half);
        Self { fk, jacobian, target, task, limits, revolute }
    }

    /// At most `options.max_iterations` steps from `start`, counted on in `steps`.
    fn descend(
        &self,
        start: SVector<T, N>,
        steps: &mut usize,
        options: &IkOptions<T>,
    ) -> Result<IkSolution<T, N>, IkError<T, N>> {
        let mut lambda = match options.damping.is_finite() {
            true => options.damping,
            false => IkOptions::<T>::default().damping,
        };
        let square = self.task.dim() == N;
        let mut current = self.point(start, *steps);
        let mut best = current;
        let mut watchdog = Watchdog::new(&current);
        for _ in 0..options.max_iterations {
            if current.f <= options.tolerance {
                return Ok(current.solution());
            }
            *steps += 1;
            let iteration = *steps;
            let j = self.task.select_rows(&(self.jacobian)(&current.q));
            let lm = |lambda: &mut T| self.levenberg_marquardt(&j, &current, lambda, iteration);
            let next = match options.method {
                IkMethod::Newton => self.newton(&j, &current, iteration).ok_or(Failure::Singular),
                _ if watchdog.trying() => {
                    self.gauss_newton(&j, &current, iteration).map_or_else(|| lm(&mut lambda), Ok)
                }
                IkMethod::Auto if square => match self.newton(&j, &current, iteration) {
                    Some(p) if reduces(&p, &current) => Ok(p),
                    _ => lm(&mut lambda),
                },
                IkMethod::Auto | IkMethod::DampedLeastSquares => lm(&mut lambda),
            };
            let next = match next {
                Err(Failure::Unreachable) if watchdog.start(&current, lambda) => Ok(Point { iteration, ..current }),
                other => other,
            };
            current = next.map_err(|why| why.with(best.solution()))?;
            if current.f < best.f {
                best = current;
            }
            if options.method != IkMethod::Newton {
                current = watchdog.watch(current, &mut lambda);
            }
        }
        match current.f <= options.tolerance {
            true => Ok(current.solution()),
            false => Err(IkError::NotConverged { best: best.solution(), steps: 0 }),
        }
    }

    fn point(&self, q: SVector<T, N>, iteration: usize) -> Point<T, N> {
        let e = self.task.select(&pose_error(self.target, &(self.fk)(&q)));
        Point { q, e, f: e.norm(), iteration }
    }

    /// The projection onto the joint limits: q_i clamped to [lower_i, upper_i], after
    /// turning a revolute joint by ∓2π where that brings it within them (the same pose).
    fn clamp(&self, q: &SVector<T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| self.project(i, q[i]))
    }

    fn project(&self, i: usize, x: T) -> T {
        let Some([lo, hi]) = self.limits[i] else { return x };
        let turn = T::two_pi();
        let x = match self.revolute[i] {
            true if x > hi && x - turn >= lo => x - turn,
            true if x < lo && x + turn <= hi => x + turn,
            _ => x,
        };
        match x {
            _ if x < lo => lo,
            _ if x > hi => hi,
            _ => x,
        }
    }

    /// The iterate after the step δq, projected onto the limits; `None` if δq is not finite.
    fn step(&self, current: &Point<T, N>, dq: SVector<T, N>, iteration: usize) -> Option<Point<T, N>> {
        is_finite(&dq).then(|| self.point(self.clamp(&(current.q + dq)), iteration))
    }

    /// The Newton step δq = J⁻¹ e on the m = N selected rows of J = S J(q); `None` when
    /// J is singular.
    fn newton(&self, j: &SMatrix<T, 6, N>, current: &Point<T, N>, iteration: usize) -> Option<Point<T, N>> {
        let mut j_square = SMatrix::<T, N, N>::zeros();
        let mut e = SVector::<T, N>::zeros();
        for (r, k) in (0..6).filter(|&k| self.task.selects(k)).take(N).enumerate() {
            j_square.set_row(r, &j.row(k));
            e[r] = current.e[k];
        }
        self.step(current, j_square.try_inverse()? * e, iteration)
    }

    /// The undamped step: Newton for a square task, else the damped step with the
    /// smallest λ = √ε (1 + ‖J‖) that keeps it computable (Gauss–Newton to rounding).
    fn gauss_newton(&self, j: &SMatrix<T, 6, N>, current: &Point<T, N>, iteration: usize) -> Option<Point<T, N>> {
        match self.task.dim() == N {
            true => self.newton(j, current, iteration),
            false => {
                let lambda = T::default_epsilon().sqrt() * (T::one() + j.norm());
                self.damped_least_squares(j, current, lambda, iteration)
            }
        }
    }

    /// The damped least-squares step δq = Jᵀ (J Jᵀ + λ² I + (I − S))⁻¹ e when m ≤ N (the
    /// I − S block keeps the unselected rows regular and does not change δq), and
    /// δq = (Jᵀ J + λ² I)⁻¹ Jᵀ e when m > N, both by Cholesky; `None` when the matrix is
    /// not numerically positive definite.
    fn damped_step(&self, j: &SMatrix<T, 6, N>, e: &Vector6<T>, lambda: T) -> Option<SVector<T, N>> {
        let l2 = lambda * lambda;
        if self.task.dim() <= N {
            let pad = Vector6::from_fn(|k, _| if self.task.selects(k) { l2 } else { T::one() });
            let a: Matrix6<T> = j * j.transpose() + Matrix6::from_diagonal(&pad);
            Some(j.tr_mul(&a.cholesky()?.solve(e)))
        } else {
            let a = j.tr_mul(j) + SMatrix::<T, N, N>::identity() * l2;
            Some(a.cholesky()?.solve(&j.tr_mul(e)))
        }
    }

    /// The damped step with the joints held that sit at a limit and would be pushed
    /// past it (their columns of J zeroed, so their δq_i = 0), so that the free joints
    /// take up the motion instead of losing it to the projection.
    fn damped_least_squares(
        &self,
        j: &SMatrix<T, 6, N>,
        current: &Point<T, N>,
        lambda: T,
        iteration: usize,
    ) -> Option<Point<T, N>> {
        let mut j_free = *j;
        let mut held = [false; N];
        for _ in 0..=N {
            let dq = self.damped_step(&j_free, &current.e, lambda)?;
            let mut changed = false;
            for i in 0..N {
                if !held[i] && self.pushes_past_limit(i, current.q[i], dq[i]) {
                    held[i] = true;
                    changed = true;
                    j_free.column_mut(i).fill(T::zero());
                }
            }
            if !changed {
                return self.step(current, dq, iteration);
            }
        }
        None
    }

    /// Whether q_i sits at a limit and δq_i points past it, with no turn by 2π to bring
    /// it back within.
    fn pushes_past_limit(&self, i: usize, q: T, dq: T) -> bool {
        let past = match self.limits[i] {
            Some([lo, hi]) => (q <= lo && dq < T::zero()) || (q >= hi && dq > T::zero()),
            None => false,
        };
        past && self.project(i, q + dq) == q
    }

    /// Levenberg–Marquardt: the damped step for the current λ if it reduces the error
    /// (then λ ← λ/3), else λ ← 4λ and retry; unreachable once λ > (1 + ‖J‖) / √ε, where
    /// the step is too small to change the error.
    fn levenberg_marquardt(
        &self,
        j: &SMatrix<T, 6, N>,
        current: &Point<T, N>,
        lambda: &mut T,
        iteration: usize,
    ) -> Result<Point<T, N>, Failure> {
        let eps = T::default_epsilon();
        let lambda_max = (T::one() + j.norm()) / eps.sqrt();
        let (three, four): (T, T) = (nalgebra::convert(3.0), nalgebra::convert(4.0));
        *lambda = lambda.max(eps);
        while *lambda <= lambda_max {
            let next = self.damped_least_squares(j, current, *lambda, iteration);
            if let Some(p) = next.filter(|p| reduces(p, current)) {
                *lambda = (*lambda / three).max(eps);
                return Ok(p);
            }
            *lambda *= four;
        }
        Err(Failure::Unreachable)
    }
}
