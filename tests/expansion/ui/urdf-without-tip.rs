#[denavit::robot(urdf = "robots/urdf/ur5_robot.urdf", root = "base_link")]
struct Ur5;

fn main() {}
