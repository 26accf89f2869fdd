//! [`DhChain`]: the generic runtime, a loop over the joints of a [`DhTable`] computing
//! the lecture's quantities directly from its formulas. It is the reference every
//! generated function is checked against, and a fair, allocation-free baseline.
//!
//! Here is the chain itself, a table's rows in scalar type `T`; what it computes is
//! implemented where that part of the lecture lives: `kinematics/chain_kinematics.rs`
//! ([`Kinematics`](crate::Kinematics)), `dynamics/chain_dynamics.rs`
//! ([`Dynamics`](crate::Dynamics)) and `ik/closed_form/solver.rs` ([`DhChain::ik_all`]).

use nalgebra::{Matrix4, RealField, Vector3};

use crate::model::inertial::Inertial;
use crate::model::table::{Convention, DhTable, JointKind, TableError};
use crate::model::transform::{dh_transform, transform_matrix};

/// One row of a [`DhChain`]: joint i and the link that follows it, the table's
/// [`Joint`](crate::Joint) in scalar type `T`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainJoint<T: RealField + Copy> {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// θ_i, or its offset for a revolute joint.
    pub theta: T,
    /// d_i, or its offset for a prismatic joint.
    pub d: T,
    /// a_i (standard) or a_{i-1} (modified).
    pub a: T,
    /// (sin α, cos α) of the row's twist.
    pub sin_cos_alpha: (T, T),
    /// Limits on q_i.
    pub limits: Option<[T; 2]>,
    /// Inertial parameters of link i, if the table has them.
    pub inertial: Option<Inertial<T>>,
}

impl<T: RealField + Copy> ChainJoint<T> {
    /// The link transform A_i(q_i).
    #[inline]
    #[must_use]
    pub fn transform(&self, convention: Convention, q: T) -> Matrix4<T> {
        match self.kind {
            JointKind::Revolute => dh_transform(convention, self.theta + q, self.d, self.a, self.sin_cos_alpha),
            JointKind::Prismatic => dh_transform(convention, self.theta, self.d + q, self.a, self.sin_cos_alpha),
        }
    }
}

/// The generic N-joint DH chain in scalar type `T`.
#[derive(Clone, Debug, PartialEq)]
pub struct DhChain<T: RealField + Copy, const N: usize> {
    /// The rows, joint 1 first.
    pub joints: [ChainJoint<T>; N],
    /// Standard or modified DH.
    pub convention: Convention,
    /// World ← frame 0.
    pub base: Matrix4<T>,
    /// Frame N ← tool.
    pub tool: Matrix4<T>,
    /// Gravity in the world frame.
    pub gravity: Vector3<T>,
}

fn cast<T: RealField + Copy>(x: f64) -> T {
    nalgebra::convert(x)
}

impl<T: RealField + Copy, const N: usize> DhChain<T, N> {
    /// The chain of a validated table with exactly N joints.
    ///
    /// # Errors
    /// [`TableError::WrongJointCount`] when the table does not have N joints, or the
    /// table's own validation error.
    pub fn from_table(table: &DhTable) -> Result<Self, TableError> {
        if table.dof() != N {
            return Err(TableError::WrongJointCount { expected: N, found: table.dof() });
        }
        table.validate()?;
        let joints = core::array::from_fn(|i| {
            let j = &table.joints[i];
            ChainJoint {
                kind: j.kind,
                theta: cast(j.theta),
                d: cast(j.d),
                a: cast(j.a),
                sin_cos_alpha: cast::<T>(j.alpha).sin_cos(),
                limits: j.limits.map(|l| l.map(cast)),
                inertial: j.inertial.as_ref().map(Inertial::cast),
            }
        });
        Ok(Self {
            joints,
            convention: table.convention,
            base: table.base.as_ref().map_or_else(Matrix4::identity, transform_matrix),
            tool: table.tool.as_ref().map_or_else(Matrix4::identity, transform_matrix),
            gravity: Vector3::from(table.gravity.map(cast)),
        })
    }

    /// Whether every link has inertial parameters.
    #[must_use]
    pub fn has_dynamics(&self) -> bool {
        self.joints.iter().all(|j| j.inertial.is_some())
    }
}
