//! The batches against the loop, in instructions: for each robot of
//! `benches/generated.rs`, f64 and f32, `fk`, `jacobian` and `inverse_dynamics` over the
//! robot's 1024-configuration cycle once called one configuration at a time
//! (`<robot>::<function>_loop_<type>`) and once as the `_many` batch
//! (`<robot>::<function>_many_<type>`), each in its own `#[inline(never)]` function, so
//! that callgrind's inclusive count of each is its cost (docs/benchmarks.md, Batches):
//!
//!     cargo build --release -p denavit-benches --example batch_counts
//!     valgrind --tool=callgrind --callgrind-out-file=/tmp/batch.out target/release/examples/batch_counts
//!     callgrind_annotate --inclusive=yes /tmp/batch.out | grep -E '_(loop|many)_f(32|64)'

#[path = "../support/cycle.rs"]
#[allow(dead_code)]
mod cycle;
#[path = "../support/timing.rs"]
#[allow(dead_code)]
mod timing;

use denavit::nalgebra::{Matrix4, RealField, SMatrix, SVector};
use denavit::{Dynamics, Kinematics};
use std::hint::black_box;
use timing::Inputs;

/// The q, q̇ and q̈ of the cycle, as the batches take them.
struct Columns<T: RealField + Copy, const N: usize> {
    q: Vec<SVector<T, N>>,
    qd: Vec<SVector<T, N>>,
    qdd: Vec<SVector<T, N>>,
}

impl<T: RealField + Copy, const N: usize> Columns<T, N> {
    fn of(xs: &[Inputs<T, N>]) -> Self {
        Columns { q: xs.iter().map(|x| x.q).collect(), qd: xs.iter().map(|x| x.qd).collect(), qdd: xs.iter().map(|x| x.qdd).collect() }
    }
}

/// Per robot: the six pairs of functions of one scalar type, then a `run` that calls
/// each once.
macro_rules! counted {
    ($module:ident, $robot:ident, $file:literal) => {
        mod $module {
            use super::*;

            #[denavit::robot(file = $file)]
            pub(crate) struct $robot;

            counted!(@type $robot, f64, fk_loop_f64, fk_many_f64, jacobian_loop_f64, jacobian_many_f64, inverse_dynamics_loop_f64, inverse_dynamics_many_f64);
            counted!(@type $robot, f32, fk_loop_f32, fk_many_f32, jacobian_loop_f32, jacobian_many_f32, inverse_dynamics_loop_f32, inverse_dynamics_many_f32);

            pub(crate) fn run() {
                let xs = Inputs::cycle(&$robot::table(), &$robot::chain());
                let c64 = Columns::of(&xs);
                let c32 = Columns::of(&xs.iter().map(Inputs::to_f32).collect::<Vec<_>>());
                fk_loop_f64(&c64);
                fk_many_f64(&c64);
                jacobian_loop_f64(&c64);
                jacobian_many_f64(&c64);
                inverse_dynamics_loop_f64(&c64);
                inverse_dynamics_many_f64(&c64);
                fk_loop_f32(&c32);
                fk_many_f32(&c32);
                jacobian_loop_f32(&c32);
                jacobian_many_f32(&c32);
                inverse_dynamics_loop_f32(&c32);
                inverse_dynamics_many_f32(&c32);
            }
        }
    };
    (@type $robot:ident, $t:ty, $fk:ident, $fk_many:ident, $j:ident, $j_many:ident, $id:ident, $id_many:ident) => {
        #[inline(never)]
        pub(crate) fn $fk<const N: usize>(c: &Columns<$t, N>) where $robot: Kinematics<$t, N> {
            let mut out = vec![Matrix4::zeros(); c.q.len()];
            for (q, o) in c.q.iter().zip(&mut out) {
                *o = $robot.fk(black_box(q));
            }
            black_box(&out);
        }
        #[inline(never)]
        pub(crate) fn $fk_many<const N: usize>(c: &Columns<$t, N>) where $robot: Kinematics<$t, N> {
            let mut out = vec![Matrix4::zeros(); c.q.len()];
            $robot.fk_many(black_box(&c.q), &mut out);
            black_box(&out);
        }
        #[inline(never)]
        pub(crate) fn $j<const N: usize>(c: &Columns<$t, N>) where $robot: Kinematics<$t, N> {
            let mut out = vec![SMatrix::<$t, 6, N>::zeros(); c.q.len()];
            for (q, o) in c.q.iter().zip(&mut out) {
                *o = $robot.jacobian(black_box(q));
            }
            black_box(&out);
        }
        #[inline(never)]
        pub(crate) fn $j_many<const N: usize>(c: &Columns<$t, N>) where $robot: Kinematics<$t, N> {
            let mut out = vec![SMatrix::<$t, 6, N>::zeros(); c.q.len()];
            $robot.jacobian_many(black_box(&c.q), &mut out);
            black_box(&out);
        }
        #[inline(never)]
        pub(crate) fn $id<const N: usize>(c: &Columns<$t, N>) where $robot: Dynamics<$t, N> {
            let mut out = vec![SVector::<$t, N>::zeros(); c.q.len()];
            for (k, o) in out.iter_mut().enumerate() {
                *o = $robot.inverse_dynamics(black_box(&c.q[k]), &c.qd[k], &c.qdd[k]);
            }
            black_box(&out);
        }
        #[inline(never)]
        pub(crate) fn $id_many<const N: usize>(c: &Columns<$t, N>) where $robot: Dynamics<$t, N> {
            let mut out = vec![SVector::<$t, N>::zeros(); c.q.len()];
            $robot.inverse_dynamics_many(black_box(&c.q), &c.qd, &c.qdd, &mut out);
            black_box(&out);
        }
    };
}

counted!(scara, Scara, "../robots/scara.toml");
counted!(puma560, Puma560, "../robots/puma560.toml");
counted!(ur5, Ur5, "../robots/ur5.toml");
counted!(panda, Panda, "../robots/panda.toml");
counted!(iiwa7, Iiwa7, "../robots/iiwa7.toml");
counted!(stanford, Stanford, "../robots/stanford.toml");

fn main() {
    scara::run();
    puma560::run();
    ur5::run();
    panda::run();
    iiwa7::run();
    stanford::run();
}
