#[denavit::robot(
    revolute(q1, 246cm, 125mm, 0),
    revolute(q2, 0, 225mm),
    prismatic(q3, 0, 0, 0),
)]
struct Scara;

fn main() {}
