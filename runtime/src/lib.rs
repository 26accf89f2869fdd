//! The generic Denavit–Hartenberg runtime of denavit: the table model ([`DhTable`]), the
//! traits the generated code implements ([`Kinematics`], [`Dynamics`]), and the generic
//! chain ([`DhChain`]) that computes every quantity of the lecture with loops over the
//! links and is the reference the generated code is checked against.
//!
//! The crate is laid out by the lecture's parts, each a folder that imports only the
//! ones before it (no file or folder imports one that imports it back):
//!
//! - [`model`]: what a robot is: the table, its loader, the inertial parameters, the
//!   elementary transforms, and the chain of a table in a scalar type;
//! - [`kinematics`]: K(q), the frames, the Jacobian and what follows from them, numeric
//!   IK included (it needs only K, J and the task);
//! - [`dynamics`]: D, C, G and τ, one algorithm a file (on `model` and `kinematics`);
//! - [`ik`]: inverse kinematics in closed form (on `model` and `kinematics`), and the
//!   numeric solver under its flat-layout paths;
//! - [`simd`]: lanes of configurations, lane-parallel trig, batches (on nothing else).
//!
//! The modules of the earlier flat layout keep their paths (`denavit_runtime::table`,
//! `denavit_runtime::lanes`, …): they are re-exported here.
//!
//! `#![no_std]`; feature `std` (default) adds the TOML loader, `libm` gives trig
//! without std.
#![cfg_attr(not(feature = "std"), no_std)]
// Links from this crate's docs, shown in a dependent crate's `cargo doc --no-deps`
// (the provided methods of `Kinematics` on a `#[robot]` struct), go to docs.rs.
#![doc(html_root_url = "https://docs.rs/denavit-runtime/0.1.0")]

pub mod dynamics;
pub mod ik;
pub mod kinematics;
pub mod model;
pub mod simd;

// The paths of the flat layout, which the generated code and other crates use.
pub use dynamics::{crba, derivatives, lagrange, regressor, rnea};
pub use ik::closed_form;
pub use kinematics::{jacobian_dot, pose, reach, singularity, task};
#[cfg(feature = "std")]
pub use model::load;
pub use model::{chain, inertial, pseudo_inertia, sample, table, transform};
pub use simd::{batch, lanes, trig};

pub use chain::{ChainJoint, DhChain};
pub use closed_form::{ClosedFormIk, ClosedFormIkError, IkFamily, IkSolutions};
pub use dynamics::{Dynamics, DynamicsDerivatives, DynamicsError, RegressorError};
#[cfg(feature = "std")]
pub use dynamics::BaseParameters;
pub use ik::{IkError, IkMethod, IkOptions, IkSolution, OutOfReach};
pub use inertial::Inertial;
pub use kinematics::Kinematics;
#[cfg(feature = "std")]
pub use load::urdf;
#[cfg(feature = "std")]
pub use load::{LoadError, LoadErrorKind, LoadErrors, LoadWarning, Loaded, WarningLine};
pub use nalgebra;
pub use pose::PoseError;
pub use sample::SplitMix64;
pub use table::{Convention, DhTable, Joint, JointKind, TableError, TableWarning, Transform, UrdfWarning};
pub use task::Task;
