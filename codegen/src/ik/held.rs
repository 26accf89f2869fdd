//! A 7-joint arm with one joint held at q_free ([`Var::Free`]): K(q) = Δ_1 ⋯ F ⋯ Δ_7 K(0)
//! with F = Δ_f(q_free) a motion of symbols. The runtime's `ik_all_free` moves the axes
//! after f by F, which would make them symbols here; instead the axes stay those at
//! q = 0 (constants that fold) and F stays in the product where it is: before joint 1
//! it turns the target (F⁻¹ T), between the shoulder and the elbow it turns the
//! shoulder point into the elbow's frame, between the elbow and the wrist the wrist
//! centre (see `families::spherical_wrist`).

use denavit_runtime::closed_form::{ClosedFormIkError, Geometry, Plan, Shoulder};
use denavit_runtime::nalgebra::Vector3;
use denavit_runtime::JointKind;

use super::sym::{Angle, Sym, M3, V3};
use crate::expr::{Id, Var};

/// Where the held joint sits among the six others: before the first, between the
/// shoulder (joints 1, 2) and the elbow (3), or between the elbow and the wrist (4–6).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Slot {
    First,
    AfterShoulder,
    AfterElbow,
}

/// The held motion F = Δ_f(q_free) about (along) the constant axis h through c.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Held {
    pub(crate) slot: Slot,
    h: [f64; 3],
    c: [f64; 3],
    q: Id,
    /// q_free with its cosine and sine, for a revolute joint.
    turn: Option<Angle>,
}

impl Held {
    /// F of joint `free` of `g`, its angle q_free a variable.
    pub(crate) fn new(sym: &mut Sym<'_>, g: &Geometry<f64, 7>, free: usize, slot: Slot) -> Self {
        let v = |x: &Vector3<f64>| [x.x, x.y, x.z];
        let q = sym.dag.var(Var::Free);
        let turn = (g.kind[free] == JointKind::Revolute).then(|| sym.angle(q));
        Self { slot, h: v(&g.h[free]), c: v(&g.c[free]), q, turn }
    }

    /// (cos q_free, sin q_free) of a revolute joint.
    pub(crate) fn cos_sin(&self) -> Option<[Id; 2]> {
        self.turn.map(|a| [a.c, a.s])
    }

    /// R_F: R(h, q_free), or I for a prismatic joint.
    pub(crate) fn rotation(&self, sym: &mut Sym<'_>) -> M3 {
        match &self.turn {
            Some(a) => sym.rotation(&self.h, a),
            None => [0, 1, 2].map(|r| [0, 1, 2].map(|c| sym.k(if r == c { 1.0 } else { 0.0 }))),
        }
    }

    /// F x, or F⁻¹ x when `inverse`.
    pub(crate) fn apply(&self, sym: &mut Sym<'_>, x: &V3, inverse: bool) -> V3 {
        match &self.turn {
            Some(a) => {
                let c = sym.vec(self.c);
                if inverse {
                    sym.unturn_point(&self.h, a, x, &c)
                } else {
                    sym.turn_point(&self.h, a, x, &c)
                }
            }
            None => {
                let h = sym.vec(self.h);
                let along = sym.scale(&h, self.q);
                if inverse {
                    sym.sub(x, &along)
                } else {
                    sym.add(x, &along)
                }
            }
        }
    }
}

/// The six other joints of `g` with joint `free` held, at q = 0 (F = I), their plan and
/// where the held joint sits; the plan must be the same at other held angles (the
/// runtime classifies the moved axes at each call).
///
/// # Errors
/// [`ClosedFormIkError::NoSuchJoint`]; the reason of the six other joints;
/// [`ClosedFormIkError::HeldJointPlacement`] where the generated solver cannot keep F
/// in the product.
pub(crate) fn reduced(g: &Geometry<f64, 7>, free: usize) -> Result<(Geometry<f64, 6>, Plan<f64>, Slot), ClosedFormIkError> {
    if free >= 7 {
        return Err(ClosedFormIkError::NoSuchJoint { joint: free + 1 });
    }
    // At a generic angle first (at 0 axes may coincide: the iiwa's A1 and A3).
    let family = g.holding(free, 0.7).classify()?.family();
    let six = g.holding(free, 0.0);
    let misplaced = ClosedFormIkError::HeldJointPlacement { joint: free + 1 };
    let plan = six.classify().map_err(|_| misplaced)?;
    let slot = match (free, &plan) {
        (0, _) => Slot::First,
        (2, Plan::Wrist { shoulder: Shoulder::Meet(_), .. }) if six.kind[2] == JointKind::Revolute => Slot::AfterShoulder,
        (3, Plan::Wrist { shoulder: Shoulder::Meet(_), .. }) if six.kind[2] == JointKind::Revolute => Slot::AfterElbow,
        _ => return Err(misplaced),
    };
    for q_free in [0.0, -2.1, 2.9] {
        if g.holding(free, q_free).classify().map(|p| p.family()) != Ok(family) {
            return Err(misplaced);
        }
    }
    Ok((six, plan, slot))
}
