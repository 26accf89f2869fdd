//! Spatial vectors and inertias in the world frame, about the world origin (Featherstone's
//! notation), for [`rnea`](super::rnea) and [`crba`](super::crba): every quantity of every
//! link is expressed in the one frame, so the DH convention and the base only enter
//! through the link frames T_k and the joint twists.

use core::ops::{Add, AddAssign, Mul, Sub};

use nalgebra::{Matrix3, Matrix4, RealField, SVector, Vector3};

use crate::kinematics::Kinematics;
use crate::model::chain::DhChain;
use crate::model::inertial::Inertial;

/// A motion (ω, v) or force (n, f) vector, the linear part taken at the world origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Spatial<T: RealField + Copy> {
    pub(crate) angular: Vector3<T>,
    pub(crate) linear: Vector3<T>,
}

impl<T: RealField + Copy> Spatial<T> {
    pub(crate) fn zero() -> Self {
        Self { angular: Vector3::zeros(), linear: Vector3::zeros() }
    }

    /// The motion cross product v × m = (ω × ω_m, ω × v_m + v × ω_m).
    pub(crate) fn cross_motion(&self, m: &Self) -> Self {
        Self {
            angular: self.angular.cross(&m.angular),
            linear: self.angular.cross(&m.linear) + self.linear.cross(&m.angular),
        }
    }

    /// The force cross product v ×* f = (ω × n + v × f, ω × f).
    pub(crate) fn cross_force(&self, f: &Self) -> Self {
        Self {
            angular: self.angular.cross(&f.angular) + self.linear.cross(&f.linear),
            linear: self.angular.cross(&f.linear),
        }
    }

    /// The pairing of a motion and a force, ω·n + v·f (power).
    pub(crate) fn dot(&self, f: &Self) -> T {
        self.angular.dot(&f.angular) + self.linear.dot(&f.linear)
    }
}

impl<T: RealField + Copy> Add for Spatial<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self { angular: self.angular + o.angular, linear: self.linear + o.linear }
    }
}

impl<T: RealField + Copy> Sub for Spatial<T> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self { angular: self.angular - o.angular, linear: self.linear - o.linear }
    }
}

impl<T: RealField + Copy> AddAssign for Spatial<T> {
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<T: RealField + Copy> Mul<T> for Spatial<T> {
    type Output = Self;
    fn mul(self, s: T) -> Self {
        Self { angular: self.angular * s, linear: self.linear * s }
    }
}

/// A rigid body's spatial inertia about the world origin: mass m, first moment h = m c
/// (c the world centre of mass) and rotational inertia I_O = R I_c Rᵀ + m (cᵀc·1 − c cᵀ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SpatialInertia<T: RealField + Copy> {
    mass: T,
    first_moment: Vector3<T>,
    rotational: Matrix3<T>,
}

impl<T: RealField + Copy> SpatialInertia<T> {
    pub(crate) fn zero() -> Self {
        Self { mass: T::zero(), first_moment: Vector3::zeros(), rotational: Matrix3::zeros() }
    }

    /// The inertia of a link with parameters `link` (frame k) whose frame is `t_k`.
    pub(crate) fn of_link(link: &Inertial<T>, t_k: &Matrix4<T>) -> Self {
        let r = t_k.fixed_view::<3, 3>(0, 0);
        let c = r * link.com + t_k.fixed_view::<3, 1>(0, 3);
        let i_c = r * link.inertia * r.transpose();
        let cc = Matrix3::from_diagonal_element(c.norm_squared()) - c * c.transpose();
        Self { mass: link.mass, first_moment: c * link.mass, rotational: i_c + cc * link.mass }
    }

    /// σ = (|ω| √tr(I_O) + |v| √m)² for a motion s = (ω, v): a bound on the size of the
    /// terms of sᵀ I s = ωᵀ I_O ω + 2 ω·(h × v) + m |v|² (|h|² ≤ m tr(I_O)/2 by
    /// Cauchy–Schwarz), and so, times ε, on its rounding error.
    pub(crate) fn scale(&self, s: &Spatial<T>) -> T {
        let root = |x: T| x.max(T::zero()).sqrt();
        let r = s.angular.norm() * root(self.rotational.trace()) + s.linear.norm() * root(self.mass);
        r * r
    }

    /// The momentum I v = (I_O ω + h × v, m v − h × ω) of the body moving with v = (ω, v).
    pub(crate) fn apply(&self, v: &Spatial<T>) -> Spatial<T> {
        let h = self.first_moment;
        Spatial {
            angular: self.rotational * v.angular + h.cross(&v.linear),
            linear: v.linear * self.mass - h.cross(&v.angular),
        }
    }
}

impl<T: RealField + Copy> Add for SpatialInertia<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self {
            mass: self.mass + o.mass,
            first_moment: self.first_moment + o.first_moment,
            rotational: self.rotational + o.rotational,
        }
    }
}

/// The world-frame state of the links at one configuration q: the joint twists s_i and
/// the link inertias I_k (zero for a link without inertial parameters).
pub(crate) struct WorldLinks<T: RealField + Copy, const N: usize> {
    pub(crate) twists: [Spatial<T>; N],
    pub(crate) inertias: [SpatialInertia<T>; N],
}

impl<T: RealField + Copy, const N: usize> WorldLinks<T, N> {
    pub(crate) fn new(chain: &DhChain<T, N>, q: &SVector<T, N>) -> Self {
        let frames = chain.frames(q);
        Self {
            twists: chain.joint_twists(&frames).map(|(angular, linear)| Spatial { angular, linear }),
            inertias: core::array::from_fn(|k| {
                chain.joints[k]
                    .inertial
                    .as_ref()
                    .map_or_else(SpatialInertia::zero, |l| SpatialInertia::of_link(l, &frames[k]))
            }),
        }
    }
}
