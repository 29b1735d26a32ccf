//! The offset power law y = c x^n + b: recovery, an independent brute-force reference,
//! coverage.

use crate::common::{SplitMix64, coverage_band, geomspace, proptest_config, rel};
use proptest::prelude::*;
use wheelrail_fitting::{
    BRENT, OffsetPowerLawSettings, ResidualSpace, Termination, fit_offset_power_law,
};

const RECOVERY: f64 = 1e-9;

/// Noise-free data for the property: the power term's magnitude at the smallest x is
/// 10^p_exp with sign `sign_c`, and b = b_rel · (range of c x^n over the data).
fn exact(
    n: f64,
    p_exp: f64,
    sign_c: f64,
    b_rel: f64,
    s: f64,
    d: f64,
    points: usize,
) -> (Vec<f64>, Vec<f64>, f64, f64) {
    let x = geomspace(10f64.powf(s), 10f64.powf(s + d), points);
    let c = sign_c * 10f64.powf(p_exp) / x[0].powf(n);
    let power: Vec<f64> = x.iter().map(|x| c * x.powf(n)).collect();
    let (lo, hi) = power
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(*p), hi.max(*p))
        });
    let b = b_rel * (hi - lo);
    let y = power.iter().map(|p| p + b).collect();
    (x, y, c, b)
}

proptest! {
    #![proptest_config(proptest_config(64))]

    /// n in [−2, −0.1] ∪ [0.1, 2]; c of either sign and of magnitude 10^-26 … 10^36 (the power
    /// term 10^-10 … 10^10 at scales 1e-8 … 1e3); b of either sign with |b| from 0.3 to 3 times
    /// the range of c x^n; x spanning 1 to 3 decades.
    ///
    /// The band |n| < 0.1 is excluded because there c x^n and b are not separable at this
    /// accuracy: c x^n + b = (c + b) + c n ln x + c n² (ln x)²/2 + …, so to first order in n only
    /// c + b and c n are identified, and c, b separate through the second-order term alone.
    /// The recovery error of b then grows like 1/n² (measured over one decade of x: 8e-12 at
    /// |n| = 0.1, 3e-10 at 0.02, 2.5e-9 at 0.01, 3e-8 at 0.001); |n| ≥ 0.1 keeps it two orders
    /// below the 1e-9 criterion.
    ///
    /// Data whose y come within 5 % of max|y| of zero are skipped: relative residuals need y ≠ 0,
    /// and near a zero of c x^n + b the double-precision data carry a relative generation error
    /// ε |b| / |y| that has nothing to do with the fit.
    #[test]
    fn recovers_exact_offset_power_laws(
        n_abs in 0.1f64..2.0,
        n_negative in any::<bool>(),
        p_exp in -10.0f64..10.0,
        c_negative in any::<bool>(),
        b_abs in 0.3f64..3.0,
        b_negative in any::<bool>(),
        s in -8.0f64..0.0,
        d_frac in 0.0f64..1.0,
        points in 8usize..40,
    ) {
        let n = if n_negative { -n_abs } else { n_abs };
        let sign_c = if c_negative { -1.0 } else { 1.0 };
        let b_rel = if b_negative { -b_abs } else { b_abs };
        let d = 1.0 + 2.0 * d_frac;
        let (x, y, c, b) = exact(n, p_exp, sign_c, b_rel, s, d, points);
        let y_max = y.iter().fold(0.0f64, |m, y| m.max(y.abs()));
        let same_sign = y.iter().all(|v| v.signum() == y[0].signum());
        prop_assume!(same_sign && y.iter().all(|v| v.abs() >= 0.05 * y_max));

        let fit = fit_offset_power_law(&x, &y, &OffsetPowerLawSettings::default()).unwrap();
        prop_assert!(rel(fit.n.value, n) < RECOVERY, "n {} vs {n}", fit.n.value);
        prop_assert!(rel(fit.c.value, c) < RECOVERY, "c {} vs {c}", fit.c.value);
        prop_assert!(rel(fit.b.value, b) < RECOVERY, "b {} vs {b}", fit.b.value);
        prop_assert!(fit.quality.max_relative_error < RECOVERY);
        prop_assert_eq!(fit.quality.dof, points - 3);
        prop_assert_eq!(fit.diagnostics.solver.solver, BRENT);
        prop_assert_eq!(fit.diagnostics.solver.termination, Termination::BracketTolerance);
        let (lo, hi) = (fit.diagnostics.bracket_low, fit.diagnostics.bracket_high);
        prop_assert!(lo <= fit.n.value && fit.n.value <= hi);
    }
}

/// Independent reference on noisy data: a dense grid over n with each inner problem solved by
/// the closed-form 2×2 weighted normal equations (Cramer's rule), written here without the
/// crate. The crate's optimum must be at least as good as every grid point and lie within one
/// grid step of the best one.
#[test]
fn matches_brute_force_profile_on_noisy_data() {
    let mut rng = SplitMix64::new(11);
    let x = geomspace(1e-8, 5e-7, 40);
    let (c, n, b) = (3e3f64, -0.6, -4e6);
    let y: Vec<f64> = x
        .iter()
        .map(|x| (c * x.powf(n) + b) * (1.0 + 0.01 * rng.normal()))
        .collect();
    let profile = |n: f64| -> (f64, f64, f64) {
        // Minimise Σ ((c xⁿ + b − y)/y)²: normal equations in (c, b) with weights 1/y².
        let (mut spp, mut sp, mut s1, mut spy, mut sy) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (x, y) in x.iter().zip(&y) {
            let w = 1.0 / (y * y);
            let p = (x / 1e-7).powf(n); // scaled for the 2×2 solve
            spp += w * p * p;
            sp += w * p;
            s1 += w;
            spy += w * p * y;
            sy += w * y;
        }
        let det = spp * s1 - sp * sp;
        let cs = (spy * s1 - sp * sy) / det;
        let bb = (spp * sy - sp * spy) / det;
        let cost = x
            .iter()
            .zip(&y)
            .map(|(x, y)| ((cs * (x / 1e-7).powf(n) + bb - y) / y).powi(2))
            .sum();
        (cost, cs * 1e-7f64.powf(-n), bb)
    };
    let step = 1e-4;
    let (mut best_n, mut best) = (0.0, (f64::INFINITY, 0.0, 0.0));
    let mut m = -3.0;
    while m <= 3.0 {
        let p = profile(m);
        if p.0 < best.0 {
            best = p;
            best_n = m;
        }
        m += step;
    }
    let fit = fit_offset_power_law(&x, &y, &OffsetPowerLawSettings::default()).unwrap();
    let cost = fit.diagnostics.solver.final_cost;
    assert!(cost <= best.0 * (1.0 + 1e-12), "{cost} vs grid {}", best.0);
    assert!(
        (fit.n.value - best_n).abs() <= step,
        "{} vs {best_n}",
        fit.n.value
    );
    assert!(rel(fit.c.value, best.1) < 1e-2 && rel(fit.b.value, best.2) < 1e-2);
    assert_eq!(fit.quality.residual_space, ResidualSpace::Relative);
    // The independent profile evaluated at the crate's n reproduces the crate's parameters.
    let at = profile(fit.n.value);
    assert!(rel(at.0, cost) < 1e-9);
    assert!(rel(at.1, fit.c.value) < 1e-8);
    assert!(rel(at.2, fit.b.value) < 1e-8);
}

/// Coverage under multiplicative Gaussian noise y = (c xⁿ + b)(1 + σ ε), σ = 1e-3: the
/// intervals from the linearised covariance are first-order, and at this noise level close to
/// nominal. N = 12 (9 degrees of freedom). 600 replications: band
/// 0.95 ± 4 sqrt(0.95·0.05/600) = [0.9144, 0.9856].
#[test]
fn intervals_have_nominal_coverage() {
    let reps = 600;
    let (c, n, b) = (1e3f64, -0.5, -1e6);
    let x = geomspace(1e-8, 5e-7, 12);
    let mut rng = SplitMix64::new(0x5eed_0003);
    let (mut hit_c, mut hit_n, mut hit_b) = (0, 0, 0);
    for _ in 0..reps {
        let y: Vec<f64> = x
            .iter()
            .map(|x| (c * x.powf(n) + b) * (1.0 + 1e-3 * rng.normal()))
            .collect();
        let fit = fit_offset_power_law(&x, &y, &OffsetPowerLawSettings::default()).unwrap();
        hit_c += usize::from(fit.c.contains(c));
        hit_n += usize::from(fit.n.contains(n));
        hit_b += usize::from(fit.b.contains(b));
    }
    let (lo, hi) = coverage_band(reps);
    for (name, hits) in [("c", hit_c), ("n", hit_n), ("b", hit_b)] {
        let rate = hits as f64 / reps as f64;
        assert!(
            lo <= rate && rate <= hi,
            "{name}: coverage {rate} outside [{lo}, {hi}]"
        );
    }
}

/// Negative data are allowed (relative residuals only need y ≠ 0): negating y negates c and b.
#[test]
fn negative_data_negate_c_and_b() {
    let x = geomspace(1e-3, 1e-1, 15);
    let y: Vec<f64> = x.iter().map(|x| 2.0 * x.powf(-0.7) + 5.0).collect();
    let neg: Vec<f64> = y.iter().map(|v| -v).collect();
    let a = fit_offset_power_law(&x, &y, &OffsetPowerLawSettings::default()).unwrap();
    let m = fit_offset_power_law(&x, &neg, &OffsetPowerLawSettings::default()).unwrap();
    assert!(rel(a.c.value, 2.0) < RECOVERY && rel(m.c.value, -2.0) < RECOVERY);
    assert!(rel(a.b.value, 5.0) < RECOVERY && rel(m.b.value, -5.0) < RECOVERY);
    assert!(rel(m.n.value, -0.7) < RECOVERY);
    assert!(rel(m.predict(0.05), -(2.0 * 0.05f64.powf(-0.7) + 5.0)) < 1e-12);
}

/// Exponents outside the default [−3, 3] are reachable by widening the interval; inside the
/// default they are reported as a bound minimum (see the errors tests).
#[test]
fn wide_interval_recovers_steep_exponent() {
    let x = geomspace(0.5, 5.0, 20);
    let y: Vec<f64> = x.iter().map(|x| 3.0 * x.powf(-4.0) + 1.0).collect();
    let settings = OffsetPowerLawSettings {
        n_min: -6.0,
        ..Default::default()
    };
    let fit = fit_offset_power_law(&x, &y, &settings).unwrap();
    assert!(rel(fit.n.value, -4.0) < RECOVERY);
    assert!(rel(fit.c.value, 3.0) < RECOVERY);
    assert!(rel(fit.b.value, 1.0) < RECOVERY);
}

#[test]
fn serialises_with_fixed_field_order() {
    let x = geomspace(1e-3, 1e-1, 8);
    let y: Vec<f64> = x.iter().map(|x| 2.0 * x.powf(-0.7) + 5.0).collect();
    let fit = fit_offset_power_law(&x, &y, &OffsetPowerLawSettings::default()).unwrap();
    let json = serde_json::to_string(&fit).unwrap();
    let keys = [
        "\"c\"",
        "\"n\"",
        "\"b\"",
        "\"x_ref\"",
        "\"c_ref\"",
        "\"quality\"",
        "\"diagnostics\"",
        "\"scan_points\"",
        "\"scan_best_n\"",
        "\"bracket_low\"",
        "\"bracket_high\"",
        "\"solver\"",
    ];
    let positions: Vec<usize> = keys.iter().map(|k| json.find(k).unwrap()).collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "{json}");
    assert!(json.contains("\"residual_space\":\"relative\""));
}
