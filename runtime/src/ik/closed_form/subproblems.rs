//! The Paden–Kahan subproblems as IK-Geo (Elias & Wen, 2022) uses them: rotations of a
//! vector about unit axes through the origin (a caller subtracts a point on the axis
//! first). R(k, θ) p = (k·p) k + cos θ p⊥ + sin θ (k × p⊥), p⊥ = p − (k·p) k (Rodrigues).
//!
//! Each is a few dot products, one `atan2` and at most one square root. `eps` is a
//! relative tolerance: a square-root argument x with |x| ≤ eps · (its scale) counts as 0
//! (the double root, not nothing; a positive x gives two roots,
//! which the caller merges when they are closer than its tolerance), and a vector whose
//! part normal to an axis is shorter than [`on_axis`]`(eps)` · (its length) as on the axis
//! (then the angle is free and taken as 0).

use heapless::Vec;
use nalgebra::{RealField, Vector3};

/// Up to two angles (two roots, or one double root).
pub type Roots<T> = Vec<T, 2>;

/// R(k, θ) for a unit axis k, as a 3×3 matrix (Rodrigues).
#[inline]
#[must_use]
pub fn rotation<T: RealField + Copy>(k: &Vector3<T>, theta: T) -> nalgebra::Matrix3<T> {
    nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(*k), theta).into_inner()
}

/// p⊥ = p − (k·p) k: the part of p normal to the unit axis k.
#[inline]
#[must_use]
pub fn normal_part<T: RealField + Copy>(k: &Vector3<T>, p: &Vector3<T>) -> Vector3<T> {
    p - k * k.dot(p)
}

pub use super::tolerance::on_axis;

/// Subproblem 1: the θ that rotates p about the unit axis k onto q,
/// θ = atan2(k · (p⊥ × q⊥), p⊥ · q⊥) (exact when k·p = k·q and |p⊥| = |q⊥|, else the
/// least-squares angle). 0 when p⊥ or q⊥ is zero (every θ fits).
///
/// ```
/// use denavit_runtime::closed_form::subproblems::{rotation, sp1};
/// use denavit_runtime::nalgebra::Vector3;
/// let k = Vector3::new(1.0f64, 2.0, 2.0) / 3.0;
/// let p = Vector3::new(0.3, -1.0, 0.5);
/// let theta = sp1(&k, &p, &(rotation(&k, 0.7) * p), 1e-12);
/// assert!((theta - 0.7).abs() < 1e-12);
/// ```
#[inline]
#[must_use]
pub fn sp1<T: RealField + Copy>(k: &Vector3<T>, p: &Vector3<T>, q: &Vector3<T>, eps: T) -> T {
    let (pp, qp) = (normal_part(k, p), normal_part(k, q));
    let (np, nq, tol) = (pp.norm(), qp.norm(), on_axis(eps));
    if np <= tol * p.norm() || nq <= tol * q.norm() || np * nq == T::zero() {
        return T::zero();
    }
    k.dot(&pp.cross(&qp)).atan2(pp.dot(&qp))
}

/// The roots θ of A cos θ + B sin θ = d: with ρ = √(A² + B²),
/// θ = atan2(B, A) ± atan2(√(ρ² − d²), d). None when ρ² − d² < −eps · ρ², one (the
/// double root) when −eps · ρ² ≤ ρ² − d² ≤ 0; when ρ ≤ e · `scale`, e = [`on_axis`]`(eps)`
/// (a point on the axis, as for [`sp1`]), every θ fits if |d| ≤ e · `scale` (θ = 0 is
/// returned), else none.
#[must_use]
pub fn cos_sin_roots<T: RealField + Copy>(a: T, b: T, d: T, scale: T, eps: T) -> Roots<T> {
    let mut roots = Roots::new();
    let rho2 = a * a + b * b;
    let rho = rho2.sqrt();
    if !(rho.is_finite() && d.is_finite()) {
        return roots;
    }
    let free = on_axis(eps) * scale;
    if rho <= free {
        if d.abs() <= free {
            let _ = roots.push(T::zero());
        }
        return roots;
    }
    let x = rho2 - d * d;
    let phi = b.atan2(a);
    if x > T::zero() {
        let half = x.sqrt().atan2(d);
        let _ = roots.push(phi + half);
        let _ = roots.push(phi - half);
    } else if x >= -eps * rho2 {
        let _ = roots.push(phi + T::zero().atan2(d));
    }
    roots
}

/// Subproblem 4: the θ with h · (R(k, θ) p) = d (k unit). With p⊥ = p − (k·p) k:
/// (h·p⊥) cos θ + (h·(k × p⊥)) sin θ = d − (k·p)(k·h), solved by [`cos_sin_roots`];
/// up to 2 solutions.
///
/// ```
/// use denavit_runtime::closed_form::subproblems::{rotation, sp4};
/// use denavit_runtime::nalgebra::Vector3;
/// let (k, p, h) = (Vector3::z(), Vector3::new(1.0, 0.0, 0.5), Vector3::new(0.0, 1.0, 1.0));
/// let roots = sp4(&k, &p, &h, 0.5 + 0.5f64.sqrt(), 1e-12);
/// // sin θ = √½: θ = π/4 and 3π/4
/// assert_eq!(roots.len(), 2);
/// for &t in &roots {
///     assert!((h.dot(&(rotation(&k, t) * p)) - (0.5 + 0.5f64.sqrt())).abs() < 1e-12);
/// }
/// ```
#[must_use]
pub fn sp4<T: RealField + Copy>(k: &Vector3<T>, p: &Vector3<T>, h: &Vector3<T>, d: T, eps: T) -> Roots<T> {
    let kp = k.dot(p);
    let pp = p - k * kp;
    let rhs = d - kp * k.dot(h);
    cos_sin_roots(h.dot(&pp), h.dot(&k.cross(&pp)), rhs, p.norm() * h.norm(), eps)
}

/// Subproblem 3: the θ with |R(k, θ) p − q| = δ (k unit). By the law of cosines,
/// |R p − q|² = |p⊥|² + |q⊥|² + (k·(p − q))² − 2 (R p⊥)·q⊥, so
/// (R p)·q⊥ = (|p⊥|² + |q⊥|² + (k·(p − q))² − δ²) / 2: [`sp4`] with h = q⊥; up to 2.
///
/// ```
/// use denavit_runtime::closed_form::subproblems::{rotation, sp3};
/// use denavit_runtime::nalgebra::Vector3;
/// let (k, p, q) = (Vector3::z(), Vector3::x(), Vector3::new(2.0, 0.0, 0.0));
/// // |R p − q| ∈ [1, 3]: 1 only at θ = 0 (a double root), 2 at two θ, 4 never
/// assert_eq!(sp3(&k, &p, &q, 1.0, 1e-12).len(), 1);
/// assert_eq!(sp3(&k, &p, &q, 2.0, 1e-12).len(), 2);
/// assert!(sp3(&k, &p, &q, 4.0, 1e-12).is_empty());
/// ```
#[must_use]
pub fn sp3<T: RealField + Copy>(k: &Vector3<T>, p: &Vector3<T>, q: &Vector3<T>, delta: T, eps: T) -> Roots<T> {
    let (pp, qp) = (normal_part(k, p), normal_part(k, q));
    let kd = k.dot(&(p - q));
    let two = T::one() + T::one();
    let d = (pp.norm_squared() + qp.norm_squared() + kd * kd - delta * delta) / two;
    cos_sin_roots(qp.dot(&pp), qp.dot(&k.cross(&pp)), d, pp.norm() * qp.norm(), eps)
}

/// Subproblem 2: the pairs (θ1, θ2) with R(k1, θ1) R(k2, θ2) p = q (k1, k2 unit, not
/// parallel); up to 2. The middle point c = R(k2, θ2) p = R(k1, −θ1) q lies on both
/// circles: c = α k1 + β k2 + γ (k1 × k2) with k1·c = k1·q, k2·c = k2·p, so with
/// κ = k1·k2: α = (k1·q − κ k2·p) / (1 − κ²), β = (k2·p − κ k1·q) / (1 − κ²),
/// γ² = (|p|² − α² − β² − 2αβκ) / |k1 × k2|² (−eps |p|² ≤ γ² ≤ 0: the double root γ = 0).
/// Then θ2 = [`sp1`](k2, p → c), θ1 = [`sp1`](k1, c → q). With q on k1 (p on k2) within
/// eps, c = q (c = p) and the free angle is 0: one solution, without the square root's
/// loss of digits at that double root.
///
/// ```
/// use denavit_runtime::closed_form::subproblems::{rotation, sp2};
/// use denavit_runtime::nalgebra::Vector3;
/// let (k1, k2, p) = (Vector3::z(), Vector3::x(), Vector3::new(0.2f64, 0.6, -0.3));
/// let q = rotation(&k1, 0.4) * rotation(&k2, -1.1) * p;
/// let pairs = sp2(&k1, &k2, &p, &q, 1e-12);
/// assert_eq!(pairs.len(), 2);
/// assert!(pairs.iter().any(|&(a, b)| (a - 0.4).abs() < 1e-12 && (b + 1.1).abs() < 1e-12));
/// ```
#[must_use]
pub fn sp2<T: RealField + Copy>(
    k1: &Vector3<T>,
    k2: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    eps: T,
) -> Vec<(T, T), 2> {
    let mut out = Vec::new();
    let n = k1.cross(k2);
    let n2 = n.norm_squared();
    let kappa = k1.dot(k2);
    if n2 <= eps || !n2.is_finite() {
        return out;
    }
    // q on axis 1 (p on axis 2): the circle about that axis is a point, c = q (c = p),
    // and its angle is free: 0; a solution if the other rotation reaches c.
    let scale = p.norm_squared().max(q.norm_squared());
    let reaches = |k: &Vector3<T>, theta: T, from: &Vector3<T>, to: &Vector3<T>| {
        (rotation(k, theta) * from - to).norm_squared() <= eps * scale
    };
    if normal_part(k1, q).norm() <= on_axis(eps) * q.norm() {
        let t2 = sp1(k2, p, q, eps);
        if reaches(k2, t2, p, q) {
            let _ = out.push((T::zero(), t2));
        }
        return out;
    }
    if normal_part(k2, p).norm() <= on_axis(eps) * p.norm() {
        let t1 = sp1(k1, p, q, eps);
        if reaches(k1, t1, p, q) {
            let _ = out.push((t1, T::zero()));
        }
        return out;
    }
    let (k1q, k2p) = (k1.dot(q), k2.dot(p));
    let alpha = (k1q - kappa * k2p) / n2;
    let beta = (k2p - kappa * k1q) / n2;
    let two = T::one() + T::one();
    // |α k1 + β k2|² = α² + β² + 2αβκ
    let g2 = (p.norm_squared() - alpha * alpha - beta * beta - two * alpha * beta * kappa) / n2;
    let mut push = |gamma: T| {
        let c = k1 * alpha + k2 * beta + n * gamma;
        let _ = out.push((sp1(k1, &c, q, eps), sp1(k2, p, &c, eps)));
    };
    if g2 > T::zero() {
        let gamma = g2.sqrt();
        push(gamma);
        push(-gamma);
    } else if g2 * n2 >= -eps * scale {
        push(T::zero());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::sample::SplitMix64;

    fn unit(rng: &mut SplitMix64) -> Vector3<f64> {
        loop {
            let v = Vector3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
            if v.norm() > 0.1 && v.norm() < 1.0 {
                return v.normalize();
            }
        }
    }

    fn point(rng: &mut SplitMix64) -> Vector3<f64> {
        unit(rng) * rng.uniform(0.1, 2.0)
    }

    const EPS: f64 = 1e-12;

    #[test]
    fn sp1_random_rotations() {
        let mut rng = SplitMix64::new(1);
        for _ in 0..1000 {
            let (k, p, t) = (unit(&mut rng), point(&mut rng), rng.uniform(-3.1, 3.1));
            let q = rotation(&k, t) * p;
            let th = sp1(&k, &p, &q, EPS);
            assert!((rotation(&k, th) * p - q).norm() < 1e-12);
        }
        // p on the axis: θ free, 0
        assert_eq!(sp1(&Vector3::z(), &Vector3::z(), &Vector3::z(), EPS), 0.0);
    }

    #[test]
    fn sp2_random_rotations() {
        let mut rng = SplitMix64::new(2);
        for _ in 0..1000 {
            let (k1, k2, p) = (unit(&mut rng), unit(&mut rng), point(&mut rng));
            let (t1, t2) = (rng.uniform(-3.1, 3.1), rng.uniform(-3.1, 3.1));
            let q = rotation(&k1, t1) * rotation(&k2, t2) * p;
            let pairs = sp2(&k1, &k2, &p, &q, EPS);
            assert!(!pairs.is_empty());
            for &(a, b) in &pairs {
                assert!((rotation(&k1, a) * rotation(&k2, b) * p - q).norm() < 1e-9, "{a} {b}");
            }
            let found = pairs.iter().any(|&(a, b)| {
                (rotation(&k1, a) - rotation(&k1, t1)).norm() < 1e-7
                    && (rotation(&k2, b) - rotation(&k2, t2)).norm() < 1e-7
            });
            assert!(found);
        }
        // A double root: p = k2 × k1 rotated onto q with the middle point in the plane
        // of k1, k2 (γ = 0): one solution. Here k1 = z, k2 = x, p = y, q = x rotated.
        let q = Vector3::new(0.0, 0.0, 1.0);
        assert_eq!(sp2(&Vector3::z(), &Vector3::x(), &Vector3::y(), &q, EPS).len(), 1);
        // Out of reach: |p| ≠ |q| by far.
        assert!(sp2(&Vector3::z(), &Vector3::x(), &Vector3::y(), &(q * 3.0), EPS).is_empty());
    }

    #[test]
    fn sp3_random_rotations_and_counts() {
        let mut rng = SplitMix64::new(3);
        for _ in 0..1000 {
            let (k, p, q, t) = (unit(&mut rng), point(&mut rng), point(&mut rng), rng.uniform(-3.1, 3.1));
            let delta = (rotation(&k, t) * p - q).norm();
            let roots = sp3(&k, &p, &q, delta, EPS);
            assert!(!roots.is_empty());
            for &r in &roots {
                assert!(((rotation(&k, r) * p - q).norm() - delta).abs() < 1e-9);
            }
            assert!(roots.iter().any(|&r| (rotation(&k, r) - rotation(&k, t)).norm() < 1e-6));
        }
        // The extremes of |R p − q| are double roots, merged: one solution each, even
        // with the square root's argument a rounding error below 0.
        let (k, p, q) = (Vector3::z(), Vector3::new(0.3, 0.0, 0.2), Vector3::new(0.0, 0.7, -0.1));
        let far = (0.3f64 + 0.7).hypot(0.3);
        assert_eq!(sp3(&k, &p, &q, far, EPS).len(), 1);
        assert_eq!(sp3(&k, &p, &q, far * (1.0 + 1e-15), EPS).len(), 1);
        assert!(sp3(&k, &p, &q, far * (1.0 + 1e-6), EPS).is_empty());
    }

    #[test]
    fn sp4_random_rotations() {
        let mut rng = SplitMix64::new(4);
        for _ in 0..1000 {
            let (k, p, h, t) = (unit(&mut rng), point(&mut rng), unit(&mut rng), rng.uniform(-3.1, 3.1));
            let d = h.dot(&(rotation(&k, t) * p));
            let roots = sp4(&k, &p, &h, d, EPS);
            assert!(!roots.is_empty());
            for &r in &roots {
                assert!((h.dot(&(rotation(&k, r) * p)) - d).abs() < 1e-9);
            }
            assert!(roots.iter().any(|&r| (rotation(&k, r) - rotation(&k, t)).norm() < 1e-6));
        }
        // h along k: h·(R p) does not depend on θ: 0 if it equals d, else none.
        let p = Vector3::new(1.0, 0.0, 0.5);
        assert_eq!(sp4(&Vector3::z(), &p, &Vector3::z(), 0.5, EPS).as_slice(), &[0.0]);
        assert!(sp4(&Vector3::z(), &p, &Vector3::z(), 0.6, EPS).is_empty());
    }
}
