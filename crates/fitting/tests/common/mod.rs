//! Test helpers: a seeded generator (splitmix64 + Box–Muller), the binomial coverage band and the
//! property-test settings.

use proptest::test_runner::{Config as ProptestConfig, FileFailurePersistence};

/// Property-test settings with `cases` cases whose failures persist beside the test's source file,
/// in `tests/<file>.proptest-regressions` (with `tests/main.rs` present, proptest's default would
/// look under `proptest-regressions/` instead).
pub fn proptest_config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..ProptestConfig::with_cases(cases)
    }
}

/// splitmix64 (Steele, Lea & Flood 2014; the reference constants of Vigna's public-domain code).
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform on the open interval (0, 1).
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal by Box–Muller (one variate per pair of uniforms; simple, not fast).
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

/// The 4-sigma binomial band for the coverage of `reps` independent 95 % intervals:
/// `0.95 ± 4 sqrt(0.95 · 0.05 / reps)`.
pub fn coverage_band(reps: usize) -> (f64, f64) {
    let sd = (0.95 * 0.05 / reps as f64).sqrt();
    (0.95 - 4.0 * sd, 0.95 + 4.0 * sd)
}

/// `n` points geometrically spaced from `lo` to `hi`, both included.
pub fn geomspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let (a, b) = (lo.ln(), hi.ln());
    (0..n)
        .map(|i| (a + (b - a) * i as f64 / (n - 1) as f64).exp())
        .collect()
}

/// |got − want| / |want|.
pub fn rel(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}
