//! What every candidate of a closed-form solver passes before it is a solution, the
//! same for the runtime twin ([`DhChain::ik_all`](crate::DhChain::ik_all)) and the
//! generated solver: K(q) reproduces the target's task (after at most 4 damped
//! Gauss–Newton steps for a candidate whose square root lost digits), the joints fit
//! their limits (the representative of `turns.rs`: (−π, π], else the turn nearest 0
//! within them), and it is not a duplicate.

use nalgebra::{Matrix3, Matrix4, RealField, SMatrix, SVector, Vector3, Vector6};

use super::solutions::IkSolutions;
use super::turns::within_limits;
use crate::kinematics::task::pose_error;
use crate::kinematics::Kinematics;

/// atan2(y, x), or 0 when `a` ≤ 0 or `b` ≤ 0: the angle of subproblem 1 when one of
/// its vectors is (within rounding) on the axis, where every angle fits and 0 is taken.
/// In f64 by the `libm` crate's atan2 (fdlibm's, within 1 ulp; about 14 ns against
/// glibc's 20), else `T::atan2`.
#[inline]
#[must_use]
pub fn atan2_or_zero<T: RealField + Copy>(y: T, x: T, a: T, b: T) -> T {
    if a <= T::zero() || b <= T::zero() {
        return T::zero();
    }
    let pair = (y, x);
    if let Some(&(y, x)) = (&pair as &dyn core::any::Any).downcast_ref::<(f64, f64)>() {
        if let Some(&t) = (&fdlibm::atan2(y, x) as &dyn core::any::Any).downcast_ref::<T>() {
            return t;
        }
    }
    y.atan2(x)
}

/// The acceptance test of a family: its task selection S = diag(S_v, S_ω) (what the
/// pose error e is projected onto) and the arm's size, which scales position errors.
#[derive(Clone, Copy, Debug)]
pub struct Acceptance<T: RealField + Copy> {
    pub(super) s: SMatrix<T, 6, 6>,
    /// S = I (the full pose): [`Acceptance::select`] leaves the rows as they are.
    pub(super) full: bool,
    pub(super) scale: T,
    pub(super) held: Option<usize>,
    /// A calibrated table's relative deviation from its nominal table (0 in a family):
    /// what [`Acceptance::push_refined`] sizes its margins and its fold test by.
    pub(super) deviation: T,
}

impl<T: RealField + Copy> Acceptance<T> {
    /// The full pose (6-DoF families).
    #[must_use]
    pub fn full_pose(scale: T) -> Self {
        Self { s: SMatrix::identity(), full: true, scale, held: None, deviation: T::zero() }
    }

    /// A planar arm with axes along the unit vector `h`: the position normal to h (and
    /// along h with a prismatic joint), the rotation about h with 3 revolute joints.
    #[must_use]
    pub fn planar(h: &Vector3<T>, rotation: bool, along_h: bool, scale: T) -> Self {
        let hh = h * h.transpose();
        let pos = if along_h { Matrix3::identity() } else { Matrix3::identity() - hh };
        let rot = if rotation { hh } else { Matrix3::zeros() };
        let mut s = SMatrix::<T, 6, 6>::zeros();
        s.fixed_view_mut::<3, 3>(0, 0).copy_from(&pos);
        s.fixed_view_mut::<3, 3>(3, 3).copy_from(&rot);
        Self { s, full: false, scale, held: None, deviation: T::zero() }
    }

    /// The same test with joint `joint` (from 0) held where the candidate has it: the
    /// polish moves the other joints only (its column of J is taken as 0).
    #[must_use]
    pub fn holding(self, joint: usize) -> Self {
        Self { held: Some(joint), ..self }
    }

    /// The same test for a calibrated table `deviation` (relative: the largest angle
    /// plus the largest distance over the arm's size, [`relative_deviation`]) from its
    /// nominal table, whose candidates [`Acceptance::push_refined`] takes.
    ///
    /// [`relative_deviation`]: super::relative_deviation
    #[must_use]
    pub fn calibrated(self, deviation: T) -> Self {
        Self { deviation, ..self }
    }

    /// S m: the task's rows of a pose error or a Jacobian (m itself for the full pose).
    #[inline(always)]
    pub(super) fn select<const C: usize>(&self, m: SMatrix<T, 6, C>) -> SMatrix<T, 6, C> {
        if self.full {
            m
        } else {
            self.s * m
        }
    }

    /// Adds candidate `q` of `robot` to `out` if it reproduces `target`'s task within
    /// min(1e4 ε, 1e-5) (position relative to the arm's size: 2.2e-12 in f64, 1e-5 in
    /// f32), polished if needed, and fits the
    /// limits; whether it was added.
    pub fn push<K: Kinematics<T, N>, const N: usize>(
        &self,
        robot: &K,
        target: &Matrix4<T>,
        q: SVector<T, N>,
        out: &mut IkSolutions<T, N>,
    ) -> bool {
        self.push_with(robot, target, q, |q| robot.fk(q), out)
    }

    /// [`Acceptance::push`] with K(q) of the candidate by `fk` (the generated solver's,
    /// from the cosines and sines it has computed), called once the limits are met.
    pub fn push_with<K: Kinematics<T, N>, const N: usize>(
        &self,
        robot: &K,
        target: &Matrix4<T>,
        q: SVector<T, N>,
        fk: impl FnOnce(&SVector<T, N>) -> Matrix4<T>,
        out: &mut IkSolutions<T, N>,
    ) -> bool {
        // The limits first: a candidate outside them costs no K(q); the polish may move
        // q by a rounding error, so they are applied again after it.
        let limits = robot.joint_limits();
        let Some(q) = within_limits(&limits, out.kinds(), q) else { return false };
        if !q.iter().all(|x| x.is_finite()) {
            return false;
        }
        let k = fk(&q);
        // K(q) = target entry by entry reproduces every task: q as it is, already
        // within the limits.
        if self.equal_entries(target, &k) {
            return out.push(q, super::tolerance::merged());
        }
        let Some(q) = self.polish(robot, target, q, k) else { return false };
        let Some(q) = within_limits(&limits, out.kinds(), q) else { return false };
        out.push(q, super::tolerance::merged())
    }

    /// Whether the pose `k` equals `target` entry by entry within 100 ε (positions
    /// relative to the arm's size): the common case, without the rotation's logarithm.
    fn equal_entries(&self, target: &Matrix4<T>, k: &Matrix4<T>) -> bool {
        let tight = T::default_epsilon() * nalgebra::convert(100.0);
        let rot = (0..3).all(|r| (0..3).all(|c| (target[(r, c)] - k[(r, c)]).abs() <= tight));
        rot && (0..3).all(|r| (target[(r, 3)] - k[(r, 3)]).abs() <= tight * self.scale)
    }

    /// S e: the pose error of `k` on the task.
    pub(super) fn task_error(&self, target: &Matrix4<T>, k: &Matrix4<T>) -> Vector6<T> {
        self.select(pose_error(target, k))
    }

    /// `q` (finite, K(q) = `k`, not equal to `target` entry by entry) polished by up to
    /// 4 damped Gauss–Newton steps on the task while it misses by more than 100 ε, if it
    /// misses by less than 100 √ε; kept if it then reproduces the target within
    /// min(1e4 ε, 1e-5), else `None`.
    fn polish<K: Kinematics<T, N>, const N: usize>(&self, robot: &K, target: &Matrix4<T>, mut q: SVector<T, N>, mut k: Matrix4<T>) -> Option<SVector<T, N>> {
        let eps = T::default_epsilon();
        let norms = |e: &Vector6<T>| (e.fixed_rows::<3>(0).norm() / self.scale, e.fixed_rows::<3>(3).norm());
        let within = |e: &Vector6<T>, tol: T| {
            let (v, w) = norms(e);
            v <= tol && w <= tol
        };
        let (tight, loose, accept) =
            (eps * nalgebra::convert(100.0), eps.sqrt() * nalgebra::convert(100.0), super::tolerance::reproduces());
        let mut e = self.task_error(target, &k);
        for _ in 0..4 {
            if within(&e, tight) {
                return Some(q);
            }
            // Only near-solutions (square roots that lost digits) are polished.
            if !within(&e, loose) {
                return None;
            }
            // Levenberg–Marquardt damping λ² = 100 ε (1 + tr JᵀJ): small beside the
            // weak singular value of an elbow near its double root, even in f32.
            let mut j = self.select(robot.jacobian(&q));
            if let Some(held) = self.held.filter(|&h| h < N) {
                j.column_mut(held).fill(T::zero());
            }
            let jtj = j.tr_mul(&j);
            let lambda2 = eps * nalgebra::convert(100.0) * (T::one() + jtj.trace());
            let a = jtj + SMatrix::<T, N, N>::identity() * lambda2;
            q += a.try_inverse()? * j.tr_mul(&e);
            if !q.iter().all(|x| x.is_finite()) {
                return None;
            }
            k = robot.fk(&q);
            e = self.task_error(target, &k);
        }
        within(&e, accept).then_some(q)
    }
}
