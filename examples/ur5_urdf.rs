//! The UR5 from its URDF (robots/urdf/ur5_robot.urdf, example-robot-data's): the DH
//! table `#[robot(urdf = …)]` derives from it (checked at expansion against the URDF's
//! own transforms multiplied out), the generated K(q) and J against the runtime twin, τ,
//! and every closed-form IK solution of a pose: the table is found to be in the
//! three-parallel-axes family.
//!
//!     cargo run --release --example ur5_urdf

use denavit::closed_form::ClosedFormIk;
use denavit::nalgebra::SVector;
use denavit::{robot, Dynamics, Kinematics};

#[robot(urdf = "robots/urdf/ur5_robot.urdf", root = "base_link", tip = "tool0")]
pub struct Ur5;

fn main() {
    let table = Ur5::table();
    println!("{} ({}), standard DH, SI units:", table.name, table.source);
    println!("  {:<20} {:>9} {:>9} {:>9} {:>9}", "joint", "θ", "d", "a", "α");
    for j in &table.joints {
        println!("  {:<20} {:>9.5} {:>9.5} {:>9.5} {:>9.5}", j.name.as_str(), j.theta, j.d, j.a, j.alpha);
    }
    if let Some(tool) = table.tool {
        println!("  tool: xyz {:?}, rpy {:?}", tool.xyz, tool.rpy);
    }

    let q = SVector::<f64, 6>::new(0.3, -1.2, 1.4, -0.6, 1.1, 0.4);
    let k = Ur5.fk(&q);
    println!("\nK(q) at q = {:?} (generated; the pose of tool0 in base_link):{k:.6}", q.as_slice());
    let runtime = Ur5::chain();
    println!("generated against the runtime twin: K {:.1e}, J {:.1e}", (k - runtime.fk(&q)).amax(), (Ur5.jacobian(&q) - runtime.jacobian(&q)).amax());
    let zero = SVector::zeros();
    let tau = Ur5.inverse_dynamics(&q, &zero, &zero);
    println!("τ holding still (= G, N·m): [{}]", list(tau.as_slice(), 4));

    let solutions = Ur5.ik_all(&k);
    println!("\nik_all of that pose: {} solutions", solutions.len());
    for s in solutions.iter() {
        let error = (Ur5.fk(s) - k).amax();
        let mark = if (s - q).amax() < 1e-9 { "  ← q" } else { "" };
        println!("  q = [{}]  K(q) error {error:.1e}{mark}", list(s.as_slice(), 4));
    }
}

/// `x` as `a, b, …` with `digits` decimals.
fn list(x: &[f64], digits: usize) -> String {
    x.iter().map(|v| format!("{v:7.digits$}")).collect::<Vec<_>>().join(", ")
}
