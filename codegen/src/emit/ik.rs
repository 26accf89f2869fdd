//! Emission of the closed-form solver: `impl ClosedFormIk<T, N>` whose `ik_all` is the
//! straight-line code of every candidate ([`IkModel`]), then one test per candidate of
//! the conditions under which it exists, and the runtime's `Acceptance` (limits, K(q)
//! reproduces the target, duplicates merged), K(q) by the generated `fk`'s arithmetic
//! from the cosines and sines the solver has computed (`__fk_cos_sin`).

use denavit_runtime::closed_form::{Corner, Labelling};
use denavit_runtime::nalgebra::Vector3;
use denavit_runtime::JointKind;
use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

use super::body::{convert, Body};
use super::{uses, Emitted};
use crate::ik::{IkModel, Task};
use crate::kinematics::KinematicsModel;

/// The doc lines of `ik_all`: what it returns and its operation counts.
fn doc(model: &IkModel) -> TokenStream {
    let c = model.function().count(&model.dag);
    let held = model.free.map_or(String::new(), |f| format!(" with q{} = `q_free` held", f + 1));
    let purpose = format!(
        " Every solution q of K(q) = `target`{held} in closed form ({}), within the joint limits (each revolute angle in (−π, π] where that fits its limits, else its turn q + 2π k within them nearest 0; `IkSolutions::turns` lists every turn within the limits, `ik_nearest` takes the one nearest `q_ref`), duplicates merged, each reproducing the target's task to 1e4 ε; empty when the pose is out of reach or `target` is no rigid transform.",
        model.family
    );
    let purpose = match model.deviation {
        Some(d) => format!(
            "{purpose} A calibrated table ({:.1e} rad, {:.1e} m from its nominal table): the candidates are the nominal table's closed form, each refined by at most {} Newton steps on this table's `fk_jacobian` until it reproduces the target within 100 ε.",
            d.angle,
            d.length,
            denavit_runtime::closed_form::REFINE_STEPS
        ),
        None => purpose,
    };
    let counts = format!(
        " Straight-line code of the {} candidates with their joints' cosines and sines: {} mul, {} add, {} neg, {} div, {} sqrt, {} sin_cos, {} atan2; then K(q) of each candidate that exists, from those cosines and sines.",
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
    let scale = convert(model.scale);
    let accept = match model.task {
        Task::Full => quote!(Acceptance::full_pose(#scale)),
        Task::Planar { h, rotation, along_h } => {
            let [x, y, z] = h.map(convert);
            quote!(Acceptance::planar(&Vector3::new(#x, #y, #z), #rotation, #along_h, #scale))
        }
    };
    let accept = match model.relative_deviation() {
        Some(d) => {
            let d = convert(d);
            quote!(#accept.calibrated(#d))
        }
        None => accept,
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
    let n = Literal::usize_unsuffixed(model.kinds.len());
    let lets = body.statements();
    // The runtime's tolerances (`closed_form::tolerance`), the same as its twin's.
    let eps = (body.reads("eps") || body.reads("axis_eps")).then(|| match model.nominal_eps() {
        Some(eps) => {
            let eps = convert(eps);
            quote!(let eps = #eps.max(tolerance::subproblem::<T>());)
        }
        None => quote!(let eps = tolerance::subproblem::<T>();),
    });
    let axis_eps = body.reads("axis_eps").then(|| quote!(let axis_eps = tolerance::on_axis(eps);));
    let kinds = model.kinds.iter().map(|k| match k {
        JointKind::Revolute => quote!(JointKind::Revolute),
        JointKind::Prismatic => quote!(JointKind::Prismatic),
    });
    let accept = acceptance(model);
    let pushes = model.candidates.iter().map(|c| {
        let mut valid = c.valid.clone();
        valid.sort_unstable();
        valid.dedup();
        let q = c.q.iter().map(|&x| body.operand(x));
        let q = quote!(SVector::<T, #n>::from_column_slice(&[#(#q),*]));
        let cs: Option<Vec<TokenStream>> = c
            .cs
            .iter()
            .zip(&model.kinds)
            .map(|(cs, kind)| match (cs, kind) {
                (Some([c, s]), _) => {
                    let (c, s) = (body.operand(*c), body.operand(*s));
                    Some(quote!([#c, #s]))
                }
                (None, JointKind::Prismatic) => Some(quote!([T::one(), T::zero()])),
                (None, JointKind::Revolute) => None,
            })
            .collect();
        let push = |target: TokenStream| match &cs {
            // A calibrated table: Newton on the generated fk and Jacobian.
            _ if model.deviation.is_some() => quote!(accept.push_refined(self, #target, #q, &mut out)),
            Some(cs) => quote!(accept.push_with(self, #target, #q, |q| Self::__fk_cos_sin(q, &[#(#cs),*]), &mut out)),
            None => quote!(accept.push(self, #target, #q, &mut out)),
        };
        // A pan–pitch–roll candidate: the target itself where the candidate reproduces
        // it, else the target turned into the arm's reach (computed only then).
        let push = match c.turned.filter(|_| model.deviation.is_none()) {
            Some((t, sin2)) => {
                let [w, a_t, a_c] = [0, 1, 2].map(|k| {
                    let [x, y, z] = [0, 1, 2].map(|i| body.operand(t[3 * k + i]));
                    quote!(&Vector3::new(#x, #y, #z))
                });
                let sin2 = body.operand(sin2);
                let (first, second) = (push(quote!(target)), push(quote!(&own)));
                quote!(if !#first && worth_turning(#sin2) {
                    let own = turned_into_reach(target, #w, #a_t, #a_c);
                    #second;
                })
            }
            None => {
                let push = push(quote!(target));
                quote!(#push;)
            }
        };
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
    uses(quote! {
        let mut out = IkSolutions::new([#(#kinds),*]);
        if !is_rigid(target) {
            return out;
        }
        #eps
        #axis_eps
        #(#lets)*
        let accept = #accept;
        #(#pushes)*
        out
    })
}

/// `fn labelling`: the runtime's `Labelling` of the family, as literals.
fn labelling(labelling: &Labelling<f64>) -> TokenStream {
    let vector = |v: &Vector3<f64>| {
        let [x, y, z] = [v.x, v.y, v.z].map(convert);
        quote!(Vector3::new(#x, #y, #z))
    };
    let corner = |c: &Corner<f64>| match c {
        Corner::Axis(i) => {
            let i = Literal::usize_unsuffixed(*i);
            quote!(Corner::Axis(#i))
        }
        Corner::Fixed(o) => {
            let o = vector(o);
            quote!(Corner::Fixed(#o))
        }
        Corner::Reach => quote!(Corner::Reach),
    };
    let elbow = match &labelling.elbow {
        Some(t) => {
            let (a, e, b) = (corner(&t.a), corner(&t.e), Literal::usize_unsuffixed(t.b));
            quote!(::core::option::Option::Some(ElbowAxes { a: #a, b: #b, e: #e }))
        }
        None => quote!(::core::option::Option::None),
    };
    let (reach, scale) = (vector(&labelling.reach), convert(labelling.scale));
    let (shoulder, wrist) = (labelling.shoulder, labelling.wrist);
    uses(quote!(Labelling { reach: #reach, shoulder: #shoulder, elbow: #elbow, wrist: #wrist, scale: #scale }))
}

/// `impl #ident { fn __fk_cos_sin(q, cs) }`: K(q) of the kinematics model `kin` from the
/// joints' cosines and sines `cs[i] = [cos q_i, sin q_i]` (q read for prismatic joints),
/// what the closed-form IK checks each candidate with: no `sin_cos` of angles it has.
fn fk_cos_sin(kin: &KinematicsModel, ident: &Ident, n: &Literal) -> TokenStream {
    let na = quote!(::denavit::__private::nalgebra);
    let functions = crate::functions::kinematics(kin);
    let body = Body::from_cos_sin(&kin.dag, &functions[0], "__fk_cos_sin");
    let lets = body.statements();
    let entries = kin.fk.iter().map(|&id| body.operand(id));
    let code = uses(quote!(#(#lets)* Matrix4::new(#(#entries,)* T::zero(), T::zero(), T::zero(), T::one())));
    quote! {
        #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
        impl #ident {
            /// K(q) from cos q_i and sin q_i (`cs[i]`; q for the prismatic joints): the
            /// generated `fk` with its angles' sines and cosines by the addition formulas.
            #[doc(hidden)]
            #[inline]
            #[allow(unused_variables)]
            pub fn __fk_cos_sin<T: #na::RealField + Copy>(q: &#na::SVector<T, #n>, cs: &[[T; 2]; #n]) -> #na::Matrix4<T> {
                #code
            }
        }
    }
}

/// `impl ClosedFormIk<T, N> for #ident`, or for a model with a held joint
/// `impl ClosedFormIkFree<T, 7> for #ident` with `const FREE`; and the K(q) its
/// candidates are checked with, from the kinematics model `kin`.
#[must_use]
pub fn ik_impl(model: &IkModel, kin: &KinematicsModel, ident: &Ident) -> Emitted {
    let rt = quote!(::denavit::__private::denavit_runtime);
    let na = quote!(::denavit::__private::nalgebra);
    let n = Literal::usize_unsuffixed(model.kinds.len());
    let function = model.function();
    let body = Body::new(&model.dag, &function, function.name);
    let code = solver_body(model, &body);
    let doc = doc(model);
    let check = fk_cos_sin(kin, ident, &n);
    let labelling = model.labelling.as_ref().map(|l| {
        let body = labelling(l);
        quote! {
            /// What the configurations (shoulder, elbow, wrist) of the family are made of.
            fn labelling(&self) -> #rt::closed_form::Labelling<T> {
                #body
            }
        }
    });
    let (bound, method, free) = match model.free {
        None => (quote!(ClosedFormIk), quote!(fn ik_all(&self, target: &#na::Matrix4<T>)), None),
        Some(free) => {
            let free = Literal::usize_unsuffixed(free);
            (quote!(ClosedFormIkFree), quote!(fn ik_all_free(&self, target: &#na::Matrix4<T>, q_free: T)), Some(quote!(const FREE: usize = #free;)))
        }
    };
    let items = quote! {
        #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
        impl<T: #na::RealField + Copy> #rt::closed_form::#bound<T, #n> for #ident {
            #free
            #doc
            #method -> #rt::closed_form::IkSolutions<T, #n> {
                #code
            }
            #labelling
        }
    };
    Emitted { items: quote!(#items #check), sections: body.sections().to_vec() }
}
