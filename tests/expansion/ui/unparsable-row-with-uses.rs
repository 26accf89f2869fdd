// A row that does not parse still counts as a row: N = 2 is known, and the uses of the
// struct add no errors of their own.
use denavit::nalgebra::SVector;
use denavit::Kinematics;

#[denavit::robot(
    revolute(q1, 0 0, 1, 0),
    revolute(q2, 0, 1, 0),
)]
pub struct Planar;

fn main() {
    let q: SVector<f64, 2> = SVector::zeros();
    let _ = Planar.fk(&q);
    let _: [&str; 2] = Planar::JOINT_NAMES;
}
