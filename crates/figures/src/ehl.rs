//! The classic EHL figure of a film (pressure and film profiles) and its dynamic stiffness
//! against frequency.

use wheelrail_plot::{Axis, Figure, LegendPosition, Panel, Series, SeriesColor, SeriesStyle};
use wheelrail_sweep::ehl::EhlReport;

fn line(label: &str, pts: Vec<(f64, f64)>, color: usize) -> Series {
    Series::new(label, pts, SeriesStyle::Line).with_color(SeriesColor::Palette(color))
}

/// Four panels: the pressure and film profiles, and K′, K″ and the loss factors against Ω.
pub fn ehl_figure(r: &EhlReport) -> Figure {
    let p = &r.profiles;
    let xy =
        |v: &[f64]| -> Vec<(f64, f64)> { p.x.iter().copied().zip(v.iter().copied()).collect() };
    let title = format!(
        "EHL line contact, M = {:.4}, L = {:.4}: H_c = {:.4}, H_min = {:.4} (Moes' units; Moes' formula {:.4})",
        r.moes_m, r.moes_l, r.central_film, r.minimum_film, r.moes_formula_central_film
    );
    let pressure = Panel::new(
        "(a) pressure",
        Axis::linear("X = x/b (–)"),
        Axis::linear("P = p/p_h (–)"),
    )
    .with_series(line("pressure", xy(&p.pressure), 0))
    .with_legend(LegendPosition::UpperLeft);
    let pressure = match &r.spike {
        Some(s) => pressure.with_note(format!(
            "pressure spike at X = {:.3}, P = {:.3}",
            s.x, s.pressure
        )),
        None => pressure,
    };
    let film = Panel::new(
        "(b) film",
        Axis::linear("X = x/b (–)"),
        Axis::log10("H = h R/b² (–)"),
    )
    .with_series(line("film", xy(&p.film), 1))
    .with_legend(LegendPosition::UpperRight);
    let omega: Vec<f64> = r
        .dynamic_stiffness
        .iter()
        .map(|d| d.dimensionless.omega)
        .collect();
    let of = |f: &dyn Fn(&wheelrail_ehl::DynamicPoint) -> f64| -> Vec<(f64, f64)> {
        r.dynamic_stiffness
            .iter()
            .zip(&omega)
            .map(|(d, w)| (*w, f(&d.dimensionless)))
            .collect()
    };
    let style = if omega.len() > 12 {
        SeriesStyle::Line
    } else {
        SeriesStyle::LineAndPoints
    };
    let stiffness = Panel::new(
        "(c) mutual approach: K′ and K″",
        Axis::log10("Ω = ω b/u_m (–)"),
        Axis::linear("stiffness per unit approach (–)"),
    )
    .with_series(
        Series::new("K′", of(&|d| d.approach.storage), style).with_color(SeriesColor::Palette(0)),
    )
    .with_series(
        Series::new("K″", of(&|d| d.approach.loss), style).with_color(SeriesColor::Palette(1)),
    )
    .with_note(format!("elastic reference at {} b", r.elastic_reference_b))
    .with_legend(LegendPosition::OutsideRight);
    let loss = Panel::new(
        "(d) loss factor K″/K′",
        Axis::log10("Ω = ω b/u_m (–)"),
        Axis::linear("loss factor (–)"),
    )
    .with_series(
        Series::new("mutual approach", of(&|d| d.approach.loss_factor), style)
            .with_color(SeriesColor::Palette(0)),
    )
    .with_series(
        Series::new("central film", of(&|d| d.film.loss_factor), style)
            .with_color(SeriesColor::Palette(2)),
    )
    .with_legend(LegendPosition::OutsideRight);
    let mut f = Figure::grid(title, 2, 2)
        .with_panel(pressure)
        .with_panel(film);
    if !omega.is_empty() {
        f = f.with_panel(stiffness).with_panel(loss);
    }
    f
}
