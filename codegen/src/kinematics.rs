//! Symbolic kinematics of a DH table: K(q), the frames base·A_1⋯A_i, the geometric
//! Jacobian and J̇ q̇ (from J's nodes) as DAG nodes, built to need few operations.
//!
//! The chain is a word of elementary transforms, per row Rz(θ) Tz(d) Tx(a) Rx(α)
//! (standard) or Rx(α) Tx(a) Rz(θ) Tz(d) (modified). Rotations are multiplied out from
//! the base (the prefix R), keeping the rotations about z that follow each other
//! unmultiplied as one angle, R·Rz(φ): parallel revolute axes give Rz(q_i + q_{i+1})
//! with one `sin_cos`. Positions are computed from the tool back (the suffix
//! v = Σ_j Rz(ψ_j) u_j, one term per pending angle), so that p is nested like Horner;
//! offsets along the last z (d_n, a tool along z) may instead be added as d·z_n to K's
//! origin, when that is cheaper.
//! Column i of J is J_v = R·(z × Rz(φ) v), J_ω = R z for a revolute joint, J_v = R z
//! for a prismatic one, with R·Rz(φ) the prefix and v the suffix at joint i's axis
//! — which is z_i × (p − o_i) of the lecture, without forming p − o_i. A column may
//! instead rotate its two vectors from the axis back to the base one elementary
//! rotation at a time (the wrist axes of the PUMA formed before Rz(q1), then rotated
//! by it once), where that is cheaper with the columns before it.

use denavit_runtime::transform::transform_matrix;
use denavit_runtime::{Convention, DhTable, JointKind, Transform};

use crate::expr::{sin_cos_exact, snap, snap_angle, Dag, Id, Var};

/// The symbolic model of a table's kinematics in one DAG (shared subexpressions).
#[derive(Clone, Debug)]
pub struct KinematicsModel {
    /// The expressions.
    pub dag: Dag,
    /// K(q), the top three rows row-major (the bottom row is [0, 0, 0, 1]).
    pub fk: [Id; 12],
    /// The frames base·A_1⋯A_i, each as `fk`.
    pub frames: Vec<[Id; 12]>,
    /// J(q) column by column, [J_v; J_ω].
    pub jacobian: Vec<[Id; 6]>,
    /// J̇ q̇ = [Σ_i (ω_{i−1} + ω_i) × J_v,i q̇_i; Σ_i ω_{i−1} × ω_i] from J's nodes.
    pub jacobian_dot_qd: [Id; 6],
}

/// A sum of joint variables plus a constant.
#[derive(Clone, Debug, PartialEq, Default)]
struct Angle {
    joints: Vec<u16>,
    offset: f64,
}

impl Angle {
    fn plus(&self, other: &Self) -> Self {
        let mut joints = [self.joints.as_slice(), other.joints.as_slice()].concat();
        joints.sort_unstable();
        Self { joints, offset: snap_angle(self.offset + other.offset) }
    }

    fn is_zero(&self) -> bool {
        self.joints.is_empty() && self.offset == 0.0
    }
}

/// One elementary transform of the chain.
#[derive(Clone, Debug)]
enum Op {
    Rz(Angle),
    Tz(Id),
    Tx(f64),
    Rx(f64),
}

type Vec3 = [Id; 3];
/// A rotation by its columns x, y, z.
type Rot = [Vec3; 3];
/// The suffix Σ_j Rz(ψ_j) u_j.
type Suffix = Vec<(Angle, Vec3)>;

/// The DH word, with where each joint's axis (its Rz) and frame end sit in it.
struct Word {
    ops: Vec<Op>,
    axis: Vec<usize>,
    frame_end: Vec<usize>,
}

/// Names the table's lengths as cells of `dag` (`d1`; `a1` standard, `a0` for row 1 of
/// a modified table, which holds a_{i−1}), for the kinematics and the closed-form IK.
pub(crate) fn name_cells(dag: &mut Dag, table: &DhTable) {
    for (i, j) in table.joints.iter().enumerate() {
        dag.name_cell(j.d, format!("d{}", i + 1));
        let a_index = match table.convention {
            Convention::Standard => i + 1,
            Convention::Modified => i,
        };
        dag.name_cell(j.a, format!("a{a_index}"));
    }
}

/// The word of A_1 ⋯ A_N, the table's lengths as named cells ([`name_cells`]).
fn dh_transforms(dag: &mut Dag, table: &DhTable) -> Word {
    name_cells(dag, table);
    let (mut ops, mut axis, mut frame_end) = (Vec::new(), Vec::new(), Vec::new());
    for (i, j) in table.joints.iter().enumerate() {
        let i16 = u16::try_from(i).unwrap_or(u16::MAX);
        let dk = dag.constant(j.d);
        let (theta, d) = match j.kind {
            JointKind::Revolute => (Angle { joints: vec![i16], offset: snap_angle(j.theta) }, dk),
            JointKind::Prismatic => {
                let q = dag.var(Var::Q(i16));
                (Angle { joints: vec![], offset: snap_angle(j.theta) }, dag.add(q, dk))
            }
        };
        let (a, alpha) = (snap(j.a), j.alpha);
        let row = match table.convention {
            Convention::Standard => [Op::Rz(theta), Op::Tz(d), Op::Tx(a), Op::Rx(alpha)],
            Convention::Modified => [Op::Rx(alpha), Op::Tx(a), Op::Rz(theta), Op::Tz(d)],
        };
        let at = match table.convention {
            Convention::Standard => 0,
            Convention::Modified => 2,
        };
        axis.push(ops.len() + at);
        frame_end.push(ops.len() + 3);
        ops.extend(row);
    }
    Word { ops, axis, frame_end }
}

/// A fixed transform's rotation and translation.
type Fixed = ([[f64; 3]; 3], [f64; 3]);

/// The rotation and translation of a fixed transform (identity when absent), snapped.
fn fixed(t: Option<&Transform>) -> Fixed {
    let m = t.map_or_else(denavit_runtime::nalgebra::Matrix4::identity, transform_matrix::<f64>);
    (std::array::from_fn(|r| std::array::from_fn(|c| snap(m[(r, c)]))), std::array::from_fn(|r| snap(m[(r, 3)])))
}

struct Builder {
    dag: Dag,
}

impl Builder {
    fn k(&mut self, x: f64) -> Id {
        self.dag.constant(x)
    }

    fn consts(&mut self, v: [f64; 3]) -> Vec3 {
        v.map(|x| self.k(x))
    }

    /// The node of q_{j1} + q_{j2} + … + offset, summed in joint order so that
    /// q1 + q2 is shared by q1 + q2 + q4.
    fn angle(&mut self, a: &Angle) -> Id {
        let mut acc: Option<Id> = None;
        for &j in &a.joints {
            let q = self.dag.var(Var::Q(j));
            acc = Some(acc.map_or(q, |s| self.dag.add(s, q)));
        }
        let off = self.k(a.offset);
        acc.map_or(off, |s| self.dag.add(s, off))
    }

    /// (sin, cos) of the angle.
    fn trig(&mut self, a: &Angle) -> (Id, Id) {
        let n = self.angle(a);
        (self.dag.sin(n), self.dag.cos(n))
    }

    /// a·x + b·y.
    fn lin(&mut self, a: Id, x: Id, b: Id, y: Id) -> Id {
        let ax = self.dag.mul(a, x);
        let by = self.dag.mul(b, y);
        self.dag.add(ax, by)
    }

    /// u + v.
    fn plus(&mut self, u: Vec3, v: Vec3) -> Vec3 {
        std::array::from_fn(|k| self.dag.add(u[k], v[k]))
    }

    /// acc + u × v.
    fn plus_cross(&mut self, acc: Vec3, u: Vec3, v: Vec3) -> Vec3 {
        let cross = std::array::from_fn(|k| {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            let (a, b) = (self.dag.mul(u[i], v[j]), self.dag.mul(u[j], v[i]));
            self.dag.sub(a, b)
        });
        self.plus(acc, cross)
    }

    /// R·Rz(φ): x' = x c + y s, y' = y c − x s.
    fn rot_z(&mut self, [x, y, z]: Rot, phi: &Angle) -> Rot {
        let (s, c) = self.trig(phi);
        let ns = self.dag.neg(s);
        let x2 = std::array::from_fn(|k| self.lin(c, x[k], s, y[k]));
        let y2 = std::array::from_fn(|k| self.lin(c, y[k], ns, x[k]));
        [x2, y2, z]
    }

    /// R·Rx(α): y' = y c + z s, z' = z c − y s.
    fn rot_x(&mut self, [x, y, z]: Rot, alpha: f64) -> Rot {
        let (s, c) = sin_cos_exact(alpha);
        let (s, c, ns) = (self.k(s), self.k(c), self.k(-s));
        let y2 = std::array::from_fn(|k| self.lin(c, y[k], s, z[k]));
        let z2 = std::array::from_fn(|k| self.lin(c, z[k], ns, y[k]));
        [x, y2, z2]
    }

    /// Rx(α)·v = [v_x, c v_y − s v_z, s v_y + c v_z].
    fn vec_rot_x(&mut self, v: Vec3, alpha: f64) -> Vec3 {
        let (s, c) = sin_cos_exact(alpha);
        let (s, c, ns) = (self.k(s), self.k(c), self.k(-s));
        [v[0], self.lin(c, v[1], ns, v[2]), self.lin(s, v[1], c, v[2])]
    }

    /// R·M for a constant M.
    fn rot_const(&mut self, r: Rot, m: [[f64; 3]; 3]) -> Rot {
        std::array::from_fn(|j| std::array::from_fn(|k| self.combine(&r.map(|col| col[k]), [m[0][j], m[1][j], m[2][j]])))
    }

    /// M·v for a constant M.
    fn const_vec(&mut self, m: [[f64; 3]; 3], v: Vec3) -> Vec3 {
        std::array::from_fn(|k| self.combine(&v, m[k]))
    }

    /// Σ_k m_k·v_k.
    fn combine(&mut self, v: &Vec3, m: [f64; 3]) -> Id {
        let mut acc = self.k(0.0);
        for (&x, mk) in v.iter().zip(m) {
            let mk = self.k(mk);
            let t = self.dag.mul(mk, x);
            acc = self.dag.add(acc, t);
        }
        acc
    }

    /// Σ_j Rz(ψ_j + φ) u_j.
    fn materialize(&mut self, suffix: &Suffix, phi: &Angle) -> Vec3 {
        let mut acc = self.consts([0.0; 3]);
        for (psi, u) in suffix {
            let (s, c) = self.trig(&psi.plus(phi));
            let ns = self.dag.neg(s);
            let v = [self.lin(c, u[0], ns, u[1]), self.lin(s, u[0], c, u[1]), u[2]];
            acc = self.plus(acc, v);
        }
        acc
    }

    /// The suffix plus the local vector u (no pending rotation).
    fn push_local(&mut self, suffix: &mut Suffix, u: Vec3) {
        match suffix.iter_mut().find(|(a, _)| a.is_zero()) {
            Some((_, v)) => *v = self.plus(*v, u),
            None => suffix.push((Angle::default(), u)),
        }
    }

    fn frame(&mut self, r: Rot, phi: &Angle, p: Vec3) -> [Id; 12] {
        let [x, y, z] = self.rot_z(r, phi);
        std::array::from_fn(|e| [x, y, z, p][e % 4][e / 4])
    }
}

/// The prefix R·Rz(φ) at a joint's axis.
type AxisPrefix = (Rot, Angle);

/// What the pass from the base gives: the frames, the prefix at each axis, and the
/// rotation of K (the tool's included).
struct FromBase {
    frames: Vec<[Id; 12]>,
    prefixes: Vec<AxisPrefix>,
    rotation: Rot,
}

/// The symbolic model of the table's kinematics: `frames`, `fk` and `jacobian`
/// in one DAG.
#[must_use]
pub fn model(table: &DhTable) -> KinematicsModel {
    let mut b = Builder { dag: Dag::new() };
    let w = dh_transforms(&mut b.dag, table);
    let base = fixed(table.base.as_ref());
    let tool = fixed(table.tool.as_ref());
    let from_base = frames(&mut b, &w, base, tool.0);
    let t = b.consts(tool.1);
    let (v0, suffixes) = suffix_pass(&mut b, &w, t, w.ops.len());
    let fk = fk(&mut b, &w, base, tool, from_base.rotation, v0);
    let jacobian = jacobian(&mut b, table, &w, base.0, &from_base.prefixes, &suffixes);
    let jacobian_dot_qd = jacobian_dot_qd(&mut b, &jacobian);
    KinematicsModel { dag: b.dag, fk, frames: from_base.frames, jacobian, jacobian_dot_qd }
}

/// The frames base·A_1⋯A_i, by multiplying the rotations out from the base (the
/// prefix R), and the rotation of K, tool `tool_r` included.
fn frames(b: &mut Builder, w: &Word, (base_r, base_t): Fixed, tool_r: [[f64; 3]; 3]) -> FromBase {
    let cols = |m: [[f64; 3]; 3]| std::array::from_fn(|c| [m[0][c], m[1][c], m[2][c]]);
    let mut r: Rot = cols(base_r).map(|c| b.consts(c));
    let mut phi = Angle::default();
    let mut p = b.consts(base_t);
    let mut prefixes: Vec<AxisPrefix> = Vec::with_capacity(w.axis.len());
    let mut frames = Vec::with_capacity(w.axis.len());
    for (m, op) in w.ops.iter().enumerate() {
        if w.axis.contains(&m) {
            prefixes.push((r, phi.clone()));
        }
        match op {
            Op::Rz(t) => phi = phi.plus(t),
            Op::Tz(d) => p = std::array::from_fn(|k| {
                let t = b.dag.mul(*d, r[2][k]);
                b.dag.add(p[k], t)
            }),
            Op::Tx(a) => {
                let (s, c) = b.trig(&phi);
                let a = b.k(*a);
                let (ac, as_) = (b.dag.mul(a, c), b.dag.mul(a, s));
                p = std::array::from_fn(|k| {
                    let t = b.lin(ac, r[0][k], as_, r[1][k]);
                    b.dag.add(p[k], t)
                });
            }
            Op::Rx(alpha) => {
                if sin_cos_exact(*alpha) != (0.0, 1.0) {
                    let rz = b.rot_z(r, &phi);
                    r = b.rot_x(rz, *alpha);
                    phi = Angle::default();
                }
            }
        }
        if w.frame_end.contains(&m) {
            frames.push(b.frame(r, &phi, p));
        }
    }
    let rz = b.rot_z(r, &phi);
    FromBase { frames, prefixes, rotation: b.rot_const(rz, tool_r) }
}

/// K(q): the rotation of [`frames`] and the tool point base·v0 (v0 the suffix at the
/// base), or — where cheaper — the point before the offsets along the last z plus
/// d·z_n.
fn fk(b: &mut Builder, w: &Word, (base_r, base_t): Fixed, (tool_r, tool_t): Fixed, [x, y, z]: Rot, v0: Vec3) -> [Id; 12] {
    let tail = z_tail(w, tool_r, tool_t).map(|(cut, mut ds)| {
        ds.push(b.k(tool_t[2]));
        (cut, ds)
    });
    let tail = tail.filter(|(_, ds)| ds.iter().any(|&d| b.dag.as_const(d) != Some(0.0)));
    let bt = b.consts(base_t);
    let rv = b.const_vec(base_r, v0);
    let mut tool_p = b.plus(rv, bt);
    if let Some((cut, ds)) = tail {
        let zero = b.consts([0.0; 3]);
        let (v, _) = suffix_pass(b, w, zero, cut);
        let rv = b.const_vec(base_r, v);
        let ds = ds.into_iter().reduce(|x, y| b.dag.add(x, y)).unwrap_or(zero[0]);
        let dz = z.map(|zk| b.dag.mul(ds, zk));
        let p = b.plus(rv, dz);
        let p = b.plus(p, bt);
        // Rotating the offsets with the rest may share more: the cheaper form wins.
        let cost = |dag: &Dag, p: &Vec3| dag.cost(&[p.as_slice(), &x, &y, &z].concat());
        if cost(&b.dag, &p) < cost(&b.dag, &tool_p) {
            tool_p = p;
        }
    }
    std::array::from_fn(|e| [x, y, z, tool_p][e % 4][e / 4])
}

/// J(q) column by column: each column in the cheaper of its two forms ([`column`] from
/// the prefix, [`column_by_vectors`] rotated back) with the columns before it, unless
/// all columns from the prefix cost less.
fn jacobian(b: &mut Builder, table: &DhTable, w: &Word, base_r: [[f64; 3]; 3], prefixes: &[AxisPrefix], suffixes: &[Suffix]) -> Vec<[Id; 6]> {
    let kinds: Vec<JointKind> = table.joints.iter().map(|j| j.kind).collect();
    let by_prefix: Vec<[Id; 6]> = (0..kinds.len()).map(|i| column(b, kinds[i], &prefixes[i], &suffixes[i])).collect();
    let cost = |dag: &Dag, cols: &[[Id; 6]]| dag.cost(cols.as_flattened());
    let mut mixed: Vec<[Id; 6]> = Vec::with_capacity(kinds.len());
    for (i, &col) in by_prefix.iter().enumerate() {
        let by_vectors = column_by_vectors(b, w, base_r, kinds[i], w.axis[i], &suffixes[i]);
        let with = |c: [Id; 6]| [mixed.as_slice(), &[c]].concat();
        let cheaper = if cost(&b.dag, &with(by_vectors)) < cost(&b.dag, &with(col)) { by_vectors } else { col };
        mixed.push(cheaper);
    }
    if cost(&b.dag, &mixed) < cost(&b.dag, &by_prefix) { mixed } else { by_prefix }
}

/// The suffix at the base (materialized) and at each axis, from the tool point `t` back
/// through the ops before `end`.
fn suffix_pass(b: &mut Builder, w: &Word, t: Vec3, end: usize) -> (Vec3, Vec<Suffix>) {
    let mut suffix: Suffix = Vec::new();
    b.push_local(&mut suffix, t);
    let mut suffixes: Vec<Suffix> = vec![Vec::new(); w.axis.len()];
    for (m, op) in w.ops[..end].iter().enumerate().rev() {
        match op {
            Op::Rz(t) => suffix.iter_mut().for_each(|(a, _)| *a = a.plus(t)),
            Op::Tz(d) => {
                let u = [b.k(0.0), b.k(0.0), *d];
                b.push_local(&mut suffix, u);
            }
            Op::Tx(a) => {
                let u = b.consts([*a, 0.0, 0.0]);
                b.push_local(&mut suffix, u);
            }
            Op::Rx(alpha) => {
                if sin_cos_exact(*alpha) != (0.0, 1.0) {
                    let v = b.materialize(&suffix, &Angle::default());
                    let v = b.vec_rot_x(v, *alpha);
                    suffix = vec![(Angle::default(), v)];
                }
            }
        }
        if let Some(i) = w.axis.iter().position(|&a| a == m) {
            suffixes[i] = suffix.clone();
        }
    }
    (b.materialize(&suffix, &Angle::default()), suffixes)
}

/// Where the chain ends in translations along the last z axis (only Rz, Tz, Tx(0) and
/// Rx(0) after it, and a tool without rotation translating along z), and the offsets
/// d_k of those Tz: K's origin is then the point before them plus (Σ d_k + tool z) z_n,
/// without rotating the offsets through the wrist.
fn z_tail(w: &Word, tool_r: [[f64; 3]; 3], tool_t: [f64; 3]) -> Option<(usize, Vec<Id>)> {
    let identity = (0..3).all(|r| (0..3).all(|c| tool_r[r][c] == if r == c { 1.0 } else { 0.0 }));
    if !identity || tool_t[0] != 0.0 || tool_t[1] != 0.0 {
        return None;
    }
    let cut = w.ops.iter().rposition(|op| match op {
        Op::Rz(_) | Op::Tz(_) => false,
        Op::Tx(a) => *a != 0.0,
        Op::Rx(alpha) => sin_cos_exact(*alpha) != (0.0, 1.0),
    })? + 1;
    let ds: Vec<Id> = w.ops[cut..].iter().filter_map(|op| match op {
        Op::Tz(d) => Some(*d),
        _ => None,
    }).collect();
    Some((cut, ds))
}

/// base·(ops before `end`)·u, applied to the vector from the right: the rotations
/// about z that follow each other as one angle, 4 mul each (fewer where u has zeros),
/// and Rx(α); no rotation matrix is formed.
fn rotate_back(b: &mut Builder, w: &Word, base_r: [[f64; 3]; 3], end: usize, u: Vec3) -> Vec3 {
    let mut v = u;
    let mut pending = Angle::default();
    for op in w.ops[..end].iter().rev() {
        match op {
            Op::Rz(t) => pending = pending.plus(t),
            Op::Rx(alpha) if sin_cos_exact(*alpha) != (0.0, 1.0) => {
                v = b.materialize(&vec![(pending, v)], &Angle::default());
                v = b.vec_rot_x(v, *alpha);
                pending = Angle::default();
            }
            _ => {}
        }
    }
    let v = b.materialize(&vec![(pending, v)], &Angle::default());
    b.const_vec(base_r, v)
}

/// Column i of J as [`column`], each 3-vector rotated to the base by [`rotate_back`]
/// from the joint's axis (at op `at`): R (z × w) = R [−w_y, w_x, 0] and R z.
fn column_by_vectors(b: &mut Builder, w: &Word, base_r: [[f64; 3]; 3], kind: JointKind, at: usize, suffix: &Suffix) -> [Id; 6] {
    let (zero, one) = (b.k(0.0), b.k(1.0));
    let z = rotate_back(b, w, base_r, at, [zero, zero, one]);
    match kind {
        JointKind::Revolute => {
            let v = b.materialize(suffix, &Angle::default());
            let nvy = b.dag.neg(v[1]);
            let jv = rotate_back(b, w, base_r, at, [nvy, v[0], zero]);
            [jv[0], jv[1], jv[2], z[0], z[1], z[2]]
        }
        JointKind::Prismatic => [z[0], z[1], z[2], zero, zero, zero],
    }
}

/// Column i of J: [R(z × Rz(φ) v); R z] revolute, [R z; 0] prismatic.
fn column(b: &mut Builder, kind: JointKind, (r, phi): &AxisPrefix, suffix: &Suffix) -> [Id; 6] {
    let [x, y, z] = *r;
    let zero = b.k(0.0);
    match kind {
        JointKind::Revolute => {
            let w = b.materialize(suffix, phi);
            let nwy = b.dag.neg(w[1]);
            let jv: Vec3 = std::array::from_fn(|k| b.lin(w[0], y[k], nwy, x[k]));
            [jv[0], jv[1], jv[2], z[0], z[1], z[2]]
        }
        JointKind::Prismatic => [z[0], z[1], z[2], zero, zero, zero],
    }
}

/// J̇ q̇ from the columns of J, in the cheaper of two groupings of the runtime's sum
/// (`jacobian_dot::jacobian_dot_qd`), with v_i = J_v,i q̇_i and w_i = J_ω,i q̇_i:
/// from the base, ω_i = ω_{i−1} + w_i (ω_0 = 0),
/// [Σ_i (ω_{i−1} + ω_i) × v_i; Σ_i ω_{i−1} × w_i] (ω_{i−1} × ω_i without ω × ω = 0);
/// from the tool, V_i = Σ_{k>i} v_k and W_i = Σ_{k>i} w_k,
/// [Σ_i w_i × (v_i + V_i + V_i); Σ_i w_i × W_i], to which a prismatic joint (w_i = 0)
/// adds nothing but its v_i.
fn jacobian_dot_qd(b: &mut Builder, jacobian: &[[Id; 6]]) -> [Id; 6] {
    let rates: Vec<(Vec3, Vec3)> = jacobian
        .iter()
        .enumerate()
        .map(|(i, column)| {
            let qd = b.dag.var(Var::Qd(u16::try_from(i).unwrap_or(u16::MAX)));
            (std::array::from_fn(|k| b.dag.mul(column[k], qd)), std::array::from_fn(|k| b.dag.mul(column[3 + k], qd)))
        })
        .collect();
    let zero = b.consts([0.0; 3]);
    let (mut linear, mut angular, mut omega) = (zero, zero, zero);
    for &(v, w) in &rates {
        let next = b.plus(omega, w);
        let both = b.plus(omega, next);
        (linear, angular) = (b.plus_cross(linear, both, v), b.plus_cross(angular, omega, w));
        omega = next;
    }
    let from_base = [linear[0], linear[1], linear[2], angular[0], angular[1], angular[2]];
    let (mut linear, mut angular, mut v_after, mut w_after) = (zero, zero, zero, zero);
    for &(v, w) in rates.iter().rev() {
        let lever = b.plus(v, v_after);
        let lever = b.plus(lever, v_after);
        (linear, angular) = (b.plus_cross(linear, w, lever), b.plus_cross(angular, w, w_after));
        (v_after, w_after) = (b.plus(v_after, v), b.plus(w_after, w));
    }
    let from_tool = [linear[0], linear[1], linear[2], angular[0], angular[1], angular[2]];
    if b.dag.cost(&from_tool) < b.dag.cost(&from_base) { from_tool } else { from_base }
}
