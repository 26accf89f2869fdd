//! The expansion-time self-check of the closed-form solver: at pseudo-random
//! configurations q within the joint limits, the target K(q) of the runtime, the solver's DAG
//! evaluated in f64 with the runtime's acceptance: the solutions must be the runtime
//! twin's (`DhChain::ik_all`) one for one within 1e-9. (That q itself is among them is
//! the tests' to prove, on the zoo: on a degenerate table, such as a planar 2R arm with
//! a_2 = 0, a joint is free and 0 is taken for it.)

use denavit_runtime::closed_form::tolerance::{self, on_axis};
use denavit_runtime::closed_form::{turned_into_reach, worth_turning, Acceptance, ClosedFormIkError, IkSolutions};
use denavit_runtime::nalgebra::{Matrix4, SVector, Vector3};
use denavit_runtime::sample::{self, Ranges, SplitMix64};
use denavit_runtime::{with_dof, DhChain, DhTable, JointKind, Kinematics, TableError};

use super::{IkModel, Task};
use crate::error::GenerateError;
use crate::expr::Var;

/// The solver's tolerance in f64, as [`Var::Eps`] is in the emitted code.
fn eps() -> f64 {
    tolerance::subproblem()
}

impl IkModel {
    /// The runtime acceptance of this model's task (the held joint's column out of the
    /// polish for `ik_all_free`).
    #[must_use]
    pub fn acceptance(&self) -> Acceptance<f64> {
        let accept = match self.task {
            Task::Full => Acceptance::full_pose(self.scale),
            Task::Planar { h, rotation, along_h } => Acceptance::planar(&Vector3::from(h), rotation, along_h, self.scale),
        };
        let accept = match self.relative_deviation() {
            Some(d) => accept.calibrated(d),
            None => accept,
        };
        match self.free {
            Some(free) => accept.holding(free),
            None => accept,
        }
    }

    /// The solutions of the generated solver for `target` (with the held joint at
    /// `q_free` for `ik_all_free`; unread otherwise), evaluated in f64 (the emitted
    /// code's arithmetic, with `robot`'s K(q) for the acceptance).
    pub fn solve<K: Kinematics<f64, N>, const N: usize>(&self, robot: &K, target: &Matrix4<f64>, q_free: f64) -> IkSolutions<f64, N> {
        let mut kinds = [JointKind::Revolute; N];
        kinds.iter_mut().zip(&self.kinds).for_each(|(k, &m)| *k = m);
        let mut out = IkSolutions::new(kinds);
        let eps = self.nominal_eps().unwrap_or_else(eps);
        let values = self.dag.values(&|v| match v {
            Var::Target(i) => target[(usize::from(i / 4), usize::from(i % 4))],
            Var::Eps => eps,
            Var::AxisEps => on_axis(eps),
            Var::Free => q_free,
            _ => f64::NAN,
        });
        let accept = self.acceptance();
        for c in &self.candidates {
            if c.valid.iter().all(|v| values[v.index()] >= 0.0) {
                let q = SVector::<f64, N>::from_iterator(c.q.iter().map(|x| values[x.index()]));
                // A calibrated table: refined on the real table (as the runtime).
                if self.deviation.is_some() {
                    accept.push_refined(robot, target, q, &mut out);
                    continue;
                }
                // A pan–pitch–roll candidate: the target itself where it reproduces it,
                // else the target turned into the arm's reach (as the emitted code and
                // the runtime).
                if !accept.push(robot, target, q, &mut out) {
                    if let Some((t, _)) = c.turned.filter(|(_, sin2)| worth_turning(values[sin2.index()])) {
                        let v = |k: usize| Vector3::from_fn(|i, _| values[t[3 * k + i].index()]);
                        accept.push(robot, &turned_into_reach(target, &v(0), &v(1), &v(2)), q, &mut out);
                    }
                }
            }
        }
        out
    }
}

/// At `configs` configurations q within the limits, the generated solutions of K(q)
/// against the runtime's `want(K(q), q_free)`, one for one within `tol(q)`.
fn compare<const N: usize>(
    table: &DhTable,
    model: &IkModel,
    configs: usize,
    want: impl Fn(&DhChain<f64, N>, &Matrix4<f64>, f64) -> Result<IkSolutions<f64, N>, ClosedFormIkError>,
    tol: impl Fn(&DhChain<f64, N>, &SVector<f64, N>) -> f64,
) -> Result<(), GenerateError> {
    let chain = DhChain::<f64, N>::from_table(table).map_err(GenerateError::Table)?;
    let mut rng = SplitMix64::new(0x1c0f_fee);
    let name = model.function().name;
    for _ in 0..configs {
        let q = SVector::<f64, N>::from_column_slice(&sample::configuration(table, &mut rng, Ranges::Limits));
        let q_free = model.free.map_or(f64::NAN, |f| q[f]);
        let target = chain.fk(&q);
        let got = model.solve(&chain, &target, q_free);
        let want = want(&chain, &target, q_free).map_err(|e| GenerateError::SelfCheck(format!("{name}: the runtime twin fails: {e}")))?;
        let tol = tol(&chain, &q);
        let differs = |what: &str| GenerateError::SelfCheck(format!("{name} {what} at q = {:?}: generated {:?}, runtime {:?}", q.as_slice(), &got[..], &want[..]));
        if got.len() != want.len() {
            return Err(differs("finds a different number of solutions"));
        }
        if !want.iter().all(|w| got.iter().any(|g| got.distance(g, w) <= tol)) {
            return Err(differs("differs"));
        }
    }
    Ok(())
}

fn check_n<const N: usize>(table: &DhTable, model: &IkModel, configs: usize) -> Result<(), GenerateError> {
    compare::<N>(table, model, configs, |chain, target, _| chain.ik_all(target), |_, _| 1e-9)
}

/// Checks `model` of `table` at `configs` configurations.
///
/// # Errors
/// [`GenerateError::SelfCheck`] naming the configuration and both solution sets.
pub fn check(table: &DhTable, model: &IkModel, configs: usize) -> Result<(), GenerateError> {
    with_dof!(table.dof(), check_n(table, model, configs), Err(GenerateError::Table(TableError::TooManyJoints)))
}

/// Checks the `ik_all_free` model of the 7-joint `table` against the runtime's
/// `DhChain::ik_all_free` at `configs` configurations, the held angle each one's, within
/// max(1e-9, 1e-14 / σ_min): two solvers that both reproduce the pose to 1e-14 may be
/// 1e-14 / σ_min apart (`DhChain::ik_free_sensitivity`; the iiwa with A1 held and A4
/// near 0 has σ_min ≈ 1e-8, and solutions 1e-8 apart both reproduce the pose to 7e-15).
///
/// # Errors
/// As [`check`].
pub fn check_free(table: &DhTable, model: &IkModel, configs: usize) -> Result<(), GenerateError> {
    let free = model.free.unwrap_or(7);
    let tol = |chain: &DhChain<f64, 7>, q: &SVector<f64, 7>| 1e-9f64.max(1e-14 * chain.ik_free_sensitivity(q, free));
    compare::<7>(table, model, configs, |chain, target, q_free| chain.ik_all_free(target, free, q_free), tol)
}
