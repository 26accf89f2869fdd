//! [`with_dof!`](crate::with_dof): from a joint count known at run time (a table's
//! [`dof`](crate::DhTable::dof)) to the const generic N of [`DhChain<T, N>`](crate::DhChain)
//! and the traits, for N = 1..=[`MAX_JOINTS`](crate::model::table::MAX_JOINTS).

/// `with_dof!(n, f(args…), otherwise)`: `f::<N>(args…)` for the const N = n in
/// 1..=16 ([`MAX_JOINTS`](crate::model::table::MAX_JOINTS)), else `otherwise`.
///
/// The one dispatch on the joint count: every arm is `f::<N>(args…)`, so `f` is a generic
/// function of a const N and the arms, `otherwise` included, have one type.
///
/// ```
/// use denavit_runtime::{with_dof, Convention, DhChain, DhTable, Joint, Kinematics, TableError};
/// use denavit_runtime::nalgebra::SVector;
///
/// /// The tool position at q = 0, for any joint count.
/// fn home<const N: usize>(table: &DhTable) -> Result<[f64; 3], TableError> {
///     let chain = DhChain::<f64, N>::from_table(table)?;
///     let k = chain.fk(&SVector::zeros());
///     Ok([k[(0, 3)], k[(1, 3)], k[(2, 3)]])
/// }
///
/// let arm = DhTable::new("3R", Convention::Standard)
///     .with_joints((0..3).map(|_| Joint::revolute(0.0, 0.0, 1.0, 0.0)))?;
/// assert_eq!(with_dof!(arm.dof(), home(&arm), Err(TableError::TooManyJoints))?, [3.0, 0.0, 0.0]);
/// let none = DhTable::new("empty", Convention::Standard);
/// assert_eq!(with_dof!(none.dof(), home(&none), Err(TableError::NoJoints)), Err(TableError::NoJoints));
/// # Ok::<(), TableError>(())
/// ```
#[macro_export]
macro_rules! with_dof {
    ($n:expr, $f:ident($($arg:expr),* $(,)?), $otherwise:expr) => {
        match $n {
            1 => $f::<1>($($arg),*),
            2 => $f::<2>($($arg),*),
            3 => $f::<3>($($arg),*),
            4 => $f::<4>($($arg),*),
            5 => $f::<5>($($arg),*),
            6 => $f::<6>($($arg),*),
            7 => $f::<7>($($arg),*),
            8 => $f::<8>($($arg),*),
            9 => $f::<9>($($arg),*),
            10 => $f::<10>($($arg),*),
            11 => $f::<11>($($arg),*),
            12 => $f::<12>($($arg),*),
            13 => $f::<13>($($arg),*),
            14 => $f::<14>($($arg),*),
            15 => $f::<15>($($arg),*),
            16 => $f::<16>($($arg),*),
            _ => $otherwise,
        }
    };
}

// The arms above stop at 16.
const _: () = assert!(crate::model::table::MAX_JOINTS == 16, "with_dof! must have one arm per joint count up to MAX_JOINTS");
