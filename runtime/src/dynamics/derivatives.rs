//! The derivatives of inverse dynamics, ∂τ/∂q and ∂τ/∂q̇, by the recursive Newton–Euler
//! algorithm of [`rnea`](super::rnea) differentiated in tangent (forward) mode: each
//! column is one more pass that carries, beside every quantity x of the recursion, its
//! derivative δx along one direction (q_j or q̇_j). All vectors are in the world frame
//! about the world origin, so only two things depend on q_j, both for the links that
//! joint j carries: the twists s_k (k > j) and the inertias I_k (k ≥ j), whose
//! derivatives are those of a body moving with the twist s_j (Featherstone, *Rigid Body
//! Dynamics Algorithms*, §2.9; the analytical RNEA derivatives of Carpentier and
//! Mansard, RSS 2018, take the same derivatives in reverse order):
//!
//! ```text
//! ∂s_k/∂q_j = s_j × s_k                              (j < k, else 0)
//! ∂I_k/∂q_j · x = s_j ×* (I_k x) − I_k (s_j × x)     (j ≤ k, else 0)
//!
//! forward,  k = 1..N:  δv_k = δv_{k−1} + δs_k q̇_k + s_k δq̇_k
//!                      δa_k = δa_{k−1} + δs_k q̈_k + δv_k × s_k q̇_k + v_k × (δs_k q̇_k + s_k δq̇_k)
//!                      δf_k = δ(I_k a_k) + δv_k ×* I_k v_k + v_k ×* δ(I_k v_k)
//! backward, k = N..1:  δF_k = δf_k + δF_{k+1},   δτ_k = δs_k · F_k + s_k · δF_k
//! ```
//!
//! from δv_0 = δa_0 = 0 (the base acceleration −g is constant), with δq̇_k = 1 for the
//! direction q̇_k, else 0. ∂τ/∂q̈ is D(q) ([`crba`](super::crba)). O(N²) per matrix, no
//! allocation. The generated code differentiates its own recursion symbolically instead,
//! and is checked against this.

use nalgebra::{RealField, SMatrix, SVector, Vector3};

use crate::dynamics::spatial::{Spatial, SpatialInertia, WorldLinks};
use crate::model::chain::DhChain;

/// The direction a tangent pass differentiates along.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Direction {
    /// ∂/∂q_j.
    Position(usize),
    /// ∂/∂q̇_j.
    Velocity(usize),
}

/// δ(I_k x) = I_k δx + ∂I_k/∂q_j · x of link k along `direction`.
fn inertia_tangent<T: RealField + Copy, const N: usize>(
    links: &WorldLinks<T, N>,
    k: usize,
    direction: Direction,
    x: &Spatial<T>,
    dx: &Spatial<T>,
) -> Spatial<T> {
    let inertia: &SpatialInertia<T> = &links.inertias[k];
    let own = inertia.apply(dx);
    match direction {
        Direction::Position(j) if j <= k => {
            let s_j = links.twists[j];
            own + s_j.cross_force(&inertia.apply(x)) - inertia.apply(&s_j.cross_motion(x))
        }
        _ => own,
    }
}

/// The values of the recursion at one state, which every tangent pass reads: v_k, a_k,
/// I_k v_k and F_k = Σ_{m≥k} f_m.
struct Values<T: RealField + Copy, const N: usize> {
    v: [Spatial<T>; N],
    a: [Spatial<T>; N],
    iv: [Spatial<T>; N],
    total: [Spatial<T>; N],
}

impl<T: RealField + Copy, const N: usize> Values<T, N> {
    fn new(links: &WorldLinks<T, N>, qd: &SVector<T, N>, qdd: &SVector<T, N>, a_0: Spatial<T>) -> Self {
        let zero = Spatial::zero();
        let (mut v, mut a, mut iv, mut f) = ([zero; N], [zero; N], [zero; N], [zero; N]);
        let (mut v_k, mut a_k) = (zero, a_0);
        for k in 0..N {
            let s_qd = links.twists[k] * qd[k];
            v_k += s_qd;
            a_k += links.twists[k] * qdd[k] + v_k.cross_motion(&s_qd);
            let inertia = &links.inertias[k];
            (v[k], a[k], iv[k]) = (v_k, a_k, inertia.apply(&v_k));
            f[k] = inertia.apply(&a_k) + v_k.cross_force(&iv[k]);
        }
        let mut total = f;
        for k in (0..N.saturating_sub(1)).rev() {
            total[k] = total[k] + total[k + 1];
        }
        Self { v, a, iv, total }
    }
}

/// ∂τ/∂(direction): one tangent pass of the module's formulas over the `values` of the
/// recursion. Every tangent is zero on the links before the direction's joint j, so the
/// forward pass starts there, and below j the backward pass only carries δF_j.
fn tangent<T: RealField + Copy, const N: usize>(
    links: &WorldLinks<T, N>,
    values: &Values<T, N>,
    qd: &SVector<T, N>,
    qdd: &SVector<T, N>,
    direction: Direction,
) -> SVector<T, N> {
    let zero = Spatial::zero();
    let (Direction::Position(j) | Direction::Velocity(j)) = direction;
    let (mut dv, mut da) = (zero, zero);
    // δs_k and δf_k.
    let (mut ds, mut df) = ([zero; N], [zero; N]);
    for k in j..N {
        let (s, v) = (links.twists[k], values.v[k]);
        ds[k] = match direction {
            Direction::Position(j) if j < k => links.twists[j].cross_motion(&s),
            _ => zero,
        };
        let dqd_k = if direction == Direction::Velocity(k) { T::one() } else { T::zero() };
        let (s_qd, ds_qd) = (s * qd[k], ds[k] * qd[k] + s * dqd_k);
        dv += ds_qd;
        da += ds[k] * qdd[k] + dv.cross_motion(&s_qd) + v.cross_motion(&ds_qd);
        let d_iv = inertia_tangent(links, k, direction, &v, &dv);
        let d_ia = inertia_tangent(links, k, direction, &values.a[k], &da);
        df[k] = d_ia + dv.cross_force(&values.iv[k]) + v.cross_force(&d_iv);
    }
    let mut dtau = SVector::zeros();
    let mut d_total = zero;
    for k in (0..N).rev() {
        d_total += df[k];
        dtau[k] = ds[k].dot(&values.total[k]) + links.twists[k].dot(&d_total);
    }
    dtau
}

/// (∂τ/∂q, ∂τ/∂q̇) of inverse dynamics τ(q, q̇, q̈) at one state, gravity g in the world
/// frame, N×N each (column j the derivative along q_j, q̇_j): one Newton–Euler pass for
/// the values, then one tangent pass per column from joint j on (module docs). O(N²).
#[must_use]
pub fn inverse_dynamics_derivatives<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    qdd: &SVector<T, N>,
    g: &Vector3<T>,
) -> (SMatrix<T, N, N>, SMatrix<T, N, N>) {
    let links = WorldLinks::new(chain, q);
    let values = Values::new(&links, qd, qdd, Spatial { angular: Vector3::zeros(), linear: -g });
    let (mut dq, mut dqd) = (SMatrix::<T, N, N>::zeros(), SMatrix::<T, N, N>::zeros());
    for j in 0..N {
        dq.set_column(j, &tangent(&links, &values, qd, qdd, Direction::Position(j)));
        dqd.set_column(j, &tangent(&links, &values, qd, qdd, Direction::Velocity(j)));
    }
    (dq, dqd)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::rnea;
    use crate::dynamics::test_chain::{rpr, state};
    use crate::model::table::Convention;

    #[test]
    fn tangent_passes_are_the_derivatives_of_newton_euler() {
        for convention in [Convention::Standard, Convention::Modified] {
            let c = rpr(convention);
            let (g, [q, qd, qdd]) = state();
            let (dq, dqd) = inverse_dynamics_derivatives(&c, &q, &qd, &qdd, &g);
            let h = 1e-6;
            let tau = |q: &SVector<f64, 3>, qd: &SVector<f64, 3>| rnea::inverse_dynamics(&c, q, qd, &qdd, &g);
            for j in 0..3 {
                let e = SVector::<f64, 3>::ith(j, h);
                let fq = (tau(&(q + e), &qd) - tau(&(q - e), &qd)) / (2.0 * h);
                let fqd = (tau(&q, &(qd + e)) - tau(&q, &(qd - e))) / (2.0 * h);
                assert!((fq - dq.column(j)).amax() < 1e-7, "{convention:?} ∂τ/∂q_{j}: {fq} vs {}", dq.column(j));
                assert!((fqd - dqd.column(j)).amax() < 1e-7, "{convention:?} ∂τ/∂q̇_{j}: {fqd} vs {}", dqd.column(j));
            }
        }
    }
}
