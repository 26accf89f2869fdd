//! The candidates of a calibrated table's nominal closed form ([`Geometry::nominal`]),
//! refined on the real table: Newton steps on the task error until K(q) reproduces the
//! target, then the same acceptance as every other candidate.
//!
//! A step solves the damped normal equations (Sᵀ-projected Jacobian J = S J(q))
//! (JᵀJ + λ² I) δq = Jᵀ e with λ² = 100 ε (1 + tr JᵀJ) (Levenberg–Marquardt, a Newton
//! step for a regular square J). The factorization of JᵀJ is kept while each step
//! shrinks the error at least 100-fold (the chord method: from a candidate 1e-3 off,
//! the error falls 1e-3 → 1e-6 → 1e-9 → …, each step one K(q)); J(q) is taken anew when
//! it does not. At most [`REFINE_STEPS`] steps.
//!
//! [`Geometry::nominal`]: super::Geometry::nominal

use nalgebra::{Cholesky, Matrix4, RealField, SMatrix, SVector, Vector6};

use super::accept::Acceptance;
use super::nominal::Deviation;
use super::solutions::IkSolutions;
use crate::kinematics::Kinematics;

/// The most Newton steps a candidate of a calibrated table's nominal closed form takes.
pub const REFINE_STEPS: usize = 12;

/// How far (rad, m) Newton may move a candidate before it is taken for one near a fold
/// ([`Acceptance::push_refined`]).
pub const FOLD: f64 = 1e-2;

/// The subproblems' tolerance for a calibrated table's nominal closed form:
/// 20 (angle + length / scale) of its deviation (a square-root argument is relative to
/// the lengths it is made of, which may be a tenth of the arm's size), at most 1e-2 and
/// at least 1000 ε. A square-root argument
/// down to −tolerance (relative) gives the double root rather than nothing: the
/// nominal's fold is not the real arm's, and a real pair of roots may lie just beyond it.
#[must_use]
pub fn nominal_eps<T: RealField + Copy>(deviation: &Deviation, scale: T) -> T {
    let d = nalgebra::convert::<f64, T>(deviation.angle) + nalgebra::convert::<f64, T>(deviation.length) / scale;
    (d * nalgebra::convert(20.0)).min(nalgebra::convert(1e-2)).max(T::default_epsilon() * nalgebra::convert(1e3))
}

/// The factored damped normal equations of S J(q) at one q.
struct Factored<T: RealField + Copy, const N: usize> {
    j: SMatrix<T, 6, N>,
    llt: Cholesky<T, nalgebra::Const<N>>,
}

impl<T: RealField + Copy> Acceptance<T> {
    /// Adds candidate `q` of a calibrated table's nominal closed form to `out`, once
    /// refined on `robot` (the real table) by Newton steps until K(q) reproduces
    /// `target`'s task within 100 ε (relative to the arm's size), if it then passes
    /// [`Acceptance::push`] (within min(1e4 ε, 1e-5), the limits, not a duplicate);
    /// whether it was added.
    ///
    /// Near a fold (a stretched elbow, the wrist centre near axis 1) the nominal's two
    /// roots are not the real ones moved a little: the nominal may have one double root
    /// where the real arm has two roots ~√(deviation) apart, or two roots that both
    /// converge to one. So where the refined q moved by more than [`FOLD`] or is one
    /// already found, Newton starts once more from the candidate's mirror image
    /// 2 q_c − q, where the other root of the fold lies.
    pub fn push_refined<K: Kinematics<T, N>, const N: usize>(&self, robot: &K, target: &Matrix4<T>, q: SVector<T, N>, out: &mut IkSolutions<T, N>) -> bool {
        let Some((found, k)) = self.refine(robot, target, q) else { return false };
        let fold = nalgebra::convert::<f64, T>(FOLD);
        let known = out.iter().any(|s| out.distance(s, &found) <= fold * nalgebra::convert(1e-4));
        let added = self.push_with(robot, target, found, |_| k, out);
        if !known && out.distance(&found, &q) <= fold {
            return added;
        }
        let mirror = q * nalgebra::convert::<f64, T>(2.0) - found;
        match self.refine(robot, target, mirror) {
            Some((other, k)) => self.push_with(robot, target, other, |_| k, out) || added,
            None => added,
        }
    }

    /// (‖e_v‖ / scale, ‖e_ω‖) of a task error: the larger of the two.
    fn size(&self, e: &Vector6<T>) -> T {
        (e.fixed_rows::<3>(0).norm() / self.scale).max(e.fixed_rows::<3>(3).norm())
    }

    /// S J(q), with a held joint's column 0, factored as JᵀJ + λ² I = L Lᵀ.
    fn factor<const N: usize>(&self, j: &SMatrix<T, 6, N>) -> Option<Factored<T, N>> {
        let mut j = self.s * j;
        if let Some(held) = self.held.filter(|&h| h < N) {
            j.column_mut(held).fill(T::zero());
        }
        let jtj = j.tr_mul(&j);
        let lambda2 = T::default_epsilon() * nalgebra::convert(100.0) * (T::one() + jtj.trace());
        let llt = (jtj + SMatrix::<T, N, N>::identity() * lambda2).cholesky()?;
        Some(Factored { j, llt })
    }

    /// `q` refined on `robot` towards `target`, with K(q); `None` if a step fails or
    /// leaves the finite numbers. After [`REFINE_STEPS`] steps the last q is returned
    /// (the acceptance decides).
    fn refine<K: Kinematics<T, N>, const N: usize>(&self, robot: &K, target: &Matrix4<T>, mut q: SVector<T, N>) -> Option<(SVector<T, N>, Matrix4<T>)> {
        if !q.iter().all(|x| x.is_finite()) {
            return None;
        }
        let tight = T::default_epsilon() * nalgebra::convert(100.0);
        let (mut k, j) = robot.fk_jacobian(&q);
        let mut factored = self.factor(&j)?;
        let mut last = T::max_value()?;
        for _ in 0..REFINE_STEPS {
            let e = self.task_error(target, &k);
            let size = self.size(&e);
            if size <= tight {
                break;
            }
            if size * nalgebra::convert(100.0) > last {
                factored = self.factor(&robot.fk_jacobian(&q).1)?;
            }
            last = size;
            q += factored.llt.solve(&factored.j.tr_mul(&e));
            if !q.iter().all(|x| x.is_finite()) {
                return None;
            }
            k = robot.fk(&q);
        }
        Some((q, k))
    }
}
