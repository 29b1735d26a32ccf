//! The crate's error type.

use thiserror::Error;

use crate::types::{HbFailure, HbPoint, Stop};

/// Everything that can go wrong in `wheelrail-dynamics`.
///
/// Invalid input is reported before any integration starts, naming the offending field and its value.
/// Events that belong to a single frequency point (contact loss, divergence, an adaptive step failure,
/// no settling within the period cap) are *not* errors: they are typed outcomes of that point
/// ([`crate::PointStatus`], [`crate::FreeVibrationOutcome`]).
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// A real-valued input is non-finite or outside its admissible range.
    #[error("invalid input `{field}` = {value}: {reason}")]
    InvalidInput {
        /// Name of the parameter or settings field.
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// An integer (count) input is outside its admissible range.
    #[error("invalid count `{field}` = {value}: {reason}")]
    InvalidCount {
        /// Name of the settings field.
        field: &'static str,
        /// The rejected value.
        value: u64,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// A run that had to produce a time series stopped early (contact loss in the Taylor model,
    /// divergence or an adaptive-integrator failure).
    #[error("integration at omega = {omega} stopped: {stop:?}")]
    RunStopped {
        /// Forcing frequency of the run.
        omega: f64,
        /// Why it stopped.
        stop: Stop,
    },
    /// A time series is too short for the requested analysis.
    #[error("time series too short: {len} samples, need at least {min}")]
    SeriesTooShort {
        /// Number of samples given.
        len: usize,
        /// Minimum number of samples needed.
        min: usize,
    },
    /// Harmonic balance or its continuation could not proceed (Newton failure, step below its floor,
    /// point cap, undefined start, no fold or cusp); carries the last good point when there is one.
    #[error(
        "harmonic balance: {reason:?} at omega = {omega}, force = {force} ({iterations} Newton \
         iterations, residual {residual:e}, step {step:e})"
    )]
    HarmonicBalance {
        /// What went wrong.
        reason: HbFailure,
        /// `Ω` where it happened (of the last good point when there is one).
        omega: f64,
        /// The forcing amplitude there.
        force: f64,
        /// Newton iterations of the failed solve.
        iterations: u32,
        /// Its last residual (`max |R_i|`; infinite when never evaluated).
        residual: f64,
        /// The continuation step at the failure (0 for a stand-alone solve).
        step: f64,
        /// The last point computed successfully (`None` when the failure is at the start).
        last_good: Option<Box<HbPoint>>,
    },
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, DynamicsError>;

/// Checks that `value` is finite.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(DynamicsError::InvalidInput {
            field,
            value,
            reason: "must be finite",
        })
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(DynamicsError::InvalidInput {
            field,
            value,
            reason: "must be finite and > 0",
        })
    }
}

/// Checks that `value` is finite and non-negative.
pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(DynamicsError::InvalidInput {
            field,
            value,
            reason: "must be finite and >= 0",
        })
    }
}

/// Checks that a count is at least `min`.
pub(crate) fn at_least(
    field: &'static str,
    value: u64,
    min: u64,
    reason: &'static str,
) -> Result<()> {
    if value >= min {
        Ok(())
    } else {
        Err(DynamicsError::InvalidCount {
            field,
            value,
            reason,
        })
    }
}
