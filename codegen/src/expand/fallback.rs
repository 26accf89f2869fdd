//! What `#[robot]` emits beside its errors (thiserror's `fallback.rs`): the struct, and
//! where the table's rows are known, its inherent items and placeholder impls of
//! `Kinematics` (and `Dynamics`, where the table gives inertial parameters), so that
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
    quote!(#kinematics #dynamics)
}
