//! Helpers shared by the test files: a seeded generator of joint values, error measures,
//! and a record of the worst error seen.

#![allow(dead_code, unreachable_pub)]

use std::f64::consts::PI;

use denavit_urdf_tests::reference::{Motion, Reference};
use nalgebra::{DMatrix, Matrix3, Matrix4, Vector3};

/// SplitMix64: a small seeded generator for joint values.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }

    /// A vector of n values uniform in ±s.
    pub fn vector(&mut self, n: usize, s: f64) -> Vec<f64> {
        (0..n).map(|_| self.uniform(-s, s)).collect()
    }

    /// q for a chain: revolute joints in ±π, prismatic joints in ±0.5 m.
    pub fn q(&mut self, motions: &[Motion]) -> Vec<f64> {
        motions
            .iter()
            .map(|m| match m {
                Motion::Prismatic => self.uniform(-0.5, 0.5),
                _ => self.uniform(-PI, PI),
            })
            .collect()
    }
}

/// The largest absolute entry of a matrix (or vector).
pub fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0, |a, x| a.max(x.abs()))
}

/// The rotation vector θ u of R (log map) for θ < π: w = vee(R − Rᵀ)/2 = sin θ u and
/// θ = atan2(|w|, (tr R − 1)/2), accurate for small θ (an acos of the trace is not).
pub fn log_so3(r: &Matrix3<f64>) -> Vector3<f64> {
    let w = Vector3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]) / 2.0;
    let s = w.norm();
    if s == 0.0 {
        return w;
    }
    w * (s.atan2((r.trace() - 1.0) / 2.0) / s)
}

/// Pose errors of two 4×4 matrices: (position, rotation entries).
pub fn pose_errors(a: &Matrix4<f64>, b: &Matrix4<f64>) -> (f64, f64) {
    let d = a - b;
    let p = d.fixed_view::<3, 1>(0, 3).abs().max();
    let r = d.fixed_view::<3, 3>(0, 0).abs().max();
    (p, r)
}

/// Jacobian errors: (J_v rows, J_ω rows).
pub fn jacobian_errors(a: &DMatrix<f64>, b: &DMatrix<f64>) -> (f64, f64) {
    let d = a - b;
    (max_abs(&d.rows(0, 3).into_owned()), max_abs(&d.rows(3, 3).into_owned()))
}

/// The worst value of each named error seen, for the figures a test prints.
#[derive(Debug, Default)]
pub struct Worst(Vec<(&'static str, f64, String)>);

impl Worst {
    /// Records an error with what it was seen on.
    pub fn see(&mut self, name: &'static str, value: f64, context: impl FnOnce() -> String) {
        match self.0.iter_mut().find(|(n, _, _)| *n == name) {
            Some(entry) if value > entry.1 || value.is_nan() => {
                entry.1 = value;
                entry.2 = context();
            }
            Some(_) => {}
            None => self.0.push((name, value, context())),
        }
    }

    /// Takes the worse of each figure.
    pub fn merge(&mut self, other: Worst) {
        for (name, value, context) in other.0 {
            self.see(name, value, || context);
        }
    }

    /// The worst value of a name.
    pub fn get(&self, name: &str) -> f64 {
        self.0.iter().find(|(n, _, _)| *n == name).map_or(0.0, |e| e.1)
    }

    /// Prints every figure.
    pub fn print(&self, title: &str) {
        eprintln!("{title}:");
        for (name, value, context) in &self.0 {
            eprintln!("  {name:<28} {value:.3e}   ({context})");
        }
    }
}

/// Scales of a chain's quantities: length L, D ~ M max(L², 1) + Σ tr I, G ~ g M max(L, 1).
#[derive(Clone, Copy, Debug)]
pub struct Scales {
    /// m.
    pub length: f64,
    /// kg·m².
    pub inertia: f64,
    /// N·m.
    pub gravity: f64,
}

impl Scales {
    /// The scales of a reference chain.
    pub fn of(r: &Reference) -> Self {
        let length = r.length_scale();
        let inertia = r.inertia_scale().max(1e-9);
        Self { length, inertia, gravity: (9.81 * r.mass() * length.max(1.0)).max(1e-9) }
    }

    /// The scale of τ at |q̇|, |q̈| ≤ 1 (in the units of each joint): G + D (|q̈| + |q̇|²).
    pub fn torque(&self) -> f64 {
        self.gravity + 2.0 * self.inertia
    }
}

/// A URDF of `robots/urdf/` and its chain, as `robots/urdf/README.md` names them.
#[derive(Clone, Copy, Debug)]
pub struct Robot {
    /// The fixture's name: `<name>.pinocchio.json`.
    pub name: &'static str,
    /// The URDF file.
    pub file: &'static str,
    /// The chain root link.
    pub root: &'static str,
    /// The chain tip link.
    pub tip: &'static str,
    /// The chain's movable joints, in order.
    pub joints: &'static [&'static str],
}

/// Every URDF of `robots/urdf/`.
pub const ROBOTS: [Robot; 4] = [
    Robot {
        name: "ur5",
        file: "ur5_robot.urdf",
        root: "base_link",
        tip: "tool0",
        joints: &["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"],
    },
    Robot {
        name: "panda",
        file: "panda.urdf",
        root: "panda_link0",
        tip: "panda_hand_tcp",
        joints: &["panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5", "panda_joint6", "panda_joint7"],
    },
    Robot {
        name: "kinova",
        file: "kinova.urdf",
        root: "base",
        tip: "j2s6s200_end_effector",
        joints: &[
            "j2s6s200_joint_1",
            "j2s6s200_joint_2",
            "j2s6s200_joint_3",
            "j2s6s200_joint_4",
            "j2s6s200_joint_5",
            "j2s6s200_joint_6",
        ],
    },
    Robot { name: "twodofs", file: "twodofs.urdf", root: "world", tip: "Tip", joints: &["J1", "J2"] },
];

/// The folder `robots/urdf/` of the workspace.
pub fn urdf_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../robots/urdf")
}

impl Robot {
    /// The URDF's path.
    pub fn path(&self) -> std::path::PathBuf {
        urdf_dir().join(self.file)
    }

    /// The URDF's text.
    pub fn text(&self) -> String {
        std::fs::read_to_string(self.path()).expect("the URDF is readable")
    }

    /// The reference evaluator of the chain.
    pub fn reference(&self) -> Reference {
        let r = Reference::from_urdf_str(&self.text(), Some(self.root), self.tip).expect("the reference reads the URDF");
        assert_eq!(r.dof(), self.joints.len(), "{}: DoF", self.name);
        r
    }
}

/// The `.urdf` files of `robots/urdf/`, sorted.
pub fn urdf_files() -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(urdf_dir())
        .expect("robots/urdf exists")
        .map(|e| e.expect("a directory entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".urdf"))
        .collect();
    files.sort();
    files
}

/// One state of a Pinocchio fixture.
#[derive(Clone, Debug)]
pub struct State {
    /// q.
    pub q: Vec<f64>,
    /// q̇.
    pub qd: Vec<f64>,
    /// q̈.
    pub qdd: Vec<f64>,
    /// The tip pose in the root frame.
    pub tip_pose: Matrix4<f64>,
    /// [J_v; J_ω], 6×N.
    pub jacobian: DMatrix<f64>,
    /// D(q).
    pub mass_matrix: DMatrix<f64>,
    /// G(q).
    pub gravity_torque: nalgebra::DVector<f64>,
    /// τ(q, q̇, q̈).
    pub tau: nalgebra::DVector<f64>,
    /// C(q, q̇) q̇ + G(q).
    pub nle: nalgebra::DVector<f64>,
}

/// A Pinocchio fixture: its chain and states.
#[derive(Clone, Debug)]
pub struct Fixture {
    /// The URDF file named in it.
    pub urdf: String,
    /// The root link.
    pub root: String,
    /// The tip link.
    pub tip: String,
    /// The movable joints.
    pub joints: Vec<String>,
    /// The states.
    pub states: Vec<State>,
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().expect("an array").iter().map(|x| x.as_f64().expect("a number")).collect()
}

fn matrix(v: &serde_json::Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = v.as_array().expect("rows").iter().map(numbers).collect();
    DMatrix::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

fn strings(v: &serde_json::Value) -> Vec<String> {
    v.as_array().expect("an array").iter().map(|x| x.as_str().expect("a string").to_owned()).collect()
}

impl Fixture {
    /// The fixture of a robot, if `robots/urdf/<name>.pinocchio.json` exists.
    pub fn of(robot: &Robot) -> Option<Fixture> {
        let text = std::fs::read_to_string(urdf_dir().join(format!("{}.pinocchio.json", robot.name))).ok()?;
        let v: serde_json::Value = serde_json::from_str(&text).expect("the fixture is JSON");
        let state = |s: &serde_json::Value| State {
            q: numbers(&s["q"]),
            qd: numbers(&s["qd"]),
            qdd: numbers(&s["qdd"]),
            tip_pose: Matrix4::from_iterator(matrix(&s["tip_pose"]).iter().copied()),
            jacobian: matrix(&s["jacobian"]),
            mass_matrix: matrix(&s["mass_matrix"]),
            gravity_torque: numbers(&s["gravity_torque"]).into(),
            tau: numbers(&s["tau"]).into(),
            nle: numbers(&s["nle"]).into(),
        };
        Some(Fixture {
            urdf: v["urdf"].as_str().expect("urdf").to_owned(),
            root: v["root"].as_str().expect("root").to_owned(),
            tip: v["tip"].as_str().expect("tip").to_owned(),
            joints: strings(&v["joints"]),
            states: v["states"].as_array().expect("states").iter().map(state).collect(),
        })
    }
}
