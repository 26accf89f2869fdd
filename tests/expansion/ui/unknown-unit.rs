#[denavit::robot(
    revolute(q1, 246cm, 125mm, 0),
)]
struct Scara;

fn main() {}
