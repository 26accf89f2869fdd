#[denavit::robot(
    file = "tests/ui/scara.toml",
    revolute(q1, 246mm, 125mm, 0),
)]
struct Scara;

fn main() {}
