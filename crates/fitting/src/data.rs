//! Input validation shared by the fits.

use crate::FitError;
use crate::stats::shifted_mean;

/// What a fit requires of `y`.
#[derive(Debug, Clone, Copy)]
pub(crate) enum YDomain {
    /// `y > 0` (log–log fits).
    Positive,
    /// `y ≠ 0` (relative residuals).
    NonZero,
}

/// Validated data: `ln x` centred on its mean.
#[derive(Debug, Clone)]
pub(crate) struct Centred {
    /// `ln xᵢ − ū`.
    pub u: Vec<f64>,
    /// `ū`, the mean of `ln x` (so `x_ref = exp(ū)` is the geometric mean of `x`).
    pub centre: f64,
}

/// Check lengths, point count, finiteness, domains and distinct abscissae, then centre `ln x`.
pub(crate) fn validate(
    x: &[f64],
    y: &[f64],
    parameters: usize,
    required_distinct: usize,
    y_domain: YDomain,
) -> Result<Centred, FitError> {
    if x.len() != y.len() {
        return Err(FitError::LengthMismatch {
            x_len: x.len(),
            y_len: y.len(),
        });
    }
    let required = parameters + 1;
    if x.len() < required {
        return Err(FitError::TooFewPoints {
            points: x.len(),
            parameters,
            required,
        });
    }
    for (field, v) in [("x", x), ("y", y)] {
        if let Some((index, &value)) = v.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(FitError::NonFinite {
                field,
                index,
                value,
            });
        }
    }
    if let Some((index, &value)) = x.iter().enumerate().find(|(_, v)| **v <= 0.0) {
        return Err(FitError::OutOfDomain {
            field: "x",
            index,
            value,
            reason: "a power law needs x > 0",
        });
    }
    let bad_y = match y_domain {
        YDomain::Positive => y
            .iter()
            .enumerate()
            .find(|(_, v)| **v <= 0.0)
            .map(|(i, v)| (i, *v, "a log-log fit needs y > 0")),
        YDomain::NonZero => y
            .iter()
            .enumerate()
            .find(|(_, v)| **v == 0.0)
            .map(|(i, v)| (i, *v, "relative residuals need y != 0")),
    };
    if let Some((index, value, reason)) = bad_y {
        return Err(FitError::OutOfDomain {
            field: "y",
            index,
            value,
            reason,
        });
    }
    let ln_x: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let distinct = count_distinct(&ln_x);
    if distinct < required_distinct {
        return Err(FitError::TooFewDistinctX {
            distinct,
            required: required_distinct,
        });
    }
    // Two-pass centring: the second pass removes the rounding left by the first.
    let c1 = shifted_mean(&ln_x);
    let mut u: Vec<f64> = ln_x.iter().map(|l| l - c1).collect();
    let c2 = u.iter().sum::<f64>() / u.len() as f64;
    for v in &mut u {
        *v -= c2;
    }
    Ok(Centred { u, centre: c1 + c2 })
}

/// Number of distinct values (bitwise, after sorting).
fn count_distinct(v: &[f64]) -> usize {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    1 + s
        .windows(2)
        .filter(|w| w[0].to_bits() != w[1].to_bits())
        .count()
}
