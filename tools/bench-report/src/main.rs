//! `bench-report`: criterion's estimates of the benchmarks with groups named after the
//! robot and ids `<function>/<implementation>` (`generated.rs`, `peers.rs`,
//! `runtime.rs`, `ik.rs`) as markdown on stdout — the times with their ratios, then the
//! goals met and missed, then the IK solvers (`ik_pose/<solver>`), then the speed-ups
//! of the generated code over the runtime and Pinocchio — an SVG bar chart of all the
//! times, `benchmarks.svg`, and one of the speed-ups, `speedup.svg`.
//!
//!     cargo run -p denavit-bench-report -- --criterion target/criterion --out docs/ \
//!         --pinocchio pinocchio.md
//!
//! Options: `--criterion DIR` (default `target/criterion`; repeated, the runs of each
//! directory, each benchmark at its fastest of them: interleaved runs on a shared
//! machine, `benches/batches.sh`), `--out DIR` where the charts
//! are written (default `docs`), `--statistic median|mean` (default median), `--table
//! FILE` to write the tables to a file as well, `--pinocchio FILE` the table
//! `benches/pinocchio/run.sh` prints (without it, no Pinocchio comparison).

mod batches;
mod chart;
mod error;
mod estimates;
mod pinocchio;
mod speedup;
mod speedup_chart;
mod table;

use std::path::PathBuf;
use std::process::ExitCode;

use error::ReportError;
use estimates::Statistic;

/// The parsed command line.
#[derive(Debug, PartialEq)]
struct Args {
    criterion: Vec<PathBuf>,
    out: PathBuf,
    statistic: Statistic,
    table: Option<PathBuf>,
    pinocchio: Option<PathBuf>,
}

const USAGE: &str =
    "usage: bench-report [--criterion DIR]... [--out DIR] [--statistic median|mean] [--table FILE] [--pinocchio FILE]";

fn parse_args(mut args: impl Iterator<Item = String>) -> Result<Args, ReportError> {
    let mut parsed = Args {
        criterion: Vec::new(),
        out: PathBuf::from("docs"),
        statistic: Statistic::Median,
        table: None,
        pinocchio: None,
    };
    while let Some(flag) = args.next() {
        let mut value = || args.next().ok_or_else(|| ReportError::Usage(format!("`{flag}` needs a value; {USAGE}")));
        match flag.as_str() {
            "--criterion" => parsed.criterion.push(value()?.into()),
            "--out" => parsed.out = value()?.into(),
            "--table" => parsed.table = Some(value()?.into()),
            "--pinocchio" => parsed.pinocchio = Some(value()?.into()),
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
    if parsed.criterion.is_empty() {
        parsed.criterion.push(PathBuf::from("target/criterion"));
    }
    Ok(parsed)
}

fn run(args: &Args) -> Result<(), ReportError> {
    let pinocchio = args.pinocchio.as_deref().map(pinocchio::read).transpose()?.unwrap_or_default();
    let mut runs = Vec::new();
    for dir in &args.criterion {
        runs.push(estimates::collect(dir, args.statistic)?);
    }
    let measurements = estimates::fastest(runs);
    if measurements.is_empty() {
        return Err(ReportError::NoBenchmarks(args.criterion[0].clone()));
    }
    let rows = table::rows(&measurements);
    let (ik, kernels): (Vec<table::Row>, Vec<table::Row>) =
        rows.iter().cloned().partition(|r| r.function == table::IK_FUNCTION);
    let mut md = format!("{}\n{}", table::markdown(&kernels, &table::KERNELS), table::goals_markdown(&kernels));
    if !ik.is_empty() {
        md = format!("{md}\n{}", table::markdown(&ik, &table::IK));
    }
    let batches = batches::markdown(&kernels);
    if !batches.is_empty() {
        md = format!("{md}\n{batches}");
    }
    let speedups = speedup::speedups(&kernels, &pinocchio);
    if !speedups.is_empty() {
        md = format!("{md}\n{}", speedup::markdown(&speedups));
    }
    print!("{md}");
    if let Some(path) = &args.table {
        std::fs::write(path, &md).map_err(|e| ReportError::io(path, e))?;
    }
    std::fs::create_dir_all(&args.out).map_err(|e| ReportError::io(&args.out, e))?;
    let svg = args.out.join("benchmarks.svg");
    chart::write_svg(&rows, &svg)?;
    eprintln!("wrote {}", svg.display());
    if speedups.is_empty() {
        eprintln!("no generated code measured with the runtime or Pinocchio: no speedup.svg");
    } else {
        let svg = args.out.join("speedup.svg");
        speedup_chart::write_svg(&speedups, &svg)?;
        eprintln!("wrote {}", svg.display());
    }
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
        let a = args("--criterion c --criterion c2 --out o --statistic mean --table t.md --pinocchio p.md").unwrap();
        let want = Args {
            criterion: vec!["c".into(), "c2".into()],
            out: "o".into(),
            statistic: Statistic::Mean,
            table: Some("t.md".into()),
            pinocchio: Some("p.md".into()),
        };
        assert_eq!(a, want);
        let d = args("").unwrap();
        assert_eq!((d.criterion, d.out, d.statistic), (vec!["target/criterion".into()], "docs".into(), Statistic::Median));
        assert_eq!((d.table, d.pinocchio), (None, None));
    }

    #[test]
    fn bad_arguments_say_what_was_expected() {
        assert!(args("--out").unwrap_err().to_string().starts_with("`--out` needs a value"));
        assert!(args("--statistic mode").unwrap_err().to_string().contains("expected `median` or `mean`"));
        assert!(args("--verbose").unwrap_err().to_string().starts_with("unknown argument `--verbose`"));
    }
}
