//! Errors of the EHL crate.

use wheelrail_validate::{InvalidCount, InvalidValue};

/// Why a solve, a linearisation or a table look-up could not be done.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum EhlError {
    /// A real-valued input outside its range (field, value, reason).
    #[error(transparent)]
    InvalidValue(#[from] InvalidValue),
    /// A count (nodes, steps, points) outside its range.
    #[error(transparent)]
    InvalidCount(#[from] InvalidCount),
    /// Newton's method on the discrete system stopped without converging, after continuation.
    #[error(
        "{stage}: Newton did not converge on {nodes} nodes at M = {m}, L = {l} after {iterations} \
         iterations (Reynolds residual {reynolds_residual:e}, load residual {load_residual:e}, \
         last step {step:e})"
    )]
    NotConverged {
        /// Which solve failed (steady, a transient step, a grid level).
        stage: &'static str,
        /// Moes' load parameter M.
        m: f64,
        /// Moes' material parameter L.
        l: f64,
        /// Grid nodes of the failing level.
        nodes: usize,
        /// Newton iterations spent.
        iterations: u32,
        /// Last max-norm of the scaled Reynolds residual (fraction of the central Couette flux).
        reynolds_residual: f64,
        /// Last relative load-balance residual.
        load_residual: f64,
        /// Last max-norm Newton step in P.
        step: f64,
    },
    /// A Jacobian (or the frequency-domain matrix) was numerically singular.
    #[error("{stage}: singular matrix on {size} unknowns (pivot ratio {pivot_ratio:e})")]
    Singular {
        /// Where.
        stage: &'static str,
        /// Size of the system.
        size: usize,
        /// Smallest |U_ii| relative to the largest (NaN for a non-finite entry).
        pivot_ratio: f64,
    },
    /// The film thickness became non-positive (the bodies touch) during a transient.
    #[error("film collapsed at T = {time}: minimum H = {min_film:e}")]
    FilmCollapse {
        /// Dimensionless time T.
        time: f64,
        /// Minimum film (H units) of the rejected iterate.
        min_film: f64,
    },
    /// The steady state has no pressurised region to linearise about (e.g. zero entrainment).
    #[error("no pressurised region: load integral {load_integral:e}")]
    NoPressure {
        /// ∫P dX of the state.
        load_integral: f64,
    },
    /// A table look-up outside the table's grid.
    #[error("{coordinate} = {value:e} is outside the table's range [{low:e}, {high:e}]")]
    OutsideTable {
        /// "M", "L" or "Omega".
        coordinate: &'static str,
        /// The value asked for.
        value: f64,
        /// Lower end of the grid.
        low: f64,
        /// Upper end of the grid.
        high: f64,
    },
    /// A table whose data do not match its grid (e.g. read from a damaged file).
    #[error("table is inconsistent: {reason} (expected {expected}, found {found})")]
    InconsistentTable {
        /// What is wrong.
        reason: &'static str,
        /// Expected count.
        expected: usize,
        /// Found count.
        found: usize,
    },
    /// A table node whose quasi-static damping c̄0 = lim K″/Ω is negative beyond its
    /// discretisation tolerance, in a generation that requires passivity
    /// ([`crate::table::PassivityPolicy::Require`]).
    #[error(
        "table node M = {m}, L = {l} is not passive: quasi-static damping {damping:e} < \
         -{tolerance:e} (its discretisation tolerance)"
    )]
    NotPassive {
        /// Moes' M of the node.
        m: f64,
        /// Moes' L of the node.
        l: f64,
        /// c̄0 at the table's elastic reference.
        damping: f64,
        /// The node's discretisation tolerance (see [`crate::table::PassivityPolicy`]).
        tolerance: f64,
    },
    /// A JSON (de)serialisation error (its message).
    #[error("table JSON: {message}")]
    Json {
        /// serde_json's message.
        message: String,
    },
}

impl From<serde_json::Error> for EhlError {
    fn from(e: serde_json::Error) -> Self {
        Self::Json {
            message: e.to_string(),
        }
    }
}
