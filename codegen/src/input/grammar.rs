//! The syntax of the attribute's arguments (see the crate docs of `denavit-macro` for
//! the grammar with examples):
//!
//! ```text
//! args    := entry ("," entry)* ","?
//! entry   := "file" "=" STRING
//!          | "urdf" "=" STRING | "tip" "=" STRING | "root" "=" STRING
//!          | "name" "=" STRING | "source" "=" STRING
//!          | "convention" "=" ("standard" | "modified")
//!          | "ik" "=" STRING | "ik_free" "=" STRING | "listing" "=" BOOL
//!          | "gravity" "=" "[" q "," q "," q "]"
//!          | ("base" | "tool") "=" "{" pose ("," pose)* ","? "}"
//!          | ("revolute" | "prismatic") "(" cell "," cell "," cell "," cell ("," key)* ","? ")"
//! pose    := ("xyz" | "rpy") "=" "[" q "," q "," q "]"
//! key     := "limits" "=" "[" q "," q "]" | "mass" "=" q
//!          | "com" "=" "[" q "," q "," q "]" | "inertia" "=" "[" q ("," q){5} "]"
//! cell    := q | VAR | VAR "+" q | VAR "-" q | q "+" VAR
//! q       := a Rust expression of number literals with unit suffixes, `pi`, + - * / ( )
//! ```
//!
//! Only the shape is parsed here; numbers and units are read in `lower`.

use denavit_runtime::{Convention, JointKind};
use proc_macro2::Span;
use syn::parse::{Lookahead1, Parse, ParseStream};
use syn::{braced, parenthesized, Expr, LitStr, Token};

use super::errors::Errors;

/// The keywords of the grammar.
mod kw {
    syn::custom_keyword!(file);
    syn::custom_keyword!(urdf);
    syn::custom_keyword!(tip);
    syn::custom_keyword!(root);
    syn::custom_keyword!(name);
    syn::custom_keyword!(source);
    syn::custom_keyword!(convention);
    syn::custom_keyword!(ik);
    syn::custom_keyword!(ik_free);
    syn::custom_keyword!(listing);
    syn::custom_keyword!(gravity);
    syn::custom_keyword!(base);
    syn::custom_keyword!(tool);
    syn::custom_keyword!(revolute);
    syn::custom_keyword!(prismatic);
    syn::custom_keyword!(standard);
    syn::custom_keyword!(modified);
    syn::custom_keyword!(xyz);
    syn::custom_keyword!(rpy);
    syn::custom_keyword!(limits);
    syn::custom_keyword!(mass);
    syn::custom_keyword!(com);
    syn::custom_keyword!(inertia);
}

/// A key as written: its name and where.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Key {
    /// The keyword.
    pub(crate) name: &'static str,
    /// Its span.
    pub(crate) span: Span,
}

/// Parses `keyword =` and returns the key.
macro_rules! key {
    ($input:ident, $kw:ident) => {{
        let k: kw::$kw = $input.parse()?;
        $input.parse::<Token![=]>()?;
        Key { name: stringify!($kw), span: k.span }
    }};
}

/// The attribute's arguments.
#[derive(Debug)]
pub(crate) struct Args {
    /// The entries in order.
    pub(crate) entries: Vec<Entry>,
    /// The syntax errors of entries that did not parse (each skipped up to the next
    /// comma, so that the errors of the others are reported too).
    pub(crate) error: Option<syn::Error>,
}

/// One comma-separated entry of the arguments.
#[derive(Debug)]
pub(crate) enum Entry {
    /// A `key = value` setting of the table.
    Setting(Key, Setting),
    /// A row of the table.
    Row(Row),
}

/// The value of a table-level key.
#[derive(Debug)]
pub(crate) enum Setting {
    /// `file = "…"`, the whole table from a TOML file.
    File(LitStr),
    /// `urdf = "…"`, the whole table from a chain of a URDF.
    Urdf(LitStr),
    /// `tip = "…"`: the URDF link at the chain's end.
    Tip(LitStr),
    /// `root = "…"`: the URDF link at the chain's start (default: the URDF's root).
    Root(LitStr),
    /// `name = "…"`.
    Name(LitStr),
    /// `source = "…"`.
    Source(LitStr),
    /// `convention = standard | modified`.
    Convention(Convention),
    /// `ik = "closed_form"`: a generator option, not part of the table.
    Ik(LitStr),
    /// `ik_free = "A3"`: a generator option, the joint `ik_all_free` holds.
    IkFree(LitStr),
    /// `listing = true`: a generator option, the generated code as text (`X::LISTING`).
    Listing(syn::LitBool),
    /// `gravity = [gx, gy, gz]`.
    Gravity(Expr),
    /// `base = { … }`.
    Base(Pose),
    /// `tool = { … }`.
    Tool(Pose),
}

/// `{ xyz = [..], rpy = [..] }`: a fixed transform.
#[derive(Debug)]
pub(crate) struct Pose {
    /// The `xyz` and `rpy` entries as written.
    pub(crate) entries: Vec<(Key, Expr)>,
}

/// `revolute(θ, d, a, α, key = value, …)` or `prismatic(…)`.
#[derive(Debug)]
pub(crate) struct Row {
    /// The joint type.
    pub(crate) kind: JointKind,
    /// The span of the `revolute`/`prismatic` keyword.
    pub(crate) span: Span,
    /// The span of the closing parenthesis.
    pub(crate) close: Span,
    /// The cells and keys, or the syntax error inside the parentheses (kept so that
    /// errors of several rows are reported together).
    pub(crate) body: syn::Result<RowBody>,
}

/// The inside of a row's parentheses.
#[derive(Debug)]
pub(crate) struct RowBody {
    /// The positional cells, θ, d, a, α.
    pub(crate) cells: Vec<Expr>,
    /// `limits`, `mass`, `com`, `inertia`.
    pub(crate) keys: Vec<(Key, Expr)>,
}

impl Parse for Args {
    /// Never fails: an entry that does not parse is an error and is skipped; one that
    /// starts like a row (`revolute …`) still stands as a row without a body, so that the
    /// table keeps its number of rows.
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let (mut entries, mut errors) = (Vec::new(), Errors::default());
        let mut after_missing_comma = false;
        while !input.is_empty() {
            let row = row_keyword(input);
            match input.parse() {
                Ok(entry) => entries.push(entry),
                Err(e) => {
                    match row {
                        Some((kind, span)) => entries.push(Entry::Row(Row { kind, span, close: span, body: Err(e) })),
                        // After a missing comma the entry's own error says no more.
                        None if after_missing_comma => {}
                        None => errors.push(e),
                    }
                    skip_entry(input)?;
                    after_missing_comma = false;
                    continue;
                }
            }
            after_missing_comma = !input.is_empty() && errors.ok(input.parse::<Token![,]>()).is_none();
        }
        Ok(Self { entries, error: errors.finish(()).err() })
    }
}

/// The kind and span of a `revolute`/`prismatic` keyword next in `input`.
fn row_keyword(input: ParseStream<'_>) -> Option<(JointKind, Span)> {
    let ident = input.fork().parse::<syn::Ident>().ok()?;
    match ident.to_string().as_str() {
        "revolute" => Some((JointKind::Revolute, ident.span())),
        "prismatic" => Some((JointKind::Prismatic, ident.span())),
        _ => None,
    }
}

/// Consumes the tokens up to and including the next top-level comma.
fn skip_entry(input: ParseStream<'_>) -> syn::Result<()> {
    input.step(|cursor| {
        let mut rest = *cursor;
        while let Some((tt, next)) = rest.token_tree() {
            rest = next;
            if matches!(&tt, proc_macro2::TokenTree::Punct(p) if p.as_char() == ',') {
                break;
            }
        }
        Ok(((), rest))
    })
}

impl Parse for Entry {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let la = input.lookahead1();
        if la.peek(kw::revolute) {
            let k: kw::revolute = input.parse()?;
            Row::parse_body(input, JointKind::Revolute, k.span).map(Self::Row)
        } else if la.peek(kw::prismatic) {
            let k: kw::prismatic = input.parse()?;
            Row::parse_body(input, JointKind::Prismatic, k.span).map(Self::Row)
        } else if la.peek(kw::name) {
            Ok(Self::Setting(key!(input, name), Setting::Name(input.parse()?)))
        } else if la.peek(kw::convention) {
            Ok(Self::Setting(key!(input, convention), Setting::Convention(parse_convention(input)?)))
        } else if la.peek(kw::gravity) {
            Ok(Self::Setting(key!(input, gravity), Setting::Gravity(input.parse()?)))
        } else if la.peek(kw::base) {
            Ok(Self::Setting(key!(input, base), Setting::Base(input.parse()?)))
        } else if la.peek(kw::tool) {
            Ok(Self::Setting(key!(input, tool), Setting::Tool(input.parse()?)))
        } else if la.peek(kw::source) {
            Ok(Self::Setting(key!(input, source), Setting::Source(input.parse()?)))
        } else if la.peek(kw::ik) {
            Ok(Self::Setting(key!(input, ik), Setting::Ik(input.parse()?)))
        } else if la.peek(kw::ik_free) {
            Ok(Self::Setting(key!(input, ik_free), Setting::IkFree(input.parse()?)))
        } else if la.peek(kw::listing) {
            Ok(Self::Setting(key!(input, listing), Setting::Listing(input.parse()?)))
        } else if la.peek(kw::file) {
            Ok(Self::Setting(key!(input, file), Setting::File(input.parse()?)))
        } else if la.peek(kw::urdf) {
            Ok(Self::Setting(key!(input, urdf), Setting::Urdf(input.parse()?)))
        } else if la.peek(kw::tip) {
            Ok(Self::Setting(key!(input, tip), Setting::Tip(input.parse()?)))
        } else if la.peek(kw::root) {
            Ok(Self::Setting(key!(input, root), Setting::Root(input.parse()?)))
        } else {
            Err(unknown(input, "key", la))
        }
    }
}

fn parse_convention(input: ParseStream<'_>) -> syn::Result<Convention> {
    let la = input.lookahead1();
    if la.peek(kw::standard) {
        input.parse::<kw::standard>().map(|_| Convention::Standard)
    } else if la.peek(kw::modified) {
        input.parse::<kw::modified>().map(|_| Convention::Modified)
    } else {
        Err(unknown(input, "convention", la))
    }
}

impl Parse for Pose {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let content;
        braced!(content in input);
        let mut entries = Vec::new();
        while !content.is_empty() {
            let la = content.lookahead1();
            let key = if la.peek(kw::xyz) {
                key!(content, xyz)
            } else if la.peek(kw::rpy) {
                key!(content, rpy)
            } else {
                return Err(unknown(&content, "key", la));
            };
            entries.push((key, content.parse()?));
            if !content.is_empty() {
                content.parse::<Token![,]>()?;
            }
        }
        Ok(Self { entries })
    }
}

impl Row {
    fn parse_body(input: ParseStream<'_>, kind: JointKind, span: Span) -> syn::Result<Self> {
        let content;
        let paren = parenthesized!(content in input);
        let body = content.call(RowBody::parse);
        if body.is_err() {
            skip_rest(&content)?;
        }
        Ok(Self { kind, span, close: paren.span.close(), body })
    }
}

/// Consumes what is left of a parenthesised stream after a syntax error in it.
fn skip_rest(input: ParseStream<'_>) -> syn::Result<()> {
    input.step(|cursor| {
        let mut rest = *cursor;
        while let Some((_, next)) = rest.token_tree() {
            rest = next;
        }
        Ok(((), rest))
    })
}

impl Parse for RowBody {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let (mut cells, mut keys) = (Vec::new(), Vec::new());
        while !input.is_empty() {
            if input.peek(syn::Ident) && input.peek2(Token![=]) && !input.peek2(Token![==]) {
                keys.push((parse_row_key(input)?, input.parse()?));
            } else {
                cells.push(input.parse()?);
            }
            if !input.is_empty() {
                input.parse::<Token![,]>()?;
            }
        }
        Ok(Self { cells, keys })
    }
}

fn parse_row_key(input: ParseStream<'_>) -> syn::Result<Key> {
    let la = input.lookahead1();
    if la.peek(kw::limits) {
        Ok(key!(input, limits))
    } else if la.peek(kw::mass) {
        Ok(key!(input, mass))
    } else if la.peek(kw::com) {
        Ok(key!(input, com))
    } else if la.peek(kw::inertia) {
        Ok(key!(input, inertia))
    } else {
        Err(unknown(input, "key", la))
    }
}

/// The lookahead's error (`expected one of: …`), naming the identifier found:
/// ``unknown key `colour`; expected one of: `name`, …``.
fn unknown(input: ParseStream<'_>, what: &str, la: Lookahead1<'_>) -> syn::Error {
    let e = la.error();
    match input.fork().parse::<syn::Ident>() {
        Ok(found) => syn::Error::new(e.span(), format!("unknown {what} `{found}`; {e}")),
        Err(_) => e,
    }
}
