//! The solution nearest to a reference, with the free angle of a singularity taken from
//! it: where two revolute axes are one line (the spherical wrist at q5 = 0, axes 4 and
//! 6), only a combination of their angles is determined, and `ik_all` gives the other
//! as 0; `ik_nearest` moves along that exact null motion toward `q_ref`. Where joint 1
//! is free (the wrist centre on its axis), `ik_all` gives q1 = 0 and `ik_nearest` also
//! solves the target turned back by q_ref's q1, so that q1 comes from `q_ref`. Each
//! solution is then turned to its representative nearest `q_ref` within the limits
//! (`turns.rs`).
//!
//! Both degeneracies leave their mark in the solutions, a free angle at 0 (the solvers'
//! subproblems return 0 for a free angle), so each costs only where it is: the second
//! solve only when a solution has q1 at 0 (or there is none), the Jacobian of the null
//! motions only at a solution with a revolute joint at 0 ([`at_zero`]). Elsewhere
//! `ik_nearest` is `ik_all` and the turns.

use nalgebra::{Matrix4, RealField, SMatrix, SVector};

use super::solutions::{wrap_angle, IkSolutions};
use super::turns::{nearest_within_of, within_limits};
use crate::kinematics::Kinematics;
use crate::model::table::JointKind;

/// Whether joint value `x` may be the free angle a solver took: within 10 √ε (the
/// tolerance under which `IkSolutions::push` merges two solutions) of 0, a revolute
/// angle wrapped into (−π, π] (`ik_all` may return the free 0 as 2π k within the
/// limits). Where a singularity leaves an angle free, the subproblems return 0 for it,
/// and the acceptance's polish moves it by a rounding error at most.
pub(crate) fn at_zero<T: RealField + Copy>(kind: JointKind, x: T) -> bool {
    let x = if kind == JointKind::Revolute { wrap_angle(x) } else { x };
    x.abs() <= super::tolerance::merged()
}

/// `q` moved toward `q_ref` along the motions that leave K(q) unchanged: for revolute
/// joints i < k whose columns of J(q) are equal or opposite within 100 ε (Plücker
/// coordinates of one line, J_i = σ J_k), turning joint i by δ and joint k by −σ δ
/// turns about that line by canceling angles, so K stays exactly. δ = (d_i − σ d_k) / 2
/// with d the wrapped differences to `q_ref` minimises their squares. A move outside
/// the limits is not made; joint `held` never moves.
pub(crate) fn toward<K: Kinematics<T, N> + ?Sized, T: RealField + Copy, const N: usize>(
    robot: &K,
    kinds: &[JointKind; N],
    mut q: SVector<T, N>,
    q_ref: &SVector<T, N>,
    held: Option<usize>,
) -> SVector<T, N> {
    let j = robot.jacobian(&q);
    let tol = super::tolerance::coaxial::<T>();
    let limits = robot.joint_limits();
    let free = |i: usize| kinds[i] == JointKind::Revolute && held != Some(i);
    for i in (0..N).filter(|&i| free(i)) {
        for k in (i + 1..N).filter(|&k| free(k)) {
            let (a, b) = (j.column(i), j.column(k));
            let size = T::one() + a.amax();
            let sigma = if (a - b).amax() <= tol * size {
                T::one()
            } else if (a + b).amax() <= tol * size {
                -T::one()
            } else {
                continue;
            };
            let (di, dk) = (wrap_angle(q_ref[i] - q[i]), wrap_angle(q_ref[k] - q[k]));
            let delta = (di - sigma * dk) / nalgebra::convert(2.0);
            let mut moved = q;
            moved[i] += delta;
            moved[k] -= sigma * delta;
            if let Some(moved) = within_limits(&limits, kinds, moved) {
                q = moved;
            }
        }
    }
    q
}

impl<T: RealField + Copy, const N: usize> IkSolutions<T, N> {
    /// The solution nearest to `q_ref` after each is moved toward it along the exact
    /// null motions of `robot` at it (`toward`: the free angle of two coaxial joints
    /// from `q_ref`), joint `held` kept there, and turned to its representative nearest
    /// `q_ref` within `robot`'s joint limits ([`IkSolutions::nearest_within`]: each
    /// revolute joint by a multiple of 2π, so a joint with limits wider than 2π never
    /// jumps a turn away from `q_ref`).
    ///
    /// The null motions are looked for (in J(q)) only at a solution with a revolute
    /// joint other than `held` within 10 √ε of 0: where two axes are one line, the
    /// closed-form solvers (`ik_all`, `ik_all_free`) take one of the two angles as 0. A
    /// list from elsewhere whose coaxial joints both have other angles is not moved.
    #[must_use]
    pub fn nearest_of<K: Kinematics<T, N> + ?Sized>(&self, robot: &K, q_ref: &SVector<T, N>, held: Option<usize>) -> Option<SVector<T, N>> {
        let kinds = self.kinds();
        let free_at_zero = |s: &SVector<T, N>| (0..N).any(|i| kinds[i] == JointKind::Revolute && held != Some(i) && at_zero(kinds[i], s[i]));
        let moved = self.iter().map(|s| if free_at_zero(s) { toward(robot, kinds, *s, q_ref, held) } else { *s });
        nearest_within_of(moved, kinds, q_ref, &robot.joint_limits())
    }
}

/// `all` (the solutions of `target`) with the solutions of Δ_1(r)⁻¹ `target` turned
/// back by r = `q_ref[0]` on joint 1, those within the limits (`solve` is the robot's
/// solver): K(q + r e_1) = Δ_1(r) K(q), so each is a solution of `target` too, and where
/// joint 1 is free (the wrist centre on axis 1, where the solver takes q1 = 0) they have
/// q1 = r. Δ_1(r) = K(r e_1) K(0)⁻¹. Only where joint 1 may be free ([`first_may_be_free`]);
/// elsewhere the turned target's solutions are those of `all` again, and `all` is
/// returned without a second solve. Joint `held` (if 0) is not turned.
pub(crate) fn with_first_from<K: Kinematics<T, N> + ?Sized, T: RealField + Copy, const N: usize>(
    robot: &K,
    target: &Matrix4<T>,
    q_ref: &SVector<T, N>,
    held: Option<usize>,
    all: IkSolutions<T, N>,
    solve: impl FnOnce(&Matrix4<T>) -> IkSolutions<T, N>,
) -> IkSolutions<T, N> {
    if N == 0 || held == Some(0) || !first_may_be_free(robot, &all, held) {
        return all;
    }
    with_first_turned(robot, target, q_ref, held, all, solve)
}

/// Whether joint 1 may be free for the target whose solutions are `all` (joint `held`
/// held; N > 0): no solution (the free 0 may be outside the limits), a solution with q1
/// at 0 ([`at_zero`]: where the solver saw joint 1 free), or J(q) of the first solution
/// q singular, with the column of `held` left out: det(JᵀJ) ≤ ε ∏ |J_i|² (Hadamard's
/// bound: a turn of joint 1 that the others undo is a null motion of J). A free joint 1
/// is the target's (the wrist centre on axis 1), so every solution is singular there,
/// also where rounding kept the solver from seeing it (a wrist centre 1e-17 off the
/// axis gives q1 from the rounding's direction, not 0); elsewhere J is not singular but
/// at the measure-zero other singularities, where the second solve finds nothing new.
pub(crate) fn first_may_be_free<K: Kinematics<T, N> + ?Sized, T: RealField + Copy, const N: usize>(
    robot: &K,
    all: &IkSolutions<T, N>,
    held: Option<usize>,
) -> bool {
    let Some(first) = all.first() else { return true };
    if all.iter().any(|s| at_zero(all.kinds()[0], s[0])) {
        return true;
    }
    let mut j = robot.jacobian(first);
    let mut g = j.tr_mul(&j);
    if let Some(h) = held.filter(|&h| h < N) {
        // Left out: its row and column of JᵀJ as those of the identity.
        j.column_mut(h).fill(T::zero());
        g = j.tr_mul(&j);
        g[(h, h)] = T::one();
    }
    let bound = (0..N).fold(T::one(), |b, i| b * g[(i, i)]);
    gram_determinant(g) <= T::default_epsilon() * bound
}

/// det G of a symmetric positive semi-definite G (a Gram matrix JᵀJ): the product of
/// the pivots of elimination without pivoting (Cholesky's, stable for such G); 0 at a
/// pivot ≤ 0.
fn gram_determinant<T: RealField + Copy, const N: usize>(mut g: SMatrix<T, N, N>) -> T {
    let mut det = T::one();
    for k in 0..N {
        let pivot = g[(k, k)];
        if pivot <= T::zero() {
            return T::zero();
        }
        det *= pivot;
        for i in k + 1..N {
            let f = g[(i, k)] / pivot;
            for c in k + 1..N {
                let x = g[(k, c)];
                g[(i, c)] -= f * x;
            }
        }
    }
    det
}

/// [`with_first_from`] whether or not joint 1 may be free: the second solve always.
fn with_first_turned<K: Kinematics<T, N> + ?Sized, T: RealField + Copy, const N: usize>(
    robot: &K,
    target: &Matrix4<T>,
    q_ref: &SVector<T, N>,
    held: Option<usize>,
    mut all: IkSolutions<T, N>,
    solve: impl FnOnce(&Matrix4<T>) -> IkSolutions<T, N>,
) -> IkSolutions<T, N> {
    if N == 0 || held == Some(0) {
        return all;
    }
    let mut turn = SVector::<T, N>::zeros();
    turn[0] = q_ref[0];
    let Some(back) = robot.fk(&SVector::zeros()).try_inverse().map(|k0_inv| robot.fk(&turn) * k0_inv).and_then(|d| d.try_inverse()) else {
        return all;
    };
    let limits = robot.joint_limits();
    let kinds = *all.kinds();
    for s in solve(&(back * target)).iter() {
        if let Some(q) = within_limits(&limits, &kinds, s + turn) {
            all.push(q, super::tolerance::merged());
        }
    }
    all
}

/// `q_ref` with joint `held` (if < N) at `q_free`: the reference of a held-joint
/// `ik_nearest_free`, whose held joint takes the representative nearest `q_free`.
pub(crate) fn holding<T: RealField + Copy, const N: usize>(q_ref: &SVector<T, N>, held: usize, q_free: T) -> SVector<T, N> {
    let mut r = *q_ref;
    if held < N {
        r[held] = q_free;
    }
    r
}

#[cfg(all(test, feature = "std"))]
mod tests {
    //! `ik_nearest` against the exhaustive nearest it shortcuts: the second solve for
    //! every target and the null motions of every solution.
    use super::*;
    use crate::kinematics::task::pose_error;
    use crate::model::chain::DhChain;
    use crate::model::sample::{configuration, Ranges};
    use crate::{DhTable, Joint, SplitMix64};

    fn table(name: &str) -> DhTable {
        DhTable::from_path(format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"))).unwrap()
    }

    /// The nearest of `all` (the solutions of `target`, by `solve`) with both steps
    /// taken whatever the solutions.
    fn exhaustive<const N: usize>(
        arm: &DhChain<f64, N>,
        target: &Matrix4<f64>,
        q_ref: &SVector<f64, N>,
        held: Option<usize>,
        solve: impl Fn(&Matrix4<f64>) -> IkSolutions<f64, N>,
    ) -> Option<SVector<f64, N>> {
        let all = with_first_turned(arm, target, q_ref, held, solve(target), &solve);
        let moved = all.iter().map(|s| toward(arm, all.kinds(), *s, q_ref, held));
        nearest_within_of(moved, all.kinds(), q_ref, &arm.joint_limits())
    }

    /// `ik_nearest` (`ik_nearest_free` with `held`) equals [`exhaustive`] at K(q) for
    /// q from `configs`, each with joints set to 0 and to 1e-9 one at a time and q5 at
    /// `wrist` (where N = 6), toward q + 10⁻³, q + 0.3 and a random q_ref.
    fn agrees<const N: usize>(
        arm: &DhChain<f64, N>,
        configs: &[SVector<f64, N>],
        held: Option<usize>,
        nearest: impl Fn(&Matrix4<f64>, &SVector<f64, N>) -> Option<SVector<f64, N>>,
        solve: impl Fn(&Matrix4<f64>) -> IkSolutions<f64, N>,
    ) -> usize {
        let mut rng = SplitMix64::new(3);
        let (mut checked, mut beside) = (0, 0);
        for q in configs {
            let mut qs = vec![*q];
            for i in (0..N).filter(|&i| held != Some(i)) {
                for x in [0.0, 1e-9, 1e-14] {
                    let mut v = *q;
                    v[i] = x;
                    qs.push(v);
                }
            }
            if N == 6 {
                for x in [0.0, 1e-9, 1e-13, 1e-15] {
                    let mut v = *q;
                    (v[3], v[4]) = (0.0, x);
                    qs.push(v);
                }
            }
            for q in qs {
                let target = arm.fk(&q);
                let random = SVector::from_fn(|i, _| if held == Some(i) { q[i] } else { rng.uniform(-3.0, 3.0) });
                for q_ref in [q.add_scalar(1e-3), q.add_scalar(0.3), random] {
                    // ik_nearest_free's reference: the held joint at q_free.
                    let q_ref = held.map_or(q_ref, |h| holding(&q_ref, h, q[h]));
                    let (got, want) = (nearest(&target, &q_ref), exhaustive(arm, &target, &q_ref, held, &solve));
                    if got != want {
                        // Beside a singularity (q5 = 1e-9) the angles are determined to
                        // about ε / sin q5 only, and the exhaustive second solve adds
                        // copies of the solutions that far off: either is the nearest.
                        let (g, w) = (got.unwrap(), want.unwrap());
                        let error = pose_error(&target, &arm.fk(&g)).amax();
                        assert!((g - w).amax() <= 1e-3 && error <= 1e-9 && singular(arm, &w, held), "q = {q}, q_ref = {q_ref}: {g} against {w}");
                        beside += 1;
                    }
                    checked += usize::from(want.is_some());
                }
            }
        }
        assert!(beside * 20 <= checked, "{beside} of {checked} beside a singularity");
        checked
    }

    /// Whether J(q) is singular as [`first_may_be_free`] tests it (q alone).
    fn singular<const N: usize>(arm: &DhChain<f64, N>, q: &SVector<f64, N>, held: Option<usize>) -> bool {
        let mut one = IkSolutions::new(arm.joints.map(|j| j.kind));
        one.push(*q, 0.0);
        first_may_be_free(arm, &one, held)
    }

    fn configs<const N: usize>(t: &DhTable, count: usize) -> Vec<SVector<f64, N>> {
        let mut rng = SplitMix64::new(17);
        (0..count).map(|_| SVector::from_iterator(configuration(t, &mut rng, Ranges::Limits))).collect()
    }

    fn agrees_on<const N: usize>(t: &DhTable, count: usize) -> usize {
        let arm = DhChain::<f64, N>::from_table(t).unwrap();
        let nearest = |target: &Matrix4<f64>, q_ref: &SVector<f64, N>| arm.ik_nearest(target, q_ref).unwrap();
        let kinds = arm.joints.map(|j| j.kind);
        agrees(&arm, &configs(t, count), None, nearest, |target| arm.ik_all(target).unwrap_or_else(|_| IkSolutions::new(kinds)))
    }

    #[test]
    fn nearest_is_the_exhaustive_nearest_on_the_families() {
        for (name, checked) in [
            ("puma560", agrees_on::<6>(&table("puma560"), 20)),
            ("ur5", agrees_on::<6>(&table("ur5"), 20)),
            ("scara", agrees_on::<4>(&table("scara"), 20)),
            ("so100", agrees_on::<5>(&table("so100"), 20)),
            ("planar3r", agrees_on::<3>(&table("planar3r"), 20)),
            ("stanford", agrees_on::<6>(&table("stanford"), 20)),
        ] {
            assert!(checked > 60, "{name}: {checked}");
        }
    }

    #[test]
    fn nearest_is_the_exhaustive_nearest_with_the_wrist_centre_on_axis_1() {
        // An elbow arm without shoulder offset: at q1 = 0 it moves in the x–z plane, and
        // q3 with x(o_4) = 0 (bisected) puts the wrist centre on axis 1; beside it
        // (q3 + 1e-9) joint 1 is determined.
        let t = DhTable::new("elbow", crate::Convention::Standard)
            .with_joints([
                Joint::revolute(0.0, 0.5, 0.0, core::f64::consts::FRAC_PI_2),
                Joint::revolute(0.0, 0.0, 0.4, 0.0),
                Joint::revolute(0.0, 0.0, 0.0, core::f64::consts::FRAC_PI_2),
                Joint::revolute(0.0, 0.4, 0.0, -core::f64::consts::FRAC_PI_2),
                Joint::revolute(0.0, 0.0, 0.0, core::f64::consts::FRAC_PI_2),
                Joint::revolute(0.0, 0.1, 0.0, 0.0),
            ])
            .unwrap();
        let arm = DhChain::<f64, 6>::from_table(&t).unwrap();
        let x4 = |q3: f64| arm.frames(&SVector::from([0.0, 0.3, q3, 0.0, 0.0, 0.0]))[3][(0, 3)];
        let (mut lo, mut hi) = (-2.5, -2.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if x4(mid).signum() == x4(lo).signum() { lo = mid } else { hi = mid }
        }
        let on_axis: Vec<_> = configs::<6>(&t, 15).into_iter().flat_map(|q| [0.0, 1e-9].map(|dq3| SVector::from([q[0], 0.3, lo + dq3, q[3], q[4], q[5]]))).collect();
        let nearest = |target: &Matrix4<f64>, q_ref: &SVector<f64, 6>| arm.ik_nearest(target, q_ref).unwrap();
        let solve = |target: &Matrix4<f64>| arm.ik_all(target).unwrap();
        assert!(agrees(&arm, &on_axis, None, nearest, solve) > 80);
    }

    #[test]
    fn nearest_free_is_the_exhaustive_nearest_on_the_iiwa() {
        let t = table("iiwa7");
        let arm = DhChain::<f64, 7>::from_table(&t).unwrap();
        for free in [0, 2] {
            let qs = configs::<7>(&t, 30);
            for q in &qs {
                let q_free = q[free];
                let nearest = |target: &Matrix4<f64>, q_ref: &SVector<f64, 7>| arm.ik_nearest_free(target, free, q_free, q_ref).unwrap();
                let solve = |target: &Matrix4<f64>| arm.ik_all_free(target, free, q_free).unwrap();
                assert!(agrees(&arm, core::slice::from_ref(q), Some(free), nearest, solve) > 0);
            }
        }
    }
}
