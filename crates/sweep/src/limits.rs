//! Upper limits on every count a scenario (or a command-line flag) sets, checked before anything
//! of that size is allocated or computed. They are guards against typing errors and runaway work,
//! not numerical limits; `--help` and `docs/usage.md` name them.

use crate::error::SweepError;

/// Loads on a characteristic curve (`characteristic.curve_points`).
pub const CURVE_POINTS: u64 = 10_000;
/// Points of a frequency sweep (`dynamics.points`): each costs milliseconds.
pub const SWEEP_POINTS: u64 = 10_001;
/// Points of a backbone (`dynamics.backbone_points`): each costs about 0.1 ms.
pub const BACKBONE_POINTS: u64 = 10_001;
/// Harmonics of harmonic balance (`dynamics.harmonics`): the paper's cases converge by H = 7, and
/// each Newton step factors a dense matrix of size 2H + 2.
pub const HARMONICS: u64 = 64;
/// Scenarios in a grid (the product of the `grid.*` list lengths).
pub const GRID_POINTS: u64 = 10_000;

/// `value` must be at most `max`.
///
/// # Errors
/// [`SweepError::TooMany`] naming `key`.
pub fn check_count(key: &'static str, value: u64, max: u64) -> Result<u64, SweepError> {
    if value <= max {
        Ok(value)
    } else {
        Err(SweepError::TooMany { key, value, max })
    }
}
