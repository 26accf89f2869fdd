#[denavit::robot(
    revolute(q1, q2, 125mm, 0),
)]
struct Scara;

fn main() {}
