//! The composite-rigid-body algorithm for the inertia matrix D(q), in the world frame
//! about the world origin (spatial vectors, as [`crate::dynamics::rnea`]).
//!
//! With s_i the twist of joint i and I_k the spatial inertia of link k, the composite
//! inertia of links k..N is I^c_k = Σ_{m≥k} I_m (all in one frame, so a plain sum), and
//!
//! ```text
//! D_ij = s_iᵀ I^c_max(i,j) s_j.
//! ```
//!
//! A link without inertial parameters counts as massless (I_k = 0).

use nalgebra::{RealField, SMatrix, SVector};

use crate::dynamics::spatial::{Spatial, SpatialInertia, WorldLinks};
use crate::model::chain::DhChain;

/// The inertia matrix D(q), D_ij = s_iᵀ I^c_max(i,j) s_j, N×N symmetric. O(N²).
#[must_use]
pub fn mass_matrix<T: RealField + Copy, const N: usize>(chain: &DhChain<T, N>, q: &SVector<T, N>) -> SMatrix<T, N, N> {
    composite_pass(chain, q, |_, _, _| ())
}

/// D(q) as [`mass_matrix`], and σ_j = (|ω_j| √tr(I_O) + |v_j| √m)² of the composite
/// inertia I^c_j (mass m, rotational inertia I_O about the world origin) and the twist
/// s_j = (ω_j, v_j): a bound on the size of the terms of D_jj = s_jᵀ I^c_j s_j. An entry
/// that is zero (joint j moves no mass) comes out of the world-frame sums as a rounding
/// residue of order ε σ_j, not as 0.
#[must_use]
pub fn mass_matrix_and_scales<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
) -> (SMatrix<T, N, N>, SVector<T, N>) {
    let mut scales = SVector::zeros();
    let d = composite_pass(chain, q, |j, composite, twist| scales[j] = composite.scale(twist));
    (d, scales)
}

/// The composite-rigid-body pass, calling `visit(j, I^c_j, s_j)` at each joint j.
fn composite_pass<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    mut visit: impl FnMut(usize, &SpatialInertia<T>, &Spatial<T>),
) -> SMatrix<T, N, N> {
    let links = WorldLinks::new(chain, q);
    let mut d = SMatrix::zeros();
    let mut composite = SpatialInertia::zero();
    for j in (0..N).rev() {
        composite = composite + links.inertias[j];
        visit(j, &composite, &links.twists[j]);
        let f = composite.apply(&links.twists[j]);
        for i in 0..=j {
            let dij = links.twists[i].dot(&f);
            d[(i, j)] = dij;
            d[(j, i)] = dij;
        }
    }
    d
}
