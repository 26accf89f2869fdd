//! Inverse kinematics in closed form: every solution for the families that have one
//! ([`closed_form`]). The numeric solver, for any table and task, is part of kinematics
//! ([`kinematics::numeric_ik`](crate::kinematics::numeric_ik): it needs only K, J and
//! the task, and [`Kinematics::ik`](crate::Kinematics::ik) calls it); it is re-exported
//! here as [`numeric`] and under the paths of the flat layout (`denavit_runtime::ik::solve`,
//! [`IkOptions`], …).

pub mod closed_form;

pub use crate::kinematics::numeric_ik as numeric;
pub use numeric::{solve, solve_within, IkError, IkMethod, IkOptions, IkSolution, OutOfReach};
