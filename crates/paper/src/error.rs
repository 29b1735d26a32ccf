//! Errors of the reproduction.

use wheelrail_sweep::SweepError;

/// Why the reproduction could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PaperError {
    /// The transcription of the paper's values is malformed (a defect of the repository).
    #[error("the published values (crates/paper/data/published_values.json): {message}")]
    PublishedData {
        /// What is wrong.
        message: String,
    },
    /// A computation of the pipeline failed.
    #[error(transparent)]
    Pipeline(#[from] SweepError),
}

impl From<wheelrail_dynamics::DynamicsError> for PaperError {
    fn from(e: wheelrail_dynamics::DynamicsError) -> Self {
        PaperError::Pipeline(e.into())
    }
}
