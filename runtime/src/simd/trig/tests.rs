//! [`sin_cos_all`] against libm (std's `sin` and `cos`): random and adversarial angles,
//! every lane of arrays of several lengths.

use super::scalars::scalar;
use super::sin_cos_all;
use crate::SplitMix64;

/// The distance of `a` from `b` in units in the last place (0 for two NaNs).
pub(super) fn ulps64(a: f64, b: f64) -> u64 {
    let key = |x: f64| {
        let b = x.to_bits() as i64;
        if b < 0 {
            i64::MIN - b
        } else {
            b
        }
    };
    match (a.is_nan(), b.is_nan()) {
        (true, true) => 0,
        (false, false) => key(a).abs_diff(key(b)),
        _ => u64::MAX,
    }
}

pub(super) fn ulps32(a: f32, b: f32) -> u64 {
    let key = |x: f32| {
        let b = i64::from(x.to_bits() as i32);
        if b < 0 {
            i64::from(i32::MIN) - b
        } else {
            b
        }
    };
    match (a.is_nan(), b.is_nan()) {
        (true, true) => 0,
        (false, false) => key(a).abs_diff(key(b)),
        _ => u64::MAX,
    }
}

/// The largest distance (ulps) of the sin and cos of `xs`, 8 at a time, from
/// `reference`'s.
fn worst<F: nalgebra::RealField + Copy + Default>(
    xs: &[F],
    reference: impl Fn(F) -> (F, F),
    ulps: fn(F, F) -> u64,
) -> u64 {
    xs.chunks(8)
        .map(|xs| {
            let mut a = [F::default(); 8];
            a[..xs.len()].copy_from_slice(xs);
            let (s, c) = sin_cos_all(a);
            (0..8).map(|i| ulps(s[i], reference(a[i]).0).max(ulps(c[i], reference(a[i]).1))).max().unwrap_or(0)
        })
        .max()
        .unwrap_or(0)
}

/// Against std's sin and cos.
fn worst64(xs: &[f64]) -> u64 {
    worst(xs, f64::sin_cos, ulps64)
}

/// Against the f64 sin and cos rounded to f32.
fn worst32(xs: &[f32]) -> u64 {
    worst(xs, |x| (f64::from(x).sin() as f32, f64::from(x).cos() as f32), ulps32)
}

fn uniform(n: usize, lo: f64, hi: f64, seed: u64) -> Vec<f64> {
    let mut rng = SplitMix64::new(seed);
    (0..n).map(|_| rng.uniform(lo, hi)).collect()
}

/// The doubles next to k π/2 (rounded) for each k, ±4 ulps around it, and their negatives.
fn near_multiples(ks: impl Iterator<Item = u64>) -> Vec<f64> {
    ks.flat_map(|k| {
        let m = (k as f64 * core::f64::consts::FRAC_PI_2).to_bits();
        (m - 4..=m + 4).flat_map(|b| [f64::from_bits(b), -f64::from_bits(b)])
    })
    .collect()
}

#[test]
fn f64_is_within_one_ulp_of_libm_in_the_joint_range() {
    let xs = uniform(200_000, -2.0 * core::f64::consts::TAU, 2.0 * core::f64::consts::TAU, 1);
    assert!(worst64(&xs) <= 1, "{}", worst64(&xs));
    // And so within 1.2e-16 absolute: one ulp of a value below 1 is at most 2^-53.
    let x = [0.3, -1.2, 2.9, -3.1, 6.2, -6.27, 4.7, core::f64::consts::FRAC_PI_2];
    let (s, c) = sin_cos_all(x);
    for (i, x) in x.into_iter().enumerate() {
        assert!((s[i] - x.sin()).abs() <= 1.2e-16 && (c[i] - x.cos()).abs() <= 1.2e-16, "{x}");
    }
}

#[test]
fn f64_is_within_one_ulp_of_libm_for_large_angles() {
    for (lo, hi, seed) in [(-1e3, 1e3, 2), (-1.6e6, 1.6e6, 3), (-1e300, 1e300, 4)] {
        let xs = uniform(100_000, lo, hi, seed);
        assert!(worst64(&xs) <= 1, "[{lo}, {hi}]: {}", worst64(&xs));
    }
    let mut rng = SplitMix64::new(5);
    let any: Vec<f64> = (0..100_000).map(|_| f64::from_bits(rng.next_u64())).filter(|x| x.is_finite()).collect();
    assert!(worst64(&any) <= 1, "{}", worst64(&any));
}

#[test]
fn f64_is_within_one_ulp_of_libm_next_to_multiples_of_half_pi() {
    let ks = (1..1 << 16).chain((1..2_000).map(|k| k * 997)).chain([1 << 19, 954_929, 954_930, 1 << 20, 1 << 30]);
    let xs = near_multiples(ks);
    assert!(worst64(&xs) <= 1, "{}", worst64(&xs));
}

#[test]
fn f64_special_values_are_those_of_libm() {
    let xs =
        [0.0, -0.0, f64::MIN_POSITIVE, -f64::MIN_POSITIVE, 5e-324, -5e-324, 1e-310, 1.5e6, -1.5e6, f64::MAX, f64::MIN];
    assert_eq!(worst64(&xs), 0);
    let (s, c) = sin_cos_all([0.0_f64, -0.0, 1e-310, -1e-310]);
    assert_eq!(
        s.map(f64::to_bits),
        [0.0_f64, -0.0, 1e-310, -1e-310].map(f64::to_bits),
        "sin of ±0 and subnormals is x"
    );
    assert_eq!(c, [1.0; 4]);
    let (s, c) = sin_cos_all([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1.0]);
    assert!(s[..3].iter().chain(&c[..3]).all(|v| v.is_nan()));
    assert_eq!((s[3], c[3]), (1.0_f64.sin(), 1.0_f64.cos()));
}

#[test]
fn every_length_gives_every_lane() {
    let xs = uniform(13, -4.0, 4.0, 6);
    let mut a = [0.0; 13];
    a.copy_from_slice(&xs);
    let (s, c) = sin_cos_all(a);
    assert!((0..13).all(|i| ulps64(s[i], a[i].sin()) <= 1 && ulps64(c[i], a[i].cos()) <= 1));
    let (s1, c1) = sin_cos_all([a[0]]);
    assert_eq!((s1[0], c1[0]), (s[0], c[0]));
    assert_eq!(sin_cos_all::<f64, 0>([]), ([], []));
}

#[test]
fn the_scalar_path_is_each_angles_own_sin_cos() {
    let (s, c) = scalar([0.25_f64, -7.0, 1e10]);
    assert_eq!(
        (s, c),
        ([0.25_f64.sin(), (-7.0_f64).sin(), 1e10_f64.sin()], [0.25_f64.cos(), (-7.0_f64).cos(), 1e10_f64.cos()])
    );
}

#[test]
fn f32_is_within_one_ulp_in_the_fast_range() {
    let xs: Vec<f32> = uniform(200_000, -256.0, 256.0, 7).into_iter().map(|x| x as f32).collect();
    assert!(worst32(&xs) <= 1, "{}", worst32(&xs));
    // Every f32 in [π/4, 8]: near every multiple of π/2 there.
    let all: Vec<f32> = (f32::to_bits(0.785)..f32::to_bits(8.0)).step_by(3).map(f32::from_bits).collect();
    assert!(worst32(&all) <= 1, "{}", worst32(&all));
}

#[test]
fn f32_is_within_one_ulp_beyond_the_fast_range() {
    let mut rng = SplitMix64::new(8);
    let any: Vec<f32> = (0..200_000).map(|_| f32::from_bits(rng.next_u64() as u32)).filter(|x| x.is_finite()).collect();
    assert!(worst32(&any) <= 1, "{}", worst32(&any));
    let big: Vec<f32> = uniform(100_000, -1e6, 1e6, 9).into_iter().map(|x| x as f32).collect();
    assert!(worst32(&big) <= 1, "{}", worst32(&big));
    // The f32 closest to a multiple of π/2 (16367173 · 2^72, Muller's worst case), and
    // the neighbours of every multiple in the fast range and of two beyond.
    let mut hard = vec![16_367_173.0 * 2f32.powi(72), -16_367_173.0 * 2f32.powi(72), f32::MAX, f32::MIN, 256.0, -256.0];
    for k in (1..=170).chain([1000, 10_680_707]) {
        let m = (f64::from(k) * core::f64::consts::FRAC_PI_2) as f32;
        hard.extend((m.to_bits() - 3..=m.to_bits() + 3).map(f32::from_bits));
    }
    assert!(worst32(&hard) <= 1, "{}", worst32(&hard));
}

#[test]
fn f32_special_values_are_those_of_libm() {
    let (s, c) = sin_cos_all([0.0_f32, -0.0, 1e-40, -f32::MIN_POSITIVE, f32::NAN, f32::INFINITY, f32::NEG_INFINITY]);
    assert_eq!(
        s[..4].iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        [0.0_f32, -0.0, 1e-40, -f32::MIN_POSITIVE].map(f32::to_bits)
    );
    assert_eq!(c[..4], [1.0; 4]);
    assert!(s[4..].iter().chain(&c[4..]).all(|v| v.is_nan()));
}
