#[denavit::robot(
    revolute(q1, 246mm, 125mm, 0, mass = 2.0),
)]
struct Scara;

fn main() {}
