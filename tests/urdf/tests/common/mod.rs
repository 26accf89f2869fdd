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
