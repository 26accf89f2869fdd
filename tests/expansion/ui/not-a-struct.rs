#[denavit::robot(
    revolute(q1, 246mm, 125mm, 0),
)]
enum Scara {}

fn main() {}
