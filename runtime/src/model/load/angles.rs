//! Bare angles: in a file without an angle unit, angles are radians, so `alpha = -90`
//! or `limits = [-165, 165]` load as −90 rad and ±165 rad without an error. Every
//! angle key with a value beyond ±2π gets a [`TableWarning::BareAngle`] at that value.

use core::f64::consts::TAU;
use core::ops::Range;

use super::raw::{Num, Nums, RawTable, Spanned};
use crate::model::table::TableWarning;

/// The bare-angle warnings of `raw`, each with the span of its value (for `limits`
/// and `rpy`, of the array), one per key; none when the file gives an angle unit.
pub(super) fn bare_angles(raw: &RawTable) -> Vec<(TableWarning, Range<usize>)> {
    if raw.units.as_ref().is_some_and(|u| u.get_ref().angle.is_some()) {
        return Vec::new();
    }
    let mut out = Vec::new();
    let mut warn = |joint, field, span| out.push((TableWarning::BareAngle { joint, field }, span));
    for (field, pose) in [("base", &raw.base), ("tool", &raw.tool)] {
        if let Some(rpy) = pose.as_ref().and_then(|p| p.get_ref().rpy.as_ref()).filter(|v| beyond(v)) {
            warn(None, field, rpy.span());
        }
    }
    for (i, j) in raw.joint.iter().enumerate() {
        let j = j.get_ref();
        for (field, v) in [("theta", &j.theta), ("alpha", &j.alpha)] {
            if exceeds(v) {
                warn(Some(i), field, v.span());
            }
        }
        let revolute = j.kind.get_ref() == "revolute";
        if let Some(limits) = j.limits.as_ref().filter(|l| revolute && beyond(l)) {
            warn(Some(i), "limits", limits.span());
        }
    }
    out
}

/// |x| > 2π.
fn exceeds(v: &Spanned<Num>) -> bool {
    v.get_ref().0.abs() > TAU
}

/// Some element |x| > 2π.
fn beyond(v: &Nums) -> bool {
    v.get_ref().iter().any(exceeds)
}
