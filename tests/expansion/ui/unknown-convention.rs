#[denavit::robot(
    convention = craig,
    revolute(q1, 246mm, 125mm, 0),
)]
struct Scara;

fn main() {}
