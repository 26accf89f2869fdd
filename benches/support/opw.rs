//! The peer crate `rs-opw-kinematics` (OPW: an ortho-parallel base and a spherical
//! wrist) and denavit's tables: the OPW parameters of a standard-DH table laid out as
//! the PUMA 560's ([`opw_parameters`]), the table of OPW parameters ([`puma_layout_table`])
//! and joint values from one OPW convention to another ([`convert`]). Shared by
//! `benches/ik.rs` and `benches/tests/opw_peer.rs` through `#[path]`.
//!
//! The layout: α = (90°, 0, −90°, 90°, −90°, 0), a_4 = a_5 = a_6 = d_5 = 0, six revolute
//! joints, no base or tool. Link by link it is the OPW model (Brandstötter, Angerer,
//! Hofbaur 2014): A_1 puts axis 2 along −y of the frame turned by q_1, so the arm plane
//! is lateral to axis 1 by b = −(d_2 + d_3); the upper arm is c_2 = a_2 and the forearm
//! a_2(OPW) = a_3 across and c_3 = d_4 along; Rx(90°) Rz(φ) Rx(−90°) = Ry(−φ) turns
//! each DH rotation about −y into OPW's about +y, hence the signs (1, −1, −1, 1, −1, 1)
//! and the zero of OPW's upright arm at q_2 + θ_2 = π/2, q_3 + θ_3 = −π/2. The frames
//! of K(q) and of OPW's forward kinematics are then the same.

use std::f64::consts::FRAC_PI_2;

use denavit::closed_form::wrap_angle;
use denavit::{Convention, DhTable, Joint, JointKind};
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;

/// The twists of the layout.
const ALPHA: [f64; 6] = [FRAC_PI_2, 0.0, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, 0.0];
/// OPW's joint angle per DH angle q_i + θ_i …
const SIGNS: [i8; 6] = [1, -1, -1, 1, -1, 1];
/// … and at q_i + θ_i = 0.
const ZERO: [f64; 6] = [0.0, FRAC_PI_2, -FRAC_PI_2, 0.0, 0.0, 0.0];
/// How closely a twist must be the layout's, rad.
const TWIST_TOL: f64 = 1e-12;

/// The OPW parameters of `table` in its own joint values: a1 = a_1, c1 = d_1,
/// c2 = a_2, a2 = a_3, b = −(d_2 + d_3), c3 = d_4, c4 = d_6, the signs s of the layout
/// and offsets −(s_i θ_i + zero_i), so that OPW's angle s_i q_i − offset_i is the
/// layout's.
///
/// # Errors
/// Why the table is not in the layout (the first condition that fails).
pub(crate) fn opw_parameters(table: &DhTable) -> Result<Parameters, String> {
    let j = &table.joints;
    if table.convention != Convention::Standard || j.len() != 6 {
        return Err(format!("{}: not a 6-joint standard-DH table", table.name));
    }
    if table.base.is_some() || table.tool.is_some() {
        return Err(format!("{}: a base or tool transform", table.name));
    }
    for (i, joint) in j.iter().enumerate() {
        if joint.kind != JointKind::Revolute {
            return Err(format!("{}: joint {} is prismatic", table.name, i + 1));
        }
        if (joint.alpha - ALPHA[i]).abs() > TWIST_TOL {
            return Err(format!(
                "{}: α_{} is {}°, not {}°",
                table.name,
                i + 1,
                joint.alpha.to_degrees(),
                ALPHA[i].to_degrees()
            ));
        }
    }
    let off_axis = [j[3].a, j[4].a, j[5].a, j[4].d];
    if off_axis.iter().any(|&x| x != 0.0) {
        return Err(format!("{}: a_4, a_5, a_6, d_5 = {off_axis:?}, not a spherical wrist on axis 4", table.name));
    }
    Ok(Parameters {
        a1: j[0].a,
        a2: j[2].a,
        b: -(j[1].d + j[2].d),
        c1: j[0].d,
        c2: j[1].a,
        c3: j[3].d,
        c4: j[5].d,
        offsets: std::array::from_fn(|i| -(f64::from(SIGNS[i]) * j[i].theta + ZERO[i])),
        sign_corrections: SIGNS,
        dof: 6,
    })
}

/// The table in the layout with the lengths of `p` (θ = 0, d_2 = 0, no limits): the
/// inverse of [`opw_parameters`] up to the joint convention (see [`convert`]).
///
/// # Panics
/// Never for six joints (`with_joints` fails only on a joint count).
pub(crate) fn puma_layout_table(name: &str, p: &Parameters) -> DhTable {
    let a = [p.a1, p.c2, p.a2, 0.0, 0.0, 0.0];
    let d = [p.c1, 0.0, -p.b, p.c3, 0.0, p.c4];
    let joints = (0..6).map(|i| Joint::revolute(0.0, d[i], a[i], ALPHA[i]));
    DhTable::new(name, Convention::Standard).with_joints(joints).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The joint values in the convention of `to` of OPW angles given as `q` in the
/// convention of `from` (the same lengths): OPW's angle s_i q_i − offset_i is the same,
/// so q'_i = s'_i (s_i q_i − offset_i + offset'_i), wrapped into (−π, π].
pub(crate) fn convert(from: &Parameters, to: &Parameters, q: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| {
        let angle = f64::from(from.sign_corrections[i]) * q[i] - from.offsets[i];
        wrap_angle(f64::from(to.sign_corrections[i]) * (angle + to.offsets[i]))
    })
}
