//! Calibrated robots (tests/tables/*_calibrated.toml, written by tests/tables/calibrate.py:
//! the PUMA 560, the UR5 and the SO-100 with every θ, α moved by up to 1e-3 rad and every
//! a, d by up to 0.5 mm): `#[robot]` generates their closed form through the nominal
//! table, each candidate refined on the real table, and it equals the runtime twin's
//! `ik_all`, one for one: within 1e-9 in f64 (every solution reproducing the pose to
//! 1e-10 of the arm's size), and in f32 within the f32 tolerance below. The SO-100 also
//! at poses whose reach point is within 10 mm of axis 1, where the real arm's pan turns
//! far from the nominal's.

mod common;

use common::config;
use denavit::closed_form::ClosedFormIk;
use denavit::nalgebra::{Matrix4, SVector};
use denavit::{DhChain, Kinematics, SplitMix64};

#[denavit::robot(file = "tests/tables/puma560_calibrated.toml")]
struct Puma560Calibrated;
#[denavit::robot(file = "tests/tables/ur5_calibrated.toml")]
struct Ur5Calibrated;
#[denavit::robot(file = "tests/tables/so100_calibrated.toml")]
struct So100Calibrated;

/// The largest difference of the poses, translations relative to `size`.
fn pose_error(a: &Matrix4<f64>, b: &Matrix4<f64>, size: f64) -> f64 {
    let rotation = (a.fixed_view::<3, 3>(0, 0) - b.fixed_view::<3, 3>(0, 0)).amax();
    rotation.max((a.fixed_view::<3, 1>(0, 3) - b.fixed_view::<3, 1>(0, 3)).amax() / size)
}

/// Generated against runtime at 1000 poses in f64: the same solutions within 1e-9, each
/// on the pose to 1e-10; how often q itself was among them.
fn f64_twins<R: ClosedFormIk<f64, N>, const N: usize>(name: &str, robot: &R, chain: &DhChain<f64, N>) {
    let mut rng = SplitMix64::new(0xca1b);
    let poses: Vec<SVector<f64, N>> = (0..1000).map(|_| config(&mut rng, chain)).collect();
    let found = f64_twins_at(name, robot, chain, &poses);
    println!("{name}: q among the solutions at {found} of 1000 poses");
}

/// [`f64_twins`] at the configurations `poses`: how often q itself was among the
/// solutions.
fn f64_twins_at<R: ClosedFormIk<f64, N>, const N: usize>(name: &str, robot: &R, chain: &DhChain<f64, N>, poses: &[SVector<f64, N>]) -> usize {
    assert!(chain.ik_deviation().unwrap().is_some(), "{name} is not calibrated");
    let mut found = 0;
    for q in poses {
        let target = chain.fk(q);
        let (got, want) = (robot.ik_all(&target), chain.ik_all(&target).unwrap());
        assert_eq!(got.len(), want.len(), "{name} at {q:?}: generated {:?}, runtime {:?}", &got[..], &want[..]);
        assert!(want.iter().all(|w| got.iter().any(|g| got.distance(g, w) <= 1e-9)), "{name} at {q:?}: {:?} vs {:?}", &got[..], &want[..]);
        for g in got.iter() {
            let e = pose_error(&chain.fk(g), &target, 1.0);
            assert!(e <= 1e-10, "{name}: {g:?} misses the pose by {e:e}");
        }
        found += usize::from(got.iter().any(|g| got.distance(g, q) <= 1e-9));
    }
    found
}

/// In f32 at 300 poses: the generated and the runtime solution sets have the same size
/// and lie within 1e-2 of each other one for one (f32 Newton from the same candidates
/// stops within ~1e-5 of the pose; near a singularity that is up to ~1e-3 in q), each
/// reproducing the pose to 1e-4.
fn f32_twins<R: ClosedFormIk<f32, N> + TableOf, const N: usize>(name: &str, robot: &R, chain: &DhChain<f32, N>) {
    let chain64 = DhChain::<f64, N>::from_table(&R::table_of()).unwrap();
    let mut rng = SplitMix64::new(0xca1f);
    let mut differ = 0;
    for _ in 0..300 {
        let q: SVector<f32, N> = config(&mut rng, &chain64).cast();
        let target = chain.fk(&q);
        let (got, want) = (robot.ik_all(&target), chain.ik_all(&target).unwrap());
        let same = got.len() == want.len() && want.iter().all(|w| got.iter().any(|g| got.distance(g, w) <= 1e-2));
        differ += usize::from(!same);
        for g in got.iter() {
            let e = pose_error(&chain64.fk(&g.cast()), &target.cast(), 1.0);
            assert!(e <= 1e-4, "{name} f32: {g:?} misses the pose by {e:e}");
        }
    }
    println!("{name} f32: the solution sets differ at {differ} of 300 poses");
    assert!(differ <= 3, "{name} f32: the solution sets differ at {differ} of 300 poses");
}

trait TableOf {
    fn table_of() -> denavit::DhTable;
}
impl TableOf for Puma560Calibrated {
    fn table_of() -> denavit::DhTable {
        Self::table()
    }
}
impl TableOf for Ur5Calibrated {
    fn table_of() -> denavit::DhTable {
        Self::table()
    }
}
impl TableOf for So100Calibrated {
    fn table_of() -> denavit::DhTable {
        Self::table()
    }
}

/// The distance of the SO-100's reach point (the foot of the tool point on the roll axis
/// 5, z of frame 4) from the pan axis 1 (through the centre of the circle that frame 1's
/// origin turns on, along the base's z).
fn reach_from_axis_1(chain: &DhChain<f64, 5>, q: &SVector<f64, 5>) -> f64 {
    let origin = |f: &Matrix4<f64>| f.fixed_view::<3, 1>(0, 3).into_owned();
    let at = |q1: f64| origin(&chain.frames(&SVector::<f64, 5>::from_fn(|i, _| if i == 0 { q1 } else { 0.0 }))[0]);
    let (a, b, c) = (at(0.0), at(std::f64::consts::PI), at(std::f64::consts::FRAC_PI_2));
    let centre = (a + b) / 2.0;
    let axis_1 = (a - centre).cross(&(c - centre)).normalize();
    let frames = chain.frames(q);
    let (o4, z5) = (origin(&frames[3]), frames[3].fixed_view::<3, 1>(0, 2).into_owned());
    let p = origin(&chain.fk(q));
    let reach = o4 + z5 * z5.dot(&(p - o4));
    let from = reach - centre;
    (from - axis_1 * axis_1.dot(&from)).norm()
}

#[test]
fn generated_calibrated_ik_all_equals_the_runtime_twin_in_f64() {
    f64_twins("puma560 calibrated", &Puma560Calibrated, &Puma560Calibrated::chain());
    f64_twins("ur5 calibrated", &Ur5Calibrated, &Ur5Calibrated::chain());
    f64_twins("so100 calibrated", &So100Calibrated, &So100Calibrated::chain());
}

/// The SO-100 at 20 poses whose reach point is within 10 mm of axis 1: generated equals
/// runtime, and q is among the solutions at every one (the pans there come from the
/// position and from the roll axis both).
#[test]
fn generated_calibrated_so100_near_axis_1_equals_the_runtime_twin_and_finds_q() {
    let chain = So100Calibrated::chain();
    let mut rng = SplitMix64::new(0xa815);
    let poses: Vec<SVector<f64, 5>> = (0..1_000_000).map(|_| config(&mut rng, &chain)).filter(|q| reach_from_axis_1(&chain, q) < 0.01).take(20).collect();
    assert_eq!(poses.len(), 20);
    let found = f64_twins_at("so100 calibrated near axis 1", &So100Calibrated, &chain, &poses);
    assert_eq!(found, 20, "q among the solutions at {found} of 20 poses near axis 1");
}

#[test]
fn generated_calibrated_ik_all_equals_the_runtime_twin_in_f32() {
    f32_twins("puma560 calibrated", &Puma560Calibrated, &DhChain::<f32, 6>::from_table(&Puma560Calibrated::table()).unwrap());
    f32_twins("ur5 calibrated", &Ur5Calibrated, &DhChain::<f32, 6>::from_table(&Ur5Calibrated::table()).unwrap());
    f32_twins("so100 calibrated", &So100Calibrated, &DhChain::<f32, 5>::from_table(&So100Calibrated::table()).unwrap());
}
