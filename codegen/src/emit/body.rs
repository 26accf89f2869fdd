//! One generated function's body: the `let` list of the DAG nodes its outputs depend on
//! (dead-code elimination), part by part, with the lecture's names.
//!
//! - Constants first, named after their table cell (`let a1: T = convert(0.125);`), a
//!   derived one after what it is (`rho_sq`, `neg_d3`: [`Dag::constant_name`]), the
//!   rest `k1`, `k2`, … in order of first use.
//! - Sine and cosine of every angle computed from the inputs alone in one call,
//!   `let ([s1, s12], [c1, c12]) = sin_cos_all([q[0], q12]);` (`q12` the sum
//!   q1 + q2), before the rest; `let ([sa], [ca]) = sin_cos_all([a]);` for
//!   another angle (one that depends on a sine or cosine, in inverse kinematics).
//! - The atan2 of the closed-form IK level by level, each level in one call,
//!   `let [t3, t8] = trig::atan2_or_zero_all([[y3, x3, a3, b3], …]);`, and the sin_cos
//!   of the angles computed from them likewise, after the nodes their arguments read and
//!   before those that read their results.
//! - A node used once, by an arithmetic node of the same part, is written inside that
//!   node's expression (parenthesised as the DAG nests it, so the arithmetic is the
//!   same): the SCARA's position reads `let px = a1 * c1 + a2 * c12;`.
//! - Outputs that are a named quantity get its name (`px`, `r11`, `piv1`); the other
//!   temporaries are `t1`, `t2`, … in emission order, so that a small change of the
//!   table gives a small diff.

use std::collections::HashMap;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote, ToTokens};

use crate::expr::{Dag, Id, Node, Var};
use crate::functions::{Function, Part};

/// Where a lecture quantity starts in a generated function: a `// label` line goes
/// before the statement that contains `binding` (`let t17 =`, `sin_cos_all([t3]);`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Section {
    /// The generated method (`fk`, `jacobian`, `try_forward_dynamics`, …).
    pub function: &'static str,
    /// Text of the first statement of the quantity, as prettyplease prints it.
    pub binding: String,
    /// The quantity, in the lecture's names (`K(q): position`).
    pub label: String,
}

/// The statements of one generated function and the names of its nodes.
pub(crate) struct Body<'a> {
    dag: &'a Dag,
    names: HashMap<Id, Ident>,
    inlined: Vec<bool>,
    constants: Vec<Id>,
    reads: Vec<&'static str>,
    statements: Vec<TokenStream>,
    sections: Vec<Section>,
    /// The sines and cosines of the inputs' angles from the joints' `cs[i] = [cos q_i,
    /// sin q_i]` by the addition formulas, instead of `sin_cos_all` ([`Body::from_cos_sin`]).
    cos_sin: bool,
}

/// The most `let` statements a function is written with one by one; longer ones are
/// grouped by level ([`Body::grouped`]). Every robot of `robots/` stays below (the
/// longest, the Panda's Coriolis matrix, has 857).
const MAX_LETS: usize = 2000;

/// Names of the generated functions' other locals and parameters, which no constant
/// takes (nor the names the functions import, [`super::IMPORTS`]).
const RESERVED: [&str; 13] = ["q", "qd", "qdd", "tau", "target", "eps", "axis_eps", "q_free", "cs", "out", "accept", "positive", "self"];

/// One statement of [`levels`]: a node's `let`, a batch of atan2 nodes, or the sin and
/// cos of a batch of angles.
enum Step {
    Node(usize, Id),
    Atan2(Vec<Id>),
    SinCos(Vec<Id>),
}

/// `nodes` in an order that evaluates the atan2 of each level in one batch, and the
/// sin_cos of each level's angles in another: the level of an atan2 or a sin or cos is
/// one more than the highest level among the nodes it reads, that of another node the
/// highest; level 0's other nodes, then level 1's atan2 batch, its sin_cos batch and its
/// other nodes, and so on, each in the given (topological) order. (The closed-form IK
/// computes the wrist's middle angle from an atan2, and the others from its sine and
/// cosine.)
fn levels(dag: &Dag, nodes: &[(usize, Id)]) -> Vec<Step> {
    let is_atan2 = |id: Id| matches!(dag.node(id), Node::Atan2(..));
    if !nodes.iter().any(|&(_, id)| matches!(dag.node(id), Node::Atan2(..) | Node::Sin(_) | Node::Cos(_))) {
        return nodes.iter().map(|&(p, id)| Step::Node(p, id)).collect();
    }
    // The sin_cos of `nodes` (not those of the inputs' angles, already emitted).
    let batched: std::collections::HashSet<Id> = nodes.iter().filter_map(|&(_, id)| match dag.node(id) {
        Node::Sin(a) | Node::Cos(a) => Some(a),
        _ => None,
    }).collect();
    let is_trig = |id: Id| matches!(dag.node(id), Node::Sin(a) | Node::Cos(a) if batched.contains(&a));
    let mut level = vec![0_usize; dag.nodes().len()];
    for i in 0..level.len() {
        let id = Id::from_index(i);
        let below = dag.children(id).into_iter().map(|c| level[c.index()]).max().unwrap_or(0);
        level[i] = below + usize::from(is_atan2(id) || is_trig(id));
    }
    let top = nodes.iter().map(|(_, id)| level[id.index()]).max().unwrap_or(0);
    let mut out = Vec::new();
    for l in 0..=top {
        let at: Vec<Id> = nodes.iter().map(|&(_, id)| id).filter(|id| level[id.index()] == l).collect();
        let atan2: Vec<Id> = at.iter().copied().filter(|&id| is_atan2(id)).collect();
        let angles: Vec<Id> = at.iter().filter_map(|&id| match dag.node(id) {
            Node::Sin(a) | Node::Cos(a) => Some(a),
            _ => None,
        }).collect();
        if !atan2.is_empty() {
            out.push(Step::Atan2(atan2));
        }
        if !angles.is_empty() {
            out.push(Step::SinCos(angles));
        }
        out.extend(nodes.iter().filter(|&&(_, id)| level[id.index()] == l && !is_atan2(id) && !is_trig(id)).map(|&(p, id)| Step::Node(p, id)));
    }
    out
}

/// Binding strength of a node's expression: `if … else …` 0, sums 1, products 2,
/// negation 3, atoms 4.
fn precedence(node: Node) -> u8 {
    match node {
        Node::Select(..) => 0,
        Node::Add(..) | Node::Sub(..) => 1,
        Node::Mul(..) | Node::Div(..) => 2,
        Node::Neg(_) => 3,
        _ => 4,
    }
}

fn is_arithmetic(node: Node) -> bool {
    matches!(node, Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Neg(_) | Node::Div(..) | Node::Sqrt(_) | Node::Max0(_) | Node::Atan2(..) | Node::Select(..))
}

/// The nodes a statement is emitted for, part by part: each part's live nodes that no
/// earlier part needs, in node order (a topological order, since a part's nodes need
/// only nodes of its own or earlier parts). Constants and variables are left out, and a
/// `sin_cos` pair is emitted at the first of its two nodes.
fn schedule(dag: &Dag, parts: &[Part]) -> Vec<(usize, Id)> {
    let mut done = vec![false; dag.nodes().len()];
    let mut paired = std::collections::BTreeSet::new();
    let mut out = Vec::new();
    for (p, part) in parts.iter().enumerate() {
        for (i, live) in dag.live(&part.roots).into_iter().enumerate() {
            if !live || done[i] {
                continue;
            }
            done[i] = true;
            let emits = match dag.node(Id::from_index(i)) {
                Node::Const(_) | Node::Var(_) => false,
                Node::Sin(a) | Node::Cos(a) => paired.insert(a),
                _ => true,
            };
            if emits {
                out.push((p, Id::from_index(i)));
            }
        }
    }
    out
}

/// Which scheduled nodes are written inside the expression of their one user: arithmetic
/// nodes, not outputs, not angle sums and not atan2 (each is one lane of a batch), used
/// once by an arithmetic node of the same part.
fn inlined(dag: &Dag, order: &[(usize, Id)], roots: &[Id]) -> Vec<bool> {
    let n = dag.nodes().len();
    let (mut users, mut part, mut out) = (vec![Vec::new(); n], vec![usize::MAX; n], vec![false; n]);
    for &(p, id) in order {
        part[id.index()] = p;
        dag.children(id).into_iter().for_each(|c| users[c.index()].push(id));
    }
    for &(p, id) in order {
        let single = match users[id.index()].as_slice() {
            [user] => is_arithmetic(dag.node(*user)) && part[user.index()] == p,
            _ => false,
        };
        let batched = matches!(dag.node(id), Node::Atan2(..));
        out[id.index()] = single && is_arithmetic(dag.node(id)) && !batched && !roots.contains(&id) && angle_label(dag, id).is_none();
    }
    out
}

/// The label of an angle that is a sum of joint variables: its joints in order, `12` for
/// q1 + q2, `233` for q2 + 2 q3 (`1_10` past joint 9); else `None`.
fn angle_label(dag: &Dag, a: Id) -> Option<String> {
    fn joints(dag: &Dag, a: Id, out: &mut Vec<u16>) -> bool {
        match dag.node(a) {
            Node::Var(Var::Q(i)) => {
                out.push(i + 1);
                true
            }
            Node::Add(x, y) => joints(dag, x, out) && joints(dag, y, out),
            _ => false,
        }
    }
    let mut js = Vec::new();
    if !joints(dag, a, &mut js) {
        return None;
    }
    js.sort_unstable();
    let labels: Vec<String> = js.iter().map(u16::to_string).collect();
    Some(if js.iter().all(|&j| j < 10) { labels.concat() } else { labels.join("_") })
}

impl<'a> Body<'a> {
    /// The body of `function` as the method `method` emits it.
    pub(crate) fn new(dag: &'a Dag, function: &Function, method: &'static str) -> Self {
        Self::build(dag, function, method, false)
    }

    /// The body of `function` for the joints' cosines and sines given as `cs` (the
    /// closed-form IK's K(q) of a candidate): every angle of the inputs, a sum of joint
    /// variables and a constant, by the addition formulas.
    pub(crate) fn from_cos_sin(dag: &'a Dag, function: &Function, method: &'static str) -> Self {
        Self::build(dag, function, method, true)
    }

    fn build(dag: &'a Dag, function: &Function, method: &'static str, cos_sin: bool) -> Self {
        let order = schedule(dag, &function.parts);
        let roots = function.roots();
        let live = dag.live(&roots);
        let mut reads: Vec<&'static str> = Vec::new();
        for (node, _) in dag.nodes().iter().zip(&live).filter(|(_, live)| **live) {
            if let Node::Var(v) = node {
                if !reads.contains(&var_name(*v)) {
                    reads.push(var_name(*v));
                }
            }
        }
        let inlined = inlined(dag, &order, &roots);
        let mut body = Self { dag, names: HashMap::new(), inlined, constants: Vec::new(), reads, statements: Vec::new(), sections: Vec::new(), cos_sin };
        body.name_statements(&order, &function.named, &live);
        body.name_constants(&order, &roots);
        body.emit(&order, function, method);
        body
    }

    /// Names the statements in emission order: the used results of `sin_cos` pairs after
    /// their angle, angle sums `q12`, named outputs by their name, the rest `t1`, `t2`, ….
    fn name_statements(&mut self, order: &[(usize, Id)], named: &[(Id, String)], live: &[bool]) {
        let mut next = 0;
        let mut taken = std::collections::HashSet::new();
        for &(_, id) in order.iter().filter(|(_, id)| !self.inlined[id.index()]) {
            // An angle sum or output name at most once (two sums of the same joints
            // nested differently are two nodes); a temporary otherwise.
            let name = match self.dag.node(id) {
                Node::Sin(a) | Node::Cos(a) => {
                    // `s3` of q[2], `s12` of q12, `st48` of t48.
                    let label = match (self.dag.node(a), self.names.get(&a).map(ToString::to_string)) {
                        (Node::Var(_), _) => angle_label(self.dag, a).unwrap_or_default(),
                        (_, Some(name)) => name.strip_prefix('q').map_or(name.clone(), str::to_owned),
                        (_, None) => String::new(),
                    };
                    for (node, prefix) in [(Node::Sin(a), "s"), (Node::Cos(a), "c")] {
                        if let Some(x) = self.dag.find(node).filter(|x| live[x.index()]) {
                            self.names.insert(x, format_ident!("{prefix}{label}"));
                        }
                    }
                    continue;
                }
                _ => {
                    let own = angle_label(self.dag, id).map(|l| format!("q{l}")).or_else(|| named.iter().find(|(x, _)| *x == id).map(|(_, n)| n.clone()));
                    match own.filter(|n| taken.insert(n.clone())) {
                        Some(name) => name,
                        None => {
                            next += 1;
                            format!("t{next}")
                        }
                    }
                }
            };
            self.names.insert(id, Ident::new(&name, Span::call_site()));
        }
    }

    /// Names the constants other than 0 and 1 as [`Dag::constant_name`] does (`a2`,
    /// `rho_sq`, `neg_d3`), else `k1`, `k2`, … in order of first use; a name another
    /// local has is followed by `_alt` (`d4_alt`: a second constant near d4).
    fn name_constants(&mut self, order: &[(usize, Id)], roots: &[Id]) {
        let mut seen = Vec::new();
        for &(_, id) in order.iter().filter(|(_, id)| !self.inlined[id.index()]) {
            self.dag.children(id).into_iter().for_each(|c| self.constants_of(c, &mut seen));
        }
        roots.iter().for_each(|&r| self.constants_of(r, &mut seen));
        let mut taken: std::collections::HashSet<String> = self.names.values().map(ToString::to_string).chain(RESERVED.iter().chain(super::IMPORTS.iter().map(|(_, name)| name)).map(|&r| r.to_owned())).collect();
        // The exact values first, so that a cell's own value takes its plain name and
        // another within rounding of it the `_alt`.
        let names: Vec<Option<(String, bool)>> = seen.iter().map(|&id| self.dag.constant_name(id)).collect();
        let exact = |i: &usize| names[*i].as_ref().is_some_and(|(_, exact)| *exact);
        let (mut order, rest): (Vec<usize>, Vec<usize>) = (0..seen.len()).partition(exact);
        order.extend(rest);
        let mut chosen: Vec<Option<String>> = vec![None; seen.len()];
        for i in order {
            if let Some((base, _)) = &names[i] {
                let (mut name, mut alt) = (base.clone(), 1);
                while !taken.insert(name.clone()) {
                    name = if alt == 1 { format!("{base}_alt") } else { format!("{base}_alt{alt}") };
                    alt += 1;
                }
                chosen[i] = Some(name);
            }
        }
        let mut next = 0;
        for (&id, name) in seen.iter().zip(chosen) {
            let name = name.unwrap_or_else(|| loop {
                next += 1;
                if taken.insert(format!("k{next}")) {
                    break format!("k{next}");
                }
            });
            self.names.insert(id, Ident::new(&name, Span::call_site()));
        }
        self.constants = seen;
    }

    /// The constants of the operand `id`, through inlined nodes, in order.
    fn constants_of(&self, id: Id, seen: &mut Vec<Id>) {
        match self.dag.node(id) {
            Node::Const(b) if ![0.0, 1.0].contains(&f64::from_bits(b)) && !seen.contains(&id) => seen.push(id),
            _ if self.inlined[id.index()] => self.dag.children(id).into_iter().for_each(|c| self.constants_of(c, seen)),
            _ => {}
        }
    }

    /// The constant `let`s, then a statement per scheduled node that is not inlined,
    /// recording where each part starts; past [`MAX_LETS`] statements, grouped by level
    /// ([`Body::grouped`]), without the parts' section comments.
    fn emit(&mut self, order: &[(usize, Id)], function: &Function, method: &'static str) {
        for &id in &self.constants {
            let (name, value) = (self.operand(id), literal(self.dag.as_const(id).unwrap_or(f64::NAN)));
            self.statements.push(quote!(let #name: T = convert(#value);));
        }
        let nodes: Vec<(usize, Id)> = order.iter().copied().filter(|(_, id)| !self.inlined[id.index()]).collect();
        let nodes = self.gathered_sin_cos(&nodes, method);
        if nodes.len() > MAX_LETS {
            let grouped = self.grouped(&nodes);
            self.statements.extend(grouped);
            return;
        }
        let mut last = None;
        for step in levels(self.dag, &nodes) {
            let (p, id) = match step {
                Step::Node(p, id) => (p, id),
                Step::Atan2(ids) => {
                    self.statements.push(self.atan2_batch(&ids));
                    continue;
                }
                Step::SinCos(angles) => {
                    self.statements.push(self.sin_cos_batch(&angles));
                    continue;
                }
            };
            let (pattern, value, binding) = self.binding(id);
            if last != Some(p) {
                last = Some(p);
                self.sections.push(Section { function: method, binding, label: function.parts[p].label.clone() });
            }
            self.statements.push(quote!(let #pattern = #value;));
        }
    }

    /// `let [t3, t8] = trig::atan2_or_zero_all([[y, x, a, b], …]);`: the atan2 nodes of
    /// one level in one lane-parallel call.
    fn atan2_batch(&self, ids: &[Id]) -> TokenStream {
        let names = ids.iter().map(|&id| self.operand(id));
        let args = ids.iter().map(|&id| match self.dag.node(id) {
            Node::Atan2(y, x, a, b) => {
                let [y, x, a, b] = [y, x, a, b].map(|i| self.term(i, 0));
                quote!([#y, #x, #a, #b])
            }
            _ => quote!(::core::compile_error!("not an atan2")),
        });
        quote!(let [#(#names),*] = atan2_or_zero_all([#(#args),*]);)
    }

    /// Emits sin and cos of every angle of `nodes` that depends on the inputs only (a
    /// joint variable, a sum of them, `q[2] + 2 q[1]`) in one call,
    /// `let ([s1, s23], [c1, c23]) = sin_cos_all([q[0], q23]);`, after the
    /// statements its angles read (section "sin and cos of the joint angles"); returns
    /// the other nodes, in order.
    fn gathered_sin_cos(&mut self, nodes: &[(usize, Id)], method: &'static str) -> Vec<(usize, Id)> {
        let dag = self.dag;
        let mut reads = std::collections::HashSet::new();
        let mut angles = Vec::new();
        for &(_, id) in nodes {
            if let Node::Sin(a) | Node::Cos(a) = dag.node(id) {
                if let Some(closure) = input_closure(dag, a) {
                    angles.push((id, a));
                    reads.extend(closure);
                }
            }
        }
        if angles.is_empty() {
            return nodes.to_vec();
        }
        let is_pair = |id: Id| angles.iter().any(|&(p, _)| p == id);
        let (front, rest): (Vec<_>, Vec<_>) = nodes.iter().partition(|(_, id)| reads.contains(id) || is_pair(*id));
        let lets: Vec<(TokenStream, TokenStream, String)> = front.iter().filter(|(_, id)| !is_pair(*id)).map(|&(_, id)| self.binding(id)).collect();
        let angles: Vec<Id> = angles.iter().map(|&(_, a)| a).collect();
        let call = if self.cos_sin { self.sin_cos_by_sums(&angles) } else { self.sin_cos_batch(&angles) };
        let called = if !self.cos_sin && padded(angles.len()) { "sin_cos_padded(" } else { "sin_cos_all(" };
        let binding = lets.first().map_or_else(|| called.to_owned(), |(_, _, b)| b.clone());
        self.sections.push(Section { function: method, binding, label: "sin and cos of the joint angles".to_owned() });
        for (pattern, value, _) in lets {
            self.statements.push(quote!(let #pattern = #value;));
        }
        self.statements.push(call);
        rest
    }

    /// `let (s23, c23) = (s2 c3 + c2 s3, c2 c3 − s2 s3);` for each of `angles` from the
    /// joints' `cs` (`sin_cos_all` for an angle that is no sum of joint variables).
    fn sin_cos_by_sums(&self, angles: &[Id]) -> TokenStream {
        let used = |node| self.dag.find(node).and_then(|x| self.names.get(&x)).map_or(quote!(_), ToTokens::to_token_stream);
        let lets = angles.iter().map(|&a| match self.sum_sin_cos(a) {
            Some((sa, ca)) => {
                let (s, c) = (used(Node::Sin(a)), used(Node::Cos(a)));
                quote!(let (#s, #c) = (#sa, #ca);)
            }
            None => self.sin_cos_batch(&[a]),
        });
        quote!(#(#lets)*)
    }

    /// (sin a, cos a) as expressions of `cs` for an angle of joint variables, constants,
    /// sums, differences and negations; `None` for another.
    fn sum_sin_cos(&self, a: Id) -> Option<(TokenStream, TokenStream)> {
        match self.dag.node(a) {
            Node::Var(Var::Q(i)) => {
                let i = Literal::usize_unsuffixed(usize::from(i));
                Some((quote!(cs[#i][1]), quote!(cs[#i][0])))
            }
            Node::Const(b) => {
                let (sk, ck) = crate::expr::sin_cos_exact(f64::from_bits(b));
                Some((convert(sk), convert(ck)))
            }
            Node::Neg(x) => self.sum_sin_cos(x).map(|(s, c)| (quote!((-(#s))), c)),
            Node::Add(x, y) | Node::Sub(x, y) => {
                let ((sx, cx), (sy, cy)) = (self.sum_sin_cos(x)?, self.sum_sin_cos(y)?);
                Some(if matches!(self.dag.node(a), Node::Add(..)) {
                    (quote!((#sx * #cy + #cx * #sy)), quote!((#cx * #cy - #sx * #sy)))
                } else {
                    (quote!((#sx * #cy - #cx * #sy)), quote!((#cx * #cy + #sx * #sy)))
                })
            }
            _ => None,
        }
    }

    /// `let ([s1, s23], [c1, c23]) = trig::sin_cos_all([q[0], q23]);` of `angles` (`_`
    /// for a sine or cosine no one reads). An odd count of three or more gets its last
    /// angle a second time, as `_`, through `sin_cos_padded`: LLVM vectorises the lanes
    /// in pairs and leaves an odd count's polynomials scalar (the 7-joint arms' K(q) took
    /// twice as long); a batch's lanes evaluate the repeated angle once.
    fn sin_cos_batch(&self, angles: &[Id]) -> TokenStream {
        let used = |node| self.dag.find(node).and_then(|x| self.names.get(&x)).map_or(quote!(_), ToTokens::to_token_stream);
        let (mut s, mut c): (Vec<_>, Vec<_>) = angles.iter().map(|&a| (used(Node::Sin(a)), used(Node::Cos(a)))).unzip();
        let mut args: Vec<TokenStream> = angles.iter().map(|&a| self.operand(a)).collect();
        if let Some(last) = args.last().filter(|_| padded(args.len())).cloned() {
            (s.push(quote!(_)), c.push(quote!(_)), args.push(last));
            return quote!(let ([#(#s),*], [#(#c),*]) = sin_cos_padded([#(#args),*]););
        }
        quote!(let ([#(#s),*], [#(#c),*]) = sin_cos_all([#(#args),*]);)
    }

    /// The statements of `nodes` as one `let (t1, t2, …) = (…, …, …);` per level, a
    /// node's level being one more than the highest of the statements it reads: rustc
    /// gives every `let` a lexical scope nested in the one before, and LLVM's debug-info
    /// pass recurses through them (thousands of `let`s in one function, as the Coriolis
    /// matrix of a 16-joint table has, overflow its stack). The levels of a DAG are few.
    fn grouped(&self, nodes: &[(usize, Id)]) -> Vec<TokenStream> {
        let mut level = vec![0_usize; self.dag.nodes().len()];
        let mut groups: Vec<Vec<Id>> = Vec::new();
        for &(_, id) in nodes {
            let mut reads = Vec::new();
            self.statements_read(id, &mut reads);
            let l = reads.iter().map(|r| level[r.index()]).max().unwrap_or(0) + 1;
            let pair = match self.dag.node(id) {
                Node::Sin(a) | Node::Cos(a) => vec![self.dag.find(Node::Sin(a)), self.dag.find(Node::Cos(a))],
                _ => vec![Some(id)],
            };
            pair.into_iter().flatten().for_each(|x| level[x.index()] = l);
            if groups.len() < l {
                groups.resize(l, Vec::new());
            }
            groups[l - 1].push(id);
        }
        groups
            .iter()
            .map(|group| {
                let (patterns, values): (Vec<_>, Vec<_>) = group.iter().map(|&id| {
                    let (pattern, value, _) = self.binding(id);
                    (pattern, value)
                }).unzip();
                quote!(let (#(#patterns,)*) = (#(#values,)*);)
            })
            .collect()
    }

    /// The statements (named, not inlined nodes) that the expression of `id` reads.
    fn statements_read(&self, id: Id, out: &mut Vec<Id>) {
        for c in self.dag.children(id) {
            match self.dag.node(c) {
                Node::Const(_) | Node::Var(_) => {}
                _ if self.inlined[c.index()] => self.statements_read(c, out),
                _ => out.push(c),
            }
        }
    }

    /// The pattern and value of the statement of `id`, and its text as prettyplease
    /// prints its start.
    fn binding(&self, id: Id) -> (TokenStream, TokenStream, String) {
        match self.dag.node(id) {
            Node::Sin(a) | Node::Cos(a) => {
                let used = |node| self.dag.find(node).and_then(|x| self.names.get(&x)).map_or(quote!(_), ToTokens::to_token_stream);
                let (s, c, angle) = (used(Node::Sin(a)), used(Node::Cos(a)), self.operand(a));
                // One angle through the same `sin_cos_all`, so that f32 stays in f32.
                let call = quote!(sin_cos_all([#angle]));
                (quote!(([#s], [#c])), call, format!("sin_cos_all([{}]);", self.printed(a)))
            }
            node => {
                let name = self.operand(id);
                let binding = format!("let {name} =");
                (name, self.expression(node), binding)
            }
        }
    }

    /// The operand as prettyplease prints it (`q[0]`, `t17`).
    fn printed(&self, id: Id) -> String {
        match self.dag.node(id) {
            Node::Var(Var::Q(i)) => format!("q[{i}]"),
            _ => self.operand(id).to_string(),
        }
    }

    /// The token of a node used as an operand: a name, `q[i]`, `T::zero()`, or the
    /// parenthesised expression of an inlined node.
    pub(crate) fn operand(&self, id: Id) -> TokenStream {
        self.term(id, 4)
    }

    /// `id` as an operand that binds at least as strongly as `needs`.
    fn term(&self, id: Id, needs: u8) -> TokenStream {
        let node = self.dag.node(id);
        match node {
            Node::Const(b) if f64::from_bits(b) == 0.0 => quote!(T::zero()),
            Node::Const(b) if f64::from_bits(b) == 1.0 => quote!(T::one()),
            Node::Var(v) => variable(v),
            _ if self.inlined[id.index()] => {
                let e = self.expression(node);
                if precedence(node) < needs {
                    quote!((#e))
                } else {
                    e
                }
            }
            _ => self.names.get(&id).map_or_else(|| quote!(::core::compile_error!("unnamed node")), ToTokens::to_token_stream),
        }
    }

    /// The right-hand side of a node: its operation on its operands (a constant factor
    /// first, as the lecture writes `a1 c1`).
    fn expression(&self, node: Node) -> TokenStream {
        let binary = |a: Id, b: Id, p: u8| (self.term(a, p), self.term(b, p + 1));
        match node {
            Node::Add(a, b) => {
                let (a, b) = binary(a, b, 1);
                quote!(#a + #b)
            }
            Node::Sub(a, b) => {
                let (a, b) = binary(a, b, 1);
                quote!(#a - #b)
            }
            Node::Mul(a, b) => {
                let (a, b) = if self.dag.as_const(b).is_some() { (b, a) } else { (a, b) };
                let (a, b) = binary(a, b, 2);
                quote!(#a * #b)
            }
            Node::Div(a, b) => {
                let (a, b) = binary(a, b, 2);
                quote!(#a / #b)
            }
            Node::Neg(a) => {
                let a = self.term(a, 3);
                quote!(-#a)
            }
            Node::Sqrt(a) => {
                let a = self.term(a, 4);
                quote!(#a.sqrt())
            }
            Node::Max0(a) => {
                let a = self.term(a, 4);
                quote!(#a.max(T::zero()))
            }
            Node::Select(c, a, b) => {
                let [c, a, b] = [c, a, b].map(|i| self.term(i, 0));
                quote!(if #c > T::zero() { #a } else { #b })
            }
            Node::Atan2(y, x, a, b) => {
                let [y, x, a, b] = [y, x, a, b].map(|i| self.term(i, 0));
                quote!(atan2_or_zero(#y, #x, #a, #b))
            }
            Node::Const(_) | Node::Var(_) | Node::Sin(_) | Node::Cos(_) => quote!(::core::compile_error!("not an operation")),
        }
    }

    /// Whether the code reads the parameter `name` (`q`, `qd`, …).
    pub(crate) fn reads(&self, name: &str) -> bool {
        self.reads.contains(&name)
    }

    /// The statements, constants first.
    pub(crate) fn statements(&self) -> &[TokenStream] {
        &self.statements
    }

    /// Where each part starts.
    pub(crate) fn sections(&self) -> &[Section] {
        &self.sections
    }
}

/// The nodes the angle `a` is computed from, itself included, when they are variables,
/// constants and arithmetic only (no atan2: those are batched by level); else `None`.
fn input_closure(dag: &Dag, a: Id) -> Option<std::collections::HashSet<Id>> {
    let (mut seen, mut stack) = (std::collections::HashSet::new(), vec![a]);
    while let Some(id) = stack.pop() {
        match dag.node(id) {
            Node::Var(_) | Node::Const(_) => {}
            Node::Atan2(..) => return None,
            node if is_arithmetic(node) => {
                if seen.insert(id) {
                    stack.extend(dag.children(id));
                }
            }
            _ => return None,
        }
    }
    Some(seen)
}

/// The parameter a variable is read from: `q`, `qd`, `qdd`, `tau` (`p` for a model
/// parameter).
fn var_name(v: Var) -> &'static str {
    match v {
        Var::Q(_) => "q",
        Var::Qd(_) => "qd",
        Var::Qdd(_) => "qdd",
        Var::Tau(_) => "tau",
        Var::Param(_) => "p",
        Var::Target(_) => "target",
        Var::Eps => "eps",
        Var::AxisEps => "axis_eps",
        Var::Free => "q_free",
    }
}

/// `q[i]`, `qd[i]`, `qdd[i]`, `tau[i]`; `target[(r, c)]`.
fn variable(v: Var) -> TokenStream {
    let i = match v {
        Var::Target(i) => {
            let (r, c) = (Literal::u16_unsuffixed(i / 4), Literal::u16_unsuffixed(i % 4));
            return quote!(target[(#r, #c)]);
        }
        Var::Eps => return quote!(eps),
        Var::AxisEps => return quote!(axis_eps),
        Var::Free => return quote!(q_free),
        Var::Q(i) | Var::Qd(i) | Var::Qdd(i) | Var::Tau(i) | Var::Param(i) => i,
    };
    let (name, i) = (Ident::new(var_name(v), Span::call_site()), Literal::usize_unsuffixed(usize::from(i)));
    quote!(#name[#i])
}

/// The literal of x, `-0.15005` for a negative one.
fn literal(x: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(x.abs());
    let sign = (x < 0.0).then(|| quote!(-));
    quote!(#sign #lit)
}

/// `convert::<f64, T>(x)`, `convert` imported by the function's `use` ([`super::uses`]).
pub(crate) fn convert(x: f64) -> TokenStream {
    let lit = literal(x);
    quote!(convert::<f64, T>(#lit))
}

/// Whether `sin_cos_batch` pads `count` angles with the last one again (an odd count of
/// three or more), so that its call is `sin_cos_padded`.
fn padded(count: usize) -> bool {
    count % 2 == 1 && count > 1
}
