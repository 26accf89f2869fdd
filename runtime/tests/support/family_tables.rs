//! Random tables of each closed-form family, shared by the runtime's and the
//! generator's closed-form tests (`#[path]`-included by both).
#![allow(dead_code, unreachable_pub)]

use denavit_runtime::{Convention, DhTable, Joint, Transform};

/// A random spherical-wrist table: axes 1 ∩ 2 (or 2 ∥ 3 when `parallel`), joint 3
/// revolute or prismatic, axes 4, 5, 6 meeting in a point off axis 3, either convention.
pub fn wrist_table(c: Convention, v: &[f64], prismatic: bool, parallel: bool) -> DhTable {
    let deg = |x: f64| x.to_radians();
    // twists away from 0 and π: 30°..150° with a sign
    let twist = |x: f64| deg(30.0 + 120.0 * x.abs()) * x.signum();
    let (a, d, t) = (|k: usize| 0.1 + 0.4 * v[k].abs(), |k: usize| 0.5 * v[k], |k: usize| twist(v[k]));
    let r = |theta: f64, d: f64, a: f64, alpha: f64| Joint::revolute(theta, d, a, alpha);
    // Joint i's axis relates to joint i+1's by row i+1 (modified: a_i, α_i of row i+1)
    // or row i (standard). `link(i)` is the (a, α) between axes i and i+1.
    let link: [(f64, f64); 5] = [
        (if parallel { a(0) } else { 0.0 }, t(1)),
        (a(2), if parallel { 0.0 } else { t(3) }),
        (0.0, t(4)),
        (0.0, t(5)),
        (0.0, t(6)),
    ];
    // d4 at least 0.1 m: with d4 = 0 the wrist centre is on axis 3 (no 6-DoF arm).
    let ds = [d(7), d(8), d(9), (0.1 + 0.4 * v[10].abs()) * v[10].signum(), 0.0, d(11)];
    let mut joints = Vec::new();
    for i in 0..6 {
        let (theta, dd) = (0.3 * v[12 + i], ds[i]);
        // wrist: standard d5 = 0 (row 5), modified d5 = 0 (row 5) both keep 4∩5 = 5∩6
        let (aa, al) = match c {
            Convention::Standard => link.get(i).copied().unwrap_or((a(18), t(19))),
            Convention::Modified => {
                if i == 0 {
                    (a(18), t(19))
                } else {
                    link[i - 1]
                }
            }
        };
        let j = if i == 2 && prismatic {
            Joint::prismatic(theta, dd, aa, al).with_limits(-0.5, 0.5)
        } else {
            r(theta, dd, aa, al)
        };
        joints.push(j);
    }
    let mut table = DhTable::new("random wrist", c).with_joints(joints).unwrap();
    table.base = Some(Transform { xyz: [v[20], v[21], v[22]], rpy: [v[23], v[24], v[25]] });
    table.tool = Some(Transform { xyz: [v[26], v[27], v[28]], rpy: [v[29], v[30], v[31]] });
    table
}

/// The (a, α) of row `i` (from 0) of an N-joint table whose axes i and i + 1 (from 1) are
/// `link[i − 1]` apart: standard DH row i holds link i (the last row the free `end`),
/// modified row i link i − 1 (the first row `end`, before axis 1).
fn row(c: Convention, link: &[(f64, f64)], end: (f64, f64), i: usize) -> (f64, f64) {
    match c {
        Convention::Standard => link.get(i).copied().unwrap_or(end),
        Convention::Modified => i.checked_sub(1).map_or(end, |k| link[k]),
    }
}

/// A random table of the UR family: axes 2 ∥ 3 ∥ 4, axes 5 and 6 meeting, the rest
/// random, either convention, with base and tool.
pub fn three_parallel_table(c: Convention, v: &[f64]) -> DhTable {
    let twist = |x: f64| (30.0 + 120.0 * x.abs()).to_radians() * x.signum();
    // (a, α) between axes i and i+1
    let link: [(f64, f64); 5] = [
        (0.3 * v[0], twist(v[1])),
        (0.2 + 0.3 * v[2].abs(), 0.0),
        (0.2 + 0.3 * v[3].abs(), 0.0),
        (0.2 * v[4], twist(v[5])),
        (0.0, twist(v[6])),
    ];
    let ds = [0.3 * v[7], 0.2 * v[8], 0.2 * v[9], 0.2 * v[10], 0.2 * v[11], 0.2 * v[12]];
    let joints = (0..6).map(|i| {
        let (a, alpha) = row(c, &link, (0.1 * v[13], twist(v[14])), i);
        Joint::revolute(0.3 * v[15 + i], ds[i], a, alpha)
    });
    let mut table = DhTable::new("random UR", c).with_joints(joints).unwrap();
    table.base = Some(Transform { xyz: [v[21], v[22], v[23]], rpy: [v[24], v[25], v[26]] });
    table.tool = Some(Transform { xyz: [v[27], v[28], v[29]], rpy: [v[30], v[31], v[0]] });
    table
}

/// A random planar arm (2R, 3R) or SCARA (3R + 1P at any place): twists 0 or π (axes
/// flipped), either convention, a base turned about z, any tool.
pub fn planar_table(c: Convention, v: &[f64], n: usize, prismatic_at: usize) -> DhTable {
    let joints = (0..n).map(|i| {
        let alpha = if v[i] < 0.0 { std::f64::consts::PI } else { 0.0 };
        let (theta, d, a) = (v[4 + i], 0.3 * v[8 + i], 0.2 + 0.4 * v[12 + i].abs());
        if n == 4 && i == prismatic_at {
            Joint::prismatic(theta, d, 0.1 * v[12 + i], alpha).with_limits(-0.3, 0.3)
        } else {
            Joint::revolute(theta, d, a, alpha)
        }
    });
    let mut table = DhTable::new("random planar", c).with_joints(joints).unwrap();
    table.base = Some(Transform { xyz: [v[16], v[17], v[18]], rpy: [0.0, 0.0, 3.0 * v[19]] });
    table.tool = Some(Transform { xyz: [0.2 * v[20], 0.2 * v[21], 0.2 * v[22]], rpy: [v[23], v[24], v[25]] });
    table
}

/// A random 7-joint table whose joint `at` (from 0: 0, 2 or 3) is held: a random
/// spherical-wrist table (axes 1 ∩ 2, joint 3 revolute) with a revolute row of random
/// d, a, α (`extra`) inserted before row `at`. Held, it lies before the shoulder, between
/// shoulder and elbow, or between elbow and wrist, and the other six joints keep their
/// relations: axes 1 ∩ 2 and a spherical wrist.
pub fn held_table(c: Convention, v: &[f64], at: usize, extra: [f64; 4]) -> DhTable {
    let six = wrist_table(c, v, false, false);
    let mut joints = six.joints.clone();
    let twist = (30.0 + 120.0 * extra[3].abs()).to_radians() * extra[3].signum();
    joints.insert(at, Joint::revolute(extra[0], 0.3 * extra[1], 0.3 * extra[2], twist)).expect("room for a 7th joint");
    let mut table = DhTable::new("random held", c).with_joints(joints).unwrap();
    table.base = six.base;
    table.tool = six.tool;
    table
}

/// A random 5R pan–pitch–roll table (the SO-100 class): axes 2 ∥ 3 ∥ 4 (twists 0 or
/// π), axis 1 at 30°–150° to them, axis 5 normal to them (twist ±90°), every offset
/// random (so the arm's plane passes beside axis 1 and the tool point lies off the roll
/// axis), either convention, with base and tool. With `through_axis_1` the arm's plane
/// holds axis 1, as the SO-100's: axis 1 normal to axes 2–4 (twist ±90°) and no offset
/// along them (d2 = d3 = d4 = 0).
pub fn pan_pitch_roll_table(c: Convention, v: &[f64], through_axis_1: bool) -> DhTable {
    use std::f64::consts::{FRAC_PI_2, PI};
    let twist = |x: f64| (30.0 + 120.0 * x.abs()).to_radians() * x.signum();
    let flip = |x: f64| if x < 0.0 { PI } else { 0.0 };
    // (a, α) between axes i and i+1
    let link: [(f64, f64); 4] = [
        (0.3 * v[0], if through_axis_1 { FRAC_PI_2.copysign(v[1]) } else { twist(v[1]) }),
        (0.2 + 0.3 * v[2].abs(), flip(v[3])),
        (0.15 + 0.3 * v[4].abs(), flip(v[5])),
        (0.1 * v[6], FRAC_PI_2.copysign(v[7])),
    ];
    let lateral = if through_axis_1 { 0.0 } else { 0.1 };
    let ds = [0.3 * v[8], lateral * v[9], lateral * v[10], lateral * v[11], 0.2 * v[12]];
    let joints = (0..5).map(|i| {
        let (a, alpha) = row(c, &link, (0.1 * v[13], twist(v[14])), i);
        Joint::revolute(0.3 * v[15 + i], ds[i], a, alpha)
    });
    let mut table = DhTable::new("random pan-pitch-roll", c).with_joints(joints).unwrap();
    table.base = Some(Transform { xyz: [v[20], v[21], v[22]], rpy: [v[23], v[24], v[25]] });
    table.tool = Some(Transform { xyz: [0.1 * v[26], 0.1 * v[27], 0.1 * v[28]], rpy: [v[29], v[30], v[31]] });
    table
}
