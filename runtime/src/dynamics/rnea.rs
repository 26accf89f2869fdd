//! The recursive Newton–Euler algorithm (spatial-vector form, Featherstone), all vectors
//! in the world frame about the world origin, so it serves both DH conventions and any
//! base alike: gravity, given in the world frame, needs no transformation.
//!
//! With s_k the twist of joint k ([`DhChain::joint_twist`]) and I_k the spatial inertia
//! of link k, from the fixed base (v_0 = 0, a_0 = (0, −g): gravity as an upward
//! acceleration of the base):
//!
//! ```text
//! forward,  k = 1..N:  v_k = v_{k−1} + s_k q̇_k
//!                      a_k = a_{k−1} + s_k q̈_k + v_k × s_k q̇_k
//!                      f_k = I_k a_k + v_k ×* I_k v_k
//! backward, k = N..1:  F_k = f_k + F_{k+1},   τ_k = s_kᵀ F_k
//! ```
//!
//! A link without inertial parameters counts as massless (I_k = 0).

use nalgebra::{RealField, SMatrix, SVector, Vector3};

use crate::dynamics::spatial::{Spatial, WorldLinks};
use crate::model::chain::DhChain;

/// One pass of the recursion at the configuration of `links`, base acceleration `a_0`.
fn recurse<T: RealField + Copy, const N: usize>(
    links: &WorldLinks<T, N>,
    qd: &SVector<T, N>,
    qdd: &SVector<T, N>,
    a_0: Spatial<T>,
) -> SVector<T, N> {
    let (mut v, mut a) = (Spatial::zero(), a_0);
    let f: [Spatial<T>; N] = core::array::from_fn(|k| {
        let s = links.twists[k];
        v += s * qd[k];
        a += s * qdd[k] + v.cross_motion(&s) * qd[k];
        let inertia = &links.inertias[k];
        inertia.apply(&a) + v.cross_force(&inertia.apply(&v))
    });
    let mut tau = SVector::zeros();
    let mut total = Spatial::zero();
    for k in (0..N).rev() {
        total += f[k];
        tau[k] = links.twists[k].dot(&total);
    }
    tau
}

/// a_0 = (0, −g): the base accelerating against gravity g (world frame).
fn base_acceleration<T: RealField + Copy>(g: &Vector3<T>) -> Spatial<T> {
    Spatial { angular: Vector3::zeros(), linear: -g }
}

/// Inverse dynamics τ = D(q) q̈ + C(q, q̇) q̇ + G(q) by one RNEA pass, gravity g in the
/// world frame. O(N).
#[must_use]
pub fn inverse_dynamics<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    qdd: &SVector<T, N>,
    g: &Vector3<T>,
) -> SVector<T, N> {
    recurse(&WorldLinks::new(chain, q), qd, qdd, base_acceleration(g))
}

/// The inertia matrix D(q) by columns: column i is τ(q, q̇ = 0, q̈ = e_i, g = 0). O(N²).
#[must_use]
pub fn mass_matrix<T: RealField + Copy, const N: usize>(chain: &DhChain<T, N>, q: &SVector<T, N>) -> SMatrix<T, N, N> {
    let links = WorldLinks::new(chain, q);
    let zero = SVector::zeros();
    let mut d = SMatrix::<T, N, N>::zeros();
    for i in 0..N {
        let e_i = SVector::from_fn(|r, _| if r == i { T::one() } else { T::zero() });
        d.set_column(i, &recurse(&links, &zero, &e_i, Spatial::zero()));
    }
    d
}

/// The Coriolis and centrifugal torques C(q, q̇) q̇ = τ(q, q̇, q̈ = 0, g = 0). O(N).
#[must_use]
pub fn coriolis_torques<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
) -> SVector<T, N> {
    recurse(&WorldLinks::new(chain, q), qd, &SVector::zeros(), Spatial::zero())
}

/// The gravity vector G(q) = τ(q, q̇ = 0, q̈ = 0, g), g in the world frame. O(N).
#[must_use]
pub fn gravity<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    g: &Vector3<T>,
) -> SVector<T, N> {
    let zero = SVector::zeros();
    recurse(&WorldLinks::new(chain, q), &zero, &zero, base_acceleration(g))
}
