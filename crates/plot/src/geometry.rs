//! Plot geometry and drawing primitives: clipping, the tick-aware axis, pixel rounding, dashes,
//! line and fill styles, symbols.

use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::prelude::{Circle, DrawingArea, DrawingBackend, PathElement, Polygon};
use plotters::style::{Color, RGBColor, ShapeStyle};

use crate::error::PlotError;
use crate::layout::Metrics;
use crate::model::{Shape, Stroke};
use crate::render::drawing_error;
use crate::ticks::{AxisMap, Ticks};

#[derive(Debug, Clone, Copy)]
pub(crate) struct Rect {
    pub(crate) x0: f64,
    pub(crate) x1: f64,
    pub(crate) y0: f64,
    pub(crate) y1: f64,
}

impl Rect {
    pub(crate) fn contains(&self, p: (f64, f64)) -> bool {
        p.0 >= self.x0 && p.0 <= self.x1 && p.1 >= self.y0 && p.1 <= self.y1
    }

    /// Liang–Barsky clipping of the segment `a → b`; `None` when it lies outside.
    pub(crate) fn clip(&self, a: (f64, f64), b: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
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
pub(crate) fn clip_polyline(points: &[(f64, f64)], rect: &Rect) -> Vec<Vec<(f64, f64)>> {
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
pub(crate) struct TickedAxis {
    pub(crate) low: f64,
    pub(crate) high: f64,
    pub(crate) major: Vec<f64>,
    pub(crate) minor: Vec<f64>,
}

impl TickedAxis {
    pub(crate) fn new(map: &AxisMap, ticks: &Ticks) -> Self {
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

pub(crate) type Px = (i32, i32);

pub(crate) fn round_px(p: (f64, f64)) -> Px {
    (p.0.round() as i32, p.1.round() as i32)
}

/// Cuts a pixel polyline into the "on" pieces of an `(on, off)` pattern that runs continuously
/// across its vertices.
pub(crate) fn dash_pattern(points: &[Px], (on, off): (f64, f64)) -> Vec<Vec<Px>> {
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

pub(crate) fn line_style(color: RGBColor, width: u32) -> ShapeStyle {
    ShapeStyle {
        color: color.to_rgba(),
        filled: false,
        stroke_width: width,
    }
}

pub(crate) fn fill_style(color: RGBColor) -> ShapeStyle {
    ShapeStyle {
        color: color.to_rgba(),
        filled: true,
        stroke_width: 1,
    }
}

/// Draws a pixel polyline with a stroke pattern.
pub(crate) fn draw_line<DB: DrawingBackend>(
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
pub(crate) fn polygon(shape: Shape, c: (f64, f64), r: f64) -> Vec<Px> {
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
pub(crate) struct SymbolStyle {
    pub(crate) shape: Shape,
    pub(crate) radius: f64,
    pub(crate) color: RGBColor,
    /// Interior colour, `None` for an outline only.
    pub(crate) fill: Option<RGBColor>,
    pub(crate) width: u32,
}

/// Draws a symbol centred on the pixel `c`.
pub(crate) fn draw_symbol<DB: DrawingBackend>(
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
}
