//! The regressor τ = Y(q, q̇, q̈) π and the base parameters, generated and runtime, on
//! every robot of `generated_robots!` (`robots/`, their URDFs, the inline odd cases: a
//! massless link in the PUMA's link 1, prismatic joints in the SCARA, the Stanford arm,
//! the modified slider, the odd twists and Snake8) and a table without inertial data:
//!
//! - the generated Y against the twin's `regressor_into` (1e-12 relative, f64; f32 1e-5
//!   of the f64 Y at the f32-rounded state);
//! - Y π = τ for the table's own π (1e-12 relative, generated and twin);
//! - Y π′ = τ′ for random physically valid π′, τ′ the runtime's on the table with π′;
//! - `BASE_PARAMETERS` = the numerical rank (SVD) of the generated Y stacked at 200
//!   random states, Y_b = the twin's, Y_b π_b = τ.
//!
//! Sixteen joints are in `extreme_tables.rs`; the literature's counts (PUMA 560, general
//! 6R) in `runtime/tests/regressor.rs`.

mod common;

use common::config;
use denavit::nalgebra::{DMatrix, SVector};
use denavit::{DhChain, Dynamics, Inertial, SplitMix64};

generated_robots!();

/// The generated regressor's methods behind one trait, so that the tests below are
/// generic over the robots (the generated methods are inherent, their shapes concrete).
trait Generated<const N: usize> {
    const B: usize;
    fn y(&self, s: &[SVector<f64, N>; 3]) -> DMatrix<f64>;
    fn y32(&self, s: &[SVector<f32, N>; 3]) -> DMatrix<f32>;
    fn y_b(&self, s: &[SVector<f64, N>; 3]) -> DMatrix<f64>;
    fn base(&self, pi: &[f64]) -> Vec<f64>;
}

macro_rules! generated {
    ($($robot:ident: $n:literal),* $(,)?) => {$(
        impl Generated<$n> for $robot {
            const B: usize = $robot::BASE_PARAMETERS;
            fn y(&self, [q, qd, qdd]: &[SVector<f64, $n>; 3]) -> DMatrix<f64> {
                DMatrix::from_column_slice($n, $robot::STANDARD_PARAMETERS, self.regressor(q, qd, qdd).as_slice())
            }
            fn y32(&self, [q, qd, qdd]: &[SVector<f32, $n>; 3]) -> DMatrix<f32> {
                DMatrix::from_column_slice($n, $robot::STANDARD_PARAMETERS, self.regressor(q, qd, qdd).as_slice())
            }
            fn y_b(&self, [q, qd, qdd]: &[SVector<f64, $n>; 3]) -> DMatrix<f64> {
                DMatrix::from_column_slice($n, $robot::BASE_PARAMETERS, self.base_regressor(q, qd, qdd).as_slice())
            }
            fn base(&self, pi: &[f64]) -> Vec<f64> {
                $robot::base_parameters(&SVector::<f64, { 10 * $n }>::from_column_slice(pi)).as_slice().to_vec()
            }
        }
    )*};
}

generated! {
    Scara: 4, Puma560: 6, Stanford: 6, Ur5: 6, Panda: 7, Iiwa7: 7, Planar2r: 2, Planar3r: 3, So100: 5,
    Ur5Urdf: 6, PandaUrdf: 7, KinovaUrdf: 6, TwodofsUrdf: 2, ModifiedSlider: 4, OddTwists: 5, Pendulum: 1, Snake8: 8,
    Bare: 3,
}

/// A table without inertial data: the regressor needs only kinematics and gravity.
#[denavit::robot(
    //         θ    d     a     α
    revolute(  q1,  0.3,  0.1,  -pi/2 ),
    prismatic( 0.2, q2,   0,    pi/2, limits = [0, 0.5] ),
    revolute(  q3,  0.05, 0.2,  0.4 ),
)]
#[derive(Clone, Copy, Debug)]
struct Bare;

/// max|a − b| / (1 + max|b|).
fn rel(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / (1.0 + b.amax())
}

/// A random state: q within the limits, q̇ and q̈ in [−2, 2].
fn state<const N: usize>(rng: &mut SplitMix64, runtime: &DhChain<f64, N>) -> [SVector<f64, N>; 3] {
    let q = config(rng, runtime);
    let [qd, qdd] = [0, 1].map(|_| SVector::from_fn(|_, _| rng.uniform(-2.0, 2.0)));
    [q, qd, qdd]
}

/// The twin's Y at a state.
fn twin<const N: usize>(runtime: &DhChain<f64, N>, [q, qd, qdd]: &[SVector<f64, N>; 3]) -> DMatrix<f64> {
    let mut y = DMatrix::zeros(N, 10 * N);
    runtime.regressor_into(q, qd, qdd, &mut y.fixed_rows_mut::<N>(0)).expect("10 N columns");
    y
}

/// Parameters as a dynamically sized column.
fn params(pi: &[f64]) -> DMatrix<f64> {
    DMatrix::from_column_slice(pi.len(), 1, pi)
}

/// τ as a dynamically sized column.
fn column<const N: usize>(v: &SVector<f64, N>) -> DMatrix<f64> {
    DMatrix::from_column_slice(N, 1, v.as_slice())
}

/// A physically valid random link: mass in [0.1, 5] kg, centre of mass within 0.3 m,
/// principal moments (a, b, c) with each at most the sum of the others, rotated.
fn random_link(rng: &mut SplitMix64) -> Inertial<f64> {
    let mass = rng.uniform(0.1, 5.0);
    let com = [0, 1, 2].map(|_| rng.uniform(-0.3, 0.3));
    let (a, b) = (rng.uniform(0.01, 0.2), rng.uniform(0.01, 0.2));
    let c = rng.uniform((a - b).abs() + 1e-3, a + b);
    let axis = denavit::nalgebra::Vector3::from([0, 1, 2].map(|_| rng.uniform(-1.0, 1.0)));
    let r = denavit::nalgebra::Rotation3::new(axis * rng.uniform(0.0, 3.0)).into_inner();
    let inertia = r * denavit::nalgebra::Matrix3::from_diagonal(&[a, b, c].into()) * r.transpose();
    Inertial { mass, com: com.into(), inertia }
}

/// The robot's chain with random physically valid links.
fn with_random_links<const N: usize>(runtime: &DhChain<f64, N>, rng: &mut SplitMix64) -> DhChain<f64, N> {
    let mut other = runtime.clone();
    for j in &mut other.joints {
        j.inertial = Some(random_link(rng));
    }
    other
}

/// States per robot.
const SAMPLES: usize = 200;

fn regressor_is_the_dynamics<const N: usize, R: Generated<N> + Dynamics<f64, N>>(name: &str, robot: &R, runtime: &DhChain<f64, N>) {
    let mut rng = SplitMix64::new(47);
    let pi = params(runtime.standard_parameters().as_flattened());
    let pi_b = params(&robot.base(pi.as_slice()));
    let base = runtime.base_parameters();
    assert_eq!(base.count(), R::B, "{name}: generated and twin B");
    assert_eq!(pi_b.as_slice(), base.project(pi.as_slice()).as_slice(), "{name}: π_b");
    let (mut worst_y, mut worst_tau) = (0.0_f64, 0.0_f64);
    for sample in 0..SAMPLES {
        let s = state(&mut rng, runtime);
        let (y, y_twin) = (robot.y(&s), twin(runtime, &s));
        let tau = column(&runtime.inverse_dynamics(&s[0], &s[1], &s[2]));
        let checks = [
            ("Y = twin's Y", rel(&y, &y_twin)),
            ("Y π = τ", rel(&(&y * &pi), &tau)),
            ("twin Y π = τ", rel(&(&y_twin * &pi), &tau)),
            ("Y π = generated τ", rel(&(&y * &pi), &column(&robot.inverse_dynamics(&s[0], &s[1], &s[2])))),
        ];
        for (what, e) in checks {
            assert!(e <= 1e-12, "{name} {what}: {e:e} at {}", s[0].transpose());
        }
        let (y_b, mut y_b_twin) = (robot.y_b(&s), DMatrix::zeros(N, R::B));
        base.base_regressor_into(runtime, (&s[0], &s[1], &s[2]), &mut y_b_twin.fixed_rows_mut::<N>(0)).expect("B columns");
        assert!(rel(&y_b, &y_b_twin) <= 1e-12, "{name} Y_b = twin's Y_b");
        let e = rel(&(&y_b * &pi_b), &tau);
        assert!(e <= 1e-12, "{name} Y_b π_b = τ: {e:e}");
        worst_tau = worst_tau.max(e);
        // f32 at the f32-rounded state, against the f64 Y there.
        let s32 = s.map(|x| x.cast::<f32>());
        let y32 = robot.y32(&s32).map(f64::from);
        let e = rel(&y32, &twin(runtime, &s32.map(|x| x.cast::<f64>())));
        assert!(e <= 1e-5, "{name} Y f32: {e:e}");
        worst_y = worst_y.max(e);
        // Random physically valid parameters π′: Y π′ = τ′ of the chain with them.
        if sample % 4 == 0 {
            let other = with_random_links(runtime, &mut rng);
            let pi2 = params(other.standard_parameters().as_flattened());
            let tau2 = column(&other.inverse_dynamics(&s[0], &s[1], &s[2]));
            let e = rel(&(&y * &pi2), &tau2);
            assert!(e <= 1e-12, "{name} Y π′ = τ′: {e:e}");
            let pi2_b = params(&robot.base(pi2.as_slice()));
            assert!(rel(&(&y_b * &pi2_b), &tau2) <= 1e-12, "{name} Y_b π′_b = τ′");
        }
    }
    println!("| {name} | B = {} | Y f32 {worst_y:.1e} | Y_b π_b {worst_tau:.1e} |", R::B);
}

/// B against the rank of the generated Y stacked at 200 random states: singular values
/// above 1e-10 of the largest (of the raw, unscaled W: a check independent of the
/// column-scaled QR that chose the base parameters).
fn base_count_is_the_rank<const N: usize, R: Generated<N>>(name: &str, robot: &R, runtime: &DhChain<f64, N>) {
    let mut rng = SplitMix64::new(53);
    let mut w = DMatrix::zeros(200 * N, 10 * N);
    for k in 0..200 {
        let s = state(&mut rng, runtime);
        w.rows_mut(k * N, N).copy_from(&robot.y(&s));
    }
    let sigma = w.singular_values();
    let rank = sigma.iter().filter(|&&x| x > 1e-10 * sigma.max()).count();
    assert_eq!(R::B, rank, "{name}: B = {} but rank {rank}; σ = {sigma}", R::B);
}

fn both<const N: usize, R: Generated<N> + Dynamics<f64, N>>(name: &str, robot: &R, runtime: &DhChain<f64, N>) {
    regressor_is_the_dynamics(name, robot, runtime);
    base_count_is_the_rank(name, robot, runtime);
}

#[test]
fn generated_regressors_are_the_dynamics() {
    for_each_generated!(both);
}

/// Without inertial data: Y and Y_b still equal the twin's, and give τ′ of any π′.
#[test]
fn a_table_without_inertia_has_a_regressor() {
    let runtime = Bare::chain();
    assert!(!runtime.has_dynamics());
    let mut rng = SplitMix64::new(59);
    let base = runtime.base_parameters();
    assert_eq!(base.count(), Bare::BASE_PARAMETERS);
    base_count_is_the_rank("bare", &Bare, &runtime);
    for _ in 0..SAMPLES {
        let s = state(&mut rng, &runtime);
        let y = Bare.y(&s);
        assert!(rel(&y, &twin(&runtime, &s)) <= 1e-12);
        let other = with_random_links(&runtime, &mut rng);
        let pi = params(other.standard_parameters().as_flattened());
        let tau = column(&other.inverse_dynamics(&s[0], &s[1], &s[2]));
        assert!(rel(&(&y * &pi), &tau) <= 1e-12);
        let pi_b = params(&Bare.base(pi.as_slice()));
        assert!(rel(&(Bare.y_b(&s) * pi_b), &tau) <= 1e-12);
    }
}

/// Y_b is emitted on its own, so that it costs fewer operations than Y: here on the
/// PUMA, its columns are the same nodes.
#[test]
fn the_base_regressor_is_a_choice_of_columns() {
    let s = [SVector::<f64, 6>::repeat(0.3), SVector::repeat(-0.4), SVector::repeat(0.7)];
    let (y, y_b) = (Puma560.y(&s), Puma560.y_b(&s));
    for (b, i) in Puma560::chain().base_parameters().independent().into_iter().enumerate() {
        assert_eq!(y.column(i), y_b.column(b));
    }
}
