#[denavit::robot(
    revolute(q1, 246mm, 125mm, 0, mass = 2.0, com = [0, 0, 0], inertia = [1, 1, 1, 2, 0, 0]),
)]
struct Scara;

fn main() {}
