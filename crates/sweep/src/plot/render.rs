//! Drawing a [`Figure`] with plotters: validation, data preparation in plot coordinates, layout,
//! and the SVG and PNG entry points.

use std::path::Path;
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::prelude::{
    BitMapBackend, ChartBuilder, Circle, DrawingArea, DrawingAreaErrorKind, DrawingBackend,
    IntoDrawingArea, PathElement, Polygon, Rectangle, SVGBackend,
};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{
    Color, FontDesc, FontFamily, FontStyle, RGBColor, ShapeStyle, TextStyle, register_font,
};

use super::error::{
    AxisId, PanelReport, PlotError, PlotItem, RenderReport, SkipReason, SkippedPoints,
};
use super::model::{Figure, LegendPosition, Marker, Panel, Scale, SeriesColor, Shape, Stroke};
use super::ticks::{AxisMap, MAX_ABS_COORDINATE, Ticks};

/// Largest accepted image side, in pixels.
pub const MAX_SIZE_PX: u32 = 16_384;
/// Largest accepted series line width, in pixels.
pub const MAX_LINE_WIDTH_PX: u32 = 20;
/// Smallest panel cell, `(width, height)` in pixels, that the layout can draw in.
pub const MIN_CELL_PX: (u32, u32) = (200, 150);
/// Smallest plot area (inside the axes), `(width, height)` in pixels, left after the panel's
/// title, notes, tick labels and margins.
pub const MIN_PLOT_PX: (f64, f64) = (60.0, 40.0);

/// DejaVu Sans 2.37 (Bitstream Vera derivative, free licence: crates/sweep/assets/fonts/LICENSE-DejaVu.txt),
/// embedded so that rendering never depends on the fonts of the machine.
static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded font as plotters' `sans-serif` family, once per process.
fn ensure_font() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED
        .get_or_init(|| register_font("sans-serif", FontStyle::Normal, DEJAVU_SANS).is_ok());
    if ok { Ok(()) } else { Err(PlotError::Font) }
}

fn drawing_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> PlotError {
    PlotError::Drawing {
        message: e.to_string(),
    }
}

/// Renders `figure` as SVG text. Text is emitted as `<text>` elements (font family
/// `sans-serif`); the layout uses the metrics of the embedded DejaVu Sans.
///
/// # Errors
/// [`PlotError`] for an invalid figure description (size, layout, ranges, axis labels, widths).
/// Bad data never fail: see [`RenderReport::skipped`].
pub fn render_svg_string(figure: &Figure) -> Result<(String, RenderReport), PlotError> {
    validate(figure)?;
    ensure_font()?;
    let mut svg = String::new();
    let report = {
        let root = SVGBackend::with_string(&mut svg, figure.size_px).into_drawing_area();
        let report = draw_figure(&root, figure)?;
        root.present().map_err(drawing_error)?;
        report
    };
    Ok((svg, report))
}

/// Renders `figure` to an SVG file at `path` (byte-identical output for an identical figure).
///
/// # Errors
/// As [`render_svg_string`], plus [`PlotError::Io`] when the file cannot be written.
pub fn render_svg(figure: &Figure, path: &Path) -> Result<RenderReport, PlotError> {
    let (svg, report) = render_svg_string(figure)?;
    std::fs::write(path, svg).map_err(|e| PlotError::Io {
        path: path.to_path_buf(),
        kind: e.kind(),
        message: e.to_string(),
    })?;
    Ok(report)
}

/// Renders `figure` to a PNG file at `path` (RGB, `size_px` pixels, text rasterised from the
/// embedded DejaVu Sans).
///
/// # Errors
/// As [`render_svg_string`], plus [`PlotError::Drawing`] when the file cannot be encoded or
/// written (plotters reports both through its drawing error).
pub fn render_png(figure: &Figure, path: &Path) -> Result<RenderReport, PlotError> {
    validate(figure)?;
    ensure_font()?;
    let root = BitMapBackend::new(path, figure.size_px).into_drawing_area();
    let report = draw_figure(&root, figure)?;
    root.present().map_err(drawing_error)?;
    Ok(report)
}

// ---------------------------------------------------------------------------------------------
// Validation

fn validate(figure: &Figure) -> Result<(), PlotError> {
    let (w, h) = figure.size_px;
    if w == 0 || h == 0 {
        return Err(PlotError::InvalidSize {
            width_px: w,
            height_px: h,
            reason: "both sides must be at least 1 px",
        });
    }
    if w > MAX_SIZE_PX || h > MAX_SIZE_PX {
        return Err(PlotError::InvalidSize {
            width_px: w,
            height_px: h,
            reason: "a side exceeds MAX_SIZE_PX",
        });
    }
    let layout = figure.layout;
    let bad_layout = |reason| PlotError::InvalidLayout {
        rows: layout.rows,
        cols: layout.cols,
        panels: figure.panels.len(),
        reason,
    };
    if layout.rows == 0 || layout.cols == 0 {
        return Err(bad_layout("rows and cols must be at least 1"));
    }
    let cells = layout.rows.checked_mul(layout.cols);
    if cells.is_none_or(|c| c < figure.panels.len()) {
        return Err(bad_layout("more panels than grid cells"));
    }
    let cell_w = u64::from(w) / layout.cols as u64;
    let cell_h = u64::from(h) / layout.rows as u64;
    if cell_w < u64::from(MIN_CELL_PX.0) || cell_h < u64::from(MIN_CELL_PX.1) {
        return Err(bad_layout("grid cells are smaller than MIN_CELL_PX"));
    }
    for (p, panel) in figure.panels.iter().enumerate() {
        check_axis_label(&panel.x.label, p, AxisId::X)?;
        check_axis_label(&panel.y.label, p, AxisId::Y)?;
        for (s, series) in panel.series.iter().enumerate() {
            if series.width == 0 || series.width > MAX_LINE_WIDTH_PX {
                return Err(PlotError::InvalidSeries {
                    panel: p,
                    series: s,
                    field: "width",
                    value: f64::from(series.width),
                    reason: "line width must be 1..=MAX_LINE_WIDTH_PX px",
                });
            }
        }
    }
    Ok(())
}

/// An axis label must end with a non-empty unit in parentheses: "Ω (–)", "z_a (µm)".
fn check_axis_label(label: &str, panel: usize, axis: AxisId) -> Result<(), PlotError> {
    let bad = |reason| PlotError::InvalidAxisLabel {
        panel,
        axis,
        label: label.to_string(),
        reason,
    };
    let trimmed = label.trim_end();
    let Some(body) = trimmed.strip_suffix(')') else {
        return Err(bad(
            "must end with the unit in parentheses, e.g. \"z_a (µm)\" or \"Ω (–)\"",
        ));
    };
    let Some(open) = body.rfind('(') else {
        return Err(bad(
            "must end with the unit in parentheses, e.g. \"z_a (µm)\" or \"Ω (–)\"",
        ));
    };
    if body[open + 1..].trim().is_empty() {
        return Err(bad(
            "the unit in parentheses is empty; use \"(–)\" for dimensionless",
        ));
    }
    if body[..open].trim().is_empty() {
        return Err(bad("the quantity before the unit is missing"));
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Data preparation (plot coordinates, clipping, skip accounting)

/// One series ready to draw: clipped polylines and in-range symbols, in plot coordinates.
struct PreparedSeries {
    label: String,
    color: RGBColor,
    width: u32,
    stroke: Option<Stroke>,
    symbol: Option<(Shape, bool)>,
    lines: Vec<Vec<(f64, f64)>>,
    symbols: Vec<(f64, f64)>,
}

struct PreparedMarker {
    label: String,
    shape: Shape,
    color: RGBColor,
    at: Option<(f64, f64)>,
}

struct PreparedPanel {
    x: AxisMap,
    y: AxisMap,
    series: Vec<PreparedSeries>,
    markers: Vec<PreparedMarker>,
    points_drawn: usize,
}

fn rgb(c: SeriesColor) -> RGBColor {
    let (r, g, b) = c.rgb();
    RGBColor(r, g, b)
}

/// Classifies a point: its plot coordinates, or why it cannot be drawn.
fn to_plot(p: (f64, f64), xs: Scale, ys: Scale) -> Result<(f64, f64), SkipReason> {
    if !(p.0.is_finite() && p.1.is_finite()) {
        return Err(SkipReason::NonFinite);
    }
    for (v, axis) in [(p.0, AxisId::X), (p.1, AxisId::Y)] {
        if v.abs() > MAX_ABS_COORDINATE {
            return Err(SkipReason::BeyondLimit { axis });
        }
    }
    let x = AxisMap::t(xs, p.0).ok_or(SkipReason::NonPositiveOnLogAxis { axis: AxisId::X })?;
    let y = AxisMap::t(ys, p.1).ok_or(SkipReason::NonPositiveOnLogAxis { axis: AxisId::Y })?;
    Ok((x, y))
}

/// Adds `count` skipped points to the report, merging with an equal (item, reason) entry.
fn note_skip(skipped: &mut Vec<SkippedPoints>, panel: usize, item: PlotItem, reason: SkipReason) {
    if let Some(entry) = skipped
        .iter_mut()
        .find(|e| e.panel == panel && e.item == item && e.reason == reason)
    {
        entry.count += 1;
    } else {
        skipped.push(SkippedPoints {
            panel,
            item,
            reason,
            count: 1,
        });
    }
}

fn prepare_panel(
    panel: &Panel,
    index: usize,
    skipped: &mut Vec<SkippedPoints>,
) -> Result<PreparedPanel, PlotError> {
    let (xs, ys) = (panel.x.scale, panel.y.scale);

    // Drawable points of each series, as runs broken at undrawable points.
    let mut runs_per_series: Vec<Vec<Vec<(f64, f64)>>> = Vec::with_capacity(panel.series.len());
    for (s, series) in panel.series.iter().enumerate() {
        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for &p in &series.points {
            match to_plot(p, xs, ys) {
                Ok(t) => runs.last_mut().map_or((), |r| r.push(t)),
                Err(reason) => {
                    let item = PlotItem::Series {
                        index: s,
                        label: series.label.clone(),
                    };
                    note_skip(skipped, index, item, reason);
                    if runs.last().is_some_and(|r| !r.is_empty()) {
                        runs.push(Vec::new());
                    }
                }
            }
        }
        runs.retain(|r| !r.is_empty());
        runs_per_series.push(runs);
    }
    let mut marker_t: Vec<Option<(f64, f64)>> = Vec::with_capacity(panel.markers.len());
    for (m, marker) in panel.markers.iter().enumerate() {
        match to_plot((marker.x, marker.y), xs, ys) {
            Ok(t) => marker_t.push(Some(t)),
            Err(reason) => {
                let item = PlotItem::Marker {
                    index: m,
                    label: marker.label.clone(),
                };
                note_skip(skipped, index, item, reason);
                marker_t.push(None);
            }
        }
    }

    let all_points = || {
        runs_per_series
            .iter()
            .flatten()
            .flatten()
            .copied()
            .chain(marker_t.iter().flatten().copied())
    };
    let x = AxisMap::resolve(&panel.x, all_points().map(|p| p.0), index, AxisId::X)?;
    let y = AxisMap::resolve(&panel.y, all_points().map(|p| p.1), index, AxisId::Y)?;
    let rect = Rect {
        x0: x.t_low,
        x1: x.t_high,
        y0: y.t_low,
        y1: y.t_high,
    };

    let mut points_drawn = 0;
    let mut series_out = Vec::with_capacity(panel.series.len());
    for (s, (series, runs)) in panel.series.iter().zip(runs_per_series).enumerate() {
        let stroke = series.style.stroke();
        let symbol = series
            .style
            .draws_symbols()
            .then_some((series.symbol, series.filled));
        let mut lines = Vec::new();
        let mut symbols = Vec::new();
        for run in &runs {
            points_drawn += run.iter().filter(|p| rect.contains(**p)).count();
            if stroke.is_some() {
                lines.extend(clip_polyline(run, &rect));
            }
            if symbol.is_some() {
                symbols.extend(run.iter().copied().filter(|p| rect.contains(*p)));
            }
        }
        series_out.push(PreparedSeries {
            label: series.label.clone(),
            color: rgb(series.color.unwrap_or(SeriesColor::Palette(s))),
            width: series.width,
            stroke,
            symbol,
            lines,
            symbols,
        });
    }
    let markers = panel
        .markers
        .iter()
        .zip(marker_t)
        .map(|(m, t): (&Marker, _)| {
            let at = t.filter(|p| rect.contains(*p));
            points_drawn += usize::from(at.is_some());
            PreparedMarker {
                label: m.label.clone(),
                shape: m.shape,
                color: rgb(m.color.unwrap_or(SeriesColor::BLACK)),
                at,
            }
        })
        .collect();
    Ok(PreparedPanel {
        x,
        y,
        series: series_out,
        markers,
        points_drawn,
    })
}

/// An axis-aligned rectangle in plot coordinates.
#[derive(Debug, Clone, Copy)]
struct Rect {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl Rect {
    fn contains(&self, p: (f64, f64)) -> bool {
        p.0 >= self.x0 && p.0 <= self.x1 && p.1 >= self.y0 && p.1 <= self.y1
    }

    /// Liang–Barsky clipping of the segment `a → b`; `None` when it lies outside.
    fn clip(&self, a: (f64, f64), b: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let mut t0: f64 = 0.0;
        let mut t1: f64 = 1.0;
        for (p, q) in [
            (-dx, a.0 - self.x0),
            (dx, self.x1 - a.0),
            (-dy, a.1 - self.y0),
            (dy, self.y1 - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        if t0 > t1 {
            return None;
        }
        let at = |t: f64| {
            if t <= 0.0 {
                a
            } else if t >= 1.0 {
                b
            } else {
                (a.0 + t * dx, a.1 + t * dy)
            }
        };
        Some((at(t0), at(t1)))
    }
}

/// Clips a polyline to `rect`, splitting it where it leaves and re-enters.
fn clip_polyline(points: &[(f64, f64)], rect: &Rect) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    for w in points.windows(2) {
        match rect.clip(w[0], w[1]) {
            Some((p, q)) => {
                let continues = current.last().is_some_and(|l| {
                    l.0.to_bits() == p.0.to_bits() && l.1.to_bits() == p.1.to_bits()
                });
                if !continues {
                    if current.len() >= 2 {
                        out.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(p);
                }
                current.push(q);
            }
            None => {
                if current.len() >= 2 {
                    out.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() >= 2 {
        out.push(current);
    }
    out
}

/// A linear plotters coordinate over plot coordinates `t` whose grid lines are exactly our ticks:
/// labelled ("bold") ticks, and minor ("light") lines for log axes.
struct TickedAxis {
    low: f64,
    high: f64,
    major: Vec<f64>,
    minor: Vec<f64>,
}

impl TickedAxis {
    fn new(map: &AxisMap, ticks: &Ticks) -> Self {
        TickedAxis {
            low: map.t_low,
            high: map.t_high,
            major: ticks.major.iter().map(|t| t.0).collect(),
            minor: ticks.minor.clone(),
        }
    }
}

impl Ranged for TickedAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        // `low < high` holds by construction (AxisMap::resolve); the clamp keeps any stray value
        // (plotters maps only our in-range ticks and clipped data) from overflowing.
        let s = ((value - self.low) / (self.high - self.low)).clamp(-1.0, 2.0);
        let span = f64::from(limit.1) - f64::from(limit.0);
        (f64::from(limit.0) + s * span).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.minor.clone()
        } else {
            self.major.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.low..self.high
    }
}

// ---------------------------------------------------------------------------------------------
// Primitives in pixel coordinates: dashed polylines and symbols, drawn exactly as we want them
// with plotters' basic elements on the root area (whose coordinates are backend pixels).

type Px = (i32, i32);

fn round_px(p: (f64, f64)) -> Px {
    (p.0.round() as i32, p.1.round() as i32)
}

/// Cuts a pixel polyline into the "on" pieces of an `(on, off)` pattern that runs continuously
/// across its vertices.
fn dash_pattern(points: &[Px], (on, off): (f64, f64)) -> Vec<Vec<Px>> {
    let mut pieces = Vec::new();
    let mut current: Vec<Px> = Vec::new();
    let mut drawing = true;
    let mut left = on; // length left in the current on/off phase
    for w in points.windows(2) {
        let a = (f64::from(w[0].0), f64::from(w[0].1));
        let b = (f64::from(w[1].0), f64::from(w[1].1));
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let mut pos = 0.0;
        if drawing && current.is_empty() {
            current.push(round_px(a));
        }
        while len - pos > left {
            pos += left;
            let s = pos / len;
            let p = round_px((a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1)));
            if drawing {
                current.push(p);
                pieces.push(std::mem::take(&mut current));
            } else {
                current.push(p);
            }
            drawing = !drawing;
            left = if drawing { on } else { off };
        }
        left -= len - pos;
        if drawing {
            current.push(round_px(b));
        } else {
            current.clear();
        }
    }
    if drawing && current.len() >= 2 {
        pieces.push(current);
    }
    pieces
}

fn line_style(color: RGBColor, width: u32) -> ShapeStyle {
    ShapeStyle {
        color: color.to_rgba(),
        filled: false,
        stroke_width: width,
    }
}

fn fill_style(color: RGBColor) -> ShapeStyle {
    ShapeStyle {
        color: color.to_rgba(),
        filled: true,
        stroke_width: 1,
    }
}

/// Draws a pixel polyline with a stroke pattern.
fn draw_line<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    points: Vec<Px>,
    stroke: Stroke,
    color: RGBColor,
    width: u32,
    m: &Metrics,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let style = line_style(color, width);
    let pieces = match stroke {
        Stroke::Solid => vec![points],
        Stroke::Dashed => dash_pattern(&points, m.dash),
        Stroke::Dotted => dash_pattern(&points, m.dot),
    };
    for piece in pieces {
        root.draw(&PathElement::new(piece, style))
            .map_err(drawing_error)?;
    }
    Ok(())
}

/// The vertices of a polygonal symbol around `c`, with circumradius `r`.
fn polygon(shape: Shape, c: (f64, f64), r: f64) -> Vec<Px> {
    let pts: Vec<(f64, f64)> = match shape {
        // Triangles are enlarged by 1.2 so their area matches the circle's visually.
        Shape::TriangleUp => {
            let r = 1.2 * r;
            vec![(0.0, -r), (0.866 * r, 0.5 * r), (-0.866 * r, 0.5 * r)]
        }
        Shape::TriangleDown => {
            let r = 1.2 * r;
            vec![(0.0, r), (0.866 * r, -0.5 * r), (-0.866 * r, -0.5 * r)]
        }
        Shape::Square => {
            let h = 0.85 * r;
            vec![(-h, -h), (h, -h), (h, h), (-h, h)]
        }
        Shape::Diamond => {
            let r = 1.15 * r;
            vec![(0.0, -r), (r, 0.0), (0.0, r), (-r, 0.0)]
        }
        Shape::Circle | Shape::Cross => Vec::new(),
    };
    pts.into_iter()
        .map(|(dx, dy)| round_px((c.0 + dx, c.1 + dy)))
        .collect()
}

/// How a symbol is painted.
#[derive(Debug, Clone, Copy)]
struct SymbolStyle {
    shape: Shape,
    radius: f64,
    color: RGBColor,
    /// Interior colour, `None` for an outline only.
    fill: Option<RGBColor>,
    width: u32,
}

/// Draws a symbol centred on the pixel `c`.
fn draw_symbol<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    c: (f64, f64),
    s: SymbolStyle,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let outline = line_style(s.color, s.width);
    match s.shape {
        Shape::Circle => {
            let r = s.radius.round().max(1.0) as i32;
            if let Some(f) = s.fill {
                root.draw(&Circle::new(round_px(c), r, fill_style(f)))
                    .map_err(drawing_error)?;
            }
            root.draw(&Circle::new(round_px(c), r, outline))
                .map_err(drawing_error)
        }
        Shape::Cross => {
            let h = 0.8 * s.radius;
            let style = line_style(s.color, s.width.max(2));
            for (a, b) in [((-h, -h), (h, h)), ((-h, h), (h, -h))] {
                let seg = vec![
                    round_px((c.0 + a.0, c.1 + a.1)),
                    round_px((c.0 + b.0, c.1 + b.1)),
                ];
                root.draw(&PathElement::new(seg, style))
                    .map_err(drawing_error)?;
            }
            Ok(())
        }
        _ => {
            let vertices = polygon(s.shape, c, s.radius);
            if let Some(f) = s.fill {
                root.draw(&Polygon::new(vertices.clone(), fill_style(f)))
                    .map_err(drawing_error)?;
            }
            let mut closed = vertices;
            if let Some(&first) = closed.first() {
                closed.push(first);
            }
            root.draw(&PathElement::new(closed, outline))
                .map_err(drawing_error)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Layout and drawing

/// Sizes, in pixels, derived from the panel cell size: everything scales with it.
#[derive(Debug, Clone, Copy)]
struct Metrics {
    figure_title: f64,
    panel_title: f64,
    axis_label: f64,
    tick: f64,
    legend: f64,
    note: f64,
    symbol_radius: f64,
    marker_radius: f64,
    tick_len: i32,
    pad: f64,
    dash: (f64, f64),
    dot: (f64, f64),
}

impl Metrics {
    fn for_cell(cell_w: f64, cell_h: f64) -> Metrics {
        let s = (cell_w / 800.0).min(cell_h / 600.0).clamp(0.5, 3.0);
        Metrics {
            figure_title: 28.0 * s,
            panel_title: 22.0 * s,
            axis_label: 20.0 * s,
            tick: 17.5 * s,
            legend: 16.5 * s,
            note: 16.0 * s,
            symbol_radius: 4.5 * s,
            marker_radius: 8.0 * s,
            tick_len: (6.0 * s).round().max(2.0) as i32,
            pad: 10.0 * s,
            dash: (10.0 * s, 6.0 * s),
            dot: (3.0 * s, 4.0 * s),
        }
    }
}

const GRID_MAJOR: RGBColor = RGBColor(222, 222, 222);
const GRID_MINOR: RGBColor = RGBColor(240, 240, 240);
const TEXT: RGBColor = RGBColor(0, 0, 0);
const NOTE_TEXT: RGBColor = RGBColor(70, 70, 70);
const FRAME: RGBColor = RGBColor(0, 0, 0);
const LEGEND_BORDER: RGBColor = RGBColor(160, 160, 160);
const WHITE: RGBColor = RGBColor(255, 255, 255);

fn font(size: f64) -> TextStyle<'static> {
    TextStyle::from(FontDesc::new(
        FontFamily::SansSerif,
        size,
        FontStyle::Normal,
    ))
    .color(&TEXT)
}

fn text_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    style: &TextStyle,
) -> Result<(f64, f64), PlotError> {
    if text.is_empty() {
        return Ok((0.0, 0.0));
    }
    let (w, h) = area
        .estimate_text_size(text, style)
        .map_err(drawing_error)?;
    Ok((f64::from(w), f64::from(h)))
}

/// Greedy word wrap of `text` to `max_w` pixels (a single over-long word stays on its own line).
fn wrap<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    style: &TextStyle,
    max_w: f64,
) -> Result<Vec<String>, PlotError> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if !line.is_empty() && text_size(area, &candidate, style)?.0 > max_w {
            lines.push(std::mem::replace(&mut line, word.to_string()));
        } else {
            line = candidate;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    Ok(lines)
}

fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
) -> Result<RenderReport, PlotError>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(drawing_error)?;
    let (w, h) = figure.size_px;
    let (rows, cols) = (figure.layout.rows, figure.layout.cols);
    let cell_w0 = f64::from(w) / cols as f64;
    let title_probe = Metrics::for_cell(cell_w0, f64::from(h) / rows as f64);

    // Figure title.
    let mut top = 0.0;
    if !figure.title.is_empty() {
        let style = font(title_probe.figure_title);
        let (_, th) = text_size(root, &figure.title, &style)?;
        root.draw_text(
            &figure.title,
            &style.pos(Pos::new(HPos::Center, VPos::Top)),
            (
                (f64::from(w) / 2.0).round() as i32,
                (0.6 * title_probe.pad + 0.2 * th).round() as i32,
            ),
        )
        .map_err(drawing_error)?;
        top = th + 1.6 * title_probe.pad;
    }
    let cell_w = f64::from(w) / cols as f64;
    let cell_h = (f64::from(h) - top) / rows as f64;
    if cell_h < f64::from(MIN_CELL_PX.1) {
        return Err(PlotError::InvalidLayout {
            rows,
            cols,
            panels: figure.panels.len(),
            reason: "grid cells below the title are smaller than MIN_CELL_PX",
        });
    }
    let metrics = Metrics::for_cell(cell_w, cell_h);

    let mut skipped = Vec::new();
    let mut panels = Vec::with_capacity(figure.panels.len());
    for (index, panel) in figure.panels.iter().enumerate() {
        let prepared = prepare_panel(panel, index, &mut skipped)?;
        let (r, c) = (index / cols, index % cols);
        let cell = CellRect {
            x0: c as f64 * cell_w,
            y0: top + r as f64 * cell_h,
            w: cell_w,
            h: cell_h,
        };
        let legend = draw_panel(root, panel, &prepared, cell, &metrics, index)?;
        panels.push(PanelReport {
            x_range: (prepared.x.low, prepared.x.high),
            y_range: (prepared.y.low, prepared.y.high),
            points_drawn: prepared.points_drawn,
            legend,
        });
    }
    Ok(RenderReport {
        width_px: w,
        height_px: h,
        panels,
        skipped,
    })
}

#[derive(Debug, Clone, Copy)]
struct CellRect {
    x0: f64,
    y0: f64,
    w: f64,
    h: f64,
}

/// A legend line: its icon and text.
struct LegendEntry {
    label: String,
    stroke: Option<Stroke>,
    symbol: Option<(Shape, bool)>,
    color: RGBColor,
    width: u32,
    marker: bool,
}

fn draw_panel<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panel: &Panel,
    prepared: &PreparedPanel,
    cell: CellRect,
    m: &Metrics,
    index: usize,
) -> Result<LegendPosition, PlotError>
where
    DB::ErrorType: 'static,
{
    let (img_w, img_h) = root.dim_in_pixel();
    let (img_w, img_h) = (f64::from(img_w), f64::from(img_h));
    let crowded = |used_px: f64, available_px: f64, reason| PlotError::PanelTooCrowded {
        panel: index,
        used_px,
        available_px,
        reason,
    };

    // Header: panel title and wrapped notes.
    let title_style = font(m.panel_title);
    let note_style = font(m.note).color(&NOTE_TEXT);
    let mut y = cell.y0 + 1.2 * m.pad;
    let cx = (cell.x0 + cell.w / 2.0).round() as i32;
    if !panel.title.is_empty() {
        let (_, th) = text_size(root, &panel.title, &title_style)?;
        root.draw_text(
            &panel.title,
            &title_style.pos(Pos::new(HPos::Center, VPos::Top)),
            (cx, y.round() as i32),
        )
        .map_err(drawing_error)?;
        y += th + 0.5 * m.pad;
    }
    for note in &panel.notes {
        for line in wrap(root, note, &note_style, cell.w - 4.0 * m.pad)? {
            let (_, nh) = text_size(root, &line, &note_style)?;
            root.draw_text(
                &line,
                &note_style.pos(Pos::new(HPos::Center, VPos::Top)),
                (cx, y.round() as i32),
            )
            .map_err(drawing_error)?;
            y += nh + 0.35 * m.pad;
        }
    }
    let header = y - cell.y0;
    if header > 0.45 * cell.h {
        return Err(crowded(
            header,
            cell.h,
            "the panel title and notes take more than 45 % of the panel height",
        ));
    }

    // The legend entries; a legend outside the plot takes its width from the plot.
    let entries = legend_entries(prepared);
    let show_legend = !entries.is_empty() && panel.legend != LegendPosition::Hidden;
    let outside_w = if show_legend && panel.legend == LegendPosition::OutsideRight {
        legend_box(root, &entries, m)?.0 + 0.5 * m.pad
    } else {
        0.0
    };

    // Label areas, from the tick labels they will hold.
    let tick_style = font(m.tick);
    let axis_style = font(m.axis_label);
    let (_, tick_h) = text_size(root, "0", &tick_style)?;
    let (_, axis_h) = text_size(root, "Ag", &axis_style)?;
    let label_dist = f64::from(2 * m.tick_len);
    let x_area = label_dist + tick_h + 0.6 * m.pad + axis_h;
    let top_margin = (0.5 * m.pad).max(0.7 * tick_h);
    let plot_h_est = cell.h - header - top_margin - x_area - m.pad;
    let y_target = (plot_h_est / (3.4 * m.tick)).floor().clamp(3.0, 10.0) as usize;
    let y_ticks = Ticks::new(&prepared.y, y_target);
    let mut y_label_w: f64 = 0.0;
    for (_, l) in &y_ticks.major {
        y_label_w = y_label_w.max(text_size(root, l, &tick_style)?.0);
    }
    let y_area = axis_h + 0.7 * m.pad + y_label_w + label_dist;
    let plot_w_est = cell.w - 2.0 * m.pad - y_area - 2.0 * m.tick - outside_w;
    let x_target = (plot_w_est / (6.0 * m.tick)).floor().clamp(3.0, 10.0) as usize;
    let x_ticks = Ticks::new(&prepared.x, x_target);
    let last_x_w = match x_ticks.major.last() {
        Some((_, l)) => text_size(root, l, &tick_style)?.0,
        None => 0.0,
    };
    let right_margin = m.pad.max(0.5 * last_x_w + 0.3 * m.pad);
    let left = cell.x0 + 1.0 * m.pad;
    let right = cell.x0 + cell.w - right_margin - outside_w;
    let top = cell.y0 + header + top_margin;
    let bottom = cell.y0 + cell.h - 0.8 * m.pad;
    if right - left - y_area < MIN_PLOT_PX.0 {
        return Err(crowded(
            cell.w - (right - left - y_area),
            cell.w,
            "tick labels and margins leave a plot narrower than MIN_PLOT_PX",
        ));
    }
    if bottom - top - x_area < MIN_PLOT_PX.1 {
        return Err(crowded(
            cell.h - (bottom - top - x_area),
            cell.h,
            "title, notes, labels and margins leave a plot lower than MIN_PLOT_PX",
        ));
    }
    let area = root.margin(
        top.round() as i32,
        (img_h - bottom).round() as i32,
        left.round() as i32,
        (img_w - right).round() as i32,
    );

    let x_spec = TickedAxis::new(&prepared.x, &x_ticks);
    let y_spec = TickedAxis::new(&prepared.y, &y_ticks);
    let mut chart = ChartBuilder::on(&area)
        .x_label_area_size(x_area.round() as i32)
        .y_label_area_size(y_area.round() as i32)
        .build_cartesian_2d(x_spec, y_spec)
        .map_err(drawing_error)?;
    let x_fmt = |t: &f64| x_ticks.label_of(*t);
    let y_fmt = |t: &f64| y_ticks.label_of(*t);
    chart
        .configure_mesh()
        .x_desc(panel.x.label.as_str())
        .y_desc(panel.y.label.as_str())
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .x_labels(x_ticks.major.len().max(1))
        .y_labels(y_ticks.major.len().max(1))
        .max_light_lines(10)
        .label_style(tick_style.clone())
        .axis_desc_style(axis_style.clone())
        .bold_line_style(GRID_MAJOR.stroke_width(1))
        .light_line_style(GRID_MINOR.stroke_width(1))
        .axis_style(FRAME.stroke_width(1))
        .set_all_tick_mark_size(m.tick_len)
        .draw()
        .map_err(drawing_error)?;

    let plot = chart.plotting_area();
    let (px, py) = plot.get_pixel_range();

    // Data, in order, then markers on top, all in backend pixels (every point is inside the
    // plot area after clipping, so the mapping cannot overflow).
    let mut occupied: Vec<(f64, f64)> = Vec::new();
    let pixel = |p: &(f64, f64)| {
        let b = plot.map_coordinate(p);
        (f64::from(b.0), f64::from(b.1))
    };
    for s in &prepared.series {
        if let Some(stroke) = s.stroke {
            for line in &s.lines {
                let pixels: Vec<(f64, f64)> = line.iter().map(pixel).collect();
                let px_line: Vec<Px> = pixels.iter().copied().map(round_px).collect();
                draw_line(root, px_line, stroke, s.color, s.width, m)?;
                sample_line(&pixels, &mut occupied);
            }
        }
        if let Some((shape, filled)) = s.symbol {
            let style = SymbolStyle {
                shape,
                radius: m.symbol_radius,
                color: s.color,
                fill: filled.then_some(s.color),
                width: s.width.clamp(1, 2),
            };
            for p in &s.symbols {
                let c = pixel(p);
                draw_symbol(root, c, style)?;
                occupied.push(c);
            }
        }
    }
    for mk in &prepared.markers {
        if let Some(p) = mk.at {
            let c = pixel(&p);
            let style = SymbolStyle {
                shape: mk.shape,
                radius: m.marker_radius,
                color: mk.color,
                fill: Some(WHITE),
                width: 2,
            };
            draw_symbol(root, c, style)?;
            occupied.push(c);
        }
    }

    // Frame around the plot area.
    root.draw(&Rectangle::new(
        [(px.start, py.start), (px.end - 1, py.end - 1)],
        FRAME.stroke_width(1),
    ))
    .map_err(drawing_error)?;

    // Legend.
    if !show_legend {
        return Ok(LegendPosition::Hidden);
    }
    let outside_x = f64::from(px.end) + right_margin;
    draw_legend(
        root,
        &entries,
        panel.legend,
        (px, py),
        outside_x,
        &occupied,
        m,
    )
}

/// Pixel samples along a pixel polyline, every 3 px, for the legend placement score.
fn sample_line(points: &[(f64, f64)], out: &mut Vec<(f64, f64)>) {
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let n = (len / 3.0).ceil().max(1.0) as usize;
        for i in 0..n {
            let s = i as f64 / n as f64;
            out.push((a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1)));
        }
    }
    if let Some(&last) = points.last() {
        out.push(last);
    }
}

fn legend_entries(prepared: &PreparedPanel) -> Vec<LegendEntry> {
    let mut entries: Vec<LegendEntry> = prepared
        .series
        .iter()
        .filter(|s| !s.label.is_empty())
        .map(|s| LegendEntry {
            label: s.label.clone(),
            stroke: s.stroke,
            symbol: s.symbol,
            color: s.color,
            width: s.width,
            marker: false,
        })
        .collect();
    for mk in prepared.markers.iter().filter(|m| !m.label.is_empty()) {
        let seen = entries.iter().any(|e| {
            e.marker
                && e.label == mk.label
                && e.symbol == Some((mk.shape, false))
                && e.color == mk.color
        });
        if !seen {
            entries.push(LegendEntry {
                label: mk.label.clone(),
                stroke: None,
                symbol: Some((mk.shape, false)),
                color: mk.color,
                width: 2,
                marker: true,
            });
        }
    }
    entries
}

/// The legend box size `(width, height)` in pixels.
fn legend_box<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    m: &Metrics,
) -> Result<(f64, f64), PlotError>
where
    DB::ErrorType: 'static,
{
    let style = font(m.legend);
    let mut text_w: f64 = 0.0;
    for e in entries {
        text_w = text_w.max(text_size(root, &e.label, &style)?.0);
    }
    let pad = 0.5 * m.legend;
    let box_w = pad + 2.6 * m.legend + 0.6 * m.legend + text_w + pad;
    let box_h = 2.0 * pad + 1.5 * m.legend * entries.len() as f64;
    Ok((box_w, box_h))
}

/// Draws the legend inside the plot area `(px, py)` at `position`, or, for
/// [`LegendPosition::OutsideRight`], with its left edge at `outside_x`.
#[allow(clippy::too_many_arguments)]
fn draw_legend<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    position: LegendPosition,
    (px, py): (std::ops::Range<i32>, std::ops::Range<i32>),
    outside_x: f64,
    occupied: &[(f64, f64)],
    m: &Metrics,
) -> Result<LegendPosition, PlotError>
where
    DB::ErrorType: 'static,
{
    let style = font(m.legend);
    let (box_w, box_h) = legend_box(root, entries, m)?;
    let row_h = 1.5 * m.legend;
    let pad = 0.5 * m.legend;
    let icon_w = 2.6 * m.legend;
    let inset = 0.6 * m.pad;
    let (x0, x1) = (f64::from(px.start) + inset, f64::from(px.end) - inset);
    let (y0, y1) = (f64::from(py.start) + inset, f64::from(py.end) - inset);
    let anchor = |p: LegendPosition| -> (f64, f64) {
        let left = x0;
        let right = (x1 - box_w).max(x0);
        let centre_x = (0.5 * (x0 + x1 - box_w)).max(x0);
        let upper = y0;
        let lower = (y1 - box_h).max(y0);
        let middle = (0.5 * (y0 + y1 - box_h)).max(y0);
        match p {
            LegendPosition::UpperLeft => (left, upper),
            LegendPosition::LowerRight => (right, lower),
            LegendPosition::LowerLeft => (left, lower),
            LegendPosition::UpperMiddle => (centre_x, upper),
            LegendPosition::LowerMiddle => (centre_x, lower),
            LegendPosition::MiddleRight => (right, middle),
            LegendPosition::MiddleLeft => (left, middle),
            LegendPosition::OutsideRight => (outside_x, f64::from(py.start)),
            LegendPosition::UpperRight | LegendPosition::Auto | LegendPosition::Hidden => {
                (right, upper)
            }
        }
    };
    let chosen = if position == LegendPosition::Auto {
        const ORDER: [LegendPosition; 8] = [
            LegendPosition::UpperRight,
            LegendPosition::UpperLeft,
            LegendPosition::LowerRight,
            LegendPosition::LowerLeft,
            LegendPosition::UpperMiddle,
            LegendPosition::LowerMiddle,
            LegendPosition::MiddleRight,
            LegendPosition::MiddleLeft,
        ];
        let margin = 0.3 * m.legend; // count data just outside the box as covered too
        let score = |p: LegendPosition| {
            let (ax, ay) = anchor(p);
            occupied
                .iter()
                .filter(|q| {
                    q.0 >= ax - margin
                        && q.0 <= ax + box_w + margin
                        && q.1 >= ay - margin
                        && q.1 <= ay + box_h + margin
                })
                .count()
        };
        let mut best = ORDER[0];
        let mut best_score = score(best);
        for p in ORDER.into_iter().skip(1) {
            let s = score(p);
            if s < best_score {
                best = p;
                best_score = s;
            }
        }
        best
    } else {
        position
    };
    let (ax, ay) = anchor(chosen);
    let corner = |x: f64, y: f64| round_px((x, y));
    root.draw(&Rectangle::new(
        [corner(ax, ay), corner(ax + box_w, ay + box_h)],
        WHITE.mix(0.88).filled(),
    ))
    .map_err(drawing_error)?;
    root.draw(&Rectangle::new(
        [corner(ax, ay), corner(ax + box_w, ay + box_h)],
        LEGEND_BORDER.stroke_width(1),
    ))
    .map_err(drawing_error)?;
    let text_style = style.pos(Pos::new(HPos::Left, VPos::Center));
    for (i, e) in entries.iter().enumerate() {
        let yc = ay + pad + row_h * (i as f64 + 0.5);
        let (ix0, ix1) = (ax + pad, ax + pad + icon_w);
        if let Some(stroke) = e.stroke {
            let points = vec![round_px((ix0, yc)), round_px((ix1, yc))];
            draw_line(root, points, stroke, e.color, e.width, m)?;
        }
        if let Some((shape, filled)) = e.symbol {
            let style = if e.marker {
                SymbolStyle {
                    shape,
                    radius: 0.8 * m.marker_radius,
                    color: e.color,
                    fill: Some(WHITE),
                    width: 2,
                }
            } else {
                SymbolStyle {
                    shape,
                    radius: m.symbol_radius,
                    color: e.color,
                    fill: filled.then_some(e.color),
                    width: e.width.clamp(1, 2),
                }
            };
            draw_symbol(root, (0.5 * (ix0 + ix1), yc), style)?;
        }
        root.draw_text(&e.label, &text_style, corner(ix1 + 0.6 * m.legend, yc))
            .map_err(drawing_error)?;
    }
    Ok(chosen)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> Rect {
        Rect {
            x0: 0.0,
            x1: 1.0,
            y0: 0.0,
            y1: 1.0,
        }
    }

    #[test]
    fn clipping_splits_at_exits() {
        // A zig-zag leaving through the top and coming back: two visible pieces.
        let pts = [(0.0, 0.5), (0.5, 1.5), (1.0, 0.5)];
        let pieces = clip_polyline(&pts, &unit());
        assert_eq!(pieces.len(), 2);
        assert!((pieces[0][1].0 - 0.25).abs() < 1e-12 && (pieces[0][1].1 - 1.0).abs() < 1e-12);
        assert!((pieces[1][0].0 - 0.75).abs() < 1e-12);
        // Entirely outside.
        assert!(clip_polyline(&[(2.0, 2.0), (3.0, 3.0)], &unit()).is_empty());
        // Inside: unchanged, one piece.
        let inside = [(0.1, 0.1), (0.2, 0.3), (0.9, 0.9)];
        assert_eq!(clip_polyline(&inside, &unit()), vec![inside.to_vec()]);
    }

    #[test]
    fn dashes_alternate_and_conserve_length() {
        // A 100 px horizontal line with a 10/5 pattern: pieces start at 0, 15, 30, ... (7 pieces).
        let pieces = dash_pattern(&[(0, 0), (100, 0)], (10.0, 5.0));
        assert_eq!(pieces.len(), 7);
        assert_eq!(pieces[0], vec![(0, 0), (10, 0)]);
        assert_eq!(pieces[1], vec![(15, 0), (25, 0)]);
        assert_eq!(pieces[6], vec![(90, 0), (100, 0)]);
        // The pattern carries across a vertex: 0..6 on the first leg, 4 px more on the second.
        let pieces = dash_pattern(&[(0, 0), (6, 0), (6, 20)], (10.0, 5.0));
        assert_eq!(pieces[0], vec![(0, 0), (6, 0), (6, 4)]);
    }

    #[test]
    fn axis_labels_need_units() {
        assert!(check_axis_label("Ω (–)", 0, AxisId::X).is_ok());
        assert!(check_axis_label("deflection z_a (µm)", 0, AxisId::X).is_ok());
        assert!(check_axis_label("deflection", 0, AxisId::X).is_err());
        assert!(check_axis_label("deflection ()", 0, AxisId::X).is_err());
        assert!(check_axis_label("(µm)", 0, AxisId::X).is_err());
    }
}
