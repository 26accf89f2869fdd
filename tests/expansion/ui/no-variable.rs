#[denavit::robot(
    revolute(0, 246mm, 125mm, 0),
)]
struct Scara;

fn main() {}
