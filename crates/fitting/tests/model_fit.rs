//! `fit_model` and `identifiability` against closed forms.

use wheelrail_fitting::{FitError, NlsSettings, fit_model, identifiability};

/// y = a exp(−b x) sampled exactly: the fit recovers (a, b) from a distant start, and its
/// residuals vanish.
#[test]
fn an_exact_exponential_is_recovered() {
    let x: Vec<f64> = (0..12).map(|i| 0.25 * f64::from(i)).collect();
    let (a, b) = (2.5, 0.7);
    let y: Vec<f64> = x.iter().map(|x| a * (-b * x).exp()).collect();
    let r = |p: &[f64]| -> Result<Vec<f64>, String> {
        Ok(x.iter()
            .zip(&y)
            .map(|(x, y)| p[0] * (-p[1] * x).exp() - y)
            .collect())
    };
    let fit = fit_model(&r, x.len(), &[1.0, 0.1], 1e-7, &NlsSettings::default()).expect("fits");
    assert!((fit.params[0] - a).abs() < 1e-7, "{:?}", fit.params);
    assert!((fit.params[1] - b).abs() < 1e-7, "{:?}", fit.params);
    assert!(fit.cost < 1e-20, "{}", fit.cost);
}

/// r = p0 + p1 − d: only the sum is constrained. J = [1 1] in every row, so its singular values
/// are √(2m) and 0, and the unconstrained direction is (1, −1)/√2 (closed form).
#[test]
fn a_redundant_pair_shows_one_unconstrained_direction() {
    let m = 5;
    let jac = vec![vec![1.0, 1.0]; m];
    let id = identifiability(&jac, 0.0, 1e-10).expect("valid");
    assert!((id.singular_values[0] - (2.0 * m as f64).sqrt()).abs() < 1e-12);
    assert!(id.singular_values[1].abs() < 1e-12);
    assert_eq!(id.unconstrained.len(), 1);
    let d = &id.unconstrained[0];
    assert!((d[0].abs() - 0.5f64.sqrt()).abs() < 1e-12 && (d[0] + d[1]).abs() < 1e-12);
    assert!(id.ci95_half_width.is_none());
}

/// The Jacobian of the line y = p0 + p1 x at five points, with a given cost: the
/// half-widths equal the textbook t · s · sqrt((XᵀX)⁻¹_jj).
#[test]
fn intervals_match_linear_regression() {
    let x = [0.0, 1.0, 2.0, 3.0, 4.0];
    let jac: Vec<Vec<f64>> = x.iter().map(|&x| vec![1.0, x]).collect();
    let cost = 0.3;
    let id = identifiability(&jac, cost, 1e-12).expect("valid");
    let hw = id.ci95_half_width.expect("full rank");
    // XᵀX = [[5, 10], [10, 30]], det 50: (XᵀX)⁻¹ = [[0.6, −0.2], [−0.2, 0.1]]; t(0.975, 3)
    let t = 3.182_446_305_284_263;
    let s = (cost / 3.0_f64).sqrt();
    assert!((hw[0] - t * s * 0.6f64.sqrt()).abs() < 1e-9, "{hw:?}");
    assert!((hw[1] - t * s * 0.1f64.sqrt()).abs() < 1e-9, "{hw:?}");
}

/// A residual function that fails is a typed error with its reason, not a panic or a NaN.
#[test]
fn a_failing_model_is_an_error() {
    let r = |_: &[f64]| -> Result<Vec<f64>, String> { Err("no curve".to_owned()) };
    let e = fit_model(&r, 3, &[1.0], 1e-7, &NlsSettings::default()).unwrap_err();
    assert_eq!(
        e,
        FitError::Model {
            reason: "no curve".to_owned()
        }
    );
}
