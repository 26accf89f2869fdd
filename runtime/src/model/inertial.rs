//! [`Inertial`]: the inertial parameters of one link (mass, centre of mass, inertia
//! tensor), as a table holds them (`Inertial<f64>`) and as a chain computes with them
//! (`Inertial<T>`).

use nalgebra::{Matrix3, RealField, Vector3};

/// Mass m_i, centre of mass r_i and inertia tensor I_i of link i, about the centre of
/// mass, all in link frame i (SI units: kg, m, kg·m²).
///
/// The tensor holds tensor entries, as in URDF: I_xy = `inertia[(0, 1)]` = −∫xy dm.
///
/// ```
/// use denavit_runtime::Inertial;
/// // ixx iyy izz ixy ixz iyz, as a table file writes them.
/// let link = Inertial::new(2.0, [0.1, 0.0, 0.0], [0.01, 0.02, 0.03, 0.004, 0.005, 0.006]);
/// assert_eq!(link.inertia[(0, 1)], 0.004);
/// assert_eq!(link.inertia[(2, 1)], 0.006);
/// assert_eq!(link.inertia_entries(), [0.01, 0.02, 0.03, 0.004, 0.005, 0.006]);
/// assert_eq!(link.cast::<f32>().mass, 2.0_f32);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial<T: RealField + Copy> {
    /// Mass m_i.
    pub mass: T,
    /// Centre of mass r_i in link frame i.
    pub com: Vector3<T>,
    /// Inertia tensor about the centre of mass, in link frame i, symmetric.
    pub inertia: Matrix3<T>,
}

impl<T: RealField + Copy> Inertial<T> {
    /// The parameters from a table row's `mass`, `com` and
    /// `inertia = [ixx, iyy, izz, ixy, ixz, iyz]`: I = [[ixx, ixy, ixz], [ixy, iyy, iyz],
    /// [ixz, iyz, izz]].
    #[must_use]
    pub fn new(mass: T, com: [T; 3], [ixx, iyy, izz, ixy, ixz, iyz]: [T; 6]) -> Self {
        let inertia = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
        Self { mass, com: Vector3::from(com), inertia }
    }

    /// The tensor's entries `[ixx, iyy, izz, ixy, ixz, iyz]` as a table file writes them
    /// (the inverse of [`Inertial::new`] for a symmetric tensor).
    #[must_use]
    pub fn inertia_entries(&self) -> [T; 6] {
        let i = &self.inertia;
        [i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(0, 2)], i[(1, 2)]]
    }
}

/// The names of a link's 10 standard parameters in the order of
/// [`Inertial::standard_parameters`] (Pinocchio's `Inertia::toDynamicParameters`):
/// mass, first moment m c, and the inertia tensor's entries about the link frame's origin.
pub const STANDARD_PARAMETER_NAMES: [&str; 10] = ["m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"];

impl<T: RealField + Copy> Inertial<T> {
    /// The link's 10 standard (barycentric-free) parameters π = (m, m c_x, m c_y, m c_z,
    /// I_xx, I_xy, I_yy, I_xz, I_yz, I_zz), Pinocchio's order, in link frame i: the inertia
    /// about the frame's origin by the parallel-axis theorem, I_O = I_c + m (cᵀc 1 − c cᵀ)
    /// (tensor entries, I_xy = `I_O[(0, 1)]`). τ is linear in them (the regressor).
    ///
    /// ```
    /// use denavit_runtime::Inertial;
    /// let link = Inertial::new(2.0_f64, [0.1, 0.0, 0.2], [0.01, 0.02, 0.03, 0.0, 0.0, 0.0]);
    /// let pi = link.standard_parameters();
    /// assert_eq!(pi[..4], [2.0, 0.2, 0.0, 0.4]);
    /// assert!((pi[4] - (0.01 + 2.0 * 0.04)).abs() < 1e-15); // I_xx + m (c_y² + c_z²)
    /// assert!((pi[7] - (0.0 - 2.0 * 0.1 * 0.2)).abs() < 1e-15); // I_xz − m c_x c_z
    /// let back = Inertial::from_standard_parameters(&pi).standard_parameters();
    /// assert!(back.iter().zip(&pi).all(|(a, b)| (a - b).abs() < 1e-15));
    /// ```
    #[must_use]
    pub fn standard_parameters(&self) -> [T; 10] {
        let (m, c) = (self.mass, self.com);
        let i = self.inertia + (Matrix3::from_diagonal_element(c.norm_squared()) - c * c.transpose()) * m;
        [m, m * c.x, m * c.y, m * c.z, i[(0, 0)], i[(0, 1)], i[(1, 1)], i[(0, 2)], i[(1, 2)], i[(2, 2)]]
    }

    /// The inverse of [`Inertial::standard_parameters`]: c = h / m, I_c = I_O − m (cᵀc 1 − c cᵀ);
    /// a massless π (m = 0) gives c = 0 and I_c = I_O.
    #[must_use]
    pub fn from_standard_parameters(pi: &[T; 10]) -> Self {
        let [m, hx, hy, hz, ixx, ixy, iyy, ixz, iyz, izz] = *pi;
        let h = Vector3::new(hx, hy, hz);
        let com = if m > T::zero() { h / m } else { Vector3::zeros() };
        let i_o = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
        let inertia = i_o - (Matrix3::from_diagonal_element(com.norm_squared()) - com * com.transpose()) * m;
        Self { mass: m, com, inertia }
    }
}

impl Inertial<f64> {
    /// The same parameters in scalar type `T` (a table's `f64` to a chain's `T`).
    #[must_use]
    pub fn cast<T: RealField + Copy>(&self) -> Inertial<T> {
        Inertial { mass: nalgebra::convert(self.mass), com: self.com.cast(), inertia: self.inertia.cast() }
    }
}
