// A file that is not TOML at all: its two `[[joint]]` headers still give N = 2, so the
// uses of the struct add no errors under the syntax error.
use denavit::nalgebra::SVector;
use denavit::{Dynamics, Kinematics};

#[denavit::robot(file = "tests/ui/not-toml.toml")]
pub struct Arm;

fn main() {
    let q = SVector::<f64, 2>::zeros();
    let _ = Arm.fk(&q);
    let _ = Arm.gravity(&q);
    let _ = Arm::chain();
}
