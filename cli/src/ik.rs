//! `denavit ik`: the closed-form IK family of a table, the task it solves and the op
//! counts of the generated solver, or why the table is in none (in its cells); with
//! `--free A3` those of `ik_all_free` with that joint of a 7-joint table held. A table
//! outside the families is an answer, not an error.

use std::path::Path;

use denavit_codegen::ik;
use denavit_runtime::{DhTable, IkFamily};
use serde_json::json;

/// The family's key in `--json` and the components of the target it solves.
fn describe(family: IkFamily) -> (&'static str, &'static [&'static str]) {
    const POSE: &[&str] = &["x", "y", "z", "roll", "pitch", "yaw"];
    match family {
        IkFamily::Planar2R => ("planar_2r", &["x", "y"]),
        IkFamily::Planar3R => ("planar_3r", &["x", "y", "angle"]),
        IkFamily::Scara => ("scara", &["x", "y", "z", "yaw"]),
        IkFamily::SphericalWrist => ("spherical_wrist", POSE),
        IkFamily::ThreeParallel => ("three_parallel", POSE),
        IkFamily::PanPitchRoll => ("pan_pitch_roll", &["x", "y", "z", "pitch", "roll"]),
        _ => ("other", POSE),
    }
}

/// The solver of `table`, or with `free` the `ik_all_free` solver with that joint held
/// (the reason then in the runtime's words: its joints are the six others).
fn solver(table: &DhTable, free: Option<&str>) -> Result<Result<ik::IkModel, String>, String> {
    let Some(name) = free else { return Ok(ik::model(table).map_err(|e| ik::explain(table, &e))) };
    let joint = ik::joint_named(table, name).map_err(|why| format!("--free {name}: {why}"))?;
    Ok(ik::model_free(table, joint).map_err(|e| format!("with {name} held: {e}")))
}

/// "three_parallel, calibrated: 1.9e-3 rad, 0.9 mm": the nominal family of a calibrated
/// table and how far its axes are from it (nothing for a table in its family).
fn calibrated(m: &ik::IkModel) -> String {
    m.deviation.map_or(String::new(), |d| {
        format!("nominal: {}, calibrated: {:.1e} rad, {:.1} mm (each candidate refined on the table)\n", describe(m.family).0, d.angle, d.length * 1e3)
    })
}

pub(crate) fn run(path: &Path, free: Option<&str>, as_json: bool) -> Result<String, String> {
    let table = DhTable::from_path(path).map_err(|e| e.to_string())?;
    let held = free.map_or(String::new(), |name| format!(" with {name} held"));
    Ok(match (solver(&table, free)?, as_json) {
        (Ok(m), false) => {
            let c = m.function().count(&m.dag);
            format!(
                "{}{held}: {}\n{}{}: {} candidates; {} add, {} mul, {} neg, {} div, {} sqrt, {} sin_cos, {} atan2, then K(q) of each\n",
                table.name,
                m.family,
                calibrated(&m),
                m.function().name,
                m.candidates.len(),
                c.add,
                c.mul,
                c.neg,
                c.div,
                c.sqrt,
                c.sin_cos,
                c.atan2
            )
        }
        (Err(why), false) => format!("{}: no closed-form family: {why}\n", table.name),
        (Ok(m), true) => {
            let (key, task) = describe(m.family);
            let c = m.function().count(&m.dag);
            let ops = json!({ "add": c.add, "mul": c.mul, "neg": c.neg, "div": c.div, "sqrt": c.sqrt, "sin_cos": c.sin_cos, "atan2": c.atan2 });
            let mut v = json!({ "robot": table.name.as_str(), "family": key, "task": task, "candidates": m.candidates.len() });
            v[m.function().name] = ops;
            if let Some(name) = free {
                v["free"] = json!(name);
            }
            if let Some(d) = m.deviation {
                v["calibrated"] = json!({ "angle": d.angle, "length": d.length });
            }
            v.to_string() + "\n"
        }
        (Err(why), true) => json!({ "robot": table.name.as_str(), "family": null, "reason": why }).to_string() + "\n",
    })
}
