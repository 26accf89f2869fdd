//! The file as toml_edit reads it, every key and value with its span, walked into the
//! raw form of the format. Nothing stops the walk: an unknown or missing key, a value of
//! the wrong type or a number that is not finite is recorded as a [`Problem`] and the
//! value replaced by a placeholder that passes every later check (0 for a number, no
//! value for an optional array), so that one reading reports every problem of a file.
//! Field names are the keys of the format.

use core::fmt::Write as _;
use core::ops::Range;

use toml_edit::{ArrayOfTables, ImDocument, Item, Table, Value};

use super::errors::LoadErrorKind;

/// A value and the byte range of its text.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Spanned<T> {
    span: Range<usize>,
    value: T,
}

impl<T> Spanned<T> {
    pub(super) fn new(span: Range<usize>, value: T) -> Self {
        Self { span, value }
    }

    pub(super) fn span(&self) -> Range<usize> {
        self.span.clone()
    }

    pub(super) fn get_ref(&self) -> &T {
        &self.value
    }
}

/// A finite number, written as a TOML float or integer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Num(pub(super) f64);

/// An array of numbers, with the spans of the array and of each element.
pub(super) type Nums = Spanned<Vec<Spanned<Num>>>;

/// The whole file.
#[derive(Debug)]
pub(super) struct RawTable {
    pub(super) name: Spanned<String>,
    pub(super) convention: Spanned<String>,
    pub(super) units: Option<Spanned<RawUnits>>,
    pub(super) gravity: Option<Nums>,
    pub(super) source: Option<Spanned<String>>,
    pub(super) base: Option<Spanned<RawTransform>>,
    pub(super) tool: Option<Spanned<RawTransform>>,
    pub(super) joint: Vec<Spanned<RawJoint>>,
    /// `joint` is there but is no array of tables: the table has no readable joints.
    pub(super) joint_unreadable: bool,
}

/// `units = { length = "mm", angle = "deg" }`.
#[derive(Debug)]
pub(super) struct RawUnits {
    pub(super) length: Option<Spanned<String>>,
    pub(super) angle: Option<Spanned<String>>,
}

/// `base` or `tool`: `{ xyz = [..], rpy = [..] }`.
#[derive(Debug)]
pub(super) struct RawTransform {
    pub(super) xyz: Option<Nums>,
    pub(super) rpy: Option<Nums>,
}

/// One `[[joint]]` table.
#[derive(Debug)]
pub(super) struct RawJoint {
    pub(super) name: Option<Spanned<String>>,
    pub(super) kind: Spanned<String>,
    pub(super) theta: Spanned<Num>,
    pub(super) d: Spanned<Num>,
    pub(super) a: Spanned<Num>,
    pub(super) alpha: Spanned<Num>,
    pub(super) limits: Option<Nums>,
    pub(super) mass: Option<Spanned<Num>>,
    pub(super) com: Option<Nums>,
    pub(super) inertia: Option<Nums>,
    /// The row is no table at all; its values are placeholders.
    pub(super) unreadable: bool,
}

/// A problem in the text: where, what (naming its joint and key), and its kind.
#[derive(Debug)]
pub(super) struct Problem {
    pub(super) span: Range<usize>,
    pub(super) message: String,
    pub(super) kind: LoadErrorKind,
}

/// Where a value sits in the format: its joint (from 0), the table it is in (`units`,
/// `base`, `tool`) and its key; written `joint 2: `alpha`: ` before a message.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Place<'a> {
    pub(super) joint: Option<usize>,
    pub(super) table: Option<&'a str>,
    pub(super) key: Option<&'a str>,
}

impl<'a> Place<'a> {
    /// The top level of the file.
    pub(super) const ROOT: Place<'static> = Place { joint: None, table: None, key: None };

    /// Joint `i` (from 0) itself.
    pub(super) fn joint(i: usize) -> Self {
        Self { joint: Some(i), ..Self::default() }
    }

    /// The value of `key` in this place's table.
    pub(super) fn key(self, key: &'a str) -> Self {
        Self { key: Some(key), ..self }
    }

    /// The table of this place's key: `units` → the keys inside `units`.
    fn inside(self) -> Self {
        Self { table: self.key, key: None, ..self }
    }

    /// `detail` prefixed with the joint and the key: ``joint 2: `alpha`: expected …``.
    pub(super) fn say(self, detail: impl core::fmt::Display) -> String {
        let mut s = String::new();
        if let Some(j) = self.joint {
            let _ = write!(s, "joint {}: ", j + 1);
        }
        match (self.table, self.key) {
            (Some(t), Some(k)) => _ = write!(s, "`{t}.{k}`: "),
            (Some(k), None) | (None, Some(k)) => _ = write!(s, "`{k}`: "),
            (None, None) => {}
        }
        let _ = write!(s, "{detail}");
        s
    }
}

/// The problems found so far.
#[derive(Debug, Default)]
struct Reader {
    problems: Vec<Problem>,
}

impl Reader {
    fn problem(&mut self, span: Range<usize>, place: Place<'_>, detail: impl core::fmt::Display) {
        self.problems.push(Problem { span, message: place.say(detail), kind: LoadErrorKind::Syntax });
    }

    fn wrong_type(&mut self, node: &Node<'_>, place: Place<'_>, expected: &str) {
        self.problem(node.span.clone(), place, format_args!("expected {expected}, found {}", node.found()));
    }
}

/// An item of the document and the span of its text (its key's where it has none, as a
/// dotted table).
#[derive(Clone, Debug)]
struct Node<'a> {
    item: Any<'a>,
    span: Range<usize>,
}

#[derive(Clone, Copy, Debug)]
enum Any<'a> {
    Value(&'a Value),
    Table(&'a Table),
    Tables(&'a ArrayOfTables),
}

impl<'a> Node<'a> {
    fn new(item: &'a Item, fallback: Range<usize>) -> Option<Self> {
        let item = match item {
            Item::Value(v) => Any::Value(v),
            Item::Table(t) => Any::Table(t),
            Item::ArrayOfTables(a) => Any::Tables(a),
            Item::None => return None,
        };
        Some(Self::of(item, fallback))
    }

    fn of(item: Any<'a>, fallback: Range<usize>) -> Self {
        let span = match item {
            Any::Value(v) => v.span(),
            Any::Table(t) => t.span(),
            Any::Tables(a) => a.span(),
        };
        Self { item, span: span.unwrap_or(fallback) }
    }

    /// What the value is, for `expected …, found …`.
    fn found(&self) -> String {
        match self.item {
            Any::Value(Value::String(s)) => format!("string {:?}", s.value()),
            Any::Value(Value::Integer(i)) => format!("integer `{}`", i.value()),
            Any::Value(Value::Float(x)) => format!("float `{}`", x.value()),
            Any::Value(Value::Boolean(b)) => format!("boolean `{}`", b.value()),
            Any::Value(Value::Datetime(d)) => format!("date-time `{}`", d.value()),
            Any::Value(Value::Array(_)) => "an array".to_owned(),
            Any::Value(Value::InlineTable(_)) | Any::Table(_) => "a table".to_owned(),
            Any::Tables(_) => "an array of tables".to_owned(),
        }
    }

    /// The keys and values of a table, standard or inline.
    fn entries(&self, place: Place<'a>) -> Option<Entries<'a>> {
        let entries = match self.item {
            Any::Table(t) => t
                .iter()
                .filter_map(|(k, item)| {
                    let key_span = t.key(k).and_then(toml_edit::Key::span).unwrap_or(self.span.clone());
                    Some((k, key_span.clone(), Node::new(item, key_span)?))
                })
                .collect(),
            Any::Value(Value::InlineTable(t)) => t
                .iter()
                .map(|(k, v)| {
                    let key_span = t.key(k).and_then(toml_edit::Key::span).unwrap_or(self.span.clone());
                    (k, key_span.clone(), Node::of(Any::Value(v), key_span))
                })
                .collect(),
            _ => return None,
        };
        Some(Entries { place, span: self.span.clone(), entries, missing: Vec::new() })
    }

    /// The elements of an array, or the tables of an array of tables.
    fn elements(&self) -> Option<Vec<Node<'a>>> {
        match self.item {
            Any::Value(Value::Array(a)) => Some(a.iter().map(|v| Node::of(Any::Value(v), self.span.clone())).collect()),
            Any::Tables(a) => Some(a.iter().map(|t| Node::of(Any::Table(t), self.span.clone())).collect()),
            _ => None,
        }
    }
}

/// The entries of one table, taken key by key; what is left over is unknown, and the
/// required keys not found are missing.
struct Entries<'a> {
    place: Place<'a>,
    span: Range<usize>,
    entries: Vec<(&'a str, Range<usize>, Node<'a>)>,
    missing: Vec<&'a str>,
}

impl<'a> Entries<'a> {
    fn take(&mut self, key: &str) -> Option<Node<'a>> {
        let i = self.entries.iter().position(|(k, ..)| *k == key)?;
        Some(self.entries.remove(i).2)
    }

    /// The value of an optional `key`, read by `read`.
    fn optional<T>(&mut self, r: &mut Reader, key: &'a str, read: Read<'a, T>) -> Option<T> {
        let node = self.take(key)?;
        read(r, &node, self.place.key(key))
    }

    /// The value of an optional `key`, or `placeholder` at its span when it is there but
    /// cannot be read.
    fn optional_or<T>(
        &mut self,
        r: &mut Reader,
        key: &'a str,
        read: Read<'a, T>,
        placeholder: fn(Range<usize>) -> T,
    ) -> Option<T> {
        let node = self.take(key)?;
        Some(read(r, &node, self.place.key(key)).unwrap_or_else(|| placeholder(node.span.clone())))
    }

    /// The value of a required `key`, or `placeholder` when it is missing or unreadable.
    fn required<T>(&mut self, r: &mut Reader, key: &'a str, read: Read<'a, T>, placeholder: T) -> Spanned<T> {
        let Some(node) = self.take(key) else {
            self.missing.push(key);
            return Spanned::new(self.span.clone(), placeholder);
        };
        let value = read(r, &node, self.place.key(key)).unwrap_or(placeholder);
        Spanned::new(node.span, value)
    }

    /// Records the keys not taken, each at its key: an unknown key close to a missing
    /// one is that key misspelt, one problem (``unknown key `alhpa`; did you mean
    /// `alpha`?``), else ``unknown key `x`; expected …``; then each missing key left,
    /// at the table.
    fn finish(self, r: &mut Reader, keys: &[&str]) {
        let mut missing = self.missing;
        for (k, key_span, _) in self.entries {
            match closest(k, &missing) {
                Some(i) => {
                    let meant = missing.remove(i);
                    r.problem(key_span, self.place, format_args!("unknown key `{k}`; did you mean `{meant}`?"));
                }
                None => r.problem(key_span, self.place, format_args!("unknown key `{k}`; expected {}", one_of(keys))),
            }
        }
        for key in missing {
            r.problem(self.span.clone(), self.place, format_args!("missing key `{key}`"));
        }
    }
}

/// The index of the key of `keys` nearest `written` by edit distance (a transposition
/// counts 1: Damerau–Levenshtein), if within 1 + len/4 edits (2 for `alpha`).
fn closest(written: &str, keys: &[&str]) -> Option<usize> {
    let distance = |k: &str| strsim::damerau_levenshtein(written, k);
    let (i, k) = keys.iter().enumerate().min_by_key(|(_, k)| distance(k))?;
    (distance(k) <= 1 + k.len() / 4).then_some(i)
}

/// How a value of one type is read: `None` (and a problem recorded) if it cannot be.
type Read<'a, T> = fn(&mut Reader, &Node<'a>, Place<'a>) -> Option<T>;

/// `` `a` ``, `` `a` or `b` `` or `` one of `a`, `b`, `c` ``.
pub(super) fn one_of(keys: &[&str]) -> String {
    let quoted: Vec<String> = keys.iter().map(|k| format!("`{k}`")).collect();
    match quoted.as_slice() {
        [a, b] => format!("{a} or {b}"),
        [a] => a.clone(),
        _ => format!("one of {}", quoted.join(", ")),
    }
}

fn string(r: &mut Reader, node: &Node<'_>, place: Place<'_>) -> Option<String> {
    match node.item {
        Any::Value(Value::String(s)) => Some(s.value().clone()),
        _ => {
            r.wrong_type(node, place, "a string");
            None
        }
    }
}

fn spanned_string(r: &mut Reader, node: &Node<'_>, place: Place<'_>) -> Option<Spanned<String>> {
    string(r, node, place).map(|s| Spanned::new(node.span.clone(), s))
}

fn number(r: &mut Reader, node: &Node<'_>, place: Place<'_>) -> Option<Num> {
    let x = match node.item {
        Any::Value(Value::Integer(i)) => *i.value() as f64,
        Any::Value(Value::Float(x)) => *x.value(),
        _ => {
            r.wrong_type(node, place, "a number");
            return None;
        }
    };
    if !x.is_finite() {
        let x = if x.is_nan() { "nan".to_owned() } else { x.to_string() };
        r.problem(node.span.clone(), place, format_args!("expected a finite number, found `{x}`"));
        return None;
    }
    Some(Num(x))
}

fn spanned_number(r: &mut Reader, node: &Node<'_>, place: Place<'_>) -> Option<Spanned<Num>> {
    number(r, node, place).map(|x| Spanned::new(node.span.clone(), x))
}

/// An array of numbers; `None` if any element is not one (each such element recorded).
fn numbers(r: &mut Reader, node: &Node<'_>, place: Place<'_>) -> Option<Nums> {
    let elements = match node.item {
        Any::Value(Value::Array(_)) => node.elements(),
        _ => None,
    };
    let Some(elements) = elements else {
        r.wrong_type(node, place, "an array");
        return None;
    };
    let xs: Vec<Option<Spanned<Num>>> = elements.iter().map(|e| spanned_number(r, e, place)).collect();
    let xs: Option<Vec<_>> = xs.into_iter().collect();
    Some(Spanned::new(node.span.clone(), xs?))
}

const UNITS_LIKE: &str = "a table like `{ length = \"mm\", angle = \"deg\" }`";
const TRANSFORM_LIKE: &str = "a table like `{ xyz = [x, y, z], rpy = [roll, pitch, yaw] }`";

fn units(r: &mut Reader, node: &Node<'_>, place: Place<'_>) -> Option<Spanned<RawUnits>> {
    let Some(mut e) = node.entries(place.inside()) else {
        r.wrong_type(node, place, UNITS_LIKE);
        return None;
    };
    let units = RawUnits {
        length: e.optional(r, "length", spanned_string),
        angle: e.optional(r, "angle", spanned_string),
    };
    e.finish(r, &["length", "angle"]);
    Some(Spanned::new(node.span.clone(), units))
}

fn transform(r: &mut Reader, node: &Node<'_>, place: Place<'_>) -> Option<Spanned<RawTransform>> {
    let Some(mut e) = node.entries(place.inside()) else {
        r.wrong_type(node, place, TRANSFORM_LIKE);
        return None;
    };
    let t = RawTransform { xyz: e.optional(r, "xyz", numbers), rpy: e.optional(r, "rpy", numbers) };
    e.finish(r, &["xyz", "rpy"]);
    Some(Spanned::new(node.span.clone(), t))
}

const JOINT_KEYS: [&str; 10] = ["name", "type", "theta", "d", "a", "alpha", "limits", "mass", "com", "inertia"];

/// Joint `i`; a value that is no table at all gives a placeholder row.
fn joint(r: &mut Reader, i: usize, node: &Node<'_>) -> Spanned<RawJoint> {
    let place = Place::joint(i);
    let Some(mut e) = node.entries(place) else {
        r.wrong_type(node, place, "a `[[joint]]` table");
        let zero = || Spanned::new(node.span.clone(), Num(0.0));
        let kind = Spanned::new(node.span.clone(), "revolute".to_owned());
        let (theta, d, a, alpha) = (zero(), zero(), zero(), zero());
        let (name, limits, mass, com, inertia) = (None, None, None, None, None);
        let j = RawJoint { name, kind, theta, d, a, alpha, limits, mass, com, inertia, unreadable: true };
        return Spanned::new(node.span.clone(), j);
    };
    let j = RawJoint {
        name: e.optional(r, "name", spanned_string),
        kind: e.required(r, "type", string, "revolute".to_owned()),
        theta: e.required(r, "theta", number, Num(0.0)),
        d: e.required(r, "d", number, Num(0.0)),
        a: e.required(r, "a", number, Num(0.0)),
        alpha: e.required(r, "alpha", number, Num(0.0)),
        limits: e.optional(r, "limits", numbers),
        // An unreadable value of the inertial group stands in as a placeholder that
        // keeps the group complete, so that only the value itself is reported.
        mass: e.optional_or(r, "mass", spanned_number, |s| Spanned::new(s, Num(1.0))),
        com: e.optional_or(r, "com", numbers, |s| zeros(s, 3)),
        inertia: e.optional_or(r, "inertia", numbers, |s| zeros(s, 6)),
        unreadable: false,
    };
    e.finish(r, &JOINT_KEYS);
    Spanned::new(node.span.clone(), j)
}

/// `n` zeros at `span`.
fn zeros(span: Range<usize>, n: usize) -> Nums {
    Spanned::new(span.clone(), vec![Spanned::new(span, Num(0.0)); n])
}

const TABLE_KEYS: [&str; 8] = ["name", "convention", "units", "gravity", "source", "base", "tool", "joint"];

/// Reads the file into its raw form and every problem of its shape, or says where and
/// why it is not TOML.
pub(super) fn read(source: &str) -> Result<(RawTable, Vec<Problem>), Problem> {
    let doc = ImDocument::parse(source).map_err(|e| syntax_error(source, &e))?;
    let root = Node::of(Any::Table(doc.as_table()), 0..0);
    let mut r = Reader::default();
    let mut e = root.entries(Place::ROOT).unwrap_or(Entries { place: Place::ROOT, span: 0..0, entries: Vec::new(), missing: Vec::new() });
    let mut joint_unreadable = false;
    let joints = match e.take("joint") {
        None => Vec::new(),
        Some(node) => match node.elements() {
            Some(rows) => rows.iter().enumerate().map(|(i, row)| joint(&mut r, i, row)).collect(),
            None => {
                r.wrong_type(&node, Place::ROOT.key("joint"), "an array of `[[joint]]` tables");
                joint_unreadable = true;
                Vec::new()
            }
        },
    };
    let raw = RawTable {
        name: e.required(&mut r, "name", string, String::new()),
        convention: e.required(&mut r, "convention", string, "standard".to_owned()),
        units: e.optional(&mut r, "units", units),
        gravity: e.optional(&mut r, "gravity", numbers),
        source: e.optional(&mut r, "source", spanned_string),
        base: e.optional(&mut r, "base", transform),
        tool: e.optional(&mut r, "tool", transform),
        joint: joints,
        joint_unreadable,
    };
    e.finish(&mut r, &TABLE_KEYS);
    Ok((raw, r.problems))
}

/// A TOML syntax error, naming the key of its line where it is in a value
/// (`` `limits`: invalid … ``); the parser's lines joined with `; `.
fn syntax_error(source: &str, e: &toml_edit::TomlError) -> Problem {
    let span = e.span().unwrap_or(0..0);
    let span = span.start.min(source.len())..span.end.min(source.len());
    let mut detail = e.message().trim_end().replace('\n', "; ");
    if detail.is_empty() {
        // The parser says nothing for some characters (a NUL in a comment).
        let found = source.get(span.start..).and_then(|rest| rest.chars().next());
        detail = found.map_or_else(|| "invalid TOML".to_owned(), |c| format!("invalid TOML: unexpected {c:?}"));
    }
    let key = line_key(source, span.start);
    let place = Place { key, ..Place::ROOT };
    Problem { span, message: place.say(detail), kind: LoadErrorKind::Syntax }
}

/// The bare key whose value `offset` lies in: that of its own line (after the `=`), or
/// of an earlier line whose value is still open there (a multi-line array).
fn line_key(source: &str, offset: usize) -> Option<&str> {
    let before = source.get(..offset)?;
    let mut end = before.len();
    loop {
        let start = before[..end].rfind('\n').map_or(0, |i| i + 1);
        if let Some(eq) = before[start..end].find('=') {
            let (key, value) = (before[start..start + eq].trim(), &before[start + eq + 1..]);
            let bare = !key.is_empty() && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
            let depth = |open, close| value.matches(open).count() > value.matches(close).count();
            let open = end == before.len() || depth('[', ']') || depth('{', '}');
            return (bare && open).then_some(key);
        }
        end = start.checked_sub(1)?;
    }
}
