//! What the f64 and f32 lanes share: Dekker's Fast2Sum on a float of either width
//! ([`Lane`]), and the quadrant's swap and signs on the bits of the kernels' results
//! ([`Bits`], [`quadrant`]).

use core::ops::{Add, BitAnd, BitOr, BitXor, Mul, Not, Shl};

/// The float operations the lanes of both widths share.
pub(super) trait Lane: Copy + core::ops::Add<Output = Self> + core::ops::Sub<Output = Self> {
    /// `(s, e)` with s = fl(a + b) and s + e = a + b exactly, when |a| ≥ |b| or a + b
    /// is exact (Dekker's Fast2Sum).
    #[inline(always)]
    fn fast_two_sum(self, b: Self) -> (Self, Self) {
        let s = self + b;
        (s, b - (s - self))
    }
}

impl Lane for f64 {}
impl Lane for f32 {}

/// The bits of a float of either width.
pub(super) trait Bits:
    Copy
    + BitAnd<Output = Self>
    + BitOr<Output = Self>
    + BitXor<Output = Self>
    + Not<Output = Self>
    + Shl<u32, Output = Self>
    + Mul<Output = Self>
    + Add<Output = Self>
{
    const ONE: Self;
    const ALL: Self;
    /// The shift from bit 1 to the sign bit.
    const TO_SIGN: u32;
}

impl Bits for u64 {
    const ONE: Self = 1;
    const ALL: Self = u64::MAX;
    const TO_SIGN: u32 = 62;
}

impl Bits for u32 {
    const ONE: Self = 1;
    const ALL: Self = u32::MAX;
    const TO_SIGN: u32 = 30;
}

/// The bits of (sin x, cos x) from those of the kernels' (s, c) at the remainder of
/// x = ±(n π/2 + r): by n mod 4, (s, c), (c, −s), (−s, −c), (−c, s); sin with `sign`,
/// the sign bit of x.
#[inline(always)]
pub(super) fn quadrant<B: Bits>(n: B, sign: B, s: B, c: B) -> (B, B) {
    let two = B::ONE + B::ONE;
    let swap = (n & B::ONE) * B::ALL;
    let sin = ((s & !swap) | (c & swap)) ^ ((n & two) << B::TO_SIGN) ^ sign;
    let cos = ((c & !swap) | (s & swap)) ^ ((((n & (two + B::ONE)) + B::ONE) & two) << B::TO_SIGN);
    (sin, cos)
}
