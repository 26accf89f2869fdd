//! What the integration tests share: the robot zoo and deterministic random numbers.
#![allow(dead_code, unreachable_pub)]

use denavit::nalgebra::{SMatrix, SVector};
use denavit::{sample, DhChain, DhTable, SplitMix64};

/// Calls `$body` as a generic function `fn<const N: usize>(name: &str, chain: DhChain<f64, N>)`
/// for every robot file in `robots/`, the tables `denavit urdf` derived from the URDFs in
/// `robots/urdf/` included.
#[macro_export]
macro_rules! for_each_robot {
    ($f:ident) => {{
        $f::<4>("scara");
        $f::<6>("puma560");
        $f::<6>("stanford");
        $f::<6>("ur5");
        $f::<7>("panda");
        $f::<7>("iiwa7");
        $f::<2>("planar2r");
        $f::<3>("planar3r");
        $f::<5>("so100");
        $f::<6>("urdf/ur5");
        $f::<7>("urdf/panda");
        $f::<6>("urdf/kinova");
        $f::<2>("urdf/twodofs");
    }};
}

/// The task a robot of `robots/` solves: the SCARA x, y, z and yaw; planar arms their
/// plane. The SO-100's pitch–roll task is no world-frame selection; on targets K(q),
/// which it reproduces in full, it is the full pose.
pub fn task(name: &str) -> denavit::Task {
    use denavit::Task;
    match name {
        "scara" => Task::position() | Task::RZ,
        "planar2r" | "urdf/twodofs" => Task::X | Task::Y,
        "planar3r" => Task::X | Task::Y | Task::RZ,
        _ => Task::full(),
    }
}

/// The table of `robots/<name>.toml`.
pub fn table(name: &str) -> DhTable {
    let path = format!("{}/robots/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    DhTable::from_path(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The f64 runtime chain of `robots/<name>.toml`.
pub fn chain<const N: usize>(name: &str) -> DhChain<f64, N> {
    DhChain::from_table(&table(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// A configuration of the chain's joints from `rng`: within the limits, or revolute in
/// [−π, π] and prismatic in [−1, 1] m without ([`denavit::sample::joint`]).
pub fn config<const N: usize>(rng: &mut SplitMix64, chain: &DhChain<f64, N>) -> SVector<f64, N> {
    SVector::from_fn(|i, _| sample::joint(rng, chain.joints[i].kind, chain.joints[i].limits))
}

/// max|a − b| / (1 + max|b|): the error of `a` relative to the size of the reference `b`.
pub fn rel_error<const R: usize, const C: usize>(
    a: &denavit::nalgebra::SMatrix<f64, R, C>,
    b: &denavit::nalgebra::SMatrix<f64, R, C>,
) -> f64 {
    (a - b).amax() / (1.0 + b.amax())
}

/// The difference quotient Σ_k w_k f(x + k h e_j) / h of each column j.
pub fn difference<const N: usize>(x: &SVector<f64, N>, f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>, h: f64, stencil: &[(f64, f64)]) -> SMatrix<f64, N, N> {
    let mut m = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        let at = |k: f64| f(&(x + SVector::<f64, N>::from_fn(|r, _| if r == j { k * h } else { 0.0 })));
        m.set_column(j, &(stencil.iter().fold(SVector::zeros(), |acc, &(k, w)| acc + at(k) * w) / h));
    }
    m
}

/// The central difference (f(x + h e_j) − f(x − h e_j)) / 2h, h = 1e-6.
pub fn central<const N: usize>(x: &SVector<f64, N>, f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>) -> SMatrix<f64, N, N> {
    difference(x, f, 1e-6, &[(1.0, 0.5), (-1.0, -0.5)])
}

/// The five-point central difference (−f(x + 2h) + 8 f(x + h) − 8 f(x − h) + f(x − 2h)) / 12h,
/// h = 1e-4: error O(h⁴) from truncation and ε κ(D) |q̈| / h from rounding, where for forward
/// dynamics (a solve with D) the two-point difference at 1e-6 leaves errors near 1e-6.
pub fn five_point<const N: usize>(x: &SVector<f64, N>, f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>) -> SMatrix<f64, N, N> {
    difference(x, f, 1e-4, &[(-2.0, 1.0 / 12.0), (-1.0, -8.0 / 12.0), (1.0, 8.0 / 12.0), (2.0, -1.0 / 12.0)])
}

/// The worst relative error ([`rel_error`]) of each compared function of one robot,
/// asserted against a bound at every sample and printed as a table row by `report`.
#[derive(Debug)]
pub struct Worst {
    robot: String,
    rows: Vec<(String, f64)>,
}

impl Worst {
    pub fn new(robot: &str) -> Self {
        Self { robot: robot.to_owned(), rows: Vec::new() }
    }

    /// Asserts rel_error(a, b) ≤ `bound` (`at` names the sample) and keeps the worst.
    pub fn check<const R: usize, const C: usize>(
        &mut self,
        what: &str,
        a: &denavit::nalgebra::SMatrix<f64, R, C>,
        b: &denavit::nalgebra::SMatrix<f64, R, C>,
        bound: f64,
        at: &dyn core::fmt::Display,
    ) {
        let e = rel_error(a, b);
        assert!(e <= bound, "{} {what}: relative error {e:e} > {bound:e} at {at}\n{a}\n{b}", self.robot);
        match self.rows.iter_mut().find(|(w, _)| w == what) {
            Some((_, worst)) => *worst = worst.max(e),
            None => self.rows.push((what.to_owned(), e)),
        }
    }

    /// Prints `robot | function | worst` rows (seen with `--nocapture`).
    pub fn report(&self) {
        for (what, e) in &self.rows {
            println!("| {} | {what} | {e:.1e} |", self.robot);
        }
    }
}

/// Declares, in the calling test crate, the `#[robot]`-generated twin of every robot in
/// `robots/` (those of `robots/urdf/` from their URDFs, by `urdf = …`) and inline tables for the odd cases: Craig's convention with a prismatic
/// joint and offsets, odd twists with products of inertia, base and tool transforms,
/// one joint, eight joints. Every table has inertial parameters (so `Dynamics` too).
/// A macro, so that each test binary that uses it expands each robot once and the
/// others expand none.
#[macro_export]
macro_rules! generated_robots {
    () => {
        #[denavit::robot(file = "robots/scara.toml")]
        #[derive(Clone, Copy, Debug)]
        pub struct Scara;
        #[denavit::robot(file = "robots/puma560.toml")]
        #[derive(Clone, Copy, Debug)]
        pub struct Puma560;
        #[denavit::robot(file = "robots/stanford.toml")]
        #[derive(Clone, Copy, Debug)]
        pub struct Stanford;
        #[denavit::robot(file = "robots/ur5.toml")]
        #[derive(Clone, Copy, Debug)]
        pub struct Ur5;
        #[denavit::robot(file = "robots/panda.toml")]
        #[derive(Clone, Copy, Debug)]
        pub struct Panda;
        #[denavit::robot(file = "robots/iiwa7.toml")]
        #[derive(Clone, Copy, Debug)]
        pub struct Iiwa7;
        #[denavit::robot(file = "robots/planar2r.toml")]
        #[derive(Clone, Copy, Debug)]
        pub struct Planar2r;
        #[denavit::robot(file = "robots/planar3r.toml")]
        #[derive(Clone, Copy, Debug)]
        pub struct Planar3r;
        #[denavit::robot(file = "robots/so100.toml")]
        #[derive(Clone, Copy, Debug)]
        pub struct So100;
        #[denavit::robot(urdf = "robots/urdf/ur5_robot.urdf", root = "base_link", tip = "tool0")]
        #[derive(Clone, Copy, Debug)]
        pub struct Ur5Urdf;
        #[denavit::robot(urdf = "robots/urdf/panda.urdf", tip = "panda_hand_tcp")]
        #[derive(Clone, Copy, Debug)]
        pub struct PandaUrdf;
        #[denavit::robot(urdf = "robots/urdf/kinova.urdf", tip = "j2s6s200_end_effector")]
        #[derive(Clone, Copy, Debug)]
        pub struct KinovaUrdf;
        #[denavit::robot(urdf = "robots/urdf/twodofs.urdf", tip = "Tip")]
        #[derive(Clone, Copy, Debug)]
        pub struct TwodofsUrdf;

        /// Craig's modified convention: a prismatic joint, offsets, twists ±90°, base and tool.
        #[denavit::robot(
            convention = modified,
            base = { xyz = [0.1, -0.2, 0.3], rpy = [0, 0, 30deg] },
            tool = { xyz = [0, 0, 80mm], rpy = [pi/2, 0, 0] },
            //         θ           d          a      α
            revolute(  q1,         0,         0,     0,      limits = [-170deg, 170deg],
                       mass = 2.0, com = [0, 0, 0.1],    inertia = [0.02, 0.02, 0.01, 0, 0, 0] ),
            revolute(  q2 - 90deg, 0,         0,     -pi/2,
                       mass = 1.5, com = [150mm, 0, 0],  inertia = [0.001, 0.012, 0.012, 0, 0, 0] ),
            prismatic( 90deg,      q3 + 50mm, 300mm, pi/2,   limits = [0, 200mm],
                       mass = 0.8, com = [0, 0, -50mm],  inertia = [0.004, 0.004, 0.0005, 0, 0, 0] ),
            revolute(  q4 + 30deg, 20mm,      0,     -90deg,
                       mass = 0.3, com = [0, 20mm, 0],   inertia = [3e-4, 2e-4, 3e-4, 0, 0, 0] ),
        )]
        #[derive(Clone, Copy, Debug)]
        pub struct ModifiedSlider;

        /// Odd twists (30°, −π/2, 2π/3, 1.2 rad, π), offsets in θ, a prismatic joint,
        /// rotated base and tool, sideways gravity, products of inertia.
        #[denavit::robot(
            gravity = [0.5, -1.0, -9.7],
            base = { rpy = [10deg, -20deg, 45deg] },
            tool = { xyz = [10mm, 0, 120mm], rpy = [0, pi/4, 0] },
            //         θ            d      a      α
            revolute(  q1,          150mm, 50mm,  30deg,
                       mass = 3.0, com = [-25mm, 0, 10mm], inertia = [0.02, 0.03, 0.025, 0.001, -0.002, 0.0005] ),
            revolute(  pi/2 + q2,   0,     400mm, -pi/2,
                       mass = 2.0, com = [-0.2, 0.01, 0],  inertia = [0.002, 0.03, 0.03, 0.0003, 0, 0] ),
            revolute(  q3 - 1.2rad, 30mm,  0,     2*pi/3,
                       mass = 1.0, com = [0, -0.05, 0.02], inertia = [0.004, 0.003, 0.004, 0, 0.0004, 0] ),
            prismatic( -pi/3,       q4,    100mm, 1.2rad, limits = [-100mm, 300mm],
                       mass = 0.5, com = [0, 0, -0.1],     inertia = [0.002, 0.002, 0.0002, 0, 0, 0] ),
            revolute(  q5,          80mm,  0,     pi,
                       mass = 0.2, com = [0.01, 0, 0.03],  inertia = [1e-4, 1e-4, 5e-5, 0, 0, 1e-5] ),
        )]
        #[derive(Clone, Copy, Debug)]
        pub struct OddTwists;

        /// One joint: a pendulum under sideways gravity.
        #[denavit::robot(
            gravity = [0, -9.81, 0],
            revolute( q, 0, 0.5, 0, mass = 1.2, com = [-0.2, 0.01, 0], inertia = [1e-3, 0.02, 0.02, 0, 0, 0] ),
        )]
        #[derive(Clone, Copy, Debug)]
        pub struct Pendulum;

        /// Eight joints, alternating twists, one prismatic, with a tool.
        #[denavit::robot(
            tool = { xyz = [0, 0, 0.1] },
            //         θ    d     a     α
            revolute(  q1,  0.3,  0,    -pi/2, mass = 2.0, com = [0, 0.1, 0],   inertia = [0.01, 0.005, 0.01, 0, 0, 0] ),
            revolute(  q2,  0,    0.3,  0,     mass = 1.8, com = [-0.15, 0, 0], inertia = [0.002, 0.015, 0.015, 0, 0, 0] ),
            revolute(  q3,  0,    0,    pi/2,  mass = 1.2, com = [0, -0.05, 0], inertia = [0.004, 0.002, 0.004, 0, 0, 0] ),
            prismatic( 0,   q4,   0,    -pi/2, mass = 1.0, com = [0, 0, -0.1],  inertia = [0.003, 0.003, 0.001, 0, 0, 0],
                       limits = [0, 0.2] ),
            revolute(  q5,  0.25, 0,    pi/2,  mass = 0.8, com = [0, 0.05, 0],  inertia = [0.002, 0.001, 0.002, 0, 0, 0] ),
            revolute(  q6,  0,    0.2,  -pi/2, mass = 0.6, com = [-0.1, 0, 0],  inertia = [5e-4, 0.002, 0.002, 0, 0, 0] ),
            revolute(  q7,  0,    0,    pi/2,  mass = 0.4, com = [0, 0, 0.02],  inertia = [4e-4, 4e-4, 2e-4, 0, 0, 0] ),
            revolute(  q8,  0.1,  0,    0,     mass = 0.2, com = [0, 0, 0.03],  inertia = [1e-4, 1e-4, 5e-5, 0, 0, 0] ),
        )]
        #[derive(Clone, Copy, Debug)]
        pub struct Snake8;
    };
}

/// Calls `$f::<N, X>(name, &X, &X::chain())` for every robot of [`generated_robots!`].
#[macro_export]
macro_rules! for_each_generated {
    ($f:ident) => {{
        $f::<4, Scara>("scara", &Scara, &Scara::chain());
        $f::<6, Puma560>("puma560", &Puma560, &Puma560::chain());
        $f::<6, Stanford>("stanford", &Stanford, &Stanford::chain());
        $f::<6, Ur5>("ur5", &Ur5, &Ur5::chain());
        $f::<7, Panda>("panda", &Panda, &Panda::chain());
        $f::<7, Iiwa7>("iiwa7", &Iiwa7, &Iiwa7::chain());
        $f::<2, Planar2r>("planar2r", &Planar2r, &Planar2r::chain());
        $f::<3, Planar3r>("planar3r", &Planar3r, &Planar3r::chain());
        $f::<5, So100>("so100", &So100, &So100::chain());
        $f::<6, Ur5Urdf>("urdf/ur5", &Ur5Urdf, &Ur5Urdf::chain());
        $f::<7, PandaUrdf>("urdf/panda", &PandaUrdf, &PandaUrdf::chain());
        $f::<6, KinovaUrdf>("urdf/kinova", &KinovaUrdf, &KinovaUrdf::chain());
        $f::<2, TwodofsUrdf>("urdf/twodofs", &TwodofsUrdf, &TwodofsUrdf::chain());
        $f::<4, ModifiedSlider>("modified-slider", &ModifiedSlider, &ModifiedSlider::chain());
        $f::<5, OddTwists>("odd-twists", &OddTwists, &OddTwists::chain());
        $f::<1, Pendulum>("pendulum", &Pendulum, &Pendulum::chain());
        $f::<8, Snake8>("snake8", &Snake8, &Snake8::chain());
    }};
}

/// The largest of the position (m) and rotation (rad) error of `q` on `task`.
pub fn residual<const N: usize>(
    arm: &DhChain<f64, N>,
    target: &denavit::nalgebra::Matrix4<f64>,
    q: &SVector<f64, N>,
    task: denavit::Task,
) -> f64 {
    use denavit::Kinematics;
    let e = task.select(&denavit::task::pose_error(target, &arm.fk(q)));
    e.fixed_rows::<3>(0).norm().max(e.fixed_rows::<3>(3).norm())
}
