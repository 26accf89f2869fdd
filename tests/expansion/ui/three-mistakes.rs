// Three mistakes, three errors, each on its cell: a unit, limits out of order and an
// inertia tensor of no real body (the last two found by validation, reported together
// with the first).
#[denavit::robot(
    revolute(q1, 246cm, 125mm, 0,                       mass = 1, com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0]),
    revolute(q2, 0, 225mm, 0, limits = [90deg, -90deg], mass = 1, com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0]),
    revolute(q3, 0, 0, 0,                               mass = 1, com = [0, 0, 0], inertia = [1, 1, 1, 2, 0, 0]),
)]
struct Scara;

fn main() {}
