//! Numerical thresholds, in one place.

/// Smallest reciprocal condition number (ratio of the smallest to the largest singular value of
/// a column-equilibrated design or Jacobian) accepted before a problem is declared
/// [`Degenerate`](crate::FitError::Degenerate). At this level the covariance still carries about
/// `f64::EPSILON / RCOND_MIN ≈ 2e-4` relative accuracy; below it, the parameters are not
/// separately identifiable in double precision.
pub const RCOND_MIN: f64 = 1e-12;

/// Two-sided confidence level of the reported intervals (`ci95_low`, `ci95_high`).
pub const CONFIDENCE_LEVEL: f64 = 0.95;

/// Smallest Levenberg–Marquardt damping used (dimensionless, the problem being column-scaled):
/// keeps the augmented least-squares system regular when the Jacobian is rank-deficient.
pub const DAMPING_MIN: f64 = 1e-32;

/// Largest Levenberg–Marquardt damping: beyond it no step of useful size can reduce the cost,
/// and the solver reports that it stalled (a [`NotConverged`](crate::FitError::NotConverged)).
pub const DAMPING_MAX: f64 = 1e32;

/// Minimum gain ratio (actual over predicted cost reduction) for a Levenberg–Marquardt step to
/// be accepted (Madsen, Nielsen & Tingleff, *Methods for non-linear least squares problems*,
/// 2004, §3.2).
pub const GAIN_RATIO_MIN: f64 = 1e-4;

/// Rounding floor of a relative residual `(ŷ − y)/y` evaluated in double precision from a model
/// that is exact: a few units of `f64::EPSILON`. Used as the Levenberg–Marquardt
/// `residual_tolerance` of the power-law refinement (`maxᵢ |rᵢ|` below it is an exact fit).
pub const RELATIVE_RESIDUAL_FLOOR: f64 = 16.0 * f64::EPSILON;
