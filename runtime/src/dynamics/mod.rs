//! Dynamics: the [`Dynamics`] trait, D(q) q̈ + C(q, q̇) q̇ + G(q) = τ (`interface.rs`),
//! and one algorithm a file: Euler–Lagrange from the pseudo-inertias ([`lagrange`]), the
//! recursive Newton–Euler algorithm ([`rnea`]), the composite-rigid-body algorithm
//! ([`crba`]) on the spatial vectors they share (`spatial.rs`), forward dynamics by a
//! checked Cholesky solve ([`pivot_is_positive`], `forward.rs`), the derivatives of
//! inverse dynamics by tangent Newton–Euler passes ([`derivatives`]), the regressor τ = Y π
//! ([`regressor`]) and its base parameters ([`base_parameters`], with `std`), and the generic chain's
//! implementation by the fastest of them (`chain_dynamics.rs`).

#[cfg(feature = "std")]
pub mod base_parameters;
mod chain_dynamics;
pub mod crba;
pub mod derivatives;
mod forward;
mod interface;
pub mod lagrange;
pub mod regressor;
pub mod rnea;
mod spatial;

pub use forward::{pivot_is_positive, DynamicsError};
#[cfg(feature = "std")]
pub use base_parameters::BaseParameters;
pub use regressor::RegressorError;
pub use interface::{Dynamics, DynamicsDerivatives, ForwardPartials, Partials};

/// The unit tests' chain.
#[cfg(test)]
mod test_chain {
    use nalgebra::{Matrix3, Vector3};

    use crate::model::table::{Convention, DhTable, Joint, Transform};
    use crate::{DhChain, Inertial};

    /// The unit tests' state: sideways gravity and (q, q̇, q̈) of [`rpr`].
    pub(crate) fn state() -> (Vector3<f64>, [nalgebra::SVector<f64, 3>; 3]) {
        let s = |x: [f64; 3]| nalgebra::SVector::from(x);
        (Vector3::new(0.3, -0.5, -9.81), [s([0.4, 0.3, -0.8]), s([0.7, -1.1, 0.5]), s([0.2, 0.9, -1.3])])
    }

    /// Revolute–prismatic–revolute with odd twists, a base, and inertia (products
    /// included) on every link.
    pub(crate) fn rpr(convention: Convention) -> DhChain<f64, 3> {
        let mut t = DhTable::new("rpr", convention)
            .with_joints([
                Joint::revolute(0.1, 0.3, 0.2, 0.7),
                Joint::prismatic(-0.4, 0.2, 0.1, -1.2),
                Joint::revolute(0.0, 0.1, 0.3, 0.5),
            ])
            .unwrap();
        for (k, j) in t.joints.iter_mut().enumerate() {
            let m = 1.0 + k as f64;
            let inertia = Matrix3::new(0.03, 0.001, -0.002, 0.001, 0.02, 0.0005, -0.002, 0.0005, 0.025) * m;
            j.inertial = Some(Inertial { mass: m, com: Vector3::new(0.05, -0.02, 0.1 * m), inertia });
        }
        t.base = Some(Transform { xyz: [0.1, -0.2, 0.3], rpy: [0.3, -0.2, 0.9] });
        DhChain::from_table(&t).unwrap()
    }
}
