//! The power law y = k x^α: recovery, an independent closed-form reference, coverage.

use crate::common::{SplitMix64, coverage_band, geomspace, proptest_config, rel};
use proptest::prelude::*;
use wheelrail_fitting::{
    FitError, PowerLawMethod, PowerLawSettings, ResidualSpace, Termination, fit_power_law,
};

const RECOVERY: f64 = 1e-9;

fn refine() -> PowerLawSettings {
    PowerLawSettings {
        refine_linear: true,
        ..Default::default()
    }
}

/// Noise-free data y = k x^α on N geometric points from 10^s to 10^(s + d).
fn exact(ln_k: f64, alpha: f64, s: f64, d: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let x = geomspace(10f64.powf(s), 10f64.powf(s + d), n);
    let y = x.iter().map(|x| (ln_k + alpha * x.ln()).exp()).collect();
    (x, y)
}

proptest! {
    #![proptest_config(proptest_config(64))]

    /// k from 1e-10 to 1e35, α from 0.3 to 6, x spanning 1 to 3 decades at scales 1e-8 to 1e3.
    #[test]
    fn recovers_exact_power_laws(
        log10_k in -10.0f64..35.0,
        alpha in 0.3f64..6.0,
        s in -8.0f64..0.0,
        d_frac in 0.0f64..1.0,
        n in 5usize..40,
    ) {
        let d = 1.0 + 2.0 * d_frac; // 1 to 3 decades; the top end stays ≤ 1e3
        let ln_k = log10_k * std::f64::consts::LN_10;
        let k = ln_k.exp();
        let (x, y) = exact(ln_k, alpha, s, d, n);
        for settings in [PowerLawSettings::default(), refine()] {
            let fit = fit_power_law(&x, &y, &settings).unwrap();
            prop_assert!(rel(fit.k.value, k) < RECOVERY, "k {} vs {k}", fit.k.value);
            prop_assert!(rel(fit.alpha.value, alpha) < RECOVERY, "alpha {} vs {alpha}", fit.alpha.value);
            prop_assert!(fit.quality.max_relative_error < RECOVERY);
            prop_assert!(fit.quality.r_squared >= 1.0 - 1e-12);
            prop_assert!(fit.k.contains(fit.k.value) && fit.alpha.contains(fit.alpha.value));
            prop_assert_eq!(fit.quality.n_points, n);
            prop_assert_eq!(fit.quality.dof, n - 2);
        }
    }

    /// The fitted curve does not depend on the units of x and y: rescaling x by λ and y by μ
    /// leaves α unchanged and multiplies k by μ λ^(−α).
    #[test]
    fn scale_equivariance(
        lambda_exp in -5.0f64..5.0,
        mu_exp in -5.0f64..5.0,
        seed in 0u64..1000,
    ) {
        let mut rng = SplitMix64::new(seed);
        let x = geomspace(1e-8, 5e-7, 12);
        let y: Vec<f64> = x.iter().map(|x| 3e30 * x.powf(4.0) * (1.0 + 0.05 * rng.normal())).collect();
        let (lambda, mu) = (10f64.powf(lambda_exp), 10f64.powf(mu_exp));
        let xs: Vec<f64> = x.iter().map(|x| x * lambda).collect();
        let ys: Vec<f64> = y.iter().map(|y| y * mu).collect();
        let a = fit_power_law(&x, &y, &PowerLawSettings::default()).unwrap();
        let b = fit_power_law(&xs, &ys, &PowerLawSettings::default()).unwrap();
        prop_assert!((a.alpha.value - b.alpha.value).abs() < 1e-11);
        prop_assert!(rel(b.k.value, a.k.value * mu * lambda.powf(-a.alpha.value)) < 1e-9);
        prop_assert!(rel(b.alpha.std_error, a.alpha.std_error) < 1e-9);
        prop_assert!((a.quality.r_squared - b.quality.r_squared).abs() < 1e-12);
    }
}

/// A case shaped like the project's force–deflection data (deflections 1e-8 … 5e-7 m, forces
/// 1e4 … 4e5 N, a curve that is not exactly a power law). Reference: the textbook closed-form
/// OLS of ln y on ln x from raw (uncentred) sums, computed here independently of the crate.
#[test]
fn project_like_data_match_independent_closed_form_ols() {
    let x = geomspace(1e-8, 5e-7, 40);
    let slope = (40.0f64).ln() / (50.0f64).ln();
    let y: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(i, x)| 1e4 * (x / 1e-8).powf(slope) * (1.0 + 0.03 * (3.0 * i as f64).sin()))
        .collect();
    assert!(y.iter().all(|y| (0.9e4..4.3e5).contains(y)));

    // Independent reference.
    let n = x.len() as f64;
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let (sx, sy) = (lx.iter().sum::<f64>(), ly.iter().sum::<f64>());
    let sxx: f64 = lx.iter().map(|v| v * v).sum();
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| a * b).sum();
    let syy: f64 = ly.iter().map(|v| v * v).sum();
    let alpha = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    let ln_k = (sy - alpha * sx) / n;
    let ss_res: f64 = lx
        .iter()
        .zip(&ly)
        .map(|(a, b)| (ln_k + alpha * a - b).powi(2))
        .sum();
    let s2 = ss_res / (n - 2.0);
    let sxx_c = sxx - sx * sx / n;
    let se_alpha = (s2 / sxx_c).sqrt();
    let se_ln_k = (s2 * sxx / (n * sxx_c)).sqrt();
    let r2 = 1.0 - ss_res / (syy - sy * sy / n);
    let max_rel = lx
        .iter()
        .zip(&y)
        .map(|(a, y)| ((ln_k + alpha * a).exp() - y).abs() / y)
        .fold(0.0, f64::max);
    let t38 = 2.024_394_164; // t_{0.975, 38}, standard Student-t table

    let fit = fit_power_law(&x, &y, &PowerLawSettings::default()).unwrap();
    assert_eq!(fit.method, PowerLawMethod::LogLog);
    assert_eq!(fit.quality.residual_space, ResidualSpace::Log);
    assert_eq!(fit.diagnostics.termination, Termination::ClosedForm);
    assert!(rel(fit.alpha.value, alpha) < 1e-11);
    assert!(rel(fit.ln_k.value, ln_k) < 1e-11);
    assert!(rel(fit.k.value, ln_k.exp()) < 1e-10);
    assert!(rel(fit.alpha.std_error, se_alpha) < 1e-8);
    assert!(rel(fit.ln_k.std_error, se_ln_k) < 1e-8);
    assert!(rel(fit.k.ci95_low, (ln_k - t38 * se_ln_k).exp()) < 1e-8);
    assert!(rel(fit.k.ci95_high, (ln_k + t38 * se_ln_k).exp()) < 1e-8);
    assert!(rel(fit.alpha.ci95_high - fit.alpha.value, t38 * se_alpha) < 1e-8);
    assert!((fit.quality.r_squared - r2).abs() < 1e-12);
    assert!(rel(fit.quality.rms, (ss_res / n).sqrt()) < 1e-9);
    assert!(rel(fit.quality.max_relative_error, max_rel) < 1e-9);
    assert_eq!(fit.quality.residuals.len(), 40);
    assert!(rel(fit.x_ref, (sx / n).exp()) < 1e-13);
    for (xi, yi) in x.iter().zip(&y).take(3) {
        assert!(
            rel(fit.predict(*xi), (ln_k + alpha * xi.ln()).exp()) < 1e-10,
            "{yi}"
        );
    }
}

/// The linear refinement lands on a stationary point of Σ((ŷ − y)/y)², and improves that
/// objective over the log–log start.
#[test]
fn refinement_is_stationary_and_improves_relative_cost() {
    let mut rng = SplitMix64::new(7);
    let x = geomspace(1e-8, 5e-7, 30);
    let y: Vec<f64> = x
        .iter()
        .map(|x| 2e25 * x.powf(3.0) * (1.0 + 0.1 * rng.normal()).abs())
        .collect();
    let log = fit_power_law(&x, &y, &PowerLawSettings::default()).unwrap();
    let lin = fit_power_law(&x, &y, &refine()).unwrap();
    assert_eq!(lin.method, PowerLawMethod::LinearRelative);
    assert_eq!(lin.quality.residual_space, ResidualSpace::Relative);
    let cost = |ln_k: f64, alpha: f64| -> f64 {
        x.iter()
            .zip(&y)
            .map(|(x, y)| ((ln_k + alpha * x.ln()).exp() / y - 1.0).powi(2))
            .sum()
    };
    let c_lin = cost(lin.ln_k.value, lin.alpha.value);
    assert!(c_lin < cost(log.ln_k.value, log.alpha.value));
    assert!(rel(lin.diagnostics.final_cost, c_lin) < 1e-10);
    // Stationarity, by central differences along the (well-conditioned) centred directions.
    let (a, al, c) = (
        lin.ln_k.value + lin.alpha.value * lin.x_ref.ln(),
        lin.alpha.value,
        lin.x_ref.ln(),
    );
    let h = 1e-6;
    let f = |a: f64, al: f64| cost(a - al * c, al);
    let ga = (f(a + h, al) - f(a - h, al)) / (2.0 * h);
    let gal = (f(a, al + h) - f(a, al - h)) / (2.0 * h);
    let curvature = (f(a + h, al) - 2.0 * f(a, al) + f(a - h, al)) / (h * h);
    assert!(ga.abs() < 1e-6 * curvature, "{ga} vs {curvature}");
    assert!(gal.abs() < 1e-6 * curvature, "{gal}");
    assert!(lin.diagnostics.iterations >= 1);
    assert!(!matches!(
        lin.diagnostics.termination,
        Termination::ClosedForm
    ));
}

/// Log–log OLS with Gaussian errors in ln y: the t intervals are exact, so over 1000 seeded
/// replications each covers the truth with probability 0.95. Band: 0.95 ± 4 sqrt(0.95·0.05/1000)
/// = [0.9224, 0.9776]. With N = 8 (6 degrees of freedom) the normal quantile 1.96 would cover
/// only about 0.90, outside the band, so the test tells t from z.
#[test]
fn log_log_intervals_have_nominal_coverage() {
    let reps = 1000;
    let (k, alpha, sigma) = (3e30f64, 4.0, 0.05);
    let x = geomspace(1e-8, 5e-7, 8);
    let mut rng = SplitMix64::new(0x5eed_0001);
    let (mut hit_k, mut hit_alpha) = (0, 0);
    for _ in 0..reps {
        let y: Vec<f64> = x
            .iter()
            .map(|x| k * x.powf(alpha) * (sigma * rng.normal()).exp())
            .collect();
        let fit = fit_power_law(&x, &y, &PowerLawSettings::default()).unwrap();
        hit_k += usize::from(fit.k.contains(k));
        hit_alpha += usize::from(fit.alpha.contains(alpha));
    }
    let (lo, hi) = coverage_band(reps);
    for (name, hits) in [("k", hit_k), ("alpha", hit_alpha)] {
        let rate = hits as f64 / reps as f64;
        assert!(
            lo <= rate && rate <= hi,
            "{name}: coverage {rate} outside [{lo}, {hi}]"
        );
    }
}

/// The linear refinement with multiplicative Gaussian errors y = k x^α (1 + σ ε): its
/// intervals are first-order, close to nominal at σ = 2 %. 1000 replications, band [0.9224, 0.9776].
#[test]
fn refined_intervals_have_nominal_coverage() {
    let reps = 1000;
    let (k, alpha, sigma) = (1.2e12f64, 0.94, 0.02);
    let x = geomspace(1e-8, 5e-7, 10);
    let mut rng = SplitMix64::new(0x5eed_0002);
    let (mut hit_k, mut hit_alpha) = (0, 0);
    for _ in 0..reps {
        let y: Vec<f64> = x
            .iter()
            .map(|x| k * x.powf(alpha) * (1.0 + sigma * rng.normal()))
            .collect();
        let fit = fit_power_law(&x, &y, &refine()).unwrap();
        hit_k += usize::from(fit.k.contains(k));
        hit_alpha += usize::from(fit.alpha.contains(alpha));
    }
    let (lo, hi) = coverage_band(reps);
    for (name, hits) in [("k", hit_k), ("alpha", hit_alpha)] {
        let rate = hits as f64 / reps as f64;
        assert!(
            lo <= rate && rate <= hi,
            "{name}: coverage {rate} outside [{lo}, {hi}]"
        );
    }
}

/// Constant y is a legitimate power law with α = 0, fitted exactly.
#[test]
fn constant_y_gives_alpha_zero_exactly() {
    let x = geomspace(1e-3, 1.0, 6);
    let y = vec![7.5; 6];
    for settings in [PowerLawSettings::default(), refine()] {
        let fit = fit_power_law(&x, &y, &settings).unwrap();
        assert!(fit.alpha.value.abs() < 1e-15);
        assert!(rel(fit.k.value, 7.5) < 1e-15);
        assert!((fit.quality.r_squared - 1.0).abs() < 1e-15);
        assert!(fit.quality.max_relative_error < 1e-15);
    }
}

/// The serialised result has a fixed field order (what snapshots and the CLI rely on).
#[test]
fn serialises_with_fixed_field_order() {
    let x = geomspace(1e-8, 5e-7, 5);
    let y: Vec<f64> = x.iter().map(|x| 1e30 * x.powf(4.0)).collect();
    let fit = fit_power_law(&x, &y, &PowerLawSettings::default()).unwrap();
    let json = serde_json::to_string(&fit).unwrap();
    let keys = [
        "\"k\"",
        "\"alpha\"",
        "\"ln_k\"",
        "\"x_ref\"",
        "\"method\"",
        "\"quality\"",
        "\"residual_space\"",
        "\"r_squared\"",
        "\"rms\"",
        "\"residual_std_error\"",
        "\"max_relative_error\"",
        "\"n_points\"",
        "\"dof\"",
        "\"residuals\"",
        "\"diagnostics\"",
        "\"solver\"",
        "\"iterations\"",
        "\"termination\"",
    ];
    let positions: Vec<usize> = keys.iter().map(|k| json.find(k).unwrap()).collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "{json}");
    assert!(json.contains("\"method\":\"log_log\""));
    assert!(json.contains("\"termination\":\"closed_form\""));
}

#[test]
fn overflowing_k_is_an_error_not_infinity() {
    let x = [1e-200, 1e-150, 1e-100];
    let y = [1e100, 1e200, 1e300];
    assert!(matches!(
        fit_power_law(&x, &y, &PowerLawSettings::default()),
        Err(FitError::NonFiniteResult { quantity: "k", .. })
    ));
}
