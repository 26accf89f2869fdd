//! The measurements as rows (robot, function) × columns (implementation), the speed
//! ratios between implementations, and the markdown table of both: one of the
//! functions of `Kinematics` + `Dynamics` ([`KERNELS`]), one of the IK solvers over
//! random poses ([`IK`], function [`IK_FUNCTION`]).

use std::collections::BTreeMap;
use std::fmt::Write;

use crate::estimates::Measurement;

/// The implementations in the order they are shown; others follow, sorted.
/// The floors: `libm_floor`, one scalar `T::sin_cos` per angle; `sin_cos_all_floor`, the
/// generated code's own lane-parallel `trig::sin_cos_all` call alone.
pub(crate) const KNOWN: [&str; 6] = ["generated", "generated_f32", "libm_floor", "sin_cos_all_floor", "runtime", "k"];

/// The functions in the order they are shown; others follow, sorted.
pub(crate) const FUNCTIONS: [&str; 8] =
    ["fk", "jacobian", "mass_matrix", "coriolis", "gravity", "inverse_dynamics", "forward_dynamics", "ik"];

/// The function id of the IK benchmarks (`benches/ik.rs`: `<robot>/ik_pose/<solver>`).
pub(crate) const IK_FUNCTION: &str = "ik_pose";

/// The IK solvers in the order they are shown; others follow, sorted.
pub(crate) const IK_KNOWN: [&str; 3] = ["closed_form", "numeric", "rs_opw"];

/// A ratio of two implementations' times: how many times as long the numerator takes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Ratio {
    /// The column heading.
    pub(crate) label: &'static str,
    pub(crate) numerator: &'static str,
    pub(crate) denominator: &'static str,
}

const fn ratio(label: &'static str, numerator: &'static str, denominator: &'static str) -> Ratio {
    Ratio { label, numerator, denominator }
}

/// The ratios shown: the speed-up of generated code over the runtime, how close it is
/// to its libm floor and to its `sin_cos_all` floor (the cost of the body's arithmetic),
/// the speed-up over k, k against the runtime, and f64 against f32.
pub(crate) const RATIOS: [Ratio; 6] = [
    ratio("runtime/generated", "runtime", "generated"),
    ratio("generated/libm floor", "generated", "libm_floor"),
    ratio("generated/sin_cos_all floor", "generated", "sin_cos_all_floor"),
    ratio("k/generated", "k", "generated"),
    ratio("k/runtime", "k", "runtime"),
    ratio("f64/f32", "generated", "generated_f32"),
];

/// The ratios of the IK table: the peer and the numeric IK against the closed form.
pub(crate) const IK_RATIOS: [Ratio; 2] =
    [ratio("rs_opw/closed_form", "rs_opw", "closed_form"), ratio("numeric/closed_form", "numeric", "closed_form")];

/// The columns of a table: the implementations shown first, and the ratios.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Layout {
    pub(crate) known: &'static [&'static str],
    pub(crate) ratios: &'static [Ratio],
}

/// The table of the functions of `Kinematics` + `Dynamics`.
pub(crate) const KERNELS: Layout = Layout { known: &KNOWN, ratios: &RATIOS };

/// The table of the IK solvers.
pub(crate) const IK: Layout = Layout { known: &IK_KNOWN, ratios: &IK_RATIOS };

/// Which side of its bound a ratio must be on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Bound {
    /// ratio ≥ the value.
    AtLeast(f64),
    /// ratio ≤ the value.
    AtMost(f64),
}

impl Bound {
    fn holds(self, r: f64) -> bool {
        match self {
            Self::AtLeast(b) => r >= b,
            Self::AtMost(b) => r <= b,
        }
    }
}

impl std::fmt::Display for Bound {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::AtLeast(b) => write!(f, "≥ {b}×"),
            Self::AtMost(b) => write!(f, "≤ {b}×"),
        }
    }
}

/// A goal: `ratio` of `function` within `bound` on every robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Goal {
    pub(crate) function: &'static str,
    pub(crate) ratio: Ratio,
    pub(crate) bound: Bound,
}

/// The goals of the issues: generated code at least 2× (fk), 3× (jacobian,
/// mass_matrix), 4× (inverse_dynamics), 5× (coriolis) faster than the runtime, and fk
/// within 15%, jacobian within 30% of the libm floor.
pub(crate) const GOALS: [Goal; 7] = [
    Goal { function: "fk", ratio: RATIOS[0], bound: Bound::AtLeast(2.0) },
    Goal { function: "jacobian", ratio: RATIOS[0], bound: Bound::AtLeast(3.0) },
    Goal { function: "mass_matrix", ratio: RATIOS[0], bound: Bound::AtLeast(3.0) },
    Goal { function: "coriolis", ratio: RATIOS[0], bound: Bound::AtLeast(5.0) },
    Goal { function: "inverse_dynamics", ratio: RATIOS[0], bound: Bound::AtLeast(4.0) },
    Goal { function: "fk", ratio: RATIOS[1], bound: Bound::AtMost(1.15) },
    Goal { function: "jacobian", ratio: RATIOS[1], bound: Bound::AtMost(1.3) },
];

/// The times of every implementation of one function on one robot, ns per call.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Row {
    pub(crate) robot: String,
    pub(crate) function: String,
    pub(crate) ns: BTreeMap<String, f64>,
}

impl Row {
    /// t_numerator / t_denominator, where both were measured.
    #[must_use]
    pub(crate) fn ratio(&self, r: &Ratio) -> Option<f64> {
        Some(self.ns.get(r.numerator)? / self.ns.get(r.denominator)?)
    }

    /// Whether the row meets `goal`: `None` when the goal is of another function or its
    /// ratio was not measured.
    #[must_use]
    pub(crate) fn meets(&self, goal: &Goal) -> Option<bool> {
        (self.function == goal.function).then_some(())?;
        Some(goal.bound.holds(self.ratio(&goal.ratio)?))
    }
}

/// The position of `function` in [`FUNCTIONS`], past its end for others.
fn rank(function: &str) -> usize {
    FUNCTIONS.iter().position(|f| *f == function).unwrap_or(FUNCTIONS.len())
}

/// The rows, sorted by robot, then function in the order of [`FUNCTIONS`].
#[must_use]
pub(crate) fn rows(measurements: &[Measurement]) -> Vec<Row> {
    let mut by_key: BTreeMap<(&str, usize, &str), BTreeMap<String, f64>> = BTreeMap::new();
    for m in measurements {
        by_key.entry((&m.robot, rank(&m.function), &m.function)).or_default().insert(m.implementation.clone(), m.ns);
    }
    by_key
        .into_iter()
        .map(|((robot, _, function), ns)| Row { robot: robot.to_owned(), function: function.to_owned(), ns })
        .collect()
}

/// The functions measured, in the order of [`FUNCTIONS`].
#[must_use]
pub(crate) fn functions(rows: &[Row]) -> Vec<&str> {
    let mut functions: Vec<&str> = rows.iter().map(|r| r.function.as_str()).collect();
    functions.sort_by_key(|f| (rank(f), *f));
    functions.dedup();
    functions
}

/// The columns: the `known` implementations, then any others measured, sorted.
#[must_use]
pub(crate) fn implementations<'a>(rows: impl IntoIterator<Item = &'a Row>, known: &[&str]) -> Vec<String> {
    let mut others: Vec<&String> =
        rows.into_iter().flat_map(|r| r.ns.keys()).filter(|k| !known.contains(&k.as_str())).collect();
    others.sort();
    others.dedup();
    let known = known.iter().map(|k| (*k).to_owned());
    known.chain(others.into_iter().cloned()).collect()
}

/// The markdown table: robot, function, ns per call of each implementation (in the
/// order of `layout`), then the ratios of `layout`, each marked ✓ or ✗ where it has a
/// goal; `—` where a value was not measured.
#[must_use]
pub(crate) fn markdown(rows: &[Row], layout: &Layout) -> String {
    let impls = implementations(rows, layout.known);
    let mut header = vec!["robot".to_owned(), "function".to_owned()];
    header.extend(impls.iter().map(|i| format!("{} (ns)", column_name(i))));
    header.extend(layout.ratios.iter().map(|r| r.label.to_owned()));
    let mut out = line(&header);
    out.push_str(&rule(header.len(), 2));
    for row in rows {
        let mut cells = vec![row.robot.clone(), format!("`{}`", row.function)];
        cells.extend(impls.iter().map(|i| row.ns.get(i).map_or_else(dash, |ns| format!("{ns:.1}"))));
        cells.extend(layout.ratios.iter().map(|r| {
            let mark = GOALS.iter().filter(|g| g.ratio == *r).find_map(|g| row.meets(g)).map(check_mark);
            row.ratio(r).map_or_else(dash, |x| format!("{x:.2}×{}", mark.unwrap_or_default()))
        }));
        out.push_str(&line(&cells));
    }
    out
}

/// The markdown table of the [`GOALS`]: a row per goal, the measured ratio per robot
/// marked ✓ or ✗, and on how many robots it is met.
#[must_use]
pub(crate) fn goals_markdown(rows: &[Row]) -> String {
    let mut robots: Vec<&str> = rows.iter().map(|r| r.robot.as_str()).collect();
    robots.dedup();
    let mut header = vec!["goal".to_owned()];
    header.extend(robots.iter().map(|r| (*r).to_owned()));
    header.push("met".to_owned());
    let mut out = line(&header);
    out.push_str(&rule(header.len(), 1));
    for goal in &GOALS {
        let mut cells = vec![format!("`{}` {} {}", goal.function, goal.ratio.label, goal.bound)];
        let (mut met, mut measured) = (0, 0);
        for robot in &robots {
            let row = rows.iter().find(|r| r.robot == *robot && r.function == goal.function);
            let cell = row.and_then(|r| Some((r.ratio(&goal.ratio)?, r.meets(goal)?)));
            cells.push(cell.map_or_else(dash, |(x, ok)| {
                measured += 1;
                met += usize::from(ok);
                format!("{x:.2}×{}", check_mark(ok))
            }));
        }
        cells.push(format!("{met} of {measured}"));
        out.push_str(&line(&cells));
    }
    out
}

/// The heading of an implementation's column: `libm_floor` as `libm floor`.
pub(crate) fn column_name(implementation: &str) -> String {
    implementation.strip_suffix("_floor").map_or_else(|| implementation.to_owned(), |i| format!("{i} floor"))
}

fn check_mark(ok: bool) -> &'static str {
    if ok {
        " ✓"
    } else {
        " ✗"
    }
}

/// The rule under a header of `n` columns, the first `text` left-aligned, the others
/// right-aligned.
pub(crate) fn rule(n: usize, text: usize) -> String {
    line(&(0..n).map(|i| if i < text { "---" } else { "---:" }.to_owned()).collect::<Vec<_>>())
}

pub(crate) fn dash() -> String {
    "—".to_owned()
}

pub(crate) fn line(cells: &[String]) -> String {
    let mut s = String::from("|");
    for c in cells {
        // Writing to a String cannot fail.
        let _ = write!(s, " {c} |");
    }
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(robot: &str, function: &str, implementation: &str, ns: f64) -> Measurement {
        Measurement { robot: robot.into(), function: function.into(), implementation: implementation.into(), ns }
    }

    fn sample() -> Vec<Row> {
        rows(&[
            m("ur5", "fk", "k", 900.0),
            m("ur5", "fk", "runtime", 150.0),
            m("ur5", "fk", "generated", 30.0),
            m("ur5", "fk", "libm_floor", 27.0),
            m("ur5", "fk", "sin_cos_all_floor", 20.0),
            m("scara", "jacobian", "runtime", 80.0),
            m("scara", "jacobian", "k", 1000.0),
        ])
    }

    #[test]
    fn rows_are_sorted_and_grouped() {
        let r = sample();
        assert_eq!(
            r.iter().map(|r| (r.robot.as_str(), r.function.as_str())).collect::<Vec<_>>(),
            [("scara", "jacobian"), ("ur5", "fk")]
        );
        assert_eq!(r[1].ns.len(), 5);
    }

    #[test]
    fn rows_follow_the_order_of_the_functions() {
        let r = rows(&[m("a", "ik", "runtime", 1.0), m("a", "coriolis", "runtime", 1.0), m("a", "fk", "runtime", 1.0)]);
        assert_eq!(functions(&r), ["fk", "coriolis", "ik"]);
    }

    #[test]
    fn ratios_divide_the_times_where_both_were_measured() {
        let r = sample();
        let [runtime_generated, _, _, k_generated, k_runtime, _] = RATIOS;
        assert_eq!(r[1].ratio(&runtime_generated), Some(5.0));
        assert_eq!(r[1].ratio(&k_generated), Some(30.0));
        assert_eq!(r[0].ratio(&k_runtime), Some(12.5));
        assert_eq!(r[0].ratio(&k_generated), None);
    }

    #[test]
    fn markdown_has_a_column_per_implementation_and_ratio() {
        let md = markdown(&sample(), &KERNELS);
        let lines: Vec<&str> = md.lines().collect();
        assert_eq!(
            lines[0],
            "| robot | function | generated (ns) | generated_f32 (ns) | libm floor (ns) | sin_cos_all floor (ns) \
             | runtime (ns) | k (ns) | runtime/generated | generated/libm floor | generated/sin_cos_all floor \
             | k/generated | k/runtime | f64/f32 |"
        );
        assert_eq!(lines[2], "| scara | `jacobian` | — | — | — | — | 80.0 | 1000.0 | — | — | — | — | 12.50× | — |");
        assert_eq!(
            lines[3],
            "| ur5 | `fk` | 30.0 | — | 27.0 | 20.0 | 150.0 | 900.0 | 5.00× ✓ | 1.11× ✓ | 1.50× | 30.00× | 6.00× | — |"
        );
    }

    #[test]
    fn goals_are_checked_per_robot_and_counted() {
        let r = rows(&[
            m("a", "fk", "runtime", 100.0),
            m("a", "fk", "generated", 40.0),
            m("a", "fk", "libm_floor", 38.0),
            m("a", "fk", "sin_cos_all_floor", 20.0),
            m("b", "fk", "runtime", 100.0),
            m("b", "fk", "generated", 60.0),
            m("a", "jacobian", "runtime", 100.0),
            m("a", "jacobian", "generated", 50.0),
        ]);
        assert_eq!(r[0].meets(&GOALS[0]), Some(true));
        assert_eq!(r[0].meets(&GOALS[1]), None);
        let md = goals_markdown(&r);
        let lines: Vec<&str> = md.lines().collect();
        assert_eq!(lines[0], "| goal | a | b | met |");
        assert_eq!(lines[2], "| `fk` runtime/generated ≥ 2× | 2.50× ✓ | 1.67× ✗ | 1 of 2 |");
        assert_eq!(lines[3], "| `jacobian` runtime/generated ≥ 3× | 2.00× ✗ | — | 0 of 1 |");
        assert_eq!(lines[7], "| `fk` generated/libm floor ≤ 1.15× | 1.05× ✓ | — | 1 of 1 |");
        assert_eq!(lines[8], "| `jacobian` generated/libm floor ≤ 1.3× | — | — | 0 of 0 |");
    }

    #[test]
    fn unknown_implementations_follow_the_known_ones() {
        let r = rows(&[m("a", "fk", "zeta", 1.0), m("a", "fk", "alpha", 1.0), m("a", "fk", "k", 1.0)]);
        assert_eq!(
            implementations(&r, &KNOWN),
            ["generated", "generated_f32", "libm_floor", "sin_cos_all_floor", "runtime", "k", "alpha", "zeta"]
        );
    }

    #[test]
    fn the_ik_table_has_the_solvers_and_their_ratios_to_the_closed_form() {
        let r = rows(&[
            m("puma560", IK_FUNCTION, "rs_opw", 3000.0),
            m("puma560", IK_FUNCTION, "closed_form", 1500.0),
            m("ur5", IK_FUNCTION, "numeric", 20000.0),
            m("ur5", IK_FUNCTION, "closed_form", 2500.0),
        ]);
        let md = markdown(&r, &IK);
        let lines: Vec<&str> = md.lines().collect();
        assert_eq!(
            lines[0],
            "| robot | function | closed_form (ns) | numeric (ns) | rs_opw (ns) | rs_opw/closed_form | numeric/closed_form |"
        );
        assert_eq!(lines[2], "| puma560 | `ik_pose` | 1500.0 | — | 3000.0 | 2.00× | — |");
        assert_eq!(lines[3], "| ur5 | `ik_pose` | 2500.0 | 20000.0 | — | — | 8.00× |");
    }
}
