//! `bench-report`: criterion's estimates of the benchmarks with groups named after the
//! robot and ids `<function>/<implementation>` (`generated.rs`, `peers.rs`,
//! `runtime.rs`, `ik.rs`) as markdown on stdout — the times with their ratios, then the
//! goals met and missed, then the IK solvers (`ik_pose/<solver>`) — and an SVG bar
//! chart of all of them.
//!
//!     cargo run -p denavit-bench-report -- --criterion target/criterion --out docs/
//!
//! Options: `--criterion DIR` (default `target/criterion`), `--out DIR` where
//! `benchmarks.svg` is written (default `docs`), `--statistic median|mean` (default
//! median), `--table FILE` to write the table to a file as well.

mod chart;
mod error;
mod estimates;
mod table;

use std::path::PathBuf;
use std::process::ExitCode;

use error::ReportError;
use estimates::Statistic;

/// The parsed command line.
#[derive(Debug, PartialEq)]
struct Args {
    criterion: PathBuf,
    out: PathBuf,
    statistic: Statistic,
    table: Option<PathBuf>,
}

const USAGE: &str = "usage: bench-report [--criterion DIR] [--out DIR] [--statistic median|mean] [--table FILE]";

fn parse_args(mut args: impl Iterator<Item = String>) -> Result<Args, ReportError> {
    let mut parsed = Args {
        criterion: PathBuf::from("target/criterion"),
        out: PathBuf::from("docs"),
        statistic: Statistic::Median,
        table: None,
    };
    while let Some(flag) = args.next() {
        let mut value = || args.next().ok_or_else(|| ReportError::Usage(format!("`{flag}` needs a value; {USAGE}")));
        match flag.as_str() {
            "--criterion" => parsed.criterion = value()?.into(),
            "--out" => parsed.out = value()?.into(),
            "--table" => parsed.table = Some(value()?.into()),
            "--statistic" => {
                parsed.statistic = match value()?.as_str() {
                    "median" => Statistic::Median,
                    "mean" => Statistic::Mean,
                    other => {
                        return Err(ReportError::Usage(format!(
                            "unknown statistic `{other}`; expected `median` or `mean`"
                        )))
                    }
                }
            }
            other => return Err(ReportError::Usage(format!("unknown argument `{other}`; {USAGE}"))),
        }
    }
    Ok(parsed)
}

fn run(args: &Args) -> Result<(), ReportError> {
    let measurements = estimates::collect(&args.criterion, args.statistic)?;
    if measurements.is_empty() {
        return Err(ReportError::NoBenchmarks(args.criterion.clone()));
    }
    let rows = table::rows(&measurements);
    let (ik, kernels): (Vec<table::Row>, Vec<table::Row>) =
        rows.iter().cloned().partition(|r| r.function == table::IK_FUNCTION);
    let mut md = format!("{}\n{}", table::markdown(&kernels, &table::KERNELS), table::goals_markdown(&kernels));
    if !ik.is_empty() {
        md = format!("{md}\n{}", table::markdown(&ik, &table::IK));
    }
    print!("{md}");
    if let Some(path) = &args.table {
        std::fs::write(path, &md).map_err(|e| ReportError::io(path, e))?;
    }
    std::fs::create_dir_all(&args.out).map_err(|e| ReportError::io(&args.out, e))?;
    let svg = args.out.join("benchmarks.svg");
    chart::write_svg(&rows, &svg)?;
    eprintln!("wrote {}", svg.display());
    Ok(())
}

fn main() -> ExitCode {
    match parse_args(std::env::args().skip(1)).and_then(|a| run(&a)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench-report: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Result<Args, ReportError> {
        parse_args(s.split_whitespace().map(String::from))
    }

    #[test]
    fn flags_set_their_values_and_default_otherwise() {
        let a = args("--criterion c --out o --statistic mean --table t.md").unwrap();
        let want =
            Args { criterion: "c".into(), out: "o".into(), statistic: Statistic::Mean, table: Some("t.md".into()) };
        assert_eq!(a, want);
        let d = args("").unwrap();
        assert_eq!((d.criterion, d.out, d.statistic), ("target/criterion".into(), "docs".into(), Statistic::Median));
    }

    #[test]
    fn bad_arguments_say_what_was_expected() {
        assert!(args("--out").unwrap_err().to_string().starts_with("`--out` needs a value"));
        assert!(args("--statistic mode").unwrap_err().to_string().contains("expected `median` or `mean`"));
        assert!(args("--verbose").unwrap_err().to_string().starts_with("unknown argument `--verbose`"));
    }
}
