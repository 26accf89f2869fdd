#[denavit::robot(
    revolute(q1, 246mm, 125mm),
)]
struct Scara;

fn main() {}
