// `jacobian` is a method of `denavit::Kinematics`, which is not in scope here.
#[denavit::robot(revolute(q1, 0, 1m, 0), revolute(q2, 0, 0.8m, 0))]
struct Planar;

fn main() {
    let q = denavit::nalgebra::SVector::<f64, 2>::zeros();
    let _ = Planar.jacobian(&q);
}
