//! What the examples share: random joint states and the error of one implementation of
//! K, J, D, C, G and τ against another.

use denavit::nalgebra::{RealField, SVector};
use denavit::{sample, DhTable, Dynamics};

/// The functions compared, in the order of [`outputs`].
pub(crate) const FUNCTIONS: [&str; 6] = ["fk", "jacobian", "mass_matrix", "coriolis", "gravity", "inverse_dynamics"];

/// A joint state [q, q̇, q̈].
pub(crate) type State<T, const N: usize> = [SVector<T, N>; 3];

/// Joint state number `seed` of a deterministic sequence: each of q, q̇, q̈ revolute in
/// [−π, π], prismatic in [−1, 1] (`sample::configuration_at`, the generator's self-check
/// states).
pub(crate) fn state<const N: usize>(table: &DhTable, seed: u64) -> State<f64, N> {
    [0, 1, 2].map(|k| SVector::from_iterator(sample::configuration_at(table, seed + (k << 32))))
}

/// The state with every entry rounded to f32.
pub(crate) fn to_f32<const N: usize>(s: &State<f64, N>) -> State<f32, N> {
    s.map(|x| x.map(|v| v as f32))
}

/// The state exactly as f64 (f32 → f64 is exact).
pub(crate) fn to_f64<const N: usize>(s: &State<f32, N>) -> State<f64, N> {
    s.map(|x| x.map(f64::from))
}

/// K(q), J(q), D(q), C(q, q̇), G(q), τ(q, q̇, q̈) of `robot` at `state`, each entry as f64
/// (column-major), in the order of [`FUNCTIONS`].
pub(crate) fn outputs<T, R, const N: usize>(robot: &R, [q, qd, qdd]: &State<T, N>) -> [Vec<f64>; 6]
where
    T: RealField + Copy + Into<f64>,
    R: Dynamics<T, N>,
{
    let flat = |m: &[T]| m.iter().map(|&x| x.into()).collect();
    [
        flat(robot.fk(q).as_slice()),
        flat(robot.jacobian(q).as_slice()),
        flat(robot.mass_matrix(q).as_slice()),
        flat(robot.coriolis(q, qd).as_slice()),
        flat(robot.gravity(q).as_slice()),
        flat(robot.inverse_dynamics(q, qd, qdd).as_slice()),
    ]
}

/// The error of one function over many calls: the max abs error max|x − x_ref| and the
/// normwise relative error max|x − x_ref| / max|x_ref| per call (max and mean).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Error {
    /// The largest absolute error of any entry.
    pub(crate) max_abs: f64,
    /// The largest relative error of a call.
    pub(crate) max_rel: f64,
    /// The sum of the relative errors of the calls.
    sum_rel: f64,
    /// The number of calls.
    calls: usize,
}

impl Error {
    /// Adds one call: `got` against the reference `want`.
    pub(crate) fn add(&mut self, got: &[f64], want: &[f64]) {
        let abs = got.iter().zip(want).map(|(g, w)| (g - w).abs()).fold(0.0, f64::max);
        let scale = want.iter().map(|w| w.abs()).fold(0.0, f64::max);
        // A zero reference (SCARA's constant G has zeros only where it is exact) counts as
        // relative error 0 when it is met exactly, its absolute error otherwise.
        let rel = if scale > 0.0 { abs / scale } else { abs };
        self.max_abs = self.max_abs.max(abs);
        self.max_rel = self.max_rel.max(rel);
        self.sum_rel += rel;
        self.calls += 1;
    }

    /// The mean relative error of a call.
    pub(crate) fn mean_rel(&self) -> f64 {
        self.sum_rel / self.calls.max(1) as f64
    }
}

/// The errors of `robot` against `reference` at the states `0..configs` of [`state`],
/// per function of [`FUNCTIONS`]; `robot` sees the state through `convert` (e.g. rounded
/// to f32), `reference` sees exactly what `robot` saw.
pub(crate) fn errors<T, R, S, const N: usize>(
    robot: &R,
    reference: &S,
    table: &DhTable,
    configs: u64,
    convert: impl Fn(&State<f64, N>) -> State<T, N>,
    back: impl Fn(&State<T, N>) -> State<f64, N>,
) -> [Error; 6]
where
    T: RealField + Copy + Into<f64>,
    R: Dynamics<T, N>,
    S: Dynamics<f64, N>,
{
    let mut errors = [Error::default(); 6];
    for seed in 0..configs {
        let s = convert(&state(table, seed));
        let (got, want) = (outputs(robot, &s), outputs(reference, &back(&s)));
        for ((e, g), w) in errors.iter_mut().zip(&got).zip(&want) {
            e.add(g, w);
        }
    }
    errors
}

/// [`errors`] in f64, generated against runtime.
pub(crate) fn errors_f64<R, S, const N: usize>(robot: &R, reference: &S, table: &DhTable, configs: u64) -> [Error; 6]
where
    R: Dynamics<f64, N>,
    S: Dynamics<f64, N>,
{
    errors(robot, reference, table, configs, Clone::clone, Clone::clone)
}
