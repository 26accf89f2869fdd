//! [`atan2_all`] against libm (std's `atan2`): random pairs of every ratio and sign,
//! pairs next to the reduction's boundaries (ratios 7/16, 11/16, 1) and on the axes,
//! special values, every lane; [`atan2_or_zero_all`]'s free angles.

use super::tests::{ulps32, ulps64};
use super::{atan2_all, atan2_or_zero_all};
use crate::SplitMix64;

/// The largest distance (ulps) of `atan2_all` of the pairs, 8 at a time, from `reference`.
fn worst<F: nalgebra::RealField + Copy + Default>(pairs: &[(F, F)], reference: impl Fn(F, F) -> F, ulps: fn(F, F) -> u64) -> u64 {
    pairs
        .chunks(8)
        .map(|chunk| {
            let (mut y, mut x) = ([F::default(); 8], [F::one(); 8]);
            for (i, &(a, b)) in chunk.iter().enumerate() {
                (y[i], x[i]) = (a, b);
            }
            let t = atan2_all(y, x);
            (0..8).map(|i| ulps(t[i], reference(y[i], x[i]))).max().unwrap_or(0)
        })
        .max()
        .unwrap_or(0)
}

fn worst64(pairs: &[(f64, f64)]) -> u64 {
    worst(pairs, f64::atan2, ulps64)
}

/// Against the f64 atan2 rounded to f32.
fn worst32(pairs: &[(f32, f32)]) -> u64 {
    worst(pairs, |y, x| f64::from(y).atan2(f64::from(x)) as f32, ulps32)
}

/// Random pairs: signs and magnitudes 10^±`decades`, and uniform in [−1, 1]².
fn random(n: usize, decades: f64, seed: u64) -> Vec<(f64, f64)> {
    let mut rng = SplitMix64::new(seed);
    let magnitude = |rng: &mut SplitMix64| rng.uniform(-1.0, 1.0).signum() * 10f64.powf(rng.uniform(-decades, decades));
    (0..n)
        .map(|k| if k % 2 == 0 { (magnitude(&mut rng), magnitude(&mut rng)) } else { (rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)) })
        .collect()
}

/// (t, 1) and its sign variants for t within ±`ulps` of each boundary of the reduction.
fn near_boundaries(ulps: u64) -> Vec<(f64, f64)> {
    [0.4375f64, 0.6875, 1.0]
        .into_iter()
        .flat_map(|t| (t.to_bits() - ulps..=t.to_bits() + ulps).map(f64::from_bits))
        .flat_map(|t| [(t, 1.0), (-t, 1.0), (t, -1.0), (-t, -1.0), (1.0, t), (1.0, -t), (-1.0, t), (-1.0, -t)])
        .collect()
}

#[test]
fn f64_is_within_two_ulps_of_libm() {
    let pairs = random(400_000, 3.0, 11);
    assert!(worst64(&pairs) <= 2, "{}", worst64(&pairs));
    let wide = random(100_000, 300.0, 12);
    assert!(worst64(&wide) <= 2, "{}", worst64(&wide));
    assert!(worst64(&near_boundaries(2000)) <= 2, "{}", worst64(&near_boundaries(2000)));
    // And within 3e-16 absolute on the joint range's angles.
    let t = atan2_all([0.3, -1.2, 1e-9, 2.0], [0.7, -0.1, -1.0, 1e-12]);
    for (i, (y, x)) in [(0.3f64, 0.7), (-1.2, -0.1), (1e-9, -1.0), (2.0, 1e-12)].into_iter().enumerate() {
        assert!((t[i] - y.atan2(x)).abs() <= 3e-16, "atan2({y}, {x})");
    }
}

#[test]
fn f32_is_within_two_ulps_in_f32() {
    let pairs: Vec<(f32, f32)> = random(400_000, 3.0, 13).into_iter().map(|(y, x)| (y as f32, x as f32)).collect();
    assert!(worst32(&pairs) <= 2, "{}", worst32(&pairs));
    let edges: Vec<(f32, f32)> = near_boundaries(0).into_iter().map(|(y, x)| (y as f32, x as f32)).collect();
    let mut hard = edges;
    for t in [0.4375f32, 0.6875, 1.0] {
        hard.extend((t.to_bits() - 300..=t.to_bits() + 300).map(|b| (f32::from_bits(b), 1.0)));
    }
    assert!(worst32(&hard) <= 2, "{}", worst32(&hard));
}

#[test]
fn axes_zeros_and_special_values_are_those_of_libm() {
    let v = [0.0, -0.0, 1.0, -1.0, 1e-310, -1e-310, f64::MAX, f64::INFINITY, f64::NEG_INFINITY, f64::NAN];
    let pairs: Vec<(f64, f64)> = v.iter().flat_map(|&y| v.iter().map(move |&x| (y, x))).collect();
    for chunk in pairs.chunks(4) {
        let (mut y, mut x) = ([0.0; 4], [1.0; 4]);
        for (i, &(a, b)) in chunk.iter().enumerate() {
            (y[i], x[i]) = (a, b);
        }
        let t = atan2_all(y, x);
        for i in 0..4 {
            let want = y[i].atan2(x[i]);
            assert!(t[i].to_bits() == want.to_bits() || (t[i].is_nan() && want.is_nan()) || ulps64(t[i], want) <= 1, "atan2({}, {}) = {} not {want}", y[i], x[i], t[i]);
        }
    }
    let t = atan2_all([0.0_f32, -0.0, 1.0, f32::NAN], [-1.0, 1.0, 0.0, 1.0]);
    assert_eq!(t[..3].iter().map(|v| v.to_bits()).collect::<Vec<_>>(), [core::f32::consts::PI, -0.0, core::f32::consts::FRAC_PI_2].map(f32::to_bits));
    assert!(t[3].is_nan());
}

#[test]
fn every_length_and_the_free_angle() {
    let pairs = random(13, 2.0, 14);
    let (y, x): (Vec<f64>, Vec<f64>) = pairs.iter().copied().unzip();
    let t: [f64; 13] = atan2_all(y.clone().try_into().unwrap(), x.clone().try_into().unwrap());
    assert!((0..13).all(|i| ulps64(t[i], y[i].atan2(x[i])) <= 2));
    assert_eq!(atan2_all::<f64, 0>([], []), []);
    let t = atan2_or_zero_all([[1.0_f64, 1.0, 1.0, 1.0], [0.0, 0.0, -1.0, 1.0], [1.0, -1.0, 1.0, 0.0], [-2.0, 0.5, 2.0, 3.0]]);
    assert_eq!(t[..3], [core::f64::consts::FRAC_PI_4, 0.0, 0.0]);
    assert!(ulps64(t[3], (-2.0_f64).atan2(0.5)) <= 2);
}
