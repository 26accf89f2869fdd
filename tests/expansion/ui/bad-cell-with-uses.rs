// A bad cell is the one error: the struct keeps its inherent items and (placeholder)
// trait impls, so the uses below add no "no method named `fk`" or "trait bound" errors.
use denavit::nalgebra::SVector;
use denavit::{Dynamics, Kinematics};

#[denavit::robot(
    revolute(q1, 246cm, 125mm, 0, mass = 1, com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0]),
    revolute(q2, 0, 225mm, 0, mass = 1, com = [0, 0, 0], inertia = [1, 1, 1, 0, 0, 0]),
)]
pub struct Scara;

fn main() {
    let q = SVector::<f64, { Scara::DOF }>::zeros();
    let _ = Scara.fk(&q);
    let _ = Scara.jacobian(&SVector::<f32, 2>::zeros());
    let _ = Scara.gravity(&q);
    let _ = (Scara::JOINT_NAMES, Scara::table(), Scara::chain().fk(&q));
}
