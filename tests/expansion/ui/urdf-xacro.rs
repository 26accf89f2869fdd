// A xacro file is not a URDF: run xacro first.
#[denavit::robot(urdf = "tests/ui/arm.urdf.xacro", tip = "tool")]
struct Arm;

fn main() {}
