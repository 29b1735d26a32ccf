//! Calibration of a scenario's unpublished inputs against target values of the stiffness law
//! F_k = k z_a^α: weighted least squares from many deterministic starts, and what the optimum
//! says about identifiability.
//!
//! The targets are data (the paper crate builds them from the published tables); this crate
//! knows nothing of the paper. Each parameter has bounds and, where it spans decades, a log
//! scale; the solver works on u, the position in the box, with x = lo + (hi − lo) clamp(u, 0, 1)
//! (x the parameter or its log10): every evaluated point lies in the box, and a bound that binds
//! is a flat direction where the solver stops.
#![deny(missing_docs)]

// The README's examples, compiled and run as doc-tests (not part of the documentation).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

mod evidence;
mod param;
mod report;
mod search;

pub use param::{CalibrationSettings, Free, Mode, Param, Target};
pub use report::{
    Calibration, Conflict, FreeValue, Profile, RoughnessTrend, StartReport, TargetResult, Verdict,
};
pub use search::calibrate;
