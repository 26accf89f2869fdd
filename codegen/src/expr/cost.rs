//! The one cost model of the generator: the operation counts of the code that computes
//! some roots of a [`Dag`], and the cost by which every choice between alternative
//! forms is made.

use std::collections::BTreeSet;

use super::{Dag, Id, Node};
use crate::settings::Settings;

/// What a generated function computes, by kind of operation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCounts {
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Negations (sign flips, not counted as additions).
    pub neg: usize,
    /// Divisions.
    pub div: usize,
    /// Square roots.
    pub sqrt: usize,
    /// `sin_cos` calls, one per distinct angle.
    pub sin_cos: usize,
    /// `atan2` calls (closed-form inverse kinematics).
    pub atan2: usize,
}

/// The cost of a form: its additions and multiplications with each `sin_cos` worth
/// [`Settings::sin_cos_ops`] of them, as each `atan2` (divisions and roots as one each), then its
/// multiplications; compared lexicographically, lower is cheaper.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Cost {
    /// Weighted operations.
    pub ops: usize,
    /// Multiplications, the tie-break.
    pub mul: usize,
}

impl Dag {
    /// The operations of the code that computes `roots` (their live nodes).
    #[must_use]
    pub fn count(&self, roots: &[Id]) -> OpCounts {
        let live = self.live(roots);
        let mut c = OpCounts::default();
        let mut angles = BTreeSet::new();
        for (node, _) in self.nodes().iter().zip(&live).filter(|(_, &l)| l) {
            match *node {
                Node::Add(..) | Node::Sub(..) => c.add += 1,
                Node::Mul(..) => c.mul += 1,
                Node::Neg(_) => c.neg += 1,
                Node::Div(..) => c.div += 1,
                Node::Sqrt(_) => c.sqrt += 1,
                Node::Atan2(..) => c.atan2 += 1,
                Node::Sin(a) | Node::Cos(a) => {
                    angles.insert(a);
                }
                Node::Const(_) | Node::Var(_) | Node::Max0(_) | Node::Select(..) => {}
            }
        }
        c.sin_cos = angles.len();
        c
    }

    /// The [`Cost`] of the code that computes `roots`.
    #[must_use]
    pub fn cost(&self, roots: &[Id]) -> Cost {
        let c = self.count(roots);
        let ops = c.mul + c.add + c.div + c.sqrt + Settings::DEFAULT.sin_cos_ops * (c.sin_cos + c.atan2);
        Cost { ops, mul: c.mul }
    }
}
