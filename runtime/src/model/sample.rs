//! Deterministic pseudo-random joint configurations, so that every test, check and
//! restart is reproducible: the generator [`SplitMix64`], the value of one joint
//! ([`joint`]) and a configuration of a table's joints ([`configuration`]).

use core::f64::consts::PI;

use crate::model::table::{DhTable, JointKind};

/// SplitMix64 (Steele, Lea, Flood 2014; Vigna's reference `splitmix64.c`): a 64-bit
/// state s and, per number, s ← s + 0x9E37_79B9_7F4A_7C15, then
///
/// ```text
/// z = (s ⊕ s ≫ 30) · 0xBF58_476D_1CE4_E5B9,  z = (z ⊕ z ≫ 27) · 0x94D0_49BB_1331_11EB,  z ⊕ z ≫ 31
/// ```
///
/// (wrapping products). Not for cryptography.
///
/// ```
/// use denavit_runtime::sample::SplitMix64;
/// let mut rng = SplitMix64::new(1234567);
/// assert_eq!(rng.next_u64(), 6457827717110365317);
/// assert_eq!(rng.next_u64(), 3203168211198807973);
/// let u = rng.next_f64();
/// assert!((0.0..1.0).contains(&u));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The generator whose state is `seed`.
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1): the top 53 bits of [`next_u64`](Self::next_u64) over 2⁵³, so
    /// every value is an exact multiple of 2⁻⁵³.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1_u64 << 53) as f64
    }

    /// Uniform in [lo, hi): lo + (hi − lo) u, u from [`next_f64`](Self::next_f64).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

/// Where [`configuration`] draws each q_i from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Ranges {
    /// Revolute q_i in [−π, π] rad, prismatic in [−1, 1] m, whatever the limits.
    #[default]
    Default,
    /// Within the joint's limits where it has them, else as [`Ranges::Default`].
    Limits,
}

/// One joint variable: uniform in `limits` where given (lo + (hi − lo) u), else, with
/// v = 2u − 1 uniform in [−1, 1), revolute v π (rad) and prismatic v (m).
pub fn joint(rng: &mut SplitMix64, kind: JointKind, limits: Option<[f64; 2]>) -> f64 {
    if let Some([lo, hi]) = limits {
        return rng.uniform(lo, hi);
    }
    let v = rng.next_f64() * 2.0 - 1.0;
    match kind {
        JointKind::Revolute => v * PI,
        JointKind::Prismatic => v,
    }
}

/// A configuration q of the table's joints, joint 1 first, each from [`joint`] (with the
/// joint's limits for [`Ranges::Limits`]), drawing one number per joint from `rng`; a
/// list of at most [`MAX_JOINTS`](crate::model::table::MAX_JOINTS) = 16 numbers.
///
/// ```
/// use denavit_runtime::sample::{configuration, Ranges, SplitMix64};
/// use denavit_runtime::{Convention, DhTable, Joint};
///
/// let slide = Joint::prismatic(0.0, 0.0, 0.0, 0.0).with_limits(0.0, 0.2);
/// let table = DhTable::new("RP", Convention::Standard).with_joints([Joint::revolute(0.0, 0.0, 1.0, 0.0), slide])?;
/// let q = configuration(&table, &mut SplitMix64::new(7), Ranges::Limits);
/// assert!(q[0].abs() <= std::f64::consts::PI && (0.0..0.2).contains(&q[1]));
/// // The same seed, the same configuration.
/// assert_eq!(q, configuration(&table, &mut SplitMix64::new(7), Ranges::Limits));
/// # Ok::<(), denavit_runtime::TableError>(())
/// ```
#[must_use]
pub fn configuration(table: &DhTable, rng: &mut SplitMix64, ranges: Ranges) -> heapless::Vec<f64, 16> {
    let mut q = heapless::Vec::new();
    for j in &table.joints {
        let limits = j.limits.filter(|_| ranges == Ranges::Limits);
        // Cannot fail: a table has at most MAX_JOINTS joints.
        let _ = q.push(joint(rng, j.kind, limits));
    }
    q
}

/// Configuration number `seed` of a deterministic sequence, [`Ranges::Default`]: the
/// states at which the generator's self-check, the examples and the accuracy tables
/// compare generated code with the runtime (each `seed` its own [`SplitMix64`] stream).
#[must_use]
pub fn configuration_at(table: &DhTable, seed: u64) -> heapless::Vec<f64, 16> {
    let mut rng = SplitMix64::new(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15).wrapping_add(1));
    configuration(table, &mut rng, Ranges::Default)
}
