// `ik_free = "…"`: a joint the table does not have, a table of other than 7 joints, and
// a 7-joint arm whose other six joints have no closed form (the Franka Panda): each
// error is on the joint name and says why.
use denavit::robot;

#[robot(file = "robots/iiwa7.toml", ik_free = "A8")]
struct NoSuchJoint;

#[robot(file = "robots/puma560.toml", ik_free = "q3")]
struct SixJoints;

#[robot(file = "robots/panda.toml", ik_free = "joint3")]
struct Panda;

#[robot(file = "robots/iiwa7.toml", ik_free = "A2")]
struct BetweenTheShoulderAxes;

fn main() {}
