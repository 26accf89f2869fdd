#[denavit::robot(urdf = "robots/urdf/ur5_robot.urdf", tip = "tool0", file = "tests/ui/scara.toml")]
struct Ur5;

fn main() {}
