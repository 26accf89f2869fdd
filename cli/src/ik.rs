//! `denavit ik`: the closed-form IK family of a table, the task it solves and the op
//! counts of the generated solver, or why the table is in none (in its cells). A table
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
        _ => ("other", POSE),
    }
}

pub(crate) fn run(path: &Path, as_json: bool) -> Result<String, String> {
    let table = DhTable::from_path(path).map_err(|e| e.to_string())?;
    let model = ik::model(&table);
    Ok(match (model, as_json) {
        (Ok(m), false) => {
            let c = m.function().count(&m.dag);
            format!(
                "{}: {}\nik_all: {} candidates; {} add, {} mul, {} neg, {} div, {} sqrt, {} sin_cos, {} atan2, then K(q) of each\n",
                table.name,
                m.family,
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
        (Err(why), false) => format!("{}: no closed-form family: {}\n", table.name, ik::explain(&table, &why)),
        (Ok(m), true) => {
            let (key, task) = describe(m.family);
            let c = m.function().count(&m.dag);
            let ops = json!({ "add": c.add, "mul": c.mul, "neg": c.neg, "div": c.div, "sqrt": c.sqrt, "sin_cos": c.sin_cos, "atan2": c.atan2 });
            json!({ "robot": table.name.as_str(), "family": key, "task": task, "candidates": m.candidates.len(), "ik_all": ops }).to_string() + "\n"
        }
        (Err(why), true) => {
            json!({ "robot": table.name.as_str(), "family": null, "reason": ik::explain(&table, &why) }).to_string() + "\n"
        }
    })
}
