//! Errors of the composition layer.

use wheelrail_lubrication::LubricationError;

/// Why a scenario could not be built or run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// A scenario value is outside its range. `key` is the scenario-file key
    /// (`section.name`, in the units its name carries); the command line names the flag after the
    /// key's last part (`surface.sigma_um` ↔ `--sigma-um`).
    #[error("{key} = {value}: {reason}")]
    InvalidScenario {
        /// The key, as `section.name`.
        key: &'static str,
        /// The value given, in the key's units.
        value: f64,
        /// Why it is rejected.
        reason: String,
    },
    /// A value the scenario needs is missing.
    #[error("{key} is missing: {reason}")]
    MissingScenarioValue {
        /// The key, as `section.name`.
        key: &'static str,
        /// Why it is needed.
        reason: &'static str,
    },
    /// The load-sharing layer failed.
    #[error(transparent)]
    Lubrication(#[from] LubricationError),
    /// The dynamics failed.
    #[error(transparent)]
    Dynamics(#[from] wheelrail_dynamics::DynamicsError),
    /// The transcription of the paper's values is malformed (a defect of the repository).
    #[error("the published values (crates/sweep/data/paper/published_values.json): {message}")]
    PublishedData {
        /// What is wrong.
        message: String,
    },
    /// A damping law is needed for the dynamics but the scenario's damping curve has none.
    #[error("{reason}")]
    NoDampingLaw {
        /// Why, and what to do.
        reason: String,
    },
}

impl SweepError {
    /// The scenario key the error is about, when there is one.
    pub fn key(&self) -> Option<&'static str> {
        match self {
            SweepError::InvalidScenario { key, .. }
            | SweepError::MissingScenarioValue { key, .. } => Some(key),
            _ => None,
        }
    }
}
