#[denavit::robot(
    revolute(q1, 246mm, 125mm, 90mm),
)]
struct Scara;

fn main() {}
