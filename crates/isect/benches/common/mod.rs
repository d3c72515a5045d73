//! Shared by the criterion benches: workloads at a predetermined hit rate (RTR4 §22.5: time on
//! your data, with hit rates chosen in advance) and a plain ns/test table measured in process
//! CPU time (the machine is shared, so wall time is noise).
#![allow(dead_code)]

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use std::hint::black_box;

/// The hit rates every family is timed at.
pub const HIT_RATES: [f64; 3] = [0.1, 0.5, 0.9];

/// Number of cases in a workload: small enough to stay in L1/L2 cache.
pub const N_CASES: usize = 1024;

/// Number of cases in the "unlearned" workloads: far more than a branch predictor can
/// memorize (with `N_CASES` it learns every outcome of the repeated pass, which flatters
/// branchy code), while the cases (under 100 bytes each) still fit in L2 cache.
pub const N_CASES_LARGE: usize = 1 << 14;

/// A deterministic RNG for workloads.
pub fn rng(seed: u64) -> rand_pcg::Pcg64 {
    rand_pcg::Pcg64::seed_from_u64(seed)
}

/// Draws cases from `gen` until there are `round(n·rate)` for which `is_hit` is true and the
/// rest for which it is false, then shuffles them. `is_hit` should be the exact or default
/// method, so every sibling sees the same mix.
pub fn mix_by_rate<T, R: Rng>(
    rng: &mut R,
    n: usize,
    rate: f64,
    mut gen: impl FnMut(&mut R) -> T,
    is_hit: impl Fn(&T) -> bool,
) -> Vec<T> {
    let want_hits = (n as f64 * rate).round() as usize;
    let (mut hits, mut misses) = (Vec::new(), Vec::new());
    let mut tries = 0usize;
    while (hits.len() < want_hits || misses.len() < n - want_hits) && tries < 1_000_000_000 {
        tries += 1;
        let c = gen(rng);
        if is_hit(&c) {
            if hits.len() < want_hits {
                hits.push(c);
            }
        } else if misses.len() < n - want_hits {
            misses.push(c);
        }
    }
    assert!(
        hits.len() == want_hits && misses.len() == n - want_hits,
        "generator cannot reach hit rate {rate}"
    );
    hits.extend(misses);
    hits.shuffle(rng);
    hits
}

/// Times `pass` (which runs `tests_per_pass` tests and returns something to keep alive) in
/// process CPU time for about `budget` CPU seconds, and prints one table row.
pub fn report<T>(
    family: &str,
    method: &str,
    rate: f64,
    tests_per_pass: usize,
    mut pass: impl FnMut() -> T,
) -> f64 {
    let budget = std::time::Duration::from_millis(300);
    // Warm up.
    for _ in 0..3 {
        black_box(pass());
    }
    let start = cpu_time::ProcessTime::now();
    let mut passes = 0u64;
    while start.elapsed() < budget {
        for _ in 0..16 {
            black_box(pass());
        }
        passes += 16;
    }
    let ns = start.elapsed().as_nanos() as f64 / (passes as f64 * tests_per_pass as f64);
    println!(
        "TABLE {family:<22} {method:<28} hit {:>3.0}%  {ns:>8.2} ns/test",
        rate * 100.0
    );
    ns
}
