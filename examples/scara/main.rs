//! The lecture's KUKA SCARA (`robots/scara.toml`) as `#[robot]` generates it: its DH
//! table, the generated closed form of K(q), every closed-form IK solution of a target,
//! every generated function checked against the generic runtime (`Scara::chain()`), and
//! the time per call of both.
//!
//!     cargo run --release --example scara

#[allow(dead_code)] // each example uses part of it
#[path = "../common/mod.rs"]
mod common;
mod report;

use std::hint::black_box;
use std::time::Instant;

use common::{State, FUNCTIONS};
use denavit::Dynamics;
use report::Scara;

/// Calls per round, per function and implementation, in the timing table.
const CALLS: usize = 20_000;
/// Rounds timed; the fastest counts, as the least disturbed by other load.
const ROUNDS: usize = 5;

fn main() -> Result<(), String> {
    println!("{}", report::table(&Scara::table()));
    println!("{}", report::fk_source());
    println!("{}", report::ik_solutions()?);
    println!("{}", report::comparison()?);
    print_timings();
    Ok(())
}

/// ns per call of each function, generated and runtime, cycling over a few random states.
fn print_timings() {
    let table = Scara::table();
    let states: Vec<State<f64, 4>> = (0..64).map(|seed| common::state(&table, seed)).collect();
    let (generated, runtime) = (timings(&Scara, &states), timings(&Scara::chain(), &states));
    println!("time per call (fastest of {ROUNDS} × {CALLS} calls; a demo, not a benchmark: see docs/benchmarks.md)");
    println!("  function           generated    runtime   speedup");
    for ((name, g), r) in FUNCTIONS.iter().zip(generated).zip(runtime) {
        println!("  {name:<17} {g:>7.1} ns {r:>7.1} ns {:>7.1}×", r / g);
    }
}

/// ns per call of the functions of [`FUNCTIONS`].
fn timings<R: Dynamics<f64, 4>>(robot: &R, states: &[State<f64, 4>]) -> [f64; 6] {
    [
        ns_per_call(states, |[q, _, _]| robot.fk(q)),
        ns_per_call(states, |[q, _, _]| robot.jacobian(q)),
        ns_per_call(states, |[q, _, _]| robot.mass_matrix(q)),
        ns_per_call(states, |[q, qd, _]| robot.coriolis(q, qd)),
        ns_per_call(states, |[q, _, _]| robot.gravity(q)),
        ns_per_call(states, |[q, qd, qdd]| robot.inverse_dynamics(q, qd, qdd)),
    ]
}

fn ns_per_call<O>(states: &[State<f64, 4>], f: impl Fn(&State<f64, 4>) -> O) -> f64 {
    let round = || {
        let start = Instant::now();
        for s in states.iter().cycle().take(CALLS) {
            black_box(f(black_box(s)));
        }
        start.elapsed().as_secs_f64() * 1e9 / CALLS as f64
    };
    (0..ROUNDS).map(|_| round()).fold(f64::INFINITY, f64::min)
}
