//! A claim of the paper checked against a computation, and the small helpers the checks share.

use serde::Serialize;

/// How a result compares with the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Verdict {
    /// The computed result shows what the paper says.
    Matches,
    /// The computed result contradicts the paper.
    DiffersFromPaper,
    /// The comparison cannot be made (missing inputs) or only in part.
    NotComparable,
}

impl Verdict {
    /// The verdict as the report prints it.
    pub fn text(self) -> &'static str {
        match self {
            Verdict::Matches => "matches",
            Verdict::DiffersFromPaper => "differs",
            Verdict::NotComparable => "not comparable",
        }
    }

    /// `Matches` when `ok`, else `DiffersFromPaper`.
    pub fn of(ok: bool) -> Self {
        if ok {
            Verdict::Matches
        } else {
            Verdict::DiffersFromPaper
        }
    }
}

/// One claim of the paper checked against a computation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Finding {
    /// "Fig. 4", "Table 2", ….
    pub item: &'static str,
    /// The claim, in short.
    pub claim: String,
    /// Which computation ("track A", "track B", "both", "wheelrail", …).
    pub track: String,
    /// The verdict.
    pub verdict: Verdict,
    /// The numbers behind it.
    pub detail: String,
}

impl Finding {
    /// A finding.
    pub fn new(
        item: &'static str,
        claim: impl Into<String>,
        track: impl Into<String>,
        verdict: Verdict,
        detail: impl Into<String>,
    ) -> Self {
        Finding {
            item,
            claim: claim.into(),
            track: track.into(),
            verdict,
            detail: detail.into(),
        }
    }
}

/// Strictly increasing.
pub fn increasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] > w[0])
}

/// Strictly decreasing.
pub fn decreasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] < w[0])
}

/// `a, b, c` with `digits` decimals.
pub fn fmt_list(v: &[f64], digits: usize) -> String {
    v.iter()
        .map(|x| format!("{x:.digits$}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `a, b, c` in scientific notation with `digits` decimals.
pub fn fmt_sci_list(v: &[f64], digits: usize) -> String {
    v.iter()
        .map(|x| format!("{x:.digits$e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A value with `digits` decimals, or `–`.
pub fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "–".to_owned(), |x| format!("{x:.digits$}"))
}

/// The smallest and largest of `v` (NaN-free input).
pub fn range(v: impl IntoIterator<Item = f64>) -> (f64, f64) {
    v.into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        })
}
