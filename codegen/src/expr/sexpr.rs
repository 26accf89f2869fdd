//! S-expressions of the DAG, so tests read like algebra: `(+ (* a1 (cos q1)) q3)`.
//!
//! Grammar: a number, a variable (`q1`, `qd1`, `qdd1`, `p1`, counting from 1), or
//! `(op arg…)` with `op` one of `+` `*` (n-ary), `-` (negation or difference), `/`,
//! `sqrt`, `sin`, `cos`.

use std::fmt;

use super::{Dag, Id, Node, Var};

/// Why an s-expression did not parse.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ParseError {
    /// The text ended inside an expression.
    UnexpectedEnd,
    /// A token that is not a number, variable or operator.
    UnknownToken(String),
    /// An operator with the wrong number of arguments.
    Arity(String),
    /// Text after the expression.
    Trailing(String),
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnexpectedEnd => write!(f, "unexpected end of expression"),
            Self::UnknownToken(t) => write!(f, "unknown token `{t}`"),
            Self::Arity(op) => write!(f, "wrong number of arguments to `{op}`"),
            Self::Trailing(t) => write!(f, "unexpected `{t}` after the expression"),
        }
    }
}

impl std::error::Error for ParseError {}

fn tokens(text: &str) -> Vec<String> {
    text.replace('(', " ( ").replace(')', " ) ").split_whitespace().map(str::to_owned).collect()
}

fn variable(t: &str) -> Option<Var> {
    let index = |rest: &str| rest.parse::<u16>().ok().filter(|&i| i >= 1).map(|i| i - 1);
    [("qdd", Var::Qdd as fn(u16) -> Var), ("qd", Var::Qd), ("q", Var::Q), ("tau", Var::Tau), ("p", Var::Param)]
        .into_iter()
        .find_map(|(prefix, make)| t.strip_prefix(prefix).and_then(index).map(make))
}

impl Dag {
    /// Parses an s-expression into this DAG (through the simplifying constructors).
    ///
    /// # Errors
    /// A [`ParseError`] naming what is wrong.
    pub fn parse(&mut self, text: &str) -> Result<Id, ParseError> {
        let toks = tokens(text);
        let mut pos = 0;
        let id = self.parse_at(&toks, &mut pos)?;
        match toks.get(pos) {
            None => Ok(id),
            Some(t) => Err(ParseError::Trailing(t.clone())),
        }
    }

    fn parse_at(&mut self, toks: &[String], pos: &mut usize) -> Result<Id, ParseError> {
        let t = toks.get(*pos).ok_or(ParseError::UnexpectedEnd)?;
        *pos += 1;
        if t != "(" {
            if let Some(v) = variable(t) {
                return Ok(self.var(v));
            }
            return t.parse::<f64>().map(|x| self.constant(x)).map_err(|_| ParseError::UnknownToken(t.clone()));
        }
        let op = toks.get(*pos).ok_or(ParseError::UnexpectedEnd)?.clone();
        *pos += 1;
        let mut args = Vec::new();
        while toks.get(*pos).ok_or(ParseError::UnexpectedEnd)? != ")" {
            args.push(self.parse_at(toks, pos)?);
        }
        *pos += 1;
        self.apply(&op, &args)
    }

    fn apply(&mut self, op: &str, args: &[Id]) -> Result<Id, ParseError> {
        let arity = || ParseError::Arity(op.to_owned());
        let fold = |dag: &mut Self, f: fn(&mut Self, Id, Id) -> Id| {
            let (&first, rest) = args.split_first().ok_or_else(arity)?;
            Ok(rest.iter().fold(first, |acc, &x| f(dag, acc, x)))
        };
        match (op, args) {
            ("+", _) => fold(self, Self::add),
            ("*", _) => fold(self, Self::mul),
            ("-", [a]) => Ok(self.neg(*a)),
            ("-", [a, b]) => Ok(self.sub(*a, *b)),
            ("/", [a, b]) => Ok(self.div(*a, *b)),
            ("sqrt", [a]) => Ok(self.sqrt(*a)),
            ("sin", [a]) => Ok(self.sin(*a)),
            ("cos", [a]) => Ok(self.cos(*a)),
            ("-" | "/" | "sqrt" | "sin" | "cos", _) => Err(arity()),
            _ => Err(ParseError::UnknownToken(op.to_owned())),
        }
    }

    /// The s-expression of `id`, with chains of `+` and `*` flattened.
    #[must_use]
    pub fn print(&self, id: Id) -> String {
        let mut out = String::new();
        self.print_into(id, &mut out);
        out
    }

    fn print_into(&self, id: Id, out: &mut String) {
        let call = |op: &str, args: &[Id], out: &mut String| {
            out.push('(');
            out.push_str(op);
            for &a in args {
                out.push(' ');
                self.print_into(a, out);
            }
            out.push(')');
        };
        match self.node(id) {
            Node::Const(b) => out.push_str(&f64::from_bits(b).to_string()),
            Node::Var(v) => out.push_str(&var_name(v)),
            Node::Add(..) => call("+", &self.chain(id, true), out),
            Node::Mul(..) => call("*", &self.chain(id, false), out),
            Node::Sub(a, b) => call("-", &[a, b], out),
            Node::Neg(a) => call("-", &[a], out),
            Node::Div(a, b) => call("/", &[a, b], out),
            Node::Sqrt(a) => call("sqrt", &[a], out),
            Node::Sin(a) => call("sin", &[a], out),
            Node::Cos(a) => call("cos", &[a], out),
            Node::Atan2(y, x, a, b) => call("atan2", &[y, x, a, b], out),
            Node::Max0(a) => call("max0", &[a], out),
            Node::Select(c, a, b) => call("select", &[c, a, b], out),
        }
    }

    /// The operands of a chain of `Add` (or `Mul`) nodes, left to right.
    fn chain(&self, id: Id, add: bool) -> Vec<Id> {
        match (self.node(id), add) {
            (Node::Add(a, b), true) | (Node::Mul(a, b), false) => {
                let mut v = self.chain(a, add);
                v.extend(self.chain(b, add));
                v
            }
            _ => vec![id],
        }
    }
}

/// `q1`, `qd1`, `qdd1`, `tau1`, `p1` (counting from 1).
#[must_use]
pub fn var_name(v: Var) -> String {
    match v {
        Var::Q(i) => format!("q{}", i + 1),
        Var::Qd(i) => format!("qd{}", i + 1),
        Var::Qdd(i) => format!("qdd{}", i + 1),
        Var::Tau(i) => format!("tau{}", i + 1),
        Var::Param(i) => format!("p{}", i + 1),
        Var::Target(i) => target_name(i).to_owned(),
        Var::Eps => "eps".to_owned(),
        Var::AxisEps => "axis_eps".to_owned(),
        Var::Free => "q_free".to_owned(),
    }
}

/// The name of target entry `4 r + c`: `r11` … `r33`, `px`, `py`, `pz`.
#[must_use]
fn target_name(i: u16) -> &'static str {
    const NAMES: [&str; 12] = ["r11", "r12", "r13", "px", "r21", "r22", "r23", "py", "r31", "r32", "r33", "pz"];
    NAMES.get(usize::from(i)).copied().unwrap_or("target")
}
