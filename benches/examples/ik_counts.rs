//! `ik_nearest` against `ik_all`, in instructions: for each robot of `benches/ik.rs`
//! (PUMA 560, UR5, SCARA, SO-100, and the calibrated tables of tests/tables/), the generated `ik_all` over the robot's
//! 1024-pose cycle (`<robot>_ik_all`), its `ik_nearest` to q + 10⁻³ as
//! `generated_nearest` times it (`<robot>_ik_nearest`), and the generated `jacobian`
//! at the same q (`<robot>_jacobian`, what `ik_nearest` once computed per solution),
//! each in its own `#[inline(never)]` function, so that callgrind's inclusive count of
//! each is its cost (divide by 1024 for one call):
//!
//!     cargo build --release -p denavit-benches --example ik_counts
//!     valgrind --tool=callgrind --callgrind-out-file=/tmp/ik.out target/release/examples/ik_counts
//!     callgrind_annotate --inclusive=yes /tmp/ik.out | grep -E '_(ik_all|ik_nearest|jacobian) '

#[path = "../support/cycle.rs"]
#[allow(dead_code)]
mod cycle;

use cycle::{configurations, CYCLE, SEED};
use denavit::closed_form::ClosedFormIk;
use denavit::nalgebra::{Matrix4, SVector};
use denavit::{robot, Kinematics};
use std::hint::black_box;

#[robot(file = "../robots/puma560.toml", ik = "closed_form")]
struct Puma560;
#[robot(file = "../robots/ur5.toml", ik = "closed_form")]
struct Ur5;
#[robot(file = "../robots/scara.toml", ik = "closed_form")]
struct Scara;
#[robot(file = "../robots/so100.toml", ik = "closed_form")]
struct So100;
#[robot(file = "../tests/tables/puma560_calibrated.toml", ik = "closed_form")]
struct Puma560Calibrated;
#[robot(file = "../tests/tables/ur5_calibrated.toml", ik = "closed_form")]
struct Ur5Calibrated;
#[robot(file = "../tests/tables/so100_calibrated.toml", ik = "closed_form")]
struct So100Calibrated;

/// The cycle of `robot`: K(q), q and q + 10⁻³, as `benches/ik.rs` has it.
type Cycle<const N: usize> = [(Matrix4<f64>, SVector<f64, N>, SVector<f64, N>)];

/// One `#[inline(never)]` function per robot and method, over the whole cycle, and a
/// function `$run` that calls the three on the robot's cycle.
macro_rules! counted {
    ($robot:ident, $n:literal, $run:ident, $all:ident, $nearest:ident, $jacobian:ident) => {
        #[inline(never)]
        fn $all(x: &Cycle<$n>) {
            x.iter().for_each(|x| {
                black_box($robot.ik_all(black_box(&x.0)));
            });
        }
        #[inline(never)]
        fn $nearest(x: &Cycle<$n>) {
            x.iter().for_each(|x| {
                black_box($robot.ik_nearest(black_box(&x.0), black_box(&x.2)));
            });
        }
        #[inline(never)]
        fn $jacobian(x: &Cycle<$n>) {
            x.iter().for_each(|x| {
                black_box($robot.jacobian(black_box(&x.1)));
            });
        }
        fn $run() {
            let x: Vec<_> =
                configurations::<$n>(&$robot::table(), CYCLE, SEED).into_iter().map(|q| ($robot.fk(&q), q, q.add_scalar(1e-3))).collect();
            $all(&x);
            $nearest(&x);
            $jacobian(&x);
        }
    };
}

counted!(Puma560, 6, puma560, puma560_ik_all, puma560_ik_nearest, puma560_jacobian);
counted!(Ur5, 6, ur5, ur5_ik_all, ur5_ik_nearest, ur5_jacobian);
counted!(Scara, 4, scara, scara_ik_all, scara_ik_nearest, scara_jacobian);
counted!(So100, 5, so100, so100_ik_all, so100_ik_nearest, so100_jacobian);
counted!(Puma560Calibrated, 6, puma560_calibrated, puma560_calibrated_ik_all, puma560_calibrated_ik_nearest, puma560_calibrated_jacobian);
counted!(Ur5Calibrated, 6, ur5_calibrated, ur5_calibrated_ik_all, ur5_calibrated_ik_nearest, ur5_calibrated_jacobian);
counted!(So100Calibrated, 5, so100_calibrated, so100_calibrated_ik_all, so100_calibrated_ik_nearest, so100_calibrated_jacobian);

fn main() {
    puma560();
    ur5();
    scara();
    so100();
    puma560_calibrated();
    ur5_calibrated();
    so100_calibrated();
}
