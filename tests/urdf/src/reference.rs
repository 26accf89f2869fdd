//! The URDF evaluated directly: no DH parameters, no lumping.
//!
//! [`Reference::from_urdf_str`] parses with urdf-rs and keeps the subtree below the chain's
//! root link: every link with its own inertial, every joint with its origin and unit
//! axis. The movable joints on the path root → tip are the chain's q, in path order;
//! every other joint of the subtree is held at q = 0 (its child frame is its origin).
//!
//! - [`Reference::fk`]: the tip link's pose in the root frame, the product of the joint
//!   transforms along the path; a revolute joint's child frame is origin · Rot(u, q), a
//!   prismatic joint's origin · Trans(u q), a fixed joint's origin (u the axis, normalised).
//! - [`Reference::jacobian`]: [J_v; J_ω] of the tip origin in the root frame; column i is
//!   [z_i × (p_tip − p_i); z_i] (revolute) or [z_i; 0] (prismatic), z_i the world axis.
//! - [`Reference::inverse_dynamics`]: recursive Newton–Euler in the root frame over every
//!   link of the subtree, gravity g = [0, 0, −9.81] as the root's acceleration −g.
//! - [`Reference::kinetic_energy`], [`Reference::potential_energy`]: Σ ½ m |v_c|² + ½ ωᵀ I ω
//!   and −Σ m gᵀ c over the same links, for checking the dynamics without itself.

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Rotation3, Unit, Vector3};

/// Gravity in the root frame, m/s².
pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// Why a URDF has no reference chain.
#[derive(Debug)]
#[non_exhaustive]
pub enum ReferenceError {
    /// urdf-rs rejected the text.
    Parse(String),
    /// No link of that name.
    UnknownLink(String),
    /// The URDF's links have no unique root (none, or several).
    NoUniqueRoot,
    /// The tip is not below the root.
    TipNotBelowRoot,
    /// A chain joint of a type the reference does not evaluate (floating, planar, …) or
    /// with a mimic tag.
    Unsupported(String),
    /// A joint axis of zero length.
    ZeroAxis(String),
}

/// A rigid transform: rotation r and translation p, x ↦ r x + p.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation.
    pub r: Matrix3<f64>,
    /// Translation.
    pub p: Vector3<f64>,
}

impl Pose {
    /// The identity.
    #[must_use]
    pub fn identity() -> Self {
        Self { r: Matrix3::identity(), p: Vector3::zeros() }
    }

    /// The pose of a URDF `<origin xyz rpy>`: R = Rz(y) Ry(p) Rx(r) (fixed axes).
    #[must_use]
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Self { r: rpy_matrix(rpy), p: Vector3::from(xyz) }
    }

    /// self · other.
    #[must_use]
    pub fn then(&self, other: &Pose) -> Pose {
        Pose { r: self.r * other.r, p: self.r * other.p + self.p }
    }

    /// The 4×4 homogeneous matrix [r p; 0 1].
    #[must_use]
    pub fn matrix(&self) -> Matrix4<f64> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.r);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.p);
        m
    }
}

/// R = Rz(yaw) Ry(pitch) Rx(roll), each an elementary rotation, multiplied out.
#[must_use]
pub fn rpy_matrix([roll, pitch, yaw]: [f64; 3]) -> Matrix3<f64> {
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), roll);
    let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), pitch);
    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    (rz * ry * rx).into_inner()
}

/// How a joint moves its child, as the reference evaluates it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Motion {
    /// Rotation about the axis by q.
    Revolute,
    /// Translation along the axis by q.
    Prismatic,
    /// No motion: fixed joints, and movable joints off the chain (held at q = 0).
    Held,
}

/// A link's own inertial, as the URDF gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkInertial {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the link frame.
    pub com: Vector3<f64>,
    /// Inertia about the COM in the link frame: R I_urdf Rᵀ, R the inertial origin's rpy.
    pub inertia: Matrix3<f64>,
}

/// One link of the subtree and the joint from its parent.
#[derive(Clone, Debug)]
struct Body {
    /// The link's name.
    name: String,
    /// The name of the joint from the parent (empty for the root).
    joint: String,
    /// Index of the parent body (none for the root).
    parent: Option<usize>,
    /// The joint's origin in the parent link frame.
    origin: Pose,
    /// The unit axis in the joint frame.
    axis: Vector3<f64>,
    motion: Motion,
    /// The joint's index in q, for a movable joint on the chain.
    q_index: Option<usize>,
    inertial: Option<LinkInertial>,
}

/// The URDF's subtree below the chain root, evaluated without DH.
#[derive(Clone, Debug)]
pub struct Reference {
    /// Topological order: parents before children, the root at 0.
    bodies: Vec<Body>,
    /// Body indices of the movable chain joints' children, in q order.
    chain: Vec<usize>,
    /// Body index of the tip.
    tip: usize,
    /// Names of the movable joints off the chain, held at 0.
    held: Vec<String>,
}

/// Per-link kinematic state in the root frame.
#[derive(Clone, Copy, Debug)]
struct State {
    pose: Pose,
    /// The joint axis in the root frame (z of the joint).
    z: Vector3<f64>,
    w: Vector3<f64>,
    v: Vector3<f64>,
    dw: Vector3<f64>,
    dv: Vector3<f64>,
}

/// The kinematic inputs of a pass: q, q̇, q̈ and the root's acceleration.
#[derive(Clone, Copy, Debug)]
struct Inputs<'a> {
    q: &'a [f64],
    qd: &'a [f64],
    qdd: &'a [f64],
    root_dv: Vector3<f64>,
}

impl Reference {
    /// The chain root → tip of a URDF text; root `None` is the URDF's root link.
    ///
    /// # Errors
    /// When urdf-rs rejects the text, a link is unknown, the tip is not below the root,
    /// or a chain joint is floating, planar, spherical or a mimic.
    pub fn from_urdf_str(urdf: &str, root: Option<&str>, tip: &str) -> Result<Self, ReferenceError> {
        Self::from_urdf_str_with(urdf, root, tip, 0.0)
    }

    /// [`Reference::from_urdf_str`], every `rpy` angle within `right_angle` rad of a
    /// multiple of π/2 read as that multiple (0: as written). The loader reads ROS's
    /// `1.57079632679` so; this isolates that reading from the rest of a comparison.
    ///
    /// # Errors
    /// As [`Reference::from_urdf_str`].
    pub fn from_urdf_str_with(urdf: &str, root: Option<&str>, tip: &str, right_angle: f64) -> Result<Self, ReferenceError> {
        let mut robot = urdf_rs::read_from_string(urdf).map_err(|e| ReferenceError::Parse(e.to_string()))?;
        if right_angle > 0.0 {
            for_each_rpy(&mut robot, |a| *a = snapped(*a, right_angle).unwrap_or(*a));
        }
        let root = match root {
            Some(r) => r.to_owned(),
            None => urdf_root(&robot)?,
        };
        let by_parent = joints_by_parent(&robot);
        let links: HashMap<&str, &urdf_rs::Link> = robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
        for name in [root.as_str(), tip] {
            if !links.contains_key(name) {
                return Err(ReferenceError::UnknownLink(name.to_owned()));
            }
        }
        let path = path_to(&robot, &root, tip)?;
        let mut bodies = vec![root_body(&root, links[root.as_str()])];
        let mut stack = vec![0];
        while let Some(b) = stack.pop() {
            for joint in by_parent.get(bodies[b].name.as_str()).into_iter().flatten() {
                let on_path = path.contains(&joint.name);
                bodies.push(body(joint, b, on_path, links[joint.child.link.as_str()])?);
                stack.push(bodies.len() - 1);
            }
        }
        Ok(Self::numbered(bodies, &path, tip))
    }

    /// Reads a URDF file, as [`Reference::from_urdf_str`].
    ///
    /// # Errors
    /// As [`Reference::from_urdf_str`], and when the file cannot be read.
    pub fn from_urdf_path(path: &std::path::Path, root: Option<&str>, tip: &str) -> Result<Self, ReferenceError> {
        let text = std::fs::read_to_string(path).map_err(|e| ReferenceError::Parse(e.to_string()))?;
        Self::from_urdf_str(&text, root, tip)
    }

    /// Numbers the movable joints on the path in path order and holds the others at 0.
    fn numbered(mut bodies: Vec<Body>, path: &[String], tip: &str) -> Self {
        let mut held = Vec::new();
        let mut chain = Vec::new();
        for name in path {
            let b = bodies.iter().position(|b| b.joint_name() == Some(name)).expect("path joints are in the subtree");
            if bodies[b].motion != Motion::Held {
                bodies[b].q_index = Some(chain.len());
                chain.push(b);
            }
        }
        for b in &mut bodies[1..] {
            if b.q_index.is_none() && b.motion != Motion::Held {
                held.push(b.joint.clone());
                b.motion = Motion::Held;
            }
        }
        let tip = bodies.iter().position(|b| b.name == tip).expect("the tip is in the subtree");
        Self { bodies, chain, tip, held }
    }

    /// The number of movable joints on the chain (the length of q).
    #[must_use]
    pub fn dof(&self) -> usize {
        self.chain.len()
    }

    /// The movable chain joints' kinds, in q order.
    #[must_use]
    pub fn motions(&self) -> Vec<Motion> {
        self.chain.iter().map(|&b| self.bodies[b].motion).collect()
    }

    /// The names of the movable joints off the chain, which are held at 0.
    #[must_use]
    pub fn held(&self) -> &[String] {
        &self.held
    }

    /// The number of links below the root (the root excluded).
    #[must_use]
    pub fn link_count(&self) -> usize {
        self.bodies.len() - 1
    }

    /// Whether any link that moves with the chain (one below a movable chain joint) has
    /// inertial data (a nonzero mass or tensor); links fixed to the root do not count.
    #[must_use]
    pub fn has_inertial_data(&self) -> bool {
        (1..self.bodies.len()).any(|b| self.bodies[b].inertial.is_some() && self.moves(b))
    }

    /// Whether a body is below a movable chain joint.
    fn moves(&self, mut b: usize) -> bool {
        loop {
            if self.bodies[b].q_index.is_some() {
                return true;
            }
            match self.bodies[b].parent {
                Some(p) => b = p,
                None => return false,
            }
        }
    }

    /// Whether every link below the root has inertial data.
    #[must_use]
    pub fn every_link_has_inertial(&self) -> bool {
        self.bodies[1..].iter().all(|b| b.inertial.is_some())
    }

    /// The total mass below the root.
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.bodies[1..].iter().filter_map(|b| b.inertial).map(|i| i.mass).sum()
    }

    /// A length scale of the chain: Σ |origin xyz| over every joint below the root, plus
    /// 1 m per prismatic joint (its travel), at least 0.1 m.
    #[must_use]
    pub fn length_scale(&self) -> f64 {
        let origins: f64 = self.bodies[1..].iter().map(|b| b.origin.p.norm()).sum();
        let prismatic = self.motions().iter().filter(|&&m| m == Motion::Prismatic).count();
        (origins + prismatic as f64).max(0.1)
    }

    /// A scale of D: M max(L², 1 m²) + Σ tr I, L the length scale (1 m² for the masses
    /// that prismatic joints carry).
    #[must_use]
    pub fn inertia_scale(&self) -> f64 {
        let l = self.length_scale();
        let traces: f64 = self.bodies[1..].iter().filter_map(|b| b.inertial).map(|i| i.inertia.trace()).sum();
        self.mass() * (l * l).max(1.0) + traces
    }

    /// Every link's pose in the root frame at q, in the subtree's order.
    fn poses(&self, q: &[f64]) -> Vec<Pose> {
        let zero = vec![0.0; q.len()];
        let inputs = Inputs { q, qd: &zero, qdd: &zero, root_dv: Vector3::zeros() };
        self.states(&inputs).iter().map(|s| s.pose).collect()
    }

    /// K(q): the tip link's pose in the root frame, 4×4.
    ///
    /// # Panics
    /// When q does not have [`Reference::dof`] entries.
    #[must_use]
    pub fn fk(&self, q: &[f64]) -> Matrix4<f64> {
        assert_eq!(q.len(), self.dof(), "q has one entry per chain joint");
        self.poses(q)[self.tip].matrix()
    }

    /// The pose of a named link in the root frame at q, if it is below the root.
    #[must_use]
    pub fn link_pose(&self, q: &[f64], link: &str) -> Option<Matrix4<f64>> {
        let b = self.bodies.iter().position(|b| b.name == link)?;
        Some(self.poses(q)[b].matrix())
    }

    /// The movable chain joints' axes at q in the root frame, as (a point, unit direction).
    #[must_use]
    pub fn chain_axes(&self, q: &[f64]) -> Vec<(Vector3<f64>, Vector3<f64>)> {
        let zero = vec![0.0; q.len()];
        let states = self.states(&Inputs { q, qd: &zero, qdd: &zero, root_dv: Vector3::zeros() });
        self.chain.iter().map(|&b| (states[b].pose.p, states[b].z)).collect()
    }

    /// J(q) = [J_v; J_ω] (6×n) of the tip origin in the root frame: column i is
    /// [z_i × (p_tip − p_i); z_i] for a revolute joint, [z_i; 0] for a prismatic one.
    #[must_use]
    pub fn jacobian(&self, q: &[f64]) -> DMatrix<f64> {
        let zero = vec![0.0; q.len()];
        let states = self.states(&Inputs { q, qd: &zero, qdd: &zero, root_dv: Vector3::zeros() });
        let p_tip = states[self.tip].pose.p;
        let mut j = DMatrix::zeros(6, self.dof());
        for (i, &b) in self.chain.iter().enumerate() {
            let s = &states[b];
            let (jv, jw) = match self.bodies[b].motion {
                Motion::Revolute => (s.z.cross(&(p_tip - s.pose.p)), s.z),
                _ => (s.z, Vector3::zeros()),
            };
            j.fixed_view_mut::<3, 1>(0, i).copy_from(&jv);
            j.fixed_view_mut::<3, 1>(3, i).copy_from(&jw);
        }
        j
    }

    /// The tip origin's twist [v; ω] in the root frame at (q, q̇), from the velocity pass.
    #[must_use]
    pub fn tip_twist(&self, q: &[f64], qd: &[f64]) -> DVector<f64> {
        let zero = vec![0.0; q.len()];
        let s = self.states(&Inputs { q, qd, qdd: &zero, root_dv: Vector3::zeros() })[self.tip];
        DVector::from_iterator(6, s.v.iter().chain(s.w.iter()).copied())
    }

    /// τ(q, q̇, q̈) by recursive Newton–Euler over every link below the root, gravity
    /// [`GRAVITY`] in the root frame (the root accelerates at −g).
    ///
    /// Forward, child c of parent p through a joint at r = p_c − p_p with world axis z:
    /// ω_c = ω_p + z q̇, ω̇_c = ω̇_p + z q̈ + ω_p × z q̇, a_c = a_p + ω̇_p × r + ω_p × (ω_p × r)
    /// (revolute); ω_c = ω_p, ω̇_c = ω̇_p, a_c adds 2 ω_p × z q̇ + z q̈ (prismatic).
    /// Each link: f = m a_com, n = I ω̇ + ω × I ω about the COM. Backward:
    /// F_c = f + Σ F_k, N_c = n + c × f + Σ (N_k + r_k × F_k) about the link origin;
    /// τ = zᵀ N_c (revolute) or zᵀ F_c (prismatic).
    ///
    /// # Panics
    /// When q, q̇, q̈ do not have [`Reference::dof`] entries.
    #[must_use]
    pub fn inverse_dynamics(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> DVector<f64> {
        self.rnea(&Inputs { q, qd, qdd, root_dv: -Vector3::from(GRAVITY) })
    }

    /// G(q) = τ(q, 0, 0).
    #[must_use]
    pub fn gravity(&self, q: &[f64]) -> DVector<f64> {
        let zero = vec![0.0; q.len()];
        self.inverse_dynamics(q, &zero, &zero)
    }

    /// D(q), column k = τ(q, 0, e_k) without gravity.
    #[must_use]
    pub fn mass_matrix(&self, q: &[f64]) -> DMatrix<f64> {
        let n = self.dof();
        let zero = vec![0.0; n];
        let mut d = DMatrix::zeros(n, n);
        for k in 0..n {
            let mut e = zero.clone();
            e[k] = 1.0;
            let col = self.rnea(&Inputs { q, qd: &zero, qdd: &e, root_dv: Vector3::zeros() });
            d.set_column(k, &col);
        }
        d
    }

    /// T(q, q̇) = Σ ½ m |v_com|² + ½ ωᵀ I ω over every link below the root.
    #[must_use]
    pub fn kinetic_energy(&self, q: &[f64], qd: &[f64]) -> f64 {
        let zero = vec![0.0; q.len()];
        let states = self.states(&Inputs { q, qd, qdd: &zero, root_dv: Vector3::zeros() });
        self.links_with_states(&states)
            .map(|(i, s)| {
                let (c, inertia) = world_inertial(i, &s.pose);
                let v_com = s.v + s.w.cross(&c);
                0.5 * i.mass * v_com.norm_squared() + 0.5 * s.w.dot(&(inertia * s.w))
            })
            .sum()
    }

    /// V(q) = −Σ m gᵀ p_com over every link below the root.
    #[must_use]
    pub fn potential_energy(&self, q: &[f64]) -> f64 {
        let g = Vector3::from(GRAVITY);
        let poses = self.poses(q);
        self.bodies
            .iter()
            .zip(&poses)
            .filter_map(|(b, pose)| b.inertial.map(|i| -i.mass * g.dot(&(pose.r * i.com + pose.p))))
            .sum()
    }

    fn links_with_states<'s>(&'s self, states: &'s [State]) -> impl Iterator<Item = (LinkInertial, &'s State)> + 's {
        self.bodies.iter().zip(states).filter_map(|(b, s)| b.inertial.map(|i| (i, s)))
    }

    /// The forward pass: poses, axes, velocities and accelerations of every link.
    fn states(&self, x: &Inputs<'_>) -> Vec<State> {
        let mut states: Vec<State> = Vec::with_capacity(self.bodies.len());
        let root = State {
            pose: Pose::identity(),
            z: Vector3::zeros(),
            w: Vector3::zeros(),
            v: Vector3::zeros(),
            dw: Vector3::zeros(),
            dv: x.root_dv,
        };
        states.push(root);
        for b in &self.bodies[1..] {
            let parent = states[b.parent.expect("non-root bodies have a parent")];
            let (q, qd, qdd) = b.q_index.map_or((0.0, 0.0, 0.0), |i| (x.q[i], x.qd[i], x.qdd[i]));
            states.push(child_state(b, &parent, q, qd, qdd));
        }
        states
    }

    /// The forward pass, each link's force and moment, and the backward pass.
    fn rnea(&self, x: &Inputs<'_>) -> DVector<f64> {
        let states = self.states(x);
        let mut force = vec![Vector3::zeros(); self.bodies.len()];
        let mut moment = vec![Vector3::zeros(); self.bodies.len()];
        for (k, (b, s)) in self.bodies.iter().zip(&states).enumerate() {
            if let Some(i) = b.inertial {
                (force[k], moment[k]) = link_wrench(&i, s);
            }
        }
        let mut tau = DVector::zeros(self.dof());
        for k in (1..self.bodies.len()).rev() {
            let b = &self.bodies[k];
            let s = &states[k];
            if let Some(i) = b.q_index {
                tau[i] = match b.motion {
                    Motion::Revolute => s.z.dot(&moment[k]),
                    _ => s.z.dot(&force[k]),
                };
            }
            let p = b.parent.expect("non-root bodies have a parent");
            let r = s.pose.p - states[p].pose.p;
            let (f, n) = (force[k], moment[k]);
            force[p] += f;
            moment[p] += n + r.cross(&f);
        }
        tau
    }
}

impl Body {
    fn joint_name(&self) -> Option<&str> {
        self.parent.map(|_| self.joint.as_str())
    }
}

/// A child link's state from its parent's through its joint at (q, q̇, q̈).
fn child_state(b: &Body, parent: &State, q: f64, qd: f64, qdd: f64) -> State {
    let joint = parent.pose.then(&b.origin);
    let z = joint.r * b.axis;
    let (pose, motion) = match b.motion {
        Motion::Revolute => (joint.then(&Pose { r: axis_rotation(&b.axis, q), p: Vector3::zeros() }), Motion::Revolute),
        Motion::Prismatic => (Pose { r: joint.r, p: joint.p + z * q }, Motion::Prismatic),
        Motion::Held => (joint, Motion::Held),
    };
    let r = pose.p - parent.pose.p;
    let carried = parent.dv + parent.dw.cross(&r) + parent.w.cross(&parent.w.cross(&r));
    let (w, dw, v, dv) = match motion {
        Motion::Revolute => (
            parent.w + z * qd,
            parent.dw + z * qdd + parent.w.cross(&(z * qd)),
            parent.v + parent.w.cross(&r),
            carried,
        ),
        Motion::Prismatic => (
            parent.w,
            parent.dw,
            parent.v + parent.w.cross(&r) + z * qd,
            carried + 2.0 * parent.w.cross(&(z * qd)) + z * qdd,
        ),
        Motion::Held => (parent.w, parent.dw, parent.v + parent.w.cross(&r), carried),
    };
    State { pose, z, w, v, dw, dv }
}

/// Rot(u, q) for a unit axis u.
fn axis_rotation(u: &Vector3<f64>, q: f64) -> Matrix3<f64> {
    Rotation3::from_axis_angle(&Unit::new_unchecked(*u), q).into_inner()
}

/// The COM offset c = R c_l from the link origin and the inertia R I Rᵀ, in the root frame.
fn world_inertial(i: LinkInertial, pose: &Pose) -> (Vector3<f64>, Matrix3<f64>) {
    (pose.r * i.com, pose.r * i.inertia * pose.r.transpose())
}

/// The force f = m a_com and the moment about the link origin n + c × f of one link.
fn link_wrench(i: &LinkInertial, s: &State) -> (Vector3<f64>, Vector3<f64>) {
    let (c, inertia) = world_inertial(*i, &s.pose);
    let a_com = s.dv + s.dw.cross(&c) + s.w.cross(&s.w.cross(&c));
    let f = i.mass * a_com;
    let n = inertia * s.dw + s.w.cross(&(inertia * s.w));
    (f, n + c.cross(&f))
}

/// The multiple of π/2 within `tolerance` of `angle` (not `angle` itself), if any.
fn snapped(angle: f64, tolerance: f64) -> Option<f64> {
    let quarter = std::f64::consts::FRAC_PI_2;
    let multiple = (angle / quarter).round() * quarter;
    let off = (angle - multiple).abs();
    (off > 0.0 && off <= tolerance).then_some(multiple)
}

/// Every `rpy` angle of the joint and inertial origins.
fn for_each_rpy(robot: &mut urdf_rs::Robot, mut f: impl FnMut(&mut f64)) {
    let joints = robot.joints.iter_mut().map(|j| &mut j.origin);
    let inertials = robot.links.iter_mut().map(|l| &mut l.inertial.origin);
    for origin in joints.chain(inertials) {
        origin.rpy.0.iter_mut().for_each(&mut f);
    }
}

/// The largest distance of an `rpy` angle of the URDF from the multiple of π/2 it is
/// within `tolerance` of (0 when none is).
///
/// # Errors
/// When urdf-rs rejects the text.
pub fn right_angle_offset(urdf: &str, tolerance: f64) -> Result<f64, ReferenceError> {
    let mut robot = urdf_rs::read_from_string(urdf).map_err(|e| ReferenceError::Parse(e.to_string()))?;
    let mut worst = 0.0f64;
    for_each_rpy(&mut robot, |a| {
        if let Some(m) = snapped(*a, tolerance) {
            worst = worst.max((*a - m).abs());
        }
    });
    Ok(worst)
}

/// The URDF's root: the one link that is no joint's child.
fn urdf_root(robot: &urdf_rs::Robot) -> Result<String, ReferenceError> {
    let children: Vec<&str> = robot.joints.iter().map(|j| j.child.link.as_str()).collect();
    let mut roots = robot.links.iter().filter(|l| !children.contains(&l.name.as_str()));
    match (roots.next(), roots.next()) {
        (Some(r), None) => Ok(r.name.clone()),
        _ => Err(ReferenceError::NoUniqueRoot),
    }
}

fn joints_by_parent(robot: &urdf_rs::Robot) -> HashMap<&str, Vec<&urdf_rs::Joint>> {
    let mut map: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
    for j in &robot.joints {
        map.entry(j.parent.link.as_str()).or_default().push(j);
    }
    map
}

/// The joint names on the path root → tip, root first.
fn path_to(robot: &urdf_rs::Robot, root: &str, tip: &str) -> Result<Vec<String>, ReferenceError> {
    let mut path = Vec::new();
    let mut link = tip;
    while link != root {
        let joint = robot.joints.iter().find(|j| j.child.link == link).ok_or(ReferenceError::TipNotBelowRoot)?;
        if path.len() > robot.joints.len() {
            return Err(ReferenceError::TipNotBelowRoot);
        }
        path.push(joint.name.clone());
        link = &joint.parent.link;
    }
    path.reverse();
    Ok(path)
}

fn root_body(name: &str, link: &urdf_rs::Link) -> Body {
    Body {
        name: name.to_owned(),
        joint: String::new(),
        parent: None,
        origin: Pose::identity(),
        axis: Vector3::z(),
        motion: Motion::Held,
        q_index: None,
        inertial: link_inertial(link),
    }
}

/// The body of a joint's child; a joint off the path is held, whatever its type.
fn body(joint: &urdf_rs::Joint, parent: usize, on_path: bool, child: &urdf_rs::Link) -> Result<Body, ReferenceError> {
    use urdf_rs::JointType as T;
    let motion = match joint.joint_type {
        T::Revolute | T::Continuous => Motion::Revolute,
        T::Prismatic => Motion::Prismatic,
        T::Fixed => Motion::Held,
        _ if !on_path => Motion::Held,
        _ => return Err(ReferenceError::Unsupported(joint.name.clone())),
    };
    if on_path && joint.mimic.is_some() && motion != Motion::Held {
        return Err(ReferenceError::Unsupported(joint.name.clone()));
    }
    let raw = Vector3::from(joint.axis.xyz.0);
    if raw.norm() == 0.0 && motion != Motion::Held {
        return Err(ReferenceError::ZeroAxis(joint.name.clone()));
    }
    let axis = if raw.norm() == 0.0 { Vector3::z() } else { raw.normalize() };
    Ok(Body {
        name: child.name.clone(),
        joint: joint.name.clone(),
        parent: Some(parent),
        origin: Pose::from_xyz_rpy(joint.origin.xyz.0, joint.origin.rpy.0),
        axis,
        motion,
        q_index: None,
        inertial: link_inertial(child),
    })
}

/// A link's inertial, or none when the URDF gives none (urdf-rs reads a missing
/// `<inertial>` as zero mass and tensor).
fn link_inertial(link: &urdf_rs::Link) -> Option<LinkInertial> {
    let i = &link.inertial;
    let t = &i.inertia;
    let tensor = Matrix3::new(t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz);
    if i.mass.value == 0.0 && tensor == Matrix3::zeros() {
        return None;
    }
    let r = rpy_matrix(i.origin.rpy.0);
    Some(LinkInertial { mass: i.mass.value, com: Vector3::from(i.origin.xyz.0), inertia: r * tensor * r.transpose() })
}
