//! Input checks shared by the wheelrail crates, written once.
//!
//! Every check returns the value it accepted, or an error that names the field, the value and the
//! reason; each crate wraps these errors in its own error type (`#[from]`), so a message always
//! reads `field = value: reason`. The crate knows nothing of wheels, rails or units beyond the
//! field names its callers give.
//!
//! ```
//! use wheelrail_validate::{positive, poisson_ratio, at_most};
//!
//! assert_eq!(positive("sigma_m", 4e-7), Ok(4e-7));
//! let e = positive("sigma_m", -1.0).unwrap_err();
//! assert_eq!(e.to_string(), "sigma_m = -1e0: must be positive");
//! assert!(poisson_ratio("nu", 0.5).is_err());
//! assert!(at_most("points", 10_001, 10_000, "at most 10000 points").is_err());
//! ```
#![deny(missing_docs)]

// The README's examples, compiled and run as doc-tests (not part of the documentation).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

/// A real-valued input outside its admissible range.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("{field} = {value:e}: {reason}")]
pub struct InvalidValue {
    /// The field, as the caller names it (with its unit).
    pub field: &'static str,
    /// The value given.
    pub value: f64,
    /// Why it is rejected.
    pub reason: &'static str,
}

/// A count (an integer input) outside its admissible range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("{field} = {value}: {reason}")]
pub struct InvalidCount {
    /// The field.
    pub field: &'static str,
    /// The value given.
    pub value: u64,
    /// Why it is rejected.
    pub reason: &'static str,
}

const fn err(field: &'static str, value: f64, reason: &'static str) -> InvalidValue {
    InvalidValue {
        field,
        value,
        reason,
    }
}

/// `value` must be finite.
///
/// # Errors
/// [`InvalidValue`] ("must be finite") for NaN or ±∞.
pub fn finite(field: &'static str, value: f64) -> Result<f64, InvalidValue> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(err(field, value, "must be finite"))
    }
}

/// `value` must be finite and strictly positive.
///
/// # Errors
/// [`InvalidValue`]: "must be finite" or "must be positive".
pub fn positive(field: &'static str, value: f64) -> Result<f64, InvalidValue> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(err(field, value, "must be positive"))
    }
}

/// `value` must be finite and ≥ 0.
///
/// # Errors
/// [`InvalidValue`]: "must be finite" or "must be non-negative".
pub fn non_negative(field: &'static str, value: f64) -> Result<f64, InvalidValue> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(err(field, value, "must be non-negative"))
    }
}

/// A Poisson ratio: finite, in [0, 0.5) (0.5 is incompressible and makes E' infinite).
///
/// # Errors
/// [`InvalidValue`] ("a Poisson ratio must lie in [0, 0.5)").
pub fn poisson_ratio(field: &'static str, value: f64) -> Result<f64, InvalidValue> {
    if value.is_finite() && (0.0..0.5).contains(&value) {
        Ok(value)
    } else {
        Err(err(field, value, "a Poisson ratio must lie in [0, 0.5)"))
    }
}

/// `value` must be finite and at most `max` (a guard on inputs that size the work).
///
/// # Errors
/// [`InvalidValue`] with `reason` when `value > max`; "must be finite" when not finite.
pub fn at_most_value(
    field: &'static str,
    value: f64,
    max: f64,
    reason: &'static str,
) -> Result<f64, InvalidValue> {
    finite(field, value)?;
    if value <= max {
        Ok(value)
    } else {
        Err(err(field, value, reason))
    }
}

/// A count must be at least `min`.
///
/// # Errors
/// [`InvalidCount`] with `reason`.
pub fn at_least(
    field: &'static str,
    value: u64,
    min: u64,
    reason: &'static str,
) -> Result<u64, InvalidCount> {
    if value >= min {
        Ok(value)
    } else {
        Err(InvalidCount {
            field,
            value,
            reason,
        })
    }
}

/// A count must be at most `max` (checked before anything of that size is allocated).
///
/// # Errors
/// [`InvalidCount`] with `reason`.
pub fn at_most(
    field: &'static str,
    value: u64,
    max: u64,
    reason: &'static str,
) -> Result<u64, InvalidCount> {
    if value <= max {
        Ok(value)
    } else {
        Err(InvalidCount {
            field,
            value,
            reason,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_check_accepts_its_range_and_names_the_field() {
        assert_eq!(finite("x", -3.0), Ok(-3.0));
        assert_eq!(finite("x", f64::NAN).unwrap_err().reason, "must be finite");
        assert_eq!(positive("x", 0.0).unwrap_err().reason, "must be positive");
        assert_eq!(
            positive("x", f64::INFINITY).unwrap_err().reason,
            "must be finite"
        );
        assert_eq!(non_negative("x", 0.0), Ok(0.0));
        assert_eq!(
            non_negative("x", -1e-300).unwrap_err().reason,
            "must be non-negative"
        );
        assert_eq!(poisson_ratio("nu", 0.0), Ok(0.0));
        assert!(poisson_ratio("nu", 0.5).is_err());
        assert!(poisson_ratio("nu", -0.1).is_err());
        assert_eq!(at_least("n", 2, 2, "r"), Ok(2));
        assert_eq!(at_least("n", 1, 2, "r").unwrap_err().field, "n");
        assert_eq!(at_most("n", 3, 3, "r"), Ok(3));
        assert!(at_most("n", 4, 3, "r").is_err());
        assert!(at_most_value("v", 2.0, 1.0, "r").is_err());
        assert!(at_most_value("v", f64::NAN, 1.0, "r").is_err());
    }

    #[test]
    fn messages_read_field_value_reason() {
        assert_eq!(
            positive("sigma_m", -2.5e-7).unwrap_err().to_string(),
            "sigma_m = -2.5e-7: must be positive"
        );
        assert_eq!(
            at_most("points", 5, 4, "at most 4 points")
                .unwrap_err()
                .to_string(),
            "points = 5: at most 4 points"
        );
    }
}
