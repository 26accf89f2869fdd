//! Table → self-checked models → Rust tokens of the `Kinematics` (and `Dynamics`) impl,
//! and the operation counts of exactly that code.

use denavit_runtime::DhTable;
use proc_macro2::{Ident, TokenStream};

use crate::check::{checked_models, Models};
use crate::emit::{self, Section};
use crate::error::GenerateError;
use crate::expr::OpCounts;
use crate::functions;

/// What [`generate`] emits for one robot.
#[derive(Debug, Clone)]
pub struct Generated {
    /// The trait impls (`Kinematics`, `Dynamics` when the table has inertia,
    /// `ClosedFormIk` when it is in a closed-form family) for the struct named by the ident.
    pub items: TokenStream,
    /// Markdown for the struct's rustdoc: the operation counts of each function.
    pub doc: String,
    /// Where each lecture quantity starts in the generated functions, for comments in
    /// formatted output.
    pub sections: Vec<Section>,
}

/// The counts of each generated function, kinematics first.
fn counts(models: &Models) -> Vec<(&'static str, OpCounts)> {
    let k = &models.kinematics;
    let mut out: Vec<_> = functions::kinematics(k).iter().map(|f| (f.name, f.count(&k.dag))).collect();
    if let Some(d) = &models.dynamics {
        out.extend(functions::dynamics(d).iter().chain(&functions::derivatives(d)).map(|f| (f.name, f.count(&d.dag))));
    }
    if let Ok(ik) = &models.ik {
        out.push(("ik_all", ik.function().count(&ik.dag)));
    }
    let r = &models.regressor;
    out.extend(functions::regressor(r).iter().map(|f| (f.name, f.count(&r.dag))));
    out
}

/// Generates the trait impls for `ident` from `table`.
///
/// # Errors
/// [`GenerateError::Table`] for an invalid table; [`GenerateError::SelfCheck`] when
/// the generated expressions disagree with the runtime.
pub fn generate(table: &DhTable, ident: &Ident) -> Result<Generated, GenerateError> {
    let models = checked_models(table)?;
    let kinematics = emit::kinematics_impl(table, &models.kinematics, ident);
    let dynamics = models.dynamics.as_ref().map(|d| emit::dynamics_impl(d, ident));
    let derivatives = models.dynamics.as_ref().map(|d| emit::derivatives_impl(d, ident));
    let mut items = kinematics.items;
    let mut sections = kinematics.sections;
    let ik = models.ik.as_ref().ok().map(|m| emit::ik_impl(m, &models.kinematics, ident));
    let regressor = emit::regressor_impl(&models.regressor, ident);
    for emitted in dynamics.into_iter().chain(derivatives).chain(ik).chain([regressor]) {
        items.extend(emitted.items);
        sections.extend(emitted.sections);
    }
    Ok(Generated { items, doc: emit::markdown(&counts(&models)), sections })
}

/// The operation counts of each generated function (`fk`, `frames`, `jacobian`, and
/// with dynamics `mass_matrix`, `coriolis`, `gravity`, `inverse_dynamics`,
/// `forward_dynamics`, and `ik_all` for a table in a closed-form family), of exactly the
/// code [`generate`] emits (for `ik_all`: before the K(q) of each candidate).
///
/// # Errors
/// As [`generate`].
pub fn op_counts(table: &DhTable) -> Result<Vec<(&'static str, OpCounts)>, GenerateError> {
    Ok(counts(&checked_models(table)?))
}
