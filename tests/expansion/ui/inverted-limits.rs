#[denavit::robot(
    revolute(q1, 246mm, 125mm, 0, limits = [145deg, -145deg]),
)]
struct Scara;

fn main() {}
