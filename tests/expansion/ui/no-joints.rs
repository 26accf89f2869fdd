#[denavit::robot(name = "nothing")]
struct Nothing;

fn main() {}
