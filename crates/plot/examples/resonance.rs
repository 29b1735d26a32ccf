//! A figure from a declarative description: the resonance curves of a damped linear oscillator,
//! rendered to SVG (in memory) and PNG (in the system's temporary directory), with one bad data
//! point to show that data never make rendering fail.
//!
//! `cargo run --release -p wheelrail-plot --example resonance`
//!
//! The figure is plain data: it is also printed as JSON (its first lines), the form in which a
//! results folder keeps it beside the numbers it shows. Exits with an error when rendering fails
//! or the bad point goes unreported.

use std::process::ExitCode;

use wheelrail_plot::{
    Axis, Figure, Marker, Panel, Scale, Series, SeriesColor, render_png, render_svg_string,
};

fn main() -> ExitCode {
    let amplitude =
        |zeta: f64, w: f64| 1.0 / ((1.0 - w * w).powi(2) + (2.0 * zeta * w).powi(2)).sqrt();
    let mut panel = Panel::new(
        "x'' + 2ζx' + x = cos Ωt",
        Axis::linear("Ω (–)"),
        Axis::log10("amplitude (–)"),
    );
    for (i, zeta) in [0.05, 0.1, 0.2].into_iter().enumerate() {
        let series = Series::sampled(format!("ζ = {zeta}"), 0.2, 2.0, 200, Scale::Linear, |w| {
            amplitude(zeta, w)
        });
        panel = panel.with_series(series.with_color(SeriesColor::Palette(i)));
    }
    // Computed points, one of them not a number: drawn without it, and reported.
    let computed = vec![
        (0.5, amplitude(0.1, 0.5)),
        (1.0, f64::NAN),
        (1.5, amplitude(0.1, 1.5)),
    ];
    let peak = (1.0 - 2.0 * 0.1f64.powi(2)).sqrt();
    panel = panel
        .with_series(
            Series::computed("computed (ζ = 0.1)", computed).with_color(SeriesColor::BLACK),
        )
        .with_marker(Marker::fold(peak, amplitude(0.1, peak)))
        .with_note("peak at Ω = √(1 − 2ζ²)");
    let figure = Figure::grid("Resonance of a damped linear oscillator", 1, 1).with_panel(panel);

    let (svg, report) = match render_svg_string(&figure) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    println!(
        "SVG: {} bytes, starts {:?}",
        svg.len(),
        &svg[..svg.len().min(40)]
    );
    let warnings = report.warnings();
    for w in &warnings {
        println!("warning: {w}");
    }
    let png = std::env::temp_dir().join(format!(
        "wheelrail-plot-resonance-{}.png",
        std::process::id()
    ));
    if let Err(e) = render_png(&figure, &png) {
        eprintln!("error: {e}");
        return ExitCode::FAILURE;
    }
    let bytes = std::fs::metadata(&png).map(|m| m.len()).unwrap_or(0);
    println!("PNG: {bytes} bytes at {}", png.display());
    let _ = std::fs::remove_file(&png);
    match serde_json::to_string_pretty(&figure) {
        Ok(json) => {
            println!("JSON description ({} bytes), first lines:", json.len());
            for line in json.lines().take(8) {
                println!("  {line}");
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    }
    if !svg.contains("<svg") || bytes == 0 || warnings.is_empty() {
        eprintln!("FAILED: an SVG, a PNG and a warning for the NaN point were expected");
        return ExitCode::FAILURE;
    }
    println!("\nall checks passed");
    ExitCode::SUCCESS
}
