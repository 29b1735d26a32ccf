//! The crate's error type.

use thiserror::Error;
use wheelrail_validate::{InvalidCount, InvalidValue};

use crate::types::{BasinFailure, HbFailure, HbPoint, Stop};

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
    /// A basin computation could not set up its attractors (no stable periodic response, a fixed
    /// point of the stroboscopic map not refined, no capture disc).
    #[error("basins at omega = {omega}, force = {force}: {reason:?}")]
    Basins {
        /// What went wrong.
        reason: BasinFailure,
        /// Forcing frequency `Ω`.
        omega: f64,
        /// Forcing amplitude `F`.
        force: f64,
    },
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, DynamicsError>;

// The shared input checks of `wheelrail-validate` become this crate's variants, so `?` applies them.
impl From<InvalidValue> for DynamicsError {
    fn from(e: InvalidValue) -> Self {
        DynamicsError::InvalidInput {
            field: e.field,
            value: e.value,
            reason: e.reason,
        }
    }
}

impl From<InvalidCount> for DynamicsError {
    fn from(e: InvalidCount) -> Self {
        DynamicsError::InvalidCount {
            field: e.field,
            value: e.value,
            reason: e.reason,
        }
    }
}
