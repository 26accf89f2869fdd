//! The self-check: the models' DAGs evaluated in f64 against the generic runtime
//! `DhChain::<f64, N>` at deterministic pseudo-random configurations, entry by entry
//! against the size of the whole result: |generated − runtime| ≤ tol · (1 + max |runtime|)
//! (a small entry that is a difference of large terms carries their rounding), and for
//! forward dynamics, a solve with D(q), times the condition number κ(D) = σ_max / σ_min:
//! two correct evaluations of D⁻¹ b differ by up to κ ε relative, so a valid table with a
//! badly conditioned D (a long arm with light links) still compiles.

use std::fmt;

use denavit_runtime::nalgebra::{DMatrix, SVector};
use denavit_runtime::sample;
use denavit_runtime::{with_dof, DhChain, DhTable, Dynamics, DynamicsDerivatives, Kinematics, TableError};

use denavit_runtime::closed_form::ClosedFormIkError;

use crate::dynamics::{self, DynamicsModel, RegressorModel};
use crate::ik::{self, IkModel};
use crate::error::GenerateError;
use crate::expr::{Dag, Id, Var};
use crate::kinematics::{self, KinematicsModel};
use crate::settings::Settings;

/// A table's models: its kinematics, its dynamics when every link has inertia, and its
/// closed-form inverse kinematics when it is in a family.
#[derive(Clone, Debug)]
pub struct Models {
    /// K, the frames and J.
    pub kinematics: KinematicsModel,
    /// D, C, G, τ and forward dynamics.
    pub dynamics: Option<DynamicsModel>,
    /// The closed-form inverse kinematics, or why the table is in no family.
    pub ik: Result<IkModel, ClosedFormIkError>,
    /// The regressor Y and the base parameters (every table: they need no inertia).
    pub regressor: RegressorModel,
}

/// The validated table's models, self-checked with [`Settings::DEFAULT`].
///
/// # Errors
/// [`GenerateError::Table`] for an invalid table; [`GenerateError::SelfCheck`] naming
/// the first entry that differs.
pub fn checked_models(table: &DhTable) -> Result<Models, GenerateError> {
    table.validate().map_err(GenerateError::Table)?;
    let settings = Settings::DEFAULT;
    let (tol, configs) = (settings.self_check_tolerance, settings.self_check_configs);
    let kinematics = kinematics::model(table);
    check_model(table, &kinematics, tol, configs)?;
    let dynamics = dynamics::model(table);
    if let Some(d) = &dynamics {
        check_dynamics(table, d, tol, configs)?;
    }
    let ik = ik::model(table);
    if let Ok(m) = &ik {
        ik::check(table, m, configs)?;
    }
    let regressor = dynamics::regressor_model(table);
    check_regressor(table, &regressor, tol, configs)?;
    Ok(Models { kinematics, dynamics, ik, regressor })
}

/// The expansion-time self-check of `table` (see [`checked_models`]).
///
/// # Errors
/// As [`checked_models`].
pub fn self_check(table: &DhTable) -> Result<(), GenerateError> {
    checked_models(table).map(|_| ())
}

/// Compares `fk`, `frames`, `jacobian`, `fk_jacobian` and `jacobian_dot_qd` of the
/// model with those of `DhChain::<f64, N>::from_table(table)` at `configs` states
/// (q and q̇ each from [`configuration`]).
///
/// # Errors
/// [`GenerateError::SelfCheck`] naming the function, entry and values that differ;
/// [`GenerateError::Table`] when the runtime rejects the table.
pub fn check_model(table: &DhTable, model: &KinematicsModel, tol: f64, configs: usize) -> Result<(), GenerateError> {
    with_dof!(table.dof(), check_kinematics_n(table, model, tol, configs), Err(GenerateError::Table(TableError::TooManyJoints)))
}

/// Compares `mass_matrix`, `coriolis`, `gravity`, `inverse_dynamics`, `bias`
/// (τ(q, q̇, 0)) and `forward_dynamics` of the model with those of `DhChain::<f64, N>` at
/// `configs` configurations (q, q̇, q̈ and τ each from [`configuration`]).
///
/// # Errors
/// As [`check_model`].
pub fn check_dynamics(table: &DhTable, model: &DynamicsModel, tol: f64, configs: usize) -> Result<(), GenerateError> {
    with_dof!(table.dof(), check_dynamics_n(table, model, tol, configs), Err(GenerateError::Table(TableError::TooManyJoints)))
}

/// Compares the regressor Y of the model with `DhChain::<f64, N>::regressor_into` at
/// `configs` states (q, q̇, q̈ from [`configuration`]), within tol · (1 + max |Y|).
///
/// # Errors
/// As [`check_model`].
pub fn check_regressor(table: &DhTable, model: &RegressorModel, tol: f64, configs: usize) -> Result<(), GenerateError> {
    with_dof!(table.dof(), check_regressor_n(table, model, tol, configs), Err(GenerateError::Table(TableError::TooManyJoints)))
}

fn check_regressor_n<const N: usize>(table: &DhTable, model: &RegressorModel, tol: f64, configs: usize) -> Result<(), GenerateError> {
    let chain = DhChain::<f64, N>::from_table(table).map_err(GenerateError::Table)?;
    let mut y = DMatrix::zeros(N, 10 * N);
    for seed in 0..configs as u64 {
        let [q, qd, qdd] = [0, 1, 2].map(|k| configuration(table, seed + (k << 32)));
        let at = (&q, &qd, &qdd);
        let probe = Probe::new(&model.dag, &[&q, &qd, &qdd, &[]], tol, &at);
        let [qv, qdv, qddv] = [&q, &qd, &qdd].map(|x| SVector::<f64, N>::from_column_slice(x));
        let mut rows = y.fixed_rows_mut::<N>(0);
        chain.regressor_into(&qv, &qdv, &qddv, &mut rows).map_err(|e| GenerateError::SelfCheck(e.to_string()))?;
        probe.compare("regressor", &model.regressor, &y)?;
    }
    Ok(())
}

/// Configuration number `seed` of a deterministic sequence: revolute q_i in [−π, π],
/// prismatic in [−1, 1] m ([`sample::configuration`], [`Ranges::Default`]).
#[must_use]
pub fn configuration(table: &DhTable, seed: u64) -> Vec<f64> {
    sample::configuration_at(table, seed).to_vec()
}

/// The values of a model's nodes at one state, and the comparison with the runtime.
struct Probe<'a> {
    values: Vec<f64>,
    tol: f64,
    at: &'a dyn fmt::Debug,
}

impl Probe<'_> {
    fn new<'a>(dag: &Dag, state: &[&[f64]; 4], tol: f64, at: &'a dyn fmt::Debug) -> Probe<'a> {
        let values = dag.values(&|v| {
            let (x, i) = match v {
                Var::Q(i) => (state[0], i),
                Var::Qd(i) => (state[1], i),
                Var::Qdd(i) => (state[2], i),
                Var::Tau(i) => (state[3], i),
                Var::Param(_) | Var::Target(_) | Var::Eps | Var::AxisEps | Var::Free => return f64::NAN,
            };
            x.get(usize::from(i)).copied().unwrap_or(f64::NAN)
        });
        Probe { values, tol, at }
    }

    /// Each of `ids` (row-major, `want`'s shape) against `want`, within
    /// tol · (1 + max |want|).
    fn compare(&self, what: &str, ids: &[Id], want: &DMatrix<f64>) -> Result<(), GenerateError> {
        self.compare_conditioned(what, ids, want, 1.0)
    }

    /// [`Probe::compare`] with the tolerance times `condition` (≥ 1), the condition
    /// number of the problem `want` solves.
    fn compare_conditioned(&self, what: &str, ids: &[Id], want: &DMatrix<f64>, condition: f64) -> Result<(), GenerateError> {
        let allowed = self.tol * condition.max(1.0) * (1.0 + want.amax());
        for (e, id) in ids.iter().enumerate() {
            let (r, c) = (e / want.ncols(), e % want.ncols());
            let (got, want) = (self.values.get(id.index()).copied().unwrap_or(f64::NAN), want[(r, c)]);
            if !((got - want).abs() <= allowed) {
                let at = self.at;
                return Err(GenerateError::SelfCheck(format!("{what}[({r}, {c})] differs: generated {got} runtime {want} at {at:?}")));
            }
        }
        Ok(())
    }
}

/// κ(m) = σ_max / σ_min, the condition number of a square matrix (∞ when singular).
fn condition(m: &DMatrix<f64>) -> f64 {
    let sigma = m.singular_values();
    sigma.max() / sigma.min()
}

/// A matrix as the dynamically sized matrix [`Probe::compare`] takes.
fn dynamic<const R: usize, const C: usize>(m: &denavit_runtime::nalgebra::SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_fn(R, C, |r, c| m[(r, c)])
}

fn check_kinematics_n<const N: usize>(table: &DhTable, model: &KinematicsModel, tol: f64, configs: usize) -> Result<(), GenerateError> {
    let chain = DhChain::<f64, N>::from_table(table).map_err(GenerateError::Table)?;
    for seed in 0..configs as u64 {
        let [q, qd] = [0, 1].map(|k| configuration(table, seed + (k << 32)));
        let at = (&q, &qd);
        let probe = Probe::new(&model.dag, &[&q, &qd, &[], &[]], tol, &at);
        let [qv, qdv] = [&q, &qd].map(|x| SVector::<f64, N>::from_column_slice(x));
        let top = |m: &denavit_runtime::nalgebra::Matrix4<f64>| dynamic(&m.fixed_rows::<3>(0).into_owned());
        let (k, j) = chain.fk_jacobian(&qv);
        for (what, k) in [("fk", chain.fk(&qv)), ("fk_jacobian: K", k)] {
            probe.compare(what, &model.fk, &top(&k))?;
        }
        for (i, (f, m)) in model.frames.iter().zip(chain.frames(&qv).iter()).enumerate() {
            probe.compare(&format!("frames[{i}]"), f, &top(m))?;
        }
        for (what, j) in [("jacobian (column-major)", chain.jacobian(&qv)), ("fk_jacobian: J (column-major)", j)] {
            probe.compare(what, model.jacobian.as_flattened(), &dynamic(&j.transpose()))?;
        }
        probe.compare("jacobian_dot_qd", &model.jacobian_dot_qd, &dynamic(&chain.jacobian_dot_qd(&qv, &qdv)))?;
    }
    Ok(())
}

fn check_dynamics_n<const N: usize>(table: &DhTable, model: &DynamicsModel, tol: f64, configs: usize) -> Result<(), GenerateError> {
    let chain = DhChain::<f64, N>::from_table(table).map_err(GenerateError::Table)?;
    for seed in 0..configs as u64 {
        let [q, qd, qdd, tau] = [0, 1, 2, 3].map(|k| configuration(table, seed + (k << 32)));
        let at = (&q, &qd, &qdd, &tau);
        let probe = Probe::new(&model.dag, &[&q, &qd, &qdd, &tau], tol, &at);
        let [qv, qdv, qddv, tauv] = [&q, &qd, &qdd, &tau].map(|x| SVector::<f64, N>::from_column_slice(x));
        let column = |v: SVector<f64, N>| dynamic(&v);
        let d = dynamic(&chain.mass_matrix(&qv));
        probe.compare("mass_matrix", &model.mass_matrix, &d)?;
        probe.compare("coriolis", &model.coriolis, &dynamic(&chain.coriolis(&qv, &qdv)))?;
        probe.compare("gravity", &model.gravity, &column(chain.gravity(&qv)))?;
        probe.compare("inverse_dynamics", &model.inverse_dynamics, &column(chain.inverse_dynamics(&qv, &qdv, &qddv)))?;
        probe.compare("bias", &model.bias, &column(chain.bias(&qv, &qdv)))?;
        if let Ok(qdd) = chain.try_forward_dynamics(&qv, &qdv, &tauv) {
            probe.compare_conditioned("forward_dynamics", &model.forward_dynamics.qdd, &column(qdd), condition(&d))?;
        }
        check_derivatives(&chain, model, &probe, [qv, qdv, qddv, tauv], &d)?;
    }
    Ok(())
}

/// The derivatives of the model against `DhChain`'s at one state: ∂τ/∂q and ∂τ/∂q̇ as
/// [`Probe::compare`], D⁻¹ and ∂q̈/∂q, ∂q̈/∂q̇ (solves with D) within κ(D) tol.
fn check_derivatives<const N: usize>(
    chain: &DhChain<f64, N>,
    model: &DynamicsModel,
    probe: &Probe<'_>,
    [q, qd, qdd, tau]: [SVector<f64, N>; 4],
    d: &DMatrix<f64>,
) -> Result<(), GenerateError> {
    let dv = &model.derivatives;
    let (dq, dqd) = chain.inverse_dynamics_derivatives(&q, &qd, &qdd);
    probe.compare("inverse_dynamics_derivatives: ∂τ/∂q", &dv.dtau_dq, &dynamic(&dq))?;
    probe.compare("inverse_dynamics_derivatives: ∂τ/∂q̇", &dv.dtau_dqd, &dynamic(&dqd))?;
    if let Ok((dq, dqd, minv)) = chain.try_forward_dynamics_derivatives(&q, &qd, &tau) {
        let kappa = condition(d);
        probe.compare_conditioned("mass_matrix_inverse", &dv.mass_matrix_inverse, &dynamic(&minv), kappa)?;
        probe.compare_conditioned("forward_dynamics_derivatives: ∂q̈/∂q", &dv.dqdd_dq, &dynamic(&dq), kappa)?;
        probe.compare_conditioned("forward_dynamics_derivatives: ∂q̈/∂q̇", &dv.dqdd_dqd, &dynamic(&dqd), kappa)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn puma() -> DhTable {
        DhTable::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.toml")).unwrap()
    }

    fn self_check_message(result: Result<(), GenerateError>) -> String {
        match result {
            Err(GenerateError::SelfCheck(s)) => s,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_wrong_jacobian_dot_qd_is_caught() {
        let t = puma();
        let mut m = kinematics::model(&t);
        assert_eq!(check_model(&t, &m, 1e-9, 4), Ok(()));
        m.jacobian_dot_qd[4] = m.jacobian_dot_qd[3];
        let msg = self_check_message(check_model(&t, &m, 1e-9, 4));
        assert!(msg.starts_with("jacobian_dot_qd[(4, 0)] differs"), "{msg}");
    }

    /// A valid table with a badly conditioned D (the IRB 120 in millimetres read as
    /// metres: 290 m links of 3 kg) passes: forward dynamics is compared within κ(D) tol.
    #[test]
    fn a_badly_conditioned_valid_table_passes() {
        let t = DhTable::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/ui/irb120-no-units.toml")).unwrap();
        let m = dynamics::model(&t).unwrap();
        let kappa = condition(&dynamic(&DhChain::<f64, 6>::from_table(&t).unwrap().mass_matrix(&SVector::from([0.4, 1.5, 3.0, -0.3, -0.4, 1.7]))));
        assert!(kappa > 1e3, "the case is meant to be ill-conditioned: κ = {kappa:e}");
        assert_eq!(check_dynamics(&t, &m, 1e-9, 8), Ok(()));
        assert!(checked_models(&t).is_ok());
    }

    #[test]
    fn a_wrong_forward_dynamics_is_caught() {
        let t = puma();
        let mut m = dynamics::model(&t).unwrap();
        m.forward_dynamics.qdd[2] = m.forward_dynamics.qdd[1];
        let msg = self_check_message(check_dynamics(&t, &m, 1e-9, 4));
        assert!(msg.starts_with("forward_dynamics[(2, 0)] differs"), "{msg}");
    }

    #[test]
    fn wrong_derivatives_are_caught() {
        let t = puma();
        let mut m = dynamics::model(&t).unwrap();
        m.derivatives.dtau_dqd[7] = m.derivatives.dtau_dqd[8];
        let msg = self_check_message(check_dynamics(&t, &m, 1e-9, 4));
        assert!(msg.starts_with("inverse_dynamics_derivatives: ∂τ/∂q̇[(1, 1)] differs"), "{msg}");
        let mut m = dynamics::model(&t).unwrap();
        m.derivatives.dqdd_dq[13] = m.derivatives.dqdd_dq[12];
        let msg = self_check_message(check_dynamics(&t, &m, 1e-9, 4));
        assert!(msg.starts_with("forward_dynamics_derivatives: ∂q̈/∂q[(2, 1)] differs"), "{msg}");
    }

    #[test]
    fn a_wrong_bias_is_caught() {
        let t = puma();
        let mut m = dynamics::model(&t).unwrap();
        m.bias[1] = m.inverse_dynamics[1];
        let msg = self_check_message(check_dynamics(&t, &m, 1e-9, 4));
        assert!(msg.starts_with("bias[(1, 0)] differs"), "{msg}");
    }
}
