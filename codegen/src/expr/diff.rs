//! Symbolic differentiation on the DAG, memoised per (node, variable) so that the
//! derivatives of expressions sharing subexpressions share theirs.

use super::{Dag, Id, Node, Var};

impl Dag {
    /// ∂e/∂v for the expression `id`: sums, products and quotients by the usual rules,
    /// ∂ sin a = cos a ∂a, ∂ cos a = −sin a ∂a, ∂√a = ∂a / (2√a),
    /// ∂ atan2(y, x) = (x ∂y − y ∂x) / (x² + y²), ∂ max(a, 0) = ∂a (where a > 0).
    pub fn diff(&mut self, id: Id, v: Var) -> Id {
        if let Some(&d) = self.derivatives.get(&(id, v)) {
            return d;
        }
        let d = match self.node(id) {
            Node::Const(_) => self.constant(0.0),
            Node::Var(w) => self.constant(if w == v { 1.0 } else { 0.0 }),
            Node::Add(a, b) => {
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                self.add(da, db)
            }
            Node::Sub(a, b) => {
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                self.sub(da, db)
            }
            Node::Neg(a) => {
                let da = self.diff(a, v);
                self.neg(da)
            }
            Node::Mul(a, b) => {
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                let (x, y) = (self.mul(da, b), self.mul(a, db));
                self.add(x, y)
            }
            Node::Div(a, b) => {
                // (a/b)' = (a' − (a/b) b') / b.
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                let t = self.mul(id, db);
                let num = self.sub(da, t);
                self.div(num, b)
            }
            Node::Sqrt(a) => {
                let da = self.diff(a, v);
                let two = self.constant(2.0);
                let den = self.mul(two, id);
                self.div(da, den)
            }
            Node::Sin(a) => {
                let da = self.diff(a, v);
                let c = self.cos(a);
                self.mul(c, da)
            }
            Node::Cos(a) => {
                let da = self.diff(a, v);
                let s = self.sin(a);
                let ns = self.neg(s);
                self.mul(ns, da)
            }
            Node::Atan2(y, x, ..) => {
                // ∂ atan2(y, x) = (x ∂y − y ∂x) / (x² + y²).
                let (dy, dx) = (self.diff(y, v), self.diff(x, v));
                let (a, b) = (self.mul(x, dy), self.mul(y, dx));
                let num = self.sub(a, b);
                let (xx, yy) = (self.mul(x, x), self.mul(y, y));
                let den = self.add(xx, yy);
                self.div(num, den)
            }
            Node::Max0(a) => self.diff(a, v),
            Node::Select(c, a, b) => {
                let (da, db) = (self.diff(a, v), self.diff(b, v));
                self.select(c, da, db)
            }
        };
        self.derivatives.insert((id, v), d);
        d
    }
}

impl Dag {
    /// The expressions `roots` with each variable v for which `with(v)` is `Some(e)`
    /// replaced by e: every node that depends on such a variable rebuilt through the
    /// constructors (so folded and shared as any other), the rest kept. This evaluates a
    /// partial derivative at a point given by other nodes, e.g. ∂τ/∂q (q̈ held fixed) at
    /// q̈ = FD(q, q̇, τ), which differentiating τ(q, q̇, FD(…)) would not give.
    pub fn substitute(&mut self, roots: &[Id], with: &dyn Fn(Var) -> Option<Id>) -> Vec<Id> {
        let live = self.live(roots);
        let mut map: Vec<Id> = (0..live.len()).map(Id::from_index).collect();
        for (i, _) in live.iter().enumerate().filter(|(_, &l)| l) {
            let id = Id::from_index(i);
            let node = self.node(id);
            let m = |x: Id| map[x.index()];
            let changed = self.children(id).into_iter().any(|c| m(c) != c);
            map[i] = match node {
                Node::Var(v) => with(v).unwrap_or(id),
                _ if !changed => id,
                Node::Const(_) => id,
                Node::Add(a, b) => self.add(m(a), m(b)),
                Node::Sub(a, b) => self.sub(m(a), m(b)),
                Node::Mul(a, b) => self.mul(m(a), m(b)),
                Node::Div(a, b) => self.div(m(a), m(b)),
                Node::Neg(a) => self.neg(m(a)),
                Node::Sqrt(a) => self.sqrt(m(a)),
                Node::Sin(a) => self.sin(m(a)),
                Node::Cos(a) => self.cos(m(a)),
                Node::Max0(a) => self.max0(m(a)),
                Node::Atan2(y, x, a, b) => self.atan2(m(y), m(x), m(a), m(b)),
                Node::Select(c, a, b) => self.select(m(c), m(a), m(b)),
            };
        }
        roots.iter().map(|r| map[r.index()]).collect()
    }
}
