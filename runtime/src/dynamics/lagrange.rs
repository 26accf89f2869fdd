//! Euler–Lagrange dynamics as in the lecture (§8): D, C and G from the pseudo-inertia
//! matrices J_k and the derivatives of the link frames T_k = A_0^k = base·A_1⋯A_k (world
//! frame).
//!
//! The derivatives come from the derivative operators Q_i of the joints: standard DH
//! has ∂A_i/∂q_i = Q_i A_i, modified DH ∂A_i/∂q_i = A_i Q_i, so in both conventions
//!
//! ```text
//! ∂T_k/∂q_i = U_i Q_i U_i⁻¹ T_k = Δ_i T_k                    (i ≤ k, else 0)
//! ∂²T_k/∂q_i∂q_j = Δ_min(i,j) Δ_max(i,j) T_k                  (max(i,j) ≤ k, else 0)
//! ```
//!
//! with U_i the frame on joint axis i (T_{i−1} standard, T_i modified) and Δ_i its world
//! twist ([`DhChain::joint_twist`]). The lecture's sums over the links k are taken inside
//! the traces through the composite pseudo-inertias S_m = Σ_{k≥m} T_k J_k T_kᵀ (world
//! frame), which is the same sum regrouped: tr(Δ_i T_k J_k T_kᵀ Δ_jᵀ) summed over
//! k ≥ max(i, j) is tr(Δ_i S_max(i,j) Δ_jᵀ).
//!
//! A link without inertial parameters counts as massless (J_k = 0), so a chain without
//! any has D = C = 0 and G = 0.
//!
//! Every function here is O(N²) or O(N³) 4×4 products, no allocation; for the fast ones
//! see [`crate::dynamics::rnea`] and [`crate::dynamics::crba`].

use nalgebra::{Matrix4, RealField, SMatrix, SVector, Vector3};

use crate::kinematics::Kinematics;
use crate::model::chain::DhChain;
use crate::model::pseudo_inertia::pseudo_inertia;

/// The per-configuration terms every Lagrange quantity is built from.
struct Terms<T: RealField + Copy, const N: usize> {
    /// Δ_i, the world derivative operator of joint i.
    delta: [Matrix4<T>; N],
    /// S_m = Σ_{k≥m} T_k J_k T_kᵀ.
    composite: [Matrix4<T>; N],
}

impl<T: RealField + Copy, const N: usize> Terms<T, N> {
    fn new(chain: &DhChain<T, N>, q: &SVector<T, N>) -> Self {
        let frames = chain.frames(q);
        let delta = chain.joint_twists(&frames).map(operator);
        let mut composite = [Matrix4::zeros(); N];
        let mut s = Matrix4::zeros();
        for k in (0..N).rev() {
            if let Some(inertial) = &chain.joints[k].inertial {
                s += frames[k] * pseudo_inertia(inertial) * frames[k].transpose();
            }
            composite[k] = s;
        }
        Self { delta, composite }
    }

    /// tr(A S_m Bᵀ), the Frobenius product of A S_m with B.
    fn trace(&self, a: &Matrix4<T>, m: usize, b: &Matrix4<T>) -> T {
        (a * self.composite[m]).dot(b)
    }
}

/// Δ = `[[ω]×, v; 0, 0]`, the 4×4 form of a twist (ω, v).
fn operator<T: RealField + Copy>((w, v): (Vector3<T>, Vector3<T>)) -> Matrix4<T> {
    let mut d = Matrix4::zeros();
    d.fixed_view_mut::<3, 3>(0, 0).copy_from(&w.cross_matrix());
    d.fixed_view_mut::<3, 1>(0, 3).copy_from(&v);
    d
}

/// The inertia matrix D(q), D_ij = Σ_{k≥max(i,j)} tr(∂T_k/∂q_i J_k (∂T_k/∂q_j)ᵀ), N×N.
#[must_use]
pub fn mass_matrix<T: RealField + Copy, const N: usize>(chain: &DhChain<T, N>, q: &SVector<T, N>) -> SMatrix<T, N, N> {
    let t = Terms::new(chain, q);
    let mut d = SMatrix::zeros();
    for i in 0..N {
        for j in i..N {
            let dij = t.trace(&t.delta[i], j, &t.delta[j]);
            d[(i, j)] = dij;
            d[(j, i)] = dij;
        }
    }
    d
}

/// The gravity vector G_i = −Σ_{k≥i} m_k ḡᵀ (∂T_k/∂q_i) r̄_k with ḡ = [g; 0] (world
/// frame) and r̄_k = [r_k; 1], which is ∂V/∂q_i for V = −Σ m_k gᵀ p_k. The sum is
/// ḡᵀ Δ_i S_i e_4, the 4th column of S_i being Σ_{k≥i} m_k T_k r̄_k.
#[must_use]
pub fn gravity<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    g: &Vector3<T>,
) -> SVector<T, N> {
    let t = Terms::new(chain, q);
    SVector::from_fn(|i, _| {
        let dp = t.delta[i] * t.composite[i].column(3);
        -g.dot(&dp.xyz())
    })
}

/// The derivatives ∂D/∂q_l of the inertia matrix, l = 1..N, analytic:
/// ∂D_ij/∂q_l = F(i, l, j) + F(j, l, i), with
/// F(a, b, c) = Σ_k tr(∂²T_k/∂q_a∂q_b J_k (∂T_k/∂q_c)ᵀ) = tr(Δ_min(a,b) Δ_max(a,b) S_max(a,b,c) Δ_cᵀ).
#[must_use]
pub fn mass_matrix_derivatives<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
) -> [SMatrix<T, N, N>; N] {
    let t = Terms::new(chain, q);
    let pairs: [[Matrix4<T>; N]; N] =
        core::array::from_fn(|a| core::array::from_fn(|b| t.delta[a.min(b)] * t.delta[a.max(b)]));
    let f = |a: usize, b: usize, c: usize| t.trace(&pairs[a][b], a.max(b).max(c), &t.delta[c]);
    core::array::from_fn(|l| SMatrix::from_fn(|i, j| f(i, l, j) + f(j, l, i)))
}

/// The Christoffel symbols c_ijk = ½ (∂D_ij/∂q_k + ∂D_ik/∂q_j − ∂D_jk/∂q_i), from
/// [`mass_matrix_derivatives`], as N matrices: `c[k][(i, j)]` = c_ijk, so that
/// C(q, q̇) = Σ_k `c[k]` q̇_k. Symmetric in j and k.
#[must_use]
pub fn christoffel_symbols<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
) -> [SMatrix<T, N, N>; N] {
    let dd = mass_matrix_derivatives(chain, q);
    let half = T::one() / (T::one() + T::one());
    core::array::from_fn(|k| SMatrix::from_fn(|i, j| half * (dd[k][(i, j)] + dd[j][(i, k)] - dd[i][(j, k)])))
}

/// The Coriolis and centrifugal matrix in the Christoffel form, C_ij = Σ_k c_ijk q̇_k with
/// the [`christoffel_symbols`] c_ijk; Ḋ − 2C is skew-symmetric.
#[must_use]
pub fn coriolis<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
) -> SMatrix<T, N, N> {
    let c = christoffel_symbols(chain, q);
    SMatrix::from_fn(|i, j| (0..N).fold(T::zero(), |s, k| s + c[k][(i, j)] * qd[k]))
}

/// The Christoffel C(q, q̇) of [`coriolis`], summed faster: the Christoffel combination of
/// the ∂D of [`mass_matrix_derivatives`] simplifies to c_ijk = F(j, k, i), so
///
/// ```text
/// C_ij = Σ_k q̇_k tr(Δ_min(j,k) Δ_max(j,k) S_max(i,j,k) Δ_iᵀ) = tr((Y_jm S_m + Z_jm) Δ_iᵀ),
/// m = max(i, j),  Y_jm = Σ_{k≤m} q̇_k Δ_min(j,k) Δ_max(j,k),  Z_jm = Σ_{k>m} q̇_k Δ_min(j,k) Δ_max(j,k) S_k,
/// ```
///
/// with prefix and suffix sums over k: O(N²) 4×4 products instead of O(N³).
#[must_use]
pub fn coriolis_summed<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
) -> SMatrix<T, N, N> {
    let t = Terms::new(chain, q);
    let mut c = SMatrix::zeros();
    for j in 0..N {
        let p_j = |k: usize| t.delta[j.min(k)] * t.delta[j.max(k)] * qd[k];
        let mut prefix = Matrix4::zeros();
        let y: [Matrix4<T>; N] = core::array::from_fn(|m| {
            prefix += p_j(m);
            prefix
        });
        let mut z = [Matrix4::zeros(); N];
        let mut suffix = Matrix4::zeros();
        for m in (0..N).rev() {
            z[m] = suffix;
            suffix += p_j(m) * t.composite[m];
        }
        let below = y[j] * t.composite[j] + z[j];
        for i in 0..N {
            let m = i.max(j);
            let sum = if m == j { below } else { y[m] * t.composite[m] + z[m] };
            c[(i, j)] = sum.dot(&t.delta[i]);
        }
    }
    c
}

/// Inverse dynamics τ = D(q) q̈ + C(q, q̇) q̇ + G(q), gravity g in the world frame.
#[must_use]
pub fn inverse_dynamics<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    qdd: &SVector<T, N>,
    g: &Vector3<T>,
) -> SVector<T, N> {
    mass_matrix(chain, q) * qdd + coriolis(chain, q, qd) * qd + gravity(chain, q, g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::test_chain::rpr;
    use crate::model::table::Convention;

    /// ∂T_k/∂q_i = Δ_i T_k against central differences of the frames, both conventions.
    #[test]
    fn delta_is_the_derivative_of_the_frames() {
        for convention in [Convention::Standard, Convention::Modified] {
            let c = rpr(convention);
            let q = SVector::from([0.4, 0.3, -0.8]);
            let t = Terms::new(&c, &q);
            let frames = c.frames(&q);
            let h = 1e-6;
            for i in 0..3 {
                let e = SVector::<f64, 3>::ith(i, h);
                let (fp, fm) = (c.frames(&(q + e)), c.frames(&(q - e)));
                for k in 0..3 {
                    let fd = (fp[k] - fm[k]) / (2.0 * h);
                    let want = if i <= k { t.delta[i] * frames[k] } else { Matrix4::zeros() };
                    assert!((fd - want).abs().max() < 1e-8, "{convention:?} i={i} k={k}");
                }
            }
        }
    }
}
