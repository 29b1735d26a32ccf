//! Axis ranges, the value → plot-coordinate transform, and tick positions and labels.
//!
//! Everything is drawn in *plot coordinates* `t`: `t = v` on a linear axis and `t = log10 v` on a
//! log axis. plotters only ever sees linear `t` ranges with tick positions chosen here, which keeps
//! one code path for all four scale combinations and gives full control over log ticks.

use crate::error::{AxisId, PlotError};
use crate::model::{Axis, Scale};

/// Fraction of the data span added on each side of an automatic range (in decades on a log axis).
pub const AUTO_MARGIN_FRACTION: f64 = 0.04;

/// Largest drawable coordinate magnitude. Larger values are skipped and reported
/// ([`SkipReason::BeyondLimit`](crate::SkipReason::BeyondLimit)) and larger explicit range bounds
/// are rejected, so that spans, steps and margins can never overflow.
pub const MAX_ABS_COORDINATE: f64 = 1e100;

/// Smallest span of a range relative to its magnitude (in plot coordinates) that ticks can
/// resolve; narrower automatic ranges are widened as for a single value, narrower explicit ranges
/// are rejected.
pub const MIN_RELATIVE_SPAN: f64 = 1e-9;

/// Smallest absolute span of a range (in plot coordinates), for ranges around zero.
const MIN_ABS_SPAN: f64 = 1e-200;

/// Whether `(lo, hi)` in plot coordinates is wide enough to draw ticks on.
fn resolvable(lo: f64, hi: f64) -> bool {
    let span = hi - lo;
    span >= MIN_ABS_SPAN && span >= MIN_RELATIVE_SPAN * lo.abs().max(hi.abs())
}

/// A resolved axis: its scale and shown range, in data units and in plot coordinates.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AxisMap {
    pub scale: Scale,
    pub low: f64,
    pub high: f64,
    pub t_low: f64,
    pub t_high: f64,
}

impl AxisMap {
    /// The plot coordinate of `v`, `None` when `v` cannot be shown on this scale at all
    /// (not finite, beyond [`MAX_ABS_COORDINATE`], or ≤ 0 on a log axis).
    pub fn t(scale: Scale, v: f64) -> Option<f64> {
        if !(v.is_finite() && v.abs() <= MAX_ABS_COORDINATE) {
            return None;
        }
        match scale {
            Scale::Linear => Some(v),
            Scale::Log10 if v > 0.0 => Some(v.log10()),
            Scale::Log10 => None,
        }
    }

    /// Resolves the shown range from the axis description and the plot coordinates of the data
    /// (already filtered to drawable values).
    pub fn resolve(
        axis: &Axis,
        data_t: impl Iterator<Item = f64>,
        panel: usize,
        id: AxisId,
    ) -> Result<AxisMap, PlotError> {
        let (t_low, t_high) = match axis.range {
            Some((low, high)) => {
                let bad = |reason| PlotError::InvalidRange {
                    panel,
                    axis: id,
                    low,
                    high,
                    reason,
                };
                if !(low.is_finite() && high.is_finite()) {
                    return Err(bad("bounds must be finite"));
                }
                if low.abs() > MAX_ABS_COORDINATE || high.abs() > MAX_ABS_COORDINATE {
                    return Err(bad("a bound exceeds MAX_ABS_COORDINATE"));
                }
                if low >= high {
                    return Err(bad("the lower bound must be below the upper bound"));
                }
                if axis.scale == Scale::Log10 && low <= 0.0 {
                    return Err(bad("a log axis needs a positive lower bound"));
                }
                let tl = AxisMap::t(axis.scale, low).ok_or(bad("bound not representable"))?;
                let th = AxisMap::t(axis.scale, high).ok_or(bad("bound not representable"))?;
                if !resolvable(tl, th) {
                    return Err(bad(
                        "the range is narrower than MIN_RELATIVE_SPAN of its magnitude",
                    ));
                }
                (tl, th)
            }
            None => auto_range(axis.scale, data_t),
        };
        let (low, high) = match axis.scale {
            Scale::Linear => (t_low, t_high),
            Scale::Log10 => (10f64.powf(t_low), 10f64.powf(t_high)),
        };
        Ok(AxisMap {
            scale: axis.scale,
            low,
            high,
            t_low,
            t_high,
        })
    }
}

/// The automatic range in plot coordinates: the data extent plus the margin; a single value (or
/// an extent too narrow to resolve) is widened by ±10 % of its magnitude, or ±1 near zero, on a
/// linear axis and by half a decade each side on a log axis; no data gives (0, 1) or (1, 10).
fn auto_range(scale: Scale, data_t: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for t in data_t {
        lo = lo.min(t);
        hi = hi.max(t);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return match scale {
            Scale::Linear => (0.0, 1.0),
            Scale::Log10 => (0.0, 1.0), // decades 10^0 .. 10^1
        };
    }
    if !resolvable(lo, hi) {
        let mid = 0.5 * (lo + hi);
        return match scale {
            Scale::Linear => {
                let half = if mid.abs() < 1e-100 {
                    1.0
                } else {
                    0.1 * mid.abs()
                };
                (mid - half, mid + half)
            }
            Scale::Log10 => (mid - 0.5, mid + 0.5),
        };
    }
    let pad = AUTO_MARGIN_FRACTION * (hi - lo);
    (lo - pad, hi + pad)
}

/// Tick positions (plot coordinates) and labels of one axis.
#[derive(Debug, Clone)]
pub(crate) struct Ticks {
    /// Labelled ticks with grid lines.
    pub major: Vec<(f64, String)>,
    /// Unlabelled minor grid lines (log axes only).
    pub minor: Vec<f64>,
}

impl Ticks {
    /// Ticks for an axis, aiming at about `target` labelled ticks (at least 2).
    pub fn new(map: &AxisMap, target: usize) -> Ticks {
        let target = target.max(2);
        match map.scale {
            Scale::Linear => Ticks {
                major: linear_ticks(map.t_low, map.t_high, target),
                minor: Vec::new(),
            },
            Scale::Log10 => log_ticks(map, target),
        }
    }

    /// The label of the tick at plot coordinate `t` (exact for the positions given to plotters).
    pub fn label_of(&self, t: f64) -> String {
        self.major
            .iter()
            .find(|(p, _)| p.to_bits() == t.to_bits())
            .map(|(_, l)| l.clone())
            .unwrap_or_default()
    }
}

/// A "nice" step of 1, 2, 2.5 or 5 × 10^k giving at most about `target` intervals over `span`,
/// and the number of decimals its labels need.
fn nice_step(span: f64, target: usize) -> (f64, i32) {
    let raw = span / target as f64;
    let exp = raw.log10().floor();
    let base = 10f64.powf(exp);
    let mantissa = raw / base;
    // The slack keeps 2.5e-5 / 1e-5 = 2.5000000000000004 at 2.5.
    let slack = 1.0 + 1e-9;
    let (m, extra) = if mantissa <= slack {
        (1.0, 0)
    } else if mantissa <= 2.0 * slack {
        (2.0, 0)
    } else if mantissa <= 2.5 * slack {
        (2.5, 1)
    } else if mantissa <= 5.0 * slack {
        (5.0, 0)
    } else {
        (10.0, 0)
    };
    let step = m * base;
    let exp_step = if m >= 10.0 { exp + 1.0 } else { exp };
    let decimals = ((-exp_step) as i32 + extra).max(0);
    (step, decimals)
}

/// Linear ticks at multiples of a nice step inside `[lo, hi]`, with labels.
fn linear_ticks(lo: f64, hi: f64, target: usize) -> Vec<(f64, String)> {
    let (step, decimals) = nice_step(hi - lo, target);
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    // Resolvable ranges give about `target` steps; anything else is a bug, not a reason to loop.
    if !(step > 0.0 && step.is_finite()) || last.saturating_sub(first) > 1000 {
        return Vec::new();
    }
    let magnitude = lo.abs().max(hi.abs());
    let scientific = !(1e-3..1e6).contains(&magnitude);
    let mut ticks = Vec::new();
    for k in first..=last {
        // Multiples of the step from integers, so there is no accumulated rounding and 0 is 0.
        let v = k as f64 * step;
        let label = if scientific {
            format_scientific(v, step)
        } else {
            format_fixed(v, decimals)
        };
        ticks.push((v, label));
    }
    ticks
}

/// `v` with `decimals` decimals and a typographic minus.
fn format_fixed(v: f64, decimals: i32) -> String {
    let d = usize::try_from(decimals).unwrap_or(0);
    let s = format!("{v:.d$}");
    minus(&s)
}

/// `v` as `me±k` text (`2.5e−5`) with the fewest mantissa digits that give `v` back to within
/// a millionth of the tick step.
fn format_scientific(v: f64, step: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let exp = v.abs().log10().floor();
    let scale = 10f64.powf(exp);
    let mantissa = v / scale;
    let mut text = format!("{mantissa:.6}");
    for digits in 0..=6usize {
        let candidate = format!("{mantissa:.digits$}");
        let back: f64 = candidate.parse().unwrap_or(f64::NAN);
        if (back * scale - v).abs() <= 1e-6 * step {
            text = candidate;
            break;
        }
    }
    minus(&format!("{text}e{}", exp as i64))
}

/// Replaces ASCII hyphen-minus signs by the typographic minus sign U+2212.
fn minus(s: &str) -> String {
    s.replace('-', "\u{2212}")
}

/// `10` with a superscript exponent, e.g. `10⁻³`.
fn power_of_ten(k: i64) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::from("10");
    if k < 0 {
        s.push('⁻');
    }
    for c in k.unsigned_abs().to_string().chars() {
        let d = c.to_digit(10).unwrap_or(0) as usize;
        s.push(SUP[d]);
    }
    s
}

/// The label of `m × 10^k` (`m` in 1..=9): plain decimals for 10⁻³ ≤ value ≤ 10⁴, a power of ten
/// otherwise.
fn log_label(m: u32, k: i64) -> String {
    if (-3..=4).contains(&k) {
        let v = f64::from(m) * 10f64.powi(k as i32);
        let decimals = usize::try_from(-k).unwrap_or(0);
        format!("{v:.decimals$}")
    } else if m == 1 {
        power_of_ten(k)
    } else {
        format!("{m}×{}", power_of_ten(k))
    }
}

/// Log ticks: decades (thinned to about `target`) with minor lines at 2..9 when there are a few
/// decades; 1-2-5 mantissas when the range spans less than about two decades; plain linear ticks
/// when it spans less than a factor of four.
fn log_ticks(map: &AxisMap, target: usize) -> Ticks {
    let (lo, hi) = (map.t_low, map.t_high);
    let eps = 1e-9 * (hi - lo);
    let in_range = |t: f64| t >= lo - eps && t <= hi + eps;
    let k_first = (lo - eps).floor() as i64;
    let k_last = (hi + eps).ceil() as i64;
    let decades: Vec<i64> = (k_first..=k_last).filter(|&k| in_range(k as f64)).collect();

    if decades.len() >= 3 {
        let stride = decades.len().div_ceil(target).max(1);
        let mut major = Vec::new();
        let mut minor = Vec::new();
        for &k in &decades {
            if k.rem_euclid(stride as i64) == 0 {
                major.push((k as f64, log_label(1, k)));
            } else {
                minor.push(k as f64);
            }
        }
        if stride == 1 && decades.len() <= 8 {
            for k in k_first..=k_last {
                for m in 2..=9u32 {
                    let t = k as f64 + f64::from(m).log10();
                    if in_range(t) {
                        minor.push(t);
                    }
                }
            }
        }
        if major.len() >= 2 {
            return Ticks { major, minor };
        }
    }

    if hi - lo >= 4f64.log10() {
        let mut major = Vec::new();
        let mut minor = Vec::new();
        for k in k_first..=k_last {
            for m in 1..=9u32 {
                let t = k as f64 + f64::from(m).log10();
                if !in_range(t) {
                    continue;
                }
                if matches!(m, 1 | 2 | 5) {
                    major.push((t, log_label(m, k)));
                } else {
                    minor.push(t);
                }
            }
        }
        if major.len() >= 2 {
            return Ticks { major, minor };
        }
    }

    // Less than a factor of four: linear ticks in value space, placed on the log axis.
    let major = linear_ticks(map.low, map.high, target.min(5))
        .into_iter()
        .filter(|(v, _)| *v > 0.0)
        .filter_map(|(v, label)| {
            let t = v.log10();
            in_range(t).then_some((t, label))
        })
        .collect();
    Ticks {
        major,
        minor: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(scale: Scale, low: f64, high: f64) -> AxisMap {
        let axis = Axis {
            label: "v (–)".into(),
            scale,
            range: Some((low, high)),
        };
        AxisMap::resolve(&axis, std::iter::empty(), 0, AxisId::X).unwrap()
    }

    fn labels(t: &Ticks) -> Vec<&str> {
        t.major.iter().map(|(_, l)| l.as_str()).collect()
    }

    fn close(a: (f64, f64), b: (f64, f64)) -> bool {
        (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12
    }

    #[test]
    fn linear_ticks_are_round_multiples() {
        let t = Ticks::new(&map(Scale::Linear, -0.05, 1.05), 6);
        assert_eq!(labels(&t), ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
        let t = Ticks::new(&map(Scale::Linear, -3.0, 3.0), 6);
        assert_eq!(
            labels(&t),
            ["\u{2212}3", "\u{2212}2", "\u{2212}1", "0", "1", "2", "3"]
        );
        let t = Ticks::new(&map(Scale::Linear, 0.0, 1e-4), 4);
        assert_eq!(
            labels(&t),
            [
                "0",
                "2.5e\u{2212}5",
                "5e\u{2212}5",
                "7.5e\u{2212}5",
                "1e\u{2212}4"
            ]
        );
    }

    #[test]
    fn log_ticks_by_span() {
        let t = Ticks::new(&map(Scale::Log10, 1e-3, 1e3), 8);
        assert_eq!(
            labels(&t),
            ["0.001", "0.01", "0.1", "1", "10", "100", "1000"]
        );
        assert!(t.minor.len() > 20);
        let t = Ticks::new(&map(Scale::Log10, 1e-12, 1e12), 6);
        assert_eq!(labels(&t), ["10⁻¹⁰", "10⁻⁵", "1", "10⁵", "10¹⁰"]);
        let t = Ticks::new(&map(Scale::Log10, 0.3, 30.0), 8);
        assert_eq!(labels(&t), ["0.5", "1", "2", "5", "10", "20"]);
        let t = Ticks::new(&map(Scale::Log10, 2.0, 5.0), 8);
        assert_eq!(labels(&t), ["2", "3", "4", "5"]);
    }

    #[test]
    fn auto_ranges() {
        // Hand-computed from the rules in the doc comment of `auto_range`.
        assert!(close(
            auto_range(Scale::Linear, [3.0].into_iter()),
            (2.7, 3.3)
        ));
        assert!(close(
            auto_range(Scale::Linear, [0.0, 0.0].into_iter()),
            (-1.0, 1.0)
        ));
        assert!(close(
            auto_range(Scale::Log10, [2.0].into_iter()),
            (1.5, 2.5)
        ));
        assert!(close(
            auto_range(Scale::Linear, std::iter::empty()),
            (0.0, 1.0)
        ));
        assert!(close(
            auto_range(Scale::Linear, [0.0, 10.0].into_iter()),
            (-0.4, 10.4)
        ));
    }
}
