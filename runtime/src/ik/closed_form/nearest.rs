//! The solution nearest to a reference, with the free angle of a singularity taken from
//! it: where two revolute axes are one line (the spherical wrist at q5 = 0, axes 4 and
//! 6), only a combination of their angles is determined, and `ik_all` gives the other
//! as 0; `ik_nearest` moves along that exact null motion toward `q_ref`. Where joint 1
//! is free (the wrist centre on its axis), `ik_nearest` also solves the target turned
//! back by q_ref's q1, so that q1 comes from `q_ref`. Each solution is then turned to
//! its representative nearest `q_ref` within the limits (`turns.rs`).

use nalgebra::{Matrix4, RealField, SVector};

use super::turns::within_limits;
use super::solutions::{wrap_angle, IkSolutions};
use crate::kinematics::Kinematics;
use crate::model::table::JointKind;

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
    let tol = T::default_epsilon() * nalgebra::convert(100.0);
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
    #[must_use]
    pub fn nearest_of<K: Kinematics<T, N> + ?Sized>(&self, robot: &K, q_ref: &SVector<T, N>, held: Option<usize>) -> Option<SVector<T, N>> {
        let mut moved = IkSolutions::new(*self.kinds());
        for s in self.iter() {
            moved.items[moved.len] = toward(robot, self.kinds(), *s, q_ref, held);
            moved.len += 1;
        }
        moved.nearest_within(q_ref, &robot.joint_limits())
    }
}

/// `all` (the solutions of `target`) with the solutions of Δ_1(r)⁻¹ `target` turned
/// back by r = `q_ref[0]` on joint 1, those within the limits (`solve` is the robot's
/// solver): K(q + r e_1) = Δ_1(r) K(q), so each is a solution of `target` too, and where
/// joint 1 is free (the wrist centre on axis 1, where the solver takes q1 = 0) they have
/// q1 = r. Δ_1(r) = K(r e_1) K(0)⁻¹. Joint `held` (if 0) is not turned.
pub(crate) fn with_first_from<K: Kinematics<T, N> + ?Sized, T: RealField + Copy, const N: usize>(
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
            all.push(q, T::default_epsilon().sqrt() * nalgebra::convert(10.0));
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
