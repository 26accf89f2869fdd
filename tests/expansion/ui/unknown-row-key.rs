#[denavit::robot(
    revolute(q1, 246mm, 125mm, 0, speed = 2),
)]
struct Scara;

fn main() {}
