//! 5R arms with a pan, three parallel pitch axes and a roll (the SO-100 class): axes
//! 2 ∥ 3 ∥ 4 along h, axis 1 not along h, axis 5 normal to h. The arm's plane is normal
//! to h; it turns with q_1 (its normal n = R_1 h), and the roll axis stays parallel to it.
//!
//! With E = Δ_1 ⋯ Δ_5 and w the foot of the tool point on axis 5 at q = 0 (Δ_5 fixes w),
//! the target T gives w_T = T K(0)⁻¹ w and the roll axis a_T = R_E h_5 (R_E = R_T R_0ᵀ):
//! - Δ_2 Δ_3 Δ_4 keep the component along h, so h · Δ_1⁻¹ w_T = h · w gives q_1
//!   ([`sp4`], up to 2: with the arm's plane through axis 1 these are q_1 and q_1 + π,
//!   the arm reaching over the base). With w_T on axis 1 (within [`on_axis`]`(eps)` of
//!   the arm's size) the position leaves q_1 free, and the plane must hold a_T instead:
//!   h · R_1ᵀ a_T = h · h_5. When the arm's plane holds axis 1 (axis 1 normal to h, no
//!   offset along h: the SO-100) both pans share that plane (n and −n), and both are
//!   taken; beside axis 1 the pans' planes differ, and the one whose plane needs the
//!   least rotation to hold a_T ((a_T · n)² least) is taken (both on a tie): the other
//!   pan's plane cannot hold a roll axis the first reaches, so a target K(q) keeps q's.
//! - The arm reaches only roll axes a ⊥ n. The target is replaced by T_c, T turned about
//!   w_T by the least rotation C that takes a_T to a_c, its unit projection onto the
//!   plane (R_1 h_5 if a_T ∥ n: the pitch is then free and θ = 0 taken; through axis 1
//!   both pans take the first's a_c): [`turned_into_reach`]. So T_c = T when T is in
//!   reach; a candidate is checked against T, and where it misses T against its T_c:
//!   the task is the position of w, the pitch of the roll axis in the plane and the roll.
//! - R_2 R_3 R_4 = R(h, θ) with θ = Σ s_i q_i (s_i = h_i · h = ±1): R(h, θ) h_5 =
//!   R_1ᵀ a_c gives θ ([`sp1`]), and R_5 h = (R_1 R(h, θ))ᵀ C R_E h gives q_5 ([`sp1`]).
//! - F = Δ_2 Δ_3 Δ_4 takes w to Δ_1⁻¹ w_T, so F c_4 = Δ_1⁻¹ w_T − R(h, θ) (w − c_4):
//!   |Δ_3 c_4 − c_2| = |F c_4 − c_2| gives q_3 (subproblem 3, up to 2: the elbow), q_2
//!   follows ([`sp1`]) and q_4 = s_4 (θ − s_2 q_2 − s_3 q_3), as for the UR family.
//!
//! Up to 2 × 2 = 4 solutions.
use nalgebra::{Matrix3, Matrix4, RealField, SVector, Vector3};

use super::family::Geometry;
use super::parallel::elbow;
use super::subproblems::{normal_part, on_axis, rotation, sp1, sp4};

/// The candidates, each with (w_T, a_T, a_c) and sin² of the angle from a_T to a_c: T
/// turned about w_T taking a_T to a_c ([`turned_into_reach`]) is what it reproduces where
/// it misses T itself (at most 4; 8 for a calibrated table's pans near axis 1).
pub(crate) type Candidates<T, const N: usize> = heapless::Vec<(SVector<T, N>, [Vector3<T>; 3], T), 8>;

/// Whether a candidate that misses the target itself is checked against the target
/// turned into reach: when that turn's angle β is beyond what the acceptance keeps,
/// sin² β > min(1e4 ε, 1e-5)² (a smaller turn changes nothing the acceptance sees).
#[inline]
#[must_use]
pub fn worth_turning<T: RealField + Copy>(sin2: T) -> bool {
    let keep = super::tolerance::reproduces::<T>();
    sin2 > keep * keep
}

/// The least rotation C taking the unit vector a to the unit vector b (a · b > −1):
/// C x = x + v × x + v × (v × x) / (1 + a · b), v = a × b.
struct LeastTurn<T: RealField + Copy> {
    v: Vector3<T>,
    k: T,
}

impl<T: RealField + Copy> LeastTurn<T> {
    fn new(a: &Vector3<T>, b: &Vector3<T>) -> Self {
        Self { v: a.cross(b), k: T::one() / (T::one() + a.dot(b)) }
    }

    fn apply(&self, x: &Vector3<T>) -> Vector3<T> {
        let vx = self.v.cross(x);
        x + vx + self.v.cross(&vx) * self.k
    }
}

/// `target` turned about the point `w` by the least rotation C that takes the unit
/// vector `a_t` to the unit vector `a_c` (a_t · a_c > −1): C x = x + v × x + v × (v × x)
/// / (1 + a_t · a_c), v = a_t × a_c; the rotation C R_T, the position w + C (p_T − w).
/// What a pan–pitch–roll candidate reproduces of a target out of reach (w_T the tool
/// point's foot on the roll axis, a_T the roll axis, a_c its unit projection onto the
/// arm's plane: [`IkFamily::PanPitchRoll`]); the generated solver calls it too.
///
/// ```
/// use denavit_runtime::closed_form::turned_into_reach;
/// use denavit_runtime::nalgebra::{Matrix4, Vector3};
/// // x turned onto y about the point (1, 0, 0): a quarter turn about z.
/// let t = turned_into_reach(&Matrix4::identity(), &Vector3::x(), &Vector3::x(), &Vector3::y());
/// let want = Matrix4::new(0.0, -1.0, 0.0, 1.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
/// assert!((t - want).amax() < 1e-15);
/// ```
///
/// [`IkFamily::PanPitchRoll`]: super::IkFamily::PanPitchRoll
#[must_use]
pub fn turned_into_reach<T: RealField + Copy>(target: &Matrix4<T>, w: &Vector3<T>, a_t: &Vector3<T>, a_c: &Vector3<T>) -> Matrix4<T> {
    let c = LeastTurn::new(a_t, a_c);
    let mut out = Matrix4::identity();
    for j in 0..3 {
        let column: Vector3<T> = target.fixed_view::<3, 1>(0, j).into_owned();
        out.fixed_view_mut::<3, 1>(0, j).copy_from(&c.apply(&column));
    }
    let p: Vector3<T> = target.fixed_view::<3, 1>(0, 3).into_owned();
    out.fixed_view_mut::<3, 1>(0, 3).copy_from(&(w + c.apply(&(p - w))));
    out
}

/// Every candidate for `target`, with (w_T, a_T, a_c); `w` the foot of the tool point on
/// axis 5, `through_axis_1` whether the arm's plane holds axis 1. `calibrated`: the
/// nominal closed form of a calibrated table, whose pans near axis 1 (w_T within `eps`
/// of the arm's size) come from both the position and the roll axis, since there the
/// real arm's plane, off axis 1 by the calibration, may turn far from the nominal's.
pub(crate) fn solve<T: RealField + Copy, const N: usize>(
    g: &Geometry<T, N>,
    w: &Vector3<T>,
    through_axis_1: bool,
    target: &Matrix4<T>,
    eps: T,
    calibrated: bool,
) -> Candidates<T, N> {
    let mut out = Candidates::new();
    let (h, c) = (&g.h, &g.c);
    let axis = h[1];
    let r_t: Matrix3<T> = target.fixed_view::<3, 3>(0, 0).into_owned();
    let p_t: Vector3<T> = target.fixed_view::<3, 1>(0, 3).into_owned();
    let r_0: Matrix3<T> = g.m.fixed_view::<3, 3>(0, 0).into_owned();
    let p_0: Vector3<T> = g.m.fixed_view::<3, 1>(0, 3).into_owned();
    let r_e = r_t * r_0.transpose();
    let w_t = p_t + r_e * (w - p_0);
    let a_t = r_e * h[4];
    let from1 = w_t - c[0];
    let off = normal_part(&h[0], &from1).norm();
    let near = if calibrated { eps } else { on_axis(eps) };
    let by_point = (off > on_axis(eps) * g.scale).then(|| (from1, axis.dot(&(w - c[0]))));
    let by_axis = (off <= near * g.scale).then(|| (a_t, axis.dot(&h[4])));
    for (x, d) in by_point.into_iter().chain(by_axis) {
        let q1s = sp4(&h[0], &axis, &x, d, eps);
        pans(g, w, through_axis_1, &q1s, [&w_t, &a_t, &(r_e * axis)], eps, &mut out);
    }
    out
}

/// The candidates of the pans `q1s` (the roots of one subproblem 4): the pitch θ and q5
/// ([`sp1`]), then the elbow. With the plane beside axis 1, the pan whose plane needs
/// the least rotation to hold a_T (sin² of it, (a_T · n)², least); through axis 1 both
/// pans share one plane, and the first pan's a_c. `at` is (w_T, a_T, R_E h).
fn pans<T: RealField + Copy, const N: usize>(
    g: &Geometry<T, N>,
    w: &Vector3<T>,
    through_axis_1: bool,
    q1s: &[T],
    [w_t, a_t, r_e_h]: [&Vector3<T>; 3],
    eps: T,
    out: &mut Candidates<T, N>,
) {
    let (h, c) = (&g.h, &g.c);
    let axis = h[1];
    let tilt = |q1: T| {
        let n = rotation(&h[0], q1) * axis;
        n.dot(a_t) * n.dot(a_t)
    };
    let least = q1s.iter().map(|&q1| tilt(q1)).fold(T::one(), |a, b| a.min(b));
    let mut shared = None;
    for &q1 in q1s.iter().filter(|&&q1| through_axis_1 || tilt(q1) <= least) {
        let sin2 = tilt(q1);
        let r1 = rotation(&h[0], q1);
        let a_c = shared.unwrap_or_else(|| {
            let n = r1 * axis;
            let a_in = a_t - n * n.dot(a_t);
            let len = a_in.norm();
            if len > on_axis(eps) {
                a_in / len
            } else {
                r1 * h[4]
            }
        });
        if through_axis_1 {
            shared = Some(a_c);
        }
        let turn = LeastTurn::new(a_t, &a_c);
        let theta = sp1(&axis, &h[4], &(r1.transpose() * a_c), eps);
        let r_theta = rotation(&axis, theta);
        let q5 = sp1(&h[4], &axis, &(r_theta.transpose() * (r1.transpose() * turn.apply(r_e_h))), eps);
        let f_c4 = r1.transpose() * (w_t - c[0]) + c[0] - r_theta * (w - c[3]);
        for [q2, q3, q4] in elbow(g, theta, &f_c4, eps) {
            let mut q = SVector::<T, N>::zeros();
            for (slot, value) in q.iter_mut().zip([q1, q2, q3, q4, q5]) {
                *slot = value;
            }
            let _ = out.push((q, [*w_t, *a_t, a_c], sin2));
        }
    }
}
