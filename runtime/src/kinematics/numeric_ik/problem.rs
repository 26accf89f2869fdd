//! One solve from one start ([`Problem::descend`]): the fixed data (K, J, the target,
//! the task and the limits), the projection of a step onto the joint limits, and the
//! steps by [`IkMethod`]: Newton δq = J⁻¹ e, and damped least squares
//! δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e with Levenberg–Marquardt acceptance, holding the joints that
//! a limit stops, under the [`Watchdog`].

use nalgebra::{Matrix4, Matrix6, RealField, SMatrix, SVector, Vector6};

use super::error::IkError;
use super::options::{IkMethod, IkOptions, IkSolution};
use super::point::{is_finite, reduces, Failure, Point};
use super::watchdog::Watchdog;
use crate::kinematics::task::{pose_error, Task};

/// The fixed data of one solve.
pub(super) struct Problem<'a, T: RealField + Copy, K, J, const N: usize> {
    /// q ↦ K(q).
    fk: K,
    /// q ↦ J(q).
    jacobian: J,
    target: &'a Matrix4<T>,
    task: Task,
    pub(super) limits: [Option<[T; 2]>; N],
    /// Which joints are revolute: those whose column of J_ω is a unit axis z_i, not 0.
    revolute: [bool; N],
}

impl<'a, T, K, J, const N: usize> Problem<'a, T, K, J, N>
where
    T: RealField + Copy,
    K: Fn(&SVector<T, N>) -> Matrix4<T>,
    J: Fn(&SVector<T, N>) -> SMatrix<T, 6, N>,
{
    pub(super) fn new(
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
    pub(super) fn descend(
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

    pub(super) fn point(&self, q: SVector<T, N>, iteration: usize) -> Point<T, N> {
        let e = self.task.select(&pose_error(self.target, &(self.fk)(&q)));
        Point { q, e, f: e.norm(), iteration }
    }

    /// The projection onto the joint limits: q_i clamped to [lower_i, upper_i], after
    /// turning a revolute joint by ∓2π where that brings it within them (the same pose).
    pub(super) fn clamp(&self, q: &SVector<T, N>) -> SVector<T, N> {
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
