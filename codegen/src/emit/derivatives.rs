//! Emission of `impl DynamicsDerivatives<T, N>`: `inverse_dynamics_derivatives`,
//! `try_mass_matrix_inverse` and `try_forward_dynamics_derivatives` (the trait turns
//! the errors of the last two into NaN), each one straight-line body.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

use super::body::Body;
use super::{doc, method, pivot_guard, unused, uses, Emitted};
use crate::dynamics::DynamicsModel;
use crate::expr::Id;
use crate::functions;

/// `SMatrix::<T, N, N>::from_row_slice(&[…])` of row-major `ids`.
fn matrix(body: &Body<'_>, ids: &[Id], n: &Literal) -> TokenStream {
    let entries = ids.iter().map(|&id| body.operand(id));
    quote!(SMatrix::<T, #n, #n>::from_row_slice(&[#(#entries),*]))
}

/// `impl DynamicsDerivatives<T, N> for #ident`.
#[must_use]
pub fn derivatives_impl(model: &DynamicsModel, ident: &Ident) -> Emitted {
    let (dag, dv) = (&model.dag, &model.derivatives);
    let nn = Literal::usize_unsuffixed(model.dof);
    let na = quote!(::denavit::__private::nalgebra);
    let rt = quote!(::denavit::__private::denavit_runtime);
    let functions = functions::derivatives(model);
    let bodies: Vec<Body<'_>> = functions.iter().map(|f| Body::new(dag, f, method(f))).collect();
    let params: [&[&str]; 3] = [&["q", "qd", "qdd"], &["q"], &["q", "qd", "tau"]];
    let values = [
        {
            let (dq, dqd) = (matrix(&bodies[0], &dv.dtau_dq, &nn), matrix(&bodies[0], &dv.dtau_dqd, &nn));
            quote!((#dq, #dqd))
        },
        {
            let (guard, minv) = (pivot_guard(&bodies[1], model), matrix(&bodies[1], &dv.mass_matrix_inverse, &nn));
            quote!(#guard ::core::result::Result::Ok(#minv))
        },
        {
            let b = &bodies[2];
            let (guard, minv) = (pivot_guard(b, model), matrix(b, &dv.mass_matrix_inverse, &nn));
            let (dq, dqd) = (matrix(b, &dv.dqdd_dq, &nn), matrix(b, &dv.dqdd_dqd, &nn));
            quote!(#guard ::core::result::Result::Ok((#dq, #dqd, #minv)))
        },
    ];
    let [(id_doc, id), (minv_doc, minv), (fd_doc, fd)] = [0, 1, 2].map(|i| {
        let body = &bodies[i];
        let (unused, lets, value) = (unused(body, params[i]), body.statements(), &values[i]);
        (doc(&functions[i], dag), uses(quote!(#(#unused)* #(#lets)* #value)))
    });
    let vec = quote!(#na::SVector<T, #nn>);
    let mat = quote!(#na::SMatrix<T, #nn, #nn>);
    let items = quote! {
        #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
        impl<T: #na::RealField + Copy> #rt::DynamicsDerivatives<T, #nn> for #ident {
            #id_doc
            #[inline]
            fn inverse_dynamics_derivatives(&self, q: &#vec, qd: &#vec, qdd: &#vec) -> (#mat, #mat) {
                #id
            }

            #minv_doc
            #[inline]
            fn try_mass_matrix_inverse(&self, q: &#vec) -> ::core::result::Result<#mat, #rt::DynamicsError> {
                #minv
            }

            #fd_doc
            #[inline]
            fn try_forward_dynamics_derivatives(
                &self,
                q: &#vec,
                qd: &#vec,
                tau: &#vec,
            ) -> ::core::result::Result<(#mat, #mat, #mat), #rt::DynamicsError> {
                #fd
            }
        }
    };
    Emitted { items, sections: bodies.iter().flat_map(|b| b.sections().iter().cloned()).collect() }
}
