//! `denavit ops`: operation counts of the generated functions (`ik_all`: of its
//! straight-line candidates, before the K(q) of each).

use std::fmt::Write as _;
use std::path::Path;

use denavit_runtime::DhTable;
use serde_json::{json, Map, Value};

pub(crate) fn run(path: &Path, as_json: bool) -> Result<String, String> {
    let table = DhTable::from_path(path).map_err(|e| e.to_string())?;
    let counts = denavit_codegen::op_counts(&table).map_err(|e| e.to_string())?;
    if as_json {
        let map: Map<String, Value> = counts
            .iter()
            .map(|(name, c)| {
                let v = json!({ "add": c.add, "mul": c.mul, "neg": c.neg, "div": c.div, "sqrt": c.sqrt, "sin_cos": c.sin_cos, "atan2": c.atan2 });
                ((*name).to_owned(), v)
            })
            .collect();
        return Ok(Value::Object(map).to_string() + "\n");
    }
    let mut out = format!("{}\n{:<30}{:>8}{:>8}{:>6}{:>6}{:>6}{:>9}{:>7}\n", table.name, "function", "add", "mul", "neg", "div", "sqrt", "sin_cos", "atan2");
    for (name, c) in &counts {
        let _ = writeln!(out, "{name:<30}{:>8}{:>8}{:>6}{:>6}{:>6}{:>9}{:>7}", c.add, c.mul, c.neg, c.div, c.sqrt, c.sin_cos, c.atan2);
    }
    Ok(out)
}
