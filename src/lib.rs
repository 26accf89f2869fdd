#![doc = include_str!("../README.md")]
#![cfg_attr(not(feature = "std"), no_std)]
#![doc(html_root_url = "https://docs.rs/denavit/0.1.0")]

pub use denavit_macro::robot;
pub use denavit_runtime::*;

/// What a program that uses robots needs, in one import: `use denavit::prelude::*;`.
///
/// The traits whose methods the `#[robot]` structs and [`DhChain`] have
/// ([`Kinematics`], [`Dynamics`], [`DynamicsDerivatives`]: without them in scope `Robot.fk(&q)` is "no method
/// named `fk`"; [`ClosedFormIk`] and [`ClosedFormIkFree`](crate::closed_form::ClosedFormIkFree) for `ik_all`, `ik_nearest`,
/// `ik_all_free`), the attribute, the table and chain types, the IK options, and the
/// nalgebra types of their signatures: `SVector<T, N>` for q, q̇, q̈ and τ, `Matrix4` for
/// K(q), `SMatrix<T, 6, N>` for J(q), `Isometry3`, `Point3`, `Rotation3` and
/// `UnitQuaternion` for the pose accessors.
///
/// ```
/// use denavit::prelude::*;
///
/// #[robot(revolute(q1, 0, 1m, 0), revolute(q2, 0, 0.8m, 0))]
/// struct Planar;
///
/// let q = SVector::<f64, 2>::new(0.4, 1.1);
/// let p: Point3<f64> = Planar.tool_position(&q);
/// assert!((p.x - (0.4f64.cos() + 0.8 * 1.5f64.cos())).abs() < 1e-15);
/// let k: Matrix4<f64> = Planar.fk(&q);
/// assert!((Planar.fk_isometry(&q).to_homogeneous() - k).amax() < 1e-15);
///
/// #[robot(file = "robots/scara.toml", ik = "closed_form")]
/// struct Scara;
///
/// let q = SVector::<f64, 4>::new(0.3, 0.8, -0.05, 0.2);
/// let all = Scara.ik_all(&Scara.fk(&q));             // both elbows, ClosedFormIk from the prelude
/// assert_eq!(all.len(), 2);
/// assert!(all.iter().any(|s| (s - q).amax() < 1e-9));
/// ```
pub mod prelude {
    pub use crate::nalgebra::{Isometry3, Matrix4, Point3, Rotation3, SMatrix, SVector, UnitQuaternion, Vector3};
    pub use crate::closed_form::ClosedFormIkFree;
    pub use crate::{robot, ClosedFormIk, DhChain, DhTable, Dynamics, DynamicsDerivatives, IkOptions, Kinematics, Task};
}

/// What generated code names; not a public API.
#[doc(hidden)]
pub mod __private {
    pub use denavit_runtime;
    pub use denavit_runtime::nalgebra;
}
