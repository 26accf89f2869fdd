//! Inverse kinematics: numeric, for any table and task ([`numeric`]: Newton and damped
//! least squares within the joint limits, what [`Kinematics::ik`](crate::Kinematics::ik)
//! calls), and every solution in closed form for the families that have one
//! ([`closed_form`]).

pub mod closed_form;
pub mod numeric;

pub use numeric::{solve, solve_within, IkError, IkMethod, IkOptions, IkSolution, OutOfReach};
