//! The code generator of denavit: DH table → symbolic model → simplified,
//! common-subexpression-eliminated expression DAG → straight-line Rust tokens.
//!
//! A plain library, so the `#[robot]` macro, build.rs scripts and the `denavit` CLI
//! share it. The path of a table: [`input`] (the attribute or the file) → the models of
//! [`kinematics`] and [`dynamics`] (one DAG each, [`expr`]), self-checked by [`check`]
//! → the [`functions`] they generate → [`emit`] (tokens) → [`expand`] (the `#[robot]`
//! items) or [`write`](mod@write) (a formatted file). The tuning constants are in [`settings`].

#![doc(html_root_url = "https://docs.rs/denavit-codegen/0.1.0")]

pub mod check;
pub mod dynamics;
pub mod emit;
pub mod error;
pub mod expand;
pub mod expr;
mod format;
pub mod functions;
pub mod generate;
pub mod ik;
pub mod input;
pub mod kinematics;
pub mod settings;
pub mod write;

pub use check::self_check;
pub use error::GenerateError;
pub use expand::expand_robot;
pub use expr::OpCounts;
pub use generate::{generate, op_counts, Generated};
pub use settings::Settings;
pub use write::{expand_file, expand_file_functions, write_generated, WriteError};
