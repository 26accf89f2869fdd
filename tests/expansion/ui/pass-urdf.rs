// The URDF form end to end: a UR5 read from its URDF (the chain base_link → tool0) gets
// the generated kinematics, dynamics and, being in a closed-form family, `ik_all`; a
// Panda (tip the hand's TCP) compiles with its fingers held at 0 (warnings).
use denavit::prelude::*;

#[robot(urdf = "robots/urdf/ur5_robot.urdf", root = "base_link", tip = "tool0", ik = "closed_form")]
struct Ur5;

#[robot(urdf = "robots/urdf/panda.urdf", tip = "panda_hand_tcp", convention = modified)]
struct Panda;

fn main() {
    assert_eq!(Ur5::DOF, 6);
    assert_eq!(Ur5::JOINT_NAMES[0], "shoulder_pan_joint");
    assert_eq!(Ur5::chain(), DhChain::from_table(&Ur5::table()).unwrap());
    let configs = [[0.0; 6], [0.1, -0.7, 1.2, 0.3, -0.4, 2.0], [-2.0, 0.5, -1.0, 1.5, 0.8, -0.3]];
    for q in configs {
        let q = SVector::<f64, 6>::from(q);
        assert!((Ur5.fk(&q) - Ur5::chain().fk(&q)).amax() < 1e-12);
        assert!((Ur5.mass_matrix(&q) - Ur5::chain().mass_matrix(&q)).amax() < 1e-12);
    }
    for q in &configs[1..] {
        let q = SVector::<f64, 6>::from(*q);
        let solutions = Ur5.ik_all(&Ur5.fk(&q));
        assert!(solutions.len() > 1 && solutions.iter().all(|s| (Ur5.fk(s) - Ur5.fk(&q)).amax() < 1e-9), "q = {q}");
    }
    // tool0 at q = 0, from the URDF's origins: the shoulder 0.089159 up, the upper arm
    // 0.425 and forearm 0.39225 along x, the y offsets 0.13585 − 0.1197 + 0.093 + 0.0823,
    // the wrist 0.09465 down; tool0's x along −x, y along z, z along y.
    #[rustfmt::skip]
    let at_zero = Matrix4::new(
        -1.0, 0.0, 0.0, 0.81725,
         0.0, 0.0, 1.0, 0.19145,
         0.0, 1.0, 0.0, 0.089159 - 0.09465,
         0.0, 0.0, 0.0, 1.0,
    );
    assert!((Ur5.fk(&SVector::zeros()) - at_zero).amax() < 1e-9, "{}", Ur5.fk(&SVector::<f64, 6>::zeros()));

    assert_eq!(Panda::DOF, 7);
    assert_eq!(Panda::table().convention, denavit::Convention::Modified);
    let q = SVector::<f64, 7>::from([0.1, -0.3, 0.2, -1.5, 0.4, 1.2, -0.6]);
    assert!((Panda.fk(&q) - Panda::chain().fk(&q)).amax() < 1e-12);
    assert!((Panda.gravity(&q) - Panda::chain().gravity(&q)).amax() < 1e-9);
}
