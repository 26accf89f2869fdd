//! Numeric inverse kinematics: a q within the joint limits with S e(q) ≈ 0, e the pose
//! error of K(q) with respect to a target pose ([`pose_error`]) and S the selection of a
//! [`Task`].
//!
//! Two steps, both from the first-order model e(q + δq) ≈ e(q) − J δq (J = S J(q), e = S e):
//!
//! - Newton (the lecture): δq = J⁻¹ e, for a square task (m = N);
//! - damped least squares (Levenberg–Marquardt): δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e
//!   = (Jᵀ J + λ² I)⁻¹ Jᵀ e, for any m; λ > 0 keeps the step bounded near a
//!   singularity, and λ → 0 gives the Gauss–Newton (pseudo-inverse) step.
//!
//! Each step is projected onto the joint limits (q_i clamped to [lower, upper], after a
//! revolute joint is turned by ∓2π where that brings it within them), so every iterate,
//! and every q returned, is within the limits.
//!
//! Near a singular solution the damped steps crawl along a narrow valley of ‖S e‖; a
//! watchdog then tries undamped (Gauss–Newton) steps whatever they do to the error, and
//! goes back if they do not halve it (see [`IkMethod`]). A local minimum of ‖S e‖ (a
//! singular one, or one made by the joint limits) is left by
//! [`restarts`](IkOptions::restarts) from other starts.
//!
//! The pieces: the options and the solution ([`IkOptions`], `options.rs`), why there is
//! none ([`IkError`], `error.rs`), the entry points and the restarts ([`solve()`],
//! [`solve_within`], `solve.rs`), an iterate (`point.rs`), the descent from one start by
//! Newton and damped least-squares steps (`problem.rs`) and its watchdog (`watchdog.rs`).
//!
//! [`pose_error`]: crate::kinematics::task::pose_error
//! [`Task`]: crate::Task

mod error;
mod options;
mod point;
mod problem;
mod solve;
mod watchdog;

pub use error::{IkError, OutOfReach};
pub use options::{IkMethod, IkOptions, IkSolution};
pub use solve::{solve, solve_within};
