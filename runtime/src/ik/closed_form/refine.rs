//! The candidates of a calibrated table's nominal closed form ([`Geometry::nominal`]),
//! refined on the real table: Newton steps on the task error until K(q) reproduces the
//! target, then the same acceptance as every other candidate; near a fold, the pair of
//! real roots there from the quadratic model along the fold's direction.
//!
//! Newton: the error is weighted, ê = W S e with W = diag(I/scale, I) (positions
//! relative to the arm's size), the rotation error as vee((R − Rᵀ)/2) of R = R_t R_qᵀ
//! (sin θ times the axis: the exact logarithm only in the acceptance), and each step
//! solves the damped normal equations (ĴᵀĴ + λ² I) δq = Ĵᵀ ê of Ĵ = W S J(q) with
//! λ² = 100 ε (1 + tr ĴᵀĴ) (Levenberg–Marquardt, a Newton step for a regular square Ĵ).
//! The chord method: one factorization, kept while each step shrinks the error at least
//! [`CHORD_GAIN`]-fold (from a candidate 1e-3 off, 1e-3 → 1e-6 → 1e-9 → …, each step one
//! K(q)), taken anew after a step that does less (from a candidate 0.1 off, as near axis
//! 1, the chord shrinks the error only ~6-fold a step, and Newton's own steps converge
//! quadratically); on a fresh factorization a step that does not shrink the
//! error is halved once, and if that does not either the start is given up (kept if it
//! already passes the acceptance). A candidate with a revolute joint more than
//! [`LIMIT_MARGIN`] outside its limits is dropped before any K(q).
//!
//! Folds. Near a fold of the real arm (a stretched or folded elbow, the wrist centre at
//! the shoulder's offset from axis 1) its two roots are ~√d from the nominal's (d the
//! relative deviation, [`relative_deviation`]), which may have two roots, one double
//! root (a square-root argument just below 0, kept by [`nominal_eps`]) or the pair on
//! the other side of its own fold: Newton from them may miss a root, take both to one,
//! or diverge. There Ĵ has a weak direction: v, its right singular vector of
//! σ = σ_min(Ĵ), and u = Ĵ v / σ (three steps of inverse iteration on the factorization
//! already made, from the Newton step). So where σ < √d: two Newton steps normal to v
//! (each linearized anew) solve the regular part, so that the cross terms H[δq, v] do
//! not spoil the model; then along q + s v the error's u-component is the quadratic
//! a s² − σ s + ê_u (a = uᵀ w / 2h², w the second difference of ê along v with step
//! h = 8 ε^¼, two K(q)), and the starts q + P(Δ + s² Ĵ⁺ w / 2h²) + s v (Δ the Newton
//! step, P = I − v vᵀ) at both roots s of the quadratic (|s| ≤ 3; at its vertex when it
//! has none: the real arm may still reach the pose, a little further) are each refined
//! by Newton. A start within a quarter of the pair's distance (and of √d / 4) of a
//! solution already found is skipped (the other candidate of the pair found both);
//! where the starts give one root A only, its partner from A itself (ê_u = 0:
//! s = σ / a); where they give none (the weak direction is not a fold), Newton from the
//! candidate. Not handled: two weak directions at once (the wrist singularity, q5 ≈ 0,
//! where the weak direction is a circle, together with a fold).
//!
//! [`Geometry::nominal`]: super::Geometry::nominal

use nalgebra::{Matrix4, RealField, SMatrix, SVector, Vector6};

use super::accept::Acceptance;
use super::nominal::Deviation;
use super::solutions::IkSolutions;
use super::turns::within_limits;
use crate::kinematics::Kinematics;
use crate::model::table::JointKind;

/// The most Newton steps (K(q) evaluations) a start of a calibrated table's refinement
/// takes.
pub const REFINE_STEPS: usize = 12;

/// How far (rad) outside its joint limits a revolute joint of a calibrated table's
/// nominal candidate may be and still be refined: near a fold the real root is ~√d
/// away, and near the wrist singularity (q5 ≈ 0.1) the wrist angles move by that over
/// sin q5 (the limits themselves are applied to the refined solution).
pub const LIMIT_MARGIN: f64 = 0.5;

/// The subproblems' tolerance for a calibrated table's nominal closed form: 60 d of its
/// relative deviation d ([`relative_deviation`]), at most 3e-2 (a square-root argument
/// is relative to the lengths it is made of, and the real reach differs from the
/// nominal's by several axes' moves: a stretched SO-100, its 0.12 and 0.14 m links
/// 0.6 mm off, is 1.3e-2 beyond the nominal's reach), and at least 1000 ε. A
/// square-root argument down to −tolerance (relative) gives the double root rather
/// than nothing: the nominal's fold is not the real arm's, and a real pair of roots may
/// lie just beyond it ([`Acceptance::push_refined`] finds both from it). A point counts
/// as on an axis only within [`on_axis`](super::tolerance::on_axis), whatever this is.
#[must_use]
pub fn nominal_eps<T: RealField + Copy>(deviation: &Deviation, scale: T) -> T {
    (relative_deviation(deviation, scale) * c(60.0)).min(c(3e-2)).max(T::default_epsilon() * c(1e3))
}

/// The relative deviation d = angle + length / scale of a calibrated table from its
/// nominal table, what [`Acceptance::calibrated`] takes.
#[must_use]
pub fn relative_deviation<T: RealField + Copy>(deviation: &Deviation, scale: T) -> T {
    c::<T>(deviation.angle) + c::<T>(deviation.length) / scale
}

/// How many times smaller a chord step must leave the error for the factorization to be
/// kept for the next step.
const CHORD_GAIN: f64 = 64.0;

/// The weak singular value, over √d, below which a candidate is taken as near a fold.
const FOLD_SIGMA: f64 = 1.0;

fn c<T: RealField + Copy>(x: f64) -> T {
    nalgebra::convert(x)
}

/// The linearization at one q: K(q), Ĵ = W S J(q) and its damped normal equations
/// factored.
struct Linear<T: RealField + Copy, const N: usize> {
    q: SVector<T, N>,
    k: Matrix4<T>,
    j: SMatrix<T, 6, N>,
    llt: Llt<T, N>,
}

impl<T: RealField + Copy, const N: usize> Linear<T, N> {
    /// The damped least-squares step Ĵ⁺ ê.
    #[inline]
    fn step(&self, e: &Vector6<T>) -> SVector<T, N> {
        let (cols, e) = (&self.j.data.0, &e.data.0[0]);
        self.llt.solve(&SVector::from_data(nalgebra::ArrayStorage([core::array::from_fn(|i| dot6(&cols[i], e))])))
    }
}

/// A symmetric positive definite A = L Lᵀ, factored by straight loops over arrays of
/// the fixed size (nalgebra's `Cholesky` goes through dynamic views: several times the
/// instructions at 6 × 6): L's rows, and 1 / L_ii.
struct Llt<T: RealField + Copy, const N: usize> {
    l: [[T; N]; N],
    inv: [T; N],
}

impl<T: RealField + Copy, const N: usize> Llt<T, N> {
    /// L of `a` (rows, its lower triangle read); `None` at a pivot that is not > 0 or
    /// not finite.
    #[inline(always)]
    fn new(a: &[[T; N]; N]) -> Option<Self> {
        let (mut l, mut inv) = ([[T::zero(); N]; N], [T::zero(); N]);
        for col in 0..N {
            let mut d = a[col][col];
            for k in 0..col {
                d -= l[col][k] * l[col][k];
            }
            if !(d > T::zero() && d.is_finite()) {
                return None;
            }
            let root = d.sqrt();
            l[col][col] = root;
            inv[col] = T::one() / root;
            for r in col + 1..N {
                let mut x = a[r][col];
                for k in 0..col {
                    x -= l[r][k] * l[col][k];
                }
                l[r][col] = x * inv[col];
            }
        }
        Some(Self { l, inv })
    }

    /// A⁻¹ b: L y = b forward, Lᵀ x = y back.
    #[inline]
    fn solve(&self, b: &SVector<T, N>) -> SVector<T, N> {
        let mut x: [T; N] = b.data.0[0];
        for r in 0..N {
            let mut y = x[r];
            for k in 0..r {
                y -= self.l[r][k] * x[k];
            }
            x[r] = y * self.inv[r];
        }
        for r in (0..N).rev() {
            let mut y = x[r];
            for k in r + 1..N {
                y -= self.l[k][r] * x[k];
            }
            x[r] = y * self.inv[r];
        }
        SVector::from_data(nalgebra::ArrayStorage([x]))
    }
}

/// The dot product of two columns of six.
#[inline]
fn dot6<T: RealField + Copy>(a: &[T; 6], b: &[T; 6]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]
}

/// The largest |x_i|.
fn amax<T: RealField + Copy, const N: usize>(x: &SVector<T, N>) -> T {
    x.iter().fold(T::zero(), |m, v| m.max(v.abs()))
}

impl<T: RealField + Copy> Acceptance<T> {
    /// Adds the solutions near candidate `q` of a calibrated table's nominal closed
    /// form to `out`: `q` refined on `robot` (the real table) by Newton steps until K(q)
    /// reproduces `target`'s task within 100 ε (relative to the arm's size), then
    /// [`Acceptance::push`] (within min(1e4 ε, 1e-5), the limits, not a duplicate); near
    /// a fold both roots there (see the module docs); whether one was added.
    pub fn push_refined<K: Kinematics<T, N>, const N: usize>(&self, robot: &K, target: &Matrix4<T>, q: SVector<T, N>, out: &mut IkSolutions<T, N>) -> bool {
        if !q.iter().all(|x| x.is_finite()) || !self.near_limits(robot, out, &q) {
            return false;
        }
        let (k, j) = robot.fk_jacobian(&q);
        let Some(lin) = self.factor(q, k, &j) else { return false };
        let e = self.error(target, &lin.k);
        let step = lin.step(&e);
        let (sigma, v) = self.weakest(&lin, &step);
        if sigma >= self.fold_sigma() {
            return match self.newton(robot, target, lin, e) {
                Some((q, k)) => self.push_with(robot, target, q, |_| k, out),
                None => false,
            };
        }
        // Near a fold: the regular part solved first (two Newton steps normal to the
        // weak direction, each linearized anew), so that the quadratic model along it
        // is not spoilt by the cross terms H[δq, v].
        let (mut lin, mut e, mut step, mut sigma, mut v) = (lin, e, step, sigma, v);
        for _ in 0..2 {
            let q = lin.q + step - v * v.dot(&step);
            if !q.iter().all(|x| x.is_finite()) {
                return false;
            }
            let (k, j) = robot.fk_jacobian(&q);
            let Some(next) = self.factor(q, k, &j) else { return false };
            lin = next;
            e = self.error(target, &lin.k);
            step = lin.step(&e);
            (sigma, v) = self.weakest(&lin, &step);
        }
        let starts = self.fold_starts(robot, target, &lin, &e, &step, sigma, &v);
        let skip = if starts.len() == 2 { (out.distance(&starts[0], &starts[1]) * c(0.25)).min(self.fold_sigma() * c(0.25)) } else { T::zero() };
        let mut roots = heapless::Vec::<SVector<T, N>, 2>::new();
        let mut added = false;
        for start in &starts {
            if let Some(s) = out.iter().find(|s| skip > T::zero() && out.distance(s, start) <= skip) {
                if !roots.iter().any(|r| out.distance(r, s) <= self.merge()) {
                    let _ = roots.push(*s);
                }
                continue;
            }
            if let Some((q, k)) = self.newton_from(robot, target, start) {
                if !roots.iter().any(|r| out.distance(r, &q) <= self.merge()) {
                    let _ = roots.push(q);
                }
                added |= self.push_with(robot, target, q, |_| k, out);
            }
        }
        if roots.is_empty() {
            // No root from the fold's starts (at a wrist singularity the weak direction is
            // a circle, not a fold): Newton from the candidate itself.
            return match self.newton(robot, target, lin, e) {
                Some((q, k)) => self.push_with(robot, target, q, |_| k, out) || added,
                None => added,
            };
        }
        if let [a] = roots[..] {
            // One root of the pair: its partner from the root itself.
            let (k, j) = robot.fk_jacobian(&a);
            let Some(lin) = self.factor(a, k, &j) else { return added };
            let e = self.error(target, &lin.k);
            let step = lin.step(&e);
            let (sigma, v) = self.weakest(&lin, &step);
            if sigma < self.fold_sigma() {
                let starts = self.fold_starts(robot, target, &lin, &e, &step, sigma, &v);
                for start in &starts {
                    if out.distance(start, &a) > self.merge() {
                        if let Some((q, k)) = self.newton_from(robot, target, start) {
                            added |= self.push_with(robot, target, q, |_| k, out);
                        }
                    }
                }
            }
        }
        added
    }

    /// The merge tolerance of [`IkSolutions`]: 10 √ε.
    fn merge(&self) -> T {
        T::default_epsilon().sqrt() * c(10.0)
    }

    /// √d ([`FOLD_SIGMA`] √d), at most 0.5: the weak singular value below which a
    /// candidate is taken as near a fold (and a prismatic joint's margin of its limits,
    /// times the arm's size).
    fn fold_sigma(&self) -> T {
        (self.deviation.sqrt() * c(FOLD_SIGMA)).min(c(0.5))
    }

    /// Whether `q` is within the joint limits widened by [`LIMIT_MARGIN`] (a prismatic
    /// joint's by √d times the arm's size).
    fn near_limits<K: Kinematics<T, N>, const N: usize>(&self, robot: &K, out: &IkSolutions<T, N>, q: &SVector<T, N>) -> bool {
        let mut limits = robot.joint_limits();
        for (l, kind) in limits.iter_mut().zip(out.kinds()) {
            let margin = if *kind == JointKind::Revolute { c(LIMIT_MARGIN) } else { self.fold_sigma() * self.scale };
            *l = l.map(|[lo, hi]| [lo - margin, hi + margin]);
        }
        within_limits(&limits, out.kinds(), *q).is_some()
    }

    /// ê = W S e of the pose `k`, the rotation error as vee((R − Rᵀ)/2), R = R_t R_kᵀ.
    fn error(&self, target: &Matrix4<T>, k: &Matrix4<T>) -> Vector6<T> {
        let r = |i: usize, j: usize| (0..3).fold(T::zero(), |s, m| s + target[(i, m)] * k[(j, m)]);
        let half: T = c(0.5);
        let w = [(r(2, 1) - r(1, 2)) * half, (r(0, 2) - r(2, 0)) * half, (r(1, 0) - r(0, 1)) * half];
        let p = [0, 1, 2].map(|i| target[(i, 3)] - k[(i, 3)]);
        let mut e = self.select(Vector6::new(p[0], p[1], p[2], w[0], w[1], w[2]));
        e.fixed_rows_mut::<3>(0).unscale_mut(self.scale);
        e
    }

    /// The larger of ‖ê_v‖ and ‖ê_ω‖.
    fn size(e: &Vector6<T>) -> T {
        e.fixed_rows::<3>(0).norm().max(e.fixed_rows::<3>(3).norm())
    }

    /// The linearization at `q` (K(q) = `k`, J(q) = `j`): Ĵ = W S J, a held joint's
    /// column 0, and JᵀJ + λ² I = L Lᵀ.
    #[inline(always)]
    fn factor<const N: usize>(&self, q: SVector<T, N>, k: Matrix4<T>, j: &SMatrix<T, 6, N>) -> Option<Linear<T, N>> {
        let mut j = self.select(*j);
        let inv = T::one() / self.scale;
        for col in &mut j.data.0 {
            col[..3].iter_mut().for_each(|x| *x *= inv);
        }
        if let Some(held) = self.held.filter(|&h| h < N) {
            j.column_mut(held).fill(T::zero());
        }
        // ĴᵀĴ + λ² I, its lower triangle.
        let cols = &j.data.0;
        let mut a = [[T::zero(); N]; N];
        let mut trace = T::zero();
        for r in 0..N {
            for k in 0..=r {
                a[r][k] = dot6(&cols[r], &cols[k]);
            }
            trace += a[r][r];
        }
        let lambda2 = T::default_epsilon() * c(100.0) * (T::one() + trace);
        for (i, row) in a.iter_mut().enumerate() {
            row[i] += lambda2;
        }
        let llt = Llt::new(&a)?;
        Some(Linear { q, k, j, llt })
    }

    /// σ_min(Ĵ) and its right singular vector, by three steps of inverse iteration on
    /// the factorization, from the Newton step `step` (near a fold it is mostly along
    /// the weak direction) plus a fixed vector.
    fn weakest<const N: usize>(&self, lin: &Linear<T, N>, step: &SVector<T, N>) -> (T, SVector<T, N>) {
        let n = amax(step);
        let mut x = SVector::<T, N>::repeat(c(0.5));
        if n > T::zero() && n.is_finite() {
            x += step / n;
        }
        for _ in 0..3 {
            x = lin.llt.solve(&x);
            if let Some(held) = self.held.filter(|&h| h < N) {
                x[held] = T::zero();
            }
            let n = x.norm();
            if !(n > T::zero() && n.is_finite()) {
                return (T::zero(), SVector::zeros());
            }
            x.unscale_mut(n);
        }
        ((lin.j * x).norm(), x)
    }

    /// The starts near a fold at `lin` (error `e`, Newton step `step`, weak singular
    /// value `sigma` along `v`): at the roots of the quadratic model along v (see the
    /// module docs), at its vertex when it has none, the Newton step when it is flat.
    #[allow(clippy::too_many_arguments)]
    fn fold_starts<K: Kinematics<T, N>, const N: usize>(
        &self,
        robot: &K,
        target: &Matrix4<T>,
        lin: &Linear<T, N>,
        e: &Vector6<T>,
        step: &SVector<T, N>,
        sigma: T,
        v: &SVector<T, N>,
    ) -> heapless::Vec<SVector<T, N>, 2> {
        let mut starts = heapless::Vec::new();
        let h = (T::default_epsilon().sqrt().sqrt() * c(8.0)).min(c(0.05));
        let w = self.error(target, &robot.fk(&(lin.q + v * h))) + self.error(target, &robot.fk(&(lin.q - v * h))) - e * c::<T>(2.0);
        let jv = lin.j * v;
        let u = if sigma > T::default_epsilon().sqrt() { jv / sigma } else { w.try_normalize(T::zero()).unwrap_or(jv) };
        let half_h2 = T::one() / (h * h * c(2.0));
        let (a, eu) = (u.dot(&w) * half_h2, u.dot(e));
        let along = |x: &SVector<T, N>| x - v * v.dot(x);
        let (base, bend) = (along(step), along(&lin.step(&(w * half_h2))));
        let start = |s: T| lin.q + base + bend * (s * s) + v * s;
        let finite = |s: T| s.is_finite() && s.abs() <= c(3.0);
        if a.abs() * c(1e3) <= sigma {
            let s = eu / sigma;
            if finite(s) {
                let _ = starts.push(start(s));
            }
            return starts;
        }
        let disc = sigma * sigma - a * eu * c(4.0);
        let two_a = a * c(2.0);
        if disc < T::zero() {
            let s = sigma / two_a;
            if finite(s) {
                let _ = starts.push(start(s));
            }
            return starts;
        }
        let r = disc.sqrt();
        for s in [(sigma - r) / two_a, (sigma + r) / two_a] {
            if finite(s) {
                let _ = starts.push(start(s));
            }
        }
        starts
    }

    /// [`Acceptance::newton`] from `q`, linearized there.
    fn newton_from<K: Kinematics<T, N>, const N: usize>(&self, robot: &K, target: &Matrix4<T>, q: &SVector<T, N>) -> Option<(SVector<T, N>, Matrix4<T>)> {
        if !q.iter().all(|x| x.is_finite()) {
            return None;
        }
        let (k, j) = robot.fk_jacobian(q);
        let lin = self.factor(*q, k, &j)?;
        let e = self.error(target, &lin.k);
        self.newton(robot, target, lin, e)
    }

    /// Newton (chord) steps from `lin.q` (error `e`) until the error is within 100 ε, at
    /// most [`REFINE_STEPS`] evaluations of K(q): the factorization kept while each step
    /// shrinks the error [`CHORD_GAIN`]-fold, taken anew when one does not; `None` when a step on a
    /// fresh factorization does not halve it and it misses by more than the
    /// acceptance's min(1e4 ε, 1e-5), or leaves the finite numbers.
    fn newton<K: Kinematics<T, N>, const N: usize>(&self, robot: &K, target: &Matrix4<T>, mut lin: Linear<T, N>, mut e: Vector6<T>) -> Option<(SVector<T, N>, Matrix4<T>)> {
        let eps = T::default_epsilon();
        let (tight, accept) = (eps * c(100.0), (eps * c(1e4)).min(c(1e-5)));
        let (mut q, mut k) = (lin.q, lin.k);
        let mut size = Self::size(&e);
        let mut fresh = true;
        for _ in 0..REFINE_STEPS {
            if size <= tight {
                return Some((q, k));
            }
            let step = lin.step(&e);
            let mut next = q + step;
            if !next.iter().all(|x| x.is_finite()) {
                return None;
            }
            let mut k_next = robot.fk(&next);
            let mut e_next = self.error(target, &k_next);
            let mut size_next = Self::size(&e_next);
            if fresh && size_next >= size {
                // Far from a root: the step halved (once; a second K(q)).
                next = q + step * c::<T>(0.5);
                k_next = robot.fk(&next);
                e_next = self.error(target, &k_next);
                size_next = Self::size(&e_next);
            }
            if size_next * c(CHORD_GAIN) <= size {
                (q, k, e, size) = (next, k_next, e_next, size_next);
                fresh = false;
                continue;
            }
            if fresh && size_next >= size {
                return (size <= accept).then_some((q, k));
            }
            if size_next < size {
                (q, k, e, size) = (next, k_next, e_next, size_next);
            }
            let (_, j) = robot.fk_jacobian(&q);
            lin = self.factor(q, k, &j)?;
            fresh = true;
        }
        (size <= accept).then_some((q, k))
    }
}
