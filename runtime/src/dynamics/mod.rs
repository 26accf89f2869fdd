//! Dynamics: the [`Dynamics`] trait, D(q) q̈ + C(q, q̇) q̇ + G(q) = τ (`interface.rs`),
//! and one algorithm a file: Euler–Lagrange from the pseudo-inertias ([`lagrange`]), the
//! recursive Newton–Euler algorithm ([`rnea`]), the composite-rigid-body algorithm
//! ([`crba`]) on the spatial vectors they share (`spatial.rs`), forward dynamics by a
//! checked Cholesky solve ([`pivot_is_positive`], `forward.rs`), and the generic chain's
//! implementation by the fastest of them (`chain_dynamics.rs`).

mod chain_dynamics;
pub mod crba;
mod forward;
mod interface;
pub mod lagrange;
pub mod rnea;
mod spatial;

pub use forward::{pivot_is_positive, DynamicsError};
pub use interface::Dynamics;
