//! [`is_rigid`]: whether a target is a finite rigid transform, what both closed-form
//! solvers check before they solve.

use nalgebra::{Matrix3, Matrix4, RealField};

/// Whether `t` is a finite rigid transform within √ε: rotation block orthonormal with
/// determinant 1, last row 0 0 0 1.
#[must_use]
pub fn is_rigid<T: RealField + Copy>(t: &Matrix4<T>) -> bool {
    if !t.iter().all(|x| x.is_finite()) {
        return false;
    }
    let r: Matrix3<T> = t.fixed_view::<3, 3>(0, 0).into_owned();
    let tol = super::tolerance::rigid();
    let last = t.fixed_view::<1, 4>(3, 0);
    (r.tr_mul(&r) - Matrix3::identity()).amax() <= tol
        && (r.determinant() - T::one()).abs() <= tol
        && last[0].abs() + last[1].abs() + last[2].abs() + (last[3] - T::one()).abs() <= tol
}
