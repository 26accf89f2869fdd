//! Emission of the closed-form solver: `impl ClosedFormIk<T, N>` whose `ik_all` is the
//! straight-line code of every candidate ([`IkModel`]), then one test per candidate of
//! the conditions under which it exists, and the runtime's `Acceptance` (K(q) of the
//! generated `fk` reproduces the target, limits, duplicates merged).

use denavit_runtime::JointKind;
use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

use super::body::{convert, Body};
use super::Emitted;
use crate::ik::{IkModel, Task};

/// The doc lines of `ik_all`: what it returns and its operation counts.
fn doc(model: &IkModel) -> TokenStream {
    let c = model.function().count(&model.dag);
    let held = model.free.map_or(String::new(), |f| format!(" with q{} = `q_free` held", f + 1));
    let purpose = format!(
        " Every solution q of K(q) = `target`{held} in closed form ({}), within the joint limits (revolute angles in (−π, π], or ± 2π to fit the limits), duplicates merged, each reproducing the target's task to 1e4 ε; empty when the pose is out of reach or `target` is no rigid transform.",
        model.family
    );
    let counts = format!(
        " Straight-line code of the {} candidates: {} mul, {} add, {} neg, {} div, {} sqrt, {} sin_cos, {} atan2; then K(q) of each candidate that exists.",
        model.candidates.len(),
        c.mul,
        c.add,
        c.neg,
        c.div,
        c.sqrt,
        c.sin_cos,
        c.atan2
    );
    quote!(#[doc = #purpose] #[doc = ""] #[doc = #counts])
}

/// `Acceptance::full_pose(scale)` or `Acceptance::planar(h, …)`, `.holding(free)` for
/// `ik_all_free`.
fn acceptance(model: &IkModel) -> TokenStream {
    let rt = quote!(::denavit::__private::denavit_runtime);
    let na = quote!(::denavit::__private::nalgebra);
    let scale = convert(model.scale);
    let accept = match model.task {
        Task::Full => quote!(#rt::closed_form::Acceptance::full_pose(#scale)),
        Task::Planar { h, rotation, along_h } => {
            let [x, y, z] = h.map(convert);
            quote!(#rt::closed_form::Acceptance::planar(&#na::Vector3::new(#x, #y, #z), #rotation, #along_h, #scale))
        }
    };
    match model.free {
        Some(free) => {
            let free = Literal::usize_unsuffixed(free);
            quote!(#accept.holding(#free))
        }
        None => accept,
    }
}

/// The body of `ik_all` (`ik_all_free`): the candidates' straight-line code, the test of
/// each one's conditions and its acceptance.
fn solver_body(model: &IkModel, body: &Body<'_>) -> TokenStream {
    let rt = quote!(::denavit::__private::denavit_runtime);
    let na = quote!(::denavit::__private::nalgebra);
    let n = Literal::usize_unsuffixed(model.kinds.len());
    let lets = body.statements();
    let eps = body.reads("eps").then(|| {
        let thousand = convert(1000.0);
        quote!(let eps = T::default_epsilon() * #thousand;)
    });
    let kinds = model.kinds.iter().map(|k| match k {
        JointKind::Revolute => quote!(#rt::JointKind::Revolute),
        JointKind::Prismatic => quote!(#rt::JointKind::Prismatic),
    });
    let accept = acceptance(model);
    let pushes = model.candidates.iter().map(|c| {
        let mut valid = c.valid.clone();
        valid.sort_unstable();
        valid.dedup();
        let q = c.q.iter().map(|&x| body.operand(x));
        let push = quote!(accept.push(self, target, #na::SVector::<T, #n>::from_column_slice(&[#(#q),*]), &mut out););
        if valid.is_empty() {
            push
        } else {
            let conditions = valid.iter().map(|&v| {
                let v = body.operand(v);
                quote!(#v >= T::zero())
            });
            quote!(if #(#conditions)&&* { #push })
        }
    });
    quote! {
        let mut out = #rt::closed_form::IkSolutions::new([#(#kinds),*]);
        if !#rt::closed_form::is_rigid(target) {
            return out;
        }
        #eps
        #(#lets)*
        let accept = #accept;
        #(#pushes)*
        out
    }
}

/// `impl ClosedFormIk<T, N> for #ident`, or for a model with a held joint
/// `impl ClosedFormIkFree<T, 7> for #ident` with `const FREE`.
#[must_use]
pub fn ik_impl(model: &IkModel, ident: &Ident) -> Emitted {
    let rt = quote!(::denavit::__private::denavit_runtime);
    let na = quote!(::denavit::__private::nalgebra);
    let n = Literal::usize_unsuffixed(model.kinds.len());
    let function = model.function();
    let body = Body::new(&model.dag, &function, function.name);
    let code = solver_body(model, &body);
    let doc = doc(model);
    let items = match model.free {
        None => quote! {
            #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
            impl<T: #na::RealField + Copy> #rt::closed_form::ClosedFormIk<T, #n> for #ident {
                #doc
                fn ik_all(&self, target: &#na::Matrix4<T>) -> #rt::closed_form::IkSolutions<T, #n> {
                    #code
                }
            }
        },
        Some(free) => {
            let free = Literal::usize_unsuffixed(free);
            quote! {
                #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
                impl<T: #na::RealField + Copy> #rt::closed_form::ClosedFormIkFree<T, #n> for #ident {
                    const FREE: usize = #free;
                    #doc
                    fn ik_all_free(&self, target: &#na::Matrix4<T>, q_free: T) -> #rt::closed_form::IkSolutions<T, #n> {
                        #code
                    }
                }
            }
        }
    };
    Emitted { items, sections: body.sections().to_vec() }
}
