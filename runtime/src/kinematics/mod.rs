//! Kinematics: the [`Kinematics`] trait (K(q), the frames, the geometric Jacobian, and
//! what follows from them for any implementor, `interface.rs`), the generic chain's
//! implementation (`chain_kinematics.rs`), and the pieces the trait is written with: the
//! task and pose error ([`task`]), the pose vector and its analytic Jacobian ([`pose`]),
//! singularity measures ([`singularity`]), J̇ q̇ ([`jacobian_dot`]), the reach of a
//! chain ([`reach`]), and numeric inverse kinematics from K and J ([`numeric_ik`], what
//! [`Kinematics::ik`] calls; also at its flat-layout path `denavit_runtime::ik`).

mod chain_kinematics;
mod interface;
pub mod jacobian_dot;
pub mod numeric_ik;
pub mod pose;
pub mod reach;
pub mod singularity;
pub mod task;

pub use interface::Kinematics;
