//! Emission of the models as straight-line Rust: the `Kinematics` and `Dynamics` impls,
//! each method the `Body` of one [`Function`] with a doc comment that says what it
//! returns, in which units and frame, and what it costs. Tokens carry no comments:
//! where each lecture quantity starts is returned beside them as [`Section`]s, which
//! [`crate::write::expand_file`] turns into `// ⁰T_2: rotation` lines.

mod body;
mod derivatives;
mod ik;
mod regressor;

use denavit_runtime::DhTable;
use proc_macro2::{Delimiter, Ident, Literal, Spacing, Span, TokenStream, TokenTree};
use quote::quote;

pub use body::Section;
pub use derivatives::derivatives_impl;
pub use ik::ik_impl;
pub use regressor::regressor_impl;
use body::{convert, Body};

use crate::dynamics::DynamicsModel;
use crate::expr::{Dag, Id, OpCounts};
use crate::functions::{self, Function};
use crate::kinematics::KinematicsModel;

/// The markdown table of the counts, for the struct's rustdoc.
#[must_use]
pub fn markdown(counts: &[(&'static str, OpCounts)]) -> String {
    let mut s = String::from(
        "Operations of the generated code:\n\n| function | add | mul | neg | div | sqrt | sin_cos | atan2 |\n|---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for (name, c) in counts {
        s += &format!("| `{name}` | {} | {} | {} | {} | {} | {} | {} |\n", c.add, c.mul, c.neg, c.div, c.sqrt, c.sin_cos, c.atan2);
    }
    s
}

/// The emitted function of a function's body: `try_forward_dynamics` for
/// `forward_dynamics`, the kernel `…_lanes` of a function that batches have.
fn method(function: &Function) -> &'static str {
    match function.name {
        "forward_dynamics" => "try_forward_dynamics",
        "mass_matrix_inverse" => "try_mass_matrix_inverse",
        "forward_dynamics_derivatives" => "try_forward_dynamics_derivatives",
        "fk" => "fk_lanes",
        "jacobian" => "jacobian_lanes",
        "inverse_dynamics" => "inverse_dynamics_lanes",
        name => name,
    }
}

/// The short names that generated bodies write, each with the module of `::denavit::__private` it
/// is imported from by [`uses`].
const IMPORTS: [(&str, &str); 30] = [
    ("nalgebra", "convert"),
    ("nalgebra", "Matrix4"),
    ("nalgebra", "SMatrix"),
    ("nalgebra", "SVector"),
    ("nalgebra", "Vector3"),
    ("denavit_runtime", "ChainJoint"),
    ("denavit_runtime", "Convention"),
    ("denavit_runtime", "DhChain"),
    ("denavit_runtime", "DhTable"),
    ("denavit_runtime", "DynamicsError"),
    ("denavit_runtime", "Inertial"),
    ("denavit_runtime", "Joint"),
    ("denavit_runtime", "JointKind"),
    ("denavit_runtime", "Transform"),
    ("denavit_runtime::batch", "many"),
    ("denavit_runtime::closed_form", "atan2_or_zero"),
    ("denavit_runtime::closed_form", "is_rigid"),
    ("denavit_runtime::closed_form", "Acceptance"),
    ("denavit_runtime::closed_form", "Corner"),
    ("denavit_runtime::closed_form", "ElbowAxes"),
    ("denavit_runtime::closed_form", "Labelling"),
    ("denavit_runtime::closed_form", "tolerance"),
    ("denavit_runtime::closed_form", "IkSolutions"),
    ("denavit_runtime::closed_form", "turned_into_reach"),
    ("denavit_runtime::closed_form", "worth_turning"),
    ("denavit_runtime::dynamics", "pivot_is_positive"),
    ("denavit_runtime::table", "truncated"),
    ("denavit_runtime::trig", "atan2_or_zero_all"),
    ("denavit_runtime::trig", "sin_cos_all"),
    ("denavit_runtime::trig", "sin_cos_padded"),
];

/// Which of [`IMPORTS`] the tokens name as a path's first segment (not after `::`).
fn used_imports(tokens: TokenStream, used: &mut [bool; IMPORTS.len()]) {
    let mut colons = 0;
    for tree in tokens {
        match &tree {
            TokenTree::Group(g) if g.delimiter() != Delimiter::None || colons < 2 => used_imports(g.stream(), used),
            TokenTree::Ident(i) if colons < 2 => {
                let i = i.to_string();
                IMPORTS.iter().zip(used.iter_mut()).filter(|((_, name), _)| *name == i).for_each(|(_, u)| *u = true);
            }
            _ => {}
        }
        colons = match &tree {
            TokenTree::Punct(p) if p.as_char() == ':' && (colons == 1 || p.spacing() == Spacing::Joint) => colons + 1,
            _ => 0,
        };
    }
}

/// A generated function's body with the `use` items first of the short names it
/// writes (`use ::denavit::__private::nalgebra::{convert, Matrix4};`): a function-local
/// `use` shadows nothing outside the function, so a user's own `Matrix4` or
/// `convert` beside the robot is left alone.
pub(crate) fn uses(body: TokenStream) -> TokenStream {
    let mut used = [false; IMPORTS.len()];
    used_imports(body.clone(), &mut used);
    let mut modules: Vec<&str> = IMPORTS.iter().zip(&used).filter(|(_, &u)| u).map(|((m, _), _)| *m).collect();
    modules.dedup();
    let items = modules.into_iter().map(|module| {
        let path = module.split("::").map(|m| Ident::new(m, Span::call_site()));
        let names = IMPORTS.iter().zip(&used).filter(|((m, _), &u)| u && *m == module).map(|((_, n), _)| Ident::new(n, Span::call_site()));
        quote!(use ::denavit::__private::#(#path)::*::{#(#names),*};)
    });
    quote!(#(#items)* #body)
}

/// `Self::<kernel of function>` of every scalar of `batch::many` (T, lanes of f64 and
/// of f32) over the parameters `params`: the body of a `…_many` method.
fn batch(function: &Function, params: &[&str]) -> TokenStream {
    let kernel = Ident::new(method(function), proc_macro2::Span::call_site());
    let params: Vec<Ident> = params.iter().map(|p| Ident::new(p, proc_macro2::Span::call_site())).collect();
    let call = quote!(|[#(#params),*]| Self::#kernel(#(#params),*));
    uses(quote!(many([#(#params),*], out, #call, #call, #call)))
}

/// What a generated method returns, its units and frame, as doc lines.
fn purpose(name: &str) -> &'static str {
    match name {
        "fk" => "K(q) = base · A_1(q_1) ⋯ A_N(q_N) · tool: the pose of the tool frame in the world frame, a 4×4 homogeneous matrix (position in metres).",
        "frames" => "The link frames base · A_1 ⋯ A_i, i = 1..N (without the tool), in the world frame, positions in metres.",
        "jacobian" => "J(q) = [J_v; J_ω], the geometric Jacobian at the tool point in the world frame: J_v q̇ is the tool point's linear velocity (m/s), J_ω q̇ the tool frame's angular velocity (rad/s).",
        "mass_matrix" => "D(q), the symmetric positive definite mass matrix of D q̈ + C q̇ + G = τ (kg·m² between revolute joints, kg between prismatic ones).",
        "coriolis" => "C(q, q̇) in the Christoffel form, C_ij = Σ_k c_ijk q̇_k with c_ijk = ½ (∂D_ij/∂q_k + ∂D_ik/∂q_j − ∂D_jk/∂q_i), so that Ḋ − 2C is skew-symmetric; C q̇ in N·m (N at prismatic joints).",
        "gravity" => "G(q), the joint torques (N·m; N at prismatic joints) that hold the arm still against the table's gravity vector, given in the world frame.",
        "inverse_dynamics" => "τ = D(q) q̈ + C(q, q̇) q̇ + G(q) by the customized Newton–Euler recursion, in N·m (N at prismatic joints).",
        "bias" => "The bias b = C(q, q̇) q̇ + G(q) = τ(q, q̇, 0) by the customized Newton–Euler recursion at q̈ = 0, in N·m (N at prismatic joints): the b that `try_forward_dynamics` solves D q̈ = τ − b with.",
        "fk_jacobian" => "(K(q), J(q)), as `fk` and `jacobian` return them, from one body: each `sin_cos` and every subexpression they share computed once.",
        "jacobian_dot_qd" => "J̇ q̇ = [Σ_i (ω_{i−1} + ω_i) × J_v,i q̇_i; Σ_i ω_{i−1} × ω_i], ω_i = Σ_{k≤i} J_ω,k q̇_k the angular velocity of link i: the tool point's acceleration (m/s²) and the tool frame's angular acceleration (rad/s²) at q̈ = 0, world frame.",
        "inverse_dynamics_derivatives" => "(∂τ/∂q, ∂τ/∂q̇) at (q, q̇, q̈), N×N each, entry (i, j) = ∂τ_i/∂q_j, ∂τ_i/∂q̇_j: ∂τ/∂q the customized Newton–Euler τ differentiated symbolically at expansion, ∂τ/∂q̇ = 2 C(q, q̇) by the Christoffel symbols where that costs less (∂τ/∂q̈ is D(q)).",
        "mass_matrix_inverse" => "D(q)⁻¹ column by column, D⁻¹ e_j, by the unrolled D = L diag(p) Lᵀ of `try_forward_dynamics` (each entry below the diagonal computed once, mirrored); `Err(SingularMassMatrix)` unless every pivot p_j > (N + 1) ε |D_jj|, each against its own diagonal entry.",
        "forward_dynamics_derivatives" => "(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ) of q̈ = FD(q, q̇, τ): −D⁻¹ ∂τ/∂q and −D⁻¹ ∂τ/∂q̇ with the symbolic ∂τ/∂q, ∂τ/∂q̇ at q̈ = FD(q, q̇, τ), and D⁻¹, all by the unrolled D = L diag(p) Lᵀ; `Err(SingularMassMatrix)` unless every pivot p_j > (N + 1) ε |D_jj|.",
        "regressor" => "Y(q, q̇, q̈), N × 10 N, with τ = Y π for the standard parameters π (`STANDARD_PARAMETERS`): the customized Newton–Euler τ with π as symbols, differentiated by each (τ is linear in π); kinematics and gravity only, no inertial data. Friction and motor inertia have no columns.",
        "base_regressor" => "Y_b(q, q̇, q̈), N × B, full column rank, with τ = Y_b π_b for the base parameters π_b = `base_parameters(π)` (listed at `BASE_PARAMETERS`): the independent columns of `regressor`, emitted alone.",
        _ => "q̈ = D(q)⁻¹ (τ − C(q, q̇) q̇ − G(q)) in rad/s² (m/s² at prismatic joints), by an unrolled D = L diag(p) Lᵀ solve; `Err(SingularMassMatrix)` unless every pivot p_j > (N + 1) ε |D_jj|, each against its own diagonal entry.",
    }
}

/// `#[doc = …]` lines of a method: [`purpose`] and the operation counts.
fn doc(function: &Function, dag: &Dag) -> TokenStream {
    let c = function.count(dag);
    let counts = format!(
        " Straight-line code: {} mul, {} add, {} neg, {} div, {} sqrt, {} sin_cos.",
        c.mul, c.add, c.neg, c.div, c.sqrt, c.sin_cos
    );
    let purpose = format!(" {}", purpose(function.name));
    quote!(#[doc = #purpose] #[doc = ""] #[doc = #counts])
}

/// `let _ = x;` for each parameter that the body does not read.
fn unused(body: &Body<'_>, params: &[&str]) -> Vec<TokenStream> {
    params
        .iter()
        .filter(|p| !body.reads(p))
        .map(|p| {
            let p = Ident::new(p, proc_macro2::Span::call_site());
            quote!(let _ = #p;)
        })
        .collect()
}

/// An emitted impl and where the lecture's quantities start in its methods.
#[derive(Debug)]
pub struct Emitted {
    /// The impl.
    pub items: TokenStream,
    /// Where the lecture's quantities start.
    pub sections: Vec<Section>,
}

/// `impl Kinematics<T, N> for #ident` with `fk`, `frames`, `jacobian`, `fk_jacobian`,
/// `jacobian_dot_qd`, `joint_limits`.
#[must_use]
pub fn kinematics_impl(table: &DhTable, model: &KinematicsModel, ident: &Ident) -> Emitted {
    let dag = &model.dag;
    let n = Literal::usize_unsuffixed(table.dof());
    let na = quote!(::denavit::__private::nalgebra);
    let functions = functions::kinematics(model);
    let bodies: Vec<Body<'_>> = functions.iter().map(|f| Body::new(dag, f, method(f))).collect();
    let params: [&[&str]; 5] = [&["q"], &["q"], &["q"], &["q"], &["q", "qd"]];
    let [fk, frames, jac, fk_jac, jdq] = [0, 1, 2, 3, 4].map(|i| {
        let lets = bodies[i].statements();
        let unused = unused(&bodies[i], params[i]);
        (quote!(#(#unused)* #(#lets)*), doc(&functions[i], dag))
    });
    let matrix4 = |body: &Body<'_>, top: &[Id; 12]| {
        let entries = top.iter().map(|&id| body.operand(id));
        quote!(Matrix4::new(#(#entries,)* T::zero(), T::zero(), T::zero(), T::one()))
    };
    let jacobian = |body: &Body<'_>| {
        let entries = model.jacobian.iter().flatten().map(|&id| body.operand(id));
        quote!(SMatrix::<T, 6, #n>::from_column_slice(&[#(#entries),*]))
    };
    let fk_value = matrix4(&bodies[0], &model.fk);
    let frame_values = model.frames.iter().map(|f| matrix4(&bodies[1], f));
    let jac_value = jacobian(&bodies[2]);
    let (fk_jac_k, fk_jac_j) = (matrix4(&bodies[3], &model.fk), jacobian(&bodies[3]));
    let jdq_values = model.jacobian_dot_qd.iter().map(|&id| bodies[4].operand(id));
    let limits: Vec<TokenStream> = table.joints.iter().map(|j| match j.limits {
        Some([lo, hi]) => {
            let (lo, hi) = (convert(lo), convert(hi));
            quote!(::core::option::Option::Some([#lo, #hi]))
        }
        None => quote!(::core::option::Option::None),
    }).collect();
    let limits = uses(quote!([#(#limits),*]));
    let ((fk, fk_doc), (frames, frames_doc), (jac, jac_doc)) = (fk, frames, jac);
    let ((fk_jac, fk_jac_doc), (jdq, jdq_doc)) = (fk_jac, jdq);
    let fk = uses(quote!(#fk #fk_value));
    let frames = uses(quote!(#frames [#(#frame_values),*]));
    let jac = uses(quote!(#jac #jac_value));
    let fk_jac = uses(quote!(#fk_jac (#fk_jac_k, #fk_jac_j)));
    let jdq = uses(quote!(#jdq SVector::<T, 6>::new(#(#jdq_values),*)));
    let reach = reach(table);
    let real = quote!(::denavit::__private::denavit_runtime::lanes::Real);
    let fk_many = batch(&functions[0], params[0]);
    let items = quote! {
        #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
        impl #ident {
            /// The body of `fk` and `fk_many`, on one configuration (`T: RealField`) or on lanes of configurations.
            #[inline]
            fn fk_lanes<T: #real>(q: &#na::SVector<T, #n>) -> #na::Matrix4<T> {
                #fk
            }

            /// The body of `jacobian` (and so of the trait's `jacobian_many`, which calls it per configuration).
            #[inline]
            fn jacobian_lanes<T: #real>(q: &#na::SVector<T, #n>) -> #na::SMatrix<T, 6, #n> {
                #jac
            }
        }

        #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
        impl<T: #na::RealField + Copy> ::denavit::__private::denavit_runtime::Kinematics<T, #n> for #ident {
            #fk_doc
            #[inline]
            fn fk(&self, q: &#na::SVector<T, #n>) -> #na::Matrix4<T> {
                Self::fk_lanes(q)
            }

            #frames_doc
            #[inline]
            fn frames(&self, q: &#na::SVector<T, #n>) -> [#na::Matrix4<T>; #n] {
                #frames
            }

            #jac_doc
            #[inline]
            fn jacobian(&self, q: &#na::SVector<T, #n>) -> #na::SMatrix<T, 6, #n> {
                Self::jacobian_lanes(q)
            }

            /// K(q) of each configuration, `out[k] = fk(q[k])` for k below the shorter length; lanes of configurations at a time (`denavit_runtime::lanes::F64_LANES` f64, `F32_LANES` f32: one vector register), each exactly as `fk`.
            #[inline]
            fn fk_many(&self, q: &[#na::SVector<T, #n>], out: &mut [#na::Matrix4<T>]) {
                #fk_many
            }

            #fk_jac_doc
            #[inline]
            fn fk_jacobian(&self, q: &#na::SVector<T, #n>) -> (#na::Matrix4<T>, #na::SMatrix<T, 6, #n>) {
                #fk_jac
            }

            #jdq_doc
            #[inline]
            fn jacobian_dot_qd(&self, q: &#na::SVector<T, #n>, qd: &#na::SVector<T, #n>) -> #na::SVector<T, 6> {
                #jdq
            }

            /// The joint limits `[lower, upper]` of each q_i from the table (rad, or m at prismatic joints).
            #[inline]
            fn joint_limits(&self) -> [::core::option::Option<[T; 2]>; #n] {
                #limits
            }

            #reach
        }
    };
    Emitted { items, sections: bodies.iter().flat_map(|b| b.sections().iter().cloned()).collect() }
}

/// `fn reach`: the ball (c, R) of [`DhTable::reach`], computed here, as literals; no
/// method (the trait's `None`) where a prismatic joint has no limits.
fn reach(table: &DhTable) -> Option<TokenStream> {
    let na = quote!(::denavit::__private::nalgebra);
    let ([x, y, z], r) = table.reach()?;
    let (x, y, z, r) = (convert(x), convert(y), convert(z), convert(r));
    let ball = uses(quote!(::core::option::Option::Some((Vector3::new(#x, #y, #z), #r))));
    Some(quote! {
        /// The ball (c, R) that holds the tool point for every q within the limits: c the origin of frame 0, R = Σ_i √(a_i² + d_i²) + ‖tool xyz‖ (m).
        #[inline]
        fn reach(&self) -> ::core::option::Option<(#na::Vector3<T>, T)> {
            #ball
        }
    })
}

/// The pivot test of the functions that solve with D: `return Err(SingularMassMatrix)`
/// unless every pivot passes the runtime's `pivot_is_positive`, p_j > (N + 1) ε |D_jj|
/// (each against its own diagonal entry).
fn pivot_guard(body: &Body<'_>, model: &DynamicsModel) -> TokenStream {
    let n = model.dof;
    let diagonal = (0..n).map(|j| body.operand(model.mass_matrix[j * n + j]));
    let pivots = model.forward_dynamics.pivots.iter().map(|&p| body.operand(p));
    let nn = Literal::usize_unsuffixed(n);
    quote! {
        let positive = pivot_is_positive::<T>;
        if !(#(positive(#nn, #pivots, #diagonal))&&*) {
            return ::core::result::Result::Err(DynamicsError::SingularMassMatrix);
        }
    }
}

/// The pivot test and result of `try_forward_dynamics`: [`pivot_guard`], then `Ok(q̈)`.
fn pivot_test(body: &Body<'_>, model: &DynamicsModel) -> TokenStream {
    let guard = pivot_guard(body, model);
    let qdd = model.forward_dynamics.qdd.iter().map(|&x| body.operand(x));
    let nn = Literal::usize_unsuffixed(model.dof);
    quote! {
        #guard
        ::core::result::Result::Ok(SVector::<T, #nn>::from_column_slice(&[#(#qdd),*]))
    }
}

/// `impl Dynamics<T, N> for #ident`: `mass_matrix`, `coriolis`, `gravity`,
/// `inverse_dynamics`, `bias` and `try_forward_dynamics` (the trait's `forward_dynamics`
/// turns its error into NaN).
#[must_use]
pub fn dynamics_impl(model: &DynamicsModel, ident: &Ident) -> Emitted {
    let dag = &model.dag;
    let nn = Literal::usize_unsuffixed(model.dof);
    let na = quote!(::denavit::__private::nalgebra);
    let functions = functions::dynamics(model);
    let bodies: Vec<Body<'_>> = functions.iter().map(|f| Body::new(dag, f, method(f))).collect();
    let params: [&[&str]; 6] = [&["q"], &["q", "qd"], &["q"], &["q", "qd", "qdd"], &["q", "qd"], &["q", "qd", "tau"]];
    let matrix = quote!(SMatrix::<T, #nn, #nn>::from_row_slice);
    let vector = quote!(SVector::<T, #nn>::from_column_slice);
    let returns = [
        (&model.mass_matrix, &matrix),
        (&model.coriolis, &matrix),
        (&model.gravity, &vector),
        (&model.inverse_dynamics, &vector),
        (&model.bias, &vector),
    ];
    let [d, c, g, tau, bias, fd] = [0, 1, 2, 3, 4, 5].map(|i| {
        let (body, f) = (&bodies[i], &functions[i]);
        let (unused, lets, doc) = (unused(body, params[i]), body.statements(), doc(f, dag));
        let value = match returns.get(i) {
            Some((ids, make)) => {
                let entries = ids.iter().map(|&id| body.operand(id));
                quote!(#make(&[#(#entries),*]))
            }
            None => pivot_test(body, model),
        };
        (doc, uses(quote!(#(#unused)* #(#lets)* #value)))
    });
    let vec = quote!(#na::SVector<T, #nn>);
    let ((d_doc, d), (c_doc, c), (g_doc, g), (tau_doc, tau), (fd_doc, fd)) = (d, c, g, tau, fd);
    let (bias_doc, bias) = bias;
    let real = quote!(::denavit::__private::denavit_runtime::lanes::Real);
    let tau_many = batch(&functions[3], params[3]);
    let items = quote! {
        #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
        impl #ident {
            /// The body of `inverse_dynamics` and `inverse_dynamics_many`, on one configuration (`T: RealField`) or on lanes of configurations.
            #[inline]
            fn inverse_dynamics_lanes<T: #real>(q: &#vec, qd: &#vec, qdd: &#vec) -> #vec {
                #tau
            }
        }

        #[allow(clippy::all, clippy::pedantic, clippy::nursery)]
        impl<T: #na::RealField + Copy> ::denavit::__private::denavit_runtime::Dynamics<T, #nn> for #ident {
            #d_doc
            #[inline]
            fn mass_matrix(&self, q: &#vec) -> #na::SMatrix<T, #nn, #nn> {
                #d
            }

            #c_doc
            #[inline]
            fn coriolis(&self, q: &#vec, qd: &#vec) -> #na::SMatrix<T, #nn, #nn> {
                #c
            }

            #g_doc
            #[inline]
            fn gravity(&self, q: &#vec) -> #vec {
                #g
            }

            #tau_doc
            #[inline]
            fn inverse_dynamics(&self, q: &#vec, qd: &#vec, qdd: &#vec) -> #vec {
                Self::inverse_dynamics_lanes(q, qd, qdd)
            }

            /// τ of each configuration, `out[k] = inverse_dynamics(q[k], qd[k], qdd[k])` for k below the shortest length; lanes of configurations at a time (`denavit_runtime::lanes::F64_LANES` f64, `F32_LANES` f32: one vector register), each exactly as `inverse_dynamics`.
            #[inline]
            fn inverse_dynamics_many(&self, q: &[#vec], qd: &[#vec], qdd: &[#vec], out: &mut [#vec]) {
                #tau_many
            }

            #bias_doc
            #[inline]
            fn bias(&self, q: &#vec, qd: &#vec) -> #vec {
                #bias
            }

            #fd_doc
            #[inline]
            fn try_forward_dynamics(
                &self,
                q: &#vec,
                qd: &#vec,
                tau: &#vec,
            ) -> ::core::result::Result<#vec, ::denavit::__private::denavit_runtime::DynamicsError> {
                #fd
            }
        }
    };
    Emitted { items, sections: bodies.iter().flat_map(|b| b.sections().iter().cloned()).collect() }
}
