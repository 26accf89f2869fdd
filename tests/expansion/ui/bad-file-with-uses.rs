// Every problem of the file at once, each at its line:column in the file; the file's
// three rows give N = 3, so the uses add no errors of their own.
use denavit::nalgebra::SVector;
use denavit::{Dynamics, Kinematics};

#[denavit::robot(file = "tests/ui/three-mistakes.toml")]
pub struct Arm;

fn main() {
    let q = SVector::<f64, 3>::zeros();
    let _ = Arm.fk(&q);
    let _ = Arm.mass_matrix(&q);
    let _ = Arm::chain();
}
