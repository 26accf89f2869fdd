// A tip that is not a link of the URDF: the loader's message, with the nearest names.
#[denavit::robot(urdf = "robots/urdf/ur5_robot.urdf", tip = "tool")]
struct Ur5;

fn main() {}
