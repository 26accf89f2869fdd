// `ik` takes one value, "closed_form".
use denavit::robot;

#[robot(ik = "numeric", revolute(q1, 0, 1m, 0), revolute(q2, 0, 0.8m, 0))]
struct Planar;

fn main() {}
