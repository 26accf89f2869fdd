// `ik = "closed_form"` beside `file` and inline: the robots implement `ClosedFormIk`.
use denavit::closed_form::ClosedFormIk;
use denavit::prelude::*;

#[robot(file = "robots/puma560.toml", ik = "closed_form")]
struct Puma;

#[robot(ik = "closed_form", revolute(q1, 0, 1m, 0), revolute(q2, 0, 0.8m, 0))]
struct Planar;

fn main() {
    let q = SVector::<f64, 6>::new(0.1, 0.2, -0.3, 0.4, 0.5, 0.6);
    assert!(Puma.ik_all(&Puma.fk(&q)).iter().any(|s| (s - q).amax() < 1e-9));
    let q = SVector::<f32, 2>::new(0.3, 1.2);
    assert_eq!(Planar.ik_all(&Planar.fk(&q)).len(), 2);
}
