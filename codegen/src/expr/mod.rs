//! The hash-consed expression DAG: every node lives once in one `Vec<Node>` in
//! topological order, created through a memo so equal subexpressions are one node.
//!
//! The constructors ([`Dag::add`], [`Dag::mul`], …) apply local rewrite rules (constant
//! folding, x·1, x·0, x + 0, negation into subtraction, a + (b − a) = b and its kin,
//! (z sin θ)² + (z cos θ)² = z², exact trig of multiples of π/2) and find a value
//! already built in another form (b − a for a − b, −k·x for k·x, b·(k a) for a·(k b));
//! each rule has a name, recorded in [`Dag::fired`] when it applies.
//! [`Dag::simplify`] goes further through the canonical polynomial form of `poly`.

use std::collections::HashMap;
use std::f64::consts::FRAC_PI_2;
use std::fmt;

use crate::settings::Settings;

mod cost;
mod diff;
mod names;
mod poly;
mod sexpr;

pub use cost::{Cost, OpCounts};

pub use sexpr::{var_name, ParseError};

/// The index of a node in its [`Dag`]; its `Display` (`t12`) is the name of the node's
/// `let` in emitted code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(u32);

impl Id {
    /// The id of the node at `index` in [`Dag::nodes`].
    #[must_use]
    pub fn from_index(index: usize) -> Self {
        Self(u32::try_from(index).unwrap_or(u32::MAX))
    }

    /// The node's position in [`Dag::nodes`].
    #[must_use]
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl fmt::Display for Id {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "t{}", self.0)
    }
}

/// A variable of an expression; indices count from 0 (printed from 1: `q1` is `Q(0)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Var {
    /// Joint position q_i.
    Q(u16),
    /// Joint velocity q̇_i.
    Qd(u16),
    /// Joint acceleration q̈_i.
    Qdd(u16),
    /// Joint torque (or force) τ_i.
    Tau(u16),
    /// A named model parameter p_i.
    Param(u16),
    /// Entry `4 r + c` of the top three rows of an IK target pose (r, c from 0): the
    /// rotation r_11 … r_33 and the position p_x, p_y, p_z.
    Target(u16),
    /// The closed-form solver's tolerance, 1000 ε of the scalar type (ε = 2.2e-16 for
    /// f64, 1.2e-7 for f32).
    Eps,
    /// The tolerance under which a vector counts as on an axis, its angle free: `Eps`, at
    /// most 1e-6 (the runtime's `closed_form::subproblems::on_axis`).
    AxisEps,
    /// The held joint's value q_free of `ik_all_free` (a 7-joint arm with one joint held).
    Free,
}

/// One node of the DAG; children are [`Id`]s of earlier nodes, sorted for the
/// commutative `Add` and `Mul`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, by the bit pattern of its f64 (never −0.0).
    Const(u64),
    /// A variable.
    Var(Var),
    /// a + b.
    Add(Id, Id),
    /// a − b.
    Sub(Id, Id),
    /// a · b.
    Mul(Id, Id),
    /// −a.
    Neg(Id),
    /// a / b.
    Div(Id, Id),
    /// √a.
    Sqrt(Id),
    /// sin of an angle.
    Sin(Id),
    /// cos of an angle.
    Cos(Id),
    /// atan2(y, x) of (y, x, a, b), taken as 0 when a ≤ 0 or b ≤ 0 (a free angle:
    /// a vector of subproblem 1 on the axis).
    Atan2(Id, Id, Id, Id),
    /// max(a, 0): a square root's argument that rounding pushed below 0.
    Max0(Id),
    /// `a` if c > 0, else `b`, of (c, a, b): the degenerate case of a subproblem.
    Select(Id, Id, Id),
}

/// Within this distance a constant is snapped to 0 or ±1, an angle to a multiple of π/2
/// ([`Settings::snap`]).
const SNAP: f64 = Settings::DEFAULT.snap;

/// `x` with values within `SNAP` of 0, ±1 made exact (and −0.0 made 0.0).
#[must_use]
pub fn snap(x: f64) -> f64 {
    [0.0, 1.0, -1.0].into_iter().find(|v| (x - v).abs() <= SNAP).unwrap_or(x)
}

/// (sin x, cos x), exact when x is within `SNAP` (relative) of a multiple of π/2.
#[must_use]
pub fn sin_cos_exact(x: f64) -> (f64, f64) {
    match quadrant(x) {
        (k, 0.0) => [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0)][k],
        _ => (snap(x.sin()), snap(x.cos())),
    }
}

/// The angle x as an exact (k mod 4)·π/2 when within `SNAP` of a multiple of π/2,
/// else x itself.
#[must_use]
pub fn snap_angle(x: f64) -> f64 {
    match quadrant(x) {
        (k, 0.0) => k as f64 * FRAC_PI_2,
        _ => x,
    }
}

/// x = k·π/2 + rest with k in 0..4 and |rest| ≤ π/4; rest is 0.0 when within [`SNAP`].
/// An odd multiple of π/4 rounds to the even quarter turn, so that rest = ±π/4 is its
/// own quadrant (k = 0): rounding half away from zero would split −π/4 as −π/2 + π/4
/// and π/4 as π/2 − π/4, and `trig` would turn between them for ever (the Panda's
/// hand, rz = −π/4, in a modified table).
fn quadrant(x: f64) -> (usize, f64) {
    let k = (x / FRAC_PI_2).round_ties_even();
    let rest = x - k * FRAC_PI_2;
    let rest = if rest.abs() <= SNAP * x.abs().max(1.0) { 0.0 } else { rest };
    (k.rem_euclid(4.0) as usize, rest)
}

/// atan2(y, x), 0 when a ≤ 0 or b ≤ 0: the runtime's `closed_form::atan2_or_zero`,
/// which the emitted code calls.
#[must_use]
pub fn atan2_or_zero(y: f64, x: f64, a: f64, b: f64) -> f64 {
    denavit_runtime::closed_form::atan2_or_zero(y, x, a, b)
}

/// The expression DAG.
#[derive(Clone, Debug, Default)]
pub struct Dag {
    nodes: Vec<Node>,
    memo: HashMap<Node, Id>,
    fired: Vec<&'static str>,
    derivatives: HashMap<(Id, Var), Id>,
    /// The values of named table cells, first named first, with their cells.
    cells: Vec<(u64, Vec<String>)>,
    /// Named derived quantities (`rho_sq`), first name of a value only.
    quantities: Vec<(u64, String)>,
}

impl Dag {
    /// An empty DAG.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// The nodes in topological (creation) order.
    #[must_use]
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The node of `id`.
    #[must_use]
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id.index()]
    }

    /// The names of the rewrite rules that have applied, each once, first use first.
    #[must_use]
    pub fn fired(&self) -> &[&'static str] {
        &self.fired
    }

    fn rule(&mut self, name: &'static str) {
        if !self.fired.contains(&name) {
            self.fired.push(name);
        }
    }

    /// The node, created if new (hash-consing: one node per distinct expression).
    pub fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.memo.get(&node) {
            return id;
        }
        let id = Id(u32::try_from(self.nodes.len()).unwrap_or(u32::MAX));
        self.nodes.push(node);
        self.memo.insert(node, id);
        id
    }

    /// The id of `node` if the DAG has it.
    #[must_use]
    pub fn find(&self, node: Node) -> Option<Id> {
        self.memo.get(&node).copied()
    }

    /// The constant x, within [`SNAP`] of ±1 made ±1 (and −0.0 made 0.0). Not snapped
    /// to 0: a constant is a product of a table's lengths as often as not, and the
    /// products of a 1-mm arm (the PUMA's a2 d3 a3 d4 ≈ 6e-17 m⁴) are not zero. A sum
    /// that cancels to rounding is made 0 where it is folded ([`Dag::add`]); the
    /// generator's leaves are snapped where they are made ([`snap`], [`sin_cos_exact`]).
    pub fn constant(&mut self, x: f64) -> Id {
        let x = [1.0, -1.0].into_iter().find(|v| (x - v).abs() <= SNAP).unwrap_or(x);
        self.intern(Node::Const((x + 0.0).to_bits()))
    }

    /// The folded sum x + y: 0 where it cancels to within [`SNAP`] of its terms.
    fn folded_sum(&mut self, x: f64, y: f64) -> Id {
        let sum = x + y;
        let zero = sum.abs() <= SNAP * x.abs().max(y.abs());
        self.constant(if zero { 0.0 } else { sum })
    }

    /// Records that the table cell `cell` (`a1`, `d3`) holds the value x, so that the
    /// emitted code names the constant x after it; a value that several cells hold is
    /// named after all of them (`a2_d4`), and 0 and ±1 are never named. No node is
    /// created: the DAG's structure does not depend on the names.
    pub fn name_cell(&mut self, x: f64, cell: String) {
        let x = snap(x);
        if ![0.0, 1.0, -1.0].contains(&x) {
            let bits = x.to_bits();
            let at = match self.cells.iter().position(|(b, _)| *b == bits) {
                Some(at) => at,
                None => {
                    self.cells.push((bits, Vec::new()));
                    self.cells.len() - 1
                }
            };
            let names = &mut self.cells[at].1;
            if !names.contains(&cell) {
                names.push(cell);
            }
        }
    }

    /// Records that the value x is the derived quantity `name` (`rho_sq`: the ρ² of a
    /// subproblem), for the emitted code to name the constant x after it when no table
    /// cell holds x; the first name of a value stays. No node is created.
    pub fn name_quantity(&mut self, x: f64, name: &str) {
        let x = snap(x);
        if ![0.0, 1.0, -1.0].contains(&x) && !self.quantities.iter().any(|(b, _)| *b == x.to_bits()) {
            self.quantities.push((x.to_bits(), name.to_owned()));
        }
    }

    /// The variable v.
    pub fn var(&mut self, v: Var) -> Id {
        self.intern(Node::Var(v))
    }

    /// The value of a constant node.
    #[must_use]
    pub fn as_const(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(b) => Some(f64::from_bits(b)),
            _ => None,
        }
    }

    fn is(&self, id: Id, x: f64) -> bool {
        self.as_const(id) == Some(x)
    }

    /// (k, x) of a product k·x with a constant k (either child: children are sorted
    /// by id, not by kind).
    fn scaled(&self, id: Id) -> Option<(Id, Id)> {
        match self.node(id) {
            Node::Mul(a, b) if self.as_const(a).is_some() => Some((a, b)),
            Node::Mul(a, b) if self.as_const(b).is_some() => Some((b, a)),
            _ => None,
        }
    }

    fn negated(&self, id: Id) -> Option<Id> {
        match self.node(id) {
            Node::Neg(x) => Some(x),
            _ => None,
        }
    }

    /// a + b.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b)) {
            self.rule("fold-add");
            return self.folded_sum(x, y);
        }
        if self.is(a, 0.0) || self.is(b, 0.0) {
            self.rule("add-zero");
            return if self.is(a, 0.0) { b } else { a };
        }
        if let Some(y) = self.negated(b) {
            self.rule("add-neg-is-sub");
            return self.sub(a, y);
        }
        if let Some(x) = self.negated(a) {
            self.rule("add-neg-is-sub");
            return self.sub(b, x);
        }
        if a == b {
            self.rule("add-self");
            let two = self.constant(2.0);
            return self.mul(two, a);
        }
        // a + (x − a) = x.
        for (a, b) in [(a, b), (b, a)] {
            if let Node::Sub(x, y) = self.node(b) {
                if y == a {
                    self.rule("add-cancels-sub");
                    return x;
                }
            }
        }
        if let Some(z) = self.pythagoras_of_squares(a, b) {
            self.rule("pythagoras-of-squares");
            return match z {
                Some(z) => self.mul(z, z),
                None => self.constant(1.0),
            };
        }
        self.intern(Node::Add(a.min(b), a.max(b)))
    }

    /// a − b.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b)) {
            self.rule("fold-sub");
            return self.folded_sum(x, -y);
        }
        if a == b {
            self.rule("sub-self");
            return self.constant(0.0);
        }
        if self.is(b, 0.0) {
            self.rule("sub-zero");
            return a;
        }
        if self.is(a, 0.0) {
            self.rule("zero-sub");
            return self.neg(b);
        }
        if let Some(y) = self.negated(b) {
            self.rule("sub-neg-is-add");
            return self.add(a, y);
        }
        if let Some(x) = self.negated(a) {
            self.rule("neg-sub-is-neg-add");
            let s = self.add(x, b);
            return self.neg(s);
        }
        // (x + y) − y = x, (x − y) − x = −y.
        match self.node(a) {
            Node::Add(x, y) if x == b || y == b => {
                self.rule("sub-cancels-add");
                return if y == b { x } else { y };
            }
            Node::Sub(x, y) if x == b => {
                self.rule("sub-cancels-sub");
                return self.neg(y);
            }
            _ => {}
        }
        // a − (a + y) = −y, a − (a − y) = y.
        match self.node(b) {
            Node::Add(x, y) if x == a || y == a => {
                self.rule("sub-cancels-add");
                return self.neg(if x == a { y } else { x });
            }
            Node::Sub(x, y) if x == a => {
                self.rule("sub-cancels-sub");
                return y;
            }
            _ => {}
        }
        // b − a exists: a − b is its negation (interned as is: `neg` would turn it
        // back into a subtraction), which the users' rules fold into theirs.
        if let Some(ba) = self.find(Node::Sub(b, a)) {
            self.rule("sub-is-neg-of-reversed");
            return self.intern(Node::Neg(ba));
        }
        self.intern(Node::Sub(a, b))
    }

    /// −a.
    pub fn neg(&mut self, a: Id) -> Id {
        match self.node(a) {
            Node::Const(b) => {
                self.rule("fold-neg");
                self.constant(-f64::from_bits(b))
            }
            Node::Neg(x) => {
                self.rule("neg-neg");
                x
            }
            Node::Sub(x, y) => {
                self.rule("neg-sub");
                self.sub(y, x)
            }
            _ => match self.scaled(a) {
                Some((k, x)) => {
                    self.rule("neg-into-constant");
                    let nk = self.neg(k);
                    self.mul(nk, x)
                }
                None => self.intern(Node::Neg(a)),
            },
        }
    }

    /// a · b.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        let (ka, kb) = (self.as_const(a), self.as_const(b));
        if let (Some(x), Some(y)) = (ka, kb) {
            self.rule("fold-mul");
            return self.constant(x * y);
        }
        let (k, x) = match (ka, kb) {
            (Some(k), _) => (k, b),
            (_, Some(k)) => (k, a),
            _ => return self.mul_terms(a, b),
        };
        self.mul_constant(k, x)
    }

    fn mul_constant(&mut self, k: f64, x: Id) -> Id {
        if k == 0.0 {
            self.rule("mul-zero");
            return self.constant(0.0);
        }
        if k == 1.0 {
            self.rule("mul-one");
            return x;
        }
        if k == -1.0 {
            self.rule("mul-minus-one");
            return self.neg(x);
        }
        if let Some((c, y)) = self.scaled(x) {
            self.rule("mul-constants-together");
            let kc = self.constant(k * self.as_const(c).unwrap_or(1.0));
            return self.mul(kc, y);
        }
        match self.node(x) {
            Node::Neg(y) => {
                self.rule("mul-neg-out");
                let ky = self.mul_constant(k, y);
                self.neg(ky)
            }
            _ => {
                // (−k)·x exists: k·x is its negation (interned as is, as for
                // `sub-is-neg-of-reversed`), which the users' rules fold into theirs.
                let opposite = self.find(Node::Const((-k).to_bits()));
                if let Some(m) = opposite.and_then(|nk| self.find(Node::Mul(nk.min(x), nk.max(x)))) {
                    self.rule("mul-is-neg-of-opposite-constant");
                    return self.intern(Node::Neg(m));
                }
                let kk = self.constant(k);
                self.intern(Node::Mul(kk.min(x), kk.max(x)))
            }
        }
    }

    fn mul_terms(&mut self, a: Id, b: Id) -> Id {
        if let Some(x) = self.negated(a) {
            self.rule("mul-neg-out");
            let m = self.mul(x, b);
            return self.neg(m);
        }
        if let Some(y) = self.negated(b) {
            self.rule("mul-neg-out");
            let m = self.mul(a, y);
            return self.neg(m);
        }
        // a·(k·y) where y·(k·a) exists: that node (one value, one node).
        for (x, ky) in [(a, b), (b, a)] {
            let Some((k, y)) = self.scaled(ky) else { continue };
            let found = self.find(Node::Mul(k.min(x), k.max(x))).and_then(|kx| self.find(Node::Mul(kx.min(y), kx.max(y))));
            if let Some(m) = found {
                self.rule("mul-reassociates-to-existing");
                return m;
            }
        }
        self.intern(Node::Mul(a.min(b), a.max(b)))
    }

    /// `Some(z)` when a + b is (z sin θ)² + (z cos θ)² (in either order), `Some(None)`
    /// when it is sin² θ + cos² θ: the squared norm of a vector turned by θ.
    fn pythagoras_of_squares(&self, a: Id, b: Id) -> Option<Option<Id>> {
        let square = |x: Id| match self.node(x) {
            Node::Mul(p, q) if p == q => Some(p),
            _ => None,
        };
        // (angle, is_cos, z) of z·sin θ or z·cos θ, or of sin θ, cos θ alone (z = 1).
        let part = |x: Id| -> Option<(Id, bool, Option<Id>)> {
            let trig = |t: Id| match self.node(t) {
                Node::Sin(th) => Some((th, false)),
                Node::Cos(th) => Some((th, true)),
                _ => None,
            };
            if let Some((th, c)) = trig(x) {
                return Some((th, c, None));
            }
            let Node::Mul(p, q) = self.node(x) else { return None };
            trig(p).map(|(th, c)| (th, c, Some(q))).or_else(|| trig(q).map(|(th, c)| (th, c, Some(p))))
        };
        let (x, y) = (square(a)?, square(b)?);
        let ((tx, cx, zx), (ty, cy, zy)) = (part(x)?, part(y)?);
        if tx != ty || cx == cy || zx != zy {
            return None;
        }
        Some(zx)
    }

    /// a / b.
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        match (self.as_const(a), self.as_const(b)) {
            (Some(x), Some(y)) if y != 0.0 => {
                self.rule("fold-div");
                self.constant(x / y)
            }
            (Some(0.0), _) => {
                self.rule("zero-div");
                a
            }
            (_, Some(1.0)) => {
                self.rule("div-one");
                a
            }
            _ => self.intern(Node::Div(a, b)),
        }
    }

    /// √a.
    pub fn sqrt(&mut self, a: Id) -> Id {
        match self.as_const(a) {
            Some(x) if x >= 0.0 => {
                self.rule("fold-sqrt");
                self.constant(x.sqrt())
            }
            _ => self.intern(Node::Sqrt(a)),
        }
    }

    /// atan2(y, x), 0 when a ≤ 0 or b ≤ 0 (the free angle of a degenerate pose).
    pub fn atan2(&mut self, y: Id, x: Id, a: Id, b: Id) -> Id {
        match [y, x, a, b].map(|i| self.as_const(i)) {
            [Some(y), Some(x), Some(a), Some(b)] => {
                self.rule("fold-atan2");
                self.constant(atan2_or_zero(y, x, a, b))
            }
            _ => self.intern(Node::Atan2(y, x, a, b)),
        }
    }

    /// `a` if c > 0, else `b`.
    pub fn select(&mut self, c: Id, a: Id, b: Id) -> Id {
        match self.as_const(c) {
            Some(x) => {
                self.rule("fold-select");
                if x > 0.0 {
                    a
                } else {
                    b
                }
            }
            None if a == b => a,
            None => self.intern(Node::Select(c, a, b)),
        }
    }

    /// max(a, 0).
    pub fn max0(&mut self, a: Id) -> Id {
        match self.as_const(a) {
            Some(x) => {
                self.rule("fold-max0");
                self.constant(x.max(0.0))
            }
            None => self.intern(Node::Max0(a)),
        }
    }

    /// sin a; exact for constants near multiples of π/2, and sin(x + kπ/2) becomes
    /// ±sin x or ±cos x.
    pub fn sin(&mut self, a: Id) -> Id {
        self.trig(a, false)
    }

    /// cos a; exact as [`Dag::sin`].
    pub fn cos(&mut self, a: Id) -> Id {
        self.trig(a, true)
    }

    fn trig(&mut self, a: Id, cos: bool) -> Id {
        if let Some(x) = self.as_const(a) {
            self.rule("trig-exact");
            let (s, c) = sin_cos_exact(x);
            return self.constant(if cos { c } else { s });
        }
        if let Some((x, k)) = self.split_offset(a) {
            if let (q @ 1..=3, rest) = quadrant(k) {
                self.rule("trig-quarter-turn");
                let r = self.constant(rest);
                let base = self.add(x, r);
                // sin(x + qπ/2) and cos(x + qπ/2) by q: (s, c), (c, −s), (−s, −c), (−c, s).
                let (use_cos, negate) = [(false, false), (true, false), (false, true), (true, true)]
                    [(q + usize::from(cos)) % 4];
                let t = self.trig(base, use_cos);
                return if negate { self.neg(t) } else { t };
            }
        }
        self.intern(if cos { Node::Cos(a) } else { Node::Sin(a) })
    }

    /// a = x + k with a constant k.
    fn split_offset(&self, a: Id) -> Option<(Id, f64)> {
        match self.node(a) {
            Node::Add(x, y) => match (self.as_const(x), self.as_const(y)) {
                (Some(k), _) => Some((y, k)),
                (_, Some(k)) => Some((x, k)),
                _ => None,
            },
            _ => None,
        }
    }

    /// The values of all nodes, in node order, with the variables' values from `vars`.
    pub fn values(&self, vars: &dyn Fn(Var) -> f64) -> Vec<f64> {
        let mut v: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let x = |i: Id| v[i.index()];
            let value = match *node {
                Node::Const(b) => f64::from_bits(b),
                Node::Var(var) => vars(var),
                Node::Add(a, b) => x(a) + x(b),
                Node::Sub(a, b) => x(a) - x(b),
                Node::Mul(a, b) => x(a) * x(b),
                Node::Neg(a) => -x(a),
                Node::Div(a, b) => x(a) / x(b),
                Node::Sqrt(a) => x(a).sqrt(),
                Node::Sin(a) => x(a).sin(),
                Node::Cos(a) => x(a).cos(),
                Node::Atan2(y, b, p, q) => atan2_or_zero(x(y), x(b), x(p), x(q)),
                Node::Max0(a) => x(a).max(0.0),
                Node::Select(c, a, b) => {
                    if x(c) > 0.0 {
                        x(a)
                    } else {
                        x(b)
                    }
                }
            };
            v.push(value);
        }
        v
    }

    /// The value of `id` with the variables' values from `vars`.
    pub fn eval(&self, id: Id, vars: &dyn Fn(Var) -> f64) -> f64 {
        self.values(vars).get(id.index()).copied().unwrap_or(f64::NAN)
    }

    /// The node's children.
    #[must_use]
    pub fn children(&self, id: Id) -> Vec<Id> {
        match self.node(id) {
            Node::Const(_) | Node::Var(_) => vec![],
            Node::Neg(a) | Node::Sqrt(a) | Node::Sin(a) | Node::Cos(a) | Node::Max0(a) => vec![a],
            Node::Atan2(y, x, a, b) => vec![y, x, a, b],
            Node::Select(c, a, b) => vec![c, a, b],
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => vec![a, b],
        }
    }

    /// Which nodes the `roots` depend on (dead-code elimination), by node index.
    #[must_use]
    pub fn live(&self, roots: &[Id]) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        for r in roots {
            live[r.index()] = true;
        }
        for i in (0..self.nodes.len()).rev() {
            if live[i] {
                for c in self.children(Id(i as u32)) {
                    live[c.index()] = true;
                }
            }
        }
        live
    }
}
