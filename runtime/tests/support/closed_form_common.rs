//! What the runtime's closed-form IK tests share (`#[path]`-included by each): the
//! number of random poses and the fixed-seed proptest configuration.
#![allow(dead_code, unreachable_pub)]

use proptest::prelude::ProptestConfig;
use proptest::test_runner::RngSeed;

/// Random poses per robot: 2000, or `DENAVIT_IK_SAMPLES` (the proof asks for
/// 10 000: `DENAVIT_IK_SAMPLES=10000 cargo test --release --test closed_form`).
pub fn samples() -> usize {
    std::env::var("DENAVIT_IK_SAMPLES").ok().and_then(|s| s.parse().ok()).unwrap_or(2000)
}

/// `cases` random tables (or `PROPTEST_CASES`, for a longer run) from the fixed `seed`,
/// so that a CI run is reproducible.
pub fn fixed(cases: u32, seed: u64) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(cases);
    ProptestConfig { cases, rng_seed: RngSeed::Fixed(seed), ..ProptestConfig::default() }
}
