#[denavit::robot(
    tip = "tool0",
    revolute(q1, 0, 1m, 0),
)]
struct Arm;

fn main() {}
