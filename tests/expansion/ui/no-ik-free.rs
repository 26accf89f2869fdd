// `ik_all_free` on a robot generated without `ik_free = "…"`: the message says how to
// get it.
use denavit::closed_form::ClosedFormIkFree;
use denavit::prelude::*;

#[robot(file = "robots/iiwa7.toml")]
struct Iiwa;

fn main() {
    let _ = Iiwa.ik_all_free(&Matrix4::<f64>::identity(), 0.3);
}
