//! An independent quadrature for the tests: tanh-sinh (double exponential) on finite pieces,
//! with a rational map for the infinite tail. It shares nothing with the crate's own
//! Gauss–Legendre construction of the tail-integral tables. And the property-test settings.

use std::f64::consts::FRAC_PI_2;

use proptest::test_runner::{Config as ProptestConfig, FileFailurePersistence};

/// Property-test settings with `cases` cases whose failures persist beside the test's source file,
/// in the committed `tests/<file>.proptest-regressions` (with `tests/main.rs` present, proptest's
/// default would look under `proptest-regressions/` instead).
pub fn proptest_config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..ProptestConfig::with_cases(cases)
    }
}

/// ∫_a^b f by tanh-sinh, refining the step until two levels agree to `tol` (relative).
pub fn tanh_sinh(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    let half = 0.5 * (b - a);
    let mut h = 1.0;
    let mut prev = f64::NAN;
    for _level in 0..12 {
        let mut sum = 0.0;
        let mut k = 0i64;
        loop {
            let u = k as f64 * h;
            let q = FRAC_PI_2 * u.sinh();
            let cq = q.cosh();
            let w = FRAC_PI_2 * u.cosh() / (cq * cq);
            // distance of the node from the nearer endpoint, without cancellation
            let d = (b - a) / (1.0 + (2.0 * q).exp());
            if w < 1e-300 || d <= 0.0 {
                break;
            }
            let right = f(b - d);
            let term = if k == 0 { right } else { right + f(a + d) };
            sum += w * term;
            if k > 0 && w * term.abs() < 1e-20 * sum.abs() {
                break;
            }
            k += 1;
        }
        let value = half * h * sum;
        if (value - prev).abs() <= tol * value.abs() {
            return value;
        }
        prev = value;
        h *= 0.5;
    }
    prev
}

/// ∫_c^∞ f by the map v = c + s/(1 − s), s ∈ (0, 1).
pub fn to_infinity(f: &dyn Fn(f64) -> f64, c: f64, tol: f64) -> f64 {
    let g = |s: f64| {
        let one_minus = 1.0 - s;
        if one_minus <= 0.0 {
            return 0.0;
        }
        let v = c + s / one_minus;
        f(v) / (one_minus * one_minus)
    };
    tanh_sinh(&g, 0.0, 1.0, tol)
}

/// F_ν(t) = ∫_0^∞ v^ν φ(t + v) dv, split at the peak of the integrand.
pub fn tail_integral_reference(nu: f64, t: f64) -> f64 {
    let phi = |s: f64| (-0.5 * s * s).exp() / (2.0 * std::f64::consts::PI).sqrt();
    let f = move |v: f64| v.powf(nu) * phi(t + v);
    let peak = (-t).max(0.0);
    let mut total = 0.0;
    let mut a = 0.0;
    for b in [0.5 * peak, peak, peak + 1.0, peak + 3.0] {
        if b > a {
            total += tanh_sinh(&f, a, b, 1e-15);
            a = b;
        }
    }
    if t > 0.0 {
        // φ(t + v) decays on the scale 1/t: put a break there
        let b = a + 4.0 / t.max(1.0);
        total += tanh_sinh(&f, a, b, 1e-15);
        a = b;
    }
    total + to_infinity(&f, a, 1e-15)
}
