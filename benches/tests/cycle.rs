//! The cycle every benchmark runs over (benches/support/cycle.rs): configurations within
//! the joint limits, spread over them, the same for the same seed.

#[allow(dead_code)] // `bench_cycled`: for the benches
#[path = "../support/cycle.rs"]
mod cycle;

use cycle::{configurations, uniform_vectors, CYCLE, SEED};
use denavit::DhTable;

fn table(name: &str) -> DhTable {
    let path = format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    DhTable::from_path(&path).unwrap()
}

#[test]
fn the_cycle_is_within_the_limits_and_spread_uniformly_over_them() {
    let puma = table("puma560");
    let qs = configurations::<6>(&puma, CYCLE, SEED);
    assert_eq!(qs.len(), CYCLE);
    for (i, joint) in puma.joints.iter().enumerate() {
        let [lo, hi] = joint.limits.unwrap();
        assert!(qs.iter().all(|q| (lo..hi).contains(&q[i])), "joint {}", i + 1);
        // Uniform on [lo, hi): the mean is (lo + hi)/2 with standard deviation
        // (hi − lo)/√(12·1024) ≈ 0.009 (hi − lo); 5 of them allowed.
        let mean = qs.iter().map(|q| q[i]).sum::<f64>() / CYCLE as f64;
        assert!((mean - 0.5 * (lo + hi)).abs() < 0.045 * (hi - lo), "joint {}: mean {mean}", i + 1);
    }
}

#[test]
fn joints_without_limits_span_plus_minus_pi_and_a_seed_gives_one_cycle() {
    // The SCARA has limits; its table without them is drawn from [−π, π] and [−1, 1] m.
    let mut scara = table("scara");
    for j in &mut scara.joints {
        j.limits = None;
    }
    let qs = configurations::<4>(&scara, CYCLE, SEED);
    let widest = |i: usize| qs.iter().fold(0.0, |m: f64, q| m.max(q[i].abs()));
    assert!(widest(0) > 3.0 && widest(0) <= std::f64::consts::PI, "revolute: {}", widest(0));
    assert!(widest(2) > 0.95 && widest(2) <= 1.0, "prismatic: {}", widest(2));
    assert_eq!(qs, configurations::<4>(&scara, CYCLE, SEED));
    assert_ne!(qs, configurations::<4>(&scara, CYCLE, SEED + 1));
}

#[test]
fn uniform_vectors_are_within_their_bounds() {
    let v = uniform_vectors::<3>(CYCLE, SEED, -5.0, 5.0);
    assert!(v.iter().flatten().all(|x| (-5.0..5.0).contains(x)));
    assert!(v.iter().flatten().fold(0.0, |m: f64, x| m.max(x.abs())) > 4.9);
}
