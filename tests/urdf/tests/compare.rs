//! The loader's DH tables against the reference evaluator: for the URDFs of
//! `robots/urdf/` at 1000 random q each, for Pinocchio's fixtures, and for random chains,
//! in both conventions. K and J agree to 1e-12 (positions relative to the chain's length
//! scale), D, G and τ to 1e-10 relative to the chain's scales.

mod common;

use common::{jacobian_errors, pose_errors, Fixture, Rng, Robot, Scales, Worst, ROBOTS};
use denavit_runtime::nalgebra::{DMatrix, DVector, SMatrix, SVector};
use denavit_runtime::urdf::{self, UrdfChain};
use denavit_runtime::{with_dof, Convention, DhChain, DhTable, Dynamics, Kinematics, LoadErrors, Loaded, TableWarning, UrdfWarning};
use denavit_urdf_tests::random::{chain, chain_of, ChainSpec, Relation};
use denavit_urdf_tests::reference::{right_angle_offset, Reference};
use proptest::strategy::Strategy;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

/// K and J, relative to the length scale for positions.
const KINEMATICS: f64 = 1e-12;
/// D, G, τ relative to the chain's scales.
const DYNAMICS: f64 = 1e-10;
/// Against Pinocchio's fixtures.
const FIXTURES: f64 = 1e-9;

const CONVENTIONS: [Convention; 2] = [Convention::Standard, Convention::Modified];

fn load(urdf_text: &str, root: Option<&str>, tip: &str, convention: Convention) -> Result<Loaded, LoadErrors> {
    urdf::parse(urdf_text, None, &UrdfChain { root, tip, convention })
}

/// The figures of one comparison, named as the limits below.
const LIMITS: [(&str, f64); 7] = [
    ("K position / L", KINEMATICS),
    ("K rotation", KINEMATICS),
    ("J_v / L", KINEMATICS),
    ("J_ω", KINEMATICS),
    ("D / D scale", DYNAMICS),
    ("G / G scale", DYNAMICS),
    ("τ / τ scale", DYNAMICS),
];

fn svector<const N: usize>(v: &[f64]) -> SVector<f64, N> {
    SVector::from_column_slice(v)
}

fn dyn_matrix<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

fn dyn_vector<const N: usize>(v: &SVector<f64, N>) -> DVector<f64> {
    DVector::from_column_slice(v.as_slice())
}

/// One configuration: q, q̇, q̈.
type Sample = (Vec<f64>, Vec<f64>, Vec<f64>);

/// Compares the table's chain with the reference at each sample; the figures go into
/// `worst`. An error says what is structurally wrong (DoF, dynamics present or not).
fn compare<const N: usize>(table: &DhTable, r: &Reference, samples: &[Sample], worst: &mut Worst) -> Result<(), String> {
    let chain = DhChain::<f64, N>::from_table(table).map_err(|e| format!("from_table: {e:?}"))?;
    let dynamics = r.has_inertial_data();
    if dynamics != chain.has_dynamics() {
        return Err(format!("the URDF has inertial data: {dynamics}; the table's chain has dynamics: {}", chain.has_dynamics()));
    }
    if !dynamics && table.joints.iter().any(|j| j.inertial.is_some()) {
        return Err("a chain without inertial data gave a table with some inertials".to_owned());
    }
    let s = Scales::of(r);
    for (k, (q, qd, qdd)) in samples.iter().enumerate() {
        let what = || format!("sample {k}");
        let qv = svector::<N>(q);
        let (ep, er) = pose_errors(&chain.fk(&qv), &r.fk(q));
        worst.see("K position / L", ep / s.length, what);
        worst.see("K rotation", er, what);
        let (ev, ew) = jacobian_errors(&dyn_matrix(&chain.jacobian(&qv)), &r.jacobian(q));
        worst.see("J_v / L", ev / s.length, what);
        worst.see("J_ω", ew, what);
        if dynamics {
            let d = dyn_matrix(&chain.mass_matrix(&qv)) - r.mass_matrix(q);
            worst.see("D / D scale", d.amax() / s.inertia, what);
            let g = dyn_vector(&chain.gravity(&qv)) - r.gravity(q);
            worst.see("G / G scale", g.amax() / s.gravity, what);
            let tau = dyn_vector(&chain.inverse_dynamics(&qv, &svector(qd), &svector(qdd))) - r.inverse_dynamics(q, qd, qdd);
            worst.see("τ / τ scale", tau.amax() / s.torque(), what);
        }
    }
    Ok(())
}

/// The precision the loader says nearly parallel axes cost, in metres: the largest
/// "exact, but K(q) loses about X m" of its warnings (0 without one). Axes it says it
/// took as parallel get no allowance: at 1e-4 rad and more that moves K(q) by far more.
fn stated_loss(loaded: &Loaded) -> f64 {
    let marker = "K(q) loses about ";
    loaded
        .warnings
        .iter()
        .filter(|w| w.warning == TableWarning::Urdf(UrdfWarning::NearlyParallel))
        .filter_map(|w| {
            let rest = &w.message[w.message.find(marker)? + marker.len()..];
            rest.split(' ').next()?.parse::<f64>().ok()
        })
        .fold(0.0, f64::max)
}

/// The factor on the limits that a loss of `loss` metres allows on a chain of length
/// scale `length`: 10 × the loss, relative, where that exceeds the limit.
fn allowance(loss: f64, length: f64) -> f64 {
    (10.0 * loss / length / KINEMATICS).max(1.0)
}

/// Whether every figure is within its limit; else the first that is not.
fn within_limits(worst: &Worst) -> Result<(), String> {
    for (name, limit) in LIMITS {
        let e = worst.get(name);
        if e > limit || e.is_nan() {
            return Err(format!("{name}: {e:e} > {limit:e}"));
        }
    }
    Ok(())
}

fn samples(r: &Reference, rng: &mut Rng, count: usize) -> Vec<Sample> {
    let n = r.dof();
    (0..count).map(|_| (rng.q(&r.motions()), rng.vector(n, 1.0), rng.vector(n, 1.0))).collect()
}

fn compare_table(table: &DhTable, r: &Reference, samples: &[Sample], worst: &mut Worst) -> Result<(), String> {
    if table.dof() != r.dof() {
        return Err(format!("the table has {} joints, the chain {}", table.dof(), r.dof()));
    }
    with_dof!(table.dof(), compare(table, r, samples, worst), Err(format!("{} joints", table.dof())))
}

fn robot_table(robot: &Robot, convention: Convention) -> DhTable {
    let loaded = load(&robot.text(), Some(robot.root), robot.tip, convention)
        .unwrap_or_else(|e| panic!("{}: the loader fails: {e}", robot.name));
    assert_eq!(loaded.table.convention, convention, "{}", robot.name);
    let names: Vec<&str> = loaded.table.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, robot.joints, "{}: the rows are the chain's movable joints, in order", robot.name);
    loaded.table
}

/// The loader reads `rpy` angles within this of a multiple of π/2 as that multiple.
const RIGHT_ANGLE: f64 = 1e-9;

/// Whether the loader said it read some `rpy` angle as a multiple of π/2.
fn read_right_angles(loaded: &Loaded) -> bool {
    loaded.warnings.iter().any(|w| w.message.contains("multiple of π/2"))
}

/// Every figure within `scale` times its limit.
fn within_scaled_limits(worst: &Worst, scale: f64) -> Result<(), String> {
    for (name, limit) in LIMITS {
        let e = worst.get(name);
        if e > limit * scale || e.is_nan() {
            return Err(format!("{name}: {e:e} > {:e}", limit * scale));
        }
    }
    Ok(())
}

/// Each repo URDF at 1000 q, both conventions: against the URDF as the loader reads it
/// (angles within 1e-9 of a multiple of π/2 taken as that multiple) to 1e-12, and
/// against the URDF as written to 1e-12 where no angle was so read, else within the
/// size of that reading (10⁴ × the largest such offset, relative).
#[test]
fn repo_urdfs_agree_with_the_reference() {
    for robot in &ROBOTS {
        let text = robot.text();
        let offset = right_angle_offset(&text, RIGHT_ANGLE).expect("urdf-rs reads it");
        let literal = robot.reference();
        let as_read = Reference::from_urdf_str_with(&text, Some(robot.root), robot.tip, RIGHT_ANGLE).expect("the reference");
        let mut rng = Rng::new(20_261_225);
        let samples = samples(&literal, &mut rng, 1000);
        for convention in CONVENTIONS {
            let loaded = load(&text, Some(robot.root), robot.tip, convention).expect("the loader");
            assert_eq!(read_right_angles(&loaded), offset > 0.0, "{}: the loader's right-angle warning", robot.name);
            let table = robot_table(robot, convention);
            let title = format!("{} ({convention:?}), 1000 q", robot.name);
            let mut worst = Worst::default();
            compare_table(&table, &as_read, &samples, &mut worst).unwrap_or_else(|e| panic!("{title}: {e}"));
            worst.print(&format!("{title}, table vs reference (rpy read as the loader does)"));
            within_limits(&worst).unwrap_or_else(|e| panic!("{title}: {e}"));
            let mut worst = Worst::default();
            compare_table(&table, &literal, &samples, &mut worst).unwrap_or_else(|e| panic!("{title}: {e}"));
            worst.print(&format!("{title}, table vs reference (rpy as written; largest right-angle offset {offset:.1e})"));
            within_scaled_limits(&worst, (1e4 * offset / KINEMATICS).max(1.0)).unwrap_or_else(|e| panic!("{title}, as written: {e}"));
        }
    }
}

#[test]
fn the_path_and_str_entry_points_give_the_standard_table() {
    for robot in &ROBOTS {
        let from_str = DhTable::from_urdf_str(&robot.text(), Some(robot.root), robot.tip).expect("from_urdf_str");
        let from_path = DhTable::from_urdf_path(robot.path(), Some(robot.root), robot.tip).expect("from_urdf_path");
        let read = urdf::read(&robot.path(), &UrdfChain { root: Some(robot.root), tip: robot.tip, convention: Convention::Standard })
            .expect("urdf::read");
        assert_eq!(from_str.convention, Convention::Standard);
        assert_eq!(from_str.dof(), robot.joints.len(), "{}", robot.name);
        // The same model; `source` names the file where there is one.
        assert!(from_str.same_model(&from_path), "{}: from_urdf_path", robot.name);
        assert!(from_str.same_model(&read.table), "{}: urdf::read", robot.name);
        assert_eq!(from_str, robot_table(robot, Convention::Standard), "{}: urdf::parse", robot.name);
    }
}

/// The table's chain against Pinocchio's values, in both conventions.
#[test]
fn tables_agree_with_pinocchio() {
    for robot in &ROBOTS {
        let fixture = Fixture::of(robot).expect("a fixture");
        assert_eq!(fixture.states.len(), 20);
        for convention in CONVENTIONS {
            let table = robot_table(robot, convention);
            let mut worst = Worst::default();
            with_dof!(table.dof(), against_fixture(&table, &fixture, &mut worst), panic!("DoF"));
            worst.print(&format!("{} ({convention:?}), table vs Pinocchio, 20 states", robot.name));
            for name in ["K position", "K rotation", "J_v", "J_ω", "D", "G", "τ", "nle"] {
                let e = worst.get(name);
                assert!(e < FIXTURES, "{} ({convention:?}): {name} {e:e}", robot.name);
            }
        }
    }
}

/// Absolute errors against a fixture: m, 1, kg·m², N·m (values of order 1–10).
fn against_fixture<const N: usize>(table: &DhTable, fixture: &Fixture, worst: &mut Worst) {
    let chain = DhChain::<f64, N>::from_table(table).expect("a chain");
    assert!(chain.has_dynamics());
    for (k, st) in fixture.states.iter().enumerate() {
        let what = || format!("state {k}");
        let q = svector::<N>(&st.q);
        let (ep, er) = pose_errors(&chain.fk(&q), &st.tip_pose);
        worst.see("K position", ep, what);
        worst.see("K rotation", er, what);
        let (ev, ew) = jacobian_errors(&dyn_matrix(&chain.jacobian(&q)), &st.jacobian);
        worst.see("J_v", ev, what);
        worst.see("J_ω", ew, what);
        worst.see("D", (dyn_matrix(&chain.mass_matrix(&q)) - &st.mass_matrix).amax(), what);
        worst.see("G", (dyn_vector(&chain.gravity(&q)) - &st.gravity_torque).amax(), what);
        let tau = chain.inverse_dynamics(&q, &svector(&st.qd), &svector(&st.qdd));
        worst.see("τ", (dyn_vector(&tau) - &st.tau).amax(), what);
        let nle = chain.inverse_dynamics(&q, &svector(&st.qd), &SVector::zeros());
        worst.see("nle", (dyn_vector(&nle) - &st.nle).amax(), what);
    }
}

/// Compares one random chain in both conventions at 12 samples.
fn check_random(spec: &ChainSpec, worst: &mut Worst) -> Result<(), TestCaseError> {
    let built = spec.build();
    let fail = |e: String| TestCaseError::fail(format!("{e}\n{}", built.urdf));
    let r = Reference::from_urdf_str(&built.urdf, built.root.as_deref(), &built.tip).map_err(|e| fail(format!("{e:?}")))?;
    let mut rng = Rng::new(built.urdf.len() as u64);
    let samples = samples(&r, &mut rng, 12);
    for convention in CONVENTIONS {
        let loaded = load(&built.urdf, built.root.as_deref(), &built.tip, convention).map_err(|e| fail(format!("{convention:?}: {e}")))?;
        if built.has_branch && loaded.warnings.is_empty() {
            return Err(fail(format!("{convention:?}: a movable joint off the chain is held at 0 without a warning")));
        }
        let mut local = Worst::default();
        compare_table(&loaded.table, &r, &samples, &mut local).map_err(|e| fail(format!("{convention:?}: {e}")))?;
        let scale = allowance(stated_loss(&loaded), r.length_scale());
        within_scaled_limits(&local, scale).map_err(|e| fail(format!("{convention:?} (limits × {scale:.0}): {e}")))?;
        worst.merge(local);
    }
    Ok(())
}

fn run_random(strategy: impl Strategy<Value = ChainSpec>, cases: u32, title: &str) {
    let mut runner = TestRunner::new(Config { cases, failure_persistence: None, max_shrink_iters: 4096, ..Config::default() });
    let worst = std::cell::RefCell::new(Worst::default());
    let seen = std::cell::Cell::new(0u32);
    let result = runner.run(&strategy, |spec| {
        check_random(&spec, &mut worst.borrow_mut())?;
        seen.set(seen.get() + 1);
        Ok(())
    });
    worst.borrow().print(title);
    result.unwrap();
    assert!(seen.get() >= cases, "{title}: every case ran");
}

#[test]
fn random_chains_agree_with_the_reference() {
    run_random(chain(), 96, "random chains (1–7 joints, both conventions, 12 q each)");
}

/// Each special relation alone, on every joint of 2–4-joint chains.
#[test]
fn each_special_case_agrees_with_the_reference() {
    for relation in Relation::SPECIAL {
        let only = chain_of(2..=4).prop_map(move |mut spec| {
            for step in &mut spec.steps {
                step.relation = relation;
            }
            spec
        });
        run_random(only, 24, &format!("every axis {relation:?} to the previous one"));
    }
}

/// Loads a URDF in both conventions and compares it with the reference at 100 q; a
/// failure names what each convention got wrong.
fn assert_agrees(urdf_text: &str, tip: &str) {
    let r = Reference::from_urdf_str(urdf_text, None, tip).expect("the reference reads it");
    let mut rng = Rng::new(1);
    let samples = samples(&r, &mut rng, 100);
    let check = |convention: Convention| -> Result<(), String> {
        let loaded = load(urdf_text, None, tip, convention).map_err(|e| format!("the loader fails: {}", e.to_string().replace('\n', "; ")))?;
        let mut worst = Worst::default();
        compare_table(&loaded.table, &r, &samples, &mut worst)?;
        let scale = allowance(stated_loss(&loaded), r.length_scale());
        within_scaled_limits(&worst, scale).map_err(|e| format!("(limits × {scale:.0}) {e}"))
    };
    let failures: Vec<String> =
        CONVENTIONS.iter().filter_map(|&c| check(c).err().map(|e| format!("{c:?}: {e}"))).collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Two joints: `j1` continuous about z at the root, `j2` with `origin` and `axis`.
fn two_joints(j2_kind: &str, origin: &str, axis: &str) -> String {
    format!(
        r#"<robot name="two">
  <link name="base"/> <link name="l1"/> <link name="l2"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="{j2_kind}"><origin xyz="{origin}"/><parent link="l1"/><child link="l2"/><axis xyz="{axis}"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
</robot>"#
    )
}

/// A prismatic joint 1e-4 rad from the root's z, then a revolute joint about z on its
/// line (found by the random chains: K(q) off by 2e-4 of the arm in the standard
/// convention, by the whole arm in the modified one, with no warning).
#[test]
fn prismatic_then_nearly_parallel_revolute() {
    let text = r#"<robot name="slide and turn">
  <link name="base"/> <link name="l1"/> <link name="l2"/>
  <joint name="j1" type="prismatic"><parent link="base"/><child link="l1"/><axis xyz="0.0001 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><origin xyz="0 0 -0.5"/><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/></joint>
</robot>"#;
    assert_agrees(text, "l2");
}

/// Revolute axes 1e-4 rad from parallel, skew (found by the random chains): the loader
/// warns that the exact table "loses about 3e-11 m"; the standard convention's table
/// lost 3e-10 m while its x was the feet's gap, rounding noise not normal to the second
/// axis (now ±(A × B) / sine).
#[test]
fn nearly_parallel_skew_axes_within_the_stated_precision() {
    let text = r#"<robot name="calibrated">
  <link name="base"/> <link name="l1"/> <link name="l2"/>
  <joint name="j1" type="continuous"><origin rpy="0 -0.7267045229368582 0.429196362273341"/>
    <parent link="base"/><child link="l1"/><axis xyz="0.6645821414504046 0.0005026717600389362 0.7472150457440588"/></joint>
  <joint name="j2" type="continuous"><origin xyz="-0.1360202323072283 0 -0.4245444535489655"/>
    <parent link="l1"/><child link="l2"/><axis xyz="0.6646568596488518 0.0005026270492986103 0.7471485838089875"/></joint>
</robot>"#;
    assert_agrees(text, "l2");
}

/// Axes 5.8e-4 rad apart, then parallel and coincident ones out along their far normal
/// (772 m), then a prismatic joint 1e-4 rad from the last (found by the random chains at
/// 2000 cases): x of the last row was the feet's gap, rounding noise amplified by
/// 1 / sine and not normal to the prismatic axis, so the row's twist was 2.5e-7 rad off
/// (K(q) 1.3e-6 off); x is now ±(A × B) / sine.
#[test]
fn far_normal_then_nearly_parallel_prismatic() {
    let text = r#"<robot name="random">
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="l5"/>
  <joint name="j1" type="revolute">
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 1.5707963267948966"/>
    <parent link="base"/>
    <child link="l1"/>
    <axis xyz="0.0890292324755151 0 -0.8361892481444679"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <origin xyz="0.4493462185439784 0 0" rpy="-1.7040808750332814 -2.588746170252938 -2.233283260563471"/>
    <parent link="l1"/>
    <child link="l2"/>
    <axis xyz="-0.4664082408175079 -0.8839222528755712 -0.03383494892699107"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <joint name="j3" type="revolute">
    <origin xyz="0 0 0" rpy="-1.6193537781335834 0 -1.2287668584258316"/>
    <parent link="l2"/>
    <child link="l3"/>
    <axis xyz="0.6762886906090072 0.06951247718063087 -0.7333495908982064"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <joint name="j4" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 -1.5707963267948966"/>
    <parent link="l3"/>
    <child link="l4"/>
    <axis xyz="-0.06951247718063083 0.6762886906090072 -0.7333495908982064"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <joint name="j5" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l4"/>
    <child link="l5"/>
    <axis xyz="-0.06950609505722187 0.6763623508960269 -0.7332822601429112"/>
    <limit lower="-0.5" upper="0.5" effort="100" velocity="1"/>
  </joint>
</robot>"#;
    assert_agrees(text, "l5");
}

/// A prismatic last joint 0.1 rad from the previous axis, in a plane with it (found by
/// the random chains: every row came out NaN).
#[test]
fn last_prismatic_nearly_parallel_in_plane() {
    assert_agrees(&two_joints("prismatic", "0.3 0 0", "0.1 0 1"), "l2");
}

/// Revolute axes 1e-4 rad from parallel, in one plane (they meet 1000 m away; found by
/// the random chains: every row came out NaN).
#[test]
fn nearly_parallel_revolute_axes_in_plane() {
    assert_agrees(&two_joints("revolute", "0.1 0 0", "0.0001 0 1"), "l2");
}

/// A prismatic joint along z, then a revolute joint turned by a full-precision π/2 so
/// that its axis is z to rounding (cos(π/2) = 6e-17; found by the random chains: every
/// row came out NaN; with the axis written `0 0 1` it loads).
#[test]
fn prismatic_then_revolute_parallel_to_rounding() {
    let text = r#"<robot name="gantry">
  <link name="base"/> <link name="l1"/> <link name="l2"/>
  <joint name="j1" type="prismatic"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><origin xyz="0 0 0.5" rpy="0 1.5707963267948966 0"/>
    <parent link="l1"/><child link="l2"/><axis xyz="-1 0 0"/></joint>
</robot>"#;
    assert_agrees(text, "l2");
}

/// Revolute, prismatic (its direction through the first axis), revolute, no special
/// geometry and no warning (found by the random chains: K's rotation off by 2.5e-12;
/// the loader's own `parse_checked` reports 3.1e-12 standard, 5.1e-12 modified; with
/// the numbers rounded to two digits it is within 1e-14).
#[test]
fn revolute_prismatic_revolute_within_rounding() {
    let text = r#"<robot name="rpr">
  <link name="base"/> <link name="l1"/> <link name="l2"/> <link name="l3"/>
  <joint name="j1" type="continuous"><origin xyz="0 0 -0.46406108322060896"/><parent link="base"/><child link="l1"/>
    <axis xyz="-0.007996799922058501 -0.7249044952702725 -0.6984187432882841"/></joint>
  <joint name="j2" type="prismatic">
    <origin xyz="0.0032586163103386903 0.2953913608879541 0.2845986807857519" rpy="2.3829788453202503 -2.6950369900682807 2.028315351210042"/>
    <parent link="l1"/><child link="l2"/><axis xyz="-0.5129656658846662 0.49911163334734165 0.5865962080728442"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="j3" type="continuous"><origin xyz="0 0 -0.46812585976251864"/><parent link="l2"/><child link="l3"/><axis xyz="1 0 0"/></joint>
</robot>"#;
    assert_agrees(text, "l3");
}
