//! Inverse kinematics over random reachable poses: per robot, 1024 targets K(q) for q
//! the robot's cycle of configurations within its limits (`support/cycle.rs`), each
//! solver timed as `ik_pose/<solver>` in the robot's group, cycled over the targets, so
//! the time is per pose:
//!
//! - `generated`: the `#[robot]`-generated `ClosedFormIk::ik_all`, every solution
//!   within the limits (the same set as `closed_form`);
//! - `generated_nearest`: its `ik_nearest` to q + 10⁻³ (each joint), the solution at the
//!   turn nearest that reference (the "solutions" printed: 1 where one is found);
//! - `closed_form`: the runtime's `DhChain::ik_all`, every solution within the limits;
//! - `numeric`: the runtime's `Kinematics::ik` (default options, no restarts) from a
//!   fixed home, one solution or none;
//! - for the KUKA iiwa (7 joints), A3 held at its value in q: `generated_free`, the
//!   `#[robot(…, ik_free = "A3")]`-generated `ClosedFormIkFree::ik_all_free`, and
//!   `closed_form_free`, the runtime's `DhChain::ik_all_free` (the same set);
//! - `rs_opw`: the peer `rs-opw-kinematics` (`OPWKinematics::inverse`, every solution in
//!   (−π, π], no limits), given the target as the `Isometry3` it takes, for the PUMA 560
//!   in the OPW parameters of its table (`support/opw.rs`) and for the ABB IRB 2400/10
//!   in the crate's own parameters, whose table is built from them.
//!
//! Each solver's mean number of solutions per pose is printed before it is timed. A
//! solver is one `time_solver` line: a closure from the target to its number of
//! solutions.
//!
//!     cargo bench -p denavit-benches --bench ik -- --warm-up-time 1 --measurement-time 3

// `criterion_group!` emits an undocumented `pub fn`.
#![allow(missing_docs)]

#[allow(dead_code)] // `uniform_vectors`: IK takes only a target
#[path = "support/cycle.rs"]
mod cycle;
#[allow(dead_code)] // `convert`: for the tests
#[path = "support/opw.rs"]
mod opw;

use criterion::measurement::WallTime;
use criterion::{criterion_group, criterion_main, BenchmarkGroup, BenchmarkId, Criterion};
use cycle::{bench_cycled, CYCLE, SEED};
use denavit::nalgebra::{Isometry3, Matrix4, SVector};
use denavit::closed_form::{ClosedFormIk, ClosedFormIkFree};
use denavit::{robot, DhChain, DhTable, IkOptions, Kinematics};
use rs_opw_kinematics::kinematic_traits::Kinematics as _;
use rs_opw_kinematics::kinematics_impl::OPWKinematics;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;

#[robot(file = "../robots/puma560.toml", ik = "closed_form")]
struct Puma560;
#[robot(file = "../robots/ur5.toml", ik = "closed_form")]
struct Ur5;
#[robot(file = "../robots/scara.toml", ik = "closed_form")]
struct Scara;
#[robot(file = "../robots/so100.toml", ik = "closed_form")]
struct So100;
#[robot(file = "../robots/iiwa7.toml", ik_free = "A3")]
struct IiwaA3;
#[robot(file = "../tests/tables/puma560_calibrated.toml", ik = "closed_form")]
struct Puma560Calibrated;
#[robot(file = "../tests/tables/ur5_calibrated.toml", ik = "closed_form")]
struct Ur5Calibrated;

/// The seed of the numeric IK's home, a configuration within the limits.
const HOME_SEED: u64 = SEED + 4;

/// A robot and its targets, as K(q) and as the same pose in an `Isometry3`.
struct Arm<const N: usize> {
    name: &'static str,
    table: DhTable,
    chain: DhChain<f64, N>,
    targets: Vec<Matrix4<f64>>,
    isometries: Vec<Isometry3<f64>>,
    qs: Vec<SVector<f64, N>>,
}

impl<const N: usize> Arm<N> {
    fn new(name: &'static str, table: DhTable) -> Self {
        let chain = DhChain::from_table(&table).unwrap_or_else(|e| panic!("{name}: {e}"));
        let qs = cycle::configurations::<N>(&table, CYCLE, SEED);
        let targets = qs.iter().map(|q| chain.fk(q)).collect();
        let isometries = qs.iter().map(|q| chain.fk_isometry(q)).collect();
        Self { name, table, chain, targets, isometries, qs }
    }

    fn from_file(name: &'static str) -> Self {
        Self::from_path(name, &format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR")))
    }

    /// A calibrated table of tests/tables/ (a near-family table: the nominal's closed
    /// form, each candidate refined by Newton on the table).
    fn calibrated(name: &'static str) -> Self {
        Self::from_path(name, &format!("{}/../tests/tables/{name}.toml", env!("CARGO_MANIFEST_DIR")))
    }

    fn from_path(name: &'static str, path: &str) -> Self {
        Self::new(name, DhTable::from_path(&path).unwrap_or_else(|e| panic!("{path}: {e}")))
    }

    /// Times the generated solver of `robot` (this arm's table) in `group`.
    fn time_generated<R: ClosedFormIk<f64, N>>(&self, group: &mut BenchmarkGroup<'_, WallTime>, robot: &R) {
        time_solver(group, self.name, "generated", &self.targets, |t| robot.ik_all(t).len());
        // The nearest solution to the configuration itself, 1e-3 rad off: ik_all, each
        // solution's turn nearest q_ref within the limits, the least distance.
        let near: Vec<(Matrix4<f64>, SVector<f64, N>)> = self.targets.iter().zip(&self.qs).map(|(t, q)| (*t, q.add_scalar(1e-3))).collect();
        time_solver(group, self.name, "generated_nearest", &near, |(t, q_ref)| usize::from(robot.ik_nearest(t, q_ref).is_some()));
    }

    /// Times the runtime's two solvers, `closed_form` and `numeric`, in `group`.
    fn time_runtime(&self, group: &mut BenchmarkGroup<'_, WallTime>) {
        let chain = &self.chain;
        time_solver(group, self.name, "closed_form", &self.targets, |t| chain.ik_all(t).map_or(0, |s| s.len()));
        let home: SVector<f64, N> = cycle::configurations(&self.table, 1, HOME_SEED)[0];
        let options = IkOptions::default();
        time_solver(group, self.name, "numeric", &self.targets, |t| usize::from(chain.ik(t, &home, &options).is_ok()));
    }
}

impl Arm<7> {
    /// Times the generated and the runtime solver with joint `R::FREE` held at its value
    /// in each configuration.
    fn time_free<R: ClosedFormIkFree<f64, 7>>(&self, group: &mut BenchmarkGroup<'_, WallTime>, robot: &R) {
        let free = R::FREE;
        let poses: Vec<(Matrix4<f64>, f64)> = self.targets.iter().zip(&self.qs).map(|(t, q)| (*t, q[free])).collect();
        time_solver(group, self.name, "generated_free", &poses, |(t, q)| robot.ik_all_free(t, *q).len());
        let chain = &self.chain;
        time_solver(group, self.name, "closed_form_free", &poses, |(t, q)| chain.ik_all_free(t, free, *q).map_or(0, |s| s.len()));
    }
}

/// Prints the mean number of solutions per pose that `solve` finds over `poses`, then
/// times it as `ik_pose/<solver>` in `group` (of robot `robot`), cycled over `poses`.
fn time_solver<P>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    robot: &str,
    solver: &str,
    poses: &[P],
    solve: impl Fn(&P) -> usize,
) {
    let mean = poses.iter().map(&solve).sum::<usize>() as f64 / poses.len() as f64;
    eprintln!("{robot} ik_pose/{solver}: {mean:.3} solutions per pose over {} poses", poses.len());
    bench_cycled(group, BenchmarkId::new("ik_pose", solver), poses, solve);
}

/// Times rs-opw-kinematics with `parameters` on the poses of `arm`.
fn time_opw<const N: usize>(group: &mut BenchmarkGroup<'_, WallTime>, arm: &Arm<N>, parameters: Parameters) {
    let peer = OPWKinematics::new(parameters);
    time_solver(group, arm.name, "rs_opw", &arm.isometries, |p| peer.inverse(p).len());
}

fn robots(c: &mut Criterion) {
    let puma = Arm::<6>::from_file("puma560");
    let mut group = c.benchmark_group(puma.name);
    puma.time_generated(&mut group, &Puma560);
    puma.time_runtime(&mut group);
    time_opw(&mut group, &puma, opw::opw_parameters(&puma.table).unwrap_or_else(|e| panic!("{e}")));
    group.finish();

    let irb = Arm::<6>::new("irb2400", opw::puma_layout_table("ABB IRB 2400/10", &Parameters::irb2400_10()));
    let mut group = c.benchmark_group(irb.name);
    irb.time_runtime(&mut group);
    time_opw(&mut group, &irb, Parameters::irb2400_10());
    group.finish();

    let ur5 = Arm::<6>::from_file("ur5");
    let mut group = c.benchmark_group(ur5.name);
    ur5.time_generated(&mut group, &Ur5);
    ur5.time_runtime(&mut group);
    group.finish();

    let scara = Arm::<4>::from_file("scara");
    let mut group = c.benchmark_group(scara.name);
    scara.time_generated(&mut group, &Scara);
    scara.time_runtime(&mut group);
    group.finish();

    let so100 = Arm::<5>::from_file("so100");
    let mut group = c.benchmark_group(so100.name);
    so100.time_generated(&mut group, &So100);
    so100.time_runtime(&mut group);
    group.finish();

    for (arm, robot) in [(Arm::<6>::calibrated("puma560_calibrated"), &Puma560Calibrated as &dyn ClosedFormIk<f64, 6>), (Arm::<6>::calibrated("ur5_calibrated"), &Ur5Calibrated)] {
        let mut group = c.benchmark_group(arm.name);
        time_solver(&mut group, arm.name, "generated", &arm.targets, |t| robot.ik_all(t).len());
        arm.time_runtime(&mut group);
        group.finish();
    }

    let iiwa = Arm::<7>::from_file("iiwa7");
    let mut group = c.benchmark_group(iiwa.name);
    iiwa.time_free(&mut group, &IiwaA3);
    group.finish();
}

criterion_group!(benches, robots);
criterion_main!(benches);
