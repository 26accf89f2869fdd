#[denavit::robot(
    revolute(0, q1, 125mm, 0),
)]
struct Scara;

fn main() {}
