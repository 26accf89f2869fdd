#[denavit::robot(
    revolute(q1, 246mm, 125mm, 0, limits = [-1, 1], limits = [-2, 2]),
)]
struct Scara;

fn main() {}
