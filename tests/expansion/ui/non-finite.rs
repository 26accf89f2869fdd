#[denavit::robot(
    revolute(q1, 1e400, 125mm, 0),
)]
struct Scara;

fn main() {}
