use denavit::{robot, DhChain};

#[robot(file = "tests/ui/scara.toml")]
pub struct Scara;

fn main() {
    assert_eq!(Scara::DOF, 4);
    assert_eq!(Scara::JOINT_NAMES, ["q1", "q2", "q3", "q4"]);
    assert!(Scara::table().has_dynamics());
    let chain: DhChain<f64, 4> = Scara::chain();
    assert_eq!(chain, DhChain::from_table(&Scara::table()).unwrap());
}
