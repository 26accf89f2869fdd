//! The batches against the loop: per robot and scalar type, the time per configuration
//! of `fk_many`, `jacobian_many` and `inverse_dynamics_many` beside the loop they replace,
//! the scalar method per configuration storing into the same `out` (`<function>_loop`;
//! where that was not measured, one cycled call of the scalar method, `<function>`).
//! A batch that runs the loop's own code ([`LOOPED`]) is shown as the loop, not judged:
//! its ratio is the machine's noise.

use crate::table::{dash, line, rule, Row};

/// The functions that have a batch, `<function>_many`.
pub(crate) const BATCHED: [&str; 3] = ["fk", "jacobian", "inverse_dynamics"];

/// The batches that are the loop itself: `Kinematics::jacobian_many`, the trait's default,
/// calls `jacobian` per configuration in the generated code too (on lanes, J's light body
/// beside its 6·N outputs took 1.5–2.9× the loop's instructions).
pub(crate) const LOOPED: [&str; 1] = ["jacobian"];

/// The scalar types, by implementation.
const TYPES: [(&str, &str); 2] = [("generated", "f64"), ("generated_f32", "f32")];

/// ns of `implementation` of `function` on `robot`, where measured.
fn ns(rows: &[Row], robot: &str, function: &str, implementation: &str) -> Option<f64> {
    rows.iter().find(|r| r.robot == robot && r.function == function)?.ns.get(implementation).copied()
}

/// The markdown table: robot, type, then per batched function the loop and the batch
/// (with batch / loop, ✓ when ≤ 1; "the loop" for [`LOOPED`]), ns per configuration; and
/// the count of the other batches at most their loop's time. Empty when no batch was measured.
#[must_use]
pub(crate) fn markdown(rows: &[Row]) -> String {
    let mut robots: Vec<&str> = rows.iter().filter(|r| r.function.ends_with("_many")).map(|r| r.robot.as_str()).collect();
    robots.dedup();
    if robots.is_empty() {
        return String::new();
    }
    let mut header = vec!["robot".to_owned(), "type".to_owned()];
    header.extend(BATCHED.iter().flat_map(|f| [format!("`{f}` loop"), format!("`{f}_many`")]));
    let mut out = line(&header);
    out.push_str(&rule(header.len(), 2));
    let (mut met, mut all) = (0, 0);
    for robot in robots {
        for (implementation, ty) in TYPES {
            let mut cells = vec![robot.to_owned(), ty.to_owned()];
            for function in BATCHED {
                let one = ns(rows, robot, &format!("{function}_loop"), implementation).or_else(|| ns(rows, robot, function, implementation));
                let many = ns(rows, robot, &format!("{function}_many"), implementation);
                cells.push(one.map_or_else(dash, |t| format!("{t:.1}")));
                cells.push(match (one, many) {
                    (Some(_), Some(many)) if LOOPED.contains(&function) => format!("{many:.1} (the loop)"),
                    (Some(one), Some(many)) => {
                        let ok = many <= one;
                        (met, all) = (met + usize::from(ok), all + 1);
                        format!("{many:.1} ({:.2}× {})", many / one, if ok { "✓" } else { "✗" })
                    }
                    (_, many) => many.map_or_else(dash, |t| format!("{t:.1}")),
                });
            }
            out.push_str(&line(&cells));
        }
    }
    let looped = LOOPED.map(|f| format!("`{f}_many`")).join(", ");
    out.push_str(&format!("\n{met} of {all} batches on lanes take at most their loop's time per configuration; {looped} is the loop.\n"));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimates::Measurement;
    use crate::table::rows;

    fn m(function: &str, implementation: &str, ns: f64) -> Measurement {
        Measurement { robot: "puma560".into(), function: function.into(), implementation: implementation.into(), ns }
    }

    #[test]
    fn each_batch_is_set_against_its_loop() {
        let r = rows(&[
            m("fk", "generated", 50.0),
            m("fk_many", "generated", 40.0),
            m("jacobian", "generated", 50.0),
            m("jacobian_many", "generated", 60.0),
            m("fk", "generated_f32", 70.0),
            m("fk_many", "generated_f32", 20.0),
        ]);
        let md = markdown(&r);
        let lines: Vec<&str> = md.lines().collect();
        assert_eq!(lines[0], "| robot | type | `fk` loop | `fk_many` | `jacobian` loop | `jacobian_many` | `inverse_dynamics` loop | `inverse_dynamics_many` |");
        assert_eq!(lines[2], "| puma560 | f64 | 50.0 | 40.0 (0.80× ✓) | 50.0 | 60.0 (the loop) | — | — |");
        assert_eq!(lines[3], "| puma560 | f32 | 70.0 | 20.0 (0.29× ✓) | — | — | — | — |");
        assert_eq!(lines[5], "2 of 2 batches on lanes take at most their loop's time per configuration; `jacobian_many` is the loop.");
    }

    #[test]
    fn the_stored_loop_is_preferred_to_one_call() {
        let r = rows(&[m("fk", "generated", 50.0), m("fk_loop", "generated", 45.0), m("fk_many", "generated", 46.0)]);
        assert_eq!(markdown(&r).lines().nth(2), Some("| puma560 | f64 | 45.0 | 46.0 (1.02× ✗) | — | — | — | — |"));
    }

    #[test]
    fn no_batches_no_table() {
        assert_eq!(markdown(&rows(&[m("fk", "generated", 50.0)])), "");
    }
}
