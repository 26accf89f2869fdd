//! The attribute's input: the inline table grammar, the `file = "…"` form and the
//! `urdf = "…", tip = "…"` form.
//!
//! Phases: `grammar` parses the shape with syn, `lower` reads numbers and units into a
//! [`DhTable`] and validates it; `file` reads a TOML table with the runtime's loader,
//! `urdf` a URDF chain with the runtime's URDF loader (and checks the table against the
//! URDF multiplied out).
//! Every error is a `syn::Error` on the offending tokens, all errors of one table
//! combined; a table that is accepted but most likely wrong has [`Warning`]s.

mod errors;
mod file;
mod grammar;
mod lower;
mod quantity;
mod urdf;
mod warnings;

use std::path::{Path, PathBuf};

use denavit_runtime::{Convention, DhTable};
use proc_macro2::TokenStream;

use errors::Errors;
use grammar::{Args, Entry, Setting};
pub use warnings::Warning;

/// The table an attribute describes.
#[derive(Debug, Clone)]
pub struct Input {
    /// The validated table, SI units.
    pub table: DhTable,
    /// The absolute path of the table file or the URDF, for the file and URDF forms.
    pub file: Option<PathBuf>,
    /// What the table is accepted with but is most likely a mistake (a bare angle
    /// beyond ±2π), for compiler warnings.
    pub warnings: Vec<Warning>,
    /// `ik = "closed_form"`, where it was written: the table must have a closed-form
    /// inverse kinematics.
    pub closed_form_ik: Option<proc_macro2::Span>,
    /// `ik_free = "A3"`: the name of the joint `ik_all_free` holds, and the span of the
    /// name.
    pub ik_free: Option<(String, proc_macro2::Span)>,
    /// `listing = true`: emit the generated code as text, `X::LISTING`.
    pub listing: bool,
}

/// The generator options, as in [`Input`].
#[derive(Debug, Clone, Default)]
struct Options {
    closed_form_ik: Option<proc_macro2::Span>,
    ik_free: Option<(String, proc_macro2::Span)>,
    listing: bool,
}

/// Parses the attribute's arguments `args` into a validated table. `manifest_dir` is the
/// directory a `file = "…"` or `urdf = "…"` path is relative to; `default_name` names a table without
/// `name = "…"`.
///
/// # Errors
/// Every mistake found, each on its tokens, combined into one `syn::Error`.
pub fn parse_args(args: TokenStream, manifest_dir: Option<&Path>, default_name: &str) -> syn::Result<Input> {
    read_args(args, manifest_dir, default_name).map_err(|r| r.error)
}

/// An attribute with mistakes: all of them, and its table as far as it could be read.
#[derive(Debug)]
pub struct Rejected {
    /// Every mistake, each on its tokens, combined.
    pub error: syn::Error,
    /// The table as far as it could be read, one row per row written (the rows of the
    /// file for the file form), placeholders in the bad cells; not a valid robot. `None`
    /// when the rows are not known (a table file that is not TOML, a URDF with errors).
    pub partial: Option<Box<DhTable>>,
}

/// [`parse_args`], keeping on a mistake the table as far as it could be read, so that
/// the macro can still emit the items that uses of the struct need.
///
/// # Errors
/// A [`Rejected`] with every mistake found.
pub fn read_args(args: TokenStream, manifest_dir: Option<&Path>, default_name: &str) -> Result<Input, Rejected> {
    let args: Args = syn::parse2(args).map_err(|error| Rejected { error, partial: None })?;
    let options = options(&args).map_err(|error| Rejected { error, partial: None })?;
    let input = |table, file, warnings| Input {
        table,
        file,
        warnings,
        closed_form_ik: options.closed_form_ik,
        ik_free: options.ik_free.clone(),
        listing: options.listing,
    };
    let read = match form(&args) {
        Err(error) => Err(Rejected { error, partial: None }),
        Ok(Form::File(lit)) => file::from_literal(lit, manifest_dir).map(|(table, path, warnings)| input(table, Some(path), warnings)),
        Ok(Form::Urdf(chain)) => urdf::from_literal(&chain, manifest_dir).map(|(table, path, warnings)| input(table, Some(path), warnings)),
        Ok(Form::Inline) => lower::lower(&args, default_name).map(|table| input(table, None, warnings::bare_angles(&args))),
    };
    // The syntax errors of the entries that did not parse come first.
    match (args.error, read) {
        (None, read) => read,
        (Some(error), Ok(input)) => Err(Rejected { error, partial: Some(Box::new(input.table)) }),
        (Some(mut error), Err(r)) => {
            error.combine(r.error);
            Err(Rejected { error, partial: r.partial })
        }
    }
}

/// The generator options: the span of `ik = "closed_form"` (another value is an error),
/// the joint name of `ik_free = "…"` with its span and `listing = true`, each if given,
/// once.
fn options(args: &Args) -> syn::Result<Options> {
    let mut errors = Errors::default();
    let mut options = Options::default();
    let mut listing_seen = false;
    for entry in &args.entries {
        let Entry::Setting(key, setting) = entry else { continue };
        match setting {
            Setting::Ik(_) if options.closed_form_ik.is_some() => errors.at(key.span, "duplicate key `ik`"),
            Setting::IkFree(_) if options.ik_free.is_some() => errors.at(key.span, "duplicate key `ik_free`"),
            Setting::Listing(_) if listing_seen => errors.at(key.span, "duplicate key `listing`"),
            Setting::Ik(lit) if lit.value() == "closed_form" => options.closed_form_ik = Some(lit.span()),
            Setting::Ik(lit) => errors.at(lit.span(), format!("unknown `ik` value {:?}: the one option is \"closed_form\"", lit.value())),
            Setting::IkFree(lit) => options.ik_free = Some((lit.value(), lit.span())),
            Setting::Listing(lit) => (listing_seen, options.listing) = (true, lit.value),
            _ => {}
        }
    }
    errors.finish(options)
}

/// Where the table comes from: the rows written, a table file or a URDF.
#[derive(Debug)]
enum Form<'a> {
    /// Rows and settings written in the attribute.
    Inline,
    /// `file = "…"`.
    File(&'a syn::LitStr),
    /// `urdf = "…", tip = "…"`, maybe `root = "…"` and `convention = …`.
    Urdf(urdf::Chain<'a>),
}

/// The form of the arguments. Beside `file` or `urdf` nothing of the table may be
/// given but the generator options (and for `urdf` its `tip`, `root` and
/// `convention`), each once; `urdf` needs a `tip`. (`tip` and `root` in an inline table
/// are errors of the lowering, with the rest of the table's.)
fn form(args: &Args) -> syn::Result<Form<'_>> {
    let first = |want: fn(&Setting) -> Option<&syn::LitStr>| {
        args.entries.iter().find_map(|e| match e {
            Entry::Setting(_, setting) => want(setting),
            Entry::Row(_) => None,
        })
    };
    let file = first(|s| if let Setting::File(lit) = s { Some(lit) } else { None });
    let urdf = first(|s| if let Setting::Urdf(lit) = s { Some(lit) } else { None });
    let (source, holds) = match (urdf, file) {
        (Some(_), _) => ("urdf", "the URDF holds the whole robot"),
        (None, Some(_)) => ("file", "the table file holds the whole robot"),
        (None, None) => return Ok(Form::Inline),
    };
    let mut errors = Errors::default();
    let mut seen = Vec::new();
    let (mut tip, mut root, mut convention) = (None, None, Convention::Standard);
    for entry in &args.entries {
        let (key, setting) = match entry {
            Entry::Setting(key, setting) => (key, setting),
            Entry::Row(row) => {
                errors.at(row.span, format!("a row beside `{source}`; {holds}"));
                continue;
            }
        };
        // The generator options are `options`' business.
        if matches!(setting, Setting::Ik(_) | Setting::IkFree(_) | Setting::Listing(_)) {
            continue;
        }
        if seen.contains(&key.name) {
            errors.at(key.span, format!("duplicate key `{}`", key.name));
            continue;
        }
        seen.push(key.name);
        match setting {
            Setting::Urdf(_) => {}
            Setting::File(_) if urdf.is_none() => {}
            Setting::File(_) => errors.at(
                key.span,
                "`file` beside `urdf`; the table comes from one of them, a table file (`file`) or a URDF (`urdf`)",
            ),
            Setting::Tip(lit) if urdf.is_some() => tip = Some(lit),
            Setting::Root(lit) if urdf.is_some() => root = Some(lit),
            Setting::Convention(c) if urdf.is_some() => convention = *c,
            Setting::Tip(_) | Setting::Root(_) => errors.at(key.span, without_urdf(key.name)),
            _ => errors.at(key.span, format!("`{}` beside `{source}`; {holds}", key.name)),
        }
    }
    let form = match (urdf, file) {
        (Some(lit), _) => {
            if tip.is_none() {
                errors.at(
                    lit.span(),
                    "`urdf` without `tip`; expected `tip = \"LINK\"`, the URDF link at the chain's end, whose pose K(q) is (e.g. `tip = \"tool0\"`)",
                );
            }
            let tip = tip.unwrap_or(lit);
            Form::Urdf(urdf::Chain { lit, tip, root, convention })
        }
        (None, Some(lit)) => Form::File(lit),
        (None, None) => Form::Inline,
    };
    errors.finish(form)
}

/// The error of `tip` or `root` where there is no `urdf`.
pub(crate) fn without_urdf(key: &str) -> String {
    format!("`{key}` without `urdf`; `{key}` names a link of the URDF the table is read from, as in `urdf = \"robot.urdf\", tip = \"tool0\"`")
}

#[cfg(test)]
mod fuzz;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod urdf_tests;
