//! The f64 lanes: Cody–Waite reduction with π/2 in four parts (fdlibm's, 33 + 33 + 33 +
//! 53 bits), fdlibm's kernels `__sin` and `__cos` on the remainder hi + lo.

use nalgebra::ComplexField;

use super::float::{quadrant, Lane};

/// 2/π.
const INV_PIO2: f64 = core::f64::consts::FRAC_2_PI;
/// 1.5 · 2^52: adding it rounds to an integer, kept in the low bits.
const SHIFT: f64 = 6_755_399_441_055_744.0;
/// π/2 = P1 + P2 + P3 + P3T within 7.4e-49; P1, P2, P3 have 33 bits, so n · Pi is
/// exact for n < 2^20.
const P1: f64 = 1.5707963267341256;
const P2: f64 = 6.077100506303966e-11;
const P3: f64 = 2.0222662487111665e-21;
const P3T: f64 = 8.4784276603689e-32;
/// The fast range |x| < 1.5e6 (n < 2^20).
const FAST: f64 = 1.5e6;
const SIGN: u64 = 1 << 63;

/// sin r ≈ r + r³ (S1 + r² S2 + …), fdlibm's minimax on |r| ≤ π/4.
const S: [f64; 6] = [
    -0.16666666666666632,
    0.00833333333332249,
    -0.0001984126982985795,
    2.7557313707070068e-06,
    -2.5050760253406863e-08,
    1.58969099521155e-10,
];
/// cos r ≈ 1 − r²/2 + r⁴ (C1 + r² C2 + …), fdlibm's minimax on |r| ≤ π/4.
const C: [f64; 6] = [
    0.0416666666666666,
    -0.001388888888887411,
    2.480158728947673e-05,
    -2.7557314351390663e-07,
    2.087572321298175e-09,
    -1.1359647557788195e-11,
];

/// sin and cos of each angle: [`lane`] for all, then the scalar libm path for those
/// outside the fast range (and NaN, ±∞, which it makes NaN).
///
/// Out of line: inlined (as LLVM chose once [`sin_cos_inlined`] split from it), the
/// SCARA's scalar fk and J took 6 % and 17 % more instructions; out of line, the iiwa's and
/// the Panda's scalar fk take 3 % more than when LLVM inlined their 8 angles itself.
#[inline(never)]
pub(crate) fn sin_cos_all<const K: usize>(x: [f64; K]) -> ([f64; K], [f64; K]) {
    sin_cos_inlined(x)
}

/// [`sin_cos_all`], always inlined: the lanes' call, one vector of configurations per
/// angle. Out of line, its argument went through the stack as two 8-byte stores that the
/// call's 16-byte load could not forward from, and `fk_many` took twice its time.
#[inline(always)]
pub(crate) fn sin_cos_inlined<const K: usize>(x: [f64; K]) -> ([f64; K], [f64; K]) {
    let (mut s, mut c) = ([0.0; K], [0.0; K]);
    for i in 0..K {
        (s[i], c[i]) = lane(x[i]);
    }
    // |x| ≥ FAST, ±∞ and NaN all have larger bits, without the sign, than FAST.
    if x.iter().map(|v| v.to_bits() & !SIGN).max().unwrap_or(0) >= FAST.to_bits() {
        for i in (0..K).filter(|&i| x[i].to_bits() & !SIGN >= FAST.to_bits()) {
            (s[i], c[i]) = ComplexField::sin_cos(x[i]);
        }
    }
    (s, c)
}

/// sin x and cos x for |x| < [`FAST`], branch-free.
#[inline(always)]
fn lane(x: f64) -> (f64, f64) {
    let a = f64::from_bits(x.to_bits() & !SIGN);
    let k = a * INV_PIO2 + SHIFT;
    let n = k - SHIFT;
    // |x| − n·P1 is exact (Sterbenz), the products too. Each Fast2Sum is exact: either
    // its first operand is the larger, or the difference is small enough to be exact
    // (both operands are multiples of the ulp of the smaller part); |r| > 1e-19 for
    // every double, far above the final |lo| < 1e-25.
    let (h, e1) = (a - n * P1).fast_two_sum(-(n * P2));
    let (h, e2) = h.fast_two_sum(-(n * P3));
    let (hi, lo) = h.fast_two_sum((e1 + e2) - n * P3T);
    let (s, c) = quadrant(k.to_bits(), x.to_bits() & SIGN, sin(hi, lo).to_bits(), cos(hi, lo).to_bits());
    (f64::from_bits(s), f64::from_bits(c))
}

/// sin(x + y) for |x| ≤ π/4, |y| ≤ ulp(x): fdlibm's `__sin(x, y, 1)`.
#[inline(always)]
fn sin(x: f64, y: f64) -> f64 {
    let (z, v) = (x * x, x * x * x);
    let r = S[1] + z * (S[2] + z * S[3]) + z * (z * z) * (S[4] + z * S[5]);
    x - ((z * (0.5 * y - v * r) - y) - v * S[0])
}

/// cos(x + y) for |x| ≤ π/4, |y| ≤ ulp(x): fdlibm's `__cos(x, y)`.
#[inline(always)]
fn cos(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = z * (C[0] + z * (C[1] + z * C[2])) + w * w * (C[3] + z * (C[4] + z * C[5]));
    let hz = 0.5 * z;
    let one_minus = 1.0 - hz;
    one_minus + (((1.0 - one_minus) - hz) + (z * r - x * y))
}
