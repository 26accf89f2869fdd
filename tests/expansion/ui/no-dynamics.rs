// A kinematics-only table: the dynamics methods say what the table lacks, called on the
// struct or asked for as a bound.
use denavit::prelude::*;

#[robot(revolute(q1, 0, 1m, 0), revolute(q2, 0, 0.8m, 0))]
struct Planar;

fn simulate<R: Dynamics<f64, 2>>(_: &R) {}

fn main() {
    let q = SVector::<f64, 2>::zeros();
    let _ = Planar.fk(&q);
    let _ = Planar.gravity(&q);
    simulate(&Planar);
}
