//! Lengths that look like millimetres: in a file without a length unit, lengths are
//! metres, so the IRB 120's `d = 290` from its data sheet loads as a 290 m link without
//! an error. A file whose largest `a` or `d` is beyond [`LIKELY_MILLIMETRES`] gets one
//! [`TableWarning::LengthsLikeMillimetres`], at that value.

use core::ops::Range;

use super::raw::RawTable;
use crate::model::table::TableWarning;

/// The length (m) beyond which a bare `a` or `d` is more likely millimetres than metres.
const LIKELY_MILLIMETRES: f64 = 10.0;

/// The warning at the largest |a| or |d| of `raw`, if that is beyond
/// [`LIKELY_MILLIMETRES`] and the file gives no length unit.
pub(super) fn millimetre_like(raw: &RawTable) -> Option<(TableWarning, Range<usize>)> {
    if raw.units.as_ref().is_some_and(|u| u.get_ref().length.is_some()) {
        return None;
    }
    let cells = raw.joint.iter().enumerate().flat_map(|(i, j)| {
        let j = j.get_ref();
        [(i, "d", &j.d), (i, "a", &j.a)]
    });
    let (joint, field, v) = cells.max_by(|x, y| x.2.get_ref().0.abs().total_cmp(&y.2.get_ref().0.abs()))?;
    (v.get_ref().0.abs() > LIKELY_MILLIMETRES).then(|| (TableWarning::LengthsLikeMillimetres { joint, field }, v.span()))
}
