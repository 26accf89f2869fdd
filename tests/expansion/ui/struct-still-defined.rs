// After an error in the table the struct still exists: only the table's error shows,
// not a second one at the use of `Scara`.
#[denavit::robot(
    revolute(q1, 246cm, 125mm, 0),
)]
pub struct Scara;

fn main() {
    let _ = Scara;
}
