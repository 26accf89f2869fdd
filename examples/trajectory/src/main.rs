//! The lecture's trajectory problem, y(t) → q(t): the PUMA 560 tracks a straight line and
//! a circle at a fixed orientation, by the generated closed-form `ik_nearest`
//! (`#[robot(…, ik = "closed_form")]`: the branch kept, each sample's solution nearest
//! the previous q) and by the numeric `Kinematics::ik` warm-started from the previous q.
//! The README's plot is this example's output (`docs/trajectory.svg`). The line takes the wrist through
//! q5 = 0 (the boundary of the wrist flip). Prints the largest joint step between
//! samples and the largest pose error of each method, and plots q(t) to an SVG
//! (`target/trajectory.svg`, or the path given as the first argument).
//!
//!     cargo run --release -p denavit-example-trajectory [out.svg]

use std::f64::consts::PI;
use std::process::ExitCode;

use denavit::closed_form::ClosedFormIk;
use denavit::nalgebra::{Matrix4, SVector, Vector3};
use denavit::{robot, IkOptions, Kinematics};
use plotters::prelude::*;

type Q = SVector<f64, 6>;

/// The PUMA 560, its closed-form IK demanded: a compile error if the table had none.
#[robot(file = "../../robots/puma560.toml", ik = "closed_form")]
struct Puma560;

/// Samples per path.
const SAMPLES: usize = 201;
/// The largest joint step between samples allowed for a continuous q(t), rad.
const MAX_STEP: f64 = 0.2;
/// The largest entry of K(q) − target allowed.
const MAX_ERROR: f64 = 1e-9;

/// One tracked path: its name, the start configuration, and the tool position at
/// t ∈ [0, 1] relative to the start's.
struct Path {
    name: &'static str,
    start: Q,
    offset: fn(f64) -> Vector3<f64>,
}

/// q(t) of one method along one path, with its largest step and error.
struct Track {
    q: Vec<Q>,
    max_step: f64,
    max_error: f64,
}

/// The path's targets: the start's orientation, its position moved by `offset(t)`.
fn targets(path: &Path) -> Vec<Matrix4<f64>> {
    let t0 = Puma560.fk(&path.start);
    let p0 = t0.fixed_view::<3, 1>(0, 3).into_owned();
    (0..SAMPLES)
        .map(|i| {
            let mut t = t0;
            let p = p0 + (path.offset)(i as f64 / (SAMPLES - 1) as f64);
            t.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
            t
        })
        .collect()
}

/// Solves each target from the previous q (the start first) with `solve`.
fn track(
    path: &Path,
    targets: &[Matrix4<f64>],
    solve: impl Fn(&Matrix4<f64>, &Q) -> Result<Q, String>,
) -> Result<Track, String> {
    let mut q = Vec::with_capacity(targets.len());
    let (mut prev, mut max_step, mut max_error) = (path.start, 0.0_f64, 0.0_f64);
    for (i, target) in targets.iter().enumerate() {
        let next = solve(target, &prev).map_err(|e| format!("{}, sample {i}: {e}", path.name))?;
        max_step = max_step.max((next - prev).amax());
        max_error = max_error.max((Puma560.fk(&next) - target).amax());
        q.push(next);
        prev = next;
    }
    Ok(Track { q, max_step, max_error })
}

/// q(t) of each (path, method) in a grid: a row per path, a column per method.
fn plot(out: &str, tracks: &[(&str, &str, &Track)]) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(out, (1200, 800)).into_drawing_area();
    root.fill(&WHITE)?;
    for (area, (path, method, track)) in root.split_evenly((2, 2)).iter().zip(tracks) {
        let (lo, hi) =
            track.q.iter().flat_map(|q| q.iter().copied()).fold((0.0_f64, 0.0_f64), |(l, h), x| (l.min(x), h.max(x)));
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{path}: {method}"), ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..1.0, (lo - 0.2)..(hi + 0.2))?;
        chart.configure_mesh().x_desc("t").y_desc("q / rad").draw()?;
        for j in 0..6 {
            let color = Palette99::pick(j).to_rgba();
            let points = track.q.iter().enumerate().map(|(i, q)| (i as f64 / (SAMPLES - 1) as f64, q[j]));
            chart
                .draw_series(LineSeries::new(points, color.stroke_width(2)))?
                .label(format!("q{}", j + 1))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], color.stroke_width(2)));
        }
        chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    }
    root.present()?;
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| concat!(env!("CARGO_MANIFEST_DIR"), "/../../target/trajectory.svg").to_owned());
    let paths = [
        // In the arm's plane (x–z at q1 = 0): q2 + q3 changes, q4 = q6 = 0 stay, and q5
        // goes through 0.
        Path {
            name: "line",
            start: Q::new(0.0, 0.6, -2.2, 0.0, 0.3, 0.0),
            offset: |t| Vector3::new(0.0, 0.0, 0.14 * t),
        },
        Path {
            name: "circle",
            start: Q::new(0.3, 0.5, -2.0, 0.4, 0.8, -0.3),
            offset: |t| 0.1 * Vector3::new((2.0 * PI * t).cos() - 1.0, (2.0 * PI * t).sin(), 0.0),
        },
    ];
    let options = IkOptions::default();
    let mut tracks = Vec::new();
    for path in &paths {
        let targets = targets(path);
        let closed = track(path, &targets, |t, q| Puma560.ik_nearest(t, q).ok_or_else(|| "unreachable".to_owned()))?;
        let numeric = track(path, &targets, |t, q| Puma560.ik(t, q, &options).map(|s| s.q).map_err(|e| format!("{e:?}")))?;
        let q5 = closed.q.iter().map(|q| q[4]);
        let (q5_lo, q5_hi) = q5.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(x), h.max(x)));
        println!("{}: q5 from {q5_lo:.3} to {q5_hi:.3} rad", path.name);
        for (method, t) in [("ik_nearest", &closed), ("numeric ik", &numeric)] {
            println!("  {method:<11} max joint step {:.4} rad, max error {:.1e}", t.max_step, t.max_error);
            if t.max_step >= MAX_STEP || t.max_error >= MAX_ERROR {
                return Err(format!(
                    "{} by {method}: step {} rad or error {} too large",
                    path.name, t.max_step, t.max_error
                )
                .into());
            }
        }
        tracks.push((path.name, closed, numeric));
    }
    let grid: Vec<_> = tracks.iter().flat_map(|(p, c, n)| [(*p, "ik_nearest", c), (*p, "numeric ik", n)]).collect();
    plot(&out, &grid)?;
    println!("q(t) plotted to {out}");
    Ok(())
}
