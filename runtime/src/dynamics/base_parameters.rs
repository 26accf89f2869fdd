//! Base inertial parameters: the fewest linear combinations π_b = K π of the 10 N standard
//! parameters that determine τ, and the base regressor Y_b with τ = Y π = Y_b π_b (full
//! column rank, the model that identification can estimate).
//!
//! By Gautier's numerical method (M. Gautier, *Numerical calculation of the base inertial
//! parameters of robots*, J. Robotic Systems 8(4), 1991, and ICRA 1990): W, the
//! regressors stacked at [`STATES`] random states (q in [−π, π] rad or [−1, 1] m, q̇, q̈
//! in [−1, 1]), its columns scaled to unit norm, is factorised W = Q R with its columns
//! in a fixed priority order; a column with |R_ii| ≤ [`RANK_TOLERANCE`] is a combination of
//! those before it. So the independent columns I and the dependent D give
//!
//! ```text
//! W_D = W_I K_D      (least squares, exact up to rounding)
//! Y π = Y_I π_I + Y_D π_D = Y_I (π_I + K_D π_D),    Y_b = Y_I,   π_b = π_I + K_D π_D
//! ```
//!
//! The priority order is Khalil's (W. Khalil, E. Dombre, *Modeling, identification and
//! control of robots*, Hermes Penton 2002, on the base inertial parameters): links from the base, and within a link I_xx, I_xy,
//! I_xz, I_yz, I_zz, m c_x, m c_y before I_yy, m c_z, m, so that, as by Khalil's grouping
//! rules, the parameters kept are XX_j, XY_j, XZ_j, YZ_j, ZZ_j, MX_j, MY_j and YY_j, MZ_j,
//! M_j are regrouped onto them and link j − 1 (for a revolute joint j). A numeric method
//! rather than the rules, because it needs no case analysis of the geometry (parallel and
//! perpendicular axes, prismatic joints, the first axes against gravity, a base) and
//! finds every grouping the rules find; its coefficients are numbers in the table's
//! lengths (d_j, d_j², a_j d_j, …), snapped to exact 0 and ±1 where rounding is all
//! that separates them.
//!
//! Heap (W is 200 N × 10 N), so `std` only; the generated code carries the result as
//! constants and its `base_regressor` is no_std.

use std::string::String;
use std::vec::Vec;

use nalgebra::{Const, DMatrix, Dim, Matrix, RealField, SVector, StorageMut};

use super::regressor::{regressor_blocks, RegressorError, LINK_PARAMETERS};
use crate::model::chain::DhChain;
use crate::model::inertial::STANDARD_PARAMETER_NAMES;
use crate::model::sample::SplitMix64;

/// The random states stacked in W.
pub const STATES: usize = 200;

/// |R_ii| of a unit column at or below which it is dependent on the columns before it.
pub const RANK_TOLERANCE: f64 = 1e-8;

/// A column of W whose norm is at most this fraction of the largest column's is zero.
pub const ZERO_COLUMN: f64 = 1e-10;

/// Khalil's priority order within a link, as indices into the standard parameters
/// (m, mx, my, mz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz).
const PRIORITY: [usize; LINK_PARAMETERS] = [4, 5, 7, 8, 9, 1, 2, 6, 3, 0];

/// Base parameters of a chain: which standard parameter each stands for, and what it sums.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameters {
    /// The standard parameters, 10 N.
    pub standard: usize,
    /// Base parameter b is π_b[b] = Σ (i, k) in `combinations[b]` of k π_i; its first
    /// term is its own independent standard parameter with coefficient 1 (ascending
    /// standard index, so Y_b's columns are Y's in order).
    pub combinations: Vec<Vec<(usize, f64)>>,
}

/// x snapped to 0 or ±1 where it is within 1e-10 of them.
fn snapped(x: f64) -> f64 {
    [0.0, 1.0, -1.0].into_iter().find(|k| (x - k).abs() <= 1e-10).unwrap_or(x)
}

/// W of [`STATES`] random states, N rows a state.
fn stacked<const N: usize>(chain: &DhChain<f64, N>) -> DMatrix<f64> {
    let mut rng = SplitMix64::new(0x5EED_BA5E);
    let mut w = DMatrix::zeros(STATES * N, LINK_PARAMETERS * N);
    for s in 0..STATES {
        let q = SVector::<f64, N>::from_fn(|i, _| crate::sample::joint(&mut rng, chain.joints[i].kind, None));
        let [qd, qdd] = [0, 1].map(|_| SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0)));
        let mut y = w.rows_mut(s * N, N);
        for (k, block) in regressor_blocks(chain, &q, &qd, &qdd, &chain.gravity).iter().enumerate() {
            y.columns_mut(LINK_PARAMETERS * k, LINK_PARAMETERS).copy_from(block);
        }
    }
    w
}

/// The standard parameter indices in Khalil's priority order.
fn priority(n: usize) -> impl Iterator<Item = usize> {
    (0..n).flat_map(|k| PRIORITY.map(|p| LINK_PARAMETERS * k + p))
}

impl BaseParameters {
    /// The base parameters of `chain` by the module's method.
    #[must_use]
    pub fn of_chain<const N: usize>(chain: &DhChain<f64, N>) -> Self {
        let w = stacked(chain);
        let order: Vec<usize> = priority(N).collect();
        // A column at rounding level next to the largest (a tensor entry that a twist of
        // π/2, cos = 6e-17, leaves in the equations) is zero, not a unit column of noise.
        let norms: Vec<f64> = order.iter().map(|&i| w.column(i).norm()).collect();
        let floor = ZERO_COLUMN * norms.iter().fold(0.0, |a: f64, &b| a.max(b));
        let norms: Vec<f64> = norms.into_iter().map(|x| if x > floor { x } else { 0.0 }).collect();
        let scaled =
            DMatrix::from_fn(
                w.nrows(),
                order.len(),
                |r, c| if norms[c] > 0.0 { w[(r, order[c])] / norms[c] } else { 0.0 },
            );
        let r = scaled.clone().qr().r();
        let (kept, dropped): (Vec<usize>, Vec<usize>) =
            (0..order.len()).partition(|&c| r[(c, c)].abs() > RANK_TOLERANCE);
        let basis = DMatrix::from_fn(w.nrows(), kept.len(), |row, c| scaled[(row, kept[c])]);
        let rest = DMatrix::from_fn(w.nrows(), dropped.len(), |row, c| scaled[(row, dropped[c])]);
        // K_D of the scaled columns, least squares through the QR of W_I.
        let qr = basis.qr();
        let k = qr
            .r()
            .solve_upper_triangular(&(qr.q().transpose() * rest))
            .unwrap_or_else(|| DMatrix::zeros(kept.len(), dropped.len()));
        let mut combinations: Vec<Vec<(usize, f64)>> = kept
            .iter()
            .enumerate()
            .map(|(b, &c)| {
                let terms = dropped.iter().enumerate().filter_map(|(d, &cd)| {
                    let x = k[(b, d)];
                    (x.abs() > RANK_TOLERANCE).then(|| (order[cd], snapped(x * norms[cd] / norms[c])))
                });
                core::iter::once((order[c], 1.0)).chain(terms.filter(|t| t.1 != 0.0)).collect()
            })
            .collect();
        combinations.sort_by_key(|c| c[0].0);
        for c in &mut combinations {
            c[1..].sort_by_key(|t| t.0);
        }
        Self { standard: LINK_PARAMETERS * N, combinations }
    }

    /// B, the number of base parameters.
    #[must_use]
    pub fn count(&self) -> usize {
        self.combinations.len()
    }

    /// The standard parameter (index into π) each base parameter stands for: the columns
    /// of Y that Y_b keeps.
    #[must_use]
    pub fn independent(&self) -> Vec<usize> {
        self.combinations.iter().map(|c| c[0].0).collect()
    }

    /// π_b = K π of a standard π (10 N entries, as [`DhChain::standard_parameters`]
    /// flattened); missing entries count as 0.
    #[must_use]
    pub fn project<T: RealField + Copy>(&self, pi: &[T]) -> Vec<T> {
        let at = |i: usize| pi.get(i).copied().unwrap_or_else(T::zero);
        self.combinations
            .iter()
            .map(|c| c.iter().fold(T::zero(), |s, &(i, k)| s + at(i) * nalgebra::convert(k)))
            .collect()
    }

    /// Y_b(q, q̇, q̈), N × B, into `y`: the independent columns of
    /// [`DhChain::regressor_into`], so τ = Y_b π_b.
    ///
    /// # Errors
    /// [`RegressorError::Columns`] unless `y` has B columns.
    pub fn base_regressor_into<T: RealField + Copy, const N: usize, C: Dim, S: StorageMut<T, Const<N>, C>>(
        &self,
        chain: &DhChain<T, N>,
        (q, qd, qdd): (&SVector<T, N>, &SVector<T, N>, &SVector<T, N>),
        y: &mut Matrix<T, Const<N>, C, S>,
    ) -> Result<(), RegressorError> {
        if y.ncols() != self.count() {
            return Err(RegressorError::Columns { expected: self.count(), found: y.ncols() });
        }
        let blocks = regressor_blocks(chain, q, qd, qdd, &chain.gravity);
        for (b, terms) in self.combinations.iter().enumerate() {
            let i = terms.first().map_or(usize::MAX, |t| t.0);
            let block = blocks.get(i / LINK_PARAMETERS).map(|m| m.column(i % LINK_PARAMETERS).into_owned());
            y.set_column(b, &block.unwrap_or_else(SVector::zeros));
        }
        Ok(())
    }

    /// Base parameter b as its sum, `ZZ2 + 0.1865 M3 + 0.4318 MX3`, in the names of
    /// [`standard_name`], coefficients to 6 significant digits.
    #[must_use]
    pub fn describe(&self, b: usize) -> String {
        let mut out = String::new();
        for (t, &(i, k)) in self.combinations.get(b).into_iter().flatten().enumerate() {
            let name = standard_name(i);
            out += &match (t, k) {
                (0, _) => name,
                (_, 1.0) => format!(" + {name}"),
                (_, -1.0) => format!(" − {name}"),
                (_, k) if k < 0.0 => format!(" − {} {name}", significant(-k)),
                (_, k) => format!(" + {} {name}", significant(k)),
            };
        }
        out
    }
}

/// x to 6 significant digits, without trailing zeros.
fn significant(x: f64) -> String {
    // 0 and NaN (never a coefficient) would give no digits, not an overflow.
    let digits = (5.0 - x.abs().log10().floor()).clamp(0.0, 17.0) as usize;
    let s = format!("{x:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').into()
    } else {
        s
    }
}

/// The name of standard parameter i: its kind ([`STANDARD_PARAMETER_NAMES`]) and link,
/// from 1 (`Izz2`, `mx3`).
#[must_use]
pub fn standard_name(i: usize) -> String {
    format!("{}{}", STANDARD_PARAMETER_NAMES[i % LINK_PARAMETERS], i / LINK_PARAMETERS + 1)
}

impl<const N: usize> DhChain<f64, N> {
    /// The base parameters of this chain (module [`base_parameters`](crate::dynamics::base_parameters)).
    #[must_use]
    pub fn base_parameters(&self) -> BaseParameters {
        BaseParameters::of_chain(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::test_chain::{rpr, state};
    use crate::model::table::Convention;
    use crate::Dynamics;

    #[test]
    fn base_regressor_gives_tau() {
        let c = rpr(Convention::Modified);
        let base = c.base_parameters();
        assert!(base.count() < 30 && base.count() > 5, "{base:?}");
        let (_, [q, qd, qdd]) = state();
        let mut y = DMatrix::zeros(3, base.count());
        let mut view = y.fixed_rows_mut::<3>(0);
        base.base_regressor_into(&c, (&q, &qd, &qdd), &mut view).unwrap();
        let pi_b = base.project(c.standard_parameters().as_flattened());
        let tau = y * nalgebra::DVector::from_vec(pi_b);
        let want = c.inverse_dynamics(&q, &qd, &qdd);
        assert!((tau.fixed_rows::<3>(0) - want).amax() < 1e-10, "{tau} vs {want}");
    }

    #[test]
    fn names_and_sums_read_as_written() {
        assert_eq!(standard_name(19), "Izz2");
        let base = BaseParameters { standard: 20, combinations: vec![vec![(19, 1.0), (10, 0.186_451_24), (11, -1.0)]] };
        assert_eq!(base.describe(0), "Izz2 + 0.186451 m2 − mx2");
    }
}
