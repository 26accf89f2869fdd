//! Singularity measures of a (task-restricted) Jacobian: its singular values, the
//! manipulability w = σ_1 ⋯ σ_r, and the test σ_r < tolerance.
//!
//! The singular values are those of S J (6×N), S the task selection (see
//! [`Task`]), m the task dimension and r = min(m, N) the largest possible rank. They are
//! computed by one-sided Jacobi rotations of the columns (Hestenes), which works for
//! every N without allocation and resolves a small σ_r to about ε σ_1 (an approach
//! through the eigenvalues of J Jᵀ would only resolve √ε σ_1).

use nalgebra::{RealField, SMatrix, SVector};

use crate::kinematics::task::Task;

/// Sweeps of Jacobi rotations at most; a 6×N matrix needs well under ten.
const MAX_SWEEPS: usize = 40;

/// The singular values σ_1 ≥ σ_2 ≥ … of S J, N of them: those past r = min(m, N) are
/// zero up to rounding. NaN entries give NaN values (never a panic).
///
/// One-sided Jacobi: rotate pairs of columns (a_p, a_q) of A = S J by the angle that
/// makes them orthogonal, ζ = (‖a_q‖² − ‖a_p‖²) / (2 a_p·a_q), t = sign ζ / (|ζ| + √(1 + ζ²)),
/// c = 1/√(1 + t²), s = c t, until all columns are orthogonal; then A = U Σ Vᵀ with the
/// column norms as Σ.
#[must_use]
pub fn singular_values<T: RealField + Copy, const N: usize>(j: &SMatrix<T, 6, N>, task: Task) -> SVector<T, N> {
    let mut a = task.select_rows(j);
    let eps = T::default_epsilon();
    for _ in 0..MAX_SWEEPS {
        let mut rotated = false;
        for p in 0..N {
            for q in p + 1..N {
                rotated |= orthogonalise(&mut a, p, q, eps);
            }
        }
        if !rotated {
            break;
        }
    }
    let mut s = SVector::<T, N>::from_fn(|i, _| a.column(i).norm());
    sort_descending(s.as_mut_slice());
    s
}

/// One Jacobi rotation of columns p and q of `a`; `false` when they are already
/// orthogonal to within ε (or not comparable, as with NaN).
fn orthogonalise<T: RealField + Copy, const N: usize>(a: &mut SMatrix<T, 6, N>, p: usize, q: usize, eps: T) -> bool {
    let alpha = a.column(p).norm_squared();
    let beta = a.column(q).norm_squared();
    let gamma = a.column(p).dot(&a.column(q));
    let orthogonal = gamma.abs().partial_cmp(&(eps * (alpha * beta).sqrt())) != Some(core::cmp::Ordering::Greater);
    if orthogonal {
        return false;
    }
    let zeta = (beta - alpha) / (gamma + gamma);
    let root = (T::one() + zeta * zeta).sqrt();
    let t = if zeta >= T::zero() { T::one() / (zeta + root) } else { -T::one() / (root - zeta) };
    let c = T::one() / (T::one() + t * t).sqrt();
    let s = c * t;
    for k in 0..6 {
        let (x, y) = (a[(k, p)], a[(k, q)]);
        a[(k, p)] = c * x - s * y;
        a[(k, q)] = s * x + c * y;
    }
    true
}

/// Insertion sort, largest first; NaN never moves (no total order needed, no panic).
fn sort_descending<T: RealField + Copy>(s: &mut [T]) {
    for i in 1..s.len() {
        let mut k = i;
        while k > 0 && s[k] > s[k - 1] {
            s.swap(k, k - 1);
            k -= 1;
        }
    }
}

/// The largest possible rank r = min(m, N) of S J.
fn max_rank<const N: usize>(task: Task) -> usize {
    task.dim().min(N)
}

/// The manipulability w = σ_1 ⋯ σ_r of S J, r = min(m, N): the volume of the image of
/// the unit ball of joint velocities in task space. It equals √det(J Jᵀ) when m ≤ N
/// (|det J| for a square J), √det(Jᵀ J) when m ≥ N, and is 0 at a singularity. For an
/// empty task it is 1 (the empty product).
#[must_use]
pub fn manipulability<T: RealField + Copy, const N: usize>(j: &SMatrix<T, 6, N>, task: Task) -> T {
    let s = singular_values(j, task);
    s.iter().take(max_rank::<N>(task)).fold(T::one(), |w, &x| w * x)
}

/// Whether S J loses rank: its r-th singular value σ_r, r = min(m, N), is below
/// `tolerance` (or not comparable with it: NaN). An empty task is never singular.
#[must_use]
pub fn is_singular<T: RealField + Copy, const N: usize>(j: &SMatrix<T, 6, N>, task: Task, tolerance: T) -> bool {
    let s = singular_values(j, task);
    s.iter().take(max_rank::<N>(task)).any(|&x| x.partial_cmp(&tolerance).map_or(true, core::cmp::Ordering::is_lt))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix6, SMatrix};

    #[test]
    fn singular_values_square_to_the_eigenvalues_of_j_transpose_j() {
        let j = SMatrix::<f64, 6, 3>::from_fn(|r, c| ((r * 7 + c * 3) as f64).sin());
        let s = singular_values(&j, Task::full());
        let mut eig: [f64; 3] = (j.transpose() * j).symmetric_eigenvalues().into();
        eig.sort_by(|a, b| b.total_cmp(a));
        for (x, l) in s.iter().zip(eig) {
            assert!((x * x - l).abs() < 1e-12, "{x} {l}");
        }
    }

    #[test]
    fn nan_gives_nan_not_a_panic() {
        let mut j = Matrix6::<f64>::identity();
        j[(2, 3)] = f64::NAN;
        assert!(manipulability(&j, Task::full()).is_nan());
        assert!(is_singular(&j, Task::full(), 1e-9));
    }
}
