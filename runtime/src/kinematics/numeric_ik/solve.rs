//! The entry points of the numeric solver, [`solve`] and [`solve_within`]: the checks
//! before any step, the reach test, the descent from `q0` and the restarts.

use nalgebra::{Matrix4, RealField, SMatrix, SVector, Vector3};

use super::error::{IkError, OutOfReach};
use super::options::{IkMethod, IkOptions, IkSolution};
use super::point::is_finite;
use super::problem::Problem;
use crate::kinematics::task::{is_valid_target, Task};
use crate::model::sample::SplitMix64;

/// Solves K(q) = `target` in the components of `options.task`, starting from `q0`, for
/// the chain given by `fk`: q ↦ K(q), `jacobian`: q ↦ J(q) = [J_v; J_ω] (6×N, in the frame
/// of K) and the joint `limits` (see the [module docs](super)); [`solve_within`] without a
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
