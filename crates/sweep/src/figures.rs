//! Panels for the pipeline's results, built on [`crate::plot`]: force–deflection with its fit,
//! damping with its fit, natural-frequency backbones, frequency-response curves and spectra. The
//! paper's multi-panel figures (`cargo xtask reproduce`) and `wheelrail run` both assemble these.

use crate::plot::{Axis, LegendPosition, Marker, Panel, Scale, Series, SeriesColor, SeriesStyle};
use crate::report::CharacterizeReport;
use crate::response::{BackboneReport, FrcReport};

/// A law y = coefficient · z^exponent + offset (z in m): the paper's published laws (Tables 2–3)
/// drawn beside ours, and our fitted ones.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PublishedLaw {
    /// Coefficient.
    pub coefficient: f64,
    /// Exponent.
    pub exponent: f64,
    /// Offset.
    pub offset: f64,
}

/// One case on a characteristic panel.
#[derive(Clone, Copy, Debug)]
pub struct CharacteristicCase<'a> {
    /// Legend label (e.g. "σ = 0.4 µm").
    pub label: &'a str,
    /// The computed characteristic.
    pub report: &'a CharacterizeReport,
    /// The paper's law for the same case, if published.
    pub published: Option<PublishedLaw>,
}

const UM: f64 = 1e6;

fn deflection_range_m(report: &CharacterizeReport) -> (f64, f64) {
    let first = report.curve.first().map_or(1e-7, |p| p.deflection_m);
    let last = report.curve.last().map_or(1e-6, |p| p.deflection_m);
    (first, last)
}

/// The y quantity of a characteristic panel: its axis, the factor from SI to the axis unit, and
/// the symbol of its law's exponent.
struct Quantity {
    axis: Axis,
    scale: f64,
    symbol: &'static str,
}

impl Quantity {
    /// A law y = coefficient · z^exponent + offset (z in m) sampled over [lo, hi] for the axis.
    fn law(&self, label: &str, p: PublishedLaw, lo_m: f64, hi_m: f64) -> Series {
        let scale = self.scale;
        Series::sampled(
            format!("{label} {} = {:.3}", self.symbol, p.exponent),
            lo_m * UM,
            hi_m * UM,
            40,
            Scale::Log10,
            move |z_um| (p.coefficient * (z_um / UM).powf(p.exponent) + p.offset) * scale,
        )
    }
}

/// One quantity of the characteristic curve against deflection on log–log axes: the computed
/// points, our fitted law (solid) and the paper's law (dotted), one colour per case.
fn characteristic_panel(
    title: &str,
    q: Quantity,
    cases: &[CharacteristicCase<'_>],
    value: impl Fn(&crate::report::CurvePointReport) -> f64,
    label: impl Fn(&CharacteristicCase<'_>) -> String,
    fit: impl Fn(&CharacterizeReport) -> Option<PublishedLaw>,
) -> Panel {
    let mut panel = Panel::new(title, Axis::log10("deflection z_a (µm)"), q.axis.clone());
    for (i, c) in cases.iter().enumerate() {
        let color = SeriesColor::Palette(i);
        let pts = c
            .report
            .curve
            .iter()
            .map(|p| (p.deflection_m * UM, value(p) * q.scale))
            .collect();
        panel = panel.with_series(Series::computed(label(c), pts).with_color(color));
        let (lo, hi) = deflection_range_m(c.report);
        if let Some(law) = fit(c.report) {
            panel = panel.with_series(q.law("fit", law, lo, hi).with_color(color));
        }
        if let Some(p) = c.published {
            panel = panel.with_series(
                q.law("paper", p, lo, hi)
                    .with_style(SeriesStyle::Dotted)
                    .with_color(color),
            );
        }
    }
    panel
}

/// Force against deflection (Fig. 5): computed points, our fitted k z^α (solid), and the paper's
/// published law (dotted) over the same deflections.
pub fn force_deflection_panel(title: &str, cases: &[CharacteristicCase<'_>]) -> Panel {
    let q = Quantity {
        axis: Axis::log10("contact force F_k (kN)"),
        scale: 1e-3,
        symbol: "α",
    };
    characteristic_panel(
        title,
        q,
        cases,
        |p| p.force_n,
        |c| c.label.to_owned(),
        |r| {
            let f = &r.stiffness_fit;
            Some(PublishedLaw {
                coefficient: f.k,
                exponent: f.alpha,
                offset: 0.0,
            })
        },
    )
    .with_legend(LegendPosition::UpperLeft)
}

/// Total damping against deflection (Fig. 6): computed C_t points, our fitted c z^n + b where it
/// exists (solid) and the paper's Table 3 law (dotted).
pub fn damping_panel(title: &str, cases: &[CharacteristicCase<'_>]) -> Panel {
    let q = Quantity {
        axis: Axis::log10("total damping C_t (N·s/m)"),
        scale: 1.0,
        symbol: "n",
    };
    characteristic_panel(
        title,
        q,
        cases,
        |p| p.damping_n_s_per_m,
        |c| format!("{} ({})", c.label, c.report.damping_model),
        |r| {
            r.damping_fit.as_ref().map(|d| PublishedLaw {
                coefficient: d.c,
                exponent: d.n,
                offset: d.b,
            })
        },
    )
    .with_legend(LegendPosition::OutsideRight)
}

/// Natural frequency against initial displacement (Fig. 7): Eq. 36 as lines and the numerical
/// backbone as points, one colour per case.
pub fn backbone_panel(title: &str, cases: &[(&str, &BackboneReport)]) -> Panel {
    let mut panel = Panel::new(
        title,
        Axis::linear("initial displacement Z0 (–)"),
        Axis::linear("natural frequency Ω0 (–)"),
    )
    .with_legend(LegendPosition::LowerLeft);
    for (i, (label, b)) in cases.iter().enumerate() {
        let color = SeriesColor::Palette(i);
        let mms: Vec<(f64, f64)> = b.points.iter().map(|p| (p.z0, p.omega0_mms)).collect();
        panel = panel.with_series(Series::line(format!("{label}, Eq. 36"), mms).with_color(color));
        let num: Vec<(f64, f64)> = b
            .points
            .iter()
            .filter_map(|p| p.omega0_numerical.map(|w| (p.z0, w)))
            .collect();
        if !num.is_empty() {
            panel = panel.with_series(
                Series::points(format!("{label}, numerical"), num)
                    .with_color(color)
                    .with_symbol(crate::plot::Shape::Circle, false),
            );
        }
    }
    panel
}

/// The series of one sweep: the line through every point, and its symbols on at most about 30
/// of them (a symbol per point of a 121-point sweep would bury the curve).
pub fn sweep_series(
    label: &str,
    pts: Vec<(f64, f64)>,
    up: bool,
    color: SeriesColor,
) -> Vec<Series> {
    let stride = pts.len().div_ceil(30).max(1);
    // offset the down sweep's symbols by half a stride so the two sets do not sit on each other
    let start = if up { 0 } else { stride / 2 };
    let thinned: Vec<(f64, f64)> = pts.iter().copied().skip(start).step_by(stride).collect();
    let (style, symbols) = if up {
        (SeriesStyle::Line, Series::sweep_up("", thinned))
    } else {
        (SeriesStyle::Dotted, Series::sweep_down("", thinned))
    };
    vec![
        Series::new(label, pts, style).with_color(color),
        symbols.with_style(SeriesStyle::Points).with_color(color),
    ]
}

/// Frequency response (Figs. 9–11): per case the up sweep (solid, ▲) and the down sweep (dotted,
/// ▽) of S1 against Ω, in one colour, with the jump points marked.
pub fn frc_panel(title: &str, cases: &[(&str, &FrcReport)]) -> Panel {
    let mut panel = Panel::new(
        title,
        Axis::linear("excitation frequency Ω (–)"),
        Axis::linear("first-harmonic amplitude S1 (–)"),
    )
    .with_legend(LegendPosition::OutsideRight);
    for (i, (label, r)) in cases.iter().enumerate() {
        let color = SeriesColor::Palette(i);
        let curve = |pts: &[wheelrail_dynamics::SweepPoint]| -> Vec<(f64, f64)> {
            // a point without harmonics (contact loss) breaks the line
            pts.iter()
                .map(|p| (p.omega, p.s1.unwrap_or(f64::NAN)))
                .collect()
        };
        panel = panel
            .with_all_series(sweep_series(label, curve(&r.sweep.up), true, color))
            .with_all_series(sweep_series("", curve(&r.sweep.down), false, color));
        for j in &r.sweep.jumps {
            use wheelrail_dynamics::{Direction, JumpKind};
            let first = match (j.sweep, j.kind) {
                (Direction::Up, JumpKind::Rise) => r.sweep.jump_up_omega,
                (Direction::Down, JumpKind::Fall) => r.sweep.jump_down_omega,
                _ => None,
            };
            if first.is_some_and(|w| (w - j.omega).abs() < 1e-12) {
                let m = match j.kind {
                    wheelrail_dynamics::JumpKind::Rise => Marker::jump_up(j.omega, j.s1_after),
                    wheelrail_dynamics::JumpKind::Fall => Marker::jump_down(j.omega, j.s1_after),
                };
                // black, so all cases share one legend entry per kind
                panel = panel.with_marker(m.with_color(SeriesColor::BLACK));
            }
        }
        if r.contact_loss_points > 0 {
            panel = panel.with_note(format!(
                "{label}: {} points lost contact (1 + Z ≤ 0)",
                r.contact_loss_points
            ));
        }
    }
    let black = SeriesColor::BLACK;
    panel
        .with_series(Series::sweep_up("sweep up", vec![]).with_color(black))
        .with_series(Series::sweep_down("sweep down", vec![]).with_color(black))
}

/// Frequency response with harmonic balance (Figs. 9–11 overlaid, issue 6): per case the
/// harmonic-balance branch as lines (stable solid, unstable dashed), the time-integration sweeps
/// as symbols on top (▲ up, ▽ down), and the folds marked ✕.
pub fn frc_hb_panel(
    title: &str,
    cases: &[(&str, &FrcReport, Option<&crate::response::HbReport>)],
) -> Panel {
    let mut panel = Panel::new(
        title,
        Axis::linear("excitation frequency Ω (–)"),
        Axis::linear("first-harmonic amplitude S1 (–)"),
    )
    .with_legend(LegendPosition::OutsideRight);
    for (i, (label, r, hb)) in cases.iter().enumerate() {
        let color = SeriesColor::Palette(i);
        let symbols = |pts: &[wheelrail_dynamics::SweepPoint], up: bool| {
            let v: Vec<(f64, f64)> = pts
                .iter()
                .map(|p| (p.omega, p.s1.unwrap_or(f64::NAN)))
                .collect();
            let mut s = sweep_series("", v, up, color);
            // symbols only: the branch carries the line
            s.remove(0);
            s
        };
        match hb {
            Some(hb) => {
                let segments = hb
                    .branch
                    .iter()
                    .map(|p| p.segment)
                    .max()
                    .map_or(0, |m| m + 1);
                for k in 0..segments {
                    let pts = hb
                        .branch
                        .iter()
                        .filter(|p| p.segment == k)
                        .map(|p| (p.omega, p.s1, p.stable));
                    let name = if k == 0 { *label } else { "" };
                    panel = panel.with_all_series(Series::branch(name, pts, color));
                }
                for f in &hb.folds {
                    panel = panel
                        .with_marker(Marker::fold(f.omega, f.s1).with_color(SeriesColor::BLACK));
                }
                panel = panel
                    .with_all_series(symbols(&r.sweep.up, true))
                    .with_all_series(symbols(&r.sweep.down, false));
            }
            None => {
                panel = panel
                    .with_all_series(sweep_series(
                        label,
                        r.sweep
                            .up
                            .iter()
                            .map(|p| (p.omega, p.s1.unwrap_or(f64::NAN)))
                            .collect(),
                        true,
                        color,
                    ))
                    .with_all_series(sweep_series(
                        "",
                        r.sweep
                            .down
                            .iter()
                            .map(|p| (p.omega, p.s1.unwrap_or(f64::NAN)))
                            .collect(),
                        false,
                        color,
                    ));
            }
        }
        if r.contact_loss_points > 0 {
            panel = panel.with_note(format!(
                "{label}: {} sweep points lost contact (1 + Z ≤ 0)",
                r.contact_loss_points
            ));
        }
    }
    let black = SeriesColor::BLACK;
    panel
        .with_series(Series::stable("HB stable", vec![]).with_color(black))
        .with_series(Series::unstable("HB unstable", vec![]).with_color(black))
        .with_series(
            Series::sweep_up("sweep up", vec![])
                .with_color(black)
                .with_style(SeriesStyle::Points),
        )
        .with_series(
            Series::sweep_down("sweep down", vec![])
                .with_color(black)
                .with_style(SeriesStyle::Points),
        )
}
