//! The inverse-dynamics regressor: τ = Y(q, q̇, q̈) π, with π the 10 N standard inertial
//! parameters, per link k (m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz) in
//! link frame k about its origin ([`Inertial::standard_parameters`](crate::Inertial::standard_parameters), Pinocchio's order).
//!
//! The Newton–Euler regressor of Atkeson, An and Hollerbach (*Estimation of inertial
//! parameters of manipulator loads and links*, IJRR 5(3), 1986): the velocities and
//! accelerations of [`rnea`](super::rnea) (world frame, a_0 = (0, −g)) expressed in link
//! frame k, v_k = (ω, v), a_k = (ω̇, a), make the spatial force on link k linear in its π_k,
//! f_k = A_k π_k, with b = a + ω × v the acceleration of frame k's origin:
//!
//! ```text
//! column m:        (0, b)
//! columns m c:     (h × b,  ω̇ × h + ω × (ω × h))         for h = e_x, e_y, e_z
//! columns I_O:     (E ω̇ + ω × E ω,  0)                    for E the unit symmetric tensors
//! Y[j, 10 k + c] = s_j⁽ᵏ⁾ · A_k[:, c]   (j ≤ k, else 0)
//! ```
//!
//! s_j⁽ᵏ⁾ the twist of joint j in frame k: τ_j = s_j · Σ_{k≥j} f_k. Friction and motor
//! (rotor) inertia have no columns here. O(N²), no allocation; the generated code
//! differentiates its own Newton–Euler τ by π instead, and is checked against this.

use nalgebra::{Const, Dim, Matrix, Matrix3, Matrix4, RealField, SMatrix, SVector, StorageMut, Vector3};

use crate::dynamics::spatial::Spatial;
use crate::kinematics::Kinematics;
use crate::model::chain::DhChain;

/// Standard inertial parameters per link.
pub const LINK_PARAMETERS: usize = 10;

/// The storage handed to [`DhChain::regressor_into`] has the wrong number of columns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum RegressorError {
    /// The matrix has `found` columns where `expected` (10 N, or B) were needed.
    Columns {
        /// The columns needed.
        expected: usize,
        /// The columns given.
        found: usize,
    },
}

impl core::fmt::Display for RegressorError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Columns { expected, found } => {
                write!(f, "regressor storage has {found} columns; expected {expected}")
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for RegressorError {}

/// A world motion vector (linear part at the world origin) in the frame with pose `t`:
/// (Rᵀ ω, Rᵀ (v + ω × p)).
fn in_frame<T: RealField + Copy>(m: &Spatial<T>, t: &Matrix4<T>) -> Spatial<T> {
    let r = t.fixed_view::<3, 3>(0, 0);
    let p: Vector3<T> = t.fixed_view::<3, 1>(0, 3).into_owned();
    Spatial { angular: r.tr_mul(&m.angular), linear: r.tr_mul(&(m.linear + m.angular.cross(&p))) }
}

/// The unit symmetric tensor of inertia entry `e` in Pinocchio's order (xx, xy, yy, xz, yz, zz).
fn unit_tensor<T: RealField + Copy>(e: usize) -> Matrix3<T> {
    let (r, c) = [(0, 0), (0, 1), (1, 1), (0, 2), (1, 2), (2, 2)][e];
    Matrix3::from_fn(|i, j| if (i, j) == (r, c) || (i, j) == (c, r) { T::one() } else { T::zero() })
}

/// A_k: the spatial force on a body moving with v = (ω, v), a = (ω̇, a) (its own frame)
/// per standard parameter, the columns of the module's formulas.
fn force_columns<T: RealField + Copy>(v: &Spatial<T>, a: &Spatial<T>) -> [Spatial<T>; LINK_PARAMETERS] {
    let (w, wd) = (v.angular, a.angular);
    let b = a.linear + w.cross(&v.linear);
    core::array::from_fn(|c| match c {
        0 => Spatial { angular: Vector3::zeros(), linear: b },
        1..=3 => {
            let h = Vector3::ith(c - 1, T::one());
            Spatial { angular: h.cross(&b), linear: wd.cross(&h) + w.cross(&w.cross(&h)) }
        }
        _ => {
            let e = unit_tensor::<T>(c - 4);
            Spatial { angular: e * wd + w.cross(&(e * w)), linear: Vector3::zeros() }
        }
    })
}

/// Y(q, q̇, q̈) by blocks, gravity g in the world frame: block k is the N×10 of link k's
/// parameters, columns 10 k .. 10 k + 10 of Y (module docs). Fixed-size storage: no
/// heap, no_std, any N.
#[must_use]
pub fn regressor_blocks<T: RealField + Copy, const N: usize>(
    chain: &DhChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    qdd: &SVector<T, N>,
    g: &Vector3<T>,
) -> [SMatrix<T, N, LINK_PARAMETERS>; N] {
    let frames = chain.frames(q);
    let twists = chain.joint_twists(&frames).map(|(angular, linear)| Spatial { angular, linear });
    let mut blocks = [SMatrix::<T, N, LINK_PARAMETERS>::zeros(); N];
    let (mut v, mut a) = (Spatial::zero(), Spatial { angular: Vector3::zeros(), linear: -g });
    for k in 0..N {
        let s = twists[k];
        v += s * qd[k];
        a += s * qdd[k] + v.cross_motion(&s) * qd[k];
        let columns = force_columns(&in_frame(&v, &frames[k]), &in_frame(&a, &frames[k]));
        for (j, s_j) in twists.iter().enumerate().take(k + 1) {
            let s_j = in_frame(s_j, &frames[k]);
            for (c, f) in columns.iter().enumerate() {
                blocks[k][(j, c)] = s_j.dot(f);
            }
        }
    }
    blocks
}

impl<T: RealField + Copy, const N: usize> DhChain<T, N> {
    /// The regressor Y(q, q̇, q̈), N × 10 N, written into `y`, so that τ = Y π for the
    /// standard parameters π of [`DhChain::standard_parameters`] (by the Newton–Euler
    /// regressor of [`regressor`](crate::dynamics::regressor)). Into the caller's storage because its type,
    /// `SMatrix<T, N, {10 N}>`, cannot be written for a generic N on stable Rust: any
    /// nalgebra matrix with N rows and 10 N columns serves (an `SMatrix<T, 6, 60>`, a
    /// `DMatrix`, a view); the generated `regressor` returns its fixed size.
    ///
    /// ```
    /// use denavit_runtime::{DhChain, DhTable, Dynamics};
    /// use denavit_runtime::nalgebra::{SMatrix, SVector};
    ///
    /// let table = DhTable::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.toml")).unwrap();
    /// let puma = DhChain::<f64, 6>::from_table(&table).unwrap();
    /// let (q, qd, qdd) = (SVector::<f64, 6>::repeat(0.3), SVector::repeat(-0.2), SVector::repeat(0.5));
    /// let mut y = SMatrix::<f64, 6, 60>::zeros();
    /// puma.regressor_into(&q, &qd, &qdd, &mut y).unwrap();
    /// let pi = SVector::<f64, 60>::from_column_slice(puma.standard_parameters().as_flattened());
    /// assert!((y * pi - puma.inverse_dynamics(&q, &qd, &qdd)).amax() < 1e-12);
    /// ```
    ///
    /// # Errors
    /// [`RegressorError::Columns`] unless `y` has 10 N columns (`y` is then untouched).
    pub fn regressor_into<C: Dim, S: StorageMut<T, Const<N>, C>>(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        qdd: &SVector<T, N>,
        y: &mut Matrix<T, Const<N>, C, S>,
    ) -> Result<(), RegressorError> {
        let expected = LINK_PARAMETERS * N;
        if y.ncols() != expected {
            return Err(RegressorError::Columns { expected, found: y.ncols() });
        }
        for (k, block) in regressor_blocks(self, q, qd, qdd, &self.gravity).iter().enumerate() {
            y.fixed_columns_mut::<LINK_PARAMETERS>(LINK_PARAMETERS * k).copy_from(block);
        }
        Ok(())
    }

    /// The table's own standard parameters π, link by link
    /// ([`Inertial::standard_parameters`](crate::Inertial::standard_parameters)); zero for
    /// a link without inertial parameters. `.as_flattened()` is the π of τ = Y π.
    #[must_use]
    pub fn standard_parameters(&self) -> [[T; LINK_PARAMETERS]; N] {
        self.joints.map(|j| j.inertial.map_or([T::zero(); LINK_PARAMETERS], |l| l.standard_parameters()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::rnea;
    use crate::dynamics::test_chain::{rpr, state};
    use crate::model::table::Convention;

    #[test]
    fn regressor_times_parameters_is_newton_euler() {
        for convention in [Convention::Standard, Convention::Modified] {
            let c = rpr(convention);
            let (g, [q, qd, qdd]) = state();
            let blocks = regressor_blocks(&c, &q, &qd, &qdd, &g);
            let pi = c.standard_parameters();
            let tau: SVector<f64, 3> = blocks.iter().zip(&pi).map(|(y, p)| y * SVector::from(*p)).sum();
            let want = rnea::inverse_dynamics(&c, &q, &qd, &qdd, &g);
            assert!((tau - want).amax() < 1e-12 * (1.0 + want.amax()), "{convention:?}: {tau} vs {want}");
        }
    }

    #[test]
    fn wrong_storage_is_an_error() {
        let c = rpr(Convention::Standard);
        let z = SVector::zeros();
        let mut y = SMatrix::<f64, 3, 29>::zeros();
        assert_eq!(c.regressor_into(&z, &z, &z, &mut y), Err(RegressorError::Columns { expected: 30, found: 29 }));
    }
}
