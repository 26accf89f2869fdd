//! What `#[robot]` emits beside its errors (thiserror's `fallback.rs`): the struct, and
//! where the table's rows are known, its inherent items and placeholder impls of
//! `Kinematics` (and `Dynamics`, where the table gives inertial parameters) and of the
//! regressor's inherent items, so that
//! every use of the struct type-checks and the user sees only the errors that matter.
//! The placeholders never run: they are only emitted together with a `compile_error!`,
//! so the build fails before anything is linked.

use denavit_runtime::DhTable;
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{quote, ToTokens};
use syn::ItemStruct;

use super::{inherent, na, rt};

/// The struct as written, the compile errors, and for a `table` whose rows are known
/// (`None`: not known, or a generic struct) the items that uses of the struct need.
pub(super) fn fallback(item: &ItemStruct, table: Option<&DhTable>, e: &syn::Error) -> TokenStream {
    let e = e.to_compile_error();
    let items = table.filter(|_| item.generics.params.is_empty()).map(|t| {
        let inherent = inherent(t, &item.ident);
        let impls = placeholder_impls(t, &item.ident);
        quote!(#inherent #impls)
    });
    quote!(#item #items #e)
}

/// `impl Kinematics<T, N>` (and `Dynamics<T, N>` when any row has inertial parameters)
/// for the N rows of `table`, each method `unreachable!`.
pub(super) fn placeholder_impls(table: &DhTable, ident: &Ident) -> TokenStream {
    let (rt, na) = (rt(), na());
    let n = Literal::usize_unsuffixed(table.dof()).into_token_stream();
    let body = quote!(::core::unreachable!("`#[robot]` reported an error in this table"));
    let q = quote!(&#na::SVector<T, #n>);
    let kinematics = quote! {
        impl<T: #na::RealField + Copy> #rt::Kinematics<T, #n> for #ident {
            fn fk(&self, _: #q) -> #na::Matrix4<T> { #body }
            fn frames(&self, _: #q) -> [#na::Matrix4<T>; #n] { #body }
            fn jacobian(&self, _: #q) -> #na::SMatrix<T, 6, #n> { #body }
        }
    };
    let dynamics = table.joints.iter().any(|j| j.inertial.is_some()).then(|| {
        quote! {
            impl<T: #na::RealField + Copy> #rt::Dynamics<T, #n> for #ident {
                fn mass_matrix(&self, _: #q) -> #na::SMatrix<T, #n, #n> { #body }
                fn coriolis(&self, _: #q, _: #q) -> #na::SMatrix<T, #n, #n> { #body }
                fn gravity(&self, _: #q) -> #na::SVector<T, #n> { #body }
                fn inverse_dynamics(&self, _: #q, _: #q, _: #q) -> #na::SVector<T, #n> { #body }
            }
            impl<T: #na::RealField + Copy> #rt::DynamicsDerivatives<T, #n> for #ident {
                fn inverse_dynamics_derivatives(&self, _: #q, _: #q, _: #q) -> #rt::dynamics::Partials<T, #n> { #body }
                fn try_mass_matrix_inverse(&self, _: #q) -> ::core::result::Result<#na::SMatrix<T, #n, #n>, #rt::DynamicsError> { #body }
                fn try_forward_dynamics_derivatives(&self, _: #q, _: #q, _: #q) -> ::core::result::Result<#rt::dynamics::ForwardPartials<T, #n>, #rt::DynamicsError> { #body }
            }
        }
    });
    let regressor = placeholder_regressor(table, ident, &body);
    quote!(#kinematics #dynamics #regressor)
}

/// B of a table the runtime accepts, else 0.
fn base_count<const N: usize>(table: &DhTable) -> usize {
    denavit_runtime::DhChain::<f64, N>::from_table(table).map_or(0, |c| c.base_parameters().count())
}

/// The regressor's inherent items (`STANDARD_PARAMETERS`, `BASE_PARAMETERS`, `regressor`,
/// `base_regressor`, `base_parameters`), every method `body`.
fn placeholder_regressor(table: &DhTable, ident: &Ident, body: &TokenStream) -> TokenStream {
    let na = na();
    let b = denavit_runtime::with_dof!(table.dof(), base_count(table), 0);
    let [n, p, b] = [table.dof(), 10 * table.dof(), b].map(Literal::usize_unsuffixed);
    let q = quote!(&#na::SVector<T, #n>);
    quote! {
        #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
        impl #ident {
            pub const STANDARD_PARAMETERS: usize = #p;
            pub const BASE_PARAMETERS: usize = #b;
            pub fn regressor<T: #na::RealField + Copy>(&self, _: #q, _: #q, _: #q) -> #na::SMatrix<T, #n, #p> { #body }
            pub fn base_regressor<T: #na::RealField + Copy>(&self, _: #q, _: #q, _: #q) -> #na::SMatrix<T, #n, #b> { #body }
            pub fn base_parameters<T: #na::RealField + Copy>(_: &#na::SVector<T, #p>) -> #na::SVector<T, #b> { #body }
        }
    }
}
