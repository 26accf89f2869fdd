//! The f32 lanes, in f32 arithmetic only: Cody–Waite reduction with π/2 in four parts
//! (16 + 16 + 16 + 24 bits) for |x| < 256, an integer Payne–Hanek reduction beyond, and
//! Cephes' single-precision minimax kernels.

use super::float::{quadrant, Lane};

/// 2/π.
const INV_PIO2: f32 = core::f32::consts::FRAC_2_PI;
/// 1.5 · 2^23: adding it rounds to an integer, kept in the low bits.
const SHIFT: f32 = 12_582_912.0;
/// π/2 = P1 + P2 + P3 + P4 within 2.7e-24; P1, P2, P3 have 16 bits, so n · Pi is exact
/// for n < 2^8.
const P1: f32 = 1.5708008e+00;
const P2: f32 = -4.4543995e-06;
const P3: f32 = -5.5644378e-11;
const P4: f32 = 6.123234e-17;
/// The fast range |x| < 256 (n ≤ 163).
const FAST: f32 = 256.0;
const SIGN: u32 = 1 << 31;

/// sin r ≈ r + r³ (S1 + r² S2 + r⁴ S3) on |r| ≤ π/4 (Cephes `sinf`, 8e-9 relative).
const S: [f32; 3] = [-1.6666655e-01, 8.332161e-03, -1.9515296e-04];
/// cos r ≈ 1 − r²/2 + r⁴ (C1 + r² C2 + r⁴ C3) on |r| ≤ π/4 (Cephes `cosf`, 2e-10).
const C: [f32; 3] = [4.1666646e-02, -1.3887316e-03, 2.4433157e-05];

/// sin and cos of each angle: [`lane`] for all, then [`large`] for those beyond the
/// fast range (NaN for NaN and ±∞).
#[inline]
pub(crate) fn sin_cos_all<const K: usize>(x: [f32; K]) -> ([f32; K], [f32; K]) {
    let (mut s, mut c) = ([0.0; K], [0.0; K]);
    for i in 0..K {
        let a = f32::from_bits(x[i].to_bits() & !SIGN);
        let (n, hi, lo) = reduce(a);
        (s[i], c[i]) = lane(x[i], n, hi, lo);
    }
    // |x| ≥ FAST, ±∞ and NaN all have larger bits, without the sign, than FAST.
    if x.iter().map(|v| v.to_bits() & !SIGN).max().unwrap_or(0) >= FAST.to_bits() {
        for i in (0..K).filter(|&i| x[i].to_bits() & !SIGN >= FAST.to_bits()) {
            (s[i], c[i]) = large(x[i]);
        }
    }
    (s, c)
}

/// n and r = hi + lo with a = n π/2 + r, for 0 ≤ a < [`FAST`], branch-free.
#[inline(always)]
fn reduce(a: f32) -> (u32, f32, f32) {
    let k = a * INV_PIO2 + SHIFT;
    let n = k - SHIFT;
    // a − n·P1 is exact (Sterbenz), the products too; each Fast2Sum is exact, as in
    // the f64 lanes (|r| > 1e-9 for every f32 below 256, the final |lo| < 1e-14).
    let (h, e1) = (a - n * P1).fast_two_sum(-(n * P2));
    let (h, e2) = h.fast_two_sum(-(n * P3));
    let (hi, lo) = h.fast_two_sum((e1 + e2) - n * P4);
    (k.to_bits(), hi, lo)
}

/// sin x and cos x from x = ±(n π/2 + hi + lo), by [`quadrant`].
#[inline(always)]
fn lane(x: f32, n: u32, hi: f32, lo: f32) -> (f32, f32) {
    let (s, c) = quadrant(n, x.to_bits() & SIGN, sin(hi, lo).to_bits(), cos(hi, lo).to_bits());
    (f32::from_bits(s), f32::from_bits(c))
}

/// sin(x + y) ≈ sin x + y cos x for |x| ≤ π/4, |y| ≤ ulp(x).
#[inline(always)]
fn sin(x: f32, y: f32) -> f32 {
    let z = x * x;
    x + (x * z * (S[0] + z * (S[1] + z * S[2])) + (y - 0.5 * z * y))
}

/// cos(x + y) ≈ cos x − y sin x for |x| ≤ π/4, |y| ≤ ulp(x); 1 − z/2 with its rounding
/// error recovered, as fdlibm's `__cos`.
#[inline(always)]
fn cos(x: f32, y: f32) -> f32 {
    let z = x * x;
    let r = z * z * (C[0] + z * (C[1] + z * C[2]));
    let hz = 0.5 * z;
    let one_minus = 1.0 - hz;
    one_minus + (((1.0 - one_minus) - hz) + (r - x * y))
}

/// The bits of 2/π after the binary point, 32 a word: word i is
/// ⌊2/π · 2^(32(i+1))⌋ mod 2^32.
const TWO_OVER_PI: [u32; 8] =
    [0xA2F9_836E, 0x4E44_1529, 0xFC27_57D1, 0xF534_DDC0, 0xDB62_9599, 0x3C43_9041, 0xFE51_63AB, 0xDEBB_C561];
/// π/2 · 2^-62 = PIO2_M62_HI + PIO2_M62_LO, the high part of 12 bits (exact products
/// with a 12-bit half).
const PIO2_M62_HI: f32 = 3.4061312e-19;
const PIO2_M62_LO: f32 = -9.659059e-25;

/// sin x and cos x for |x| ≥ [`FAST`] (or NaN, ±∞): x = m 2^e with m < 2^24 an
/// integer, y = m 2^e · 2/π mod 4 from the bits of 2/π near 2^-e, in 2.62 fixed point
/// (error < 2^-62), then r = (y − n) π/2 in f32 as hi + lo.
#[cold]
#[inline(never)]
fn large(x: f32) -> (f32, f32) {
    let bits = x.to_bits() & !SIGN;
    let biased = bits >> 23;
    if biased == 0xFF {
        return (f32::NAN, f32::NAN);
    }
    let m = u128::from((bits & 0x7F_FFFF) | 0x80_0000);
    // ⌊2/π · 2^k⌋ mod 2^128 with k = e + 126 = biased − 24 ∈ [110, 230].
    let k = biased.saturating_sub(24);
    let (j, shift) = ((k >> 5) as usize, k & 31);
    let word = |i: usize| TWO_OVER_PI.get(i).map_or(0, |&w| u128::from(w));
    let mut window = 0_u128;
    for t in 1..=4 {
        window |= j.checked_sub(t).map_or(0, word) << (32 * (t - 1));
    }
    let window = (window << shift) | ((word(j) << shift) >> 32);
    let y = (m.wrapping_mul(window) >> 64) as u64;
    let n = (y.wrapping_add(1 << 61) >> 62) as u32;
    let frac = y.wrapping_sub(u64::from(n) << 62) as i64;
    // r = frac · π/2 · 2^-62, frac = f + t exactly (|t| ≤ 2^37, an exact f32 too).
    let f = frac as f32;
    let t = (frac - f as i64) as f32;
    let (p, e) = two_product(f, PIO2_M62_HI);
    let (hi, lo) = p.fast_two_sum(e + f * PIO2_M62_LO + t * (PIO2_M62_HI + PIO2_M62_LO));
    lane(x, n, hi, lo)
}

/// `(p, e)` with p = fl(a · b) and p + e = a · b exactly, for b with 12 significant bits
/// (Dekker's product, a split in halves of 12 bits).
fn two_product(a: f32, b: f32) -> (f32, f32) {
    let p = a * b;
    let big = a * 4097.0;
    let a_hi = big - (big - a);
    let a_lo = a - a_hi;
    (p, ((a_hi * b - p) + a_lo * b))
}
