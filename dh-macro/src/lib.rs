//! The `#[robot]` attribute of denavit. Glue only: the work is in `denavit-codegen`.

use proc_macro::TokenStream;

/// Generates closed-form kinematics (and dynamics) for a robot from its
/// Denavit–Hartenberg table, written inline, read from a TOML file or made from a chain
/// of a URDF.
///
/// # Three forms
///
/// The file form reads a table in denavit's TOML format (see `robots/README.md`), the
/// path relative to the package's `CARGO_MANIFEST_DIR`; cargo rebuilds when the file
/// changes. (This example runs in `dh-macro/`, hence the `../`; in a package whose
/// `robots/` is beside its Cargo.toml write `file = "robots/scara.toml"`.)
///
/// ```
/// #[denavit::robot(file = "../robots/scara.toml")]
/// pub struct Scara;
///
/// assert_eq!(Scara::JOINT_NAMES, ["q1", "q2", "q3", "q4"]);
/// ```
///
/// The URDF form reads the chain from link `root` (default: the URDF's root link) to
/// link `tip` of a URDF as a DH table, exactly the table `denavit urdf FILE --tip LINK
/// [--root LINK]` prints: q is the URDF's joint positions (same zero, same sign), the
/// world frame is the root link's, K(q) is the tip link's pose in it, inertials are
/// re-expressed in the DH link frames and the links carried rigidly by a chain link are
/// lumped into it. The path is relative to `CARGO_MANIFEST_DIR` as for `file`, and
/// cargo rebuilds when the URDF changes. At expansion time the URDF is also multiplied
/// out (its joint origins and motions) at 256 seeded configurations against the table's
/// K(q); a difference beyond 1e-9 is a compile error.
///
/// ```
/// use denavit::{ClosedFormIk, Kinematics, nalgebra::SVector};
///
/// #[denavit::robot(urdf = "../robots/urdf/ur5_robot.urdf", root = "base_link", tip = "tool0")]
/// pub struct Ur5;
///
/// assert_eq!(Ur5::JOINT_NAMES[1], "shoulder_lift_joint");        // the URDF's joints
/// let q = SVector::<f64, 6>::new(0.1, -0.7, 1.2, 0.3, -0.4, 2.0);
/// assert!((Ur5.fk(&q) - Ur5::chain().fk(&q)).amax() < 1e-12);
/// assert!((Ur5.fk(&SVector::<f64, 6>::zeros())[(0, 3)] - 0.81725).abs() < 1e-9);  // tool0 at q = 0
/// // Three parallel axes: the UR5 is in a closed-form family, so it has `ik_all`.
/// assert!(Ur5.ik_all(&Ur5.fk(&q)).iter().all(|s| (Ur5.fk(s) - Ur5.fk(&q)).amax() < 1e-9));
/// ```
///
/// The inline form reads like the lecture's table, one row per link, θ, d, a, α:
///
/// ```
/// use denavit::robot;
///
/// #[robot(
///     name = "KUKA SCARA",                                  // optional; default: the struct's name
///     convention = standard,                                // or `modified`; default `standard`
///     gravity = [0, 0, -9.81],                              // optional, m/s², world frame
///     base = { xyz = [0, 0, 100mm], rpy = [0, 0, 90deg] },  // optional, and so is `tool`
///     //          θ           d       a       α
///     revolute(   q1,         246mm,  125mm,  0   ),
///     revolute(   q2 - 90deg, 0,      225mm,  0,  limits = [-145deg, 145deg] ),
///     prismatic(  0,          q3,     0,      0,  limits = [0, 100mm] ),
///     revolute(   q4,         0,      0,      pi ),
/// )]
/// pub struct Scara;
///
/// assert_eq!(Scara::DOF, 4);
/// assert_eq!(Scara::JOINT_NAMES, ["q1", "q2", "q3", "q4"]);
/// let table = Scara::table();                 // the DhTable, SI units
/// assert_eq!(table.joints[0].d, 0.246);
/// let chain = Scara::chain();                 // the generic runtime twin, DhChain<f64, 4>
/// assert_eq!(chain, denavit::DhChain::<f64, 4>::from_table(&table).unwrap());
/// ```
///
/// # Grammar
///
/// The arguments are comma-separated entries, in any order, each at most once except
/// rows:
///
/// | entry | meaning |
/// |---|---|
/// | `file = "path.toml"` | the whole table from a file; nothing beside it but the generator options |
/// | `urdf = "path.urdf"` | the whole table from a URDF chain; beside it `tip` (required), `root`, `convention` and the generator options |
/// | `tip = "LINK"` | with `urdf`: the chain's last link, whose pose K(q) is |
/// | `root = "LINK"` | with `urdf`: the chain's first link, whose frame is the world frame (default: the URDF's root link) |
/// | `name = "…"` | the table's name (default: the struct's name) |
/// | `source = "…"` | where the numbers come from |
/// | `convention = standard` or `modified` | standard DH (the lecture) or modified DH (Craig: row i holds a_{i−1}, α_{i−1}); inline or with `urdf` |
/// | `gravity = [gx, gy, gz]` | gravity in the world frame, m/s² (default `[0, 0, -9.81]`) |
/// | `base = { xyz = [x, y, z], rpy = [r, p, y] }` | world ← frame 0; rpy as in URDF, R = Rz(y)·Ry(p)·Rx(r); either part may be left out |
/// | `tool = { … }` | frame n ← tool, as `base` |
/// | `revolute(θ, d, a, α, keys…)` | a revolute joint: its variable in the θ cell |
/// | `prismatic(θ, d, a, α, keys…)` | a prismatic joint: its variable in the d cell |
/// | `ik = "closed_form"` | generator option: `impl ClosedFormIk` (every solution of K(q) = target); a compile error naming the cells when the table is in no family it solves |
/// | `ik_free = "A3"` | generator option: `impl ClosedFormIkFree` for a 7-joint arm with that joint held |
/// | `listing = true` | generator option: `X::LISTING: &str`, the generated functions as formatted Rust (what `denavit expand` prints) |
///
/// A row has exactly four cells. The joint variable is an identifier written in its
/// cell, alone or with an offset: `q1`, `q2 - 90deg`, `q3 + 10mm`, `pi/2 + q4`; its
/// name becomes the joint's name (`JOINT_NAMES`). The other cells are constants. After
/// the cells come optional keys:
///
/// | key | meaning |
/// |---|---|
/// | `limits = [lower, upper]` | limits of q_i: angles for a revolute joint, lengths for a prismatic one |
/// | `mass = m` | mass of link i, kg |
/// | `com = [x, y, z]` | centre of mass in link frame i, lengths |
/// | `inertia = [ixx, iyy, izz, ixy, ixz, iyz]` | inertia tensor about the centre of mass in link frame i, kg·m² (tensor entries, as in URDF) |
///
/// `mass`, `com` and `inertia` come together, for every link or for none; with them the
/// robot also gets `Dynamics`.
///
/// Numbers are Rust literals with an optional unit suffix: `mm` or `m` for lengths,
/// `deg` or `rad` for angles (`246mm`, `0.1m`, `90deg`, `1.2rad`); a bare number is in
/// metres or radians where a length or an angle is expected, and a plain number
/// elsewhere (kg, kg·m², m/s²). `pi` (or `π`), parentheses and `+ - * /` combine them:
/// `pi/2`, `-pi`, `2*pi/3`, `1m - 20mm`. A bare number beyond ±2π where an angle is
/// expected (`-90` in the α cell, `limits = [-165, 165]` of a revolute joint) is most
/// likely degrees without `deg`: it is still radians, with a compiler warning at the
/// number (``use of deprecated constant `_::bare_angle`: `-90` in the α cell of joint 1
/// is -90 rad (-5156.6°) …; for degrees write `-90deg` ``); so is such an angle in a
/// table file without `units = { angle = "deg" }`.
///
/// A modified-convention table with a tool and inertial parameters:
///
/// ```
/// #[denavit::robot(
///     convention = modified,
///     tool = { xyz = [0, 0, 50mm] },
///     //        θ    d   a      α
///     revolute( q1,  0,  0,     0,      mass = 1.0, com = [0.25, 0, 0], inertia = [0, 0.02, 0.02, 0, 0, 0] ),
///     revolute( q2,  0,  500mm, -pi/2,  mass = 0.5, com = [0.2, 0, 0],  inertia = [0, 0.01, 0.01, 0, 0, 0] ),
/// )]
/// struct Arm;
///
/// assert!(Arm::table().has_dynamics());
/// assert_eq!(Arm::table().joints[1].alpha, -std::f64::consts::FRAC_PI_2);
/// ```
///
/// # What it generates
///
/// For `struct X` with N joints: the struct as written with a rustdoc showing its DH
/// table; `X::DOF: usize = N`; `X::JOINT_NAMES: [&str; N]`; `X::table() -> DhTable`;
/// `X::chain() -> DhChain<f64, N>`; and `impl Kinematics<T, N> for X` (and
/// `Dynamics<T, N>` when every link has inertial parameters) for every
/// `T: RealField + Copy`:
///
/// ```
/// # #[denavit::robot(file = "../robots/scara.toml")]
/// # pub struct Scara;
/// use denavit::{Dynamics, Kinematics, nalgebra::SVector};
///
/// let q = SVector::<f64, 4>::new(0.1, 0.2, -0.05, 0.4);
/// assert!((Scara.fk(&q) - Scara::chain().fk(&q)).amax() < 1e-12);
/// assert!((Scara.mass_matrix(&q) - Scara::chain().mass_matrix(&q)).amax() < 1e-12);
/// let k: denavit::nalgebra::Matrix4<f32> = Scara.fk(&q.cast::<f32>());   // the same code in f32
/// assert!((k.cast::<f64>() - Scara.fk(&q)).amax() < 1e-5);
/// ```
///
/// # Errors
///
/// Mistakes are compile errors on the offending tokens, all those of one table at once:
/// a missing or extra cell, a misplaced or second joint variable, an unknown unit, a
/// value with the wrong unit, an unknown or duplicate key, a file that cannot be read or
/// parsed (with its line and column), no joints or more than 16, and what
/// `DhTable::validate` rejects (limits out of order, a mass ≤ 0, inertial parameters for
/// some links only, an inertia tensor that is not positive semi-definite).
///
/// A table file reports every problem of the file at once, each as `path:line:column:
/// joint 2: `alpha`: …` on the `file = "…"` string. After a mistake the struct keeps its
/// inherent items and trait impls (placeholders, for the rows written), so that its
/// uses, such as `Scara.fk(&q)`, add no errors under the ones that matter.
///
/// A URDF's problems are the runtime loader's, on the `urdf = "…"` string, each as
/// `path:line:column: message`: a value that is not numbers (`joint `J2`: `<origin>`:
/// `xyz`: expected 3 finite numbers, found "0 0.089"`), a missing attribute or link, a
/// mimic, floating or planar joint on the chain, a `tip` or `root` that is not a link
/// (with the nearest names), a tip not below the root, a file that cannot be read (and
/// where it was looked for), xacro (run xacro first). So are `urdf` without `tip`, and
/// `tip` or `root` without `urdf`. What the URDF is accepted with but should be known
/// is a compiler warning on the string, with the URDF's line and column: a movable joint
/// off the chain held at 0 (a gripper's fingers: ``use of deprecated constant
/// `_::held_joint`: robots/urdf/panda.urdf:334:18: joint `panda_finger_joint1` is not on
/// the chain: held at 0, …``), nearly parallel axes (`_::nearly_parallel_axes`) and an
/// axis not of unit length (`_::normalised_axis`).
#[proc_macro_attribute]
pub fn robot(args: TokenStream, item: TokenStream) -> TokenStream {
    denavit_codegen::expand_robot(args.into(), item.into()).into()
}
