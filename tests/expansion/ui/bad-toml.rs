#[denavit::robot(file = "tests/ui/bad.toml")]
struct Scara;

fn main() {}
