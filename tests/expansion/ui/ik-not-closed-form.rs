// `ik = "closed_form"` on a 6R arm whose wrist axes 5 and 6 miss each other by
// a5 = 0.1 m: the error is on the option and names the cell.
use denavit::robot;

#[robot(
    ik = "closed_form",
    revolute(q1, 0.5m, 0, 90deg),
    revolute(q2, 0, 0.4m, 0),
    revolute(q3, 0, 0, 90deg),
    revolute(q4, 0.4m, 0, -90deg),
    revolute(q5, 0, 0.1m, 90deg),
    revolute(q6, 0.1m, 0, 0),
)]
struct Offset;

fn main() {}
