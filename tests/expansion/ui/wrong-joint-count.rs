// A 2-joint robot where a 3-joint one is asked for.
use denavit::prelude::*;

#[robot(revolute(q1, 0, 1m, 0), revolute(q2, 0, 0.8m, 0))]
struct Planar;

fn reach_out<R: Kinematics<f64, 3>>(_: &R) {}

fn main() {
    reach_out(&Planar);
}
