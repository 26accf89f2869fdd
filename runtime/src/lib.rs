//! The generic Denavit–Hartenberg runtime of denavit: the table model ([`DhTable`]), the
//! traits the generated code implements ([`Kinematics`], [`Dynamics`]), and the generic
//! chain ([`DhChain`]) that computes every quantity of the lecture with loops over the
//! links and is the reference the generated code is checked against.
//!
//! `#![no_std]`; feature `std` (default) adds the TOML loader, `libm` gives trig
//! without std.
#![cfg_attr(not(feature = "std"), no_std)]
// Links from this crate's docs, shown in a dependent crate's `cargo doc --no-deps`
// (the provided methods of `Kinematics` on a `#[robot]` struct), go to docs.rs.
#![doc(html_root_url = "https://docs.rs/denavit-runtime/0.1.0")]

pub mod batch;
pub mod chain;
mod chain_dynamics;
pub mod closed_form;
pub mod crba;
mod dispatch;
pub mod dynamics;
pub mod ik;
pub mod inertial;
pub mod jacobian_dot;
pub mod kinematics;
pub mod lanes;
pub mod lagrange;
#[cfg(feature = "std")]
pub mod load;
pub mod pose;
pub mod pseudo_inertia;
pub mod reach;
pub mod rnea;
pub mod sample;
pub mod singularity;
mod spatial;
pub mod table;
pub mod task;
pub mod transform;
pub mod trig;

pub use chain::{ChainJoint, DhChain};
pub use closed_form::{ClosedFormIk, ClosedFormIkError, IkFamily, IkSolutions};
pub use dynamics::{Dynamics, DynamicsError};
pub use ik::{IkError, IkMethod, IkOptions, IkSolution, OutOfReach};
pub use inertial::Inertial;
pub use kinematics::Kinematics;
#[cfg(feature = "std")]
pub use load::{LoadError, LoadErrorKind, LoadErrors, LoadWarning, Loaded, WarningLine};
pub use nalgebra;
pub use pose::PoseError;
pub use sample::SplitMix64;
pub use table::{Convention, DhTable, Joint, JointKind, TableError, TableWarning, Transform};
pub use task::Task;
