//! What the main job prints, as text, so that a test can pin it (`tests/main_job.rs`):
//! the lecture's SCARA, its DH table, the generated K(q), every closed-form IK solution
//! of a target and the generated code against the runtime.

use std::fmt::Write;

use denavit::closed_form::ClosedFormIk;
use denavit::nalgebra::{Matrix4, Rotation3, Vector3};
use denavit::{robot, DhTable, JointKind, Kinematics};

use crate::common::{self, FUNCTIONS};

/// The SCARA of lecture II, generated from its table, with its closed-form IK demanded
/// and its generated code kept as text (`Scara::LISTING`).
#[robot(file = "robots/scara.toml", ik = "closed_form", listing = true)]
pub(crate) struct Scara;

/// Random states at which generated and runtime are compared.
pub(crate) const CONFIGS: u64 = 1000;
/// The largest relative difference accepted, generated against runtime and in the IK
/// round trip.
pub(crate) const TOLERANCE: f64 = 1e-9;

/// The DH table in the lecture's units: θ_i, d_i, a_i, α_i, the joint variable in its cell.
pub(crate) fn table(table: &DhTable) -> String {
    let mut out = format!("{} ({:?} DH)\n\n", table.name, table.convention);
    out.push_str("  i  joint  type        θ [deg]     d [mm]     a [mm]    α [deg]\n");
    for (i, j) in table.joints.iter().enumerate() {
        let (theta, d) = match j.kind {
            JointKind::Revolute => (variable(&j.name, j.theta.to_degrees()), format!("{:.1}", j.d * 1e3)),
            JointKind::Prismatic => (format!("{:.1}", j.theta.to_degrees()), variable(&j.name, j.d * 1e3)),
        };
        let kind = format!("{:?}", j.kind).to_lowercase();
        let (a, alpha) = (j.a * 1e3, j.alpha.to_degrees());
        let _ = writeln!(out, "  {}  {:<5}  {kind:<9}  {theta:>9}  {d:>9}  {a:>9.1}  {alpha:>9.1}", i + 1, j.name);
    }
    out
}

/// A joint variable's cell: `q1`, or `q1 + 90.0` with an offset.
fn variable(name: &str, offset: f64) -> String {
    if offset == 0.0 {
        name.to_owned()
    } else {
        format!("{name} {offset:+.1}")
    }
}

/// The body of the generated K(q) as `#[robot]` emitted it (`Scara::LISTING`): `fk`
/// runs it on one configuration, `fk_many` on lanes of several.
pub(crate) fn fk_source() -> String {
    let body = function(Scara::LISTING, "fk_lanes").unwrap_or("(no fn fk_lanes in the listing)");
    let mut out = String::from("K(q), the generated closed form (`fk` runs this body):\n\n");
    for line in body.lines() {
        out.push_str(line.strip_prefix("    ").unwrap_or(line));
        out.push('\n');
    }
    out
}

/// The function `name` of a listing, from `fn name` to its closing brace.
fn function<'a>(listing: &'a str, name: &str) -> Option<&'a str> {
    let start = listing.find(&format!("    fn {name}"))?;
    let rest = &listing[start..];
    let end = rest.find("\n    }\n").map_or(rest.len(), |e| e + "\n    }".len());
    Some(&rest[..end])
}

/// The target of the IK demo: x, y, z and yaw of the SCARA's task.
pub(crate) fn ik_target() -> Matrix4<f64> {
    let (x, y, z, yaw) = (0.25, 0.15, 0.10, 30f64.to_radians());
    Matrix4::new_translation(&Vector3::new(x, y, z)) * Rotation3::from_axis_angle(&Vector3::z_axis(), yaw).to_homogeneous()
}

/// Every closed-form solution of K(q) = [`ik_target`] (`Scara.ik_all`), each with its
/// K(q) error; an error when there are not two (elbow left and right) or one misses.
pub(crate) fn ik_solutions() -> Result<String, String> {
    let target = ik_target();
    let solutions = Scara.ik_all(&target);
    let mut out = String::from("IK: every solution of K(q) = target (x = 0.25 m, y = 0.15 m, z = 0.10 m, yaw = 30°), `Scara.ik_all`\n");
    out.push_str("  elbow   q1 [deg]   q2 [deg]    q3 [mm]   q4 [deg]   max |K(q) − target|\n");
    for q in &solutions {
        let error = (Scara.fk(q) - target).amax();
        let elbow = if q[1] > 0.0 { "left " } else { "right" };
        let deg = |x: f64| x.to_degrees();
        let _ = writeln!(out, "  {elbow}  {:>9.3}  {:>9.3}  {:>9.3}  {:>9.3}   {error:.1e}", deg(q[0]), deg(q[1]), q[2] * 1e3, deg(q[3]));
        if error > TOLERANCE {
            return Err(format!("K of the IK solution {q:?} misses the target by {error:.1e}"));
        }
    }
    match solutions.len() {
        2 => Ok(out),
        n => Err(format!("expected the two elbow solutions, ik_all found {n}")),
    }
}

/// The max abs error per function, generated against runtime at [`CONFIGS`] random
/// states; an error where a relative error exceeds [`TOLERANCE`].
pub(crate) fn comparison() -> Result<String, String> {
    let errors = common::errors_f64(&Scara, &Scara::chain(), &Scara::table(), CONFIGS);
    let mut out = format!("generated vs runtime (`Scara::chain()`) at {CONFIGS} random (q, q̇, q̈): max |generated − runtime|\n");
    for (name, e) in FUNCTIONS.iter().zip(&errors) {
        let _ = writeln!(out, "  {name:<17} {:.1e}", e.max_abs);
    }
    match FUNCTIONS.iter().zip(&errors).find(|(_, e)| e.max_rel > TOLERANCE) {
        Some((name, e)) => Err(format!("generated {name} differs from the runtime by {:.1e} relative", e.max_rel)),
        None => Ok(out),
    }
}
