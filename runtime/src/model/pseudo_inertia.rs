//! The pseudo-inertia matrix J_k of the lecture, from a link's mass, centre of mass and
//! inertia tensor about the centre of mass.

use nalgebra::{Matrix3, Matrix4, RealField};

use crate::model::inertial::Inertial;

/// The pseudo-inertia matrix J_k = ∫ p̄ p̄ᵀ dm (p̄ = [x, y, z, 1]ᵀ) of a link in its own
/// frame k, 4×4 symmetric:
///
/// ```text
/// J_k = [ Σ     m r ]    Σ = ∫ p pᵀ dm = ½ tr(I_o)·1 − I_o = ½ tr(I_c)·1 − I_c + m r rᵀ,
///       [ m rᵀ  m   ]    I_o = I_c + m (rᵀr·1 − r rᵀ)  (the inertia about the frame origin),
/// ```
///
/// with m the mass, r the centre of mass and I_c the inertia tensor about it (tensor
/// entries, I_xy = −∫xy dm). Nothing is divided by m: a massless link (m = 0) has
/// J_k = [½ tr(I_c)·1 − I_c, 0; 0, 0], whatever its centre of mass.
///
/// ```
/// use denavit_runtime::{pseudo_inertia::pseudo_inertia, Inertial};
/// use denavit_runtime::nalgebra::{Matrix3, Vector3};
/// // A point mass of 2 kg at (1, 0, 0): J = 2 p̄ p̄ᵀ.
/// let j = pseudo_inertia(&Inertial { mass: 2.0, com: Vector3::x(), inertia: Matrix3::zeros() });
/// assert_eq!((j[(0, 0)], j[(0, 3)], j[(3, 3)], j[(1, 1)]), (2.0, 2.0, 2.0, 0.0));
/// ```
#[inline]
#[must_use]
pub fn pseudo_inertia<T: RealField + Copy>(link: &Inertial<T>) -> Matrix4<T> {
    let (m, r, i_c) = (link.mass, link.com, link.inertia);
    let half = T::one() / (T::one() + T::one());
    let sigma: Matrix3<T> = Matrix3::from_diagonal_element(half * i_c.trace()) - i_c + r * r.transpose() * m;
    let mut j = Matrix4::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&sigma);
    j.fixed_view_mut::<3, 1>(0, 3).copy_from(&(r * m));
    j.fixed_view_mut::<1, 3>(3, 0).copy_from(&(r * m).transpose());
    j[(3, 3)] = m;
    j
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector3, Vector4};

    /// A rigid body of point masses: its m, r, I_c computed from the points, and J from
    /// its definition Σ m_p p̄ p̄ᵀ.
    fn points() -> [(f64, Vector3<f64>); 5] {
        [
            (1.0, Vector3::new(0.3, -0.2, 0.5)),
            (2.5, Vector3::new(-0.1, 0.4, 0.2)),
            (0.7, Vector3::new(0.6, 0.1, -0.3)),
            (1.2, Vector3::new(0.0, -0.5, 0.1)),
            (0.4, Vector3::new(0.2, 0.2, 0.9)),
        ]
    }

    #[test]
    fn pseudo_inertia_is_the_second_moment_of_the_mass() {
        let pts = points();
        let m: f64 = pts.iter().map(|p| p.0).sum();
        let r = pts.iter().fold(Vector3::zeros(), |s, p| s + p.1 * p.0) / m;
        // I_c = Σ m (|p−r|² 1 − (p−r)(p−r)ᵀ): tensor entries, off-diagonals −Σ m x y.
        let i_c = pts.iter().fold(Matrix3::zeros(), |s, (mp, p)| {
            let d = p - r;
            s + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *mp
        });
        let want = pts.iter().fold(Matrix4::zeros(), |s, (mp, p)| {
            let pb = Vector4::new(p.x, p.y, p.z, 1.0);
            s + pb * pb.transpose() * *mp
        });
        let got = pseudo_inertia(&Inertial { mass: m, com: r, inertia: i_c });
        assert!((got - want).abs().max() < 1e-14, "{got} vs {want}");
    }

    #[test]
    fn a_massless_link_has_only_the_second_moment_of_its_inertia() {
        // Corke's PUMA 560 link 1, and a centre-of-mass offset that must not matter.
        let i_c = Matrix3::from_diagonal(&Vector3::new(0.0, 0.35, 0.0));
        let j = pseudo_inertia(&Inertial { mass: 0.0, com: Vector3::new(0.3, -0.1, 0.2), inertia: i_c });
        let mut want = Matrix4::zeros();
        want.fixed_view_mut::<3, 3>(0, 0).copy_from(&Matrix3::from_diagonal(&Vector3::new(0.175, -0.175, 0.175)));
        assert_eq!(j, want);
    }
}
