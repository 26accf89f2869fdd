#[denavit::robot(file = "tests/ui/no-such-robot.toml")]
struct Scara;

fn main() {}
