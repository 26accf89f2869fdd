//! The lecture's trajectory problem, y(t) → q(t): the PUMA 560 tracks a straight line and
//! a circle at a fixed orientation, and the UR5 (±2π on every joint) turns its base and
//! its tool through ±π, by the generated closed-form `ik_nearest`
//! (`#[robot(…, ik = "closed_form")]`: the branch kept, each sample's solution nearest
//! the previous q) and by the numeric `Kinematics::ik` warm-started from the previous q.
//! The README's plot is this example's output (`docs/trajectory.svg`). The line takes the wrist through
//! q5 = 0 (the boundary of the wrist flip). On the UR5's turn q1 and q6 go past π, where
//! `ik_all` lists the angle a turn down (in (−π, π]); `ik_nearest` returns the turn
//! nearest the previous q within the limits, so q(t) goes on without a 2π jump.
//! The third method, `ik_configured` in the start's configuration (shoulder, elbow,
//! wrist), keeps that configuration: on the circle and on the UR5's turn (a line down
//! while turning) its q(t) is ik_nearest's; on the line, where ik_nearest's wrist goes
//! through q5 = 0 and so flips, the unflipped wrist would need q4 ± π, outside the
//! PUMA's limits, and ik_configured says so (no solution from that sample on).
//! Prints the largest joint step between samples and the largest pose error of each
//! method, the configurations each passes through, and plots q(t) to an SVG (`target/trajectory.svg`, or the path given as the
//! first argument). `cargo test -p denavit-example-trajectory` checks every path.
//!
//!     cargo run --release -p denavit-example-trajectory [out.svg]

use std::f64::consts::PI;
use std::process::ExitCode;

use denavit::closed_form::{nearest_turns, ClosedFormIk, Configuration};
use denavit::nalgebra::{Matrix4, SVector, Vector3};
use denavit::{robot, IkOptions, JointKind, Kinematics};
use plotters::prelude::*;

type Q = SVector<f64, 6>;

/// The PUMA 560, its closed-form IK demanded: a compile error if the table had none.
#[robot(file = "../../robots/puma560.toml", ik = "closed_form")]
struct Puma560;

/// The UR5: ±360° on every joint, so q1 and q6 may go past ±π.
#[robot(file = "../../robots/ur5.toml", ik = "closed_form")]
struct Ur5;

/// Samples per path.
const SAMPLES: usize = 201;
/// The largest joint step between samples allowed for a continuous q(t), rad.
const MAX_STEP: f64 = 0.2;
/// The largest entry of K(q) − target allowed.
const MAX_ERROR: f64 = 1e-9;

/// One tracked path: its name, the start configuration, the tool position at
/// t ∈ [0, 1] relative to the start's, and the turns about the base's z axis and the
/// tool's z axis at t = 1 (rad): target(t) = Rz(base_turn t) K(start) moved by
/// offset(t) Rz(tool_turn t).
struct Path {
    name: &'static str,
    start: Q,
    offset: fn(f64) -> Vector3<f64>,
    base_turn: f64,
    tool_turn: f64,
}

/// q(t) of one method along one path, with its largest step and error, and the
/// configurations it passes through, in order.
struct Track {
    q: Vec<Q>,
    max_step: f64,
    max_error: f64,
    configurations: Vec<Configuration>,
}

/// One path: its name, q(t) by ik_nearest and by numeric IK, and by ik_configured in
/// the start's configuration, or the first sample where that configuration has no
/// solution within the limits.
struct Tracks {
    path: &'static str,
    nearest: Track,
    numeric: Track,
    configured: Result<Track, usize>,
}

/// A rotation by `angle` about z as a 4 × 4 transform.
fn rot_z(angle: f64) -> Matrix4<f64> {
    Matrix4::new_rotation(Vector3::z() * angle)
}

/// The path's targets for `robot`: the start's pose, its position moved by `offset(t)`,
/// turned about the base's and the tool's z axis.
fn targets<R: Kinematics<f64, 6>>(robot: &R, path: &Path) -> Vec<Matrix4<f64>> {
    let t0 = robot.fk(&path.start);
    let p0 = t0.fixed_view::<3, 1>(0, 3).into_owned();
    (0..SAMPLES)
        .map(|i| {
            let s = i as f64 / (SAMPLES - 1) as f64;
            let mut t = t0;
            t.fixed_view_mut::<3, 1>(0, 3).copy_from(&(p0 + (path.offset)(s)));
            rot_z(path.base_turn * s) * t * rot_z(path.tool_turn * s)
        })
        .collect()
}

/// Solves each target from the previous q (the start first) with `solve`.
fn track<R: ClosedFormIk<f64, 6>>(
    robot: &R,
    path: &Path,
    targets: &[Matrix4<f64>],
    solve: impl Fn(&Matrix4<f64>, &Q) -> Result<Q, String>,
) -> Result<Track, (usize, String)> {
    let mut q = Vec::with_capacity(targets.len());
    let (mut prev, mut max_step, mut max_error) = (path.start, 0.0_f64, 0.0_f64);
    let mut configurations: Vec<Configuration> = Vec::new();
    for (i, target) in targets.iter().enumerate() {
        let next = solve(target, &prev).map_err(|e| (i, format!("{}, sample {i}: {e}", path.name)))?;
        max_step = max_step.max((next - prev).amax());
        max_error = max_error.max((robot.fk(&next) - target).amax());
        let c = robot.configuration(&next);
        if configurations.last() != Some(&c) {
            configurations.push(c);
        }
        q.push(next);
        prev = next;
    }
    Ok(Track { q, max_step, max_error, configurations })
}

/// Every method along each of `paths` for `robot`.
fn track_all<R: ClosedFormIk<f64, 6>>(robot: &R, paths: &[Path]) -> Result<Vec<Tracks>, String> {
    let options = IkOptions::default();
    let mut tracks = Vec::new();
    for path in paths {
        let targets = targets(robot, path);
        let kept = robot.configuration(&path.start);
        let nearest = track(robot, path, &targets, |t, q| robot.ik_nearest(t, q).ok_or_else(|| "unreachable".to_owned())).map_err(|e| e.1)?;
        let numeric = track(robot, path, &targets, |t, q| robot.ik(t, q, &options).map(|s| s.q).map_err(|e| format!("{e:?}"))).map_err(|e| e.1)?;
        // ik_all's representative, turned to the one nearest the previous q.
        let (kinds, limits) = ([JointKind::Revolute; 6], robot.joint_limits());
        let in_kept = |t: &Matrix4<f64>, q: &Q| robot.ik_configured(t, &kept).and_then(|s| nearest_turns(&s, &kinds, &limits, q)).ok_or_else(String::new);
        let configured = track(robot, path, &targets, in_kept).map_err(|e| e.0);
        tracks.push(Tracks { path: path.name, nearest, numeric, configured });
    }
    Ok(tracks)
}

/// The PUMA's line and circle, the UR5's turn, by every method.
fn all_tracks() -> Result<Vec<Tracks>, String> {
    let puma = [
        // In the arm's plane (x–z at q1 = 0): q2 + q3 changes, q4 = q6 = 0 stay, and q5
        // goes through 0.
        Path {
            name: "PUMA 560, line",
            start: Q::new(0.0, 0.6, -2.2, 0.0, 0.3, 0.0),
            offset: |t| Vector3::new(0.0, 0.0, 0.14 * t),
            base_turn: 0.0,
            tool_turn: 0.0,
        },
        Path {
            name: "PUMA 560, circle",
            start: Q::new(0.3, 0.5, -2.0, 0.4, 0.8, -0.3),
            offset: |t| 0.1 * Vector3::new((2.0 * PI * t).cos() - 1.0, (2.0 * PI * t).sin(), 0.0),
            base_turn: 0.0,
            tool_turn: 0.0,
        },
    ];
    // q1 from 2.7 to 3.7 and q6 from 2.6 to 3.8 rad, both through π, while the tool
    // comes down 0.1 m (q2, q3, q4 move).
    let ur5 = [Path {
        name: "UR5, turning through π",
        start: Q::new(2.7, -1.2, 1.6, -1.9, -1.4, 2.6),
        offset: |t| Vector3::new(0.0, 0.0, -0.1 * t),
        base_turn: 1.0,
        tool_turn: 1.2,
    }];
    let mut tracks = track_all(&Puma560, &puma)?;
    tracks.extend(track_all(&Ur5, &ur5)?);
    Ok(tracks)
}

/// q(t) of each (path, method) in a grid: a row per path, a column per method.
fn plot(out: &str, tracks: &[(&str, &str, &Track)]) -> Result<(), Box<dyn std::error::Error>> {
    let rows = tracks.len().div_ceil(2);
    let root = SVGBackend::new(out, (1200, 400 * rows as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    for (area, (path, method, track)) in root.split_evenly((rows, 2)).iter().zip(tracks) {
        let (lo, hi) =
            track.q.iter().flat_map(|q| q.iter().copied()).fold((0.0_f64, 0.0_f64), |(l, h), x| (l.min(x), h.max(x)));
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{path}: {method}"), ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..1.0, (lo - 0.2)..(hi + 0.2))?;
        chart.configure_mesh().x_desc("t").y_desc("q / rad").draw()?;
        if hi > PI {
            // Where ik_all's (−π, π] angle would jump a turn.
            let grey = BLACK.mix(0.4);
            chart.draw_series(LineSeries::new([(0.0, PI), (1.0, PI)], grey.stroke_width(1)))?.label("π").legend(
                move |(x, y)| PathElement::new([(x, y), (x + 16, y)], grey.stroke_width(1)),
            );
        }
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
    let tracks = all_tracks()?;
    for Tracks { path, nearest, numeric, configured } in &tracks {
        let range = |j: usize| nearest.q.iter().map(|q| q[j]).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(x), h.max(x)));
        let ((q1_lo, q1_hi), (q5_lo, q5_hi), (q6_lo, q6_hi)) = (range(0), range(4), range(5));
        println!("{path}: q1 from {q1_lo:.3} to {q1_hi:.3}, q5 from {q5_lo:.3} to {q5_hi:.3}, q6 from {q6_lo:.3} to {q6_hi:.3} rad");
        let methods = [("ik_nearest", Ok(nearest)), ("numeric ik", Ok(numeric)), ("ik_configured", configured.as_ref())];
        for (method, t) in methods {
            let Ok(t) = t else {
                let i = configured.as_ref().err().copied().unwrap_or_default();
                println!("  {method:<13} the start's configuration has no solution within the limits from sample {i} on");
                continue;
            };
            let through: Vec<String> = t.configurations.iter().map(ToString::to_string).collect();
            println!("  {method:<13} max joint step {:.4} rad, max error {:.1e}; {}", t.max_step, t.max_error, through.join(" → "));
            if t.max_step >= MAX_STEP || t.max_error >= MAX_ERROR {
                return Err(format!("{path} by {method}: step {} rad or error {} too large", t.max_step, t.max_error).into());
            }
        }
    }
    let grid: Vec<_> = tracks.iter().flat_map(|t| [(t.path, "ik_nearest", &t.nearest), (t.path, "numeric ik", &t.numeric)]).collect();
    plot(&out, &grid)?;
    println!("q(t) plotted to {out}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every path by both methods: consecutive q less than `MAX_STEP` apart, every pose
    /// reproduced; on the UR5's turn q1 and q6 go through π, where the (−π, π] angle of
    /// `ik_all` is a turn away, and ik_nearest's q(t) is the exact q(t) of the turn.
    #[test]
    fn every_path_is_continuous_and_the_ur5_turns_through_pi() {
        let tracks = all_tracks().unwrap();
        assert_eq!(tracks.len(), 3);
        for Tracks { path, nearest, numeric, .. } in &tracks {
            assert_eq!(nearest.q.len(), SAMPLES);
            for (method, t) in [("ik_nearest", nearest), ("numeric ik", numeric)] {
                assert!(t.max_step < MAX_STEP, "{path} by {method}: step {}", t.max_step);
                assert!(t.max_error < MAX_ERROR, "{path} by {method}: error {}", t.max_error);
            }
        }
        // On the circle and the turn (a line down while turning) ik_nearest keeps one
        // configuration, and ik_configured in it is its q(t).
        for Tracks { path, nearest, configured, .. } in &tracks[1..] {
            let configured = configured.as_ref().unwrap_or_else(|i| panic!("{path}: none at sample {i}"));
            assert_eq!(nearest.configurations.len(), 1, "{path}: {:?}", nearest.configurations);
            assert_eq!(configured.configurations, nearest.configurations, "{path}");
            let apart = nearest.q.iter().zip(&configured.q).map(|(a, b)| (a - b).amax()).fold(0.0, f64::max);
            assert!(apart < 1e-9, "{path}: {apart}");
        }
        // On the line the wrist goes through q5 = 0: ik_nearest's wrist flips there, the
        // rest of its configuration kept; the unflipped wrist past it would need q4 ± π,
        // outside the PUMA's −110°..170°, so ik_configured has none from there on.
        let Tracks { nearest, configured, .. } = &tracks[0];
        let [before, after] = nearest.configurations[..] else { panic!("{:?}", nearest.configurations) };
        assert!(before.wrist.is_some() && before.wrist != after.wrist && before.shoulder == after.shoulder && before.elbow == after.elbow, "{before} → {after}");
        let flip = nearest.q.iter().position(|q| q[4] < 0.0).unwrap();
        assert_eq!(configured.as_ref().err(), Some(&flip));
        let closed = &tracks[2].nearest;
        let (first, last) = (closed.q[0], closed.q[SAMPLES - 1]);
        for j in [0, 5] {
            assert!(first[j] < PI - 0.3 && last[j] > PI + 0.3, "q{}: {} to {}", j + 1, first[j], last[j]);
        }
        // The turns alone move q1 and q6: by 1.0 and 1.2 rad (the tool's descent moves q2–q4 only).
        assert!((last[0] - first[0] - 1.0).abs() < 1e-9 && (last[5] - first[5] - 1.2).abs() < 1e-9, "{first} to {last}");
        // ik_all lists q1 and q6 at the end a turn down, in (−π, π].
        let stored = Ur5.ik_all(&Ur5.fk(&last));
        let same = stored.iter().find(|s| (0..6).all(|i| denavit::closed_form::wrap_angle(s[i] - last[i]).abs() < 1e-9)).unwrap();
        assert!((same[0] - (last[0] - 2.0 * PI)).abs() < 1e-9 && (same[5] - (last[5] - 2.0 * PI)).abs() < 1e-9, "{same}");
        // Each closed-form step equals the smooth q(t): its largest step is 1.2 / 200 rad or so.
        assert!(closed.max_step < 0.02, "{}", closed.max_step);
    }
}
