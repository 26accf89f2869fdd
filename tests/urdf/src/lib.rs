//! Tests of denavit's URDF loader against an evaluation of the URDF that shares nothing
//! with it: urdf-rs parses the text (the loader reads it with roxmltree), and
//! [`reference::Reference`] multiplies the joint transforms out and runs recursive
//! Newton–Euler over every link of the tree, so that the DH table's K, J, D, G and τ are
//! checked against the URDF itself, its lumping of fixed links included.
//!
//! - [`reference`]: the evaluator (pose, Jacobian, τ, D, G, kinetic and potential energy).
//! - [`random`]: a proptest strategy of random URDF chains with the geometric special
//!   cases (parallel, anti-parallel, intersecting, coincident, near-parallel axes,
//!   prismatic joints, fixed massive links, branches held at 0).
//!
//! The tests: `tests/reference.rs` checks the evaluator on its own (finite differences,
//! energy, a pendulum's closed form); `tests/compare.rs` checks the loader's tables
//! against it, for the URDFs of `robots/urdf/` and random chains in both conventions.

pub mod random;
pub mod reference;
