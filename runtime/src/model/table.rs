//! The DH table model: what a robot is, in SI units, independent of any scalar type.
//!
//! A [`DhTable`] is plain data (no heap: fixed-capacity strings and joint list), so it can
//! be built in code on a `no_std` target, read from a TOML file (feature `std`), or
//! emitted by the `#[robot]` macro. [`DhTable::errors`] lists every way in which a table
//! is not meaningful ([`DhTable::validate`]: the first of them); [`DhTable::warnings`]
//! lists what is physically doubtful but accepted.

use core::fmt;

use nalgebra::Matrix3;

use crate::model::inertial::Inertial;

/// The most joints a table may have.
pub const MAX_JOINTS: usize = 16;
/// Capacity, in bytes, of a joint name.
pub const JOINT_NAME_LEN: usize = 32;
/// Capacity, in bytes, of a table's name.
pub const TABLE_NAME_LEN: usize = 64;
/// Capacity, in bytes, of a table's source text.
pub const SOURCE_LEN: usize = 256;

// The capacities are written out as numbers in the types below, so that rustdoc shows
// `String<32>` where a re-export would show the constant's anonymous path; the test
// `capacities_are_the_constants` ties them to the constants.

/// A joint name: a fixed-capacity string of at most [`JOINT_NAME_LEN`] = 32 bytes.
pub type JointName = heapless::String<32>;
/// A table name: a fixed-capacity string of at most [`TABLE_NAME_LEN`] = 64 bytes.
pub type TableName = heapless::String<64>;
/// A table's source text: a fixed-capacity string of at most [`SOURCE_LEN`] = 256 bytes.
pub type SourceText = heapless::String<256>;
/// The rows of a table: a fixed-capacity list of at most [`MAX_JOINTS`] = 16 joints.
pub type Joints = heapless::Vec<Joint, 16>;

#[cfg(test)]
mod capacity_tests {
    use super::*;

    #[test]
    fn capacities_are_the_constants() {
        assert_eq!(JointName::new().capacity(), JOINT_NAME_LEN);
        assert_eq!(TableName::new().capacity(), TABLE_NAME_LEN);
        assert_eq!(SourceText::new().capacity(), SOURCE_LEN);
        assert_eq!(Joints::new().capacity(), MAX_JOINTS);
    }
}

/// Which form of the DH transform the rows of a table describe.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Convention {
    /// Standard DH (the lecture): A_i = Rot(z, θ_i) Trans(z, d_i) Trans(x, a_i) Rot(x, α_i).
    Standard,
    /// Modified DH (Craig): A_i = Rot(x, α_{i-1}) Trans(x, a_{i-1}) Rot(z, θ_i) Trans(z, d_i);
    /// row i holds a_{i-1} and α_{i-1}, and link frame i sits on joint axis i.
    Modified,
}

/// The kind of a joint, which says which DH parameter holds its variable q_i.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// θ_i = q_i + theta offset.
    Revolute,
    /// d_i = q_i + d offset.
    Prismatic,
}

/// A fixed rigid transform: translation `xyz` (m) and fixed-axis roll, pitch, yaw `rpy`
/// (rad), R = Rz(yaw)·Ry(pitch)·Rx(roll), as in URDF.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Transform {
    /// Translation in metres.
    pub xyz: [f64; 3],
    /// Roll, pitch, yaw in radians.
    pub rpy: [f64; 3],
}

/// One row of a DH table: a joint and the link that follows it.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The joint's name (default `q1`, `q2`, …), at most [`JOINT_NAME_LEN`] bytes
    /// ([`JointName`]).
    pub name: JointName,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// θ_i in rad; for a revolute joint the offset added to q_i.
    pub theta: f64,
    /// d_i in m; for a prismatic joint the offset added to q_i.
    pub d: f64,
    /// a_i (standard) or a_{i-1} (modified), m.
    pub a: f64,
    /// α_i (standard) or α_{i-1} (modified), rad.
    pub alpha: f64,
    /// Lower and upper limit of q_i (rad or m), if any.
    pub limits: Option<[f64; 2]>,
    /// The inertial parameters of link i, if known.
    pub inertial: Option<Inertial<f64>>,
}

impl Joint {
    /// A revolute joint: θ_i = q_i + `theta`.
    #[must_use]
    pub fn revolute(theta: f64, d: f64, a: f64, alpha: f64) -> Self {
        Self::new(JointKind::Revolute, theta, d, a, alpha)
    }

    /// A prismatic joint: d_i = q_i + `d`.
    #[must_use]
    pub fn prismatic(theta: f64, d: f64, a: f64, alpha: f64) -> Self {
        Self::new(JointKind::Prismatic, theta, d, a, alpha)
    }

    fn new(kind: JointKind, theta: f64, d: f64, a: f64, alpha: f64) -> Self {
        Self { name: JointName::new(), kind, theta, d, a, alpha, limits: None, inertial: None }
    }

    /// This joint with the given limits on q_i.
    #[must_use]
    pub fn with_limits(mut self, lo: f64, hi: f64) -> Self {
        self.limits = Some([lo, hi]);
        self
    }

    /// This joint with inertial parameters for its link, as a table file gives them:
    /// `inertia = [ixx, iyy, izz, ixy, ixz, iyz]` (see [`Inertial::new`]).
    #[must_use]
    pub fn with_inertial(mut self, mass: f64, com: [f64; 3], inertia: [f64; 6]) -> Self {
        self.inertial = Some(Inertial::new(mass, com, inertia));
        self
    }

    /// This joint with a name; a name longer than [`JOINT_NAME_LEN`] is cut at a
    /// character boundary.
    #[must_use]
    pub fn named(mut self, name: &str) -> Self {
        self.name = truncated(name);
        self
    }

    /// The DH parameters (θ, d, a, α) as numbers, the variable's cell holding its offset.
    #[must_use]
    pub fn params(&self) -> [f64; 4] {
        [self.theta, self.d, self.a, self.alpha]
    }
}

/// Copies `s` into a fixed-capacity string, cutting at the last character boundary
/// that fits.
#[must_use]
pub fn truncated<const L: usize>(s: &str) -> heapless::String<L> {
    let mut end = s.len().min(L);
    while !s.is_char_boundary(end) {
        end -= 1;
    }
    let mut out = heapless::String::new();
    // Cannot fail: `end <= L` bytes.
    let _ = out.push_str(&s[..end]);
    out
}

/// A robot's Denavit–Hartenberg table, in SI units.
///
/// `==` compares every field, the labels (`name`, `source`, joint names) too, and the
/// numbers exactly: a table read from a file and the same robot written inline differ
/// in their `source` at least. [`DhTable::same_model`] compares the robot only.
#[derive(Clone, Debug, PartialEq)]
pub struct DhTable {
    /// A human-readable name, at most [`TABLE_NAME_LEN`] bytes ([`TableName`]).
    pub name: TableName,
    /// Standard or modified DH.
    pub convention: Convention,
    /// The rows, joint 1 first, at most [`MAX_JOINTS`] ([`Joints`]).
    pub joints: Joints,
    /// Gravity in the world frame, m/s² (default [0, 0, −9.81]).
    pub gravity: [f64; 3],
    /// Fixed transform from the world frame to frame 0.
    pub base: Option<Transform>,
    /// Fixed transform from frame n to the tool frame.
    pub tool: Option<Transform>,
    /// Where the numbers come from, at most [`SOURCE_LEN`] bytes ([`SourceText`]).
    pub source: SourceText,
}

/// Standard gravity pointing down the world z axis, m/s².
pub const DEFAULT_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

impl DhTable {
    /// Whether `other` is the same robot: the convention, gravity, base and tool (no
    /// base or tool counts as the identity), and per row the joint type, θ, d, a, α,
    /// limits and inertial parameters, all exactly equal. The labels are left out: the
    /// table's `name` and `source` and the joint names.
    ///
    /// ```
    /// use denavit_runtime::{Convention, DhTable, Joint, Transform};
    ///
    /// let mut a = DhTable::new("arm", Convention::Standard).with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0)])?;
    /// let mut b = DhTable::new("the same arm", Convention::Standard).with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0).named("shoulder")])?;
    /// b.source = "typed in again".try_into().unwrap_or_default();
    /// b.base = Some(Transform::default());
    /// assert!(a != b && a.same_model(&b));
    /// a.joints[0].alpha = 1e-9;
    /// assert!(!a.same_model(&b));
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
    #[must_use]
    pub fn same_model(&self, other: &DhTable) -> bool {
        let pose = |t: Option<Transform>| t.unwrap_or_default();
        let row = |j: &Joint| (j.kind, j.params(), j.limits, j.inertial);
        self.convention == other.convention
            && self.gravity == other.gravity
            && pose(self.base) == pose(other.base)
            && pose(self.tool) == pose(other.tool)
            && self.joints.len() == other.joints.len()
            && self.joints.iter().zip(&other.joints).all(|(a, b)| row(a) == row(b))
    }
}

/// Why a table is not a valid robot. Joint indices count from 0.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum TableError {
    /// The table has no joints.
    NoJoints,
    /// More than [`MAX_JOINTS`] joints.
    TooManyJoints,
    /// A number is NaN or infinite; `field` names it (`"a"`, `"mass"`, `"gravity"`, …).
    NonFinite {
        /// The joint, or `None` for a table-level field.
        joint: Option<usize>,
        /// The field's name as in the TOML format.
        field: &'static str,
    },
    /// Limits with lower > upper.
    InvertedLimits {
        /// The joint.
        joint: usize,
    },
    /// A negative mass (a zero mass is a massless link, and valid).
    NegativeMass {
        /// The joint.
        joint: usize,
    },
    /// Some links have inertial parameters and others do not.
    PartialInertia {
        /// The first joint without inertial parameters.
        joint: usize,
    },
    /// An inertia tensor that is not symmetric positive semi-definite.
    InertiaNotPsd {
        /// The joint.
        joint: usize,
    },
    /// A DhChain was asked for N joints, but the table has `found`.
    WrongJointCount {
        /// The N asked for.
        expected: usize,
        /// The number in the table.
        found: usize,
    },
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::NoJoints => write!(f, "the table has no joints; expected at least one `[[joint]]`"),
            Self::TooManyJoints => {
                write!(f, "the table has more than {MAX_JOINTS} joints; expected at most {MAX_JOINTS} `[[joint]]`")
            }
            Self::NonFinite { joint: Some(j), field } => write!(f, "joint {}: `{field}`: not a finite number", j + 1),
            Self::NonFinite { joint: None, field } => write!(f, "`{field}`: not a finite number"),
            Self::InvertedLimits { joint } => {
                write!(f, "joint {}: `limits`: lower > upper; expected `[lower, upper]`", joint + 1)
            }
            Self::NegativeMass { joint } => {
                write!(f, "joint {}: mass is negative; expected a mass ≥ 0 kg (0 for a massless link)", joint + 1)
            }
            Self::PartialInertia { joint } => write!(
                f,
                "joint {}: no `mass`, `com` and `inertia`, but other links have them; give them for every link or none",
                joint + 1
            ),
            Self::InertiaNotPsd { joint } => {
                write!(f, "joint {}: `inertia`: not positive semi-definite", joint + 1)
            }
            Self::WrongJointCount { expected, found } => {
                write!(f, "the table has {found} joints, but {expected} were expected")
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for TableError {}

/// Something physically doubtful that a table is still accepted with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum TableWarning {
    /// An angle of more than 2π in a table file without an angle unit, so read as
    /// radians: most likely degrees meant (`alpha = -90`, `limits = [-165, 165]`).
    /// Raised by the loader, which sees the units; [`DhTable::warnings`] does not.
    BareAngle {
        /// The joint (from 0), or `None` for `base` and `tool`.
        joint: Option<usize>,
        /// The key: `theta`, `alpha`, `limits`, `base` or `tool` (their `rpy`).
        field: &'static str,
    },
    /// The largest `a` or `d` of a table file without a length unit is beyond 10 m, so
    /// read as metres: most likely millimetres meant (`d = 290` of a data sheet). One
    /// per file, at that value. Raised by the loader, which sees the units.
    LengthsLikeMillimetres {
        /// The joint (from 0).
        joint: usize,
        /// The key: `a` or `d`.
        field: &'static str,
    },
    /// The principal moments break the triangle inequality (Ixx + Iyy ≥ Izz and its
    /// permutations): no real body has this inertia, but classic published models
    /// (Corke's PUMA 560 and Stanford arm) do.
    TriangleInequality {
        /// The joint (from 0).
        joint: usize,
    },
    /// A massless link (m = 0) with a non-zero inertia tensor about its centre of mass:
    /// no real body has rotational inertia without mass, but published models do
    /// (Corke's PUMA 560 link 1: m = 0, I_yy = 0.35 kg·m²). The tensor is used as
    /// given. (A massless link's centre of mass is accepted without a warning: it
    /// enters only as m r = 0.)
    MasslessWithInertia {
        /// The joint (from 0).
        joint: usize,
    },
    /// Something a URDF said that the table made from it takes with a caveat; the
    /// loader's [`LoadWarning`](crate::load::LoadWarning) names the URDF's joints.
    Urdf(UrdfWarning),
}

/// The caveats of a table made from a URDF.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum UrdfWarning {
    /// A joint's `<axis>` is not of unit length: normalised.
    AxisNormalised,
    /// Consecutive axes nearly but not exactly parallel (a calibrated URDF): their
    /// common normal lies far from the chain, so d is large and K(q) loses precision to
    /// the cancelling terms. Exact otherwise.
    NearlyParallel,
    /// A movable joint off the chain, carried by a chain link, held at 0 and lumped
    /// with its child into that link (a gripper's fingers).
    HeldAtZero,
    /// `rpy` angles within 1e-9 rad of a multiple of π/2 (π/2 written with 9 to 12
    /// digits, `1.57079632679`) read as that multiple.
    RightAngles,
}

impl TableWarning {
    /// The joint (from 0) the warning is about; `None` for the base and tool, and for
    /// a URDF's warnings (their message names the URDF's joints).
    #[must_use]
    pub fn joint(&self) -> Option<usize> {
        match *self {
            Self::BareAngle { joint, .. } => joint,
            Self::Urdf(_) => None,
            Self::LengthsLikeMillimetres { joint, .. } | Self::TriangleInequality { joint } | Self::MasslessWithInertia { joint } => {
                Some(joint)
            }
        }
    }
}

impl fmt::Display for TableWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::BareAngle { joint, field } => {
                if let Some(j) = joint {
                    write!(f, "joint {}: ", j + 1)?;
                }
                let rpy = if joint.is_none() { " rpy" } else { "" };
                write!(
                    f,
                    "`{field}`{rpy} exceeds 2π, read as radians because the file has no angle unit; for degrees add `units = {{ angle = \"deg\" }}`"
                )
            }
            Self::LengthsLikeMillimetres { joint, field } => write!(
                f,
                "joint {}: `{field}` is over 10 m: the lengths look like millimetres, read as metres because the file has no length unit; for millimetres add `units = {{ length = \"mm\" }}` (`length = \"m\"` says metres are meant)",
                joint + 1
            ),
            Self::TriangleInequality { joint } => write!(
                f,
                "joint {}: the inertia breaks the triangle inequality (physically impossible, accepted as published)",
                joint + 1
            ),
            Self::MasslessWithInertia { joint } => write!(
                f,
                "joint {}: a massless link with a non-zero inertia (physically impossible, accepted as published)",
                joint + 1
            ),
            Self::Urdf(UrdfWarning::AxisNormalised) => write!(f, "a joint axis is not of unit length; normalised"),
            Self::Urdf(UrdfWarning::NearlyParallel) => {
                write!(f, "nearly parallel joint axes: their common normal lies far away, exact but less precise")
            }
            Self::Urdf(UrdfWarning::HeldAtZero) => write!(f, "a movable joint off the chain is held at 0"),
            Self::Urdf(UrdfWarning::RightAngles) => write!(f, "angles near a multiple of π/2 are read as that multiple"),
        }
    }
}

impl DhTable {
    /// An empty table with default gravity, no base, no tool.
    #[must_use]
    pub fn new(name: &str, convention: Convention) -> Self {
        Self {
            name: truncated(name),
            convention,
            joints: Joints::new(),
            gravity: DEFAULT_GRAVITY,
            base: None,
            tool: None,
            source: SourceText::new(),
        }
    }

    /// Appends a joint; a joint without a name gets `q{i}`.
    ///
    /// # Errors
    /// [`TableError::TooManyJoints`] past [`MAX_JOINTS`].
    pub fn push(&mut self, mut joint: Joint) -> Result<(), TableError> {
        if joint.name.is_empty() {
            joint.name = default_joint_name(self.joints.len());
        }
        self.joints.push(joint).map_err(|_| TableError::TooManyJoints)
    }

    /// This table with the joints appended (builder form of [`DhTable::push`]).
    ///
    /// # Errors
    /// [`TableError::TooManyJoints`] past [`MAX_JOINTS`].
    pub fn with_joints(mut self, joints: impl IntoIterator<Item = Joint>) -> Result<Self, TableError> {
        for j in joints {
            self.push(j)?;
        }
        Ok(self)
    }

    /// The number of joints n.
    #[must_use]
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Whether every link has inertial parameters (so dynamics is defined).
    #[must_use]
    pub fn has_dynamics(&self) -> bool {
        !self.joints.is_empty() && self.joints.iter().all(|j| j.inertial.is_some())
    }

    /// Checks that the table describes a robot: at least one joint, finite numbers,
    /// limits in order, masses ≥ 0 (0 is a massless link), inertial parameters for all links or none,
    /// symmetric positive semi-definite inertia tensors.
    ///
    /// # Errors
    /// The first of [`DhTable::errors`].
    pub fn validate(&self) -> Result<(), TableError> {
        self.errors().next().map_or(Ok(()), Err)
    }

    /// Every [`TableError`] of the table, in the order of a table file: the whole
    /// table's (no joints, `gravity`, `base`, `tool`), then each joint's by key
    /// (`theta`, `d`, `a`, `alpha`, `limits`, then `mass`, `com`, `inertia`), at most
    /// one per key. Empty for a valid table; no heap.
    ///
    /// ```
    /// use denavit_runtime::{Convention, DhTable, Joint, TableError};
    ///
    /// let t = DhTable::new("arm", Convention::Standard)
    ///     .with_joints([
    ///         Joint::revolute(0.0, 0.0, 1.0, 0.0).with_limits(1.0, -1.0),
    ///         Joint::revolute(0.0, 0.0, f64::NAN, 0.0).with_limits(2.0, -2.0),
    ///     ])?;
    /// let errors: Vec<_> = t.errors().collect();
    /// assert_eq!(errors, [
    ///     TableError::InvertedLimits { joint: 0 },
    ///     TableError::NonFinite { joint: Some(1), field: "a" },
    ///     TableError::InvertedLimits { joint: 1 },
    /// ]);
    /// assert_eq!(t.validate(), Err(errors[0]));
    /// # Ok::<(), TableError>(())
    /// ```
    pub fn errors(&self) -> impl Iterator<Item = TableError> + '_ {
        let poses = [("base", &self.base), ("tool", &self.tool)];
        let whole = [
            self.joints.is_empty().then_some(TableError::NoJoints),
            finite(None, "gravity", &self.gravity).err(),
        ];
        let poses = poses.into_iter().filter_map(|(field, t)| {
            let t = t.as_ref()?;
            finite(None, field, &t.xyz).and(finite(None, field, &t.rpy)).err()
        });
        let any_inertial = self.joints.iter().any(|j| j.inertial.is_some());
        let joints = self.joints.iter().enumerate().flat_map(move |(i, j)| joint_errors(i, j, any_inertial));
        whole.into_iter().flatten().chain(poses).chain(joints)
    }

    /// The doubtful but accepted features of the table (see [`TableWarning`]), in row
    /// order: per link, the triangle inequality Ixx + Iyy ≥ Izz (and permutations)
    /// broken, then m = 0 with I ≠ 0.
    pub fn warnings(&self) -> impl Iterator<Item = TableWarning> + '_ {
        self.joints.iter().enumerate().flat_map(|(i, j)| {
            let (triangle, massless) = j.inertial.map_or((true, true), |li| {
                let [ixx, iyy, izz]: [f64; 3] = li.inertia.diagonal().into();
                let triangle = ixx + iyy >= izz && iyy + izz >= ixx && izz + ixx >= iyy;
                (triangle, li.mass != 0.0 || li.inertia.iter().all(|&x| x == 0.0))
            });
            let triangle = (!triangle).then_some(TableWarning::TriangleInequality { joint: i });
            let massless = (!massless).then_some(TableWarning::MasslessWithInertia { joint: i });
            triangle.into_iter().chain(massless)
        })
    }
}

/// The default name of joint `i` (from 0): `q{i+1}`.
#[must_use]
pub fn default_joint_name(i: usize) -> JointName {
    let mut name = JointName::new();
    // Cannot fail: at most "q16".
    let _ = fmt::Write::write_fmt(&mut name, format_args!("q{}", i + 1));
    name
}

fn finite(joint: Option<usize>, field: &'static str, xs: &[f64]) -> Result<(), TableError> {
    match xs.iter().all(|x| x.is_finite()) {
        true => Ok(()),
        false => Err(TableError::NonFinite { joint, field }),
    }
}

/// The errors of joint `i`, one check per key, each independent of the others.
fn joint_errors(i: usize, j: &Joint, any_inertial: bool) -> impl Iterator<Item = TableError> {
    let at = Some(i);
    let cells = [("theta", j.theta), ("d", j.d), ("a", j.a), ("alpha", j.alpha)].map(|(f, x)| finite(at, f, &[x]).err());
    let limits = j.limits.and_then(|l| validate_limits(i, l).err());
    let inertial = match &j.inertial {
        None if any_inertial => [Some(TableError::PartialInertia { joint: i }), None],
        None => [None, None],
        Some(li) => {
            let tensor = li.inertia.iter().all(|x| x.is_finite()).then(|| validate_tensor(i, li).err());
            [validate_inertia(i, li).err(), tensor.flatten()]
        }
    };
    cells.into_iter().chain([limits]).chain(inertial).flatten()
}

fn validate_limits(i: usize, l: [f64; 2]) -> Result<(), TableError> {
    finite(Some(i), "limits", &l)?;
    if l[0] > l[1] {
        return Err(TableError::InvertedLimits { joint: i });
    }
    Ok(())
}

/// The numbers of a link's inertial parameters, then its mass.
fn validate_inertia(i: usize, li: &Inertial<f64>) -> Result<(), TableError> {
    let at = Some(i);
    finite(at, "mass", &[li.mass])?;
    finite(at, "com", li.com.as_slice())?;
    finite(at, "inertia", li.inertia.as_slice())?;
    if li.mass < 0.0 {
        return Err(TableError::NegativeMass { joint: i });
    }
    Ok(())
}

/// A symmetric positive semi-definite inertia tensor (its entries finite).
fn validate_tensor(i: usize, li: &Inertial<f64>) -> Result<(), TableError> {
    if li.inertia != li.inertia.transpose() || !is_psd(&li.inertia) {
        return Err(TableError::InertiaNotPsd { joint: i });
    }
    Ok(())
}

/// Positive semi-definiteness of a symmetric 3×3 matrix by its principal minors (all of
/// them, not only the leading ones), with a tolerance relative to its scale.
fn is_psd(m: &Matrix3<f64>) -> bool {
    let scale = m.amax();
    let tol = 1e-12 * scale;
    let minor2 = |i: usize, j: usize| m[(i, i)] * m[(j, j)] - m[(i, j)] * m[(j, i)];
    let det = m[(0, 0)] * minor2(1, 2) - m[(0, 1)] * (m[(1, 0)] * m[(2, 2)] - m[(1, 2)] * m[(2, 0)])
        + m[(0, 2)] * (m[(1, 0)] * m[(2, 1)] - m[(1, 1)] * m[(2, 0)]);
    (0..3).all(|i| m[(i, i)] >= -tol)
        && [(0, 1), (0, 2), (1, 2)].iter().all(|&(i, j)| minor2(i, j) >= -tol * scale)
        && det >= -tol * scale * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arm() -> DhTable {
        DhTable::new("2R", Convention::Standard)
            .with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), Joint::revolute(0.0, 0.0, 1.0, 0.0)])
            .unwrap()
    }

    #[test]
    fn default_names_are_q_i() {
        let t = arm();
        assert_eq!(t.joints[0].name.as_str(), "q1");
        assert_eq!(t.joints[1].name.as_str(), "q2");
    }

    #[test]
    fn a_valid_table_validates() {
        assert_eq!(arm().validate(), Ok(()));
    }

    #[test]
    fn every_error_is_reported_in_file_order() {
        let mut t = arm();
        t.gravity[2] = f64::INFINITY;
        for j in t.joints.iter_mut() {
            j.inertial = Some(Inertial::new(1.0, [0.0; 3], [1.0, 1.0, 1.0, 0.0, 0.0, 0.0]));
        }
        t.joints[0].alpha = f64::NAN;
        // Two mistakes in one row: limits out of order and a tensor that is no body's.
        t.joints[1].limits = Some([1.0, -1.0]);
        t.joints[1].inertial = Some(Inertial::new(1.0, [0.0; 3], [1.0, 1.0, 1.0, 2.0, 0.0, 0.0]));
        let errors: Vec<_> = t.errors().collect();
        assert_eq!(
            errors,
            [
                TableError::NonFinite { joint: None, field: "gravity" },
                TableError::NonFinite { joint: Some(0), field: "alpha" },
                TableError::InvertedLimits { joint: 1 },
                TableError::InertiaNotPsd { joint: 1 },
            ]
        );
        assert_eq!(t.validate(), Err(errors[0]));
        // A non-finite tensor is one error, not also "not positive semi-definite".
        t.joints[1].inertial.as_mut().unwrap().inertia[(2, 2)] = f64::NAN;
        assert_eq!(t.errors().last(), Some(TableError::NonFinite { joint: Some(1), field: "inertia" }));
        let messages: Vec<_> = arm_with_three_mistakes().errors().map(|e| e.to_string()).collect();
        assert_eq!(
            messages,
            [
                "`tool`: not a finite number",
                "joint 1: `limits`: lower > upper; expected `[lower, upper]`",
                "joint 2: `d`: not a finite number",
            ]
        );
    }

    fn arm_with_three_mistakes() -> DhTable {
        let mut t = arm();
        t.tool = Some(Transform { xyz: [0.0, f64::NAN, 0.0], rpy: [0.0; 3] });
        t.joints[0].limits = Some([2.0, 1.0]);
        t.joints[1].d = f64::NEG_INFINITY;
        t
    }

    #[test]
    fn seventeen_joints_are_too_many() {
        let r = DhTable::new("x", Convention::Standard)
            .with_joints((0..17).map(|_| Joint::revolute(0.0, 0.0, 1.0, 0.0)));
        assert_eq!(r.unwrap_err(), TableError::TooManyJoints);
    }

    #[test]
    fn inverted_limits_are_rejected() {
        let mut t = arm();
        t.joints[1].limits = Some([1.0, -1.0]);
        assert_eq!(t.validate(), Err(TableError::InvertedLimits { joint: 1 }));
    }

    #[test]
    fn partial_inertia_is_rejected() {
        let mut t = arm();
        t.joints[0] = t.joints[0].clone().with_inertial(1.0, [0.0; 3], [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]);
        assert_eq!(t.validate(), Err(TableError::PartialInertia { joint: 1 }));
    }

    #[test]
    fn not_psd_is_rejected_and_psd_with_zero_moment_is_not() {
        let mut t = arm();
        for j in t.joints.iter_mut() {
            j.inertial = Some(Inertial::new(1.0, [0.0; 3], [0.0, 1.0, 1.0, 0.0, 0.0, 0.0]));
        }
        assert_eq!(t.validate(), Ok(()));
        t.joints[1].inertial = Some(Inertial::new(1.0, [0.0; 3], [1.0, 1.0, 1.0, 2.0, 0.0, 0.0]));
        assert_eq!(t.validate(), Err(TableError::InertiaNotPsd { joint: 1 }));
        t.joints[1].inertial = Some(Inertial::new(1.0, [0.0; 3], [1.0, 1.0, 1.0, 0.0, 0.0, 0.0]));
        t.joints[1].inertial.as_mut().unwrap().inertia[(0, 1)] = 0.1;
        assert_eq!(t.validate(), Err(TableError::InertiaNotPsd { joint: 1 }), "not symmetric");
    }

    #[test]
    fn negative_mass_and_nan_are_rejected_and_zero_mass_is_not() {
        let mut t = arm();
        for j in t.joints.iter_mut() {
            j.inertial = Some(Inertial::new(1.0, [0.0; 3], [1.0, 1.0, 1.0, 0.0, 0.0, 0.0]));
        }
        t.joints[0].inertial.as_mut().unwrap().mass = -1e-9;
        assert_eq!(t.validate(), Err(TableError::NegativeMass { joint: 0 }));
        t.joints[0].inertial.as_mut().unwrap().mass = 0.0;
        assert_eq!(t.validate(), Ok(()), "a massless link");
        t.joints[0].inertial.as_mut().unwrap().mass = -0.0;
        assert_eq!(t.validate(), Ok(()), "−0 is zero");
        t.joints[0].inertial.as_mut().unwrap().mass = 1.0;
        t.joints[1].a = f64::NAN;
        assert_eq!(t.validate(), Err(TableError::NonFinite { joint: Some(1), field: "a" }));
    }

    #[test]
    fn triangle_inequality_is_a_warning_not_an_error() {
        let mut t = arm();
        for j in t.joints.iter_mut() {
            j.inertial = Some(Inertial::new(1.0, [0.0; 3], [1.0, 1.0, 1.0, 0.0, 0.0, 0.0]));
        }
        t.joints[1].inertial = Some(Inertial::new(1.0, [0.0; 3], [0.1, 0.1, 1.0, 0.0, 0.0, 0.0]));
        assert_eq!(t.validate(), Ok(()));
        let w: Vec<_> = t.warnings().collect();
        assert_eq!(w, vec![TableWarning::TriangleInequality { joint: 1 }]);
    }

    #[test]
    fn a_massless_link_with_inertia_is_a_warning_and_with_a_com_offset_is_not() {
        let mut t = arm();
        // Corke's PUMA 560 link 1: m = 0, I = diag(0, 0.35, 0) (which also breaks the
        // triangle inequality), COM at the frame origin.
        t.joints[0].inertial = Some(Inertial::new(0.0, [0.0; 3], [0.0, 0.35, 0.0, 0.0, 0.0, 0.0]));
        // Massless, no inertia, an offset centre of mass: contributes nothing, no warning.
        t.joints[1].inertial = Some(Inertial::new(0.0, [0.3, -0.2, 0.1], [0.0; 6]));
        assert_eq!(t.validate(), Ok(()));
        let w: Vec<_> = t.warnings().collect();
        let expected = [TableWarning::TriangleInequality { joint: 0 }, TableWarning::MasslessWithInertia { joint: 0 }];
        assert_eq!(w, expected);
        assert_eq!(w.iter().map(TableWarning::joint).collect::<Vec<_>>(), [Some(0), Some(0)]);
        assert_eq!(
            w[1].to_string(),
            "joint 1: a massless link with a non-zero inertia (physically impossible, accepted as published)"
        );
        t.joints[0].inertial = Some(Inertial::new(0.0, [0.0; 3], [1e-12, 1e-12, 1e-12, 0.0, 0.0, 0.0]));
        assert_eq!(t.warnings().collect::<Vec<_>>(), [TableWarning::MasslessWithInertia { joint: 0 }], "however small");
    }
}
