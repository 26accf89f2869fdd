//! The speed-ups of the generated code, the README's numbers: runtime / generated and
//! Pinocchio / generated per robot and function of [`FUNCTIONS`].

use crate::estimates::Measurement;
use crate::pinocchio::PINOCCHIO;
use crate::table::{dash, line, rule, Row};

/// The functions compared, in order.
pub(crate) const FUNCTIONS: [&str; 6] =
    ["fk", "jacobian", "mass_matrix", "coriolis", "inverse_dynamics", "forward_dynamics"];

/// How many times as long the runtime and Pinocchio take as the generated code, on one
/// robot and function; `None` where not measured.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Speedup {
    pub(crate) robot: String,
    pub(crate) function: String,
    /// The generated code's ns per call.
    pub(crate) generated: f64,
    pub(crate) runtime: Option<f64>,
    pub(crate) pinocchio: Option<f64>,
}

/// The speed-ups of `rows` (in their order) with Pinocchio's times `pinocchio`, for the
/// rows of [`FUNCTIONS`] with the generated code and a ratio measured.
#[must_use]
pub(crate) fn speedups(rows: &[Row], pinocchio: &[Measurement]) -> Vec<Speedup> {
    rows.iter()
        .filter(|r| FUNCTIONS.contains(&r.function.as_str()))
        .filter_map(|r| {
            let generated = *r.ns.get("generated")?;
            let over = |ns: f64| Some(ns / generated).filter(|x| x.is_finite() && *x > 0.0);
            let p = pinocchio
                .iter()
                .find(|m| m.robot == r.robot && m.function == r.function && m.implementation == PINOCCHIO);
            let s = Speedup {
                robot: r.robot.clone(),
                function: r.function.clone(),
                generated,
                runtime: r.ns.get("runtime").and_then(|ns| over(*ns)),
                pinocchio: p.and_then(|m| over(m.ns)),
            };
            (s.runtime.is_some() || s.pinocchio.is_some()).then_some(s)
        })
        .collect()
}

/// The markdown table: robot, function, generated ns, runtime/generated, and
/// Pinocchio/generated when any was measured.
#[must_use]
pub(crate) fn markdown(speedups: &[Speedup]) -> String {
    let with_pinocchio = speedups.iter().any(|s| s.pinocchio.is_some());
    let mut header: Vec<String> = ["robot", "function", "generated (ns)", "runtime/generated"].map(String::from).into();
    if with_pinocchio {
        header.push("Pinocchio/generated".to_owned());
    }
    let mut out = line(&header);
    out.push_str(&rule(header.len(), 2));
    let ratio = |r: Option<f64>| r.map_or_else(dash, |r| format!("{r:.2}×"));
    for s in speedups {
        let mut cells =
            vec![s.robot.clone(), format!("`{}`", s.function), format!("{:.1}", s.generated), ratio(s.runtime)];
        if with_pinocchio {
            cells.push(ratio(s.pinocchio));
        }
        out.push_str(&line(&cells));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::rows;

    fn m(robot: &str, function: &str, implementation: &str, ns: f64) -> Measurement {
        Measurement { robot: robot.into(), function: function.into(), implementation: implementation.into(), ns }
    }

    fn sample() -> (Vec<Row>, Vec<Measurement>) {
        let rows = rows(&[
            m("puma560", "fk", "generated", 40.0),
            m("puma560", "fk", "runtime", 300.0),
            m("puma560", "gravity", "generated", 50.0),
            m("puma560", "gravity", "runtime", 150.0),
            m("puma560", "coriolis", "generated", 200.0),
            m("ur5", "fk", "generated", 30.0),
            m("ur5", "fk", "runtime", 90.0),
            m("ur5", "jacobian", "runtime", 90.0),
        ]);
        let pinocchio = vec![m("puma560", "fk", PINOCCHIO, 200.0), m("puma560", "coriolis", PINOCCHIO, 1000.0)];
        (rows, pinocchio)
    }

    #[test]
    fn speedups_divide_by_the_generated_time_and_skip_what_has_no_ratio() {
        let (rows, pinocchio) = sample();
        let s = speedups(&rows, &pinocchio);
        let got: Vec<_> = s.iter().map(|s| (s.robot.as_str(), s.function.as_str(), s.runtime, s.pinocchio)).collect();
        assert_eq!(
            got,
            [
                ("puma560", "fk", Some(7.5), Some(5.0)),
                ("puma560", "coriolis", None, Some(5.0)),
                ("ur5", "fk", Some(3.0), None)
            ]
        );
    }

    #[test]
    fn the_table_has_the_pinocchio_column_only_when_pinocchio_was_measured() {
        let (rows, pinocchio) = sample();
        let md = markdown(&speedups(&rows, &pinocchio));
        let lines: Vec<&str> = md.lines().collect();
        assert_eq!(lines[0], "| robot | function | generated (ns) | runtime/generated | Pinocchio/generated |");
        assert_eq!(lines[1], "| --- | --- | ---: | ---: | ---: |");
        assert_eq!(lines[2], "| puma560 | `fk` | 40.0 | 7.50× | 5.00× |");
        assert_eq!(lines[3], "| puma560 | `coriolis` | 200.0 | — | 5.00× |");
        assert_eq!(lines[4], "| ur5 | `fk` | 30.0 | 3.00× | — |");
        let md = markdown(&speedups(&rows, &[]));
        assert_eq!(
            md.lines().collect::<Vec<_>>(),
            [
                "| robot | function | generated (ns) | runtime/generated |",
                "| --- | --- | ---: | ---: |",
                "| puma560 | `fk` | 40.0 | 7.50× |",
                "| ur5 | `fk` | 30.0 | 3.00× |",
            ]
        );
    }
}
