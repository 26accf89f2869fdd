#[denavit::robot(file = "tests/ui/not-a-robot.toml")]
struct Arm;

fn main() {}
