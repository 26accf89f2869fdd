//! The tool on a fake criterion directory of the six benchmarked robots and a fake
//! Pinocchio table for puma560 and iiwa7, written under `CARGO_TARGET_TMPDIR`
//! (`bench-report-fixture/`) and left there to look at:
//! `criterion/`, `pinocchio.md`, and the outputs `out/`, `table.md`.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The functions, in the order of the times below.
const FUNCTIONS: [&str; 7] =
    ["fk", "jacobian", "mass_matrix", "coriolis", "gravity", "inverse_dynamics", "forward_dynamics"];

/// Per robot, the generated code's ns per call and runtime / generated, per function.
const ROBOTS: [(&str, [f64; 7], [f64; 7]); 6] = [
    ("scara", [18.0, 31.0, 52.0, 110.0, 25.0, 64.0, 150.0], [2.6, 3.5, 4.4, 8.1, 3.2, 4.3, 2.2]),
    ("puma560", [42.0, 88.0, 140.0, 390.0, 61.0, 170.0, 420.0], [3.4, 4.1, 5.2, 9.8, 4.0, 4.9, 2.7]),
    ("ur5", [38.0, 80.0, 128.0, 350.0, 57.0, 158.0, 395.0], [3.6, 4.4, 5.5, 10.4, 4.1, 5.1, 2.8]),
    ("panda", [55.0, 112.0, 205.0, 560.0, 80.0, 230.0, 610.0], [3.1, 3.9, 4.8, 9.2, 3.7, 4.6, 2.5]),
    ("iiwa7", [50.0, 104.0, 190.0, 520.0, 74.0, 215.0, 575.0], [3.3, 4.0, 5.0, 9.5, 3.8, 4.7, 2.6]),
    ("stanford", [40.0, 84.0, 136.0, 380.0, 60.0, 165.0, 410.0], [2.9, 3.7, 4.9, 9.0, 3.6, 4.5, 2.4]),
];

/// Pinocchio's ns per call on puma560 and iiwa7, as `benches/pinocchio/run.sh` prints it.
const PINOCCHIO: &str = "\
| robot | function | Pinocchio (ns) |
|---|---|---:|
  Pinocchio against denavit's runtime: worst 3.1e-13 (K, J, D, tau, C qd, qdd)
| puma560 | fk | 199.1 |
| puma560 | jacobian | 281.6 |
| puma560 | mass_matrix | 406.0 |
| puma560 | gravity | 171.0 |
| puma560 | inverse_dynamics | 391.0 |
| puma560 | coriolis | 2613.0 |
| puma560 | forward_dynamics | 798.0 |
  Pinocchio against denavit's runtime: worst 2.6e-13 (K, J, D, tau, C qd, qdd)
| iiwa7 | fk | 255.0 |
| iiwa7 | jacobian | 343.2 |
| iiwa7 | mass_matrix | 532.0 |
| iiwa7 | gravity | 207.2 |
| iiwa7 | inverse_dynamics | 473.0 |
| iiwa7 | coriolis | 3380.0 |
| iiwa7 | forward_dynamics | 1035.0 |
";

fn estimates(ns: f64) -> String {
    let e = |x: f64| {
        format!(
            r#"{{"confidence_interval":{{"confidence_level":0.95,"lower_bound":{},"upper_bound":{}}},"point_estimate":{x},"standard_error":0.1}}"#,
            x * 0.99,
            x * 1.01
        )
    };
    format!(r#"{{"mean":{},"median":{},"std_dev":{}}}"#, e(ns * 1.01), e(ns), e(ns * 0.02))
}

fn bench(root: &Path, robot: &str, function: &str, implementation: &str, ns: f64) {
    let new = root.join(robot).join(function).join(implementation).join("new");
    fs::create_dir_all(&new).unwrap();
    fs::write(new.join("estimates.json"), estimates(ns)).unwrap();
    let id = format!(r#"{{"group_id":"{robot}","function_id":"{function}","value_str":"{implementation}"}}"#);
    fs::write(new.join("benchmark.json"), id).unwrap();
}

/// The fixture's directory, made afresh: the criterion directory and the Pinocchio table.
fn fixture(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = fs::remove_dir_all(&dir);
    let criterion = dir.join("criterion");
    for (robot, generated, runtime) in ROBOTS {
        for (i, function) in FUNCTIONS.iter().enumerate() {
            bench(&criterion, robot, function, "generated", generated[i]);
            bench(&criterion, robot, function, "generated_f32", generated[i] * 0.8);
            bench(&criterion, robot, function, "runtime", generated[i] * runtime[i]);
        }
        for (function, g) in [("fk", generated[0]), ("jacobian", generated[1])] {
            bench(&criterion, robot, function, "libm_floor", g * 0.9);
            bench(&criterion, robot, function, "sin_cos_all_floor", g * 0.5);
        }
        bench(&criterion, robot, "fk", "k", generated[0] * runtime[0] * 8.0);
    }
    fs::write(dir.join("pinocchio.md"), PINOCCHIO).unwrap();
    dir
}

fn run(dir: &Path, pinocchio: Option<&str>) -> std::process::Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_bench-report"));
    cmd.arg("--criterion").arg(dir.join("criterion")).arg("--out").arg(dir.join("out"));
    cmd.arg("--table").arg(dir.join("table.md"));
    if let Some(p) = pinocchio {
        cmd.arg("--pinocchio").arg(dir.join(p));
    }
    cmd.output().unwrap()
}

#[test]
fn the_report_of_six_robots_and_pinocchio_on_two() {
    let dir = fixture("bench-report-fixture");
    let out = run(&dir, Some("pinocchio.md"));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let table = fs::read_to_string(dir.join("table.md")).unwrap();
    assert_eq!(String::from_utf8_lossy(&out.stdout), table);
    let lines: Vec<&str> = table.lines().collect();
    for want in [
        "| robot | function | generated (ns) | runtime/generated | Pinocchio/generated |",
        "| puma560 | `fk` | 42.0 | 3.40× | 4.74× |",
        "| puma560 | `coriolis` | 390.0 | 9.80× | 6.70× |",
        "| iiwa7 | `forward_dynamics` | 575.0 | 2.60× | 1.80× |",
        "| scara | `fk` | 18.0 | 2.60× | — |",
        "| `fk` generated/libm floor ≤ 1.15× | 1.11× ✓ | 1.11× ✓ | 1.11× ✓ | 1.11× ✓ | 1.11× ✓ | 1.11× ✓ | 6 of 6 |",
    ] {
        assert!(lines.contains(&want), "no line {want} in\n{table}");
    }
    // gravity is in the full table, not among the speed-ups.
    assert!(!lines.iter().any(|l| l.starts_with("| puma560 | `gravity` | 61.0 | 4.00× |")));
    assert!(table.contains("| libm floor (ns) | sin_cos_all floor (ns) |"));
    let svg = fs::read_to_string(dir.join("out/speedup.svg")).unwrap();
    for want in [">puma560<", ">stanford<", ">inverse_dynamics<", ">4.7×<", ">9.8×<", ">1×<", "than Pinocchio"] {
        assert!(svg.contains(want), "no {want} in speedup.svg");
    }
    assert!(dir.join("out/benchmarks.svg").is_file());
}

#[test]
fn without_pinocchio_only_the_runtime_comparison() {
    let dir = fixture("bench-report-fixture-runtime");
    let out = run(&dir, None);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let table = fs::read_to_string(dir.join("table.md")).unwrap();
    assert!(table.lines().any(|l| l == "| puma560 | `fk` | 42.0 | 3.40× |"), "{table}");
    let svg = fs::read_to_string(dir.join("out/speedup.svg")).unwrap();
    assert!(!svg.contains("Pinocchio") && svg.contains("than denavit's runtime"));
}

#[test]
fn a_malformed_pinocchio_row_fails_naming_its_line() {
    let dir = fixture("bench-report-fixture-bad");
    fs::write(dir.join("bad.md"), PINOCCHIO.replace("| 281.6 |", "| 2 81 |")).unwrap();
    let out = run(&dir, Some("bad.md"));
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.md:5: `2 81` is not a time in ns"), "{err}");
}
