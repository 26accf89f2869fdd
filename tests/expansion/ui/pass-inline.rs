use std::f64::consts::FRAC_PI_2;

use denavit::{robot, DhChain, Kinematics};
use denavit::nalgebra::SVector;

/// The lecture's KUKA SCARA.
#[robot(
    name = "KUKA SCARA",
    base = { xyz = [0, 0, 100mm], rpy = [0, 0, 90deg] },
    //          θ           d       a       α
    revolute(   q1,         246mm,  125mm,  0,  limits = [-170deg, 170deg] ),
    revolute(   q2 - 90deg, 0,      225mm,  0,  limits = [-145deg, 145deg] ),
    prismatic(  0,          q3,     0,      0,  limits = [0, 100mm] ),
    revolute(   q4,         0,      0,      pi ),
)]
#[derive(Clone, Copy, Debug)]
pub struct Scara;

fn main() {
    const N: usize = Scara::DOF;
    assert_eq!(N, 4);
    assert_eq!(Scara::JOINT_NAMES, ["q1", "q2", "q3", "q4"]);
    let table = Scara::table();
    assert_eq!(table.name.as_str(), "KUKA SCARA");
    assert_eq!(table.joints[1].theta, -FRAC_PI_2);
    let chain: DhChain<f64, N> = Scara::chain();
    assert_eq!(chain, DhChain::from_table(&table).unwrap());
    let k = chain.fk(&SVector::<f64, N>::zeros());
    assert!((k[(2, 3)] - (0.1 + 0.246)).abs() < 1e-12);
}
