//! Text that does not fit: titles and notes wrap, shrink and are cut rather than fail, figures
//! whose text fits are drawn exactly as before, and the report says what was done.

use proptest::prelude::*;
use wheelrail_plot::{
    Axis, Figure, LegendPosition, MIN_PLOT_PX, MIN_TEXT_PERCENT, Panel, Series, render_png,
    render_svg, render_svg_string,
};

use super::{OutDir, gaps_panel, in_svg, response_panel, test_figure};

/// A `<text>` element of an SVG as plotters writes it: position, font size, fill and text.
#[derive(Debug)]
struct SvgText {
    y: f64,
    size: f64,
    fill: String,
    text: String,
}

/// The value of attribute `name` in an SVG tag.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    tag.split(&format!(" {name}=\"")).nth(1)?.split('"').next()
}

/// Every `<text>` element of `svg`, in document order.
fn svg_texts(svg: &str) -> Vec<SvgText> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(at) = rest.find("<text ") {
        let tag_end = rest[at..].find('>').expect("a closed tag") + at;
        let close = rest[tag_end..].find("</text>").expect("a closed text") + tag_end;
        let tag = &rest[at..tag_end];
        let num = |name| attr(tag, name).and_then(|v| v.parse::<f64>().ok()).unwrap();
        out.push(SvgText {
            y: num("y"),
            size: num("font-size"),
            fill: attr(tag, "fill").unwrap_or("").to_string(),
            text: rest[tag_end + 1..close].trim().to_string(),
        });
        rest = &rest[close..];
    }
    out
}

/// The plot frames of `svg` (black unfilled rectangles), as `(x, y, width, height)`.
fn plot_frames(svg: &str) -> Vec<(f64, f64, f64, f64)> {
    svg.lines()
        .filter(|l| l.starts_with("<rect") && l.contains("fill=\"none\" stroke=\"#000000\""))
        .map(|l| {
            let n = |name| attr(l, name).and_then(|v| v.parse::<f64>().ok()).unwrap();
            (n("x"), n("y"), n("width"), n("height"))
        })
        .collect()
}

/// The colour plotters writes for note text (`NOTE_TEXT` in layout.rs).
const NOTE_FILL: &str = "#464646";

/// FNV-1a, 64 bit: a fixed, dependency-free fingerprint of an SVG.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// A note as a sweep over a grid writes one per grid point: long, and the same shape each time.
fn grid_note(i: usize) -> String {
    format!(
        "case {i:02}: sigma 0.{i} um, 200 km/h, water, F_n 1: the paper's damping (Eqs. 14-17 as \
         printed) gives a damping ratio of 5.404e5 at the static deflection, an overdamped \
         contact, and no law c z^n + b follows its curve; the dynamics use solid-only damping \
         (C_t = C_a) instead"
    )
}

fn words(n: usize, word: &str) -> String {
    vec![word; n].join(" ")
}

#[test]
fn figures_that_fit_are_drawn_exactly_as_before() {
    // Fingerprints of these figures rendered by the layout before titles and notes were fitted
    // (commit afe8021, plotters and DejaVu Sans as in Cargo.lock and assets/): the fitting must
    // leave every figure whose text fits untouched. A deliberate change of the drawing (or of
    // plotters) changes them; re-derive them from the previous commit's output then.
    let six_notes = (0..6).fold(
        response_panel().with_legend(LegendPosition::OutsideRight),
        |p, i| {
            p.with_note(format!(
                "case {i}: sigma 0.{i} um, 200 km/h, water, the dynamics use solid-only damping"
            ))
        },
    );
    let long_title = Panel::new(
        "a fairly long panel title that still fits on one line of the cell",
        Axis::linear("x (m)"),
        Axis::linear("y (m)"),
    )
    .with_series(Series::line(
        "ramp",
        (0..=20).map(|i| (f64::from(i), f64::from(i * i))).collect(),
    ))
    .with_note("one note")
    .with_note(
        "a second, rather longer note that goes on and on to show how wrapping works in a panel \
         cell of the usual size",
    );
    let cases = [
        (
            "2×2 test figure",
            test_figure(),
            63_987,
            0xb03b_8294_b26c_22c1,
        ),
        (
            "six notes, legend outside",
            Figure::single("Frequency response (rev abc)", six_notes).with_size(1300, 750),
            27_956,
            0xd41b_44a6_3c56_6d3a,
        ),
        (
            "long titles in a small figure",
            Figure::single(
                "A single panel with a long figure title: force against deflection",
                long_title,
            )
            .with_size(400, 320),
            5_575,
            0x7566_05b0_2901_b2b3,
        ),
    ];
    for (what, figure, len, hash) in cases {
        let (svg, report) = render_svg_string(&figure).expect("renders");
        assert!(report.text_as_given(), "{what}: {report:?}");
        assert_eq!(
            (svg.len(), fnv1a(svg.as_bytes())),
            (len, hash),
            "{what}: the SVG differs from the one drawn before text fitting"
        );
    }
}

#[test]
fn forty_long_notes_and_long_titles_shrink_then_cut() {
    // The failure this guards against: a figure with one long note per grid point could not be
    // drawn at all ("the panel title and notes take more than 45 % of the panel height").
    let mut crowded = Panel::new(
        words(600, "title"),
        Axis::linear("x (m)"),
        Axis::linear("y (m)"),
    )
    .with_series(Series::line("ramp", vec![(0.0, 0.0), (1.0, 1.0)]));
    for i in 0..40 {
        crowded = crowded.with_note(grid_note(i));
    }
    let figure = Figure::grid(words(400, "figure"), 2, 1)
        .with_panel(crowded)
        .with_panel(gaps_panel());
    let (svg, report) = render_svg_string(&figure).expect("text never makes rendering fail");
    let out = OutDir::new("crowded");
    let png_report = render_png(&figure, &out.file("crowded.png")).expect("PNG too");
    assert_eq!(png_report, report, "PNG lays out with the same metrics");
    render_svg(&figure, &out.file("crowded.svg")).unwrap();

    // The notes shrank to the smallest size, then the first ones were kept and one line stands
    // for the rest.
    let notes = report.panels[0].notes;
    assert_eq!(notes.size_percent, MIN_TEXT_PERCENT);
    assert!(
        notes.omitted > 0 && notes.omitted < 40,
        "some kept, some cut: {notes:?}"
    );
    let texts = svg_texts(&svg);
    let closing = format!("… {} more notes (see the data)", notes.omitted);
    assert_eq!(texts.iter().filter(|t| t.text == closing).count(), 1);
    let kept = 40 - notes.omitted;
    let shown = |i: usize| {
        texts
            .iter()
            .any(|t| t.text.starts_with(&format!("case {i:02}:")))
    };
    assert!((0..kept).all(shown), "the first {kept} notes are drawn");
    assert!(!(kept..40).any(shown), "the later notes are not");
    let frames = plot_frames(&svg);
    assert_eq!(frames.len(), 2);
    let (_, frame_top, _, frame_h) = frames[0];
    let note_lines: Vec<&SvgText> = texts
        .iter()
        .filter(|t| t.fill == NOTE_FILL && t.y < frame_top + frame_h)
        .collect();
    assert_eq!(note_lines.len(), notes.lines_drawn);
    // The panel title was wrapped, shrunk and cut, its last line ending in "…"; so was the
    // figure title.
    for (what, fit) in [("panel", report.panels[0].title), ("figure", report.title)] {
        assert_eq!(fit.size_percent, MIN_TEXT_PERCENT, "{what}: {fit:?}");
        assert!(fit.lines_drawn >= 1 && fit.omitted >= 1, "{what}: {fit:?}");
    }
    assert!(
        texts
            .iter()
            .any(|t| t.text.starts_with("title") && t.text.ends_with(" …"))
    );
    assert!(
        texts
            .iter()
            .any(|t| t.text.starts_with("figure") && t.text.ends_with(" …"))
    );
    // The second panel is as it would be alone.
    assert!(report.panels[1].notes.as_given() && report.panels[1].title.as_given());
    assert!(!report.text_as_given());
    let warnings = report.warnings();
    assert!(
        warnings
            .iter()
            .any(|w| w.starts_with("panel 0, notes: drawn at 65 %")
                && w.contains(&format!("{} notes left out", notes.omitted))),
        "{warnings:?}"
    );
    assert!(warnings.iter().any(|w| w.starts_with("figure title:")));

    // It all stays in the cell: the header ends above the plot, the plot is at least
    // MIN_PLOT_PX high and ends above the second row's panel, and every note line is wrapped
    // to the width (DejaVu Sans averages ≈ 0.55 em per character of running text, so 0.4 em
    // per character is a lower bound on a line's width).
    assert!(frame_h >= MIN_PLOT_PX.1, "plot {frame_h} px high");
    assert!(frame_top + frame_h < frames[1].1, "row 0 ends above row 1");
    let (w, _) = figure.size_px;
    for t in &note_lines {
        assert!(
            t.y >= 0.0 && t.y + 1.2 * t.size <= frame_top,
            "{t:?} overlaps the plot"
        );
        let chars = t.text.chars().count() as f64;
        assert!(chars * 0.4 * t.size <= f64::from(w), "{t:?} is not wrapped");
    }
    let below_title = texts
        .iter()
        .filter(|t| t.text.starts_with("title"))
        .map(|t| t.y + 1.2 * t.size)
        .fold(0.0, f64::max);
    assert!(below_title <= frame_top);
}

#[test]
fn notes_shrink_before_they_are_cut() {
    // 14 of these fit at the normal size in the suggested 800 × 660 figure, 22 at the smallest.
    let panel = (0..18).fold(
        Panel::new("p", Axis::linear("x (m)"), Axis::linear("y (m)")),
        |p, i| p.with_note(format!("note {i}: a short remark on grid point {i}")),
    );
    let (svg, report) = render_svg_string(&Figure::single("f", panel)).unwrap();
    let notes = report.panels[0].notes;
    assert!(
        notes.size_percent < 100 && notes.size_percent > MIN_TEXT_PERCENT,
        "{notes:?}"
    );
    assert_eq!(
        (notes.omitted, notes.lines_drawn),
        (0, 18),
        "all eighteen drawn"
    );
    // At that fraction of the normal note size, which one note in the same figure has.
    let note_sizes = |svg: &str| -> Vec<f64> {
        svg_texts(svg)
            .iter()
            .filter(|t| t.fill == NOTE_FILL)
            .map(|t| t.size)
            .collect()
    };
    let one_note = Panel::new("p", Axis::linear("x (m)"), Axis::linear("y (m)")).with_note("one");
    let (normal_svg, normal) = render_svg_string(&Figure::single("f", one_note)).unwrap();
    assert!(normal.panels[0].notes.as_given());
    let normal_size = note_sizes(&normal_svg)[0];
    let sizes = note_sizes(&svg);
    assert_eq!(sizes.len(), 18);
    let expected = normal_size * f64::from(notes.size_percent) / 100.0;
    for s in sizes {
        assert!((s - expected).abs() <= 1e-9 * expected, "note font {s} px");
    }
    assert_eq!(
        report.warnings(),
        [format!(
            "panel 0, notes: drawn at {} % of its font size",
            notes.size_percent
        )]
    );
}

#[test]
fn a_figure_title_yields_to_the_grid() {
    // Exactly MIN_CELL_PX high: no room for a title above the cell. It used to be an
    // InvalidLayout error ("grid cells below the title are smaller than MIN_CELL_PX").
    let panel = Panel::new("p", Axis::linear("x (m)"), Axis::linear("y (m)"));
    let figure = Figure::single("a title with no room", panel).with_size(800, 150);
    let (svg, report) = render_svg_string(&figure).expect("the title yields, rendering succeeds");
    assert_eq!((report.title.lines_drawn, report.title.omitted), (0, 1));
    assert!(!in_svg(&svg, "a title with no room"));
    assert!(report.warnings()[0].starts_with("figure title:"));
    // An over-long word is broken to the width instead of running off the figure.
    let word = "q".repeat(400);
    let panel = Panel::new("p", Axis::linear("x (m)"), Axis::linear("y (m)"));
    let (svg, report) = render_svg_string(&Figure::single(word.as_str(), panel)).unwrap();
    assert!(report.title.lines_drawn >= 2, "{:?}", report.title);
    let pieces: String = svg_texts(&svg)
        .iter()
        .filter(|t| t.text.starts_with('q'))
        .map(|t| t.text.as_str())
        .collect();
    assert_eq!(pieces, word, "all of it, in order");
}

#[test]
fn an_outside_legend_too_wide_for_the_cell_goes_inside() {
    let panel = Panel::new("o", Axis::linear("x (m)"), Axis::linear("y (m)"))
        .with_series(Series::line(
            words(30, "label"),
            vec![(0.0, 0.0), (1.0, 1.0)],
        ))
        .with_legend(LegendPosition::OutsideRight);
    let (_, report) = render_svg_string(&Figure::single("f", panel)).expect("no PanelTooCrowded");
    let p = &report.panels[0];
    assert!(p.legend_moved_inside);
    assert_ne!(p.legend, LegendPosition::OutsideRight);
    assert!(report.warnings()[0].starts_with("panel 0, legend:"));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Any amount of text renders, in any cell size, and what was cut is reported.
    #[test]
    fn any_amount_of_text_renders(
        title_words in 0..120usize,
        notes in prop::collection::vec(0..80usize, 0..50),
        rows in 1..3usize,
        width in 200..1600u32,
        height_per_row in 150..700u32,
    ) {
        let panel = notes.iter().enumerate().fold(
            Panel::new(words(title_words, "title"), Axis::linear("x (m)"), Axis::linear("y (m)")),
            |p, (i, &n)| p.with_note(format!("{i} {}", words(n, "note"))),
        );
        let figure = Figure::grid(words(title_words, "figure"), rows, 1)
            .with_panel(panel)
            .with_size(width, height_per_row * rows as u32);
        let (svg, report) = render_svg_string(&figure).unwrap();
        let fit = report.panels[0].notes;
        prop_assert!(fit.omitted <= notes.len());
        prop_assert!(fit.size_percent >= MIN_TEXT_PERCENT);
        let drawn = svg_texts(&svg).iter().filter(|t| t.fill == NOTE_FILL).count();
        prop_assert_eq!(drawn, fit.lines_drawn);
    }
}
