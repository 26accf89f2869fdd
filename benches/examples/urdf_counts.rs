//! The UR5 from its URDF against robots/ur5.toml, in instructions: the generated fk,
//! jacobian, mass_matrix and inverse_dynamics of each over the 1024-configuration cycle
//! of `benches/urdf.rs`, each in its own `#[inline(never)]` function
//! (`<robot>_<function>`), so that callgrind's inclusive count of each is its cost
//! (docs/urdf.md, Speed):
//!
//!     cargo build --release -p denavit-benches --example urdf_counts
//!     valgrind --tool=callgrind --callgrind-out-file=/tmp/urdf.out target/release/examples/urdf_counts
//!     callgrind_annotate --inclusive=yes /tmp/urdf.out | grep -E '(from_urdf|hand_table)_'

#[path = "../support/cycle.rs"]
#[allow(dead_code)]
mod cycle;

use cycle::{configurations, uniform_vectors, CYCLE, SEED};
use denavit::nalgebra::SVector;
use denavit::{robot, Dynamics, Kinematics};
use std::hint::black_box;

#[robot(urdf = "../robots/urdf/ur5_robot.urdf", root = "base_link", tip = "tool0")]
struct Ur5FromUrdf;

#[robot(file = "../robots/ur5.toml")]
struct Ur5;

type Cycle = [(SVector<f64, 6>, SVector<f64, 6>)];

/// One `#[inline(never)]` function per robot and function, over the whole cycle.
macro_rules! counted {
    ($robot:ident, $fk:ident, $jacobian:ident, $mass:ident, $tau:ident) => {
        #[inline(never)]
        fn $fk(x: &Cycle) {
            x.iter().for_each(|x| {
                black_box($robot.fk(black_box(&x.0)));
            });
        }
        #[inline(never)]
        fn $jacobian(x: &Cycle) {
            x.iter().for_each(|x| {
                black_box($robot.jacobian(black_box(&x.0)));
            });
        }
        #[inline(never)]
        fn $mass(x: &Cycle) {
            x.iter().for_each(|x| {
                black_box($robot.mass_matrix(black_box(&x.0)));
            });
        }
        #[inline(never)]
        fn $tau(x: &Cycle) {
            x.iter().for_each(|x| {
                black_box($robot.inverse_dynamics(black_box(&x.0), &x.1, &x.1));
            });
        }
    };
}

counted!(Ur5FromUrdf, from_urdf_fk, from_urdf_jacobian, from_urdf_mass_matrix, from_urdf_inverse_dynamics);
counted!(Ur5, hand_table_fk, hand_table_jacobian, hand_table_mass_matrix, hand_table_inverse_dynamics);

fn main() {
    let q: Vec<SVector<f64, 6>> = configurations(&Ur5::table(), CYCLE, SEED);
    let qd: Vec<SVector<f64, 6>> = uniform_vectors(CYCLE, SEED + 1, -1.0, 1.0);
    let x: Vec<_> = q.into_iter().zip(qd).collect();
    from_urdf_fk(&x);
    hand_table_fk(&x);
    from_urdf_jacobian(&x);
    hand_table_jacobian(&x);
    from_urdf_mass_matrix(&x);
    hand_table_mass_matrix(&x);
    from_urdf_inverse_dynamics(&x);
    hand_table_inverse_dynamics(&x);
}
