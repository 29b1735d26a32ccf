//! Every bad-data and bad-setting path returns its typed error (never a NaN, never a panic).

use crate::common::{SplitMix64, geomspace};
use wheelrail_fitting::{
    FitError, NlsSettings, OffsetPowerLawSettings, PowerLawSettings, fit_offset_power_law,
    fit_power_law,
};

fn good() -> (Vec<f64>, Vec<f64>) {
    let x = geomspace(1e-8, 5e-7, 10);
    let y = x.iter().map(|x| 2.0 * x.powf(-0.5) - 1e3).collect();
    (x, y)
}

fn power(x: &[f64], y: &[f64]) -> Result<(), FitError> {
    fit_power_law(x, y, &PowerLawSettings::default()).map(|_| ())
}

fn refined(x: &[f64], y: &[f64], refine: NlsSettings) -> Result<(), FitError> {
    let settings = PowerLawSettings {
        refine_linear: true,
        refine,
    };
    fit_power_law(x, y, &settings).map(|_| ())
}

fn offset(x: &[f64], y: &[f64]) -> Result<(), FitError> {
    fit_offset_power_law(x, y, &OffsetPowerLawSettings::default()).map(|_| ())
}

fn offset_with(x: &[f64], y: &[f64], s: OffsetPowerLawSettings) -> Result<(), FitError> {
    fit_offset_power_law(x, y, &s).map(|_| ())
}

#[test]
fn good_data_fit() {
    let (x, y) = good();
    power(&x, &y).unwrap();
    offset(&x, &y).unwrap();
}

#[test]
fn mismatched_lengths() {
    let (x, y) = good();
    for r in [power(&x, &y[1..]), offset(&x[1..], &y)] {
        assert!(matches!(r, Err(FitError::LengthMismatch { .. })), "{r:?}");
    }
    assert_eq!(
        power(&x, &y[1..]),
        Err(FitError::LengthMismatch {
            x_len: 10,
            y_len: 9
        })
    );
}

#[test]
fn too_few_points() {
    let (x, y) = good();
    // The power law has 2 parameters and needs 3 points; the offset power law 3 and 4.
    assert_eq!(
        power(&x[..2], &y[..2]),
        Err(FitError::TooFewPoints {
            points: 2,
            parameters: 2,
            required: 3
        })
    );
    assert_eq!(
        offset(&x[..3], &y[..3]),
        Err(FitError::TooFewPoints {
            points: 3,
            parameters: 3,
            required: 4
        })
    );
    assert!(matches!(
        power(&[], &[]),
        Err(FitError::TooFewPoints { points: 0, .. })
    ));
    assert!(power(&x[..3], &y[..3]).is_ok());
    assert!(offset(&x[..4], &y[..4]).is_ok());
}

#[test]
fn non_finite_values() {
    let (x, y) = good();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut xb = x.clone();
        xb[3] = bad;
        let mut yb = y.clone();
        yb[5] = bad;
        for r in [power(&xb, &y), offset(&xb, &y)] {
            assert!(
                matches!(
                    r,
                    Err(FitError::NonFinite {
                        field: "x",
                        index: 3,
                        ..
                    })
                ),
                "{r:?}"
            );
        }
        for r in [power(&x, &yb), offset(&x, &yb)] {
            assert!(
                matches!(
                    r,
                    Err(FitError::NonFinite {
                        field: "y",
                        index: 5,
                        ..
                    })
                ),
                "{r:?}"
            );
        }
    }
}

#[test]
fn non_positive_x() {
    let (x, y) = good();
    for bad in [0.0, -0.0, -1e-8] {
        let mut xb = x.clone();
        xb[2] = bad;
        for r in [power(&xb, &y), offset(&xb, &y)] {
            assert!(
                matches!(
                    r,
                    Err(FitError::OutOfDomain {
                        field: "x",
                        index: 2,
                        ..
                    })
                ),
                "{r:?}"
            );
        }
    }
}

#[test]
fn non_positive_y_for_the_power_law() {
    let (x, y) = good();
    for bad in [0.0, -5.0] {
        let mut yb = y.clone();
        yb[4] = bad;
        let r = power(&x, &yb);
        assert!(
            matches!(
                r,
                Err(FitError::OutOfDomain {
                    field: "y",
                    index: 4,
                    ..
                })
            ),
            "{r:?}"
        );
    }
}

#[test]
fn zero_y_for_relative_residuals() {
    let (x, y) = good();
    let mut yb = y.clone();
    yb[6] = 0.0;
    let r = offset(&x, &yb);
    assert!(
        matches!(
            r,
            Err(FitError::OutOfDomain {
                field: "y",
                index: 6,
                ..
            })
        ),
        "{r:?}"
    );
}

#[test]
fn all_equal_or_too_few_distinct_x() {
    let (_, y) = good();
    let x = vec![3e-8; 10];
    assert_eq!(
        power(&x, &y),
        Err(FitError::TooFewDistinctX {
            distinct: 1,
            required: 2
        })
    );
    assert_eq!(
        offset(&x, &y),
        Err(FitError::TooFewDistinctX {
            distinct: 1,
            required: 3
        })
    );
    // Two distinct abscissae suffice for k x^α but not for c x^n + b.
    let x2: Vec<f64> = (0..10)
        .map(|i| if i % 2 == 0 { 1e-8 } else { 2e-8 })
        .collect();
    let y2: Vec<f64> = x2.iter().map(|x| 5.0 * x.powf(0.5) + 1.0).collect();
    assert!(power(&x2, &y2).is_ok());
    assert_eq!(
        offset(&x2, &y2),
        Err(FitError::TooFewDistinctX {
            distinct: 2,
            required: 3
        })
    );
}

#[test]
fn constant_y_is_degenerate_for_the_offset_power_law() {
    let (x, _) = good();
    let y = vec![4.2; x.len()];
    let r = offset(&x, &y);
    assert!(matches!(r, Err(FitError::Degenerate { .. })), "{r:?}");
}

#[test]
fn profile_minimum_on_a_bound() {
    let x = geomspace(0.5, 5.0, 20);
    let y: Vec<f64> = x.iter().map(|x| 3.0 * x.powf(-4.0) + 1.0).collect();
    let r = offset(&x, &y);
    assert!(
        matches!(r, Err(FitError::MinimumAtBound { bound, .. }) if (bound + 3.0).abs() < 1e-15),
        "{r:?}"
    );
}

#[test]
fn solvers_that_do_not_converge_report_iterations_and_residual() {
    let (x, y) = good();
    let settings = OffsetPowerLawSettings {
        max_iterations: 2,
        ..Default::default()
    };
    match offset_with(&x, &y, settings) {
        Err(FitError::NotConverged {
            solver,
            iterations,
            residual_norm,
        }) => {
            assert_eq!(solver, "Brent");
            assert_eq!(iterations, 2);
            assert!(residual_norm.is_finite());
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
    // Noisy power-law data: the linear refinement needs more than one step from the log–log start.
    let mut rng = SplitMix64::new(3);
    let xp = geomspace(1e-8, 5e-7, 20);
    let yp: Vec<f64> = xp
        .iter()
        .map(|x| 1e30 * x.powf(4.0) * (1.0 + 0.2 * rng.normal()).abs())
        .collect();
    let cap = NlsSettings {
        max_iterations: 1,
        ..Default::default()
    };
    match refined(&xp, &yp, cap) {
        Err(FitError::NotConverged {
            solver,
            iterations,
            residual_norm,
        }) => {
            assert_eq!(solver, "Levenberg-Marquardt");
            assert_eq!(iterations, 1);
            assert!(residual_norm.is_finite() && residual_norm > 0.0);
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
    assert!(refined(&xp, &yp, NlsSettings::default()).is_ok());
}

#[test]
fn invalid_settings() {
    let (x, y) = good();
    let d = OffsetPowerLawSettings::default();
    let cases = [
        (
            OffsetPowerLawSettings {
                n_min: 1.0,
                n_max: 1.0,
                ..d
            },
            "n_max",
        ),
        (
            OffsetPowerLawSettings {
                n_min: 2.0,
                n_max: -2.0,
                ..d
            },
            "n_max",
        ),
        (
            OffsetPowerLawSettings {
                n_min: f64::NAN,
                ..d
            },
            "n_min",
        ),
        (
            OffsetPowerLawSettings {
                n_max: f64::INFINITY,
                ..d
            },
            "n_max",
        ),
        (
            OffsetPowerLawSettings {
                scan_points: 2,
                ..d
            },
            "scan_points",
        ),
        (
            OffsetPowerLawSettings {
                n_tolerance: 0.0,
                ..d
            },
            "n_tolerance",
        ),
        (
            OffsetPowerLawSettings {
                n_tolerance: f64::NAN,
                ..d
            },
            "n_tolerance",
        ),
    ];
    for (s, field) in cases {
        let r = offset_with(&x, &y, s);
        assert!(
            matches!(r, Err(FitError::InvalidSetting { field: f, .. }) if f == field),
            "{field}: {r:?}"
        );
    }
    let n = NlsSettings::default();
    let bad = [
        (
            NlsSettings {
                step_tolerance: -1.0,
                ..n
            },
            "step_tolerance",
        ),
        (
            NlsSettings {
                gradient_tolerance: f64::NAN,
                ..n
            },
            "gradient_tolerance",
        ),
        (
            NlsSettings {
                cost_tolerance: f64::INFINITY,
                ..n
            },
            "cost_tolerance",
        ),
        (
            NlsSettings {
                initial_damping: -1.0,
                ..n
            },
            "initial_damping",
        ),
        (
            NlsSettings {
                residual_tolerance: -1.0,
                ..n
            },
            "residual_tolerance",
        ),
    ];
    let xp = geomspace(1.0, 10.0, 5);
    let yp: Vec<f64> = xp.iter().map(|x| x * x).collect();
    for (s, field) in bad {
        let r = refined(&xp, &yp, s);
        assert!(
            matches!(r, Err(FitError::InvalidSetting { field: f, .. }) if f == field),
            "{field}: {r:?}"
        );
    }
}

/// Error messages carry their numbers.
#[test]
fn messages_carry_context() {
    let msg = FitError::NotConverged {
        solver: "Brent",
        iterations: 7,
        residual_norm: 0.25,
    }
    .to_string();
    assert!(
        msg.contains("Brent") && msg.contains('7') && msg.contains("2.5e-1"),
        "{msg}"
    );
    let msg = FitError::TooFewPoints {
        points: 2,
        parameters: 2,
        required: 3,
    }
    .to_string();
    assert!(msg.contains('2') && msg.contains('3'), "{msg}");
}
