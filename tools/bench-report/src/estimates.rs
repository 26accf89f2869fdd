//! Reading criterion's results: each benchmark directory holds `new/benchmark.json`
//! (its group, function and value ids) and `new/estimates.json` (point estimates in ns).

use std::fs;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::ReportError;

/// Which point estimate of criterion's to report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Statistic {
    /// The mean time per iteration.
    Mean,
    /// The median time per iteration.
    Median,
}

/// One timed benchmark: `implementation` (criterion's value id, e.g. `runtime`) of
/// `function` (e.g. `fk`) on `robot` (the group), `ns` per call.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Measurement {
    pub(crate) robot: String,
    pub(crate) function: String,
    pub(crate) implementation: String,
    pub(crate) ns: f64,
}

#[derive(Deserialize)]
struct Estimate {
    point_estimate: f64,
}

#[derive(Deserialize)]
struct Estimates {
    mean: Estimate,
    median: Estimate,
}

#[derive(Deserialize)]
struct BenchmarkJson {
    group_id: String,
    function_id: Option<String>,
    value_str: Option<String>,
}

/// The chosen point estimate, in ns, of an `estimates.json` text.
///
/// # Errors
/// [`ReportError::Json`] when the text is not criterion's estimates.
pub(crate) fn parse_estimates(json: &str, statistic: Statistic, path: &Path) -> Result<f64, ReportError> {
    let e: Estimates = serde_json::from_str(json).map_err(|e| ReportError::json(path, e))?;
    Ok(match statistic {
        Statistic::Mean => e.mean.point_estimate,
        Statistic::Median => e.median.point_estimate,
    })
}

/// The (group, function, value) ids of a `benchmark.json` text; `None` for a benchmark
/// without a function or value id, which is not of the `<function>/<implementation>` form.
///
/// # Errors
/// [`ReportError::Json`] when the text is not criterion's benchmark id.
pub(crate) fn parse_benchmark(json: &str, path: &Path) -> Result<Option<[String; 3]>, ReportError> {
    let b: BenchmarkJson = serde_json::from_str(json).map_err(|e| ReportError::json(path, e))?;
    Ok(b.function_id.zip(b.value_str).map(|(f, v)| [b.group_id, f, v]))
}

/// Every `<function>/<implementation>` benchmark under criterion's output directory
/// `root` (usually `target/criterion`), in path order.
///
/// # Errors
/// [`ReportError::Io`] or [`ReportError::Json`] on an unreadable directory or file.
pub(crate) fn collect(root: &Path, statistic: Statistic) -> Result<Vec<Measurement>, ReportError> {
    let mut found = Vec::new();
    for dir in benchmark_dirs(root)? {
        let new = dir.join("new");
        let id = parse_benchmark(&read(&new.join("benchmark.json"))?, &new.join("benchmark.json"))?;
        if let Some([robot, function, implementation]) = id {
            let path = new.join("estimates.json");
            let ns = parse_estimates(&read(&path)?, statistic, &path)?;
            found.push(Measurement { robot, function, implementation, ns });
        }
    }
    Ok(found)
}

/// One measurement per benchmark of `runs` (each run one criterion directory's), its
/// fastest: on a shared machine a run is slowed by others, never sped up, so the
/// minimum over interleaved runs is the closest to the code's own time. In the order of
/// first appearance.
pub(crate) fn fastest(runs: Vec<Vec<Measurement>>) -> Vec<Measurement> {
    let mut out: Vec<Measurement> = Vec::new();
    for m in runs.into_iter().flatten() {
        match out.iter_mut().find(|o| (&o.robot, &o.function, &o.implementation) == (&m.robot, &m.function, &m.implementation)) {
            Some(o) => o.ns = o.ns.min(m.ns),
            None => out.push(m),
        }
    }
    out
}

/// The directories under `root` that hold `new/estimates.json` and `new/benchmark.json`,
/// sorted.
fn benchmark_dirs(root: &Path) -> Result<Vec<PathBuf>, ReportError> {
    let mut dirs = Vec::new();
    let mut todo = vec![root.to_path_buf()];
    while let Some(dir) = todo.pop() {
        let new = dir.join("new");
        if new.join("estimates.json").is_file() && new.join("benchmark.json").is_file() {
            dirs.push(dir.clone());
        }
        for entry in fs::read_dir(&dir).map_err(|e| ReportError::io(&dir, e))? {
            let path = entry.map_err(|e| ReportError::io(&dir, e))?.path();
            if path.is_dir() {
                todo.push(path);
            }
        }
    }
    dirs.sort();
    Ok(dirs)
}

fn read(path: &Path) -> Result<String, ReportError> {
    fs::read_to_string(path).map_err(|e| ReportError::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An `estimates.json` as criterion 0.5 writes it (numbers from a real run).
    const ESTIMATES: &str = r#"{"mean":{"confidence_interval":{"confidence_level":0.95,"lower_bound":81.9,"upper_bound":83.1},"point_estimate":82.46,"standard_error":0.31},"median":{"confidence_interval":{"confidence_level":0.95,"lower_bound":81.5,"upper_bound":82.2},"point_estimate":81.87,"standard_error":0.2},"median_abs_dev":{"confidence_interval":{"confidence_level":0.95,"lower_bound":0.5,"upper_bound":1.2},"point_estimate":0.8,"standard_error":0.17},"slope":{"confidence_interval":{"confidence_level":0.95,"lower_bound":81.8,"upper_bound":82.9},"point_estimate":82.3,"standard_error":0.28},"std_dev":{"confidence_interval":{"confidence_level":0.95,"lower_bound":1.9,"upper_bound":4.2},"point_estimate":3.1,"standard_error":0.6}}"#;

    #[test]
    fn each_benchmark_at_its_fastest_run() {
        let m = |function: &str, ns: f64| Measurement { robot: "ur5".into(), function: function.into(), implementation: "generated".into(), ns };
        let runs = vec![vec![m("fk", 50.0), m("jacobian", 40.0)], vec![m("jacobian", 38.0), m("fk", 55.0), m("fk_many", 30.0)]];
        let got: Vec<(String, f64)> = fastest(runs).into_iter().map(|x| (x.function, x.ns)).collect();
        assert_eq!(got, [("fk".to_owned(), 50.0), ("jacobian".to_owned(), 38.0), ("fk_many".to_owned(), 30.0)]);
    }

    #[test]
    fn estimates_give_the_mean_or_the_median() {
        let p = Path::new("estimates.json");
        assert_eq!(parse_estimates(ESTIMATES, Statistic::Mean, p).unwrap(), 82.46);
        assert_eq!(parse_estimates(ESTIMATES, Statistic::Median, p).unwrap(), 81.87);
    }

    #[test]
    fn a_file_that_is_not_estimates_is_an_error_naming_it() {
        let e = parse_estimates(r#"{"mean": 3}"#, Statistic::Mean, Path::new("x/estimates.json")).unwrap_err();
        assert!(e.to_string().starts_with("x/estimates.json: "), "{e}");
    }

    #[test]
    fn benchmark_ids_split_into_robot_function_and_implementation() {
        let json = r#"{"group_id":"puma560","function_id":"fk","value_str":"k","throughput":null,"full_id":"puma560/fk/k","directory_name":"puma560/fk/k","title":"puma560/fk/k"}"#;
        let id = parse_benchmark(json, Path::new("b.json")).unwrap();
        assert_eq!(id, Some(["puma560".into(), "fk".into(), "k".into()]));
        let plain = r#"{"group_id":"runtime/scara","function_id":"fk","value_str":null,"throughput":null,"full_id":"runtime/scara/fk","directory_name":"runtime_scara/fk","title":"runtime/scara/fk"}"#;
        assert_eq!(parse_benchmark(plain, Path::new("b.json")).unwrap(), None);
    }

    #[test]
    fn collect_walks_a_criterion_directory() {
        let root = std::env::temp_dir().join(format!("bench-report-{}", std::process::id()));
        let new = root.join("scara/fk/runtime/new");
        fs::create_dir_all(&new).unwrap();
        fs::write(new.join("estimates.json"), ESTIMATES).unwrap();
        let id = r#"{"group_id":"scara","function_id":"fk","value_str":"runtime"}"#;
        fs::write(new.join("benchmark.json"), id).unwrap();
        fs::create_dir_all(root.join("scara/report")).unwrap();
        let found = collect(&root, Statistic::Median);
        fs::remove_dir_all(&root).unwrap();
        let want =
            Measurement { robot: "scara".into(), function: "fk".into(), implementation: "runtime".into(), ns: 81.87 };
        assert_eq!(found.unwrap(), vec![want]);
    }
}
