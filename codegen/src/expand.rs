//! `#[robot(...)]` expansion: parse the attribute, build the table, emit the struct,
//! its inherent items and the generated trait impls.
//!
//! For `struct X` with a table of N joints the expansion is: the struct with its
//! attributes and an appended rustdoc (the DH table as markdown, the convention, the
//! operation counts); `impl X { DOF, JOINT_NAMES, JOINT_LIMITS, table(), chain() }`;
//! the `Kinematics` (and `Dynamics`) impls of [`generate`]; for the file and URDF forms
//! `const _: &str = include_str!("/abs/path.toml");` (or of the `.urdf`) so that cargo
//! rebuilds when the file changes; for each warning of the input (a bare angle beyond
//! ±2π, a URDF joint held at 0) a use of a `#[deprecated]` constant at its tokens, which
//! rustc reports as a warning. On an error the struct is still emitted beside the
//! `compile_error!`, with its inherent items and placeholder impls where the rows are
//! known (`fallback`).

mod doc;
mod fallback;
mod hints;
mod warn;

use std::path::{Path, PathBuf};

use denavit_runtime::closed_form::ClosedFormIkError;
use denavit_runtime::transform::transform_matrix;
use denavit_runtime::{Convention, DhTable, Inertial, Joint, JointKind, Transform};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;
use syn::ItemStruct;

use crate::error::GenerateError;
use crate::generate::{generate, Generated};
use crate::input;
use fallback::fallback;

/// Expands `#[robot(args)] item`: the struct, its inherent items and the generated
/// impls, or the struct beside the compile errors. `file = "…"` and `urdf = "…"` paths
/// are relative to `CARGO_MANIFEST_DIR`, or to `DENAVIT_MANIFEST_DIR` when set (for UI
/// tests, which trybuild compiles in a package of its own under `target/`).
#[must_use]
pub fn expand_robot(args: TokenStream, item: TokenStream) -> TokenStream {
    let manifest_dir = std::env::var_os("DENAVIT_MANIFEST_DIR")
        .or_else(|| std::env::var_os("CARGO_MANIFEST_DIR"))
        .map(PathBuf::from);
    expand_in(args, item, manifest_dir.as_deref())
}

/// [`expand_robot`] with `file = "…"` and `urdf = "…"` paths relative to `manifest_dir`.
pub(crate) fn expand_in(args: TokenStream, item: TokenStream, manifest_dir: Option<&Path>) -> TokenStream {
    let item: ItemStruct = match syn::parse2(item.clone()) {
        Ok(s) => s,
        Err(e) => {
            let e = syn::Error::new(e.span(), "`#[robot]` goes on a struct, e.g. `pub struct Scara;`");
            let e = e.to_compile_error();
            return quote!(#e #item);
        }
    };
    let parsed = input::read_args(args, manifest_dir, &item.ident.to_string());
    let input = match (parsed, generics_error(&item)) {
        (Ok(input), None) => input,
        (Ok(input), Some(e)) => return fallback(&item, Some(&input.table), &e),
        (Err(mut r), generics) => {
            r.error.extend(generics);
            return fallback(&item, r.partial.as_deref(), &r.error);
        }
    };
    let include = input.file.as_deref().map(include_file);
    let warnings = warn::tokens(&input.warnings);
    let ik = input.closed_form_ik.and_then(|span| closed_form_missing(&input.table, span));
    match generate(&input.table, &item.ident) {
        Ok(generated) => {
            let tokens = items(&input.table, &item, Some(&generated));
            let free = input.ik_free.as_ref().map(|(name, span)| held_ik(&input.table, &item.ident, name, *span));
            let listing = input.listing.then(|| listing(&item.ident, quote!(#tokens #free), &generated));
            quote!(#tokens #include #warnings #ik #free #listing)
        }
        Err(e) => {
            let e = syn::Error::new(Span::call_site(), e.to_string()).to_compile_error();
            let tokens = items(&input.table, &item, None);
            let placeholders = fallback::placeholder_impls(&input.table, &item.ident);
            quote!(#tokens #placeholders #include #e)
        }
    }
}

/// The struct, its inherent items and the generated impls for `table`.
///
/// # Errors
/// The [`GenerateError`] of [`generate`].
pub fn expand_table(table: &DhTable, item: &ItemStruct) -> Result<TokenStream, GenerateError> {
    let generated = generate(table, &item.ident)?;
    Ok(items(table, item, Some(&generated)))
}

/// `impl X { pub const LISTING: &str }` for `listing = true`: the generated `items` as
/// `denavit expand` prints them (without its header), or a compile error should they
/// not format.
fn listing(ident: &Ident, items: TokenStream, generated: &Generated) -> TokenStream {
    match crate::format::formatted(items, &generated.sections) {
        Ok(text) => quote! {
            impl #ident {
                /// The code `#[robot]` generated for this robot, formatted as `denavit
                /// expand` prints it (`listing = true`).
                pub const LISTING: &'static str = #text;
            }
        },
        Err(e) => syn::Error::new(Span::call_site(), format!("the generated code does not parse: {e}")).to_compile_error(),
    }
}

/// The compile error of `ik = "closed_form"` (at `span`) for a table in no closed-form
/// family, saying which condition fails in the table's cells.
fn closed_form_missing(table: &DhTable, span: Span) -> Option<TokenStream> {
    let e = crate::ik::model(table).err()?;
    let message = format!("`ik = \"closed_form\"`, but the table has no closed-form inverse kinematics: {}", crate::ik::explain(table, &e));
    Some(syn::Error::new(span, message).to_compile_error())
}

/// `impl ClosedFormIkFree<T, 7>` for `ik_free = "name"` (at `span`), self-checked, or
/// the compile error that says why not: no joint of that name, not 7 joints, or the
/// other six joints in no family the generator solves with this one held.
fn held_ik(table: &DhTable, ident: &Ident, name: &str, span: Span) -> TokenStream {
    let error = |message: String| syn::Error::new(span, message).to_compile_error();
    if table.dof() != 7 {
        return error(format!("`ik_free` holds one joint of a 7-joint arm; this table has {} joints", table.dof()));
    }
    let free = match crate::ik::joint_named(table, name) {
        Ok(free) => free,
        Err(why) => return error(format!("`ik_free = {name:?}`: {why}")),
    };
    let model = match crate::ik::model_free(table, free) {
        Ok(model) => model,
        Err(e @ ClosedFormIkError::HeldJointPlacement { .. }) => return error(format!("`ik_free = {name:?}`: {e}")),
        Err(e) => {
            return error(format!(
                "`ik_free = {name:?}`, but with {name} held the other six joints (numbered 1 to 6 without it) have no closed-form inverse kinematics: {e}"
            ))
        }
    };
    match crate::ik::check_free(table, &model, crate::settings::Settings::DEFAULT.self_check_configs) {
        Ok(()) => crate::emit::ik_impl(&model, &crate::kinematics::model(table), ident).items,
        Err(e) => error(e.to_string()),
    }
}

fn generics_error(item: &ItemStruct) -> Option<syn::Error> {
    (!item.generics.params.is_empty())
        .then(|| syn::Error::new_spanned(&item.generics, "a `#[robot]` struct cannot have generic parameters"))
}

/// `const _: &str = include_str!("/abs/path");`: ties the build to the table file or
/// the URDF.
fn include_file(path: &Path) -> TokenStream {
    let path = path.to_string_lossy();
    quote!(const _: &str = ::core::include_str!(#path);)
}

/// The struct with its rustdoc, `impl X { … }` and the generated items (if any).
pub(crate) fn items(table: &DhTable, item: &ItemStruct, generated: Option<&Generated>) -> TokenStream {
    let mut item = item.clone();
    let ops = generated.map_or("", |g| g.doc.as_str());
    item.attrs.extend(doc::lines(table, ops).into_iter().map(|line| {
        // ` text`, as `/// text` is: the leading space keeps printed doc comments tidy.
        let line = if line.is_empty() { line } else { format!(" {line}") };
        syn::parse_quote!(#[doc = #line])
    }));
    let inherent = inherent(table, &item.ident);
    let hints = hints::missing_dynamics(table, &item.ident);
    let impls = generated.map(|g| &g.items);
    quote!(#item #inherent #hints #impls)
}

/// The path of the runtime crate as seen from generated code.
fn rt() -> TokenStream {
    quote!(::denavit::__private::denavit_runtime)
}

/// The path of nalgebra as seen from generated code.
fn na() -> TokenStream {
    quote!(::denavit::__private::nalgebra)
}

/// `impl X { DOF, JOINT_NAMES, JOINT_LIMITS, table(), chain() }`.
fn inherent(table: &DhTable, ident: &syn::Ident) -> TokenStream {
    let rt = rt();
    let n = Literal::usize_unsuffixed(table.dof());
    let names = table.joints.iter().map(|j| j.name.as_str());
    let limits = table.joints.iter().map(|j| option(j.limits, |l| array(&l)));
    let table_expr = table_expr(table);
    let chain_expr = chain_expr(table);
    quote! {
        // Angles such as π/2 are written as the f64 literals they evaluate to.
        #[allow(clippy::approx_constant, clippy::unreadable_literal)]
        impl #ident {
            /// The number of joints N.
            pub const DOF: usize = #n;
            /// The joint names, joint 1 first.
            pub const JOINT_NAMES: [&str; #n] = [#(#names),*];
            /// The joint limits `[lower, upper]` of each q_i (rad, or m at a prismatic
            /// joint), `None` where the table gives none: `Kinematics::joint_limits` in f64.
            pub const JOINT_LIMITS: [::core::option::Option<[f64; 2]>; #n] = [#(#limits),*];

            /// The DH table this robot was generated from, in SI units.
            #[must_use]
            pub fn table() -> #rt::DhTable {
                #table_expr
            }

            /// The generic runtime twin of this robot, `DhChain::from_table(&Self::table())`
            /// computed at expansion time, to check the generated code against.
            #[must_use]
            pub fn chain() -> #rt::DhChain<f64, #n> {
                #chain_expr
            }
        }
    }
}

/// An `f64` literal (a negative number as `-x`); NaN for a non-finite value, which a
/// validated table does not have.
fn num(x: f64) -> TokenStream {
    if !x.is_finite() {
        return quote!(::core::f64::NAN);
    }
    let lit = Literal::f64_suffixed(x.abs());
    match x.is_sign_negative() {
        true => quote!(-#lit),
        false => quote!(#lit),
    }
}

fn nums(xs: &[f64]) -> TokenStream {
    let xs = xs.iter().map(|&x| num(x));
    quote!(#(#xs),*)
}

fn array(xs: &[f64]) -> TokenStream {
    let xs = nums(xs);
    quote!([#xs])
}

fn option<T>(x: Option<T>, f: impl FnOnce(T) -> TokenStream) -> TokenStream {
    match x {
        Some(x) => {
            let x = f(x);
            quote!(::core::option::Option::Some(#x))
        }
        None => quote!(::core::option::Option::None),
    }
}

fn convention(c: Convention) -> TokenStream {
    match c {
        Convention::Standard => quote!(Convention::Standard),
        Convention::Modified => quote!(Convention::Modified),
    }
}

fn kind(k: JointKind) -> TokenStream {
    match k {
        JointKind::Revolute => quote!(JointKind::Revolute),
        JointKind::Prismatic => quote!(JointKind::Prismatic),
    }
}

/// The body of `table()`: `DhTable::new` and a push per joint.
fn table_expr(table: &DhTable) -> TokenStream {
    let name = table.name.as_str();
    let source = table.source.as_str();
    let conv = convention(table.convention);
    let gravity = array(&table.gravity);
    let pose = |t: Transform| {
        let (xyz, rpy) = (array(&t.xyz), array(&t.rpy));
        quote!(Transform { xyz: #xyz, rpy: #rpy })
    };
    let (base, tool) = (option(table.base, pose), option(table.tool, pose));
    let joints = table.joints.iter().map(joint_expr);
    crate::emit::uses(quote! {
        let mut table = DhTable::new(#name, #conv);
        table.gravity = #gravity;
        table.base = #base;
        table.tool = #tool;
        table.source = truncated(#source);
        for joint in [#(#joints),*] {
            // Cannot fail: the macro checked that the table has at most MAX_JOINTS joints.
            let _ = table.push(joint);
        }
        table
    })
}

fn joint_expr(j: &Joint) -> TokenStream {
    let name = j.name.as_str();
    let kind = kind(j.kind);
    let [theta, d, a, alpha] = j.params().map(num);
    let limits = option(j.limits, |l| array(&l));
    let inertial = option(j.inertial, inertial_expr);
    quote! {
        Joint {
            name: truncated(#name),
            kind: #kind,
            theta: #theta,
            d: #d,
            a: #a,
            alpha: #alpha,
            limits: #limits,
            inertial: #inertial,
        }
    }
}

/// The body of `chain()`: a `DhChain` literal with the values `DhChain::from_table`
/// computes (sin α, cos α, the base and tool matrices), so nothing can fail at run time.
fn chain_expr(table: &DhTable) -> TokenStream {
    let joints = table.joints.iter().map(chain_joint_expr);
    let matrix = |t: &Option<Transform>| {
        let m = t.as_ref().map_or_else(denavit_runtime::nalgebra::Matrix4::identity, transform_matrix::<f64>);
        let entries: Vec<f64> = (0..4).flat_map(|r| (0..4).map(move |c| (r, c))).map(|rc| m[rc]).collect();
        let entries = nums(&entries);
        quote!(Matrix4::new(#entries))
    };
    let (base, tool) = (matrix(&table.base), matrix(&table.tool));
    let conv = convention(table.convention);
    let gravity = nums(&table.gravity);
    crate::emit::uses(quote! {
        DhChain {
            joints: [#(#joints),*],
            convention: #conv,
            base: #base,
            tool: #tool,
            gravity: Vector3::new(#gravity),
        }
    })
}

fn chain_joint_expr(j: &Joint) -> TokenStream {
    let kind = kind(j.kind);
    let (theta, d, a) = (num(j.theta), num(j.d), num(j.a));
    let (s, c) = j.alpha.sin_cos();
    let (s, c) = (num(s), num(c));
    let limits = option(j.limits, |l| array(&l));
    let inertial = option(j.inertial, inertial_expr);
    quote! {
        ChainJoint {
            kind: #kind,
            theta: #theta,
            d: #d,
            a: #a,
            sin_cos_alpha: (#s, #c),
            limits: #limits,
            inertial: #inertial,
        }
    }
}

/// `Inertial::new(mass, com, [ixx, iyy, izz, ixy, ixz, iyz])` as a table file writes it,
/// the same in a table row and in a chain row.
fn inertial_expr(li: Inertial<f64>) -> TokenStream {
    let (mass, com, inertia) = (num(li.mass), nums(li.com.as_slice()), nums(&li.inertia_entries()));
    quote!(Inertial::new(#mass, [#com], [#inertia]))
}

#[cfg(test)]
mod tests;
