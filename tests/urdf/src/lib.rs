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
//! the kinetic and potential energy, closed forms of a pendulum, a slider and a planar
//! 2R arm), `tests/pinocchio.rs` against Pinocchio's fixtures of `robots/urdf/`, and
//! `tests/random.rs` that the random chains have their special cases. Then the loader:
//! `tests/compare.rs` checks its tables against the evaluator (the URDFs of
//! `robots/urdf/` at 1000 q, Pinocchio's fixtures, random chains and each special case
//! alone, in both conventions, and minimal URDFs of the defects found), and
//! `tests/loader.rs` what it must refuse, warn about and lump.

pub mod random;
pub mod reference;
