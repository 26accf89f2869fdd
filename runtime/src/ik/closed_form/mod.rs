//! Closed-form inverse kinematics of the generic chain: every solution, by the geometry
//! of the joint axes ([`DhChain::ik_all`]). It is the runtime twin (the reference) of
//! the solver the `#[robot]` macro generates ([`ClosedFormIk`], [`ClosedFormIkFree`]).
//!
//! The families ([`IkFamily`]) and what each solves (arms with fewer than 6 joints solve
//! the part of the pose they control, the task of their numeric IK):
//!
//! | family | task | solutions |
//! |---|---|---|
//! | planar 2R | the tool point in the plane normal to the axes | ≤ 2 |
//! | planar 3R | that point and the angle about the axes | ≤ 2 |
//! | SCARA (3R + 1P, all along one direction) | x, y, z and the angle about the axes | ≤ 2 |
//! | 6 joints with a spherical wrist | the full pose | ≤ 8 |
//! | 6R with axes 2 ∥ 3 ∥ 4 and 5 ∩ 6 (UR5) | the full pose | ≤ 8 |
//! | 5R pan, pitch axes 2 ∥ 3 ∥ 4, roll axis 5 ⊥ them (SO-100) | the pitch–roll task: the point w, the roll axis' pitch in the arm's plane, the roll | ≤ 4 |
//!
//! The pitch–roll task ([`IkFamily::PanPitchRoll`]): w is the tool point's foot on the
//! roll axis (the tool point when it lies on that axis). A 5-joint arm reaches a 5-dimensional
//! set of poses: at a given w only roll axes parallel to the arm's plane (normal to the
//! pitch axes). Of a target outside that set, each solution reproduces the target turned
//! about w by the least rotation that brings its roll axis into the solution's arm's plane
//! (the nearest pose in reach with w in place): w exactly, and of the rotation error the
//! components about the pitch axes and about the roll axis are 0. A target K(q) is in
//! the set, so its solutions reproduce it in full. (No world-frame [`Task`] selects
//! this: the component left free, about the axis normal to the roll axis in the arm's
//! plane, turns with q.)
//!
//! Method: the axes at q = 0 as lines in the world frame ([`DhChain::ik_family`]), the Paden–Kahan
//! subproblems ([`subproblems`]): the geometric method for parallel axes, kinematic
//! decoupling for the spherical wrist, IK-Geo's decomposition for three parallel axes,
//! the geometric method in the arm's plane for the pan–pitch–roll arm.
//! Every candidate is then checked with K(q): one that misses the target by more than
//! 100 ε (relative to the arm's size) is polished by up to 4 damped Gauss–Newton steps
//! (near double roots and near the wrist singularity, where the square root loses half
//! the digits) and dropped if it still misses; so every returned solution reproduces the
//! target's task to min(1e4 ε, 1e-5) (2.2e-12 in f64, 1e-5 in f32). Revolute angles are wrapped into (−π, π]; where that is outside
//! the limits the angle + 2π k within them nearest 0 is taken (q + 2π or q − 2π for
//! limits within ±3π), and where none is within them the solution is dropped.
//! Solutions closer than 10 √ε (2π-aware, per joint) are merged.
//!
//! Calibrated tables (near a family): a table whose axes are within 5e-3 rad
//! ([`CALIBRATION_ANGLE`]) of its family's relations and whose axes miss them by at
//! most 2e-3 of the arm's size ([`CALIBRATION_LENGTH`]) — calibration corrections of
//! industrial arms (≤ ~2e-3 rad, ≤ ~1 mm) a few times over — is solved through its
//! nominal table ([`Geometry::nominal`]: the relations snapped, axes turned onto the
//! parallel direction, moved through their common point). Why these bounds: within
//! them a nominal candidate is within ~d of the arm's size of a real root (d =
//! angle + length / scale, [`relative_deviation`]) away from the folds, so a few Newton
//! steps take it there, and near a fold within ~√d, where the fold handling below
//! finds both roots; further out the real arm's roots are no longer the nominal's
//! moved a little. The nominal's closed form runs with a wider tolerance
//! ([`nominal_eps`]: 60 d, a square-root argument down to −60 d gives the double root),
//! each candidate within [`LIMIT_MARGIN`] of the limits is refined on the real table
//! ([`Acceptance::push_refined`]: chord Newton, at most [`REFINE_STEPS`] K(q) a start,
//! until it reproduces the target within 100 ε) and accepted as above. Folds (a
//! stretched or folded elbow, the shoulder pair merging): where the weak singular value
//! of the candidate's Jacobian is below √d, both roots of the quadratic model along
//! that direction are refined, so a pair the nominal merged, lost or put on the other
//! side of its own fold is found (see `refine.rs`). Cost: about 7 Jacobians and 40
//! evaluations of K(q) a pose on a calibrated PUMA 560 or UR5 (18 µs and 24 µs
//! generated, against ~1.2 µs for the exact tables). [`DhChain::ik_deviation`] reports
//! the distance; `denavit ik` prints it. Known limits (issue 18): at the wrist
//! singularity (q5 within ~0.1 of 0 for a PUMA, of 0 or π for a UR arm) the weak
//! direction is a circle, not a fold, and with a second fold there at once a root may
//! be missed (about 1 pose in 400 of the random calibrated tables); a pan–pitch–roll
//! arm's nominal candidates can be far from the real roots (about 1 pose in 150 has
//! none), and its out-of-reach targets give no solution (the refinement is on the full
//! pose). Beyond the bounds the table is refused with the condition that fails; a
//! 6-joint arm in neither family with the nearer family's (a UR5 with α3 0.1 rad off:
//! axes 2, 3, 4, not its wrist).
//!
//! Turns: a joint whose limits span more than 2π (UR arms ±2π, KUKA ±350°) reaches a
//! pose at several angles q_i + 2π k. `ik_all` lists each solution once, as the
//! representative above; [`IkSolutions::turns`] (or [`representatives`] of one q) lists
//! every representative within the limits; `ik_nearest` returns each solution's
//! representative nearest `q_ref` within the limits ([`nearest_turns`]), so a
//! trajectory warm-started from the previous q never jumps a turn.
//!
//! Configurations: each solution is on one branch of its family's choices (shoulder,
//! elbow, wrist), its [`Configuration`], defined geometrically from K(q) and J(q)
//! (`configuration.rs`): [`DhChain::configuration`] (generated:
//! [`ClosedFormIk::configuration`]) of any q is the branch that solves K(q) with q, and
//! [`DhChain::ik_configured`] ([`ClosedFormIk::ik_configured`]) returns the solution on
//! a given branch. Not for a held joint (`ik_all_free`).
//!
//! The `#[robot]` macro generates the same solver as straight-line code for a table in
//! a family (`ClosedFormIk`), and is checked against this one.
//!
//! A 7-joint arm is solved with one joint held by the caller
//! ([`DhChain::ik_all_free`], generated as [`ClosedFormIkFree`] with
//! `#[robot(…, ik_free = "A3")]`): the other six joints are a 6-joint arm whose axes
//! depend on the held angle (see `held.rs`), solved as above; the KUKA iiwa with A1, A2
//! or A3 held has a spherical wrist (the generator solves A1 and A3; A2 sits between the
//! shoulder axes). Not here: general 6R arms (no wrist point, no three
//! parallel axes), and so the Franka Panda (its wrist axes 6 and 7 are 88 mm apart).
//!
//! The pieces: the traits the macro implements (`interface.rs`), the families and the
//! axes' geometry (`family.rs`), the subproblems ([`subproblems`]), one solver a family
//! (`planar.rs`, `wrist.rs`, `parallel.rs`, `pan_pitch_roll.rs`), the runtime twin that picks and runs them
//! (`solver.rs`) and its held-joint variant (`held.rs`), the check every candidate
//! passes (`accept.rs`, on `rigid.rs`), the list of solutions (`solutions.rs`), the
//! turns of a revolute joint (`turns.rs`) and the nearest solution (`nearest.rs`).
//!
//! [`DhChain::ik_all`]: crate::DhChain::ik_all
//! [`DhChain::ik_family`]: crate::DhChain::ik_family
//! [`DhChain::ik_deviation`]: crate::DhChain::ik_deviation
//! [`DhChain::ik_all_free`]: crate::DhChain::ik_all_free
//! [`DhChain::configuration`]: crate::DhChain::configuration
//! [`DhChain::ik_configured`]: crate::DhChain::ik_configured
//! [`Task`]: crate::Task

mod accept;
mod configuration;
mod family;
mod held;
mod interface;
mod nearest;
mod nominal;
mod pan_pitch_roll;
mod parallel;
mod planar;
mod refine;
mod rigid;
mod solutions;
mod solver;
pub mod subproblems;
pub mod tolerance;
mod turns;
mod wrist;

pub use accept::{atan2_or_zero, Acceptance};
pub use configuration::{Configuration, Corner, Elbow, ElbowAxes, Labelling, ShoulderSide, Signs, Wrist};
pub use family::{ClosedFormIkError, Geometry, IkFamily, Plan, Shoulder};
pub use interface::{ClosedFormIk, ClosedFormIkFree};
pub use nominal::{Deviation, Nominal, CALIBRATION_ANGLE, CALIBRATION_LENGTH};
pub use refine::{nominal_eps, relative_deviation, LIMIT_MARGIN, REFINE_STEPS};
pub use pan_pitch_roll::{turned_into_reach, worth_turning};
pub use rigid::is_rigid;
pub use solutions::{wrap_angle, IkSolutions, MAX_SOLUTIONS};
pub use turns::{nearest_turns, representatives, Representatives};
