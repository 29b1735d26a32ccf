//! Errors of the contact crate.

/// An invalid input to a contact-statistics constructor.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ContactError {
    /// A parameter is outside its physical range.
    #[error("{field} = {value:e}: {reason}")]
    InvalidInput {
        /// Name of the parameter (with its unit).
        field: &'static str,
        /// The value given.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
    /// η β σ is too small: the summit-height variance σ² − 3.71693e-4/(η β)² is not positive, so
    /// the standard deviation of the summit heights would be imaginary (MODEL.md §2.2).
    #[error(
        "asperity density × asperity radius × roughness = {product:e} must exceed {minimum:e}, \
         otherwise the summit-height standard deviation is imaginary"
    )]
    ImaginarySummitStd {
        /// The product η β σ given.
        product: f64,
        /// Its lower bound √3.71693e-4.
        minimum: f64,
    },
}

impl From<wheelrail_validate::InvalidValue> for ContactError {
    fn from(e: wheelrail_validate::InvalidValue) -> Self {
        ContactError::InvalidInput {
            field: e.field,
            value: e.value,
            reason: e.reason,
        }
    }
}
