//! The model: what a robot is, before anything is computed from it. The DH table in SI
//! units ([`table`]) and its TOML loader ([`load`], feature `std`), a link's inertial
//! parameters ([`inertial`]) and its pseudo-inertia matrix ([`pseudo_inertia`]), the
//! elementary transforms ([`transform`]), the chain of a table in a scalar type
//! ([`chain`]), the joint count as a const generic ([`with_dof!`](crate::with_dof),
//! `dispatch.rs`), and deterministic configurations of a table's joints ([`sample`]).

pub mod chain;
mod dispatch;
pub mod inertial;
#[cfg(feature = "std")]
pub mod load;
pub mod pseudo_inertia;
pub mod sample;
pub mod table;
pub mod transform;
