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

impl Inertial<f64> {
    /// The same parameters in scalar type `T` (a table's `f64` to a chain's `T`).
    #[must_use]
    pub fn cast<T: RealField + Copy>(&self) -> Inertial<T> {
        Inertial { mass: nalgebra::convert(self.mass), com: self.com.cast(), inertia: self.inertia.cast() }
    }
}
