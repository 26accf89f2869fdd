//! The names of constants in the emitted code: after the table cells that hold the
//! value (`a1`, `a2_d4`), after a named derived quantity (`rho_sq`), a plain number the
//! solvers use (`half`, `two`), or what the value is of those: `neg_d3`, `d3_sq`,
//! `inv_rho_sq`, `a3_over_rho_sq`, `d4_plus_d6`.

use super::{Dag, Id, Node};

/// Numbers the generated code uses as such (the ½ of subproblem 3, the 2 of an angle
/// by its chords), named before any relation to the table is looked for.
const NUMBERS: [(f64, &str); 5] = [(0.5, "half"), (2.0, "two"), (-0.5, "neg_half"), (-2.0, "neg_two"), (-1.0, "neg_one")];

/// Whether x and y agree to 1e-9 relative: the solvers compute their constants from the
/// table in floating point (a cell's 0.10915 as 0.10915000000000001).
fn near(x: f64, y: f64) -> bool {
    (x - y).abs() <= 1e-9 * x.abs().max(y.abs())
}

/// `name` of a value, `neg_name` of its negation.
fn signed(x: f64, value: f64, name: &str) -> Option<String> {
    if near(x, value) {
        Some(name.to_owned())
    } else if near(x, -value) {
        Some(format!("neg_{name}"))
    } else {
        None
    }
}

impl Dag {
    /// The named values, cells first (a value several cells hold as `a2_d4`), each once.
    fn named_values(&self) -> Vec<(f64, String)> {
        let cells = self.cells.iter().map(|(b, names)| (*b, names.join("_")));
        let quantities = self.quantities.iter().filter(|(b, _)| !self.cells.iter().any(|(c, _)| c == b)).map(|(b, n)| (*b, n.clone()));
        cells.chain(quantities).map(|(b, n)| (f64::from_bits(b), n)).collect()
    }

    /// The name of a constant node: its cells' or quantity's name, one of [`NUMBERS`],
    /// else what it is of one or two named values (± v, ± 2 v, ± v/2, ± v², ± 1/v,
    /// ± 1/(2v), then ± v w, ± v/w, ± v/(2w), ± (v + w), v − w), and whether it is exactly the cells' value, the
    /// quantity or the number (`false` for one within rounding of it); `None` when it
    /// is none of these, or not a constant.
    #[must_use]
    pub fn constant_name(&self, id: Id) -> Option<(String, bool)> {
        let Node::Const(bits) = self.node(id) else { return None };
        let x = f64::from_bits(bits);
        let named = self.named_values();
        let exact = named.iter().map(|(v, n)| (*v, n.as_str())).chain(NUMBERS).find(|(v, _)| v.to_bits() == bits);
        if let Some((_, name)) = exact {
            return Some((name.to_owned(), true));
        }
        let unary = |(v, n): &(f64, String)| {
            signed(x, *v, n)
                .or_else(|| signed(x, 2.0 * v, &format!("two_{n}")))
                .or_else(|| signed(x, v / 2.0, &format!("half_{n}")))
                .or_else(|| signed(x, v * v, &format!("{n}_sq")))
                .or_else(|| signed(x, 1.0 / v, &format!("inv_{n}")))
                .or_else(|| signed(x, 0.5 / v, &format!("half_inv_{n}")))
        };
        if let Some(name) = named.iter().find_map(unary) {
            return Some((name, false));
        }
        let binary = |(v, n): &(f64, String), (w, m): &(f64, String)| {
            signed(x, v * w, &format!("{n}_times_{m}"))
                .or_else(|| signed(x, v / w, &format!("{n}_over_{m}")))
                .or_else(|| signed(x, v / (2.0 * w), &format!("half_{n}_over_{m}")))
                .or_else(|| signed(x, v + w, &format!("{n}_plus_{m}")))
                .or_else(|| near(x, v - w).then(|| format!("{n}_minus_{m}")))
        };
        let pairs = named.iter().enumerate().find_map(|(i, a)| named.iter().enumerate().filter(|&(j, _)| j != i).find_map(|(_, b)| binary(a, b)));
        pairs.map(|name| (name, false))
    }
}
