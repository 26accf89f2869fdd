//! Turns of a revolute joint: q_i and q_i + 2π k give the same pose, and joints whose
//! limits span more than 2π (UR arms ±2π, KUKA ±350°) reach a pose with several of
//! them. [`nearest_turns`] picks, joint by joint, the representative nearest a reference
//! within the limits (what `ik_nearest` returns), [`representatives`] lists all of them,
//! and `within_limits` the one `ik_all` returns: the (−π, π] angle when it fits, else
//! the representative nearest 0 within the limits.

use core::iter::FusedIterator;

use nalgebra::{RealField, SVector};

use super::solutions::{wrap_angle, IkSolutions, MAX_SOLUTIONS};
use super::tolerance::limit_slack;
use crate::model::table::JointKind;

/// Whether `v` is within `limits` (with [`limit_slack`]); any `v` without limits.
fn inside<T: RealField + Copy>(limits: Option<[T; 2]>, v: T) -> bool {
    limits.map_or(true, |[lo, hi]| v >= lo - limit_slack(lo) && v <= hi + limit_slack(hi))
}

/// The turns k (as `T`, an integer) with x + 2π k within [lo, hi] (with [`limit_slack`]),
/// as the first and the last; `None` when there is none or `x` is not finite.
fn turn_range<T: RealField + Copy>(x: T, [lo, hi]: [T; 2]) -> Option<(T, T)> {
    if !x.is_finite() {
        return None;
    }
    let two_pi = T::two_pi();
    let at = |k: T| x + two_pi * k;
    let fits = |k: T| inside(Some([lo, hi]), at(k));
    // The quotients are rounded: the first and the last are moved by one where needed.
    let mut first = ((lo - limit_slack(lo) - x) / two_pi).ceil();
    if !fits(first) && fits(first + T::one()) {
        first += T::one();
    } else if fits(first - T::one()) {
        first -= T::one();
    }
    let mut last = ((hi + limit_slack(hi) - x) / two_pi).floor();
    if !fits(last) && fits(last - T::one()) {
        last -= T::one();
    } else if fits(last + T::one()) {
        last += T::one();
    }
    (first.is_finite() && last.is_finite() && first <= last && fits(first)).then_some((first, last))
}

/// The representative of [`nearest_turn`] where `toward` is within 3π of x, found
/// without the quotients' rounding (library calls on targets without SSE4.1): v = x + 2π k
/// within π of `toward` by at most three steps of 2π, then, if v is outside the limits,
/// its neighbours v ∓ 2π, the nearer first (|v + 2π k − toward| is convex in k, so the
/// nearest allowed turn is one of them when either fits). `None` (the general path then)
/// where `toward` is farther or neither fits.
fn near_turn<T: RealField + Copy>(x: T, limits: Option<[T; 2]>, toward: T) -> Option<T> {
    let (pi, two_pi) = (T::pi(), T::two_pi());
    if !((toward - x).abs() <= pi * nalgebra::convert(3.0)) {
        return None;
    }
    let mut v = x;
    while v - toward > pi {
        v -= two_pi;
    }
    while v - toward <= -pi {
        v += two_pi;
    }
    if inside(limits, v) {
        return Some(v);
    }
    let (near, far) = if v > toward { (v - two_pi, v + two_pi) } else { (v + two_pi, v - two_pi) };
    [near, far].into_iter().find(|&w| inside(limits, w))
}

/// The representative x + 2π k of one joint's value within `limits` nearest `toward`
/// (k an integer; x itself for a prismatic joint, if within them); without limits, the
/// revolute x + 2π k nearest `toward`. `None` when no representative is within them.
fn nearest_turn<T: RealField + Copy>(x: T, kind: JointKind, limits: Option<[T; 2]>, toward: T) -> Option<T> {
    if kind == JointKind::Prismatic {
        return inside(limits, x).then_some(x);
    }
    if let Some(v) = near_turn(x, limits, toward) {
        return Some(v);
    }
    let two_pi = T::two_pi();
    let k = ((toward - x) / two_pi).round();
    let k = match limits {
        None => k,
        Some(lim) => {
            let (first, last) = turn_range(x, lim)?;
            // |x + 2π k − toward| is convex in k: the nearest allowed turn is the clamp.
            k.max(first).min(last)
        }
    };
    let v = x + two_pi * k;
    v.is_finite().then_some(v)
}

/// `q` with each revolute joint turned by a multiple of 2π to its representative
/// q_i + 2π k_i nearest `q_ref[i]` within the joint's limits (the same pose, K(q)
/// unchanged); a prismatic joint as it is. Without limits, the q_i + 2π k_i nearest
/// q_ref_i (a continuous joint). `None` when a joint has no representative within its
/// limits. Each joint's choice is independent of the others', so the result is also
/// nearest `q_ref` in the Euclidean joint distance among all representatives of `q`.
/// This is the representative [`ClosedFormIk::ik_nearest`] returns.
///
/// ```
/// use denavit_runtime::closed_form::nearest_turns;
/// use denavit_runtime::nalgebra::Vector2;
/// use denavit_runtime::JointKind;
/// use std::f64::consts::TAU;
/// let kinds = [JointKind::Revolute; 2];
/// // A UR-like ±2π joint and an ABB-like −200°..+70° joint.
/// let limits = [Some([-TAU, TAU]), Some([-200f64.to_radians(), 70f64.to_radians()])];
/// let q = Vector2::new(-1.28, 3.0);
/// let near = nearest_turns(&q, &kinds, &limits, &Vector2::new(5.0, 0.0)).unwrap();
/// assert!((near[0] - (-1.28 + TAU)).abs() < 1e-12); // a turn up, toward 5.0
/// assert!((near[1] - (3.0 - TAU)).abs() < 1e-12);   // 3.0 rad (172°) is past +70°: −188°
/// // 2.0 rad (115°) has no turn within −200°..+70°.
/// assert_eq!(nearest_turns(&Vector2::new(0.0, 2.0), &kinds, &limits, &Vector2::zeros()), None);
/// ```
///
/// [`ClosedFormIk::ik_nearest`]: super::ClosedFormIk::ik_nearest
#[must_use]
pub fn nearest_turns<T: RealField + Copy, const N: usize>(
    q: &SVector<T, N>,
    kinds: &[JointKind; N],
    limits: &[Option<[T; 2]>; N],
    q_ref: &SVector<T, N>,
) -> Option<SVector<T, N>> {
    let mut out = *q;
    for i in 0..N {
        out[i] = nearest_turn(q[i], kinds[i], limits[i], q_ref[i])?;
    }
    Some(out)
}

/// The representative `ik_all` returns: revolute angles wrapped into (−π, π], and where
/// that is outside the limits the q_i + 2π k_i within them nearest 0 (with limits within
/// ±3π: q + 2π, else q − 2π); `None` when a joint fits in none.
pub(crate) fn within_limits<T: RealField + Copy, const N: usize>(
    limits: &[Option<[T; 2]>; N],
    kinds: &[JointKind; N],
    mut q: SVector<T, N>,
) -> Option<SVector<T, N>> {
    for i in 0..N {
        let revolute = kinds[i] == JointKind::Revolute;
        let x = if revolute { wrap_angle(q[i]) } else { q[i] };
        q[i] = if inside(limits[i], x) {
            x
        } else if revolute {
            nearest_turn(x, kinds[i], limits[i], T::zero())?
        } else {
            return None;
        };
    }
    Some(q)
}

/// The most turns of one joint [`representatives`] counts for its `size_hint`; with more
/// (limits of more than 65 535 turns) the hint has no upper bound.
const COUNT_CAP: usize = 1 << 16;

/// Every representative of a joint vector within the joint limits: the q' with
/// q'_i = q_i + 2π k_i (k_i an integer) for a revolute joint and q'_i = q_i for a
/// prismatic one, each within its limits ([`representatives`]). An iterator without
/// heap (in `T` alone, so f32 code stays f32) over the product of the joints' turns, the
/// last joint's turns innermost and each joint's in increasing order; its length (an
/// exact `size_hint`) is the product of the per-joint counts:
/// ⌊(hi − q_i) / 2π⌋ − ⌈(lo − q_i) / 2π⌉ + 1 for a revolute joint with limits [lo, hi]
/// (2 for almost every angle of a ±2π joint, so up to 2⁶ = 64 for a UR arm), 1 for a
/// revolute joint without limits (q_i as it is: a continuous joint has endless turns, and
/// this lists none but the given one) and for a prismatic joint within its limits.
/// Empty when a joint has no representative within its limits.
#[derive(Clone, Debug)]
pub struct Representatives<T: RealField + Copy, const N: usize> {
    /// The joint vector the turns are taken of.
    q: SVector<T, N>,
    /// The first and the last turn k_i of each joint (integers in `T`; 0 and 0 for a
    /// joint that does not turn).
    first: [T; N],
    last: [T; N],
    /// The turns of the next item, or `None` when done.
    next: Option<[T; N]>,
    /// How many items are left, or `None` for more than `usize` holds.
    left: Option<usize>,
}

/// Every representative of `q` within `limits`: each revolute joint turned by every
/// multiple of 2π that keeps it within its limits ([`Representatives`], no heap). With
/// [`IkSolutions::turns`] for every solution of `ik_all`.
///
/// ```
/// use denavit_runtime::closed_form::representatives;
/// use denavit_runtime::nalgebra::Vector3;
/// use denavit_runtime::JointKind;
/// use std::f64::consts::TAU;
/// let kinds = [JointKind::Revolute, JointKind::Revolute, JointKind::Prismatic];
/// let limits = [Some([-TAU, TAU]), Some([-350f64.to_radians(), 350f64.to_radians()]), Some([0.0, 0.5])];
/// let q = Vector3::new(1.0, -3.0, 0.2);
/// let all: Vec<_> = representatives(&q, &kinds, &limits).collect();
/// // q1 ∈ {1 − 2π, 1}, q2 ∈ {−3, −3 + 2π}, q3 = 0.2
/// assert_eq!(all.len(), 4);
/// assert!(all.iter().any(|r| (r - Vector3::new(1.0 - TAU, -3.0 + TAU, 0.2)).amax() < 1e-12));
/// ```
///
/// [`IkSolutions::turns`]: super::IkSolutions::turns
#[must_use]
pub fn representatives<T: RealField + Copy, const N: usize>(
    q: &SVector<T, N>,
    kinds: &[JointKind; N],
    limits: &[Option<[T; 2]>; N],
) -> Representatives<T, N> {
    let (mut first, mut last) = ([T::zero(); N], [T::zero(); N]);
    let mut left = Some(1usize);
    let mut empty = false;
    for i in 0..N {
        match (kinds[i], limits[i]) {
            (JointKind::Revolute, Some(lim)) => match turn_range(q[i], lim) {
                Some((lo, hi)) => {
                    (first[i], last[i]) = (lo, hi);
                    // hi − lo + 1 by counting (no conversion out of T), up to the cap.
                    let (mut count, mut k) = (1usize, lo);
                    while k < hi && count <= COUNT_CAP {
                        k += T::one();
                        count += 1;
                    }
                    left = left.and_then(|n| if count > COUNT_CAP { None } else { n.checked_mul(count) });
                }
                None => empty = true,
            },
            (_, limits) => empty |= !q[i].is_finite() || !inside(limits, q[i]),
        }
    }
    let (next, left) = if empty { (None, Some(0)) } else { (Some(first), left) };
    Representatives { q: *q, first, last, next, left }
}

impl<T: RealField + Copy, const N: usize> Iterator for Representatives<T, N> {
    type Item = SVector<T, N>;

    fn next(&mut self) -> Option<SVector<T, N>> {
        let mut turns = self.next?;
        let item =
            SVector::from_fn(|i, _| if turns[i] == T::zero() { self.q[i] } else { self.q[i] + T::two_pi() * turns[i] });
        // The odometer: the last joint's turn innermost.
        self.next = None;
        for i in (0..N).rev() {
            if turns[i] < self.last[i] {
                turns[i] += T::one();
                self.next = Some(turns);
                break;
            }
            turns[i] = self.first[i];
        }
        self.left = self.left.map(|n| n.saturating_sub(1));
        Some(item)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        match (self.next, self.left) {
            (None, _) => (0, Some(0)),
            (Some(_), Some(n)) => (n, Some(n)),
            (Some(_), None) => (usize::MAX, None),
        }
    }
}

impl<T: RealField + Copy, const N: usize> FusedIterator for Representatives<T, N> {}

impl<T: RealField + Copy, const N: usize> IkSolutions<T, N> {
    /// Every representative within `limits` of every solution ([`representatives`] of
    /// each, in the list's order): the solutions of a robot whose joints turn more than
    /// once (limits wider than 2π), each of which `ik_all` lists once.
    ///
    /// ```
    /// use denavit_runtime::{Convention, DhChain, DhTable, Joint, Kinematics};
    /// use denavit_runtime::nalgebra::Vector2;
    /// use std::f64::consts::TAU;
    /// let table = DhTable::new("2R", Convention::Standard).with_joints([
    ///     Joint::revolute(0.0, 0.0, 1.0, 0.0).with_limits(-TAU, TAU),
    ///     Joint::revolute(0.0, 0.0, 0.8, 0.0).with_limits(-TAU, TAU),
    /// ])?;
    /// let arm = DhChain::<f64, 2>::from_table(&table)?;
    /// let all = arm.ik_all(&arm.fk(&Vector2::new(0.3, 1.2))).unwrap();
    /// // elbow up and down, each joint once or a turn away: 2 × 2 × 2
    /// assert_eq!(all.turns(&arm.joint_limits()).count(), 8);
    /// assert!(all.turns(&arm.joint_limits()).any(|q| (q - Vector2::new(0.3 - TAU, 1.2 - TAU)).amax() < 1e-12));
    /// # Ok::<(), denavit_runtime::TableError>(())
    /// ```
    pub fn turns<'a>(&'a self, limits: &[Option<[T; 2]>; N]) -> impl Iterator<Item = SVector<T, N>> + 'a {
        let limits = *limits;
        self.iter().flat_map(move |s| representatives(s, self.kinds(), &limits))
    }

    /// The solution nearest to `q_ref` over every representative within `limits`: each
    /// solution turned to its representative nearest `q_ref` ([`nearest_turns`]), then
    /// the one at the least Euclidean joint distance ‖q − q_ref‖ (no wrap: the motion
    /// the joints make). `None` for an empty list. [`IkSolutions::nearest`] compares the
    /// solutions as stored by their wrapped differences instead.
    #[must_use]
    pub fn nearest_within(&self, q_ref: &SVector<T, N>, limits: &[Option<[T; 2]>; N]) -> Option<SVector<T, N>> {
        nearest_within_of(self.iter().copied(), self.kinds(), q_ref, limits)
    }
}

/// [`IkSolutions::nearest_within`] over `solutions` (at most [`MAX_SOLUTIONS`]), joints
/// of `kinds`: the first at the least distance. A solution's representatives are no
/// nearer `q_ref` than its wrapped differences (each joint's nearest turn of all), so
/// the one of least wrapped distance is turned first, and a solution whose wrapped
/// distance is no less than the best found is not turned.
pub(crate) fn nearest_within_of<T: RealField + Copy, const N: usize>(
    solutions: impl Iterator<Item = SVector<T, N>>,
    kinds: &[JointKind; N],
    q_ref: &SVector<T, N>,
    limits: &[Option<[T; 2]>; N],
) -> Option<SVector<T, N>> {
    let mut items: heapless::Vec<(T, SVector<T, N>), MAX_SOLUTIONS> = heapless::Vec::new();
    for s in solutions {
        let mut bound = T::zero();
        for i in 0..N {
            let x = s[i] - q_ref[i];
            let x = if kinds[i] == JointKind::Revolute { wrap_angle(x) } else { x };
            bound += x * x;
        }
        // Cannot fail: the solutions are those of one list.
        let _ = items.push((bound, s));
    }
    let first = (0..items.len()).fold(None, |m: Option<usize>, i| match m {
        Some(m) if items[m].0 <= items[i].0 => Some(m),
        _ => Some(i),
    })?;
    let mut best: Option<(T, usize, SVector<T, N>)> = None;
    for i in core::iter::once(first).chain((0..items.len()).filter(|&i| i != first)) {
        let (bound, s) = &items[i];
        if best.as_ref().is_some_and(|(b, _, _)| *bound > *b) {
            continue;
        }
        let Some(r) = nearest_turns(s, kinds, limits, q_ref) else { continue };
        let d = (r - q_ref).norm_squared();
        // The first in the list's order on a tie, as a scan in order finds.
        if best.as_ref().map_or(true, |(b, k, _)| d < *b || (d == *b && i < *k)) {
            best = Some((d, i, r));
        }
    }
    best.map(|(_, _, s)| s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::{PI, TAU};

    const R: JointKind = JointKind::Revolute;

    /// The representatives of one joint value by brute force over |k| ≤ 6.
    fn brute(x: f64, lim: [f64; 2]) -> Vec<f64> {
        (-6..=6).map(|k| x + TAU * f64::from(k)).filter(|&v| inside(Some(lim), v)).collect()
    }

    #[test]
    fn nearest_turn_is_the_brute_force_nearest_within_the_limits() {
        let limits = [
            [-TAU, TAU],
            [-350f64.to_radians(), 350f64.to_radians()],
            [-200f64.to_radians(), 70f64.to_radians()],
            [0.0, 4.0 * PI],
            [7.0, 7.5],
        ];
        let mut rng = crate::SplitMix64::new(7);
        let mut checked = 0;
        for lim in limits {
            for _ in 0..2000 {
                let x = -10.0 + 20.0 * rng.next_f64();
                let toward = -10.0 + 20.0 * rng.next_f64();
                let all = brute(x, lim);
                let got = nearest_turn(x, R, Some(lim), toward);
                let Some(best) = all.iter().copied().min_by(|a, b| (a - toward).abs().total_cmp(&(b - toward).abs()))
                else {
                    assert_eq!(got, None, "x = {x}, {lim:?}");
                    continue;
                };
                let got = got.unwrap_or_else(|| panic!("x = {x}, {lim:?}: none, want {best}"));
                assert!((got - best).abs() < 1e-12, "x = {x} toward {toward} in {lim:?}: {got}, want {best}");
                checked += 1;
            }
        }
        // Every x has one within ±2π, ±350° and [0, 4π], 3/4 of them within −200°..+70°,
        // 1/4π of them within [7, 7.5]: about 7660 of 10 000.
        assert!(checked > 7400, "{checked}");
    }

    #[test]
    fn ik_all_representative_is_the_wrapped_angle_or_nearest_zero() {
        let kinds = [R; 3];
        let limits = [Some([-200f64.to_radians(), 70f64.to_radians()]), Some([-TAU, TAU]), Some([7.0, 7.5])];
        // 3.0 is past +70°: 3 − 2π (−188°); −3 + 4π wraps to −3; 1.0 + 2π = 7.28 within [7, 7.5].
        let q = within_limits(&limits, &kinds, SVector::from([3.0, -3.0 + 2.0 * TAU, 1.0])).unwrap();
        assert!((q - SVector::from([3.0 - TAU, -3.0, 1.0 + TAU])).amax() < 1e-12, "{q}");
        // 2.0 rad (115°) has no turn within −200°..+70°.
        assert_eq!(within_limits(&limits, &kinds, SVector::from([2.0, 0.0, 1.0])), None);
        assert_eq!(within_limits(&limits, &kinds, SVector::from([0.0, 0.0, 2.0])), None);
        // π wraps to π, kept where it fits.
        assert_eq!(within_limits(&[None], &[R], SVector::from([-PI])), Some(SVector::from([PI])));
    }

    #[test]
    fn representatives_are_the_brute_force_product() {
        let kinds = [R, R, R, JointKind::Prismatic, R];
        let limits = [
            Some([-TAU, TAU]),
            Some([-350f64.to_radians(), 350f64.to_radians()]),
            Some([-200f64.to_radians(), 70f64.to_radians()]),
            Some([0.0, 0.5]),
            None,
        ];
        let mut rng = crate::SplitMix64::new(11);
        let mut total = 0;
        for _ in 0..500 {
            let q =
                SVector::<f64, 5>::from_fn(
                    |i, _| if i == 3 { 0.6 * rng.next_f64() } else { -8.0 + 16.0 * rng.next_f64() },
                );
            let per_joint: Vec<Vec<f64>> = (0..5)
                .map(|i| match (kinds[i], limits[i]) {
                    (R, Some(lim)) => brute(q[i], lim),
                    _ => {
                        if inside(limits[i], q[i]) {
                            vec![q[i]]
                        } else {
                            vec![]
                        }
                    }
                })
                .collect();
            let want: usize = per_joint.iter().map(Vec::len).product();
            let it = representatives(&q, &kinds, &limits);
            assert_eq!(it.size_hint(), (want, Some(want)));
            let got: Vec<_> = it.collect();
            assert_eq!(got.len(), want, "q = {q}");
            for (n, r) in got.iter().enumerate() {
                for i in 0..5 {
                    assert!(per_joint[i].iter().any(|v| (v - r[i]).abs() < 1e-12), "q = {q}: {r} joint {i}");
                    assert!(inside(limits[i], r[i]));
                    let turns = (r[i] - q[i]) / TAU;
                    assert!((turns - turns.round()).abs() < 1e-12 && (kinds[i] == R || turns == 0.0));
                }
                assert!(got[..n].iter().all(|o| (o - r).amax() > 1.0), "q = {q}: {r} twice");
            }
            total += got.len();
        }
        // ±2π: 2 turns for almost every x, ±350°: 1–2, −200°..70°: 0–1, prismatic 0–1.
        assert!(total > 500, "{total}");
    }

    #[test]
    fn f32_turns_in_f32() {
        let tau = core::f32::consts::TAU;
        let kinds = [R; 2];
        let limits = [Some([-tau, tau]), Some([-6.108_652_4_f32, 6.108_652_4])]; // ±350°
        let q = nalgebra::Vector2::<f32>::new(2.0, -1.0);
        let all: heapless::Vec<_, 8> = representatives(&q, &kinds, &limits).collect();
        assert_eq!(all.len(), 4);
        assert!(all.iter().any(|r| (r - nalgebra::Vector2::new(2.0 - tau, -1.0 + tau)).amax() < 1e-5));
        let near = nearest_turns(&q, &kinds, &limits, &nalgebra::Vector2::new(-5.0, 5.0)).unwrap();
        assert!((near - nalgebra::Vector2::new(2.0 - tau, -1.0 + tau)).amax() < 1e-5, "{near}");
    }
}
