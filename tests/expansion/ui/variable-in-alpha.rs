#[denavit::robot(
    revolute(0, 246mm, 125mm, q1),
)]
struct Scara;

fn main() {}
