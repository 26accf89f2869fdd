#[denavit::robot(
    revolute(q1, "246", 125mm, 0),
)]
struct Scara;

fn main() {}
