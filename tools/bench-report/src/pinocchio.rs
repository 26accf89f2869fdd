//! Reading Pinocchio's times: the markdown table `benches/pinocchio/bench.cpp` prints,
//! rows `| puma560 | fk | 199.1 |` under the header `| robot | function | Pinocchio (ns) |`.

use std::collections::BTreeMap;
use std::path::Path;

use crate::error::ReportError;
use crate::estimates::Measurement;

/// The implementation name Pinocchio's measurements get.
pub(crate) const PINOCCHIO: &str = "pinocchio";

/// The table of the file `path`; see [`parse`].
///
/// # Errors
/// [`ReportError::Io`] when the file cannot be read, else as [`parse`].
pub(crate) fn read(path: &Path) -> Result<Vec<Measurement>, ReportError> {
    let text = std::fs::read_to_string(path).map_err(|e| ReportError::io(path, e))?;
    parse(&text, path)
}

/// The rows of the Pinocchio tables in `text` (the file `path`), as measurements of
/// [`PINOCCHIO`]. Lines that are not table rows, separator rows, and rows of tables with
/// another header are skipped.
///
/// # Errors
/// [`ReportError::Pinocchio`] naming the line of a malformed or repeated row, or when
/// there is no Pinocchio table or it has no rows.
pub(crate) fn parse(text: &str, path: &Path) -> Result<Vec<Measurement>, ReportError> {
    let error =
        |line: Option<usize>, message: String| ReportError::Pinocchio { path: path.to_path_buf(), line, message };
    let mut found = Vec::new();
    let mut first_seen: BTreeMap<(String, String), usize> = BTreeMap::new();
    let (mut in_table, mut headers) = (false, 0);
    for (n, text_line) in text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())) {
        let Some(cells) = cells(text_line) else { continue };
        if cells.first().is_some_and(|c| c.eq_ignore_ascii_case("robot")) {
            in_table = cells.len() == 3 && cells[2].to_ascii_lowercase().starts_with(PINOCCHIO);
            headers += usize::from(in_table);
            continue;
        }
        if !in_table || cells.iter().all(|c| !c.is_empty() && c.chars().all(|ch| matches!(ch, '-' | ':'))) {
            continue;
        }
        let [robot, function, ns] = cells[..] else {
            return Err(error(Some(n), format!("expected `| robot | function | ns |`, found {} cells", cells.len())));
        };
        let (robot, function) = (robot.trim_matches('`'), function.trim_matches('`'));
        for (what, name) in [("robot", robot), ("function", function)] {
            if name.is_empty() || name.contains(char::is_whitespace) {
                return Err(error(Some(n), format!("`{name}` is not a {what} name")));
            }
        }
        let ns = ns
            .parse::<f64>()
            .ok()
            .filter(|ns| ns.is_finite() && *ns > 0.0)
            .ok_or_else(|| error(Some(n), format!("`{ns}` is not a time in ns")))?;
        if let Some(first) = first_seen.insert((robot.to_owned(), function.to_owned()), n) {
            return Err(error(Some(n), format!("{robot} {function} again (first at line {first})")));
        }
        found.push(Measurement {
            robot: robot.to_owned(),
            function: function.to_owned(),
            implementation: PINOCCHIO.to_owned(),
            ns,
        });
    }
    if headers == 0 {
        return Err(error(None, "no table with the header `| robot | function | Pinocchio (ns) |`".to_owned()));
    }
    if found.is_empty() {
        return Err(error(None, "the Pinocchio table has no rows".to_owned()));
    }
    Ok(found)
}

/// The trimmed cells of a markdown table row, `None` for a line that is not one.
fn cells(line: &str) -> Option<Vec<&str>> {
    let inner = line.strip_prefix('|')?;
    let inner = inner.strip_suffix('|').unwrap_or(inner);
    Some(inner.split('|').map(str::trim).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(text: &str) -> Result<Vec<(String, String, f64)>, String> {
        parse(text, Path::new("pin.md"))
            .map(|ms| ms.into_iter().map(|m| (m.robot, m.function, m.ns)).collect())
            .map_err(|e| e.to_string())
    }

    fn row(robot: &str, function: &str, ns: f64) -> (String, String, f64) {
        (robot.into(), function.into(), ns)
    }

    /// What `run.sh` prints, the check line amid the table.
    const OUTPUT: &str = "\
| robot | function | Pinocchio (ns) |
|---|---|---:|
  Pinocchio against denavit's runtime: worst 3.1e-13 (K, J, D, tau, C qd, qdd)
| puma560 | fk | 199.1 |
| puma560 | inverse_dynamics | 412.0 |
  Pinocchio against denavit's runtime: worst 2.0e-13 (K, J, D, tau, C qd, qdd)
| iiwa7 | `mass_matrix` | 1.5e3 |
";

    #[test]
    fn the_rows_of_the_bench_output_are_read_and_the_rest_skipped() {
        let want = [
            row("puma560", "fk", 199.1),
            row("puma560", "inverse_dynamics", 412.0),
            row("iiwa7", "mass_matrix", 1500.0),
        ];
        assert_eq!(p(OUTPUT).unwrap(), want);
    }

    #[test]
    fn tables_with_another_header_are_skipped() {
        let text = format!("| robot | function | generated (ns) |\n|---|---|---:|\n| ur5 | fk | 1.0 |\n\n{OUTPUT}");
        assert_eq!(p(&text).unwrap().len(), 3);
    }

    #[test]
    fn a_malformed_row_is_an_error_naming_its_line() {
        let bad = |row: &str| p(&OUTPUT.replace("| puma560 | inverse_dynamics | 412.0 |", row)).unwrap_err();
        assert_eq!(bad("| puma560 | inverse_dynamics | fast |"), "pin.md:5: `fast` is not a time in ns");
        assert_eq!(bad("| puma560 | inverse_dynamics | -3 |"), "pin.md:5: `-3` is not a time in ns");
        assert_eq!(bad("| puma560 | 412.0 |"), "pin.md:5: expected `| robot | function | ns |`, found 2 cells");
        assert_eq!(bad("| | fk | 1 |"), "pin.md:5: `` is not a robot name");
        assert_eq!(bad("| puma560 | fk | 1 |"), "pin.md:5: puma560 fk again (first at line 4)");
    }

    #[test]
    fn a_file_without_a_pinocchio_table_is_an_error() {
        assert_eq!(
            p("no table here\n").unwrap_err(),
            "pin.md: no table with the header `| robot | function | Pinocchio (ns) |`"
        );
        assert_eq!(
            p("| robot | function | Pinocchio (ns) |\n|---|---|---:|\n").unwrap_err(),
            "pin.md: the Pinocchio table has no rows"
        );
    }
}
