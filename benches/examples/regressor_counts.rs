//! The regressor and the derivatives in instructions: for the PUMA 560 and the iiwa 7,
//! over each robot's 1024-state cycle (the states of `benches/generated.rs`), the
//! generated `regressor` and `base_regressor`, the runtime's `regressor_into`, the
//! generated `inverse_dynamics_derivatives` and `forward_dynamics_derivatives` (the
//! third seed's states standing for τ) and τ (`inverse_dynamics`, generated) for scale,
//! each in its own `#[inline(never)]` function (`<robot>_<function>`), so that
//! callgrind's inclusive count of each is its cost (divide by 1024 for one call):
//!
//!     cargo build --release -p denavit-benches --example regressor_counts
//!     valgrind --tool=callgrind --callgrind-out-file=/tmp/regressor.out target/release/examples/regressor_counts
//!     callgrind_annotate --inclusive=yes /tmp/regressor.out | grep -E '_(regressor|base_regressor|runtime_regressor|inverse_dynamics) '
//!     callgrind_annotate --inclusive=yes /tmp/regressor.out | grep -E '_(inverse|forward)_dynamics_derivatives '

#[path = "../support/cycle.rs"]
#[allow(dead_code)]
mod cycle;

use cycle::{configurations, CYCLE, SEED};
use denavit::nalgebra::{SMatrix, SVector};
use denavit::{robot, Dynamics, DynamicsDerivatives};
use std::hint::black_box;

#[robot(file = "../robots/puma560.toml")]
struct Puma560;
#[robot(file = "../robots/iiwa7.toml")]
struct Iiwa7;

/// The cycle of a robot: (q, q̇, q̈), q̇ and q̈ the configurations of two more seeds.
type Cycle<const N: usize> = [[SVector<f64, N>; 3]];

/// `f` at each state (q, q̇, x) of the cycle, x standing for q̈ or τ.
fn each<const N: usize, R>(x: &Cycle<N>, f: impl Fn(&SVector<f64, N>, &SVector<f64, N>, &SVector<f64, N>) -> R) {
    for [q, qd, a] in x {
        black_box(f(black_box(q), black_box(qd), black_box(a)));
    }
}

macro_rules! counted {
    ($robot:ident, $n:literal, $run:ident, $y:ident, $y_b:ident, $twin:ident, $tau:ident, $dtau:ident, $dqdd:ident) => {
        #[inline(never)]
        fn $y(x: &Cycle<$n>) {
            x.iter().for_each(|[q, qd, qdd]| {
                black_box($robot.regressor(black_box(q), black_box(qd), black_box(qdd)));
            });
        }
        #[inline(never)]
        fn $y_b(x: &Cycle<$n>) {
            x.iter().for_each(|[q, qd, qdd]| {
                black_box($robot.base_regressor(black_box(q), black_box(qd), black_box(qdd)));
            });
        }
        #[inline(never)]
        fn $twin(x: &Cycle<$n>) {
            let (chain, mut y) = ($robot::chain(), SMatrix::<f64, $n, { 10 * $n }>::zeros());
            x.iter().for_each(|[q, qd, qdd]| {
                black_box(chain.regressor_into(black_box(q), black_box(qd), black_box(qdd), &mut y)).ok();
            });
            black_box(y);
        }
        #[inline(never)]
        fn $tau(x: &Cycle<$n>) {
            x.iter().for_each(|[q, qd, qdd]| {
                black_box($robot.inverse_dynamics(black_box(q), black_box(qd), black_box(qdd)));
            });
        }
        #[inline(never)]
        fn $dtau(x: &Cycle<$n>) {
            each(x, |q, qd, qdd| $robot.inverse_dynamics_derivatives(q, qd, qdd));
        }
        #[inline(never)]
        fn $dqdd(x: &Cycle<$n>) {
            each(x, |q, qd, tau| $robot.forward_dynamics_derivatives(q, qd, tau));
        }
        fn $run() {
            let table = $robot::table();
            let [q, qd, qdd] = [SEED, SEED + 1, SEED + 2].map(|seed| configurations::<$n>(&table, CYCLE, seed));
            let x: Vec<_> = (0..CYCLE).map(|k| [q[k], qd[k], qdd[k]]).collect();
            $y(&x);
            $y_b(&x);
            $twin(&x);
            $tau(&x);
            $dtau(&x);
            $dqdd(&x);
        }
    };
}

counted!(
    Puma560,
    6,
    puma560,
    puma560_regressor,
    puma560_base_regressor,
    puma560_runtime_regressor,
    puma560_inverse_dynamics,
    puma560_inverse_dynamics_derivatives,
    puma560_forward_dynamics_derivatives
);
counted!(
    Iiwa7,
    7,
    iiwa7,
    iiwa7_regressor,
    iiwa7_base_regressor,
    iiwa7_runtime_regressor,
    iiwa7_inverse_dynamics,
    iiwa7_inverse_dynamics_derivatives,
    iiwa7_forward_dynamics_derivatives
);

fn main() {
    puma560();
    iiwa7();
}
