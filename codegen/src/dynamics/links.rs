//! The chain in joint frames and its inertial parameters, regrouped.
//!
//! Joint frame J_k sits on joint k's axis (its z) and moves with link k:
//! J_k = J_{k−1}·Rx(α)·Tx(a)·Rz(θ_k)·Tz(d_k), with (α, a) the twist and length before
//! joint k — α_{k−1}, a_{k−1} of the previous row in standard DH (none for k = 1),
//! those of row k in modified DH. J_0 is frame 0, so modified DH frames are the J_k and a
//! standard DH frame is k = J_k·Tx(a_k)·Rx(α_k).
//!
//! Regrouping (Khalil & Kleinfinger's base parameters): the part S of link k's inertia
//! that is invariant under the motion of joint k and has S s_k = 0 (s_k the joint's
//! twist) contributes the same energy on link k − 1, so it moves there (and off to the
//! fixed base from link 1): for a revolute joint m, the first moment along z and
//! YY·diag(1, 1, 0); for a prismatic joint the rotational inertia I_O. Revolute links
//! keep no mass, and zero parameters (exact zeros only, see [`grouped_inertias`])
//! vanish from the symbolic passes.

use denavit_runtime::transform::transform_matrix;
use denavit_runtime::{Convention, DhTable, JointKind};

use super::algebra::{mat_mul, transpose, PseudoInertia, Numbers, M3, V3};
use crate::expr::{sin_cos_exact, snap, snap_angle};

/// Joint k's place in the chain of joint frames.
#[derive(Clone, Copy, Debug)]
pub(crate) struct JointFrame {
    /// Revolute or prismatic.
    pub(crate) kind: JointKind,
    /// (sin α, cos α) of the twist before the joint, exact at multiples of π/2.
    pub(crate) alpha: (f64, f64),
    /// The length a before the joint.
    pub(crate) a: f64,
    /// θ, or its offset for a revolute joint, snapped to a multiple of π/2 where near.
    pub(crate) theta: f64,
    /// d, or its offset for a prismatic joint.
    pub(crate) d: f64,
}

/// Rx by (sin α, cos α).
pub(crate) fn rot_x((s, c): (f64, f64)) -> M3<f64> {
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

/// Rz(θ), exact at multiples of π/2.
fn rot_z(theta: f64) -> M3<f64> {
    let (s, c) = sin_cos_exact(theta);
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

/// The joint frames of the table, joint 1 first.
pub(crate) fn joint_frames(table: &DhTable) -> Vec<JointFrame> {
    let rows = &table.joints;
    (0..rows.len())
        .map(|k| {
            let before = match table.convention {
                Convention::Modified => Some(&rows[k]),
                Convention::Standard => k.checked_sub(1).map(|p| &rows[p]),
            };
            let (alpha, a) = before.map_or(((0.0, 1.0), 0.0), |r| (sin_cos_exact(r.alpha), snap(r.a)));
            let j = &rows[k];
            JointFrame { kind: j.kind, alpha, a, theta: snap_angle(j.theta), d: snap(j.d) }
        })
        .collect()
}

/// The rotation and origin of J_k in J_{k−1} with q_k = 0.
fn rest_pose(f: &JointFrame) -> (M3<f64>, V3<f64>) {
    let rx = rot_x(f.alpha);
    let rot = mat_mul(&mut Numbers, &rx, &rot_z(f.theta));
    let (s, c) = f.alpha;
    (rot, [f.a, snap(-s * f.d), snap(c * f.d)])
}

fn zero_inertia() -> PseudoInertia<f64> {
    PseudoInertia { m: 0.0, h: [0.0; 3], i: [[0.0; 3]; 3] }
}

/// The rotation and origin of link frame k in joint frame J_k: the identity in modified
/// DH, Tx(a_k)·Rx(α_k) in standard DH.
pub(crate) fn link_in_joint_frame(table: &DhTable, k: usize) -> (M3<f64>, V3<f64>) {
    let j = &table.joints[k];
    match table.convention {
        Convention::Modified => (rot_x((0.0, 1.0)), [0.0; 3]),
        Convention::Standard => (rot_x(sin_cos_exact(j.alpha)), [snap(j.a), 0.0, 0.0]),
    }
}

/// Link k's inertia about J_k's origin, in J_k (zero for a link without parameters).
fn link_inertia(table: &DhTable, k: usize) -> PseudoInertia<f64> {
    let j = &table.joints[k];
    let Some(li) = j.inertial else { return zero_inertia() };
    let (rot, p) = link_in_joint_frame(table, k);
    let t = li.inertia;
    let c: [f64; 3] = li.com.into();
    let m = li.mass;
    // About the centre of mass, then the parallel-axis term −m [c]×² = m (cᵀc 1 − c cᵀ).
    let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    let i =
        std::array::from_fn(|r| std::array::from_fn(|s| t[(r, s)] + m * (if r == s { cc } else { 0.0 } - c[r] * c[s])));
    let at_frame = PseudoInertia { m, h: c.map(|x| m * x), i };
    at_frame.moved(&mut Numbers, &rot, p)
}

/// The regrouped inertias, link 1 first, as computed: nothing is dropped for being
/// small next to the other parameters (a 1e-9 kg·m² tool on a 1000 kg arm stays), and
/// only exact zeros vanish, when the DAG folds the products they enter. Exact zeros are
/// what regrouping makes of the parts it moves (m, h_z, I_yy of a revolute link) and
/// what the table writes; the rotations are exact at multiples of π/2, so no
/// cancellation residue of a few ulps arises in the zoo (their counts are the same
/// with a 1e-12 cut-off or without), and where an odd twist leaves one it costs an
/// operation, not accuracy. (The DAG's constants are snapped at
/// [`Settings::snap`](crate::settings::Settings::snap) = 1e-15, in SI units far below
/// any link's parameters.)
pub(crate) fn grouped_inertias(table: &DhTable, frames: &[JointFrame]) -> Vec<PseudoInertia<f64>> {
    let n = frames.len();
    let mut out: Vec<PseudoInertia<f64>> = (0..n).map(|k| link_inertia(table, k)).collect();
    for k in (0..n).rev() {
        let (keep, moved) = split(&out[k], frames[k].kind);
        out[k] = keep;
        if k > 0 {
            let (rot, p) = rest_pose(&frames[k]);
            let moved = moved.moved(&mut Numbers, &rot, p);
            out[k - 1] = out[k - 1].plus(&mut Numbers, &moved);
        }
    }
    out
}

/// (kept on the link, moved to its parent).
fn split(x: &PseudoInertia<f64>, kind: JointKind) -> (PseudoInertia<f64>, PseudoInertia<f64>) {
    match kind {
        JointKind::Revolute => {
            let yy = x.i[1][1];
            let mut keep = *x;
            keep.m = 0.0;
            keep.h[2] = 0.0;
            keep.i[0][0] -= yy;
            keep.i[1][1] = 0.0;
            let mut moved = zero_inertia();
            moved.m = x.m;
            moved.h[2] = x.h[2];
            moved.i[0][0] = yy;
            moved.i[1][1] = yy;
            (keep, moved)
        }
        JointKind::Prismatic => (PseudoInertia { m: x.m, h: x.h, i: [[0.0; 3]; 3] }, PseudoInertia { m: 0.0, h: [0.0; 3], i: x.i }),
    }
}

/// Gravity in frame 0: R_baseᵀ g.
pub(crate) fn base_gravity(table: &DhTable) -> V3<f64> {
    let m = table.base.as_ref().map_or_else(denavit_runtime::nalgebra::Matrix4::identity, transform_matrix::<f64>);
    let rot: M3<f64> = std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)]));
    let rt = transpose(&rot);
    let g = table.gravity;
    rt.map(|row| snap(row[0] * g[0] + row[1] * g[1] + row[2] * g[2]))
}
