//! The canonical polynomial form: a sum of monomials c·∏ atomᵏ over the non-arithmetic
//! nodes (variables, sin, cos, quotients, roots), with sin² a = 1 − cos² a applied so
//! that sin appears at most to the first power. Equal polynomials are equal
//! expressions; lowering back to the DAG factors greedily (multivariate Horner), and
//! of the forms tried (atoms scaled or not, the sine and cosine of an angle sum by angle
//! addition or by their own `sin_cos`, 1 − c² as s² or not) the cost model keeps the
//! cheapest.

use std::collections::BTreeMap;
use std::collections::HashMap;

use super::{Dag, Id, Node};
use crate::settings::Settings;

/// ∏ atomᵏ, atoms sorted.
type Mono = Vec<(Id, u32)>;

/// Σ c·monomial; coefficients never zero.
#[derive(Clone, Debug, Default, PartialEq)]
struct Poly(BTreeMap<Mono, f64>);

/// Whether a + b cancels: its size is within rounding of the larger operand.
fn cancels(a: f64, b: f64) -> bool {
    (a + b).abs() <= 8.0 * f64::EPSILON * a.abs().max(b.abs())
}

impl Poly {
    fn constant(x: f64) -> Self {
        Self::default().with(Vec::new(), x)
    }

    fn atom(id: Id) -> Self {
        Self::default().with(vec![(id, 1)], 1.0)
    }

    /// This polynomial plus c·m.
    fn with(mut self, m: Mono, c: f64) -> Self {
        self.add_term(m, c);
        self
    }

    /// Adds c·m in place.
    fn add_term(&mut self, m: Mono, c: f64) {
        if c == 0.0 {
            return;
        }
        match self.0.get(&m) {
            Some(&old) if cancels(old, c) => {
                self.0.remove(&m);
            }
            Some(&old) => {
                self.0.insert(m, old + c);
            }
            None => {
                self.0.insert(m, c);
            }
        }
    }

    /// The number of monomials.
    fn len(&self) -> usize {
        self.0.len()
    }

    fn plus(&self, other: &Self, sign: f64) -> Self {
        let mut p = self.clone();
        for (m, &c) in &other.0 {
            p.add_term(m.clone(), sign * c);
        }
        p
    }

    fn scaled(&self, k: f64) -> Self {
        Self(self.0.iter().map(|(m, &c)| (m.clone(), c * k)).collect())
    }
}

/// The atom of [`Dag::scale_atoms`] in most monomials and its factor k, if any.
fn scalable(polys: &[Poly]) -> Option<(Id, f64)> {
    // Per atom: the common |coefficient| (None once they differ) and the uses.
    let mut seen: BTreeMap<Id, (Option<f64>, usize)> = BTreeMap::new();
    for (m, &c) in polys.iter().flat_map(|p| &p.0) {
        for &(x, e) in m {
            let (k, uses) = seen.entry(x).or_insert((Some(c.abs()), 0));
            if e != 1 || *k != Some(c.abs()) {
                *k = None;
            }
            *uses += 1;
        }
    }
    seen.into_iter()
        .filter_map(|(x, (k, uses))| k.filter(|&k| uses >= 2 && k != 1.0).map(|k| (uses, x, k)))
        .max_by_key(|&(uses, x, _)| (uses, std::cmp::Reverse(x)))
        .map(|(_, x, k)| (x, k))
}

/// Polynomials with more monomials than this are not searched for angle sums
/// ([`Settings::contract_max`]).
const CONTRACT_MAX: usize = Settings::DEFAULT.contract_max;

/// m ← m / x for an atom x of m.
fn divide(m: &mut Mono, x: Id) {
    if let Some(i) = m.iter().position(|&(y, _)| y == x) {
        m[i].1 -= 1;
        if m[i].1 == 0 {
            m.remove(i);
        }
    }
}

/// The atoms of the polynomials, each once.
fn atoms(polys: &[Poly]) -> Vec<Id> {
    let set: std::collections::BTreeSet<Id> = polys.iter().flat_map(|p| p.0.keys()).flat_map(|m| m.iter().map(|&(x, _)| x)).collect();
    set.into_iter().collect()
}

/// The multiset a − b of sorted joints, if b is within a and smaller.
fn minus(a: &[super::Var], b: &[super::Var]) -> Option<Vec<super::Var>> {
    if b.is_empty() || b.len() >= a.len() {
        return None;
    }
    let mut rest = a.to_vec();
    for v in b {
        let i = rest.iter().position(|w| w == v)?;
        rest.remove(i);
    }
    Some(rest)
}

/// m ← m·x, kept sorted.
fn times(m: &mut Mono, x: Id) {
    match m.binary_search_by_key(&x, |&(y, _)| y) {
        Ok(i) => m[i].1 += 1,
        Err(i) => m.insert(i, (x, 1)),
    }
}

fn mono_mul(a: &Mono, b: &Mono) -> Mono {
    let mut m = a.clone();
    for &(x, k) in b {
        match m.iter_mut().find(|(y, _)| *y == x) {
            Some(e) => e.1 += k,
            None => m.push((x, k)),
        }
    }
    m.sort_unstable();
    m
}

impl Dag {
    /// The simplest form this DAG finds for `id`: its canonical polynomial (like terms
    /// collected, cancellations removed, sin² = 1 − cos²), lowered with common factors
    /// pulled out.
    pub fn simplify(&mut self, id: Id) -> Id {
        self.simplify_all(&[id])[0]
    }

    /// [`Dag::simplify`] of each of `ids`, sharing the polynomials of common
    /// subexpressions.
    pub fn simplify_all(&mut self, ids: &[Id]) -> Vec<Id> {
        self.simplify_within(ids, usize::MAX).unwrap_or_else(|| ids.to_vec())
    }

    /// [`Dag::simplify_all`], or `None` as soon as the polynomials of `ids` (angle sums
    /// contracted) hold more than `max_terms` monomials in all, or one polynomial on the
    /// way to them does: the work is bounded by `max_terms`, not by the size of the
    /// expanded form.
    pub fn simplify_within(&mut self, ids: &[Id], max_terms: usize) -> Option<Vec<Id>> {
        let mut memo = HashMap::new();
        let mut polys = Vec::with_capacity(ids.len());
        let mut terms = 0usize;
        for &id in ids {
            let p = self.poly(id, &mut memo, max_terms)?;
            let p = self.contract(p);
            terms = terms.saturating_add(p.len());
            if terms > max_terms {
                return None;
            }
            polys.push(p);
        }
        // The forms to lower: with the sines and cosines of angle sums by angle
        // addition or not, then with scaled atoms or not.
        let mut forms: Vec<Vec<Poly>> = Vec::with_capacity(4);
        let added = self.angle_addition(&polys);
        for ps in [polys, added] {
            let scaled = self.scale_atoms(&ps);
            for f in [ps, scaled] {
                if !forms.contains(&f) {
                    forms.push(f);
                }
            }
        }
        // The cheapest lowering, ties of the factor broken towards the latest or the
        // earliest atom, with 1 − c² written s² or not.
        let mut lowered = Vec::with_capacity(4 * forms.len());
        for ps in &forms {
            for latest in [true, false] {
                for sines in [false, true] {
                    let ids: Vec<Id> = ps.iter().map(|p| self.lower(p, latest, sines)).collect();
                    lowered.push((self.cost(&ids), ids));
                }
            }
        }
        lowered.into_iter().min_by_key(|(c, _)| *c).map(|(_, ids)| ids)
    }

    /// The polynomial with each pair k·m − k·m·c_a² written k·m·s_a² (s_a comes with
    /// c_a from one `sin_cos`): one multiplication for one subtraction.
    fn sine_squares(&mut self, p: &Poly) -> Poly {
        let mut p = p.clone();
        let monos: Vec<Mono> = p.0.keys().cloned().collect();
        for m in &monos {
            let Some(&k) = p.0.get(m) else { continue };
            for &(c, e) in m {
                let Node::Cos(a) = self.node(c) else { continue };
                if e < 2 {
                    continue;
                }
                let mut rest = m.clone();
                divide(&mut rest, c);
                divide(&mut rest, c);
                match p.0.get(&rest) {
                    Some(&kr) if cancels(kr, k) => {
                        self.rule("sine-square");
                        let s = self.sin(a);
                        p.0.remove(m);
                        p.0.remove(&rest);
                        times(&mut rest, s);
                        times(&mut rest, s);
                        p.add_term(rest, kr);
                        break;
                    }
                    _ => {}
                }
            }
        }
        p
    }

    /// The polynomials with the sine and cosine of each angle a = b + c, b and c
    /// angles of other atoms (joint sums, a sum of fewer joints each), replaced by
    /// s_b c_c + c_b s_c and c_b c_c − s_b s_c: four multiplications and two
    /// additions where a `sin_cos` would be one more call. Angles go from fewer joints
    /// to more, so that a sum is built from the sums already replaced.
    fn angle_addition(&mut self, polys: &[Poly]) -> Vec<Poly> {
        // Each angle of a trig atom by its joints (sorted) and offset.
        let mut angles: Vec<(Vec<super::Var>, f64, Id)> = Vec::new();
        for x in atoms(polys) {
            let (Node::Sin(a) | Node::Cos(a)) = self.node(x) else { continue };
            let (mut vars, mut offset) = (Vec::new(), 0.0);
            if self.angle_terms(a, &mut vars, &mut offset).is_none() || angles.iter().any(|e| e.2 == a) {
                continue;
            }
            vars.sort_unstable();
            angles.push((vars, offset, a));
        }
        angles.sort_by_key(|e| e.0.len());
        // The (sin, cos) each angle is now written with.
        let mut written: HashMap<Id, (Id, Id)> = HashMap::new();
        let mut replace: HashMap<Id, Id> = HashMap::new();
        let at = |dag: &mut Self, x: Id, w: &HashMap<Id, (Id, Id)>| w.get(&x).copied().unwrap_or_else(|| (dag.sin(x), dag.cos(x)));
        for i in 0..angles.len() {
            let (vars, offset, a) = angles[i].clone();
            let split = (0..i).find_map(|j| {
                let (bv, bo, b) = &angles[j];
                let rest = minus(&vars, bv)?;
                let c = angles[..i].iter().find(|(cv, co, _)| *cv == rest && (bo + co - offset).abs() <= 1e-12)?;
                Some((*b, c.2))
            });
            let Some((b, c)) = split else { continue };
            let ((sb, cb), (sc, cc)) = (at(self, b, &written), at(self, c, &written));
            self.rule("angle-addition");
            let (x, y) = (self.mul(sb, cc), self.mul(cb, sc));
            let s = self.add(x, y);
            let (x, y) = (self.mul(cb, cc), self.mul(sb, sc));
            let co = self.sub(x, y);
            written.insert(a, (s, co));
            for (t, e) in [(self.find(Node::Sin(a)), s), (self.find(Node::Cos(a)), co)] {
                if let Some(t) = t {
                    replace.insert(t, e);
                }
            }
        }
        polys
            .iter()
            .map(|p| {
                let mut out = Poly::default();
                for (m, &k) in &p.0 {
                    let mut r = Mono::new();
                    for &(x, e) in m {
                        let y = replace.get(&x).copied().unwrap_or(x);
                        for _ in 0..e {
                            times(&mut r, y);
                        }
                    }
                    out.add_term(r, k);
                }
                out
            })
            .collect()
    }

    /// The polynomials with scaled atoms: an atom x that occurs, to the first power, in
    /// several monomials (of all polynomials) whose coefficients are all ±k, k ≠ 1, is
    /// replaced by the node k·x and those coefficients by ±1, so that k·x is computed
    /// once for all of them (G_5 = −k s23 c4 c5 − k c23 s5 shares k s5 with G_4). The
    /// atom in most monomials goes first, until none is left.
    fn scale_atoms(&mut self, polys: &[Poly]) -> Vec<Poly> {
        let mut polys = polys.to_vec();
        while let Some((x, k)) = scalable(&polys) {
            self.rule("scale-atom");
            let kk = self.constant(k);
            let y = self.mul(kk, x);
            for p in &mut polys {
                *p = Poly(p.0.iter().map(|(m, &c)| match m.iter().position(|&(z, _)| z == x) {
                    Some(i) => {
                        let mut m = m.clone();
                        m[i].0 = y;
                        m.sort_unstable();
                        (m, c / k)
                    }
                    None => (m.clone(), c),
                }).collect());
            }
        }
        polys
    }

    /// The polynomial of `id`, or `None` when it or one on the way has more than
    /// `limit` monomials.
    fn poly(&mut self, id: Id, memo: &mut HashMap<Id, Poly>, limit: usize) -> Option<Poly> {
        if let Some(p) = memo.get(&id) {
            return Some(p.clone());
        }
        let p = match self.node(id) {
            Node::Const(b) => Poly::constant(f64::from_bits(b)),
            Node::Add(a, b) | Node::Sub(a, b) => {
                let sign = if matches!(self.node(id), Node::Add(..)) { 1.0 } else { -1.0 };
                let pa = self.poly(a, memo, limit)?;
                let pb = self.poly(b, memo, limit)?;
                self.rule("collect-like-terms");
                pa.plus(&pb, sign)
            }
            Node::Neg(a) => self.poly(a, memo, limit)?.scaled(-1.0),
            Node::Mul(a, b) => {
                let pa = self.poly(a, memo, limit)?;
                let pb = self.poly(b, memo, limit)?;
                self.poly_mul(&pa, &pb, limit)?
            }
            _ => Poly::atom(id),
        };
        if p.len() > limit {
            return None;
        }
        memo.insert(id, p.clone());
        Some(p)
    }

    /// a·b, or `None` when the product grows past `limit` monomials on the way.
    fn poly_mul(&mut self, a: &Poly, b: &Poly, limit: usize) -> Option<Poly> {
        let mut out = Poly::default();
        for (ma, &ca) in &a.0 {
            for (mb, &cb) in &b.0 {
                for (m, c) in self.pythagoras(mono_mul(ma, mb), ca * cb) {
                    out.add_term(m, c);
                }
            }
            if out.len() > limit {
                return None;
            }
        }
        Some(out)
    }

    /// c·m with every sin² a replaced by 1 − cos² a.
    fn pythagoras(&mut self, m: Mono, c: f64) -> Vec<(Mono, f64)> {
        let square = m.iter().position(|&(x, k)| k >= 2 && matches!(self.node(x), Node::Sin(_)));
        let Some(i) = square else { return vec![(m, c)] };
        self.rule("pythagoras");
        let Node::Sin(angle) = self.node(m[i].0) else { return vec![(m, c)] };
        let cos = self.cos(angle);
        let mut rest = m;
        rest[i].1 -= 2;
        rest.retain(|&(_, k)| k > 0);
        let with_cos2 = mono_mul(&rest, &vec![(cos, 2)]);
        let mut out = self.pythagoras(rest, c);
        out.extend(self.pythagoras(with_cos2, -c));
        out
    }

    /// The polynomial with angle sums contracted while any pair of like monomials
    /// allows: k·m c_a c_b − k·m s_a s_b → k·m c_{a+b} and
    /// k·m s_a c_b + k·m c_a s_b → k·m s_{a+b}; passes over the monomials in order until
    /// one changes nothing.
    fn contract(&mut self, mut p: Poly) -> Poly {
        if p.len() > CONTRACT_MAX {
            return p;
        }
        loop {
            let monos: Vec<Mono> = p.0.keys().cloned().collect();
            let mut changed = false;
            for m in &monos {
                if self.contract_at(&mut p, m) {
                    self.rule("angle-sum");
                    changed = true;
                }
            }
            if !changed {
                return p;
            }
        }
    }

    /// Contracts monomial m of p (if still there) with the first partner it has.
    fn contract_at(&mut self, p: &mut Poly, m: &Mono) -> bool {
        let Some(&k) = p.0.get(m) else { return false };
        for (x, &(cx, _)) in m.iter().enumerate() {
            let Node::Cos(a) = self.node(cx) else { continue };
            for (y, &(ty, _)) in m.iter().enumerate() {
                if x == y {
                    continue;
                }
                let (b, is_cos) = match self.node(ty) {
                    Node::Cos(b) if y > x => (b, true),
                    Node::Sin(b) if b != a => (b, false),
                    _ => continue,
                };
                if self.try_contract(p, m, k, [cx, ty], [a, b], is_cos) {
                    return true;
                }
            }
        }
        false
    }

    /// Contracts monomial m = rest·c_a·t_b (t = cos or sin) with its partner
    /// rest·s_a·s_b (coefficient −k) or rest·s_a·c_b (coefficient k), if present.
    fn try_contract(&mut self, p: &mut Poly, m: &Mono, k: f64, atoms: [Id; 2], [a, b]: [Id; 2], is_cos: bool) -> bool {
        let Some(sa) = self.find(Node::Sin(a)) else { return false };
        let Some(partner_b) = self.find(if is_cos { Node::Sin(b) } else { Node::Cos(b) }) else { return false };
        let mut rest = m.clone();
        atoms.iter().for_each(|&x| divide(&mut rest, x));
        let mut partner = rest.clone();
        times(&mut partner, sa);
        times(&mut partner, partner_b);
        let want = if is_cos { -k } else { k };
        let Some(&kp) = p.0.get(&partner) else { return false };
        if !cancels(kp, -want) {
            return false;
        }
        let Some(sum) = self.angle_sum(a, b) else { return false };
        let t = if is_cos { self.cos(sum) } else { self.sin(sum) };
        // t may be ±sin, ±cos or a constant when the sum has a quarter-turn offset.
        let Some(pt) = self.poly(t, &mut HashMap::new(), usize::MAX) else { return false };
        let Some(term) = self.poly_mul(&Poly::default().with(rest, k), &pt, usize::MAX) else { return false };
        p.add_term(m.clone(), -k);
        p.add_term(partner, -kp);
        for (m, c) in term.0 {
            p.add_term(m, c);
        }
        true
    }

    /// The angle a + b as joint variables summed in order plus a constant, or `None`
    /// when an angle is not such a sum.
    fn angle_sum(&mut self, a: Id, b: Id) -> Option<Id> {
        let (mut vars, mut offset) = (Vec::new(), 0.0);
        for x in [a, b] {
            self.angle_terms(x, &mut vars, &mut offset)?;
        }
        vars.sort_unstable();
        let mut acc: Option<Id> = None;
        for v in vars {
            let n = self.var(v);
            acc = Some(acc.map_or(n, |s| self.add(s, n)));
        }
        let k = self.constant(super::snap_angle(offset));
        acc.map(|s| self.add(s, k))
    }

    fn angle_terms(&self, x: Id, vars: &mut Vec<super::Var>, offset: &mut f64) -> Option<()> {
        match self.node(x) {
            Node::Var(v) => vars.push(v),
            Node::Const(k) => *offset += f64::from_bits(k),
            Node::Add(l, r) => {
                self.angle_terms(l, vars, offset)?;
                self.angle_terms(r, vars, offset)?;
            }
            _ => return None,
        }
        Some(())
    }

    /// The DAG of a polynomial: sign and common constant factored out, then the atom in
    /// most monomials (ties: the latest atom, or the earliest) factored out, recursively;
    /// with `sines`, a k·m − k·m·c² that factoring leaves is written k·m·s².
    fn lower(&mut self, p: &Poly, latest: bool, sines: bool) -> Id {
        let squares;
        let p = if sines && p.len() == 2 {
            squares = self.sine_squares(p);
            &squares
        } else {
            p
        };
        let Some((_, &first)) = p.0.iter().next() else { return self.constant(0.0) };
        if first < 0.0 {
            let n = self.lower(&p.scaled(-1.0), latest, sines);
            return self.neg(n);
        }
        // k − k·x stays as it is: k·(1 − x) costs the same, and k·x may be shared.
        let constant_pair = p.0.len() == 2 && p.0.contains_key(&Mono::new());
        if p.0.len() > 1 && first != 1.0 && !constant_pair && p.0.values().all(|c| c.abs() == first) {
            self.rule("common-constant-factor");
            let inner = self.lower(&p.scaled(1.0 / first), latest, sines);
            let k = self.constant(first);
            return self.mul(k, inner);
        }
        let mut count: BTreeMap<Id, usize> = BTreeMap::new();
        for m in p.0.keys() {
            for &(x, _) in m {
                *count.entry(x).or_default() += 1;
            }
        }
        let best = count.iter().max_by_key(|&(&x, &n)| (n, if latest { x.0 } else { u32::MAX - x.0 })).map(|(&x, &n)| (x, n));
        match best {
            Some((x, n)) if n >= 2 => {
                self.rule("factor");
                self.factor_out(p, x, latest, sines)
            }
            _ => self.sum_of_terms(p),
        }
    }

    /// p = x·q + r.
    fn factor_out(&mut self, p: &Poly, x: Id, latest: bool, sines: bool) -> Id {
        let (mut q, mut r) = (Poly::default(), Poly::default());
        for (m, &c) in &p.0 {
            if m.iter().any(|&(y, _)| y == x) {
                let mut m = m.clone();
                divide(&mut m, x);
                q.add_term(m, c);
            } else {
                r.add_term(m.clone(), c);
            }
        }
        let lq = self.lower(&q, latest, sines);
        let xq = self.mul(x, lq);
        let lr = self.lower(&r, latest, sines);
        self.add(xq, lr)
    }

    fn sum_of_terms(&mut self, p: &Poly) -> Id {
        let mut acc: Option<Id> = None;
        for (m, &c) in &p.0 {
            let t = self.monomial(m, c.abs());
            acc = Some(match (acc, c < 0.0) {
                (None, false) => t,
                (None, true) => self.neg(t),
                (Some(a), false) => self.add(a, t),
                (Some(a), true) => self.sub(a, t),
            });
        }
        acc.unwrap_or_else(|| self.constant(0.0))
    }

    fn monomial(&mut self, m: &Mono, c: f64) -> Id {
        let mut acc = self.constant(1.0);
        for &(x, k) in m {
            for _ in 0..k {
                acc = self.mul(acc, x);
            }
        }
        let k = self.constant(c);
        self.mul(k, acc)
    }
}

#[cfg(test)]
mod tests {
    use super::super::Var;
    use super::*;

    /// Parts of the PUMA's G_3, G_4, G_5: −k s23 c5, k s23 s4 s5 and
    /// −k s23 c4 c5 − k c23 s5.
    const G: [&str; 3] = [
        "(* -0.03 (sin q3) (cos q5))",
        "(* 0.03 (sin q3) (sin q4) (sin q5))",
        "(- (* -0.03 (sin q3) (cos q4) (cos q5)) (* 0.03 (cos q3) (sin q5)))",
    ];

    #[test]
    fn scaled_atoms_share_the_constant_and_keep_the_values() {
        let mut dag = Dag::new();
        let ids: Vec<Id> = G.iter().map(|g| dag.parse(g).unwrap()).collect();
        let simple = dag.simplify_all(&ids);
        // k s5 and k c5 once for all entries, then s23 (k c5), s4 (k s5), s23 (…),
        // c4 (s23 (k c5)) and c23 (k s5).
        assert_eq!(dag.count(&simple).mul, 7, "{:?}", simple.iter().map(|&i| dag.print(i)).collect::<Vec<_>>());
        assert!(dag.fired().contains(&"scale-atom"));
        let vars = |v: Var| match v {
            Var::Q(i) => 0.4 + 0.9 * f64::from(i),
            _ => f64::NAN,
        };
        for (a, b) in ids.iter().zip(&simple) {
            let (x, y) = (dag.eval(*a, &vars), dag.eval(*b, &vars));
            assert!((x - y).abs() <= 1e-15, "{x} vs {y}");
        }
    }
}
