#[denavit::robot(
    revolute(q1, 246mm, 125mm, 0),
)]
struct Scara<T>(T);

fn main() {}
