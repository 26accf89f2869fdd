//! The `sin_cos` floors of a generated function: straight-line code that performs only
//! the distinct `sin_cos` of the generated body — the same angles, angle sums included,
//! summed as the generated code sums them — and returns the sum of the sines and
//! cosines the body uses, so that none is optimised away.
//!
//! - [`sin_cos_floor`], the scalar libm floor: one `T::sin_cos` per angle, what a
//!   closed form in these angles costs with the platform's libm;
//! - [`sin_cos_all_floor`], the generated code's own floor: its one `trig::sin_cos_all`
//!   call alone, the angle array padded as the emitter pads it, so that generated /
//!   this floor is the cost of the body's arithmetic.
//!
//! The angles are read from the model `denavit_codegen::generate` emits: the `Sin` and
//! `Cos` nodes live in the function's outputs (`denavit_codegen::functions`), so the
//! floor follows the generator. A benchmark helper: `build.rs` writes the floors for
//! `generated.rs`, and `tests/floor.rs` checks them.

use denavit_codegen::expr::{Dag, Id, Node, Var};
use denavit_codegen::{functions, kinematics};
use denavit_runtime::DhTable;
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote, ToTokens};

/// One distinct angle of a function's `sin_cos` calls, and which results it uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct TrigUse {
    /// The angle's node.
    pub(crate) angle: Id,
    /// sin(angle) is used.
    pub(crate) sin: bool,
    /// cos(angle) is used.
    pub(crate) cos: bool,
}

/// The distinct angles of the `Sin` and `Cos` nodes that `roots` depend on, in node
/// order (the order of the generated `sin_cos` calls).
#[must_use]
pub(crate) fn trig_uses(dag: &Dag, roots: &[Id]) -> Vec<TrigUse> {
    let live = dag.live(roots);
    let mut uses: Vec<TrigUse> = Vec::new();
    for (node, _) in dag.nodes().iter().zip(&live).filter(|(_, &l)| l) {
        let (angle, is_sin) = match *node {
            Node::Sin(a) => (a, true),
            Node::Cos(a) => (a, false),
            _ => continue,
        };
        let at = match uses.iter().position(|u| u.angle == angle) {
            Some(at) => at,
            None => {
                uses.push(TrigUse { angle, sin: false, cos: false });
                uses.len() - 1
            }
        };
        match is_sin {
            true => uses[at].sin = true,
            false => uses[at].cos = true,
        }
    }
    uses
}

/// `fn #name<T: RealField + Copy>(q: &SVector<T, N>) -> T`: the scalar libm floor of
/// the generated kinematics function `function` (`fk`, `frames` or `jacobian`) of
/// `table`; `None` for another name. The emitted code names nalgebra as
/// `::denavit::nalgebra`.
#[must_use]
pub(crate) fn sin_cos_floor(table: &DhTable, function: &str, name: &Ident) -> Option<TokenStream> {
    floor(table, function, name, libm_calls)
}

/// As [`sin_cos_floor`], with the generated code's one `trig::sin_cos_all` call
/// instead of a `sin_cos` per angle.
#[must_use]
pub(crate) fn sin_cos_all_floor(table: &DhTable, function: &str, name: &Ident) -> Option<TokenStream> {
    floor(table, function, name, lane_call)
}

/// The floor of `function` of `table`, its `sin_cos` written by `calls`.
fn floor(table: &DhTable, function: &str, name: &Ident, calls: fn(&Dag, &[TrigUse]) -> TokenStream) -> Option<TokenStream> {
    let model = kinematics::model(table);
    let roots = roots(&model, function)?;
    let uses = trig_uses(&model.dag, &roots);
    Some(floor_fn(&model.dag, &uses, calls(&model.dag, &uses), table.dof(), name))
}

/// The outputs of the generated kinematics function `function` of `model`.
#[must_use]
pub(crate) fn roots(model: &kinematics::KinematicsModel, function: &str) -> Option<Vec<Id>> {
    functions::kinematics(model).into_iter().find(|f| f.name == function).map(|f| f.roots())
}

/// `let (s7, c7) = t7.sin_cos();` per angle: the `sin_cos` of `T`, libm's for f64.
fn libm_calls(dag: &Dag, uses: &[TrigUse]) -> TokenStream {
    let calls = uses.iter().map(|u| {
        let (s, c, a) = (sin_name(u), cos_name(u), value(dag, u.angle));
        quote!(let (#s, #c) = #a.sin_cos();)
    });
    quote!(#(#calls)*)
}

/// `let ([s7, _], [c7, c9]) = ::denavit::trig::sin_cos_all([t7, t9]);`: the generated
/// code's call. As the emitter (`codegen/src/emit/body.rs`, `sin_cos_batch`), an odd
/// count of three or more angles repeats its last, as `_`.
fn lane_call(dag: &Dag, uses: &[TrigUse]) -> TokenStream {
    let mut s: Vec<TokenStream> = uses.iter().map(sin_name).collect();
    let mut c: Vec<TokenStream> = uses.iter().map(cos_name).collect();
    let mut args: Vec<TokenStream> = uses.iter().map(|u| value(dag, u.angle)).collect();
    if let Some(last) = args.last().filter(|_| args.len() % 2 == 1 && args.len() > 1).cloned() {
        (s.push(quote!(_)), c.push(quote!(_)), args.push(last));
    }
    quote!(let ([#(#s),*], [#(#c),*]) = ::denavit::trig::sin_cos_all([#(#args),*]);)
}

/// The floor function of `uses`: a `let` per node of the angles, their `calls`, the
/// sum of the used results.
fn floor_fn(dag: &Dag, uses: &[TrigUse], calls: TokenStream, dof: usize, name: &Ident) -> TokenStream {
    let angles: Vec<Id> = uses.iter().map(|u| u.angle).collect();
    let live = dag.live(&angles);
    let lets = (0..live.len()).filter(|&i| live[i]).filter_map(|i| angle_let(dag, Id::from_index(i)));
    let terms = uses.iter().flat_map(|u| [u.sin.then(|| sin_name(u)), u.cos.then(|| cos_name(u))]).flatten();
    let n = Literal::usize_unsuffixed(dof);
    quote! {
        #[allow(clippy::all, unused_variables)]
        #[inline]
        fn #name<T: ::denavit::nalgebra::RealField + Copy>(q: &::denavit::nalgebra::SVector<T, #n>) -> T {
            #(#lets)*
            #calls
            T::zero() #(+ #terms)*
        }
    }
}

/// `s<angle>` when sin(angle) is used, else `_`.
fn sin_name(u: &TrigUse) -> TokenStream {
    if u.sin {
        format_ident!("s{}", u.angle.index()).into_token_stream()
    } else {
        quote!(_)
    }
}

/// `c<angle>` when cos(angle) is used, else `_`.
fn cos_name(u: &TrigUse) -> TokenStream {
    if u.cos {
        format_ident!("c{}", u.angle.index()).into_token_stream()
    } else {
        quote!(_)
    }
}

/// The token of a node as an operand: `q[i]` for a joint variable, else its `let` name.
fn value(dag: &Dag, id: Id) -> TokenStream {
    match dag.node(id) {
        Node::Var(Var::Q(i)) => {
            let i = Literal::usize_unsuffixed(usize::from(i));
            quote!(q[#i])
        }
        _ => {
            let t = format_ident!("{}", id.to_string());
            quote!(#t)
        }
    }
}

/// The `let` of one node of an angle; none for a joint variable (used as `q[i]`).
/// Angles are sums of joint variables and constants, but every node kind is written.
fn angle_let(dag: &Dag, id: Id) -> Option<TokenStream> {
    let t = value(dag, id);
    let v = |a: Id| value(dag, a);
    let expr = match dag.node(id) {
        Node::Var(Var::Q(_)) => return None,
        // Only joint positions reach a kinematics angle; others would be an input the
        // floor does not take, so they count as zero.
        Node::Var(_) => quote!(T::zero()),
        Node::Const(b) => {
            let x = f64::from_bits(b);
            let (sign, lit) = ((x < 0.0).then(|| quote!(-)), Literal::f64_unsuffixed(x.abs()));
            quote!(::denavit::nalgebra::convert::<f64, T>(#sign #lit))
        }
        Node::Add(a, b) => binary(v(a), quote!(+), v(b)),
        Node::Sub(a, b) => binary(v(a), quote!(-), v(b)),
        Node::Mul(a, b) => binary(v(a), quote!(*), v(b)),
        Node::Div(a, b) => binary(v(a), quote!(/), v(b)),
        Node::Neg(a) => {
            let a = v(a);
            quote!(-#a)
        }
        Node::Sqrt(a) => method(v(a), "sqrt"),
        Node::Sin(a) => method(v(a), "sin"),
        Node::Cos(a) => method(v(a), "cos"),
        Node::Max0(a) => {
            let a = v(a);
            quote!(#a.max(T::zero()))
        }
        Node::Select(c, a, b) => {
            let (c, a, b) = (v(c), v(a), v(b));
            quote!(if #c > T::zero() { #a } else { #b })
        }
        Node::Atan2(y, x, a, b) => {
            let [y, x, a, b] = [y, x, a, b].map(v);
            quote!(::denavit::closed_form::atan2_or_zero(#y, #x, #a, #b))
        }
    };
    Some(quote!(let #t: T = #expr;))
}

/// `a op b`.
fn binary(a: TokenStream, op: TokenStream, b: TokenStream) -> TokenStream {
    quote!(#a #op #b)
}

/// `a.m()`.
fn method(a: TokenStream, m: &str) -> TokenStream {
    let m = format_ident!("{m}");
    quote!(#a.#m())
}
