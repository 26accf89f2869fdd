//! Emission of the regressor as an inherent impl of the robot's struct:
//! `STANDARD_PARAMETERS` (10 N), `BASE_PARAMETERS` (B, with the sum each base parameter
//! stands for in its docs), `regressor` (N × 10 N), `base_regressor` (N × B) and
//! `base_parameters` (π_b = K π). Inherent, not a trait: their shapes `SMatrix<T, N, {10 N}>`
//! and `SMatrix<T, N, B>` cannot be written for a generic N on stable Rust, and here N
//! and B are numbers.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

use super::body::{convert, Body};
use super::{doc, unused, uses, Emitted};
use crate::dynamics::RegressorModel;
use crate::functions;

/// `#[doc]` lines of `BASE_PARAMETERS`: what B is, and each base parameter's sum.
fn base_doc(model: &RegressorModel) -> TokenStream {
    let base = &model.base;
    let mut lines = vec![
        format!(" B = {}, the number of base inertial parameters π_b = K π: the fewest linear combinations of the {} standard parameters that determine τ, so that τ = Y π = Y_b π_b with Y_b (`base_regressor`) of full column rank.", base.count(), base.standard),
        String::new(),
        " By Gautier's numerical QR of regressors stacked at 200 random states, columns in Khalil's order (`denavit_runtime::base_parameters`), at expansion. Standard parameters per link k: m, mx, my, mz = m c, and Ixx, Ixy, Iyy, Ixz, Iyz, Izz about link frame k's origin (SI units, coefficients in metres); friction and motor inertia are not modelled. The base parameters, in the order of `base_regressor`'s columns:".to_owned(),
        String::new(),
    ];
    lines.extend((0..base.count()).map(|b| format!(" {}. `{}`", b + 1, base.describe(b))));
    quote!(#(#[doc = #lines])*)
}

/// The body of `base_parameters`: π_b[b] = Σ k π_i over the terms of base parameter b.
fn projection(model: &RegressorModel) -> TokenStream {
    let entries = model.base.combinations.iter().map(|terms| {
        let sum = terms.iter().map(|&(i, k)| {
            let i = Literal::usize_unsuffixed(i);
            if k == 1.0 {
                quote!(pi[#i])
            } else {
                let k = convert(k);
                quote!(pi[#i] * #k)
            }
        });
        quote!(#(#sum)+*)
    });
    let b = Literal::usize_unsuffixed(model.base.count());
    uses(quote!(SVector::<T, #b>::from_column_slice(&[#(#entries),*])))
}

/// The inherent impl of the regressor on `#ident`.
#[must_use]
pub fn regressor_impl(model: &RegressorModel, ident: &Ident) -> Emitted {
    let dag = &model.dag;
    let (n, p, b) = (model.dof, 10 * model.dof, model.base.count());
    let [nn, pp, bb] = [n, p, b].map(Literal::usize_unsuffixed);
    let na = quote!(::denavit::__private::nalgebra);
    let functions = functions::regressor(model);
    let bodies: Vec<Body<'_>> = functions.iter().map(|f| Body::new(dag, f, f.name)).collect();
    let outputs = [(&model.regressor, &pp), (&model.base_regressor(), &bb)];
    let [(y_doc, y), (yb_doc, yb)] = [0, 1].map(|i| {
        let (body, (ids, cols)) = (&bodies[i], outputs[i]);
        let (unused, lets) = (unused(body, &["q", "qd", "qdd"]), body.statements());
        let width = ids.len() / n.max(1);
        let entries = ids.iter().enumerate().filter(|(_, &id)| dag.as_const(id) != Some(0.0)).map(|(e, &id)| {
            let (r, c) = (Literal::usize_unsuffixed(e / width), Literal::usize_unsuffixed(e % width));
            let x = body.operand(id);
            quote!(y[(#r, #c)] = #x;)
        });
        let value = quote!(let mut y = SMatrix::<T, #nn, #cols>::zeros(); #(#entries)* y);
        (doc(&functions[i], dag), uses(quote!(#(#unused)* #(#lets)* #value)))
    });
    let (base_doc, projection) = (base_doc(model), projection(model));
    let vec = quote!(#na::SVector<T, #nn>);
    let items = quote! {
        #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
        impl #ident {
            /// 10 N, the standard inertial parameters π of τ = Y π: per link k, in link frame k, m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz (Pinocchio's order; the inertia about the frame's origin, `denavit_runtime::Inertial::standard_parameters`).
            pub const STANDARD_PARAMETERS: usize = #pp;

            #base_doc
            pub const BASE_PARAMETERS: usize = #bb;

            #y_doc
            #[inline]
            #[must_use]
            pub fn regressor<T: #na::RealField + Copy>(&self, q: &#vec, qd: &#vec, qdd: &#vec) -> #na::SMatrix<T, #nn, #pp> {
                #y
            }

            #yb_doc
            #[inline]
            #[must_use]
            pub fn base_regressor<T: #na::RealField + Copy>(&self, q: &#vec, qd: &#vec, qdd: &#vec) -> #na::SMatrix<T, #nn, #bb> {
                #yb
            }

            /// π_b = K π: the base parameters (the sums listed at `BASE_PARAMETERS`) of standard parameters π (`STANDARD_PARAMETERS` entries, e.g. `DhChain::standard_parameters` flattened), so that `base_regressor(q, q̇, q̈) * base_parameters(π) = regressor(q, q̇, q̈) * π`.
            #[inline]
            #[must_use]
            pub fn base_parameters<T: #na::RealField + Copy>(pi: &#na::SVector<T, #pp>) -> #na::SVector<T, #bb> {
                #projection
            }
        }
    };
    Emitted { items, sections: bodies.iter().flat_map(|b| b.sections().iter().cloned()).collect() }
}
